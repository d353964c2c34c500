//! The painted lines of the map and, precomputed once per process for each map and grid, the
//! distance from any point of the carpet to the nearest line: a table of cells `grid_step` wide,
//! so that a line point costs one lookup per particle however many lines there are.

use std::sync::{Arc, Mutex, Weak};

use super::config::{LineParams, MapParams};
use super::map::MapPoint;

/// A straight painted line, from `a` to `b` (map frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub a: MapPoint,
    pub b: MapPoint,
}

impl Segment {
    fn distance(&self, p: MapPoint) -> f64 {
        let (dx, dy) = (self.b.x - self.a.x, self.b.y - self.a.y);
        let length2 = dx * dx + dy * dy;
        let t = if length2 > 0.0 {
            (((p.x - self.a.x) * dx + (p.y - self.a.y) * dy) / length2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p.x - self.a.x - t * dx).hypot(p.y - self.a.y - t * dy)
    }
}

/// The straight lines of the field: the outer lines, the half-way line, both penalty areas.
pub fn segments(map: &MapParams) -> Vec<Segment> {
    let (l, w) = (map.half_length, map.half_width);
    let segment = |ax, ay, bx, by| Segment { a: MapPoint { x: ax, y: ay }, b: MapPoint { x: bx, y: by } };
    let mut lines = vec![segment(-l, -w, l, -w), segment(-l, w, l, w), segment(-l, -w, -l, w), segment(l, -w, l, w)];
    lines.push(segment(0.0, -w, 0.0, w));
    let (depth, half) = (map.penalty_area_depth, map.penalty_area_width / 2.0);
    for sign in [-1.0, 1.0] {
        let front = sign * (l - depth);
        lines.push(segment(front, -half, front, half));
        lines.push(segment(sign * l, -half, front, -half));
        lines.push(segment(sign * l, half, front, half));
    }
    lines
}

/// Points along every painted line (the straight ones and the centre circle) about `spacing`
/// apart: what a camera could find on them, for scripted percepts and the benchmark.
pub fn painted_points(map: &MapParams, spacing: f64) -> Vec<MapPoint> {
    let mut points = Vec::new();
    for s in segments(map) {
        let n = ((s.b.x - s.a.x).hypot(s.b.y - s.a.y) / spacing).ceil().max(1.0) as usize;
        points.extend((0..=n).map(|k| {
            let t = k as f64 / n as f64;
            MapPoint { x: s.a.x + t * (s.b.x - s.a.x), y: s.a.y + t * (s.b.y - s.a.y) }
        }));
    }
    let radius = map.centre_circle_radius;
    let n = (std::f64::consts::TAU * radius / spacing).ceil().max(1.0) as usize;
    points.extend((0..n).map(|k| {
        let a = k as f64 / n as f64 * std::f64::consts::TAU;
        MapPoint { x: radius * a.cos(), y: radius * a.sin() }
    }));
    points
}

/// A table built in this process and what it was built from (the grid step by its bits).
struct Built {
    map: MapParams,
    step: u64,
    table: Weak<LineMap>,
}

/// The tables still held by a filter (see [`LineMap::shared`]).
static TABLES: Mutex<Vec<Built>> = Mutex::new(Vec::new());

/// Distances to the nearest line over the carpet.
#[derive(Debug, Clone, PartialEq)]
pub struct LineMap {
    step: f64,
    /// The carpet's half extents (m).
    extent: [f64; 2],
    columns: usize,
    rows: usize,
    distances: Vec<f32>,
}

impl LineMap {
    pub fn new(map: &MapParams, lines: &LineParams) -> LineMap {
        let extent = [map.half_length + map.border, map.half_width + map.border];
        let step = lines.grid_step;
        let columns = (2.0 * extent[0] / step).ceil() as usize + 1;
        let rows = (2.0 * extent[1] / step).ceil() as usize + 1;
        let straight = segments(map);
        let mut distances = Vec::with_capacity(columns * rows);
        for row in 0..rows {
            for column in 0..columns {
                let p = MapPoint { x: column as f64 * step - extent[0], y: row as f64 * step - extent[1] };
                let circle = (p.x.hypot(p.y) - map.centre_circle_radius).abs();
                let nearest = straight.iter().map(|s| s.distance(p)).fold(circle, f64::min);
                distances.push(nearest as f32);
            }
        }
        LineMap { step, extent, columns, rows, distances }
    }

    /// The table of this map and grid, shared with every filter of the process that asked for the
    /// same: a match runs a filter per robot on one map, and the table (about 400 KB at 2 cm) is a
    /// function of the map and the grid alone. Built on the first request (later ones for the
    /// same wait for it instead of building their own), freed when the last holder is gone.
    pub fn shared(map: &MapParams, lines: &LineParams) -> Arc<LineMap> {
        let mut tables = TABLES.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        tables.retain(|built| built.table.strong_count() > 0);
        let step = lines.grid_step.to_bits();
        let same = |built: &&Built| built.map == *map && built.step == step;
        if let Some(table) = tables.iter().find(same).and_then(|built| built.table.upgrade()) {
            return table;
        }
        let table = Arc::new(LineMap::new(map, lines));
        tables.push(Built { map: map.clone(), step, table: Arc::downgrade(&table) });
        table
    }

    /// The distance from `p` to the nearest line (to the cell's precision); None off the carpet.
    pub fn distance(&self, p: MapPoint) -> Option<f64> {
        let column = ((p.x + self.extent[0]) / self.step).round();
        let row = ((p.y + self.extent[1]) / self.step).round();
        let inside = column >= 0.0 && row >= 0.0 && (column as usize) < self.columns && (row as usize) < self.rows;
        inside.then(|| f64::from(self.distances[row as usize * self.columns + column as usize]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;

    #[test]
    fn the_table_knows_the_lines_and_the_circle() {
        let params = LocalisationParams::defaults().unwrap();
        let lines = LineMap::new(&params.map, &params.lines);
        let at = |x, y| lines.distance(MapPoint { x, y }).unwrap();
        assert!(at(0.0, 1.3) < 0.02, "half-way line");
        assert!(at(-3.0, -1.0) < 0.02, "goal line");
        assert!(at(0.6, 0.0) < 0.02, "centre circle");
        assert!(at(2.4, -0.5) < 0.02, "penalty area front");
        assert!((at(1.5, 1.0) - 0.9).abs() < 0.03, "{}", at(1.5, 1.0));
        assert_eq!(lines.distance(MapPoint { x: 4.0, y: 0.0 }), None, "beyond the carpet");
    }

    #[test]
    fn filters_on_one_map_share_one_table_and_another_grid_gets_its_own() {
        let params = LocalisationParams::defaults().unwrap();
        let first = LineMap::shared(&params.map, &params.lines);
        let second = LineMap::shared(&params.map, &params.lines);
        assert!(Arc::ptr_eq(&first, &second), "the same map and grid: one table");
        assert_eq!(*first, LineMap::new(&params.map, &params.lines), "the table a filter would build");
        let mut coarse = params.lines.clone();
        coarse.grid_step = 0.05;
        let other = LineMap::shared(&params.map, &coarse);
        assert!(!Arc::ptr_eq(&first, &other));
        assert_eq!(other.step, 0.05);
        let mut wider = params.map.clone();
        wider.border = 1.0;
        assert!(!Arc::ptr_eq(&first, &LineMap::shared(&wider, &params.lines)), "another carpet");
        // Freed with its last holder: a later request builds it again.
        let weak = Arc::downgrade(&other);
        drop(other);
        assert!(weak.upgrade().is_none());
    }
}
