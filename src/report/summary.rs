//! The numbers of a match as plain text (`summary.txt`; the HTML page shows them as tables).

use super::data::MatchData;

pub struct Summary<'a> {
    pub data: &'a MatchData,
}

impl Summary<'_> {
    /// The lines of the page (also printed by `csbp report`).
    pub fn lines(&self) -> Vec<String> {
        let d = self.data;
        let m = &d.metrics;
        let mut lines = Vec::new();
        let score: Vec<String> = d.teams.iter().map(|&t| format!("team {t}: {}", d.score(t))).collect();
        lines.push(format!("Score  {}", score.join("   ")));
        lines.push(format!(
            "Match time {:.1} s, PLAYING {:.1} s, {} events, {} position samples",
            (d.end_ms - d.start_ms) as f64 / 1e3,
            m.playing_seconds,
            d.events,
            d.samples.len()
        ));
        lines.push(format!(
            "Falls {}, stand-ups {}, longest time down {:.1} s, invariant violations {}",
            m.falls, m.standups, m.down_max_seconds, m.invariant_violations
        ));
        lines.push(String::new());
        for t in &m.teams {
            lines.push(format!(
                "Team {}: one striker {:.1} % of PLAYING, longest without striker {:.1} s, {:.2} role switches per robot-minute",
                t.team,
                100.0 * t.one_striker_fraction,
                t.no_striker_max_seconds,
                t.role_switches_per_robot_minute
            ));
        }
        lines.push(String::new());
        lines.push("Robot          goals  falls  stand-ups  down max  switches  role seconds".into());
        for r in &m.robots {
            let roles: Vec<String> = r.role_seconds.iter().map(|(name, s)| format!("{name} {s:.0}")).collect();
            lines.push(format!(
                "team {:>2} #{}    {:>5}  {:>5}  {:>9}  {:>6.1} s  {:>8}  {}",
                r.team,
                r.id,
                r.goals,
                r.falls,
                r.standups,
                r.down_max_seconds,
                r.role_switches,
                roles.join(", ")
            ));
        }
        lines
    }
}
