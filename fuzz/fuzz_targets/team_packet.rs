//! Fuzz target: any bytes, opened as a team packet, must never panic. Half of the inputs are
//! first given a valid header and tag (the team key), so the body decoder behind the MAC is
//! fuzzed too; whatever opens must re-seal to a packet that opens to the same content.
//! The same bytes also go to the GameController parser.
#![no_main]

use csbp::net::auth::{Authenticator, Opener, Sealer};
use csbp::net::game_controller::parse_any;
use libfuzzer_sys::fuzz_target;

const KEY: &[u8] = b"fuzzing team key, thirty-two b!!";

fuzz_target!(|data: &[u8]| {
    let Some((mode, rest)) = data.split_first() else { return };
    let auth = Authenticator::with_key(KEY);
    let bytes = if mode & 1 == 1 {
        // A valid frame around the fuzzed body.
        let mut framed = b"CB\x01\x07\x02".to_vec();
        framed.extend_from_slice(&u64::from(*mode).to_le_bytes());
        framed.extend_from_slice(rest);
        let tag = auth.tag(&framed);
        framed.extend_from_slice(&tag);
        framed
    } else {
        rest.to_vec()
    };
    let mut opener = Opener::new(7, 1, auth.clone());
    if let Ok(packet) = opener.open(&bytes) {
        let mut sealer = Sealer::new(7, packet.header.robot, packet.header.sequence, auth.clone());
        let again = sealer.seal(&packet.body).expect("an opened body seals again");
        let reopened = Opener::new(7, 1, auth).open(&again).expect("and opens again");
        assert_eq!(reopened.body, packet.body);
    }
    let _ = parse_any(rest);
});
