//! The `csbp` command line. Each subcommand lives in its own file with an `Args` struct and a
//! `run` function; this file only lists them.

use clap::{Parser, Subcommand};

pub mod bench;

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
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Some(Command::Bench(args)) => bench::run(args),
        None => default_job(),
    }
}

/// `csbp` with no subcommand.
fn default_job() -> anyhow::Result<()> {
    use clap::CommandFactory;
    Cli::command().print_help()?;
    Ok(())
}
