//! `[network]` configuration: team packets over UDP multicast.

use serde::{Deserialize, Serialize};

use crate::config::Validation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkConfig {
    /// Multicast group of the team packets.
    pub group: String,
    pub port: u16,
    /// Team packets per second.
    pub send_rate_hz: f64,
    /// A teammate silent for longer than this is lost (seconds).
    pub teammate_timeout_s: f64,
}

impl NetworkConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.rule(
            "group",
            self.group.parse::<std::net::Ipv4Addr>().is_ok_and(|a| a.is_multicast()),
            "an IPv4 multicast address (224.0.0.0/4)",
        );
        v.range("port", self.port, 1024, 65535);
        v.range("send_rate_hz", self.send_rate_hz, 0.1, 100.0);
        v.range("teammate_timeout_s", self.teammate_timeout_s, 0.1, 60.0);
    }
}
