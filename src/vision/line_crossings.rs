//! Line crossings from the line points: straight segments are fitted to the frame's line points
//! on the ground (body frame), and every pair meeting at about a right angle near both segments
//! is a crossing, named L, T or X by [`crate::world::line_crossing`]'s rule.
//!
//! The segments: a sample-consensus search (pairs of points proposing a line, the one with the
//! most points within `tolerance` wins, counted on `support_points` of them; at most
//! `max_points` line points, taken evenly, are used at all), a least-squares refit on its points, and the longest
//! run of them without a gap wider than `max_point_gap`. Its points leave the pool and the next
//! line is searched, up to `max_lines`. The pairs are drawn by a fixed generator, so a frame
//! gives the same crossings every time. The centre circle gives short chords at most; the
//! tangents of two of them meet too far beyond their ends to count.

use super::config::CrossingParams;
use super::detections::{CrossingDetection, FieldPoint};
use crate::hw::camera::PixelPoint;
use crate::world::line_crossing::{crossing, CrossingRule, PlanarSegment};
use crate::world::BodyPosition;

/// A straight line fitted to line points (body frame), from its first to its last point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FittedSegment {
    pub ends: PlanarSegment,
}

/// The crossings of the frame's line points.
pub fn line_crossings(points: &[FieldPoint], params: &CrossingParams) -> Vec<CrossingDetection> {
    if !params.enabled {
        return Vec::new();
    }
    let segments = fit_segments(points, params);
    let rule = CrossingRule {
        end_margin: params.end_margin,
        max_gap: params.max_gap,
        max_angle_error: params.max_angle_error,
    };
    let mut found: Vec<CrossingDetection> = Vec::new();
    for (i, first) in segments.iter().enumerate() {
        for second in &segments[i + 1..] {
            let Some(((x, y), kind)) = crossing(first.ends, second.ends, &rule) else { continue };
            // Two fits of one line cross the other line at one place: the first (the
            // segments come best supported first) stands.
            let near = |c: &CrossingDetection| (c.body.x - x).hypot(c.body.y - y) < params.merge_distance;
            if !found.iter().any(near) {
                let distance = |p: &FieldPoint| (p.body.x - x).hypot(p.body.y - y);
                let nearest = points.iter().min_by(|a, b| distance(a).total_cmp(&distance(b)));
                let image = nearest.map_or(PixelPoint { x: 0.0, y: 0.0 }, |p| p.image);
                found.push(CrossingDetection { image, body: BodyPosition { x, y }, kind });
            }
        }
    }
    found
}

/// The straight segments among the line points, in the order found (the best supported first).
pub fn fit_segments(points: &[FieldPoint], params: &CrossingParams) -> Vec<FittedSegment> {
    let tolerance = |x: f64, y: f64| params.tolerance_base + params.tolerance_per_metre * x.hypot(y);
    let stride = points.len().div_ceil(params.max_points.max(1)).max(1);
    let mut pool: Vec<Point> = points
        .iter()
        .step_by(stride)
        .map(|p| (p.body.x, p.body.y))
        .filter(|(x, y)| x.is_finite() && y.is_finite() && x.hypot(*y) <= params.max_distance)
        .map(|(x, y)| Point { x, y, tolerance: tolerance(x, y) })
        .collect();
    let mut draws = PairDraws(0x9E37_79B9_7F4A_7C15);
    let mut segments = Vec::new();
    for _ in 0..params.max_lines {
        if pool.len() < params.min_points {
            break;
        }
        let Some(line) = best_line(&pool, params, &mut draws) else { break };
        let line = refit(&pool, line).unwrap_or(line);
        let (run, members) = longest_run(&pool, line, params);
        if members.is_empty() {
            break;
        }
        let mut taken = vec![false; pool.len()];
        for &i in &members {
            taken[i] = true;
        }
        pool = pool.iter().zip(&taken).filter(|(_, &taken)| !taken).map(|(p, _)| *p).collect();
        if let Some(segment) = run {
            segments.push(segment);
        }
    }
    segments
}

