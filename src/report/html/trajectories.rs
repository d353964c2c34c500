//! One small field per robot and one for the ball, per half: the path coloured by time (early
//! dark blue, late orange), broken wherever the referee moved it or it jumped; the break shows
//! as marks (× taken off or out, ◯ put back or placed, ◇ jumped), never as a line.

use super::svg::{clock, escape, mark, team_colour, FieldView, MarkShape, TIME_COLOURS};
use super::{section as wrap, Page};
use crate::report::data::Placed;
use crate::report::tracks::{MarkKind, Track, TrackPoint};

const PANEL_WIDTH: f64 = 360.0;

pub fn section(page: &Page<'_>) -> String {
    let data = page.data;
    let mut html = String::new();
    for first_half in [true, false] {
        let times: Vec<u64> = data.samples.iter().filter(|s| s.first_half == first_half).map(|s| s.time_ms).collect();
        let (Some(&t0), Some(&t1)) = (times.first(), times.last()) else {
            html.push_str(&format!(
                r#"<h3>{} half</h3><p class="empty">No position samples.</p>"#,
                if first_half { "First" } else { "Second" }
            ));
            continue;
        };
        let buckets = Buckets { start_ms: t0, end_ms: t1.max(t0 + 1) };
        html.push_str(&format!(
            r#"<h3>{} half ({}–{})</h3>{}<div class="panels" id="trajectories-half{}">"#,
            if first_half { "First" } else { "Second" },
            clock(t0 - data.start_ms),
            clock(t1 - data.start_ms),
            buckets.legend(data.start_ms),
            if first_half { 1 } else { 2 }
        ));
        let objects = (0..data.roster.len()).map(Placed::Robot).chain(std::iter::once(Placed::Ball));
        for what in objects {
            let track = Track::of(data, what, first_half, page.settings);
            html.push_str(&panel(page, &track, &buckets));
        }
        html.push_str("</div>");
    }
    html.push_str(&mark_legend());
    wrap(
        "trajectories",
        "Where did each robot go, and where did the ball go, while the ball was in play? One field per robot and one for the ball, per half (walks to the kick-off positions left out).",
        &html,
    )
}

/// The half cut into equal time slices, one colour each.
struct Buckets {
    start_ms: u64,
    end_ms: u64,
}

impl Buckets {
    fn of(&self, ms: u64) -> usize {
        let span = (self.end_ms - self.start_ms) as f64;
        let f = (ms.saturating_sub(self.start_ms)) as f64 / span;
        ((f * TIME_COLOURS.len() as f64) as usize).min(TIME_COLOURS.len() - 1)
    }

