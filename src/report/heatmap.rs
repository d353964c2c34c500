//! Where the robots of each team (and the ball) were: counts of position samples per cell.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::MatchData;
use super::field::{draw_lines, extent, height_for};
use super::picture::{DrawResult, Picture};
use crate::viewer::hello::FieldGeometry;

pub struct HeatMap<'a> {
    pub data: &'a MatchData,
    pub field: &'a FieldGeometry,
    /// Cell edge (metres).
    pub cell: f64,
}

const PANEL_WIDTH: u32 = 700;

impl HeatMap<'_> {
    /// Counts per cell of `positions`; (columns, rows, counts row-major).
    fn grid(&self, positions: impl Iterator<Item = (f64, f64)>) -> (usize, usize, Vec<u32>) {
        let (x, y) = extent(self.field);
        let columns = ((x.end - x.start) / self.cell).ceil().max(1.0) as usize;
        let rows = ((y.end - y.start) / self.cell).ceil().max(1.0) as usize;
        let mut counts = vec![0u32; columns * rows];
        for (px, py) in positions {
            let c = ((px - x.start) / self.cell).floor();
            let r = ((py - y.start) / self.cell).floor();
            if c >= 0.0 && r >= 0.0 && (c as usize) < columns && (r as usize) < rows {
                counts[r as usize * columns + c as usize] += 1;
            }
        }
        (columns, rows, counts)
    }
}

impl Picture for HeatMap<'_> {
    fn size(&self) -> (u32, u32) {
        let panels = self.data.teams.len() as u32 + 1;
        (PANEL_WIDTH * panels.min(2), height_for(self.field, PANEL_WIDTH) * panels.div_ceil(2))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let panels = self.data.teams.len() + 1;
        let areas = root.split_evenly((panels.div_ceil(2), panels.min(2)));
        let mut layers: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        for &team in &self.data.teams {
            let slots: Vec<usize> = (0..self.data.roster.len()).filter(|&i| self.data.roster[i].0 == team).collect();
            let positions = self
                .data
                .samples
                .iter()
                .flat_map(|s| slots.iter().filter_map(|&i| s.robots.get(i).copied().flatten()))
                .collect();
            layers.push((format!("team {team} robots"), positions));
        }
        layers.push(("ball".into(), self.data.samples.iter().filter_map(|s| s.ball).collect()));
        for (area, (title, positions)) in areas.iter().zip(layers) {
            let (columns, _, counts) = self.grid(positions.iter().copied());
            let max = counts.iter().copied().max().unwrap_or(0).max(1);
            let (x, y) = extent(self.field);
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("Heat map: {title} ({} samples, cell {:.2} m)", positions.len(), self.cell),
                    ("sans-serif", 18),
                )
                .margin(8)
                .x_label_area_size(25)
                .y_label_area_size(35)
                .build_cartesian_2d(x.clone(), y.clone())?;
            chart.configure_mesh().disable_mesh().draw()?;
            draw_lines(&mut chart, self.field)?;
            let cells = counts.iter().enumerate().filter(|(_, &n)| n > 0).map(|(k, &n)| {
                let (c, r) = ((k % columns) as f64, (k / columns) as f64);
                let (x0, y0) = (x.start + c * self.cell, y.start + r * self.cell);
                // Light yellow (rare) to dark red (most often).
                let heat = f64::from(n) / f64::from(max);
                let colour =
                    RGBColor((255.0 - 75.0 * heat) as u8, (245.0 * (1.0 - heat)) as u8, (160.0 * (1.0 - heat)) as u8);
                Rectangle::new([(x0, y0), (x0 + self.cell, y0 + self.cell)], colour.filled())
            });
            chart.draw_series(cells)?;
        }
        root.present()?;
        Ok(())
    }
}
