//! The motion file format (R-MOT-1): human-editable TOML, one file per motion and body profile.
//!
//! ```toml
//! description = "Raise both arms forwards (the stand-up test, R-BEH-3)."
//! profile = 2009
//!
//! [[step]]
//! duration_s = 0.8          # time to reach this step's positions
//! [step.positions_deg]      # degrees from the servo's centre (512), before the robot's offsets
//! left_shoulder_pitch = 90.0
//! right_shoulder_pitch = -90.0
//! ```
//!
//! Step 1 names the servos the motion moves; every later step lists the same servos (the thesis'
//! matrix of m steps × n servos plus a duration per step). Servo names are those of the body
//! profile. [`MotionFile::to_text`] writes the same layout back.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use toml::Value;

use super::error::MotionError;

/// A motion file as written, not yet checked against a body.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionFile {
    pub path: PathBuf,
    pub description: String,
    /// The body profile the motion was recorded on (2008 or 2009).
    pub profile: u16,
    pub steps: Vec<RawStep>,
}

/// One step as written: its duration and (servo name, degrees) in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct RawStep {
    /// None when the file gives no duration (an error when checked).
    pub duration_s: Option<Value>,
    pub positions_deg: Vec<(String, Value)>,
}

impl MotionFile {
    pub fn load(path: &Path) -> Result<MotionFile, MotionError> {
        let text = crate::assets::read_to_string(path)
            .map_err(|source| MotionError::Read { file: path.to_path_buf(), source })?;
        MotionFile::parse(path, &text)
    }

    /// Parses the text of a motion file; `path` names it in errors.
    pub fn parse(path: &Path, text: &str) -> Result<MotionFile, MotionError> {
        let file = || path.to_path_buf();
        let table: toml::Table =
            text.parse().map_err(|e: toml::de::Error| MotionError::Syntax { file: file(), message: e.to_string() })?;
        let format = |message: String| MotionError::Format { file: file(), message };
        let mut description = String::new();
        let mut profile = None;
        let mut steps = Vec::new();
        for (key, value) in table {
            match (key.as_str(), value) {
                ("description", Value::String(text)) => description = text,
                ("profile", Value::Integer(year)) => {
                    profile = Some(
                        u16::try_from(year)
                            .map_err(|_| format(format!("`profile` = {year}: expected 2008 or 2009")))?,
                    )
                }
                ("step", Value::Array(items)) => {
                    for (index, item) in items.into_iter().enumerate() {
                        steps.push(parse_step(item, index + 1).map_err(format)?);
                    }
                }
                ("description" | "profile" | "step", other) => {
                    return Err(format(format!("key `{key}` has the wrong type ({})", other.type_str())))
                }
                (other, _) => {
                    return Err(format(format!("unknown key `{other}` (expected description, profile, [[step]])")))
                }
            }
        }
        let profile = profile.ok_or_else(|| format("key `profile` is missing (2008 or 2009)".to_string()))?;
        if steps.is_empty() {
            return Err(MotionError::NoSteps { file: file() });
        }
        Ok(MotionFile { path: path.to_path_buf(), description, profile, steps })
    }

    /// The file's text in the canonical layout.
    pub fn to_text(&self) -> String {
        let mut out = String::new();
        for line in self.description.lines() {
            let _ = writeln!(out, "# {line}");
        }
        let _ = writeln!(out, "description = {}", Value::String(self.description.clone()));
        let _ = writeln!(out, "profile = {}", self.profile);
        for (index, step) in self.steps.iter().enumerate() {
            let _ = writeln!(out, "\n# step {}", index + 1);
            let _ = writeln!(out, "[[step]]");
            if let Some(duration) = &step.duration_s {
                let _ = writeln!(out, "duration_s = {}", number_text(duration));
            }
            let _ = writeln!(out, "[step.positions_deg]");
            for (servo, value) in &step.positions_deg {
                let _ = writeln!(out, "{servo} = {}", number_text(value));
            }
        }
        out
    }

    /// Writes the file back in the canonical layout.
    pub fn save(&self, path: &Path) -> Result<(), MotionError> {
        std::fs::write(path, self.to_text()).map_err(|source| MotionError::Write { file: path.to_path_buf(), source })
    }
}

fn parse_step(item: Value, step: usize) -> Result<RawStep, String> {
    let Value::Table(table) = item else {
        return Err(format!("step {step}: expected a [[step]] table"));
    };
    let mut duration_s = None;
    let mut positions_deg = Vec::new();
    for (key, value) in table {
        match (key.as_str(), value) {
            ("duration_s", value) => duration_s = Some(value),
            ("positions_deg", Value::Table(positions)) => positions_deg.extend(positions),
            ("positions_deg", _) => {
                return Err(format!("step {step}: `positions_deg` must be a table of servo = degrees"))
            }
            (other, _) => {
                return Err(format!("step {step}: unknown key `{other}` (expected duration_s, [step.positions_deg])"))
            }
        }
    }
    Ok(RawStep { duration_s, positions_deg })
}

/// A number as the file shows it: degrees and seconds with two decimals.
fn number_text(value: &Value) -> String {
    match value {
        Value::Float(x) => format!("{x:.2}"),
        Value::Integer(i) => format!("{i}.0"),
        other => other.to_string(),
    }
}

/// A number from the file (integers are accepted where degrees or seconds are expected).
pub fn as_number(value: &Value) -> Option<f64> {
    match value {
        Value::Float(x) if x.is_finite() => Some(*x),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}
