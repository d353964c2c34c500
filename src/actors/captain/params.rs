//! `[captain]`: the named parameters of captain mode (R-EXT-1). Each is documented in
//! `configs/defaults/captain.toml`.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::config::{Layers, Validate, Validation};

/// The defaults file of this section (not yet in `crate::config::DEFAULTS`: the lead registers it).
pub const DEFAULTS_FILE: (&str, &str) =
    ("configs/defaults/captain.toml", include_str!("../../../configs/defaults/captain.toml"));

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaptainParams {
    /// Re-evaluation period of the captain actor, seconds.
    pub tick_s: f64,
    /// A new plan (epoch) this often while captain, seconds.
    pub heartbeat_s: f64,
    /// Followers do not vote anew until they have not heard their captain for this long, seconds.
    pub follower_timeout_s: f64,
    /// A captain issues only while a majority acknowledged a plan younger than this, seconds.
    pub lease_s: f64,
    /// A candidate without a majority tries again with a new term after this long, seconds.
    pub election_timeout_s: f64,
    /// A lower-numbered robot alive and unpenalised this long takes over, seconds.
    pub takeover_delay_s: f64,
    /// After start, listen this long before voting or standing, seconds.
    pub boot_quiet_s: f64,
    /// Followers take a plan younger than this, seconds.
    pub plan_freshness_s: f64,
    /// `[captain.assignment]`: the time-to-reach-the-ball estimate and its hysteresis.
    pub assignment: AssignmentParams,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AssignmentParams {
    pub walk_speed_mps: f64,
    pub turn_speed_radps: f64,
    pub fallen_penalty_s: f64,
    pub ball_not_seen_penalty_s: f64,
    pub ball_seen_max_age_s: f64,
    pub no_position_penalty_s: f64,
    pub striker_bonus_s: f64,
    pub keep_bonus_s: f64,
    pub min_hold_s: f64,
}

fn seconds(s: f64) -> Duration {
    Duration::from_secs_f64(if s.is_finite() && s > 0.0 { s } else { 0.0 })
}

impl CaptainParams {
    /// The section from merged layers (the defaults file alone, or a robot's layers).
    pub fn from_layers(layers: &Layers) -> Result<Self, crate::config::ConfigError> {
        let params: CaptainParams = layers.section("captain")?;
        let mut v = Validation::default();
        params.validate(&mut v);
        layers.check("captain", v)?;
        Ok(params)
    }

    /// The values of `configs/defaults/captain.toml`.
    pub fn defaults() -> Result<Self, crate::config::ConfigError> {
        let mut layers = Layers::new();
        layers.add_text(std::path::Path::new(DEFAULTS_FILE.0), DEFAULTS_FILE.1)?;
        Self::from_layers(&layers)
    }

    pub fn tick(&self) -> Duration {
        seconds(self.tick_s)
    }
    pub fn heartbeat(&self) -> Duration {
        seconds(self.heartbeat_s)
    }
    pub fn follower_timeout(&self) -> Duration {
        seconds(self.follower_timeout_s)
    }
    pub fn lease(&self) -> Duration {
        seconds(self.lease_s)
    }
    pub fn election_timeout(&self) -> Duration {
        seconds(self.election_timeout_s)
    }
    pub fn takeover_delay(&self) -> Duration {
        seconds(self.takeover_delay_s)
    }
    pub fn boot_quiet(&self) -> Duration {
        seconds(self.boot_quiet_s)
    }
    pub fn plan_freshness(&self) -> Duration {
        seconds(self.plan_freshness_s)
    }
}

impl Validate for CaptainParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.tick_s, 0.001, 1.0);
        crate::check_range!(v, self.heartbeat_s, 0.01, 2.0);
        crate::check_range!(v, self.follower_timeout_s, 0.05, 30.0);
        crate::check_range!(v, self.lease_s, 0.02, 30.0);
        v.rule("lease_s", self.lease_s < self.follower_timeout_s, "a lease shorter than follower_timeout_s");
        v.rule(
            "tick_s",
            self.tick_s <= self.follower_timeout_s - self.lease_s,
            "a tick no longer than follower_timeout_s - lease_s (the old captain stops in time)",
        );
        crate::check_range!(v, self.election_timeout_s, 0.05, 30.0);
        crate::check_range!(v, self.takeover_delay_s, 0.0, 60.0);
        crate::check_range!(v, self.boot_quiet_s, 0.0, 30.0);
        crate::check_range!(v, self.plan_freshness_s, 0.05, 30.0);
        v.section("assignment", &self.assignment);
    }
}

impl Validate for AssignmentParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.walk_speed_mps, 0.01, 5.0);
        crate::check_range!(v, self.turn_speed_radps, 0.01, 20.0);
        crate::check_range!(v, self.fallen_penalty_s, 0.0, 120.0);
        crate::check_range!(v, self.ball_not_seen_penalty_s, 0.0, 120.0);
        crate::check_range!(v, self.ball_seen_max_age_s, 0.0, 60.0);
        crate::check_range!(v, self.no_position_penalty_s, 0.0, 600.0);
        crate::check_range!(v, self.striker_bonus_s, 0.0, 60.0);
        crate::check_range!(v, self.keep_bonus_s, 0.0, 60.0);
        crate::check_range!(v, self.min_hold_s, 0.0, 60.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_file_parses_and_is_valid() {
        let params = CaptainParams::defaults().expect("captain defaults");
        assert!(params.lease() < params.follower_timeout());
    }
}
