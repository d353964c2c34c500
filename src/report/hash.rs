//! The log hash of a match, as `csbp sim --json` prints it: SHA-256 over every event's
//! length-prefixed bincode encoding, in order (the bytes of the log file).

use sha2::{Digest, Sha256};

use crate::log::Event;

/// The hash (hex) of `events`.
pub fn log_hash(events: &[Event]) -> anyhow::Result<String> {
    let mut hasher = Sha256::new();
    for event in events {
        let encoded = bincode::serialize(event).map_err(|e| anyhow::anyhow!("event at {} ms: {e}", event.time_ms))?;
        let length = u32::try_from(encoded.len())
            .map_err(|_| anyhow::anyhow!("event at {} ms: {} bytes is too long", event.time_ms, encoded.len()))?;
        hasher.update(length.to_le_bytes());
        hasher.update(&encoded);
    }
    Ok(hasher.finalize().iter().map(|b| format!("{b:02x}")).collect())
}
