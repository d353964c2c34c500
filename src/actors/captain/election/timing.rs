//! The election's timing, from `[captain]`.

use std::time::Duration;

use crate::actors::captain::params::CaptainParams;

/// The timing of the election.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElectionTiming {
    pub heartbeat: Duration,
    pub follower_timeout: Duration,
    pub lease: Duration,
    pub election_timeout: Duration,
    pub takeover_delay: Duration,
    pub boot_quiet: Duration,
}

impl ElectionTiming {
    pub fn from_params(params: &CaptainParams) -> Self {
        ElectionTiming {
            heartbeat: params.heartbeat(),
            follower_timeout: params.follower_timeout(),
            lease: params.lease(),
            election_timeout: params.election_timeout(),
            takeover_delay: params.takeover_delay(),
            boot_quiet: params.boot_quiet(),
        }
    }
}
