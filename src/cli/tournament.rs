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
    /// Also draw the goal differences and metrics across the games into this directory
    /// (tournament.png, tournament.svg, tournament.json).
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
    let summary = tournament::run(&match_setup, args.games, args.game.seed, threads, &progress)?;
    if let Some(dir) = &args.report {
        let games: Vec<crate::report::GameSummary> =
            summary.records.iter().map(crate::report::GameSummary::from_record).collect();
        for file in crate::report::tournament(&games, dir)? {
            eprintln!("report: {}", file.display());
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
