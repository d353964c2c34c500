//! The tournament page (`tournament.html`): how the goal differences spread, and every game
//! sorted by goal difference with a link to its own report.

use super::svg::{escape, team_colour};
use super::{document, section_with};
use crate::report::GameSummary;

const WIDTH: f64 = 900.0;
const HEIGHT: f64 = 220.0;
const LEFT: f64 = 50.0;
const BOTTOM: f64 = 30.0;
/// Room above the tallest bar for its count.
const TOP: f64 = 24.0;

/// The page for `games` (in play order).
pub fn tournament_page(games: &[GameSummary]) -> String {
    let home = games.first().map_or("home".to_string(), |g| g.home.label.clone());
    let away = games.first().map_or("away".to_string(), |g| g.away.label.clone());
    let n = games.len().max(1) as f64;
    let mean = games.iter().map(|g| g.goal_difference() as f64).sum::<f64>() / n;
    let wins = games.iter().filter(|g| g.goal_difference() > 0).count();
    let draws = games.iter().filter(|g| g.goal_difference() == 0).count();
    let losses = games.len() - wins - draws;
    let mean_of = |pick: fn(&GameSummary) -> f64| games.iter().map(pick).sum::<f64>() / n;
    let mut body = format!(
        r#"<h1>Tournament: {} (home) vs {} (away)</h1><table id="tournament-summary"><tr><th>games</th><td>{}</td></tr><tr><th>mean goal difference (home − away)</th><td>{mean:+.2}</td></tr><tr><th>home wins / draws / losses</th><td>{wins} / {draws} / {losses}</td></tr><tr><th>exactly one striker, home / away</th><td>{:.1} % / {:.1} %</td></tr><tr><th>falls per game, home / away</th><td>{:.1} / {:.1}</td></tr></table>"#,
        escape(&home),
        escape(&away),
        games.len(),
        100.0 * mean_of(|g| g.home.one_striker_fraction),
        100.0 * mean_of(|g| g.away.one_striker_fraction),
        mean_of(|g| f64::from(g.home.falls)),
        mean_of(|g| f64::from(g.away.falls)),
    );
    body = section_with("summary", "Tournament", "How did the two teams do over all games?", &body);
    body.push_str(&section_with(
        "distribution",
        "Goal difference distribution",
        "How often did each goal difference (home − away) occur?",
        &distribution(games),
    ));
    body.push_str(&section_with(
        "games",
        "Games by goal difference",
        "Which games went best and worst for the home team? Open a game's report from its row.",
        &game_table(games),
    ));
    let nav = r##"<nav><a href="#summary">Tournament</a><a href="#distribution">Goal differences</a><a href="#games">Games</a></nav>"##;
    document(&format!("Tournament {home} vs {away}"), nav, &body)
}

fn distribution(games: &[GameSummary]) -> String {
    let differences: Vec<i64> = games.iter().map(GameSummary::goal_difference).collect();
    let low = differences.iter().copied().min().unwrap_or(0).min(0);
    let high = differences.iter().copied().max().unwrap_or(0).max(0);
    let values: Vec<i64> = (low..=high).collect();
    let count = |v: i64| differences.iter().filter(|&&d| d == v).count();
    let most = values.iter().map(|&v| count(v)).max().unwrap_or(0).max(1);
    let slot = (WIDTH - LEFT - 10.0) / values.len().max(1) as f64;
    let plot = HEIGHT - BOTTOM - TOP;
    let mut svg = format!(
        r#"<svg width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" role="img" aria-label="goal difference distribution">"#
    );
    for (k, &v) in values.iter().enumerate() {
        let n = count(v);
        let h = plot * n as f64 / most as f64;
        let x = LEFT + slot * k as f64;
        let colour = match v.signum() {
            1 => team_colour(0),
            -1 => team_colour(1),
            _ => "#757575",
        };
        svg.push_str(&format!(
            r#"<rect class="bar" x="{:.1}" y="{:.1}" width="{:.1}" height="{h:.1}" fill="{colour}"><title>{n} games with goal difference {v:+}</title></rect><text x="{:.1}" y="{:.1}" class="tick">{}</text>"#,
            x + slot * 0.15,
            TOP + plot - h,
            slot * 0.7,
            x + slot / 2.0,
            HEIGHT - BOTTOM + 16.0,
            if v == 0 { "0".to_string() } else { format!("{v:+}") }
        ));
        if n > 0 {
            svg.push_str(&format!(
                r#"<text x="{:.1}" y="{:.1}" class="tick">{n}</text>"#,
                x + slot / 2.0,
                TOP + plot - h - 4.0
            ));
        }
    }
    svg.push_str(&format!(
        r##"<line x1="{LEFT}" y1="{0:.1}" x2="{1:.1}" y2="{0:.1}" stroke="#999"/><text x="{2:.1}" y="{3:.1}" class="tick">goal difference (home − away); bar height: games</text></svg>"##,
        TOP + plot,
        WIDTH - 10.0,
        WIDTH / 2.0,
        HEIGHT - 2.0
    ));
    svg
}

fn game_table(games: &[GameSummary]) -> String {
    let mut order: Vec<&GameSummary> = games.iter().collect();
    order.sort_by_key(|g| std::cmp::Reverse(g.goal_difference()));
    let mut html = String::from(
        r#"<table id="game-table"><tr><th>game</th><th>score</th><th>goal difference</th><th>one striker home</th><th>one striker away</th><th>falls home</th><th>falls away</th><th class="text">report</th></tr>"#,
    );
    for g in order {
        let link =
            g.report.as_ref().map_or("–".to_string(), |href| format!(r#"<a href="{}">report</a>"#, escape(href)));
        html.push_str(&format!(
            r#"<tr><td>{}</td><td>{} : {}</td><td>{:+}</td><td>{:.1} %</td><td>{:.1} %</td><td>{}</td><td>{}</td><td class="text">{link}</td></tr>"#,
            escape(&g.name),
            g.home.goals,
            g.away.goals,
            g.goal_difference(),
            100.0 * g.home.one_striker_fraction,
            100.0 * g.away.one_striker_fraction,
            g.home.falls,
            g.away.falls,
        ));
    }
    html.push_str("</table>");
    html
}
