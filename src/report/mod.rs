//! Match reports as pictures (plotters, PNG and SVG): trajectories per half, a role timeline
//! per robot with falls and stand-ups, heat maps of positions, a one-page summary; and the
//! tournament plot of goal differences and metrics across games.
pub mod data;
pub mod field;
pub mod font;
pub mod heatmap;
pub mod picture;
pub mod roles;
pub mod summary;
pub mod tournament;
pub mod trajectories;

use std::path::{Path, PathBuf};

pub use data::MatchData;
pub use tournament::{tournament, GameSummary, TeamSummary};

use crate::log::Event;
use crate::viewer::hello::FieldGeometry;
use picture::write_both;

/// Heat map cell edge (metres).
pub const HEAT_MAP_CELL: f64 = 0.25;

/// Writes the report of one match into `dir` (created if missing): `trajectories_half1`,
/// `trajectories_half2`, `roles`, `heatmap`, `summary` as .png and .svg, plus `summary.txt`
/// and `metrics.json`. Returns the paths written.
pub fn match_report(events: &[Event], field: &FieldGeometry, dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", dir.display()))?;
    let data = MatchData::from_events(events)?;
    let mut files = Vec::new();
    for (first_half, stem) in [(true, "trajectories_half1"), (false, "trajectories_half2")] {
        files.extend(write_both(dir, stem, &trajectories::Trajectories { data: &data, field, first_half })?);
    }
    files.extend(write_both(dir, "roles", &roles::RoleTimeline { data: &data })?);
    files.extend(write_both(dir, "heatmap", &heatmap::HeatMap { data: &data, field, cell: HEAT_MAP_CELL })?);
    let summary = summary::Summary { data: &data };
    files.extend(write_both(dir, "summary", &summary)?);
    let text = dir.join("summary.txt");
    std::fs::write(&text, summary.lines().join("\n") + "\n")
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", text.display()))?;
    files.push(text);
    let json = dir.join("metrics.json");
    std::fs::write(&json, serde_json::to_string_pretty(&data.metrics)?)
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", json.display()))?;
    files.push(json);
    Ok(files)
}
