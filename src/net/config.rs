//! `[network]` configuration: team packets over UDP multicast, their authentication, the
//! message budget, and the GameController link (`[network.gamecontroller]`).
//! Every key is documented in `configs/defaults/network.toml`.

use serde::{Deserialize, Serialize};

use crate::config::Validation;

/// How team packets are authenticated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Authentication {
    /// Truncated HMAC-SHA256 with the team key `key` (the only safe choice on a shared field network).
    #[serde(rename = "hmac-sha256")]
    HmacSha256,
    /// Explicit opt-out: packets are tagged with the empty key, anybody can forge them.
    #[serde(rename = "none-insecure")]
    NoneInsecure,
}

/// A goal colour as the configuration spells it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GoalColourName {
    Yellow,
    Blue,
}

impl From<GoalColourName> for crate::world::percepts::GoalColour {
    fn from(name: GoalColourName) -> Self {
        match name {
            GoalColourName::Yellow => crate::world::percepts::GoalColour::Yellow,
            GoalColourName::Blue => crate::world::percepts::GoalColour::Blue,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NetworkConfig {
    /// Multicast group of the team packets.
    pub group: String,
    pub port: u16,
    /// IPv4 address of the interface to send on and join the group on ("0.0.0.0": the kernel's choice).
    pub interface: String,
    /// Multicast TTL (0: this host only, 1: this link).
    pub ttl: u32,
    /// Team packets per second.
    pub send_rate_hz: f64,
    /// A teammate silent for longer than this is lost (seconds).
    pub teammate_timeout_s: f64,
    pub authentication: Authentication,
    /// The team key, hex ("" = not set; required with `authentication = "hmac-sha256"`).
    pub key: String,
    /// Packets this robot may send in a game (0: no budget).
    pub message_budget: u32,
    /// Below this many remaining messages the send rate falls in proportion to what is left.
    pub budget_slow_below: u32,
    /// At most one warning about malformed packets per this many seconds.
    pub malformed_warning_interval_s: f64,
    pub gamecontroller: GameControllerConfig,
}

/// `[network.gamecontroller]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GameControllerConfig {
    /// UDP port the GameController broadcasts its data on.
    pub port: u16,
    /// Also join this multicast group for GameController packets ("": broadcast/unicast only;
    /// the simulated referee of `csbp world` sends to a group so every robot process hears it).
    pub listen_group: String,
    /// UDP port of the GameController for our return messages.
    pub return_port: u16,
    /// Return messages (ALIVE) per second.
    pub return_rate_hz: f64,
    /// A controller silent for longer than this (seconds) may be replaced by another one.
    pub source_timeout_s: f64,
    /// A packet that reverts the last change (phase back, score down, half back) is applied only
    /// when this many consecutive packets agree.
    pub confirm_packets: u32,
    /// After this many consecutive packets with older packet numbers, the numbering is taken
    /// as restarted.
    pub resync_after_packets: u32,
    /// The goal the blue team attacks in the first half (sides swap at half time).
    pub blue_first_half_opponent_goal: GoalColourName,
}

/// Smallest and largest accepted HMAC key (bytes).
pub const KEY_BYTES: (usize, usize) = (16, 64);

impl NetworkConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.rule(
            "group",
            self.group.parse::<std::net::Ipv4Addr>().is_ok_and(|a| a.is_multicast()),
            "an IPv4 multicast address (224.0.0.0/4)",
        );
        v.range("port", self.port, 1024, 65535);
        v.rule(
            "interface",
            self.interface.parse::<std::net::Ipv4Addr>().is_ok_and(|a| !a.is_multicast()),
            "the IPv4 address of a local interface, or \"0.0.0.0\"",
        );
        v.range("ttl", self.ttl, 0, 255);
        v.range("send_rate_hz", self.send_rate_hz, 0.1, 100.0);
        v.range("teammate_timeout_s", self.teammate_timeout_s, 0.1, 60.0);
        if self.authentication == Authentication::HmacSha256 {
            v.rule(
                "key",
                self.key_bytes().is_ok(),
                "a team key of 32 to 128 hex digits (16 to 64 bytes), set in the team file; \
                 to run without authentication set authentication = \"none-insecure\"",
            );
        }
        v.range("message_budget", self.message_budget, 0, 1_000_000);
        v.range("budget_slow_below", self.budget_slow_below, 0, 1_000_000);
        v.range("malformed_warning_interval_s", self.malformed_warning_interval_s, 0.1, 3600.0);
        let gc = &self.gamecontroller;
        v.range("gamecontroller.port", gc.port, 1, 65535);
        v.rule(
            "gamecontroller.listen_group",
            gc.listen_group.is_empty() || gc.listen_group.parse::<std::net::Ipv4Addr>().is_ok_and(|a| a.is_multicast()),
            "\"\" or an IPv4 multicast address (224.0.0.0/4)",
        );
        v.range("gamecontroller.return_port", gc.return_port, 1, 65535);
        v.range("gamecontroller.return_rate_hz", gc.return_rate_hz, 0.1, 10.0);
        v.range("gamecontroller.source_timeout_s", gc.source_timeout_s, 0.5, 60.0);
        v.range("gamecontroller.confirm_packets", gc.confirm_packets, 1, 20);
        v.range("gamecontroller.resync_after_packets", gc.resync_after_packets, 1, 100);
    }

    /// The team key decoded from hex.
    pub fn key_bytes(&self) -> Result<Vec<u8>, String> {
        let key = decode_hex(self.key.trim())?;
        if key.len() < KEY_BYTES.0 || key.len() > KEY_BYTES.1 {
            return Err(format!("the key has {} bytes, expected {} to {}", key.len(), KEY_BYTES.0, KEY_BYTES.1));
        }
        Ok(key)
    }
}

/// Decodes a hex string (upper or lower case, even length).
pub fn decode_hex(text: &str) -> Result<Vec<u8>, String> {
    if text.len() % 2 != 0 {
        return Err(format!("odd number of hex digits ({})", text.len()));
    }
    let digit = |c: u8| -> Result<u8, String> {
        match c {
            b'0'..=b'9' => Ok(c - b'0'),
            b'a'..=b'f' => Ok(c - b'a' + 10),
            b'A'..=b'F' => Ok(c - b'A' + 10),
            other => Err(format!("`{}` is not a hex digit", other as char)),
        }
    };
    text.as_bytes().chunks(2).map(|pair| Ok(digit(pair[0])? << 4 | digit(pair[1])?)).collect()
}
