//! The packet tag: HMAC-SHA256 (crates `hmac` + `sha2`) truncated to 16 bytes, checked in
//! constant time.

use hmac::{Hmac, Mac};
use sha2::Sha256;

use crate::net::config::{Authentication, NetworkConfig};
use crate::net::packet::frame::TAG_LEN;

type HmacSha256 = Hmac<Sha256>;

/// Tags and checks packets with one team key.
#[derive(Clone)]
pub struct Authenticator {
    /// Keyed once; cloned per packet.
    mac: HmacSha256,
    insecure: bool,
}

impl std::fmt::Debug for Authenticator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Never print key material.
        f.debug_struct("Authenticator").field("insecure", &self.insecure).finish_non_exhaustive()
    }
}

impl Authenticator {
    /// Authenticates with `key` (any length works for HMAC; the config asks for 16 to 64 bytes).
    pub fn with_key(key: &[u8]) -> Self {
        let mac = match HmacSha256::new_from_slice(key) {
            Ok(mac) => mac,
            Err(_) => unreachable!("HMAC is defined for keys of every length (RFC 2104)"),
        };
        Authenticator { mac, insecure: false }
    }

    /// The explicit opt-out: tags with the empty key, so anybody can forge them.
    pub fn insecure() -> Self {
        let mut auth = Self::with_key(&[]);
        auth.insecure = true;
        auth
    }

    /// As configured (`authentication`, `key`); errors name the key to fix.
    pub fn from_config(config: &NetworkConfig) -> Result<Self, String> {
        match config.authentication {
            Authentication::NoneInsecure => Ok(Self::insecure()),
            Authentication::HmacSha256 => {
                config.key_bytes().map(|key| Self::with_key(&key)).map_err(|e| format!("network.key: {e}"))
            }
        }
    }

    pub fn is_insecure(&self) -> bool {
        self.insecure
    }

    /// The tag of `bytes`.
    pub fn tag(&self, bytes: &[u8]) -> [u8; TAG_LEN] {
        let mut mac = self.mac.clone();
        mac.update(bytes);
        let full = mac.finalize().into_bytes();
        let mut tag = [0u8; TAG_LEN];
        tag.copy_from_slice(&full[..TAG_LEN]);
        tag
    }

    /// Whether `tag` is the tag of `bytes` (constant-time comparison).
    pub fn verify(&self, bytes: &[u8], tag: &[u8]) -> bool {
        if tag.len() != TAG_LEN {
            return false;
        }
        let mut mac = self.mac.clone();
        mac.update(bytes);
        mac.verify_truncated_left(tag).is_ok()
    }
}
