//! The `csbp` command line. Each subcommand lives in its own file with an `Args` struct and a
//! `run` function; this file only lists them.

use clap::{Parser, Subcommand};

pub mod bench;
pub mod calibrate;
pub mod calibration_page;
pub mod motion;
pub mod replay;
pub mod report;
pub mod robot;
pub mod servo_emulator;
pub mod sim;
pub mod tournament;
pub mod viewer_demo;
pub mod vision;
pub mod world;

/// csbp — Concurrent Scenario-Based Planning for humanoid soccer robots.
#[derive(Debug, Parser)]
#[command(name = "csbp", version, about, long_about = None)]
pub struct Cli {
    #[command(flatten)]
    pub assets: AssetDirectory,
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Static motion files: show, play, record, edit (the thesis' motion program).
    Motion(motion::Args),
    /// Benchmarks, printed as numbers with their baselines.
    Bench(bench::Args),
    /// Fit a simulator model to the robot's own perception (`calibrate localisation`).
    Calibrate(calibrate::Args),
    /// Play one simulated match in virtual time (both teams in this process).
    Sim(sim::Args),
    /// Play N seeded matches in parallel and compare the teams (goal difference, coordination).
    Tournament(tournament::Args),
    /// Serve an emulated Dynamixel servo chain on a pseudo-terminal or a serial device.
    ServoEmulator(servo_emulator::Args),
    /// The live viewer fed by a small demo match (for trying the page and the browser test).
    #[command(hide = true)]
    ViewerDemo(viewer_demo::Args),
    /// Play a saved event log, as text or in the viewer page with a timeline (--viewer).
    Replay(replay::Args),
    /// Match report of a saved event log: trajectories, role timeline, heat map, summary (PNG + SVG).
    Report(report::Args),
    /// One robot's whole stack in this process (body simulated by `csbp world`, or a serial bus).
    Robot(robot::Args),
    /// The simulator in real time as a server for `csbp robot` processes.
    World(world::Args),
    /// Colour vision: build a robot's colour table from labelled frames.
    Vision(vision::Args),
}

/// The `--assets` option of both programs (`csbp`, `csbp-robot`).
#[derive(Debug, Clone, clap::Args)]
pub struct AssetDirectory {
    /// Asset directory mirroring configs/ (motions/, defaults/, <team>/ …): its files win over
    /// the ones built into the binary; default: the CSBP_ASSETS environment variable.
    #[arg(long = "assets", global = true, value_name = "DIR")]
    pub directory: Option<std::path::PathBuf>,
}

impl AssetDirectory {
    /// Makes the directory, when given, the one asset lookups read first.
    pub fn apply(&self) -> anyhow::Result<()> {
        if let Some(directory) = &self.directory {
            crate::assets::set_asset_directory(directory)?;
        }
        Ok(())
    }
}

/// A program's exit: success, or its error on stderr after the program's name, and failure.
pub fn exit_code(program: &str, result: anyhow::Result<()>) -> std::process::ExitCode {
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("{program}: {error:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    cli.assets.apply()?;
    match cli.command {
        Some(Command::Motion(args)) => motion::run(args),
        Some(Command::Bench(args)) => bench::run(args),
        Some(Command::Calibrate(args)) => calibrate::run(args),
        Some(Command::Sim(args)) => sim::run(args),
        Some(Command::Tournament(args)) => tournament::run(args),
        Some(Command::ServoEmulator(args)) => servo_emulator::run(args),
        Some(Command::ViewerDemo(args)) => viewer_demo::run(args),
        Some(Command::Replay(args)) => replay::run(args),
        Some(Command::Report(args)) => report::run(args),
        Some(Command::Robot(args)) => robot::run(args),
        Some(Command::World(args)) => world::run(args),
        Some(Command::Vision(args)) => vision::run(args),
        None => default_job(),
    }
}

/// `csbp` with no subcommand: a full simulated match, StrikerTwoWings against
/// StrikerWingSupporter with the default configurations.
fn default_job() -> anyhow::Result<()> {
    sim::run(sim::Args::default())
}
pub mod tracing_setup;