/// A line point on the ground with how far off a line it may lie and still be on it.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    x: f64,
    y: f64,
    tolerance: f64,
}

/// A line through `origin` along the unit `direction`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Line {
    origin: (f64, f64),
    direction: (f64, f64),
}

impl Line {
    fn offset(&self, p: &Point) -> f64 {
        (p.y - self.origin.1) * self.direction.0 - (p.x - self.origin.0) * self.direction.1
    }

    fn holds(&self, p: &Point) -> bool {
        self.offset(p).abs() <= p.tolerance
    }

    fn along(&self, p: &Point) -> f64 {
        (p.x - self.origin.0) * self.direction.0 + (p.y - self.origin.1) * self.direction.1
    }

    fn at(&self, t: f64) -> (f64, f64) {
        (self.origin.0 + t * self.direction.0, self.origin.1 + t * self.direction.1)
    }
}

/// A fixed xorshift generator of index pairs (the same draws for the same frame).
struct PairDraws(u64);

impl PairDraws {
    fn index(&mut self, below: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % below as u64) as usize
    }
}

/// The proposal with the most support, counted on at most `support_points` of the pool taken
/// evenly (the refit and the run use them all).
fn best_line(pool: &[Point], params: &CrossingParams, draws: &mut PairDraws) -> Option<Line> {
    let stride = pool.len().div_ceil(params.support_points.max(1)).max(1);
    let mut best: Option<(usize, Line)> = None;
    for _ in 0..params.iterations {
        let (a, b) = (pool[draws.index(pool.len())], pool[draws.index(pool.len())]);
        let length = (b.x - a.x).hypot(b.y - a.y);
        if length < params.min_pair_distance {
            continue;
        }
        let line = Line { origin: (a.x, a.y), direction: ((b.x - a.x) / length, (b.y - a.y) / length) };
        let support = pool.iter().step_by(stride).filter(|p| line.holds(p)).count();
        if best.map_or(true, |(most, _)| support > most) {
            best = Some((support, line));
        }
    }
    best.map(|(_, line)| line)
}

