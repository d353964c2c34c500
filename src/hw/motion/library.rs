//! The static motions of one body profile, loaded and checked from
//! `<directory>/<profile>/<name>.toml` (file stems from [`StaticMotion::file_name`]).

use std::path::{Path, PathBuf};

use super::check::Motion;
use super::error::MotionError;
use super::ServoNames;
use crate::vocabulary::body::StaticMotion;

/// The folder of the shipped motion files (relative: see [`crate::assets`]).
pub const SHIPPED_DIRECTORY: &str = "configs/motions";

/// All seven static motions of a body, in [`StaticMotion::ALL`] order.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionLibrary {
    profile: u16,
    motions: Vec<Motion>,
}

impl MotionLibrary {
    /// The file of `motion` for `profile` under `directory` (e.g. `configs/motions`).
    pub fn path_of(directory: &Path, profile: u16, motion: StaticMotion) -> PathBuf {
        directory.join(profile.to_string()).join(format!("{}.toml", motion.file_name()))
    }

    /// Loads every motion; the first problem is the error (naming file, step and servo).
    pub fn load(directory: &Path, body: &ServoNames) -> Result<MotionLibrary, MotionError> {
        let mut motions = Vec::with_capacity(StaticMotion::ALL.len());
        for motion in StaticMotion::ALL {
            let path = MotionLibrary::path_of(directory, body.profile, motion);
            let checked = Motion::load(&path, body)?;
            if motion == StaticMotion::Idle {
                checked.require_every_servo(&path, body)?;
            }
            motions.push(checked);
        }
        Ok(MotionLibrary { profile: body.profile, motions })
    }

    /// The library of the motion files shipped with csbp: `configs/motions/`, found as
    /// [`crate::assets`] finds files (working directory, asset directory, built into the binary).
    pub fn shipped(body: &ServoNames) -> Result<MotionLibrary, MotionError> {
        MotionLibrary::load(Path::new(SHIPPED_DIRECTORY), body)
    }

    /// The body profile the motions were checked against.
    pub fn profile(&self) -> u16 {
        self.profile
    }

    pub fn index_of(motion: StaticMotion) -> usize {
        StaticMotion::ALL.iter().position(|&m| m == motion).unwrap_or(0)
    }

    pub fn get(&self, motion: StaticMotion) -> Option<&Motion> {
        self.motions.get(MotionLibrary::index_of(motion))
    }

    pub fn by_index(&self, index: usize) -> Option<&Motion> {
        self.motions.get(index)
    }
}
