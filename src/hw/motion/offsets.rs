//! The per-robot offset file (R-MOT-2, seed §4.1.1): a constant offset per servo, added to every
//! position the robot is sent (static motions and the walk), so that one motion file serves
//! every robot of the team.
//!
//! ```toml
//! robot = "blue 3"
//! [offsets_deg]
//! left_knee_upper = 1.5
//! right_ankle_roll = -0.9
//! ```
//!
//! Servos not listed have offset 0.

use std::path::Path;

use toml::Value;

use super::error::MotionError;
use super::file::as_number;
use super::ServoNames;

/// Largest offset a calibration may give, degrees.
pub const MAX_OFFSET_DEG: f64 = 30.0;

/// Offsets per profile servo index, radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Offsets {
    pub robot: String,
    pub radians: Vec<f64>,
}

impl Offsets {
    /// No offsets (a robot that needs no calibration, or the simulator).
    pub fn zero(body: &ServoNames) -> Offsets {
        Offsets { robot: String::new(), radians: vec![0.0; body.names.len()] }
    }

    pub fn of(&self, servo: usize) -> f64 {
        self.radians.get(servo).copied().unwrap_or(0.0)
    }

    pub fn load(path: &Path, body: &ServoNames) -> Result<Offsets, MotionError> {
        let text = crate::assets::read_to_string(path)
            .map_err(|source| MotionError::Read { file: path.to_path_buf(), source })?;
        Offsets::parse(path, &text, body)
    }

    pub fn parse(path: &Path, text: &str, body: &ServoNames) -> Result<Offsets, MotionError> {
        let file = || path.to_path_buf();
        let table: toml::Table =
            text.parse().map_err(|e: toml::de::Error| MotionError::Syntax { file: file(), message: e.to_string() })?;
        let mut offsets = Offsets::zero(body);
        for (key, value) in table {
            match (key.as_str(), value) {
                ("robot", Value::String(name)) => offsets.robot = name,
                ("offsets_deg", Value::Table(entries)) => {
                    for (servo, value) in entries {
                        let index = body.index_of(&servo).ok_or_else(|| MotionError::UnknownOffsetServo {
                            file: file(),
                            servo: servo.clone(),
                            profile: body.profile.to_string(),
                            known: body.names.join(", "),
                        })?;
                        let degrees = as_number(&value).filter(|d| d.abs() <= MAX_OFFSET_DEG).ok_or_else(|| {
                            MotionError::BadOffset {
                                file: file(),
                                servo: servo.clone(),
                                value: value.to_string(),
                                max: MAX_OFFSET_DEG,
                            }
                        })?;
                        if let Some(slot) = offsets.radians.get_mut(index) {
                            *slot = degrees.to_radians();
                        }
                    }
                }
                (other, _) => {
                    return Err(MotionError::Format {
                        file: file(),
                        message: format!("unknown or mistyped key `{other}` (expected robot = \"…\", [offsets_deg])"),
                    })
                }
            }
        }
        Ok(offsets)
    }
}
