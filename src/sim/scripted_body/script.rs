//! The grammar of a body script (`csbp servo-emulator --script …`, docs/servo-emulator.md):
//!
//! ```text
//! script := event ( "," event )*
//! event  := name "@" seconds        seconds: a decimal number ≥ 0, never less than the one before
//! name   := "fall-prone" | "fall-supine" | "fall-side" | "stand" | "push"
//! ```
//!
//! A fall happens to a standing body, `stand` to a lying one, a `push` to a standing one; a
//! script that breaks this is refused naming the part, so a test cannot be written against a
//! body that silently ignores half its script.

use crate::vocabulary::body::LyingPose;

/// What happens to the body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyEventKind {
    /// The body falls and lies in this pose.
    Fall(LyingPose),
    /// From now on the lying body stands up with the robot's next matching stand-up motion.
    Stand,
    /// A push the body survives: a short lean, the weight on the toes.
    Push,
}

impl BodyEventKind {
    pub fn name(self) -> &'static str {
        match self {
            BodyEventKind::Fall(LyingPose::Prone) => "fall-prone",
            BodyEventKind::Fall(LyingPose::Supine) => "fall-supine",
            BodyEventKind::Fall(LyingPose::Side) => "fall-side",
            BodyEventKind::Stand => "stand",
            BodyEventKind::Push => "push",
        }
    }

    const ALL: [BodyEventKind; 5] = [
        BodyEventKind::Fall(LyingPose::Prone),
        BodyEventKind::Fall(LyingPose::Supine),
        BodyEventKind::Fall(LyingPose::Side),
        BodyEventKind::Stand,
        BodyEventKind::Push,
    ];
}

/// One event of the script.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScriptEvent {
    pub kind: BodyEventKind,
    /// Seconds after the script's clock started.
    pub at: f64,
}

/// A checked script, events in time order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BodyScript {
    pub events: Vec<ScriptEvent>,
}

/// A script that cannot be run; names the part (1-based) and the text.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("body script, part {part} ({text:?}): {reason}")]
pub struct ScriptError {
    pub part: usize,
    pub text: String,
    pub reason: String,
}

impl BodyScript {
    /// Parses and checks a script (see the module's grammar).
    pub fn parse(text: &str) -> Result<BodyScript, ScriptError> {
        let mut events: Vec<ScriptEvent> = Vec::new();
        let mut lying = false;
        for (index, part) in text.split(',').enumerate() {
            let error = |reason: String| ScriptError { part: index + 1, text: part.to_string(), reason };
            let trimmed = part.trim();
            let Some((name, seconds)) = trimmed.split_once('@') else {
                return Err(error("expected NAME@SECONDS, e.g. fall-prone@5".into()));
            };
            let names = || BodyEventKind::ALL.map(BodyEventKind::name).join(", ");
            let Some(kind) = BodyEventKind::ALL.into_iter().find(|k| k.name() == name.trim()) else {
                return Err(error(format!("unknown event {:?}; the events are {}", name.trim(), names())));
            };
            let at: f64 = match seconds.trim().parse() {
                Ok(at) if f64::is_finite(at) && at >= 0.0 => at,
                _ => return Err(error(format!("{:?} is not a number of seconds ≥ 0", seconds.trim()))),
            };
            if let Some(before) = events.last().filter(|before| before.at > at) {
                return Err(error(format!("{at} s is before the event before it ({} s)", before.at)));
            }
            lying = match (kind, lying) {
                (BodyEventKind::Fall(_), false) => true,
                (BodyEventKind::Stand, true) => false,
                (BodyEventKind::Push, false) => false,
                (BodyEventKind::Stand, false) => return Err(error("the body is standing already".into())),
                (_, true) => return Err(error("the body is lying: only `stand` can follow a fall".into())),
            };
            events.push(ScriptEvent { kind, at });
        }
        Ok(BodyScript { events })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_script_of_falls_and_stands_parses_in_order() {
        let script =
            BodyScript::parse("fall-prone@5, stand@12,push@13.5,fall-side@20").unwrap_or_else(|e| panic!("{e}"));
        let kinds: Vec<_> = script.events.iter().map(|e| (e.kind, e.at)).collect();
        assert_eq!(
            kinds,
            [
                (BodyEventKind::Fall(LyingPose::Prone), 5.0),
                (BodyEventKind::Stand, 12.0),
                (BodyEventKind::Push, 13.5),
                (BodyEventKind::Fall(LyingPose::Side), 20.0)
            ]
        );
    }

    #[test]
    fn every_malformed_part_is_named() {
        let cases = [
            ("fall-prone@5,jump@6", 2, "unknown event \"jump\""),
            ("fall-prone", 1, "expected NAME@SECONDS"),
            ("fall-prone@soon", 1, "not a number of seconds"),
            ("fall-prone@-1", 1, "not a number of seconds"),
            ("fall-prone@5,stand@3", 2, "before the event before it"),
            ("stand@3", 1, "standing already"),
            ("fall-prone@1,fall-supine@2", 2, "only `stand` can follow a fall"),
            ("fall-prone@1,", 2, "expected NAME@SECONDS"),
        ];
        for (text, part, reason) in cases {
            let error = BodyScript::parse(text).err().unwrap_or_else(|| panic!("{text} parsed"));
            assert_eq!(error.part, part, "{text}: {error}");
            assert!(error.to_string().contains(reason), "{text}: {error}");
        }
    }
}
