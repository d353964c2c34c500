//! Authentication of team packets: forged tags, wrong keys, replays, duplicates, other teams
//! and garbage are dropped and counted; no input panics the decoder; a missing key stops
//! start-up.

use csbp::assembly::robot_config::from_layers;
use csbp::config::{default_layers, ConfigError};
use csbp::net::auth::{Authenticator, Opener, Rejection, Sealer};
use csbp::net::packet::{PacketBody, TeamPacket};
use csbp::vocabulary::ids::{BehaviorId, IdSet};
use csbp::vocabulary::robot::TeamColour;
use csbp::world::percepts::GoalColour;
use proptest::prelude::*;

const TEAM: u8 = 7;
const KEY: &[u8] = b"team seven key, sixteen+ bytes!!";

fn body() -> PacketBody {
    let mut body = PacketBody::empty(TeamColour::Blue, GoalColour::Yellow);
    body.ids = IdSet { behavior: Some(BehaviorId::GoToBall), ..IdSet::default() };
    body
}

fn sealer(robot: u8) -> Sealer {
    Sealer::new(TEAM, robot, 100, Authenticator::with_key(KEY))
}

fn opener() -> Opener {
    Opener::new(TEAM, 1, Authenticator::with_key(KEY))
}

#[test]
fn a_valid_packet_is_accepted_and_counted() {
    let mut opener = opener();
    let bytes = sealer(2).seal(&body()).expect("seals");
    let packet: TeamPacket = opener.open(&bytes).expect("accepted");
    assert_eq!(packet.body.ids.behavior, Some(BehaviorId::GoToBall));
    assert_eq!(opener.counters().accepted, 1);
    assert_eq!(opener.counters().dropped(), 0);
}

#[test]
fn a_forged_tag_is_dropped() {
    let mut opener = opener();
    let mut bytes = sealer(2).seal(&body()).expect("seals");
    let last = bytes.len() - 1;
    bytes[last] ^= 0x01;
    assert_eq!(opener.open(&bytes), Err(Rejection::Forged(2)));
    assert_eq!(opener.counters().forged, 1);
}

#[test]
fn a_changed_body_under_the_old_tag_is_dropped() {
    let mut opener = opener();
    let mut bytes = sealer(2).seal(&body()).expect("seals");
    bytes[14] ^= 0x01;
    assert_eq!(opener.open(&bytes), Err(Rejection::Forged(2)));
}

#[test]
fn a_packet_sealed_with_another_key_is_dropped() {
    let mut opener = opener();
    let mut other = Sealer::new(TEAM, 2, 0, Authenticator::with_key(b"not the team key, also 16+ bytes"));
    assert_eq!(opener.open(&other.seal(&body()).expect("seals")), Err(Rejection::Forged(2)));
    let mut insecure = Sealer::new(TEAM, 2, 0, Authenticator::insecure());
    assert_eq!(opener.open(&insecure.seal(&body()).expect("seals")), Err(Rejection::Forged(2)));
    assert_eq!(opener.counters().forged, 2);
    assert_eq!(opener.counters().accepted, 0);
}

#[test]
fn a_replayed_or_duplicated_packet_is_dropped() {
    let mut opener = opener();
    let mut sender = sealer(3);
    let first = sender.seal(&body()).expect("seals");
    assert!(opener.open(&first).is_ok());
    assert_eq!(opener.open(&first), Err(Rejection::Duplicated { robot: 3, sequence: 100 }));
    for _ in 0..70 {
        let later = sender.seal(&body()).expect("seals");
        assert!(opener.open(&later).is_ok());
    }
    assert_eq!(opener.open(&first), Err(Rejection::Replayed { robot: 3, sequence: 100 }));
    assert_eq!((opener.counters().duplicated, opener.counters().replayed, opener.counters().accepted), (1, 1, 71));
}

#[test]
fn reordered_packets_inside_the_window_are_accepted_once() {
    let mut opener = opener();
    let mut sender = sealer(4);
    let packets: Vec<Vec<u8>> = (0..5).map(|_| sender.seal(&body()).expect("seals")).collect();
    for i in [0, 3, 1, 4, 2] {
        assert!(opener.open(&packets[i]).is_ok(), "packet {i}");
    }
    for packet in &packets {
        assert!(matches!(opener.open(packet), Err(Rejection::Duplicated { .. })));
    }
}

#[test]
fn replay_windows_are_kept_per_sender() {
    let mut opener = opener();
    let (mut a, mut b) = (Sealer::new(TEAM, 2, 1000, Authenticator::with_key(KEY)), sealer(3));
    assert!(opener.open(&a.seal(&body()).expect("seals")).is_ok());
    // Robot 3 numbers far lower than robot 2: that is no replay.
    assert!(opener.open(&b.seal(&body()).expect("seals")).is_ok());
}

#[test]
fn another_teams_packet_and_our_own_echo_are_dropped() {
    let mut opener = opener();
    let mut other_team = Sealer::new(TEAM + 1, 2, 0, Authenticator::with_key(KEY));
    assert_eq!(opener.open(&other_team.seal(&body()).expect("seals")), Err(Rejection::OtherTeam(TEAM + 1)));
    let mut me = sealer(1);
    assert_eq!(opener.open(&me.seal(&body()).expect("seals")), Err(Rejection::Own));
    assert_eq!((opener.counters().other_team, opener.counters().own), (1, 1));
}