    fn legend(&self, match_start_ms: u64) -> String {
        let n = TIME_COLOURS.len() as u64;
        let span = self.end_ms - self.start_ms;
        let items: Vec<String> = TIME_COLOURS
            .iter()
            .enumerate()
            .map(|(k, colour)| {
                let from = self.start_ms + span * k as u64 / n - match_start_ms;
                let to = self.start_ms + span * (k as u64 + 1) / n - match_start_ms;
                format!(r#"<span class="swatch" style="background:{colour}"></span>{}–{}"#, clock(from), clock(to))
            })
            .collect();
        format!(r#"<p class="legend">time: {}</p>"#, items.join(""))
    }
}

fn panel(page: &Page<'_>, track: &Track, buckets: &Buckets) -> String {
    let data = page.data;
    let view = FieldView::new(page.field, PANEL_WIDTH);
    let (title, swatch) = match track.what {
        Placed::Robot(i) => {
            let team = data.roster.get(i).map_or(0, |r| r.0);
            (data.robot_label(i), team_colour(data.team_index(team)))
        }
        Placed::Ball => ("ball".to_string(), "#ff9800"),
    };
    let mut svg = format!(
        r#"<svg width="{PANEL_WIDTH}" height="{0:.0}" viewBox="0 0 {PANEL_WIDTH} {0:.0}" role="img" aria-label="trajectory {1}">"#,
        view.height,
        escape(&title)
    );
    svg.push_str(&view.background());
    let mut metres = 0.0;
    for segment in &track.segments {
        metres += segment.windows(2).map(|w| (w[0].x - w[1].x).hypot(w[0].y - w[1].y)).sum::<f64>();
        svg.push_str(&segment_svg(&view, segment, buckets));
    }
    for m in &track.marks {
        let (x, y) = view.px(m.at.x, m.at.y);
        let (shape, colour, text) = match m.kind {
            MarkKind::Start => (MarkShape::Dot, "#000", "start"),
            MarkKind::End => (MarkShape::Square, "#000", "end"),
            MarkKind::Removed => (MarkShape::Cross, "#d50000", "taken off (penalised)"),
            MarkKind::Returned => (MarkShape::Ring, "#00897b", "put back"),
            MarkKind::BallOut => (MarkShape::Cross, "#d50000", "ball out (last sample before)"),
            MarkKind::BallPlaced => (MarkShape::Ring, "#00897b", "ball placed"),
            MarkKind::Jump => (MarkShape::Diamond, "#6d4c41", "moved by hand (jump)"),
        };
        svg.push_str(&mark(shape, x, y, colour, &format!("{text} at {}", clock(m.at.time_ms - data.start_ms))));
    }
    svg.push_str("</svg>");
    let breaks = track.marks.iter().filter(|m| !matches!(m.kind, MarkKind::Start | MarkKind::End)).count();
    format!(
        r#"<div class="panel trajectory"><h3><span class="swatch" style="background:{swatch}"></span>{}</h3>{svg}<p class="legend">{metres:.0} m covered, {breaks} placements</p></div>"#,
        escape(&title)
    )
}

/// A segment as polylines, one per time slice, each starting where the previous ended.
fn segment_svg(view: &FieldView, segment: &[TrackPoint], buckets: &Buckets) -> String {
    let mut svg = String::new();
    if let [only] = segment {
        let (x, y) = view.px(only.x, only.y);
        return format!(r#"<circle cx="{x:.1}" cy="{y:.1}" r="2" fill="{}"/>"#, TIME_COLOURS[buckets.of(only.time_ms)]);
    }
    let mut run: Vec<String> = Vec::new();
    let mut bucket = segment.first().map_or(0, |p| buckets.of(p.time_ms));
    for point in segment {
        let (x, y) = view.px(point.x, point.y);
        let now = buckets.of(point.time_ms);
        run.push(format!("{x:.1},{y:.1}"));
        if now != bucket {
            svg.push_str(&polyline(&run, TIME_COLOURS[bucket]));
            run = vec![format!("{x:.1},{y:.1}")];
            bucket = now;
        }
    }
    if run.len() > 1 {
        svg.push_str(&polyline(&run, TIME_COLOURS[bucket]));
    }
    svg
}

fn polyline(points: &[String], colour: &str) -> String {
    format!(
        r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="1.6" stroke-linejoin="round" stroke-opacity="0.9"/>"#,
        points.join(" ")
    )
}

fn mark_legend() -> String {
    let item = |shape, colour, text: &str| {
        format!(
            r#"<svg width="16" height="16" style="display:inline;vertical-align:-3px">{}</svg> {text} "#,
            mark(shape, 8.0, 8.0, colour, text)
        )
    };
    format!(
        r#"<p class="legend">{}{}{}{}{}</p>"#,
        item(MarkShape::Dot, "#000", "start of the half"),
        item(MarkShape::Square, "#000", "end"),
        item(MarkShape::Cross, "#d50000", "taken off the field / ball out"),
        item(MarkShape::Ring, "#00897b", "put back / ball placed"),
        item(MarkShape::Diamond, "#6d4c41", "jumped (moved by hand)")
    )
}
