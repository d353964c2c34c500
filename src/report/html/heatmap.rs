//! Where the ball was in each half, with the direction each team attacked: a count of ball
//! samples per cell, darker where the ball was more often.

use super::header::goal_name;
use super::svg::{escape, team_colour, FieldView};
use super::{section as wrap, Page};
use crate::world::percepts::GoalColour;

const PANEL_WIDTH: f64 = 540.0;
/// Room above and below the field for the attack arrows.
const ARROW_ROOM: f64 = 26.0;

pub fn section(page: &Page<'_>) -> String {
    let mut html = String::from(r#"<div class="panels">"#);
    for (half, first_half) in [(0, true), (1, false)] {
        html.push_str(&panel(page, half, first_half));
    }
    html.push_str("</div>");
    wrap(
        "heatmap",
        "Where was the ball while in play (PLAYING) in each half, and which way did each team attack? Darker cells: the ball was there more often.",
        &html,
    )
}

fn panel(page: &Page<'_>, half: usize, first_half: bool) -> String {
    let data = page.data;
    let view = FieldView::new(page.field, PANEL_WIDTH);
    let cell = page.settings.heat_map_cell_m;
    let (hx, hy) = (page.field.length / 2.0 + page.field.border, page.field.width / 2.0 + page.field.border);
    let columns = ((2.0 * hx) / cell).ceil().max(1.0) as usize;
    let rows = ((2.0 * hy) / cell).ceil().max(1.0) as usize;
    let mut counts = vec![0u32; columns * rows];
    let (mut total, mut yellow_half) = (0u32, 0u32);
    for (x, y) in data.samples.iter().filter(|s| s.first_half == first_half && s.playing).filter_map(|s| s.ball) {
        let (c, r) = (((x + hx) / cell).floor(), ((y + hy) / cell).floor());
        if c >= 0.0 && r >= 0.0 && (c as usize) < columns && (r as usize) < rows {
            if let Some(n) = counts.get_mut(r as usize * columns + c as usize) {
                *n += 1;
            }
        }
        total += 1;
        yellow_half += u32::from(x > 0.0);
    }
    let most = counts.iter().copied().max().unwrap_or(0).max(1);
    let height = view.height + 2.0 * ARROW_ROOM;
    let mut svg = format!(
        r#"<svg width="{PANEL_WIDTH}" height="{height:.0}" viewBox="0 0 {PANEL_WIDTH} {height:.0}" role="img" aria-label="ball heat map half {}"><g transform="translate(0,{ARROW_ROOM})">"#,
        half + 1
    );
    svg.push_str(&view.background());
    for (k, &n) in counts.iter().enumerate().filter(|(_, &n)| n > 0) {
        let (x0, y1) = (-hx + (k % columns) as f64 * cell, -hy + (k / columns) as f64 * cell);
        let (px, py) = view.px(x0, y1 + cell);
        let share = (f64::from(n) / f64::from(most)).sqrt();
        svg.push_str(&format!(
            r##"<rect x="{px:.1}" y="{py:.1}" width="{0:.1}" height="{0:.1}" fill="#b71c1c" fill-opacity="{1:.2}"><title>{n} samples</title></rect>"##,
            cell * view.scale,
            0.1 + 0.85 * share
        ));
    }
    svg.push_str("</g>");
    for (k, _) in data.teams.iter().enumerate() {
        let attacks = data.attacks.get(k).map_or(GoalColour::Yellow, |a| a[half]);
        let y = if k == 0 { ARROW_ROOM / 2.0 + 5.0 } else { height - ARROW_ROOM / 2.0 + 5.0 };
        let (from, to, anchor, text_x) = match attacks {
            GoalColour::Yellow => (PANEL_WIDTH * 0.62, PANEL_WIDTH * 0.92, "end", PANEL_WIDTH * 0.60),
            GoalColour::Blue => (PANEL_WIDTH * 0.38, PANEL_WIDTH * 0.08, "start", PANEL_WIDTH * 0.40),
        };
        let head = if to > from { -8.0 } else { 8.0 };
        svg.push_str(&format!(
            r#"<g class="attack" stroke="{colour}" fill="{colour}"><line x1="{from:.1}" y1="{ay:.1}" x2="{to:.1}" y2="{ay:.1}" stroke-width="3"/><path d="M{to:.1},{ay:.1}l{head},-5v10z"/></g><text x="{text_x:.1}" y="{y:.1}" text-anchor="{anchor}" class="label" fill="{colour}">{} attacks</text>"#,
            escape(&page.team_label(k)),
            colour = team_colour(k),
            ay = y - 4.0,
        ));
    }
    svg.push_str("</svg>");
    let caption = if total == 0 {
        "no ball positions in this half".to_string()
    } else {
        let yellow = 100.0 * f64::from(yellow_half) / f64::from(total);
        format!("{total} samples; ball in the yellow half {yellow:.0} %, in the blue half {:.0} %", 100.0 - yellow)
    };
    let attacks: Vec<String> = (0..data.teams.len())
        .map(|k| {
            let goal = data.attacks.get(k).map_or(GoalColour::Yellow, |a| a[half]);
            format!("{} attacks the {}", escape(&page.team_label(k)), goal_name(goal))
        })
        .collect();
    format!(
        r#"<div class="panel" id="heatmap-half{}" style="width:{PANEL_WIDTH}px"><h3>{} half</h3>{svg}<p class="legend">{}<br>{}</p></div>"#,
        half + 1,
        if first_half { "First" } else { "Second" },
        escape(&caption),
        attacks.join("; ")
    )
}
