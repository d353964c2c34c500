//! Who played whom, how it ended, and what identifies the match (seed, log hash).

use super::svg::{clock, escape, team_colour};
use super::{section as wrap, Page};
use crate::report::hash::log_hash;
use crate::viewer::labels;
use crate::world::percepts::GoalColour;

pub fn section(page: &Page<'_>) -> anyhow::Result<String> {
    let data = page.data;
    let mut html = format!("<p class=\"score\">{}</p>", escape(&page.title()));
    html.push_str(
        "<table><tr><th>team</th><th class=\"text\">strategy</th><th class=\"text\">attacks (1st half)</th>\
         <th>goals</th></tr>",
    );
    for (k, &team) in data.teams.iter().enumerate() {
        let strategies: Vec<String> =
            data.strategies.get(k).map_or(Vec::new(), |list| list.iter().map(|&s| labels::strategy(s)).collect());
        let strategies = if strategies.is_empty() { "none recorded".to_string() } else { strategies.join(", then ") };
        let attacks = data.attacks.get(k).map_or("?", |a| goal_name(a[0]));
        html.push_str(&format!(
            r#"<tr><td><span class="swatch" style="background:{}"></span>{}</td><td class="text">{}</td><td class="text">{attacks}</td><td>{}</td></tr>"#,
            team_colour(k),
            escape(&page.team_label(k)),
            escape(&strategies),
            data.score(team)
        ));
    }
    html.push_str("</table><table>");
    let seed = page.info.seed.map_or("not recorded in the log".to_string(), |s| s.to_string());
    let rows = [
        ("seed", seed),
        ("match time", clock(data.end_ms.saturating_sub(data.start_ms))),
        ("PLAYING time", clock((data.metrics.playing_seconds * 1000.0) as u64)),
        ("events in the log", data.events.to_string()),
        ("invariant violations", data.metrics.invariant_violations.to_string()),
    ];
    for (name, value) in rows {
        html.push_str(&format!(r#"<tr><th>{name}</th><td class="text">{}</td></tr>"#, escape(&value)));
    }
    html.push_str(&format!(
        r#"<tr><th>log hash</th><td class="hash" id="log-hash">{}</td></tr></table>"#,
        log_hash(page.events)?
    ));
    Ok(wrap("header", "Who played, the result, and what reproduces this match.", &html))
}

pub fn goal_name(goal: GoalColour) -> &'static str {
    match goal {
        GoalColour::Yellow => "yellow goal (→, +x)",
        GoalColour::Blue => "blue goal (←, −x)",
    }
}
