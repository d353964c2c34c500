//! Editing a motion file in place (`csbp motion edit`): one servo's position in one step is
//! changed; comments, order and layout of the rest of the file stay as the user wrote them.

use std::path::Path;

use super::check::Motion;
use super::error::MotionError;
use super::file::MotionFile;
use super::ServoNames;

/// Sets `servo` in step `step` (counted from 1) to `degrees` and writes the file back. The file
/// is checked against the body before and after, so a bad edit never reaches the disk.
pub fn set_position(
    path: &Path,
    body: &ServoNames,
    step: usize,
    servo: &str,
    degrees: f64,
) -> Result<Motion, MotionError> {
    let text =
        std::fs::read_to_string(path).map_err(|source| MotionError::Read { file: path.to_path_buf(), source })?;
    let edited = edit_text(path, &text, body, step, servo, degrees)?;
    let motion = Motion::check(&MotionFile::parse(path, &edited)?, body)?;
    std::fs::write(path, edited).map_err(|source| MotionError::Write { file: path.to_path_buf(), source })?;
    Ok(motion)
}

/// The edited text (not written).
pub fn edit_text(
    path: &Path,
    text: &str,
    body: &ServoNames,
    step: usize,
    servo: &str,
    degrees: f64,
) -> Result<String, MotionError> {
    let file = || path.to_path_buf();
    let motion = Motion::check(&MotionFile::parse(path, text)?, body)?;
    if step == 0 || step > motion.steps.len() {
        return Err(MotionError::NoSuchStep { file: file(), step, steps: motion.steps.len() });
    }
    let Some(index) = body.index_of(servo) else {
        return Err(MotionError::UnknownServo {
            file: file(),
            step,
            servo: servo.to_string(),
            profile: body.profile.to_string(),
            known: body.names.join(", "),
        });
    };
    if motion.column_of(index).is_none() {
        return Err(MotionError::ExtraServo { file: file(), step, servo: servo.to_string() });
    }
    let mut document: toml_edit::DocumentMut =
        text.parse().map_err(|e: toml_edit::TomlError| MotionError::Syntax { file: file(), message: e.to_string() })?;
    let positions = document
        .get_mut("step")
        .and_then(|item| item.as_array_of_tables_mut())
        .and_then(|steps| steps.get_mut(step - 1))
        .and_then(|table| table.get_mut("positions_deg"))
        .and_then(|item| item.as_table_like_mut())
        .ok_or_else(|| MotionError::Format {
            file: file(),
            message: format!("step {step}: no [step.positions_deg] table"),
        })?;
    let rounded = (degrees * 100.0).round() / 100.0;
    let mut value = toml_edit::value(rounded);
    // Keep the comment or spacing that followed the old value.
    if let Some(old) = positions.get(servo).and_then(|item| item.as_value()) {
        let decor = old.decor().clone();
        if let Some(new) = value.as_value_mut() {
            *new.decor_mut() = decor;
        }
    }
    positions.insert(servo, value);
    Ok(document.to_string())
}
