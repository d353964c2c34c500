//! `csbp report LOG --out DIR`: the match report of a saved event log as pictures (PNG and SVG).

use std::path::PathBuf;

use crate::viewer::hello::FieldGeometry;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The event log (length-prefixed bincode, as `csbp sim` writes it).
    pub log: PathBuf,
    /// Directory for the pictures (created if missing).
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let events = crate::log::read_log_file(&args.log)?;
    let files = crate::report::match_report(&events, &FieldGeometry::from_defaults()?, &args.out)?;
    for file in files {
        println!("{}", file.display());
    }
    Ok(())
}
