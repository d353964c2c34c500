//! Checking a motion file against a body profile: every servo name known, every step complete,
//! every duration and position in range. The result is a [`Motion`] the player can run.

use std::path::Path;

use super::error::MotionError;
use super::file::{as_number, MotionFile};
use super::ServoNames;

/// Durations a step may have, seconds.
pub const STEP_DURATION_RANGE: (f64, f64) = (0.01, 30.0);
/// Positions a servo can reach: 0..=1023 over 300°, centre 512.
pub const POSITION_RANGE_DEG: (f64, f64) = (-150.0, 149.70);

/// A checked motion: servo columns as indices into the body profile.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    pub name: String,
    pub description: String,
    /// Profile servo index of each column.
    pub servos: Vec<usize>,
    pub steps: Vec<MotionStep>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MotionStep {
    pub duration_s: f64,
    /// Radians from the servo centre, one per column, before the robot's offsets.
    pub positions: Vec<f64>,
}

impl Motion {
    /// Total duration: the sum of the steps' durations (seed eq. 3.4).
    pub fn duration_s(&self) -> f64 {
        self.steps.iter().map(|s| s.duration_s).sum()
    }

    /// The column of a profile servo index.
    pub fn column_of(&self, servo: usize) -> Option<usize> {
        self.servos.iter().position(|&s| s == servo)
    }

    /// Loads and checks a motion file.
    pub fn load(path: &Path, body: &ServoNames) -> Result<Motion, MotionError> {
        Motion::check(&MotionFile::load(path)?, body)
    }

    /// Checks a parsed motion file against the body.
    pub fn check(file: &MotionFile, body: &ServoNames) -> Result<Motion, MotionError> {
        let path = || file.path.clone();
        if file.profile != body.profile {
            return Err(MotionError::WrongProfile {
                file: path(),
                expected: body.profile.to_string(),
                found: file.profile.to_string(),
            });
        }
        let first = file.steps.first().ok_or_else(|| MotionError::NoSteps { file: path() })?;
        // Step 1 defines the columns.
        let mut servos = Vec::with_capacity(first.positions_deg.len());
        for (servo, _) in &first.positions_deg {
            let index = body.index_of(servo).ok_or_else(|| MotionError::UnknownServo {
                file: path(),
                step: 1,
                servo: servo.clone(),
                profile: body.profile.to_string(),
                known: body.names.join(", "),
            })?;
            servos.push(index);
        }
        // Columns in the body profile's order, whatever order the file lists them in.
        servos.sort_unstable();
        servos.dedup();
        let mut steps = Vec::with_capacity(file.steps.len());
        for (number, raw) in file.steps.iter().enumerate().map(|(i, s)| (i + 1, s)) {
            let duration_s = match &raw.duration_s {
                None => return Err(MotionError::MissingDuration { file: path(), step: number }),
                Some(value) => match as_number(value) {
                    Some(d) if (STEP_DURATION_RANGE.0..=STEP_DURATION_RANGE.1).contains(&d) => d,
                    _ => {
                        return Err(MotionError::BadDuration {
                            file: path(),
                            step: number,
                            value: value.to_string(),
                            min: STEP_DURATION_RANGE.0,
                            max: STEP_DURATION_RANGE.1,
                        })
                    }
                },
            };
            let mut positions = vec![f64::NAN; servos.len()];
            for (servo, value) in &raw.positions_deg {
                let index = body.index_of(servo).ok_or_else(|| MotionError::UnknownServo {
                    file: path(),
                    step: number,
                    servo: servo.clone(),
                    profile: body.profile.to_string(),
                    known: body.names.join(", "),
                })?;
                let column = servos.iter().position(|&s| s == index).ok_or_else(|| MotionError::ExtraServo {
                    file: path(),
                    step: number,
                    servo: servo.clone(),
                })?;
                // Inside the servo's range and the joint's mechanical range of the profile
                // (a quarter of a position step of slack for the two-decimal degrees).
                let (low, high) = body.angle_range_deg(index);
                let (low, high) = (low.max(POSITION_RANGE_DEG.0) - 0.08, high.min(POSITION_RANGE_DEG.1) + 0.08);
                let degrees =
                    as_number(value).filter(|d| (low..=high).contains(d)).ok_or_else(|| MotionError::BadPosition {
                        file: path(),
                        step: number,
                        servo: servo.clone(),
                        value: value.to_string(),
                        min: (low * 100.0).round() / 100.0,
                        max: (high * 100.0).round() / 100.0,
                    })?;
                if let Some(slot) = positions.get_mut(column) {
                    *slot = degrees.to_radians();
                }
            }
            if let Some(column) = positions.iter().position(|p| p.is_nan()) {
                let name = servos.get(column).and_then(|&i| body.names.get(i)).cloned().unwrap_or_default();
                return Err(MotionError::MissingServo { file: path(), step: number, servo: name });
            }
            steps.push(MotionStep { duration_s, positions });
        }
        let name = file.path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        Ok(Motion { name, description: file.description.clone(), servos, steps })
    }

    /// R-MOT-6: the idle motion moves every servo of the body.
    pub fn require_every_servo(&self, path: &Path, body: &ServoNames) -> Result<(), MotionError> {
        let missing: Vec<&str> = (0..body.names.len())
            .filter(|i| !self.servos.contains(i))
            .filter_map(|i| body.names.get(i).map(String::as_str))
            .collect();
        if missing.is_empty() {
            Ok(())
        } else {
            Err(MotionError::IdleIncomplete { file: path.to_path_buf(), missing: missing.join(", ") })
        }
    }
}