#[test]
fn malformed_bytes_are_dropped_and_counted() {
    let mut opener = opener();
    let good = sealer(2).seal(&body()).expect("seals");
    let mut wrong_magic = good.clone();
    wrong_magic[0] = b'X';
    let mut wrong_version = good.clone();
    wrong_version[2] = 9;
    let mut robot_zero = good.clone();
    robot_zero[4] = 0;
    let too_long = vec![0u8; 200];
    for bytes in [&b""[..], &good[..20], &wrong_magic, &robot_zero, &too_long] {
        assert!(matches!(opener.open(bytes), Err(Rejection::Malformed(_))), "{bytes:?}");
    }
    assert_eq!(opener.open(&wrong_version), Err(Rejection::WrongVersion(9)));
    assert_eq!(opener.counters().malformed, 5);
}

#[test]
fn an_authenticated_but_undecodable_body_is_malformed_and_does_not_move_the_window() {
    // A teammate with the right key but a broken encoder: header ok, body garbage, valid tag.
    let auth = Authenticator::with_key(KEY);
    let mut bytes = b"CB\x01\x07\x02".to_vec();
    bytes.extend_from_slice(&500u64.to_le_bytes());
    bytes.extend_from_slice(&[0xff; 10]);
    let tag = auth.tag(&bytes);
    bytes.extend_from_slice(&tag);
    let mut opener = opener();
    assert!(matches!(opener.open(&bytes), Err(Rejection::Malformed(_))));
    let mut sender = Sealer::new(TEAM, 2, 400, Authenticator::with_key(KEY));
    assert!(opener.open(&sender.seal(&body()).expect("seals")).is_ok(), "sequence 400 is still fresh");
}

proptest! {
    #[test]
    fn no_random_bytes_panic_the_decoder(bytes in prop::collection::vec(any::<u8>(), 0..300)) {
        let mut opener = opener();
        let result = opener.open(&bytes);
        prop_assert!(result.is_err());
        prop_assert_eq!(opener.counters().dropped(), 1);
    }

    #[test]
    fn no_corruption_of_a_valid_packet_is_accepted(index in 0usize..128, flip in 1u8..=255) {
        let mut bytes = sealer(2).seal(&body()).expect("seals");
        let i = index % bytes.len();
        bytes[i] ^= flip;
        let mut opener = opener();
        prop_assert!(opener.open(&bytes).is_err());
    }

    #[test]
    fn well_framed_random_bodies_with_valid_tags_never_panic(body in prop::collection::vec(any::<u8>(), 0..100)) {
        let auth = Authenticator::with_key(KEY);
        let mut bytes = b"CB\x01\x07\x02".to_vec();
        bytes.extend_from_slice(&1u64.to_le_bytes());
        bytes.extend_from_slice(&body);
        let tag = auth.tag(&bytes);
        bytes.extend_from_slice(&tag);
        let _ = opener().open(&bytes);
    }
}

const ROBOT: &str = "[robot]\nnumber = 1\ngeneration = 2009\ngoal_keeper = false\n";
const TEAM_FILE: &str = "[team]\nname = \"t\"\nnumber = 7\ncolour = \"red\"\nstrategy = \"striker_two_wings\"\n\
                         goalkeeper_subtree = false\ncaptain = false\nrobots = [1]\n";

fn load(network: &str) -> Result<csbp::assembly::robot_config::RobotConfig, ConfigError> {
    let mut layers = default_layers()?;
    layers.add_text(std::path::Path::new("configs/test/team.toml"), &format!("{TEAM_FILE}[network]\n{network}"))?;
    layers.add_text(std::path::Path::new("configs/test/robot1.toml"), ROBOT)?;
    from_layers(&layers)
}

#[test]
fn a_missing_key_is_a_startup_error_naming_the_key() {
    let error = load("").expect_err("no key: refused");
    let text = error.to_string();
    assert!(text.contains("network.key") && text.contains("none-insecure"), "{text}");
    let error = load("key = \"00ff\"").expect_err("short key: refused");
    assert!(error.to_string().contains("network.key"), "{error}");
    let error = load("key = \"zz112233445566778899aabbccddeeff\"").expect_err("not hex");
    assert!(error.to_string().contains("network.key"), "{error}");
}

#[test]
fn a_key_or_the_explicit_opt_out_starts() {
    let config = load("key = \"00112233445566778899AABBCCDDEEFF\"").expect("a 16-byte key loads");
    assert!(!Authenticator::from_config(&config.network).expect("key").is_insecure());
    let config = load("authentication = \"none-insecure\"").expect("the opt-out loads");
    assert!(Authenticator::from_config(&config.network).expect("no key needed").is_insecure());
    let error = load("authentication = \"none\"").expect_err("only the explicit spelling");
    assert!(error.to_string().contains("network.authentication"), "{error}");
}
