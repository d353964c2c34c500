//! A robot's servo offsets (R-MOT-2): the file its `[hardware] offsets` key names, read against
//! the body profile of its generation. Loaded once when the configuration is validated, so a
//! missing file, an unknown servo or an offset out of range stops the start naming the offset
//! file, the servo and the configuration key.

use std::path::Path;

use super::robot_config::RobotConfig;
use crate::hw::motion::{BodyLayout, Offsets};
use crate::hw::servo::profile::BodyProfile;

/// The configuration key naming the offset file.
pub const OFFSETS_KEY: &str = "hardware.offsets";

/// The robot's offsets; None when its configuration names no offset file.
pub fn robot_offsets(config: &RobotConfig) -> Result<Option<Offsets>, String> {
    let file = config.hardware.offsets.trim();
    if file.is_empty() {
        return Ok(None);
    }
    let profile = BodyProfile::shipped(config.robot.generation).map_err(|e| format!("body profile: {e}"))?;
    let layout = BodyLayout::from_profile(&profile);
    Offsets::load(Path::new(file), &layout).map(Some).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config_with(offsets: &str) -> RobotConfig {
        let file = Path::new("configs/two_wings/robot1.toml");
        let mut config = crate::assembly::robot_config::load_robot(file).unwrap_or_else(|e| panic!("{e}"));
        config.hardware.offsets = offsets.to_string();
        config
    }

    #[test]
    fn no_file_no_offsets_and_the_shipped_example_gives_its_degrees() {
        assert_eq!(robot_offsets(&config_with("")), Ok(None));
        let offsets = robot_offsets(&config_with("configs/offsets/example_2009.toml"))
            .unwrap_or_else(|e| panic!("{e}"))
            .unwrap_or_else(|| panic!("offsets"));
        assert!(offsets.radians.iter().any(|r| (r.to_degrees() - 1.5).abs() < 1e-9));
    }
}
