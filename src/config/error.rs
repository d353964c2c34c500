//! Configuration errors: every one names the file, the key and what was expected.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The OS's reason is part of the message (not a separate error source), so that a chain
    /// printed with `{:#}` names it once.
    #[error("{file}: cannot read the file: {reason}")]
    Missing { file: PathBuf, reason: std::io::Error },
    #[error("{file}: not valid TOML: {message}")]
    Syntax { file: PathBuf, message: String },
    #[error("{file}: key `{key}`: {message}")]
    WrongType { file: PathBuf, key: String, message: String },
    #[error("{file}: unknown key `{key}` (expected one of: {expected})")]
    UnknownKey { file: PathBuf, key: String, expected: String },
    #[error("{file}: key `{key}` is missing")]
    MissingKey { file: PathBuf, key: String },
    #[error("{file}: key `{key}` = {value}: out of range, expected {expected}")]
    OutOfRange { file: PathBuf, key: String, value: String, expected: String },
    #[error("{file}: key `{key}`: {message}")]
    Invalid { file: PathBuf, key: String, message: String },
}

/// Collects range and consistency problems of a loaded section, by key path. Keys are
/// relative to the sections entered with [`Validation::section`] / [`Validation::within`].
#[derive(Debug, Default)]
pub struct Validation {
    problems: Vec<Problem>,
    /// The sections entered so far, outermost first.
    path: Vec<String>,
}

#[derive(Debug, Clone)]
pub struct Problem {
    pub key: String,
    pub value: String,
    pub expected: String,
    /// A range problem (`OutOfRange`) or another rule (`Invalid`).
    pub is_range: bool,
}

impl Validation {
    /// The full key path of `key` in the current section.
    fn full_key(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path.join("."))
        }
    }

    /// Checks `parameters` as the sub-section `name` of the current section.
    pub fn section<T: super::Validate + ?Sized>(&mut self, name: &str, parameters: &T) {
        self.within(name, |v| parameters.validate(v));
    }

    /// Runs `checks` inside the sub-section `name` (for rules that need values from elsewhere).
    pub fn within(&mut self, name: &str, checks: impl FnOnce(&mut Validation)) {
        self.path.push(name.to_string());
        checks(self);
        self.path.pop();
    }

    /// Checks `low <= value <= high`.
    pub fn range<T: PartialOrd + std::fmt::Display>(&mut self, key: &str, value: T, low: T, high: T) {
        if !(value >= low && value <= high) {
            self.problems.push(Problem {
                key: self.full_key(key),
                value: value.to_string(),
                expected: format!("{low} ..= {high}"),
                is_range: true,
            });
        }
    }

    /// Records a rule that does not hold.
    pub fn rule(&mut self, key: &str, holds: bool, message: &str) {
        if !holds {
            self.problems.push(Problem {
                key: self.full_key(key),
                value: String::new(),
                expected: message.to_string(),
                is_range: false,
            });
        }
    }

    pub fn into_problems(self) -> Vec<Problem> {
        self.problems
    }
}
