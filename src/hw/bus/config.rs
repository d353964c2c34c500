//! `[hardware.servo_bus]`: how the controller talks to the servos. Validation keys carry the
//! `servo_bus.` prefix (the section is always nested in `[hardware]`).

use serde::{Deserialize, Serialize};

use crate::config::Validation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ServoBusConfig {
    /// How long to wait for a status packet after an instruction, µs.
    pub response_timeout_us: u32,
    /// Further tries after a missing or damaged answer (0 = one try only).
    pub retries: u8,
    /// The status return level the servos are set to: 0 only PING answers, 1 PING and READ,
    /// 2 every instruction.
    pub status_return_level: u8,
    /// The servos' return delay time, µs (written in 2 µs units to address 5).
    pub return_delay_us: u32,
}

impl ServoBusConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("servo_bus.response_timeout_us", self.response_timeout_us, 100, 1_000_000);
        v.range("servo_bus.retries", self.retries, 0, 10);
        v.range("servo_bus.status_return_level", self.status_return_level, 0, 2);
        v.range("servo_bus.return_delay_us", self.return_delay_us, 0, 508);
        v.rule("servo_bus.return_delay_us", self.return_delay_us % 2 == 0, "an even number (2 µs units)");
    }

    /// The return delay register value (2 µs units).
    pub fn return_delay_register(&self) -> u8 {
        (self.return_delay_us / 2).min(254) as u8
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use crate::config::{default_layers, Validation};
    use crate::hw::config::HardwareConfig;

    fn check(robot_file: &str) -> Result<HardwareConfig, String> {
        let mut layers = default_layers().map_err(|e| e.to_string())?;
        layers.add_text(Path::new("robot1.toml"), robot_file).map_err(|e| e.to_string())?;
        let hardware: HardwareConfig = layers.section("hardware").map_err(|e| e.to_string())?;
        let mut v = Validation::default();
        hardware.validate(&mut v);
        layers.check("hardware", v).map_err(|e| e.to_string())?;
        Ok(hardware)
    }

    #[test]
    fn the_defaults_are_valid() {
        let hardware = check("");
        assert_eq!(hardware.as_ref().map(|h| (h.baud_rate, h.servo_bus.status_return_level)), Ok((1_000_000, 2)));
        assert_eq!(hardware.map(|h| h.servo_bus.return_delay_register()), Ok(10));
    }

    #[test]
    fn a_bad_value_names_the_file_and_the_key() {
        let error = check("[hardware.servo_bus]\nstatus_return_level = 3\n").err().unwrap_or_default();
        assert!(error.contains("robot1.toml") && error.contains("hardware.servo_bus.status_return_level"), "{error}");
        let error = check("[hardware.servo_bus]\nreturn_delay_us = 21\n").err().unwrap_or_default();
        assert!(error.contains("hardware.servo_bus.return_delay_us") && error.contains("even"), "{error}");
        let error = check("[hardware.servo_bus]\nretry = 1\n").err().unwrap_or_default();
        assert!(error.contains("unknown key") && error.contains("retry"), "{error}");
    }
}
