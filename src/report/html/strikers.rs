//! How many strikers each team had on the field during PLAYING (none, one, two or more) over the
//! match clock, and the coordination metrics as a table.

use super::svg::{clock, escape, team_colour};
use super::timeaxis::{TimeAxis, CHART_WIDTH as WIDTH};
use super::{section as wrap, Page};
use crate::report::strikers::{seconds_by_count, striker_spans, StrikerSpan};

const ROW: f64 = 30.0;
const TOP: f64 = 16.0;

/// Colours for no striker, exactly one, two or more.
pub const COUNT_COLOURS: [&str; 3] = ["#d50000", "#43a047", "#6a1b9a"];
const COUNT_NAMES: [&str; 3] = ["no striker", "one striker", "two or more"];

pub fn section(page: &Page<'_>) -> String {
    let data = page.data;
    let spans = striker_spans(page.events, &data.teams, data.end_ms);
    let axis = TimeAxis::new(data);
    let bottom = TOP + ROW * data.teams.len().max(1) as f64;
    let height = bottom + 24.0;
    let mut svg = format!(
        r#"<svg width="{WIDTH}" height="{height:.0}" viewBox="0 0 {WIDTH} {height:.0}" role="img" aria-label="strikers over time">"#
    );
    svg.push_str(&axis.not_playing(data, TOP, bottom));
    svg.push_str(&axis.ticks(TOP, bottom));
    for (k, team_spans) in spans.iter().enumerate() {
        let y = TOP + ROW * k as f64;
        svg.push_str(&format!(
            r#"<rect x="4" y="{:.1}" width="8" height="{:.1}" fill="{}"/><text x="18" y="{:.1}" class="label">{}</text>"#,
            y + 5.0,
            ROW - 10.0,
            team_colour(k),
            y + ROW / 2.0 + 4.0,
            escape(&page.team_label(k))
        ));
        for span in team_spans {
            svg.push_str(&band(&axis, span, y, data.start_ms));
        }
    }
    svg.push_str(&axis.half_time(data, TOP, bottom));
    svg.push_str("</svg>");
    let legend: Vec<String> = COUNT_COLOURS
        .iter()
        .zip(COUNT_NAMES)
        .map(|(colour, name)| format!(r#"<span class="swatch" style="background:{colour}"></span>{name}"#))
        .collect();
    let mut html = format!(r#"<p class="legend">{} (grey: not PLAYING)</p>{svg}"#, legend.join(""));
    html.push_str(&table(page, &spans));
    wrap(
        "strikers",
        "Did each team have exactly one striker on the field while the ball was in play? (a fallen striker does not count)",
        &html,
    )
}

fn band(axis: &TimeAxis, span: &StrikerSpan, y: f64, start_ms: u64) -> String {
    let (x0, x1) = (axis.x(span.start_ms), axis.x(span.end_ms));
    let k = span.strikers.min(2);
    format!(
        r#"<rect x="{x0:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}"><title>{} {}–{}</title></rect>"#,
        y + 5.0,
        (x1 - x0).max(0.5),
        ROW - 10.0,
        COUNT_COLOURS[k],
        if span.strikers > 2 { format!("{} strikers", span.strikers) } else { COUNT_NAMES[k].to_string() },
        clock(span.start_ms.saturating_sub(start_ms)),
        clock(span.end_ms.saturating_sub(start_ms))
    )
}

fn table(page: &Page<'_>, spans: &[Vec<StrikerSpan>]) -> String {
    let data = page.data;
    let mut html = String::from(
        r#"<table id="coordination"><tr><th>team</th><th>PLAYING</th><th>no striker</th><th>exactly one</th><th>two or more</th><th>longest without striker</th><th>role switches per robot-minute</th></tr>"#,
    );
    for (k, &team) in data.teams.iter().enumerate() {
        let seconds = spans.get(k).map_or([0.0; 3], |s| seconds_by_count(s));
        let total: f64 = seconds.iter().sum();
        let share = |s: f64| if total > 0.0 { format!("{:.1} %", 100.0 * s / total) } else { "–".into() };
        let metrics = data.metrics.teams.iter().find(|t| t.team == team);
        html.push_str(&format!(
            r#"<tr><td><span class="swatch" style="background:{}"></span>{}</td><td>{:.0} s</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>"#,
            team_colour(k),
            escape(&page.team_label(k)),
            total,
            share(seconds[0]),
            share(seconds[1]),
            share(seconds[2]),
            metrics.map_or("–".into(), |m| format!("{:.1} s", m.no_striker_max_seconds)),
            metrics.map_or("–".into(), |m| format!("{:.2}", m.role_switches_per_robot_minute)),
        ));
    }
    html.push_str("</table>");
    html
}
