//! `csbp bench core`: the cost of the three paths and the speed of an idle hierarchy.

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("not yet measured")
}
