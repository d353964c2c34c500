//! What the operator asks for from the page: the inbound side of the viewer's WebSocket.
//!
//! The page sends each command as one JSON text message, in serde's external tagging, e.g.
//! `{"SwitchStrategy":{"team":1,"strategy":"Naive"}}`, `{"SetSpeed":{"Faster":4}}`, `"Step"`.
//! A malformed message is answered with an error message and otherwise ignored.

use serde::{Deserialize, Serialize};

use crate::vocabulary::ids::StrategyId;

/// How fast virtual time runs against the wall clock.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum SimSpeed {
    /// Virtual time stands still (single steps still advance it).
    Paused,
    /// One virtual second per real second.
    #[default]
    RealTime,
    /// N virtual seconds per real second (N ≥ 2).
    Faster(u16),
}

impl SimSpeed {
    /// Virtual milliseconds per real millisecond.
    pub fn factor(self) -> f64 {
        match self {
            SimSpeed::Paused => 0.0,
            SimSpeed::RealTime => 1.0,
            SimSpeed::Faster(n) => f64::from(n.max(1)),
        }
    }
}

/// An operator command from the page, forwarded to whoever runs the simulation (or the replay).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ViewerCommand {
    /// The operator's switchStrategy (R-ARCH-5) for every robot of `team`.
    SwitchStrategy { team: u8, strategy: StrategyId },
    /// Start a stopped robot (its strategy level starts again).
    StartRobot { team: u8, robot: u8 },
    /// Stop a robot (strategy `Stopped`: it stands still).
    StopRobot { team: u8, robot: u8 },
    /// R-EXT-2: bring a benched robot back into play (its strategy clears the bench; a condition
    /// that persists benches it again after the normal judgement).
    BringBack { team: u8, robot: u8 },
    /// Power a robot off, as if broken: it drops and its teammates lose it.
    KillRobot { team: u8, robot: u8 },
    /// Power a killed robot on again.
    ReviveRobot { team: u8, robot: u8 },
    /// Push a robot: an impulse of `speed` m/s towards absolute heading `direction` (radians).
    PushRobot { team: u8, robot: u8, direction: f64, speed: f64 },
    /// Change how fast virtual time runs.
    SetSpeed(SimSpeed),
    /// While paused: advance virtual time by one step (one frame period).
    Step,
    /// Replay only: jump to this match time.
    Seek { time_ms: u64 },
}

/// Upper bounds on what the page may ask for (a push faster than this is refused).
pub const MAX_PUSH_SPEED: f64 = 3.0;
pub const MAX_SPEED_FACTOR: u16 = 64;

impl ViewerCommand {
    /// Parses one text message from the page; the error says what was wrong with it.
    pub fn parse(text: &str) -> Result<ViewerCommand, String> {
        let command: ViewerCommand =
            serde_json::from_str(text).map_err(|e| format!("bad viewer command {text:?}: {e}"))?;
        command.check().map(|()| command)
    }

    /// Checks the ranges of the numbers in the command.
    pub fn check(&self) -> Result<(), String> {
        match *self {
            ViewerCommand::PushRobot { direction, speed, .. } => {
                if !direction.is_finite() || !speed.is_finite() || !(0.0..=MAX_PUSH_SPEED).contains(&speed) {
                    return Err(format!(
                        "push: direction must be finite and speed within 0..={MAX_PUSH_SPEED} m/s, got {direction}, {speed}"
                    ));
                }
                Ok(())
            }
            ViewerCommand::SetSpeed(SimSpeed::Faster(n)) if !(2..=MAX_SPEED_FACTOR).contains(&n) => {
                Err(format!("speed: faster must be within 2..={MAX_SPEED_FACTOR}, got {n}"))
            }
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_parse_from_the_pages_json() {
        assert_eq!(
            ViewerCommand::parse(r#"{"SwitchStrategy":{"team":3,"strategy":{"StrikerTwoWings":{"goalkeeper":true}}}}"#),
            Ok(ViewerCommand::SwitchStrategy { team: 3, strategy: StrategyId::StrikerTwoWings { goalkeeper: true } })
        );
        assert_eq!(
            ViewerCommand::parse(r#"{"SetSpeed":{"Faster":8}}"#),
            Ok(ViewerCommand::SetSpeed(SimSpeed::Faster(8)))
        );
        assert_eq!(ViewerCommand::parse(r#"{"SetSpeed":"Paused"}"#), Ok(ViewerCommand::SetSpeed(SimSpeed::Paused)));
        assert_eq!(ViewerCommand::parse(r#""Step""#), Ok(ViewerCommand::Step));
        assert_eq!(
            ViewerCommand::parse(r#"{"BringBack":{"team":14,"robot":2}}"#),
            Ok(ViewerCommand::BringBack { team: 14, robot: 2 })
        );
        assert_eq!(ViewerCommand::parse(r#"{"Seek":{"time_ms":1500}}"#), Ok(ViewerCommand::Seek { time_ms: 1500 }));
    }

    #[test]
    fn bad_commands_are_refused_with_a_reason() {
        let error = ViewerCommand::parse(r#"{"KillRobot":{"team":1}}"#).err().unwrap_or_default();
        assert!(error.contains("robot"), "{error}");
        assert!(ViewerCommand::parse("not json").is_err());
        assert!(ViewerCommand::parse(r#"{"SetSpeed":{"Faster":1000}}"#).is_err());
        let push = r#"{"PushRobot":{"team":1,"robot":2,"direction":0.5,"speed":40.0}}"#;
        assert!(ViewerCommand::parse(push).unwrap_err().contains("push"));
    }
}
