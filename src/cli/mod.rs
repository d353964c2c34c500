//! The `csbp` command line. Each subcommand lives in its own file with an `Args` struct and a
//! `run` function; this file only lists them.

use clap::{Parser, Subcommand};

pub mod bench;
pub mod servo_emulator;
pub mod viewer_demo;

/// csbp — Concurrent Scenario-Based Planning for humanoid soccer robots.
#[derive(Debug, Parser)]
#[command(name = "csbp", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Benchmarks, printed as numbers with their baselines.
    Bench(bench::Args),
    /// Serve an emulated Dynamixel servo chain on a pseudo-terminal or a serial device.
    ServoEmulator(servo_emulator::Args),
    /// The live viewer fed by a small demo match (for trying the page and the browser test).
    #[command(hide = true)]
    ViewerDemo(viewer_demo::Args),
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Some(Command::Bench(args)) => bench::run(args),
        Some(Command::ServoEmulator(args)) => servo_emulator::run(args),
        Some(Command::ViewerDemo(args)) => viewer_demo::run(args),
        None => default_job(),
    }
}

/// `csbp` with no subcommand.
fn default_job() -> anyhow::Result<()> {
    use clap::CommandFactory;
    Cli::command().print_help()?;
    Ok(())
}
