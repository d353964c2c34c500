//! `csbp tournament`: N seeded matches in parallel across the cores.

use std::io::Write;
use std::path::PathBuf;

use crate::simulated_match::match_args::MatchArgs;
use crate::simulated_match::tournament;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub game: MatchArgs,
    /// How many games.
    #[arg(long, default_value_t = 20)]
    pub games: usize,
    /// Worker threads (default: the machine's cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Also write reports into this directory: each game's own report (`seed-N/report.html`)
    /// and the tournament page linking them (`tournament.html`: goal-difference distribution,
    /// the games sorted by goal difference), plus tournament.png, .svg and .json.
    #[arg(long)]
    pub report: Option<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let match_setup = args.game.build(None)?;
    let threads = args.threads.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let progress = |done: usize, total: usize| {
        let width = 30;
        let filled = done * width / total.max(1);
        eprint!("\r[{}{}] {done}/{total} games", "#".repeat(filled), "-".repeat(width - filled));
        if done == total {
            eprintln!();
        }
        let _ = std::io::stderr().flush();
    };
    let game_report = |outcome: &crate::simulated_match::play::MatchOutcome| -> anyhow::Result<String> {
        let (Some(dir), Some(events)) = (&args.report, &outcome.events) else {
            anyhow::bail!("seed {}: no event log to report on", outcome.result.seed);
        };
        let mut game_setup = match_setup.clone();
        game_setup.seed = outcome.result.seed;
        let folder = format!("seed-{}", outcome.result.seed);
        crate::report::from_setup::write_report(&game_setup, events, &dir.join(&folder))?;
        Ok(format!("{folder}/{}", crate::report::REPORT_PAGE))
    };
    let hook: Option<tournament::GameReport<'_>> = if args.report.is_some() { Some(&game_report) } else { None };
    let summary = tournament::run_reported(&match_setup, args.games, args.game.seed, threads, &progress, hook)?;
    if let Some(dir) = &args.report {
        let games: Vec<crate::report::GameSummary> =
            summary.records.iter().map(crate::report::GameSummary::from_record).collect();
        let files = crate::report::tournament(&games, dir)?;
        for file in &files {
            eprintln!("report: {}", file.display());
        }
        if let (Some(page), false) = (files.first(), args.json) {
            println!("report: {}", page.display());
        }
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
        return Ok(());
    }
    println!("{} (home) vs {} (away): {} games", summary.home, summary.away, summary.games);
    println!(
        "mean goal difference {:+.2}  (95 % CI {:+.2} .. {:+.2})",
        summary.mean_goal_difference, summary.goal_difference_ci95.0, summary.goal_difference_ci95.1
    );
    println!("wins {}  draws {}  losses {}", summary.wins, summary.draws, summary.losses);
    println!(
        "home team: exactly one striker {:.1} % of playing time, {:.2} role switches per robot-minute, \
         longest without striker {:.1} s",
        summary.mean_one_striker_fraction * 100.0,
        summary.mean_role_switches_per_robot_minute,
        summary.max_no_striker_seconds
    );
    println!(
        "longest down {:.1} s, invariant violations {}, {:.1} s wall",
        summary.max_down_seconds, summary.invariant_violations, summary.wall_seconds
    );
    Ok(())
}
