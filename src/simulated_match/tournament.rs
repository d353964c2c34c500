//! Tournaments: N seeded matches of the same two teams, spread over the machine's cores (each
//! match on its own thread with its own paused-clock arbiter, so each stays deterministic),
//! summarised with the mean goal difference and its 95 % confidence interval.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use serde::Serialize;

use super::metrics::Metrics;
use super::play::{play, MatchOutcome, MatchSetup};

/// One game of a tournament, as the summary keeps it.
#[derive(Debug, Clone, Serialize)]
pub struct GameLine {
    pub seed: u64,
    pub home_goals: u8,
    pub away_goals: u8,
    pub goal_difference: i32,
    /// The home team's coordination numbers.
    pub one_striker_fraction: f64,
    pub no_striker_max_seconds: f64,
    pub role_switches_per_robot_minute: f64,
    pub down_max_seconds: f64,
    pub invariant_violations: u64,
    pub sim_seconds: f64,
    pub wall_seconds: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct TournamentSummary {
    pub home: String,
    pub away: String,
    pub games: usize,
    pub mean_goal_difference: f64,
    /// 95 % confidence interval of the mean goal difference (Student's t).
    pub goal_difference_ci95: (f64, f64),
    pub wins: usize,
    pub draws: usize,
    pub losses: usize,
    pub mean_one_striker_fraction: f64,
    pub mean_role_switches_per_robot_minute: f64,
    pub max_no_striker_seconds: f64,
    pub max_down_seconds: f64,
    pub invariant_violations: u64,
    pub wall_seconds: f64,
    pub lines: Vec<GameLine>,
    /// Per game, what a report of the tournament is drawn from.
    #[serde(skip)]
    pub records: Vec<GameRecord>,
}

/// One game of a tournament as its report needs it: the seed, each team's number, label and
/// goals, and the game's metrics.
#[derive(Debug, Clone)]
pub struct GameRecord {
    pub seed: u64,
    /// (team number, what the team played, goals), home first.
    pub teams: [(u8, String, u32); 2],
    pub metrics: Metrics,
    /// The link of the game's own report page, when the tournament wrote one.
    pub report: Option<String>,
}

/// Called in the game's thread right after each game with its outcome (the event log in it):
/// writes the game's report and returns its link for the tournament page (`csbp tournament
/// --report`). The events are dropped afterwards.
pub type GameReport<'a> = &'a (dyn Fn(&MatchOutcome) -> anyhow::Result<String> + Sync);

/// Plays `games` matches with seeds `first_seed ..`, `threads` at a time; `progress` is called
/// after each game with (done, total).
pub fn run(
    setup: &MatchSetup,
    games: usize,
    first_seed: u64,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> anyhow::Result<TournamentSummary> {
    run_reported(setup, games, first_seed, threads, progress, None)
}

/// [`run`], with `report` called after each game (see [`GameReport`]).
pub fn run_reported(
    setup: &MatchSetup,
    games: usize,
    first_seed: u64,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
    report: Option<GameReport<'_>>,
) -> anyhow::Result<TournamentSummary> {
    anyhow::ensure!(games > 0, "a tournament needs at least one game");
    let started = std::time::Instant::now();
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    type Played = anyhow::Result<(MatchOutcome, Option<String>)>;
    let results: Mutex<Vec<Option<Played>>> = Mutex::new((0..games).map(|_| None).collect());
    let game_threads = threads.clamp(1, games);
    std::thread::scope(|scope| {
        for _ in 0..game_threads {
            scope.spawn(|| loop {
                let game = next.fetch_add(1, Ordering::Relaxed);
                if game >= games {
                    break;
                }
                let mut game_setup = setup.clone();
                game_setup.seed = first_seed + game as u64;
                game_setup.keep_events |= report.is_some();
                if game_threads > 1 {
                    // The games already share the cores: each renders its frames on one.
                    game_setup.sim.render.threads = 1;
                }
                let outcome = play(&game_setup).and_then(|mut outcome| {
                    let link = report.map(|report| report(&outcome)).transpose()?;
                    outcome.events = None;
                    Ok((outcome, link))
                });
                if let Ok(mut slots) = results.lock() {
                    slots[game] = Some(outcome);
                }
                progress(done.fetch_add(1, Ordering::Relaxed) + 1, games);
            });
        }
    });
    let slots = results.into_inner().map_err(|_| anyhow::anyhow!("a game thread panicked"))?;
    let mut lines = Vec::with_capacity(games);
    let mut records = Vec::with_capacity(games);
    let numbers = [setup.home.team().number, setup.away.team().number];
    for (game, slot) in slots.into_iter().enumerate() {
        let (outcome, link) = slot.ok_or_else(|| anyhow::anyhow!("game {game} did not run"))??;
        lines.push(line(&outcome));
        let (home_goals, away_goals) = outcome.result.score;
        records.push(GameRecord {
            seed: outcome.result.seed,
            teams: [
                (numbers[0], outcome.home.clone(), u32::from(home_goals)),
                (numbers[1], outcome.away.clone(), u32::from(away_goals)),
            ],
            metrics: outcome.metrics.clone(),
            report: link,
        });
    }
    let mut summary = summarise(
        setup.home.team().name.clone(),
        setup.away.team().name.clone(),
        lines,
        started.elapsed().as_secs_f64(),
    );
    summary.records = records;
    Ok(summary)
}

fn line(outcome: &MatchOutcome) -> GameLine {
    let r = &outcome.result;
    let home_number = outcome.metrics.teams.first().map(|t| t.team);
    let home = outcome.metrics.teams.iter().find(|t| Some(t.team) == home_number);
    GameLine {
        seed: r.seed,
        home_goals: r.score.0,
        away_goals: r.score.1,
        goal_difference: i32::from(r.score.0) - i32::from(r.score.1),
        one_striker_fraction: home.map_or(0.0, |t| t.one_striker_fraction),
        no_striker_max_seconds: home.map_or(0.0, |t| t.no_striker_max_seconds),
        role_switches_per_robot_minute: home.map_or(0.0, |t| t.role_switches_per_robot_minute),
        down_max_seconds: r.robots.iter().map(|b| b.down_max_seconds).fold(0.0, f64::max),
        invariant_violations: r.invariant_total,
        sim_seconds: r.sim_seconds,
        wall_seconds: outcome.wall_seconds,
    }
}

/// Two-sided 97.5 % quantile of Student's t with `df` degrees of freedom.
fn t_quantile(df: usize) -> f64 {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
        2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042,
    ];
    match df {
        0 => f64::INFINITY,
        d if d <= TABLE.len() => TABLE[d - 1],
        _ => 1.96,
    }
}

pub fn summarise(home: String, away: String, lines: Vec<GameLine>, wall_seconds: f64) -> TournamentSummary {
    let n = lines.len();
    let nf = n as f64;
    let diffs: Vec<f64> = lines.iter().map(|l| f64::from(l.goal_difference)).collect();
    let mean = diffs.iter().sum::<f64>() / nf;
    let variance = if n > 1 { diffs.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (nf - 1.0) } else { 0.0 };
    let half_width = if n > 1 { t_quantile(n - 1) * (variance / nf).sqrt() } else { f64::INFINITY };
    let mean_of = |f: fn(&GameLine) -> f64| lines.iter().map(f).sum::<f64>() / nf;
    TournamentSummary {
        home,
        away,
        games: n,
        mean_goal_difference: mean,
        goal_difference_ci95: (mean - half_width, mean + half_width),
        wins: lines.iter().filter(|l| l.goal_difference > 0).count(),
        draws: lines.iter().filter(|l| l.goal_difference == 0).count(),
        losses: lines.iter().filter(|l| l.goal_difference < 0).count(),
        mean_one_striker_fraction: mean_of(|l| l.one_striker_fraction),
        mean_role_switches_per_robot_minute: mean_of(|l| l.role_switches_per_robot_minute),
        max_no_striker_seconds: lines.iter().map(|l| l.no_striker_max_seconds).fold(0.0, f64::max),
        max_down_seconds: lines.iter().map(|l| l.down_max_seconds).fold(0.0, f64::max),
        invariant_violations: lines.iter().map(|l| l.invariant_violations).sum(),
        wall_seconds,
        lines,
        records: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn game(diff: i32) -> GameLine {
        GameLine {
            seed: 0,
            home_goals: diff.max(0) as u8,
            away_goals: (-diff).max(0) as u8,
            goal_difference: diff,
            one_striker_fraction: 1.0,
            no_striker_max_seconds: 0.0,
            role_switches_per_robot_minute: 0.5,
            down_max_seconds: 1.0,
            invariant_violations: 0,
            sim_seconds: 1.0,
            wall_seconds: 1.0,
        }
    }

    #[test]
    fn the_confidence_interval_uses_students_t() {
        let s = summarise("a".into(), "b".into(), vec![game(1), game(3), game(2), game(2)], 1.0);
        assert!((s.mean_goal_difference - 2.0).abs() < 1e-12);
        // sd = sqrt(2/3), se = sd/2, t(3) = 3.182
        let half = 3.182 * (2.0f64 / 3.0).sqrt() / 2.0;
        assert!((s.goal_difference_ci95.1 - (2.0 + half)).abs() < 1e-9);
        assert_eq!((s.wins, s.draws, s.losses), (4, 0, 0));
    }
}
