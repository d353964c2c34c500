//! Layered TOML: defaults, then the team file, then the robot file, each key remembered with
//! the file it came from, so an error can name the file to fix.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;
use toml::{Table, Value};

use super::error::{ConfigError, Validation};

/// A merged TOML document and, per dotted key, the file that set it last.
#[derive(Debug, Default, Clone)]
pub struct Layers {
    merged: Table,
    origin: BTreeMap<String, PathBuf>,
    files: Vec<PathBuf>,
}

impl Layers {
    pub fn new() -> Self {
        Self::default()
    }

    /// Reads a file and merges it over what is there.
    pub fn add_file(&mut self, path: &Path) -> Result<(), ConfigError> {
        let text = crate::assets::read_to_string(path)
            .map_err(|reason| ConfigError::Missing { file: path.to_path_buf(), reason })?;
        self.add_text(path, &text)
    }

    /// Merges TOML text over what is there; `label` names it in errors.
    pub fn add_text(&mut self, label: &Path, text: &str) -> Result<(), ConfigError> {
        let table: Table = text
            .parse()
            .map_err(|e: toml::de::Error| ConfigError::Syntax { file: label.to_path_buf(), message: e.to_string() })?;
        self.files.push(label.to_path_buf());
        merge(&mut self.merged, table, "", label, &mut self.origin);
        Ok(())
    }

    /// The value at a dotted key, if any.
    pub fn get(&self, key: &str) -> Option<&Value> {
        let mut parts = key.split('.');
        let mut value = self.merged.get(parts.next()?)?;
        for part in parts {
            value = value.as_table()?.get(part)?;
        }
        Some(value)
    }

    /// The file a key (or the nearest table around it) came from.
    pub fn file_of(&self, key: &str) -> PathBuf {
        let mut probe = key.to_string();
        loop {
            if let Some(file) = self.origin.get(&probe) {
                return file.clone();
            }
            // A key inside a table: look for any key below it.
            if let Some((k, file)) = self.origin.range(format!("{probe}.")..).next() {
                if k.starts_with(&format!("{probe}.")) {
                    return file.clone();
                }
            }
            match probe.rfind('.') {
                Some(i) => probe.truncate(i),
                None => return self.files.last().cloned().unwrap_or_default(),
            }
        }
    }

    /// Deserialises the section at `key` (the whole document when empty), rejecting unknown
    /// keys and wrong types with the file and key named.
    pub fn section<T: DeserializeOwned>(&self, key: &str) -> Result<T, ConfigError> {
        let value = if key.is_empty() {
            Value::Table(self.merged.clone())
        } else {
            match self.get(key) {
                Some(v) => v.clone(),
                None => {
                    return Err(ConfigError::MissingKey { file: self.file_of(key), key: key.to_string() });
                }
            }
        };
        let result: Result<T, serde_path_to_error::Error<toml::de::Error>> = serde_path_to_error::deserialize(value);
        result.map_err(|err| self.explain(key, err))
    }

    /// Turns validation problems of the section at `key` into the first error.
    pub fn check(&self, key: &str, validation: Validation) -> Result<(), ConfigError> {
        match validation.into_problems().into_iter().next() {
            None => Ok(()),
            Some(problem) => {
                let full = join(key, &problem.key);
                let file = self.file_of(&full);
                Err(if problem.is_range {
                    ConfigError::OutOfRange { file, key: full, value: problem.value, expected: problem.expected }
                } else {
                    ConfigError::Invalid { file, key: full, message: problem.expected }
                })
            }
        }
    }

    fn explain(&self, section: &str, err: serde_path_to_error::Error<toml::de::Error>) -> ConfigError {
        let path = err.path().to_string();
        let path = if path == "." { String::new() } else { path };
        let message = err.inner().message().to_string();
        let at = join(section, &path);
        if let Some(rest) = message.strip_prefix("unknown field `") {
            let (field, tail) = rest.split_once('`').unwrap_or((rest, ""));
            let key = ending_in(&at, field);
            let expected = tail.trim_start_matches(", expected ").trim_start_matches("one of ").to_string();
            return ConfigError::UnknownKey { file: self.file_of(&key), key, expected };
        }
        if let Some(rest) = message.strip_prefix("missing field `") {
            let field = rest.split('`').next().unwrap_or(rest);
            let key = ending_in(&at, field);
            return ConfigError::MissingKey { file: self.file_of(&key), key };
        }
        ConfigError::WrongType { file: self.file_of(&at), key: at, message }
    }
}

/// The key of `field` at `at`: the error path already ends in the field for some errors (an
/// unknown key inside a section) and not for others, so the field is appended only once.
fn ending_in(at: &str, field: &str) -> String {
    if at == field || at.ends_with(&format!(".{field}")) {
        at.to_string()
    } else {
        join(at, field)
    }
}

fn join(a: &str, b: &str) -> String {
    match (a.is_empty(), b.is_empty()) {
        (true, _) => b.to_string(),
        (_, true) => a.to_string(),
        _ => format!("{a}.{b}"),
    }
}

fn merge(into: &mut Table, from: Table, prefix: &str, file: &Path, origin: &mut BTreeMap<String, PathBuf>) {
    for (key, value) in from {
        let path = join(prefix, &key);
        match (into.get_mut(&key), value) {
            (Some(Value::Table(existing)), Value::Table(incoming)) => merge(existing, incoming, &path, file, origin),
            (_, value) => {
                record(&value, &path, file, origin);
                into.insert(key, value);
            }
        }
    }
}

fn record(value: &Value, path: &str, file: &Path, origin: &mut BTreeMap<String, PathBuf>) {
    origin.insert(path.to_string(), file.to_path_buf());
    if let Value::Table(table) = value {
        for (k, v) in table {
            record(v, &join(path, k), file, origin);
        }
    }
}
