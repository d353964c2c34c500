//! Ball and robot trajectories of one half, on the field to scale.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::MatchData;
use super::field::{draw_lines, extent, height_for};
use super::picture::{team_colour, DrawResult, Picture};
use crate::viewer::hello::FieldGeometry;

pub struct Trajectories<'a> {
    pub data: &'a MatchData,
    pub field: &'a FieldGeometry,
    pub first_half: bool,
}

const WIDTH: u32 = 1200;

impl Picture for Trajectories<'_> {
    fn size(&self) -> (u32, u32) {
        (WIDTH, height_for(self.field, WIDTH))
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let samples: Vec<_> = self.data.samples.iter().filter(|s| s.first_half == self.first_half).collect();
        let half = if self.first_half { "first" } else { "second" };
        let span = match (samples.first(), samples.last()) {
            (Some(a), Some(b)) => format!("{:.0}–{:.0} s", a.time_ms as f64 / 1e3, b.time_ms as f64 / 1e3),
            _ => "no position samples".into(),
        };
        let (x, y) = extent(self.field);
        let mut chart = ChartBuilder::on(root)
            .caption(format!("Trajectories, {half} half ({span})"), ("sans-serif", 22))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(x, y)?;
        chart.configure_mesh().disable_mesh().x_desc("x (m, towards yellow)").y_desc("y (m)").draw()?;
        draw_lines(&mut chart, self.field)?;
        for (i, label) in (0..self.data.roster.len()).map(|i| (i, self.data.robot_label(i))) {
            let team = self.data.team_index(self.data.roster[i].0);
            let colour = team_colour(team, i);
            let path: Vec<(f64, f64)> = samples.iter().filter_map(|s| s.robots.get(i).copied().flatten()).collect();
            chart
                .draw_series(LineSeries::new(path, colour.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3)));
        }
        let ball: Vec<(f64, f64)> = samples.iter().filter_map(|s| s.ball).collect();
        let orange = RGBColor(255, 152, 0);
        chart
            .draw_series(LineSeries::new(ball, orange.stroke_width(3)))?
            .label("ball")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], orange.stroke_width(3)));
        chart.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw()?;
        root.present()?;
        Ok(())
    }
}
