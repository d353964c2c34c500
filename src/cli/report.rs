//! `csbp report LOG --out DIR`: the match report of a saved event log: `report.html` (one
//! self-contained page to open or send) and the pictures beside it (PNG and SVG).

use std::path::PathBuf;

use crate::report::{MatchInfo, ReportSettings, REPORT_PAGE};
use crate::viewer::hello::FieldGeometry;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// The event log (length-prefixed bincode, as `csbp sim` writes it).
    pub log: PathBuf,
    /// Directory for the report (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    /// The seed the match was played with (the log does not record it), shown in the header.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Heat map cell edge in metres.
    #[arg(long, default_value_t = ReportSettings::default().heat_map_cell_m)]
    pub heat_map_cell_m: f64,
    /// A robot moving faster than this between two samples was moved by hand: its trajectory
    /// breaks there (m/s).
    #[arg(long, default_value_t = ReportSettings::default().jump_speed_m_s)]
    pub jump_speed_m_s: f64,
    /// Trajectory points closer than this to the previous one are left out (metres).
    #[arg(long, default_value_t = ReportSettings::default().trajectory_step_m)]
    pub trajectory_step_m: f64,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let settings = ReportSettings {
        heat_map_cell_m: args.heat_map_cell_m,
        jump_speed_m_s: args.jump_speed_m_s,
        trajectory_step_m: args.trajectory_step_m,
    };
    settings.validate()?;
    let events = crate::log::read_log_file(&args.log)?;
    let info = MatchInfo { seed: args.seed, names: Vec::new() };
    let field = FieldGeometry::from_defaults()?;
    let files = crate::report::match_report_with(&events, &field, &info, &settings, &args.out)?;
    for file in &files {
        println!("{}", file.display());
    }
    println!("report: {}", args.out.join(REPORT_PAGE).display());
    Ok(())
}
