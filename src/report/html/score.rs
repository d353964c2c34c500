//! When the goals fell: each team's score as a step line over the match clock, and the goals as
//! a list.

use super::svg::{clock, escape, team_colour};
use super::timeaxis::{TimeAxis, CHART_WIDTH as WIDTH, LEFT};
use super::{section as wrap, Page};

const TOP: f64 = 16.0;
const PLOT_HEIGHT: f64 = 150.0;

pub fn section(page: &Page<'_>) -> String {
    let data = page.data;
    let axis = TimeAxis::new(data);
    let most = data.teams.iter().map(|&t| data.score(t)).max().unwrap_or(0).max(1);
    let y = |goals: usize| TOP + PLOT_HEIGHT - PLOT_HEIGHT * goals as f64 / most as f64;
    let bottom = TOP + PLOT_HEIGHT;
    let mut svg = format!(
        r#"<svg width="{WIDTH}" height="{:.0}" viewBox="0 0 {WIDTH} {:.0}" role="img" aria-label="score over time">"#,
        bottom + 36.0,
        bottom + 36.0
    );
    svg.push_str(&axis.not_playing(data, TOP, bottom));
    svg.push_str(&axis.ticks(TOP, bottom));
    svg.push_str(&axis.half_time(data, TOP, bottom));
    for goals in 0..=most {
        svg.push_str(&format!(
            r##"<line x1="{LEFT}" y1="{0:.1}" x2="{1:.1}" y2="{0:.1}" stroke="#eee"/><text x="{2:.1}" y="{3:.1}" text-anchor="end">{goals}</text>"##,
            y(goals),
            axis.x(data.end_ms),
            LEFT - 6.0,
            y(goals) + 4.0
        ));
    }
    for (k, &team) in data.teams.iter().enumerate() {
        let colour = team_colour(k);
        let mut points = vec![(axis.x(data.start_ms), y(0))];
        let mut score = 0;
        for goal in data.goals.iter().filter(|g| g.team == team) {
            points.push((axis.x(goal.time_ms), y(score)));
            score += 1;
            points.push((axis.x(goal.time_ms), y(score)));
        }
        points.push((axis.x(data.end_ms), y(score)));
        let path: Vec<String> = points.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
        // The second team's line a little lower so equal scores stay visible.
        svg.push_str(&format!(
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="3" transform="translate(0,{})"/>"#,
            path.join(" "),
            k as f64 * 2.5
        ));
        let mut score = 0;
        for goal in data.goals.iter().filter(|g| g.team == team) {
            score += 1;
            let (gx, gy) = (axis.x(goal.time_ms), y(score));
            svg.push_str(&format!(
                r#"<circle cx="{gx:.1}" cy="{gy:.1}" r="6" fill="{colour}"><title>{} goal {score} at {}{}</title></circle>"#,
                escape(&page.team_label(k)),
                clock(goal.time_ms.saturating_sub(data.start_ms)),
                scorer(goal.scorer)
            ));
        }
    }
    svg.push_str("</svg>");
    let mut html = legend(page);
    html.push_str(&svg);
    html.push_str(&goal_table(page));
    wrap("score", "When did the goals fall? (grey: not PLAYING — kick-off preparation, half time)", &html)
}

fn scorer(robot: u8) -> String {
    if robot == 0 {
        String::new()
    } else {
        format!(" by #{robot}")
    }
}

pub fn legend(page: &Page<'_>) -> String {
    let items: Vec<String> = (0..page.data.teams.len())
        .map(|k| {
            format!(
                r#"<span class="swatch" style="background:{}"></span>{}"#,
                team_colour(k),
                escape(&page.team_label(k))
            )
        })
        .collect();
    format!(r#"<p class="legend">{}</p>"#, items.join(""))
}

/// Every goal in order, in columns: time, scorer, score after it.
fn goal_table(page: &Page<'_>) -> String {
    let data = page.data;
    if data.goals.is_empty() {
        return r#"<p class="empty">No goals.</p>"#.into();
    }
    let mut html = String::from(r#"<ol id="goal-list" class="goals">"#);
    let mut tally = vec![0usize; data.teams.len()];
    for goal in &data.goals {
        let k = data.team_index(goal.team);
        if let Some(n) = tally.get_mut(k) {
            *n += 1;
        }
        let score: Vec<String> = tally.iter().map(|n| n.to_string()).collect();
        html.push_str(&format!(
            r#"<li><span class="swatch" style="background:{}"></span><b>{}</b> {}{} → {}</li>"#,
            team_colour(k),
            clock(goal.time_ms.saturating_sub(data.start_ms)),
            escape(&page.team_label(k)),
            scorer(goal.scorer),
            score.join(" : ")
        ));
    }
    html.push_str("</ol>");
    html
}
