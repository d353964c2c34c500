//! Errors of motion and offset files: each names the file, and where it applies the step
//! (counted from 1, as a user reads the file) and the servo.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum MotionError {
    #[error("{file}: cannot read the file: {source}")]
    Read {
        file: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{file}: cannot write the file: {source}")]
    Write {
        file: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{file}: not valid TOML: {message}")]
    Syntax { file: PathBuf, message: String },
    #[error("{file}: {message}")]
    Format { file: PathBuf, message: String },
    #[error("{file}: the motion has no steps (expected at least one [[step]])")]
    NoSteps { file: PathBuf },
    #[error("{file}: step {step}: `duration_s` is missing (every step needs its duration in seconds)")]
    MissingDuration { file: PathBuf, step: usize },
    #[error("{file}: step {step}: `duration_s` = {value}: expected a number of seconds in {min} ..= {max}")]
    BadDuration { file: PathBuf, step: usize, value: String, min: f64, max: f64 },
    #[error("{file}: step {step}: unknown servo `{servo}` (the {profile} body has: {known})")]
    UnknownServo { file: PathBuf, step: usize, servo: String, profile: String, known: String },
    #[error("{file}: step {step}: servo `{servo}` is missing (every step lists the servos of step 1)")]
    MissingServo { file: PathBuf, step: usize, servo: String },
    #[error("{file}: step {step}: servo `{servo}` is not in step 1 (every step lists the same servos)")]
    ExtraServo { file: PathBuf, step: usize, servo: String },
    #[error("{file}: step {step}: servo `{servo}` = {value}: expected degrees in {min} ..= {max}")]
    BadPosition { file: PathBuf, step: usize, servo: String, value: String, min: f64, max: f64 },
    #[error("{file}: step {step}: there is no such step (the motion has {steps} steps)")]
    NoSuchStep { file: PathBuf, step: usize, steps: usize },
    #[error("{file}: the motion is for profile {found}, expected {expected}")]
    WrongProfile { file: PathBuf, expected: String, found: String },
    #[error("{file}: the idle motion must move every servo once (R-MOT-6); missing: {missing}")]
    IdleIncomplete { file: PathBuf, missing: String },
    #[error("{file}: offset of unknown servo `{servo}` (the {profile} body has: {known})")]
    UnknownOffsetServo { file: PathBuf, servo: String, profile: String, known: String },
    #[error("{file}: offset of servo `{servo}` = {value}: expected degrees in -{max} ..= {max}")]
    BadOffset { file: PathBuf, servo: String, value: String, max: f64 },
}
