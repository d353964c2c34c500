//! Ball and robot trajectories of one half, on the field to scale, broken where the referee
//! moved a robot or the ball (`super::tracks`): a placement is a mark, not a line.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::MatchData;
use super::data::Placed;
use super::field::{draw_lines, extent, height_for};
use super::picture::{team_colour, DrawResult, Picture};
use super::settings::ReportSettings;
use super::tracks::{MarkKind, Track};
use crate::viewer::hello::FieldGeometry;

pub struct Trajectories<'a> {
    pub data: &'a MatchData,
    pub field: &'a FieldGeometry,
    pub first_half: bool,
    pub settings: &'a ReportSettings,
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
        let orange = RGBColor(255, 152, 0);
        let objects = (0..self.data.roster.len()).map(Placed::Robot).chain(std::iter::once(Placed::Ball));
        for what in objects {
            let (label, colour, width) = match what {
                Placed::Robot(i) => {
                    let team = self.data.roster.get(i).map_or(0, |r| r.0);
                    (self.data.robot_label(i), team_colour(self.data.team_index(team), i), 2)
                }
                Placed::Ball => ("ball".to_string(), orange, 3),
            };
            let track = Track::of(self.data, what, self.first_half, self.settings);
            for (k, segment) in track.segments.iter().enumerate() {
                let path: Vec<(f64, f64)> = segment.iter().map(|p| (p.x, p.y)).collect();
                let series = chart.draw_series(LineSeries::new(path, colour.stroke_width(width)))?;
                if k == 0 {
                    series
                        .label(label.clone())
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3)));
                }
            }
            let placed = track.marks.iter().filter(|m| !matches!(m.kind, MarkKind::Start | MarkKind::End));
            chart.draw_series(placed.map(|m| Circle::new((m.at.x, m.at.y), 5, colour.stroke_width(2))))?;
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw()?;
        root.present()?;
        Ok(())
    }
}
