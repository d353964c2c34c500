//! The match clock as a horizontal axis: pixels per millisecond, minute ticks, and the stretches
//! outside PLAYING shaded so the eye finds the halves.

use super::svg::clock;
use crate::report::MatchData;
use crate::world::GamePhase;

/// Where every time chart of the page puts its axis, so they line up one under another.
pub const LEFT: f64 = 150.0;
pub const WIDTH: f64 = 930.0;
/// Width of every time chart.
pub const CHART_WIDTH: f64 = 1100.0;

#[derive(Debug, Clone, Copy)]
pub struct TimeAxis {
    pub start_ms: u64,
    pub end_ms: u64,
    /// Pixel x of `start_ms`.
    pub left: f64,
    pub width: f64,
}

impl TimeAxis {
    pub fn new(data: &MatchData) -> TimeAxis {
        TimeAxis { start_ms: data.start_ms, end_ms: data.end_ms.max(data.start_ms + 1), left: LEFT, width: WIDTH }
    }

    /// A dashed line where the second half starts, labelled above `top`.
    pub fn half_time(&self, data: &MatchData, top: f64, bottom: f64) -> String {
        let Some(ms) = data.second_half_ms() else { return String::new() };
        let x = self.x(ms);
        format!(
            r##"<line x1="{x:.1}" y1="{:.1}" x2="{x:.1}" y2="{bottom:.1}" stroke="#424242" stroke-width="1.5" stroke-dasharray="5,3"/><text x="{:.1}" y="{:.1}" class="label">2nd half</text>"##,
            top - 2.0,
            x + 4.0,
            top + 10.0
        )
    }

    pub fn x(&self, ms: u64) -> f64 {
        let span = (self.end_ms - self.start_ms) as f64;
        self.left + self.width * (ms.clamp(self.start_ms, self.end_ms) - self.start_ms) as f64 / span
    }

    /// Tick lines and labels (mm:ss) from `top` to `bottom`, labels below `bottom`.
    pub fn ticks(&self, top: f64, bottom: f64) -> String {
        let span_s = (self.end_ms - self.start_ms) / 1000;
        let step_s = [10, 30, 60, 120, 300, 600].into_iter().find(|s| span_s / s <= 12).unwrap_or(1200);
        let mut svg = String::new();
        let mut t = 0;
        while t <= span_s {
            let x = self.x(self.start_ms + t * 1000);
            svg.push_str(&format!(
                r##"<line x1="{x:.1}" y1="{top:.1}" x2="{x:.1}" y2="{bottom:.1}" stroke="#ddd"/><text x="{x:.1}" y="{:.1}" class="tick">{}</text>"##,
                bottom + 14.0,
                clock(t * 1000)
            ));
            t += step_s;
        }
        svg
    }

    /// Grey bands over the stretches that are not PLAYING (kick-off preparation, half time).
    pub fn not_playing(&self, data: &MatchData, top: f64, bottom: f64) -> String {
        let mut svg = String::new();
        let mut since = Some(self.start_ms);
        let mut phases = data.phases.clone();
        phases.push((self.end_ms, GamePhase::Playing));
        for &(t, phase) in &phases {
            match (since, phase == GamePhase::Playing) {
                (Some(from), true) => {
                    if t > from {
                        svg.push_str(&format!(
                            r##"<rect x="{:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="#f0f0f0"><title>not PLAYING {}–{}</title></rect>"##,
                            self.x(from),
                            self.x(t) - self.x(from),
                            bottom - top,
                            clock(from.saturating_sub(self.start_ms)),
                            clock(t.saturating_sub(self.start_ms))
                        ));
                    }
                    since = None;
                }
                (None, false) => since = Some(t),
                _ => {}
            }
        }
        svg
    }
}
