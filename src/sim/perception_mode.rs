//! How a simulated robot perceives: from the analytic model of its camera, or from pixels the
//! simulator renders for it and its own vision reads.

use serde::{Deserialize, Serialize};

/// `perception.mode`: what the world delivers at each camera frame.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PerceptionMode {
    /// Percepts computed from ground truth with the modelled noise (fast; tournaments, tuning).
    #[default]
    Model,
    /// A rendered camera frame: the robot's own vision turns the pixels into percepts.
    Rendered,
}

impl PerceptionMode {
    pub fn name(self) -> &'static str {
        match self {
            PerceptionMode::Model => "model",
            PerceptionMode::Rendered => "rendered",
        }
    }
}

impl std::str::FromStr for PerceptionMode {
    type Err = String;

    fn from_str(text: &str) -> Result<PerceptionMode, String> {
        match text {
            "model" => Ok(PerceptionMode::Model),
            "rendered" => Ok(PerceptionMode::Rendered),
            other => Err(format!("perception mode `{other}`: expected `model` or `rendered`")),
        }
    }
}

impl std::fmt::Display for PerceptionMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
