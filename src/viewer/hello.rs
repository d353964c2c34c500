//! The first message a page gets (JSON text): the field to draw, the teams, the strategies the
//! operator may pick, and for a replay its time span and marks for the timeline.

use serde::Serialize;

use super::labels;
use crate::sim::config::FieldConfig;
use crate::vocabulary::ids::StrategyId;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Hello {
    /// Always "hello" (the page dispatches text messages on it).
    #[serde(rename = "type")]
    pub kind: &'static str,
    pub mode: Mode,
    pub field: FieldGeometry,
    pub teams: Vec<TeamInfo>,
    pub strategies: Vec<StrategyChoice>,
    /// The operator controls this source obeys (the page hides the others).
    pub controls: Controls,
    /// Replay only.
    pub timeline: Option<Timeline>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// The in-process simulation (`csbp sim --viewer`, the demo): virtual time, every control.
    Live,
    Replay,
    /// `csbp world --viewer`: the real-time simulator serving robot processes (ground truth).
    World,
    /// `csbp robot --viewer`: one robot's own view (its beliefs, its teammates as heard).
    Robot,
}

/// Which operator controls a source obeys.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Controls {
    /// Pause, single steps, faster (virtual time only).
    pub speed: bool,
    /// The operator's switchStrategy for a team.
    pub strategy: bool,
    /// Start and stop a robot (its strategy level).
    pub start_stop: bool,
    /// Power a robot off and on.
    pub kill_revive: bool,
    /// Push a robot (with a direction).
    pub push: bool,
}

impl Controls {
    /// What each mode can do: virtual time can be paused, the world server runs in real time and
    /// only reaches the bodies, a robot process only reaches its own strategy level.
    pub fn of(mode: Mode) -> Controls {
        // match table: mode → speed, strategy, start/stop, kill/revive, push.
        let (speed, strategy, start_stop, kill_revive, push) = match mode {
            Mode::Live => (true, true, true, true, true),
            Mode::Replay => (true, false, false, false, false),
            Mode::World => (false, false, false, true, true),
            Mode::Robot => (false, true, true, false, false),
        };
        Controls { speed, strategy, start_stop, kill_revive, push }
    }
}

/// The field lines to draw, metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FieldGeometry {
    pub length: f64,
    pub width: f64,
    pub goal_width: f64,
    pub goal_depth: f64,
    pub penalty_area_depth: f64,
    pub penalty_area_width: f64,
    pub penalty_mark_distance: f64,
    pub centre_circle_diameter: f64,
    pub border: f64,
    pub ball_radius: f64,
    pub robot_radius: f64,
}

impl FieldGeometry {
    pub fn new(field: &FieldConfig, ball_radius: f64, robot_radius: f64) -> FieldGeometry {
        FieldGeometry {
            length: field.length,
            width: field.width,
            goal_width: field.goal_width,
            goal_depth: field.goal_depth,
            penalty_area_depth: field.penalty_area_depth,
            penalty_area_width: field.penalty_area_width,
            penalty_mark_distance: field.penalty_mark_distance,
            centre_circle_diameter: field.centre_circle_diameter,
            border: field.border,
            ball_radius,
            robot_radius,
        }
    }

    /// The geometry of the default simulator configuration.
    pub fn from_defaults() -> anyhow::Result<FieldGeometry> {
        let config = crate::sim::config::SimConfig::defaults().map_err(|e| anyhow::anyhow!("{e}"))?;
        Ok(FieldGeometry::new(&config.field, config.ball.radius, config.physics.robot_radius))
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TeamInfo {
    pub team: u8,
    pub name: String,
    /// CSS colour of the team's robots.
    pub colour: String,
}

/// One entry of the strategy menu: its label (as frames name it) and the JSON value to send
/// back in `SwitchStrategy`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StrategyChoice {
    pub label: String,
    pub value: StrategyId,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timeline {
    pub start_ms: u64,
    pub end_ms: u64,
    /// Goals, falls, phase changes: ticks on the scrubber.
    pub marks: Vec<Mark>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mark {
    pub time_ms: u64,
    pub label: String,
}

impl Hello {
    pub fn new(mode: Mode, field: FieldGeometry, teams: Vec<TeamInfo>) -> Hello {
        let strategies = labels::STRATEGY_CHOICES
            .iter()
            .map(|&value| StrategyChoice { label: labels::strategy(value), value })
            .collect();
        Hello { kind: "hello", mode, field, teams, strategies, controls: Controls::of(mode), timeline: None }
    }

    pub fn to_json(&self) -> String {
        // Plain data with string keys: serialising cannot fail.
        serde_json::to_string(self).unwrap_or_else(|e| format!("{{\"type\":\"error\",\"message\":\"{e}\"}}"))
    }
}

/// Colours of the teams in the order they are listed (first team red, second blue, as in
/// the KidSize team markers).
pub fn team_colour(index: usize) -> &'static str {
    ["#e53935", "#1e88e5", "#43a047", "#8e24aa"].get(index).copied().unwrap_or("#757575")
}
