//! A role timeline per robot: coloured spans of its role over match time, falls (red crosses)
//! and stand-ups (green triangles) marked on its row.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::MatchData;
use super::picture::{DrawResult, Picture};
use crate::vocabulary::ids::RoleId;

pub struct RoleTimeline<'a> {
    pub data: &'a MatchData,
}

/// Colour of a role (None: no role running).
pub fn role_colour(role: Option<RoleId>) -> RGBColor {
    // match table: role → colour.
    match role {
        Some(RoleId::Striker) => RGBColor(229, 57, 53),
        Some(RoleId::Wing) => RGBColor(251, 140, 0),
        Some(RoleId::Supporter) => RGBColor(67, 160, 71),
        Some(RoleId::Goalkeeper) => RGBColor(142, 36, 170),
        Some(RoleId::KickOffPosition) => RGBColor(100, 181, 246),
        Some(RoleId::Inactive) => RGBColor(189, 189, 189),
        Some(RoleId::Benched) => RGBColor(33, 33, 33),
        Some(RoleId::Chaser) => RGBColor(141, 110, 99),
        Some(RoleId::Defender) => RGBColor(0, 137, 123),
        None => RGBColor(245, 245, 245),
    }
}

const ROLES: [Option<RoleId>; 10] = [
    Some(RoleId::Striker),
    Some(RoleId::Wing),
    Some(RoleId::Supporter),
    Some(RoleId::Goalkeeper),
    Some(RoleId::KickOffPosition),
    Some(RoleId::Inactive),
    Some(RoleId::Benched),
    Some(RoleId::Chaser),
    Some(RoleId::Defender),
    None,
];

impl Picture for RoleTimeline<'_> {
    fn size(&self) -> (u32, u32) {
        (1200, 160 + 60 * self.data.roster.len().max(1) as u32)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let rows = self.data.roster.len().max(1) as f64;
        let (t0, t1) = (
            self.data.start_ms as f64 / 1e3,
            (self.data.end_ms as f64 / 1e3).max(self.data.start_ms as f64 / 1e3 + 1.0),
        );
        let labels: Vec<String> = (0..self.data.roster.len()).map(|i| self.data.robot_label(i)).collect();
        let mut chart = ChartBuilder::on(root)
            .caption("Roles per robot (× fall, ▲ stand-up)", ("sans-serif", 22))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(110)
            .build_cartesian_2d(t0..t1, 0.0..rows)?;
        chart
            .configure_mesh()
            .disable_y_mesh()
            .y_labels(labels.len().max(1) * 2 + 1)
            .y_label_formatter(&|v| {
                let row = v - 0.5;
                if (row - row.round()).abs() < 1e-6 && row >= 0.0 {
                    labels.get(row.round() as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .x_desc("match time (s)")
            .draw()?;
        for (i, spans) in self.data.roles.iter().enumerate() {
            let (y0, y1) = (i as f64 + 0.15, i as f64 + 0.85);
            chart.draw_series(spans.iter().map(|s| {
                Rectangle::new(
                    [(s.start_ms as f64 / 1e3, y0), (s.end_ms as f64 / 1e3, y1)],
                    role_colour(s.role).filled(),
                )
            }))?;
        }
        let red = RGBColor(211, 47, 47);
        let green = RGBColor(27, 94, 32);
        chart.draw_series(
            self.data.falls.iter().map(|&(i, t)| Cross::new((t as f64 / 1e3, i as f64 + 0.5), 7, red.stroke_width(3))),
        )?;
        chart.draw_series(
            self.data
                .standups
                .iter()
                .map(|&(i, t)| TriangleMarker::new((t as f64 / 1e3, i as f64 + 0.5), 7, green.filled())),
        )?;
        for role in ROLES {
            let colour = role_colour(role);
            let name = role.map_or("no role".to_string(), |r| format!("{r:?}"));
            chart
                .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
                .label(name)
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled()));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
        Ok(())
    }
}
