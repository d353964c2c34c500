//! What a report needs from a match set-up when the match was played in this process (the live
//! viewer, a tournament): the field drawn, the seed and the teams' names.

use std::path::Path;

use super::{match_report_with, MatchInfo, ReportSettings, REPORT_PAGE};
use crate::log::Event;
use crate::simulated_match::play::MatchSetup;
use crate::viewer::hello::FieldGeometry;

/// The field the match was played on.
pub fn field_of(setup: &MatchSetup) -> FieldGeometry {
    FieldGeometry::new(&setup.sim.field, setup.sim.ball.radius, setup.sim.physics.robot_radius)
}

/// The seed and the names of both teams.
pub fn info_of(setup: &MatchSetup) -> MatchInfo {
    let names = [&setup.home, &setup.away].iter().map(|t| (t.team().number, t.team().name.clone())).collect();
    MatchInfo { seed: Some(setup.seed), names }
}

/// Writes the report of a match played from `setup` into `dir`; returns the page's path.
/// The report page of a match as HTML (what the live viewer serves at `/report`).
pub fn report_page(setup: &MatchSetup, events: &[Event]) -> anyhow::Result<String> {
    crate::report::report_html(events, &field_of(setup), &info_of(setup), &ReportSettings::default())
}

pub fn write_report(setup: &MatchSetup, events: &[Event], dir: &Path) -> anyhow::Result<std::path::PathBuf> {
    match_report_with(events, &field_of(setup), &info_of(setup), &ReportSettings::default(), dir)?;
    Ok(dir.join(REPORT_PAGE))
}
