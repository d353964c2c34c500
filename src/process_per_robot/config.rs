//! `[process]`: the world link and the robot report (`configs/defaults/process.toml`).

use std::path::Path;
use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::config::{ConfigError, Layers, Validation};

/// The shipped defaults, with the path they are known by in errors.
pub const PROCESS_DEFAULTS: (&str, &str) =
    ("configs/defaults/process.toml", include_str!("../../configs/defaults/process.toml"));

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProcessConfig {
    pub hello_interval_s: f64,
    pub connect_timeout_s: f64,
    pub bus_response_timeout_ms: f64,
    pub engine_status_period_ms: f64,
    pub report_period_ms: f64,
    pub wait_for_robots_s: f64,
    pub gamecontroller_group: String,
    pub frame_write_timeout_ms: f64,
    pub frame_stall_timeout_ms: f64,
    pub frame_reconnect_interval_ms: f64,
    pub colour_table_poll_ms: f64,
}

impl ProcessConfig {
    /// The defaults, with `file` merged over them when given.
    pub fn load(file: Option<&Path>) -> Result<ProcessConfig, ConfigError> {
        let mut layers = Layers::new();
        layers.add_text(Path::new(PROCESS_DEFAULTS.0), PROCESS_DEFAULTS.1)?;
        if let Some(file) = file {
            layers.add_file(file)?;
        }
        let config: ProcessConfig = layers.section("process")?;
        let mut v = Validation::default();
        config.validate(&mut v);
        layers.check("process", v)?;
        Ok(config)
    }

    pub fn validate(&self, v: &mut Validation) {
        v.range("hello_interval_s", self.hello_interval_s, 0.01, 10.0);
        v.range("connect_timeout_s", self.connect_timeout_s, 0.1, 3600.0);
        v.range("bus_response_timeout_ms", self.bus_response_timeout_ms, 0.1, 1000.0);
        v.range("engine_status_period_ms", self.engine_status_period_ms, 1.0, 1000.0);
        v.range("report_period_ms", self.report_period_ms, 1.0, 10_000.0);
        v.range("wait_for_robots_s", self.wait_for_robots_s, 0.0, 3600.0);
        v.range("frame_write_timeout_ms", self.frame_write_timeout_ms, 1.0, 60_000.0);
        v.range("frame_stall_timeout_ms", self.frame_stall_timeout_ms, 10.0, 60_000.0);
        v.range("frame_reconnect_interval_ms", self.frame_reconnect_interval_ms, 1.0, 60_000.0);
        v.range("colour_table_poll_ms", self.colour_table_poll_ms, 10.0, 60_000.0);
        v.rule(
            "gamecontroller_group",
            self.gamecontroller_group.parse::<std::net::Ipv4Addr>().is_ok_and(|a| a.is_multicast()),
            "an IPv4 multicast address (224.0.0.0/4)",
        );
    }

    pub fn hello_interval(&self) -> Duration {
        Duration::from_secs_f64(self.hello_interval_s)
    }
    pub fn connect_timeout(&self) -> Duration {
        Duration::from_secs_f64(self.connect_timeout_s)
    }
    pub fn bus_response_timeout(&self) -> Duration {
        Duration::from_secs_f64(self.bus_response_timeout_ms / 1000.0)
    }
    pub fn engine_status_period(&self) -> Duration {
        Duration::from_secs_f64(self.engine_status_period_ms / 1000.0)
    }
    pub fn report_period(&self) -> Duration {
        Duration::from_secs_f64(self.report_period_ms / 1000.0)
    }
    pub fn wait_for_robots(&self) -> Duration {
        Duration::from_secs_f64(self.wait_for_robots_s)
    }
    pub fn frame_write_timeout(&self) -> Duration {
        Duration::from_secs_f64(self.frame_write_timeout_ms / 1000.0)
    }
    /// How often a running robot looks at its colour table file for a new table.
    pub fn colour_table_poll(&self) -> Duration {
        Duration::from_secs_f64(self.colour_table_poll_ms / 1000.0)
    }
    /// How a robot waits for its frames.
    pub fn frame_stream(&self) -> crate::net::frame_stream::StreamSettings {
        crate::net::frame_stream::StreamSettings {
            stall_timeout: Duration::from_secs_f64(self.frame_stall_timeout_ms / 1000.0),
            reconnect_interval: Duration::from_secs_f64(self.frame_reconnect_interval_ms / 1000.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_load_and_a_bad_value_names_file_and_key() {
        let config = ProcessConfig::load(None).unwrap();
        assert_eq!(config.gamecontroller_group, "239.255.38.38");
        let dir = std::env::temp_dir().join(format!("csbp-process-config-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("bad.toml");
        std::fs::write(&file, "[process]\nbus_response_timeout_ms = 0.0\n").unwrap();
        let error = ProcessConfig::load(Some(&file)).unwrap_err().to_string();
        assert!(error.contains("bad.toml") && error.contains("bus_response_timeout_ms"), "{error}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