/// The least-squares line (principal axis) of the points within tolerance of `line`.
fn refit(pool: &[Point], line: Line) -> Option<Line> {
    let (mut n, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for p in pool.iter().filter(|p| line.holds(p)) {
        n += 1.0;
        sx += p.x;
        sy += p.y;
    }
    if n < 2.0 {
        return None;
    }
    let (mx, my) = (sx / n, sy / n);
    let (mut xx, mut xy, mut yy) = (0.0, 0.0, 0.0);
    for p in pool.iter().filter(|p| line.holds(p)) {
        let (dx, dy) = (p.x - mx, p.y - my);
        xx += dx * dx;
        xy += dx * dy;
        yy += dy * dy;
    }
    let angle = 0.5 * (2.0 * xy).atan2(xx - yy);
    Some(Line { origin: (mx, my), direction: (angle.cos(), angle.sin()) })
}

/// The longest run of points along `line` without a wider gap than `max_point_gap`: the
/// segment when it has enough points and length, and the pool indices of every point within
/// tolerance (all of them leave the pool, so a failed line is not searched again).
fn longest_run(pool: &[Point], line: Line, params: &CrossingParams) -> (Option<FittedSegment>, Vec<usize>) {
    let mut members: Vec<(f64, usize)> =
        (0..pool.len()).filter(|&i| line.holds(&pool[i])).map(|i| (line.along(&pool[i]), i)).collect();
    members.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut best, mut start) = ((0, 0), 0);
    for k in 1..=members.len() {
        if k == members.len() || members[k].0 - members[k - 1].0 > params.max_point_gap {
            if k - start > best.1 - best.0 {
                best = (start, k);
            }
            start = k;
        }
    }
    let indices = members.iter().map(|(_, i)| *i).collect();
    let run = &members[best.0..best.1];
    let (Some(first), Some(last)) = (run.first(), run.last()) else { return (None, indices) };
    let enough = run.len() >= params.min_points && last.0 - first.0 >= params.min_length;
    let segment = enough.then(|| FittedSegment { ends: [line.at(first.0), line.at(last.0)] });
    (segment, indices)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vision::VisionConfig;
    use crate::world::line_crossing::CrossingKind;

    fn points(lines: &[[(f64, f64); 2]], spacing: f64) -> Vec<FieldPoint> {
        let mut out = Vec::new();
        for (k, [a, b]) in lines.iter().enumerate() {
            let n = ((b.0 - a.0).hypot(b.1 - a.1) / spacing).round() as usize;
            for i in 0..=n {
                let t = i as f64 / n as f64;
                // A centimetre of alternating noise across the line.
                let wobble = if (i + k) % 2 == 0 { 0.01 } else { -0.01 };
                let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1) + wobble);
                out.push(FieldPoint { image: PixelPoint { x: 0.0, y: 0.0 }, body: BodyPosition { x, y } });
            }
        }
        out
    }

    fn params() -> CrossingParams {
        VisionConfig::shipped().unwrap().crossings
    }

    fn one(lines: &[[(f64, f64); 2]]) -> CrossingDetection {
        let found = line_crossings(&points(lines, 0.05), &params());
        assert_eq!(found.len(), 1, "{found:?}");
        found[0]
    }

    #[test]
    fn an_l_a_t_and_an_x_in_front_of_the_robot() {
        let corner = one(&[[(1.0, 0.0), (1.0, 1.0)], [(1.0, 0.0), (2.0, 0.0)]]);
        assert_eq!(corner.kind, CrossingKind::Corner);
        assert!((corner.body.x - 1.0).abs() < 0.03 && corner.body.y.abs() < 0.03, "{corner:?}");
        let junction = one(&[[(1.0, -1.0), (1.0, 1.0)], [(1.0, 0.2), (2.0, 0.2)]]);
        assert_eq!(junction.kind, CrossingKind::Junction);
        assert!((junction.body.x - 1.0).abs() < 0.03 && (junction.body.y - 0.2).abs() < 0.03, "{junction:?}");
        let cross = one(&[[(1.0, -1.0), (1.0, 1.0)], [(0.5, 0.2), (2.0, 0.2)]]);
        assert_eq!(cross.kind, CrossingKind::Cross);
    }

    #[test]
    fn the_centre_circle_alone_and_two_parallel_lines_give_no_crossing() {
        let radius = 0.6;
        let circle: Vec<[(f64, f64); 2]> = (0..48)
            .map(|k| {
                let angle = |k: usize| k as f64 / 48.0 * std::f64::consts::TAU;
                let at = |a: f64| (1.5 + radius * a.cos(), radius * a.sin());
                [at(angle(k)), at(angle(k + 1))]
            })
            .collect();
        assert_eq!(line_crossings(&points(&circle, 0.02), &params()), vec![]);
        let parallel = [[(0.5, -0.5), (2.0, -0.5)], [(0.5, 0.5), (2.0, 0.5)]];
        assert_eq!(fit_segments(&points(&parallel, 0.05), &params()).len(), 2);
        assert_eq!(line_crossings(&points(&parallel, 0.05), &params()), vec![]);
    }

    #[test]
    fn switched_off_or_without_points_there_is_none() {
        let lines = [[(1.0, 0.0), (1.0, 1.0)], [(1.0, 0.0), (2.0, 0.0)]];
        let off = CrossingParams { enabled: false, ..params() };
        assert_eq!(line_crossings(&points(&lines, 0.05), &off), vec![]);
        assert_eq!(line_crossings(&[], &params()), vec![]);
    }
}
