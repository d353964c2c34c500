//! One line per robot: goals, falls, stand-ups, longest time down, role switches and the seconds
//! of PLAYING time in each role.

use super::svg::{escape, team_colour};
use super::{section as wrap, Page};

pub fn section(page: &Page<'_>) -> String {
    let data = page.data;
    let mut html = String::from(
        r#"<table id="robot-table"><tr><th>robot</th><th>goals</th><th>falls</th><th>stand-ups</th><th>longest down</th><th>role switches</th><th class="text">seconds in each role (PLAYING)</th></tr>"#,
    );
    for robot in &data.metrics.robots {
        let k = data.team_index(robot.team);
        let mut roles: Vec<(&String, &f64)> = robot.role_seconds.iter().filter(|(_, &s)| s >= 0.5).collect();
        roles.sort_by(|a, b| b.1.total_cmp(a.1).then(a.0.cmp(b.0)));
        let roles: Vec<String> = roles.iter().map(|(name, s)| format!("{} {s:.0}", escape(name))).collect();
        html.push_str(&format!(
            r#"<tr><td><span class="swatch" style="background:{}"></span>team {} #{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1} s</td><td>{}</td><td class="text">{}</td></tr>"#,
            team_colour(k),
            robot.team,
            robot.id,
            robot.goals,
            robot.falls,
            robot.standups,
            robot.down_max_seconds,
            robot.role_switches,
            if roles.is_empty() { "–".to_string() } else { roles.join(", ") }
        ));
    }
    html.push_str("</table>");
    wrap("robots", "What did each robot do: goals, falls, how long it stayed down, how often it changed roles?", &html)
}
