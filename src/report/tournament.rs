//! Across the games of a tournament: goal differences and coordination metrics per game.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use super::picture::{team_colour, write_both, DrawResult, Picture};
use crate::simulated_match::metrics::Metrics;
use crate::simulated_match::tournament::GameRecord;

/// One team in one game.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TeamSummary {
    pub team: u8,
    /// What the team played (strategy or configuration name).
    pub label: String,
    pub goals: u32,
    pub one_striker_fraction: f64,
    pub no_striker_max_seconds: f64,
    pub role_switches_per_robot_minute: f64,
    pub falls: u32,
}

/// One game of a tournament, as `csbp tournament --report` hands it to [`tournament`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GameSummary {
    /// e.g. "seed 7".
    pub name: String,
    pub home: TeamSummary,
    pub away: TeamSummary,
    pub playing_seconds: f64,
    pub invariant_violations: u32,
    /// The game's own report page, relative to the tournament page (`csbp tournament --report`).
    #[serde(default)]
    pub report: Option<String>,
}

impl GameSummary {
    /// From a game's metrics; `labels` name what each team played, `goals` its goals.
    pub fn from_metrics(name: &str, teams: [(u8, &str, u32); 2], metrics: &Metrics) -> GameSummary {
        let side = |(team, label, goals): (u8, &str, u32)| {
            let t = metrics.teams.iter().find(|t| t.team == team);
            TeamSummary {
                team,
                label: label.to_string(),
                goals,
                one_striker_fraction: t.map_or(0.0, |t| t.one_striker_fraction),
                no_striker_max_seconds: t.map_or(0.0, |t| t.no_striker_max_seconds),
                role_switches_per_robot_minute: t.map_or(0.0, |t| t.role_switches_per_robot_minute),
                falls: metrics.robots.iter().filter(|r| r.team == team).map(|r| r.falls).sum(),
            }
        };
        GameSummary {
            name: name.to_string(),
            home: side(teams[0]),
            away: side(teams[1]),
            playing_seconds: metrics.playing_seconds,
            invariant_violations: metrics.invariant_violations,
            report: None,
        }
    }

    /// From a tournament's record of one game.
    pub fn from_record(record: &GameRecord) -> GameSummary {
        let [(home, home_label, home_goals), (away, away_label, away_goals)] = &record.teams;
        let mut summary = GameSummary::from_metrics(
            &format!("seed {}", record.seed),
            [(*home, home_label, *home_goals), (*away, away_label, *away_goals)],
            &record.metrics,
        );
        summary.report = record.report.clone();
        summary
    }

    /// Home goals minus away goals.
    pub fn goal_difference(&self) -> i64 {
        i64::from(self.home.goals) - i64::from(self.away.goals)
    }
}

struct TournamentPicture<'a> {
    games: &'a [GameSummary],
}

impl Picture for TournamentPicture<'_> {
    fn size(&self) -> (u32, u32) {
        (1200, 1000)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let (upper, lower) = root.split_vertically(480);
        let n = self.games.len().max(1) as f64;
        let home = self.games.first().map_or("home".to_string(), |g| g.home.label.clone());
        let away = self.games.first().map_or("away".to_string(), |g| g.away.label.clone());
        let widest = self.games.iter().map(|g| g.goal_difference().abs()).max().unwrap_or(0).max(1) as f64 + 0.5;
        let mean = self.games.iter().map(|g| g.goal_difference() as f64).sum::<f64>() / n;
        let mut chart = ChartBuilder::on(&upper)
            .caption(format!("Goal difference per game ({home} − {away}), mean {mean:+.2}"), ("sans-serif", 22))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..n, -widest..widest)?;
        chart.configure_mesh().x_desc("game").y_desc("goals").x_labels(self.games.len().clamp(1, 20)).draw()?;
        chart.draw_series(self.games.iter().enumerate().map(|(i, g)| {
            let d = g.goal_difference() as f64;
            let colour = if d >= 0.0 { team_colour(0, 0) } else { team_colour(1, 0) };
            Rectangle::new([(i as f64 + 0.15, 0.0), (i as f64 + 0.85, d)], colour.filled())
        }))?;
        chart.draw_series(std::iter::once(PathElement::new(vec![(0.0, mean), (n, mean)], BLACK.stroke_width(2))))?;

        let most_falls = self.games.iter().map(|g| g.home.falls.max(g.away.falls)).max().unwrap_or(0).max(1) as f64;
        let mut metrics = ChartBuilder::on(&lower)
            .caption(
                "Coordination per game (share of PLAYING time with exactly one striker; falls / most falls)",
                ("sans-serif", 18),
            )
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..n, 0.0..1.05)?;
        metrics.configure_mesh().x_desc("game").y_desc("fraction").draw()?;
        let centre = |i: usize| i as f64 + 0.5;
        type Pick = fn(&GameSummary) -> f64;
        let lines: [(String, RGBColor, Pick); 4] = [
            (format!("{home}: one striker"), team_colour(0, 0), |g| g.home.one_striker_fraction),
            (format!("{away}: one striker"), team_colour(1, 0), |g| g.away.one_striker_fraction),
            (format!("{home}: falls"), team_colour(0, 1), |g| f64::from(g.home.falls)),
            (format!("{away}: falls"), team_colour(1, 1), |g| f64::from(g.away.falls)),
        ];
        for (k, (label, colour, pick)) in lines.into_iter().enumerate() {
            let scale = if k >= 2 { most_falls } else { 1.0 };
            let points: Vec<(f64, f64)> =
                self.games.iter().enumerate().map(|(i, g)| (centre(i), pick(g) / scale)).collect();
            metrics
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3)));
            metrics.draw_series(points.into_iter().map(|p| Circle::new(p, 4, colour.filled())))?;
        }
        metrics.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK).draw()?;
        root.present()?;
        Ok(())
    }
}

/// Writes `dir/tournament.html` (the page linking the games' reports), `dir/tournament.png` and
/// `.svg` (goal differences and metrics per game) and `dir/tournament.json` (the summaries);
/// returns the paths, the page first.
pub fn tournament(games: &[GameSummary], dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", dir.display()))?;
    let page = dir.join("tournament.html");
    std::fs::write(&page, super::html::tournament::tournament_page(games))
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", page.display()))?;
    let mut files = vec![page];
    files.extend(write_both(dir, "tournament", &TournamentPicture { games })?);
    let json = dir.join("tournament.json");
    std::fs::write(&json, serde_json::to_string_pretty(games)?)
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", json.display()))?;
    files.push(json);
    Ok(files)
}
