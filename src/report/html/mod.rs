//! The match report as one self-contained HTML page (`report.html`): inline SVG drawn by hand
//! and inline CSS, no script, no external resource, so it opens from disk in any browser and can
//! be sent as one file. One file per section; each picture answers one question a coach asks.

pub mod header;
pub mod heatmap;
pub mod robots;
pub mod roles;
pub mod score;
pub mod strikers;
pub mod style;
pub mod svg;
pub mod timeaxis;
pub mod tournament;
pub mod trajectories;

use super::data::MatchData;
use super::settings::ReportSettings;
use crate::log::Event;
use crate::viewer::hello::FieldGeometry;

/// What the log does not say about a match: its seed and the teams' names.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MatchInfo {
    pub seed: Option<u64>,
    /// (team number, name), e.g. the team configuration's name.
    pub names: Vec<(u8, String)>,
}

/// Everything one page is drawn from.
pub struct Page<'a> {
    pub data: &'a MatchData,
    pub events: &'a [Event],
    pub field: &'a FieldGeometry,
    pub info: &'a MatchInfo,
    pub settings: &'a ReportSettings,
}

/// The sections of the page: (element id, heading), in page order.
pub const SECTIONS: [(&str, &str); 7] = [
    ("header", "Match"),
    ("score", "Score over time"),
    ("heatmap", "Where the ball was"),
    ("trajectories", "Trajectories"),
    ("roles", "Roles, falls and stand-ups"),
    ("strikers", "Strikers on the field"),
    ("robots", "Per robot"),
];

impl Page<'_> {
    /// "team 11 (two_wings)" for the team at `index` of `data.teams`.
    pub fn team_label(&self, index: usize) -> String {
        let Some(&team) = self.data.teams.get(index) else { return "?".into() };
        match self.info.names.iter().find(|(t, _)| *t == team) {
            Some((_, name)) => format!("team {team} ({name})"),
            None => format!("team {team}"),
        }
    }

    /// The whole document.
    pub fn html(&self) -> anyhow::Result<String> {
        let title = self.title();
        let mut body = String::new();
        body.push_str(&header::section(self)?);
        body.push_str(&score::section(self));
        body.push_str(&heatmap::section(self));
        body.push_str(&trajectories::section(self));
        body.push_str(&roles::section(self));
        body.push_str(&strikers::section(self));
        body.push_str(&robots::section(self));
        Ok(document(&title, &nav(), &body))
    }

    fn title(&self) -> String {
        let score: Vec<String> = self.data.teams.iter().map(|&t| self.data.score(t).to_string()).collect();
        format!("{} {} {}", self.team_label(0), score.join(" : "), self.team_label(1))
    }
}

/// The links to every section.
fn nav() -> String {
    let links: Vec<String> =
        SECTIONS.iter().map(|(id, heading)| format!(r##"<a href="#{id}">{}</a>"##, svg::escape(heading))).collect();
    format!("<nav>{}</nav>", links.join(""))
}

/// A complete page around `body`.
pub fn document(title: &str, nav: &str, body: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{}</title><style>{}</style></head><body>{nav}<main>{body}</main></body></html>\n",
        svg::escape(title),
        style::CSS
    )
}

/// One section of the match page: heading (from [`SECTIONS`]), the question it answers, its
/// content.
pub fn section(id: &str, question: &str, content: &str) -> String {
    let heading = SECTIONS.iter().find(|(i, _)| *i == id).map_or(id, |(_, h)| h);
    section_with(id, heading, question, content)
}

/// A section with its own heading.
pub fn section_with(id: &str, heading: &str, question: &str, content: &str) -> String {
    format!(
        r#"<section id="{id}"><h2>{}</h2><p class="question">{}</p>{content}</section>"#,
        svg::escape(heading),
        svg::escape(question)
    )
}
