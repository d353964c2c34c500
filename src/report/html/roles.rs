//! Which role each robot played over the match, with its falls (×) and stand-ups (▲).

use super::svg::{clock, escape, mark, team_colour, MarkShape};
use super::timeaxis::{TimeAxis, CHART_WIDTH as WIDTH};
use super::{section as wrap, Page};
use crate::report::roles::role_colour;
use crate::vocabulary::ids::RoleId;

const ROW: f64 = 28.0;
const TOP: f64 = 16.0;

fn hex(role: Option<RoleId>) -> String {
    let c = role_colour(role);
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

fn role_name(role: Option<RoleId>) -> String {
    role.map_or("no role".to_string(), |r| format!("{r:?}"))
}

pub fn section(page: &Page<'_>) -> String {
    let data = page.data;
    let axis = TimeAxis::new(data);
    let bottom = TOP + ROW * data.roster.len().max(1) as f64;
    let height = bottom + 24.0;
    let mut svg = format!(
        r#"<svg width="{WIDTH}" height="{height:.0}" viewBox="0 0 {WIDTH} {height:.0}" role="img" aria-label="role timeline">"#
    );
    svg.push_str(&axis.ticks(TOP, bottom));
    let mut seen: Vec<Option<RoleId>> = Vec::new();
    for (i, spans) in data.roles.iter().enumerate() {
        let y = TOP + ROW * i as f64;
        let team = data.roster.get(i).map_or(0, |r| r.0);
        svg.push_str(&format!(
            r#"<rect x="4" y="{:.1}" width="8" height="{:.1}" fill="{}"/><text x="18" y="{:.1}" class="label">{}</text>"#,
            y + 4.0,
            ROW - 8.0,
            team_colour(data.team_index(team)),
            y + ROW / 2.0 + 4.0,
            escape(&data.robot_label(i))
        ));
        for span in spans {
            if !seen.contains(&span.role) {
                seen.push(span.role);
            }
            let (x0, x1) = (axis.x(span.start_ms), axis.x(span.end_ms));
            svg.push_str(&format!(
                r#"<rect x="{x0:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}"><title>{} {}–{}</title></rect>"#,
                y + 4.0,
                (x1 - x0).max(0.5),
                ROW - 8.0,
                hex(span.role),
                role_name(span.role),
                clock(span.start_ms.saturating_sub(data.start_ms)),
                clock(span.end_ms.saturating_sub(data.start_ms))
            ));
        }
    }
    for &(i, t) in &data.falls {
        let y = TOP + ROW * i as f64 + ROW / 2.0;
        svg.push_str(&mark(
            MarkShape::Cross,
            axis.x(t),
            y,
            "#000",
            &format!("fall at {}", clock(t.saturating_sub(data.start_ms))),
        ));
    }
    for &(i, t) in &data.standups {
        let y = TOP + ROW * i as f64 + ROW / 2.0;
        let text = format!("stood up at {}", clock(t.saturating_sub(data.start_ms)));
        svg.push_str(&mark(MarkShape::Triangle, axis.x(t), y, "#1b5e20", &text));
    }
    svg.push_str(&axis.half_time(data, TOP, bottom));
    svg.push_str("</svg>");
    seen.sort_by_key(|r| r.map_or(usize::MAX, |r| r as usize));
    let legend: Vec<String> = seen
        .iter()
        .map(|&role| format!(r#"<span class="swatch" style="background:{}"></span>{}"#, hex(role), role_name(role)))
        .collect();
    let html = format!(
        r#"<p class="legend">{}<span style="margin-left:18px">× fall &nbsp; <span style="color:#1b5e20">▲</span> stand-up</span></p>{svg}"#,
        legend.join("")
    );
    wrap("roles", "Which role did each robot play when, and when did it fall and get up again?", &html)
}
