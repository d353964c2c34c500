//! `csbp bench …`: each benchmark lives in `src/bench/`.

use clap::Subcommand;

use crate::bench;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub which: Which,
}

#[derive(Debug, Subcommand)]
pub enum Which {
    /// Switch, status and id hops of the actor runtime, and the idle 6-robot hierarchy speed.
    Core(bench::core::Args),
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args.which {
        Which::Core(a) => bench::core::run(a),
    }
}
