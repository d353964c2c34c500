//! Match reports: one self-contained HTML page a coach reads (`report.html`, see [`html`]) and,
//! beside it, pictures (plotters, PNG and SVG): trajectories per half, a role timeline per robot
//! with falls and stand-ups, heat maps of positions; and for a tournament its page and the plot
//! of goal differences and metrics across games.
pub mod data;
pub mod field;
pub mod font;
pub mod from_setup;
pub mod hash;
pub mod heatmap;
pub mod html;
pub mod picture;
pub mod roles;
pub mod settings;
pub mod strikers;
pub mod summary;
pub mod tournament;
pub mod tracks;
pub mod trajectories;

use std::path::{Path, PathBuf};

pub use data::MatchData;
pub use html::MatchInfo;
pub use settings::ReportSettings;
pub use tournament::{tournament, GameSummary, TeamSummary};

use crate::log::Event;
use crate::viewer::hello::FieldGeometry;
use picture::write_both;

/// The file name of the match page in a report directory.
pub const REPORT_PAGE: &str = "report.html";

/// [`match_report_with`] with no seed or team names and the default settings.
pub fn match_report(events: &[Event], field: &FieldGeometry, dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    match_report_with(events, field, &MatchInfo::default(), &ReportSettings::default(), dir)
}

/// The match page of `events` as one HTML document.
pub fn report_html(
    events: &[Event],
    field: &FieldGeometry,
    info: &MatchInfo,
    settings: &ReportSettings,
) -> anyhow::Result<String> {
    settings.validate()?;
    let data = MatchData::from_events(events)?;
    html::Page { data: &data, events, field, info, settings }.html()
}

/// Writes the report of one match into `dir` (created if missing): `report.html` (the page to
/// open), `trajectories_half1`, `trajectories_half2`, `roles`, `heatmap` as .png and .svg, plus
/// `summary.txt` and `metrics.json`. Returns the paths written, the page first.
pub fn match_report_with(
    events: &[Event],
    field: &FieldGeometry,
    info: &MatchInfo,
    settings: &ReportSettings,
    dir: &Path,
) -> anyhow::Result<Vec<PathBuf>> {
    settings.validate()?;
    std::fs::create_dir_all(dir).map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", dir.display()))?;
    let data = MatchData::from_events(events)?;
    let page = dir.join(REPORT_PAGE);
    let html = html::Page { data: &data, events, field, info, settings }.html()?;
    std::fs::write(&page, html).map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", page.display()))?;
    let mut files = vec![page];
    for (first_half, stem) in [(true, "trajectories_half1"), (false, "trajectories_half2")] {
        let picture = trajectories::Trajectories { data: &data, field, first_half, settings };
        files.extend(write_both(dir, stem, &picture)?);
    }
    files.extend(write_both(dir, "roles", &roles::RoleTimeline { data: &data })?);
    let cell = settings.heat_map_cell_m;
    files.extend(write_both(dir, "heatmap", &heatmap::HeatMap { data: &data, field, cell })?);
    let summary = summary::Summary { data: &data };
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
