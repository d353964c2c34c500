//! The report's tunables: named, with their defaults and the ranges they are checked against.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ReportSettings {
    /// Heat map cell edge (metres).
    pub heat_map_cell_m: f64,
    /// A robot seen moving faster than this between two position samples was moved by hand (a
    /// teleport): its trajectory breaks there (m/s). Robots walk well below 1 m/s.
    pub jump_speed_m_s: f64,
    /// Trajectory points closer than this to the previous drawn point are left out (metres).
    pub trajectory_step_m: f64,
}

impl Default for ReportSettings {
    fn default() -> Self {
        ReportSettings { heat_map_cell_m: 0.5, jump_speed_m_s: 2.0, trajectory_step_m: 0.03 }
    }
}

impl ReportSettings {
    /// Checks every value against its range; the error names the setting, the value and the range.
    pub fn validate(&self) -> anyhow::Result<()> {
        let check = |name: &str, value: f64, low: f64, high: f64| {
            anyhow::ensure!(
                value.is_finite() && (low..=high).contains(&value),
                "report setting `{name}` = {value}: out of range, expected {low} ..= {high}"
            );
            Ok(())
        };
        check("heat_map_cell_m", self.heat_map_cell_m, 0.05, 2.0)?;
        check("jump_speed_m_s", self.jump_speed_m_s, 0.5, 50.0)?;
        check("trajectory_step_m", self.trajectory_step_m, 0.0, 0.5)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_valid_and_a_bad_value_is_named() {
        assert!(ReportSettings::default().validate().is_ok());
        let bad = ReportSettings { heat_map_cell_m: 0.0, ..ReportSettings::default() };
        let message = bad.validate().err().map(|e| e.to_string()).unwrap_or_default();
        assert!(message.contains("heat_map_cell_m") && message.contains("0.05"), "{message}");
    }
}
