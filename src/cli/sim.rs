//! `csbp sim`: one simulated match in virtual time, both teams in this process.

use std::path::PathBuf;

use crate::simulated_match::frame_log::FrameLogging;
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
    /// Log what the robots' cameras saw (perception mode rendered): each robot's frame with
    /// its vision's detections and its localisation belief, for the replay's camera panel.
    /// Large (see docs/viewer.md); off by default.
    #[arg(long)]
    pub log_frames: bool,
    /// Match time between two logged frames of one robot (ms).
    #[arg(long, default_value_t = FrameLogging::default().period_ms, requires = "log_frames")]
    pub log_frames_period_ms: u64,
    /// Keep every N-th pixel of every N-th row of a logged frame.
    #[arg(long, default_value_t = FrameLogging::default().subsample, requires = "log_frames")]
    pub log_frames_subsample: u32,
}

impl Default for Args {
    /// What `cargo run --release` plays: the default teams, seed 1, the configured halves.
    fn default() -> Self {
        Args {
            game: MatchArgs::default(),
            log: None,
            json: false,
            viewer: false,
            port: 8700,
            log_frames: false,
            log_frames_period_ms: FrameLogging::default().period_ms,
            log_frames_subsample: FrameLogging::default().subsample,
        }
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let match_setup = args.game.build(args.log.clone())?;
    anyhow::ensure!(
        args.log_frames_period_ms > 0 && (1..=16).contains(&args.log_frames_subsample),
        "--log-frames-period-ms must be above 0 and --log-frames-subsample in 1..=16"
    );
    let frames = args
        .log_frames
        .then_some(FrameLogging { period_ms: args.log_frames_period_ms, subsample: args.log_frames_subsample });
    let outcome = if args.viewer {
        crate::simulated_match::live::play_with_viewer(
            &match_setup,
            args.port,
            Box::new(crate::report::from_setup::report_page),
            frames,
        )?
    } else {
        play::play_logging_frames(&match_setup, frames)?
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary::MatchJson::of(&outcome))?);
    } else {
        print!("{}", summary::text(&outcome));
    }
    Ok(())
}
