//! `csbp sim`: one simulated match in virtual time, both teams in this process.

use std::path::PathBuf;

use crate::simulated_match::match_args::MatchArgs;
use crate::simulated_match::{play, summary};

#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub game: MatchArgs,
    /// Write the event log here.
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// Print one JSON object instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Watch the match in the live viewer (a web page on 127.0.0.1; prints `viewer: <url>`):
    /// the match runs at the page's pace and takes its operator commands.
    #[arg(long)]
    pub viewer: bool,
    /// The viewer's port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 8700, requires = "viewer")]
    pub port: u16,
}

impl Default for Args {
    /// What `cargo run --release` plays: the default teams, seed 1, the configured halves.
    fn default() -> Self {
        Args { game: MatchArgs::default(), log: None, json: false, viewer: false, port: 8700 }
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let match_setup = args.game.build(args.log.clone())?;
    let outcome = if args.viewer {
        crate::simulated_match::live::play_with_viewer(
            &match_setup,
            args.port,
            Box::new(crate::report::from_setup::report_page),
        )?
    } else {
        play::play(&match_setup)?
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary::MatchJson::of(&outcome))?);
    } else {
        print!("{}", summary::text(&outcome));
    }
    Ok(())
}
