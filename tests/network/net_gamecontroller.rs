//! GameController: byte-exact vectors (protocol README §1; the SPL return version 4 from the
//! SPL header file), full 688-byte packets built field by field, the robot's game state, stale
//! packets and a second controller.

use std::net::SocketAddr;
use std::time::Duration;

use csbp::clock::Timestamp;
use csbp::net::game_controller::codes::penalty;
use csbp::net::game_controller::{
    parse_any, GameControlData, GameControllerReceiver, GcOutcome, ParseError, ReceiverSettings, ReturnKind,
    ReturnMessage, SecondaryState, SplGameControlData, SplReturnMessage, State,
};
use csbp::vocabulary::robot::TeamColour;
use csbp::world::percepts::GoalColour;
use csbp::world::GamePhase;

const US: u8 = 5;
const THEM: u8 = 9;

const DATA_HEADER_VECTOR: [u8; 24] = [
    0x52, 0x47, 0x6d, 0x65, 0x0c, 0x00, 0x2a, 0x03, 0x00, 0x03, 0x01, 0x05, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xff,
    0xff, 0x58, 0x02, 0x00, 0x00,
];

fn playing(packet_number: u8) -> GameControlData {
    let mut data = GameControlData::new_game(US, THEM, 3);
    data.packet_number = packet_number;
    data.state = State::Playing;
    data.kick_off_team = US;
    data
}

#[test]
fn the_data_header_matches_the_protocol_vector() {
    let bytes = playing(42).encode();
    assert_eq!(bytes.len(), 688);
    assert_eq!(bytes[..24], DATA_HEADER_VECTOR);
    let parsed = GameControlData::parse(&bytes).expect("parses");
    assert_eq!(parsed, playing(42));
    assert_eq!((parsed.packet_number, parsed.players_per_team, parsed.state), (42, 3, State::Playing));
    assert_eq!((parsed.secs_remaining, parsed.drop_in_time, parsed.kick_off_team), (600, 0xFFFF, 5));
}

#[test]
fn the_return_message_matches_the_protocol_vector() {
    let message = ReturnMessage { team: 5, player: 2, message: ReturnKind::Alive };
    assert_eq!(message.encode(), [0x52, 0x47, 0x72, 0x74, 0x02, 0x05, 0x02, 0x02]);
    assert_eq!(ReturnMessage::parse(&message.encode()), Some(message));
    assert_eq!(ReturnMessage::parse(b"RGrt\x01\x05\x02\x02"), None, "version 1 is not ours");
}

#[test]
fn the_spl_return_message_is_32_bytes_at_the_header_files_offsets() {
    // player 2 of team 5, standing, at (1000 mm, -500 mm) facing 0.5 rad, the ball seen 1.5 s
    // ago 250 mm straight ahead: "RGrt", version 4, playerNum, teamNum, fallen, then six
    // little-endian f32.
    let message = SplReturnMessage {
        player: 2,
        team: 5,
        fallen: false,
        pose: [1000.0, -500.0, 0.5],
        ball_age_s: 1.5,
        ball: [250.0, 0.0],
    };
    let expected: [u8; 32] = [
        0x52, 0x47, 0x72, 0x74, 0x04, 0x02, 0x05, 0x00, 0x00, 0x00, 0x7a, 0x44, 0x00, 0x00, 0xfa, 0xc3, 0x00, 0x00,
        0x00, 0x3f, 0x00, 0x00, 0xc0, 0x3f, 0x00, 0x00, 0x7a, 0x43, 0x00, 0x00, 0x00, 0x00,
    ];
    assert_eq!(message.encode(), expected);
    assert_eq!(SplReturnMessage::parse(&expected), Some(message));
    // Fallen, never saw the ball (age -1 = 0xbf800000).
    let lying = SplReturnMessage { fallen: true, ball_age_s: -1.0, pose: [0.0; 3], ball: [0.0; 2], ..message };
    let bytes = lying.encode();
    assert_eq!((bytes[7], bytes[20..24].to_vec()), (1, vec![0x00, 0x00, 0x80, 0xbf]));
    // Not a version 4 return: the HL version 2, a wrong version byte, a short one.
    assert_eq!(
        SplReturnMessage::parse(&ReturnMessage { team: 5, player: 2, message: ReturnKind::Alive }.encode()),
        None
    );
    let mut wrong = expected;
    wrong[4] = 3;
    assert_eq!(SplReturnMessage::parse(&wrong), None);
    assert_eq!(SplReturnMessage::parse(&expected[..31]), None);
}

/// A full packet written byte by byte at the offsets of the header file.
fn hand_built_packet() -> Vec<u8> {
    let mut b = vec![0u8; 688];
    b[..24].copy_from_slice(&DATA_HEADER_VECTOR);
    b[9] = 2; // SET
    b[10] = 0; // second half
    b[11] = 0x80; // drop ball, Java encoding
    b[12] = 4; // DIRECT_FREEKICK
    b[13] = THEM;
    b[14] = 1; // prepare
    b[20..22].copy_from_slice(&(-5i16).to_le_bytes());
    for (team, number, colour, score) in [(0usize, THEM, 1u8, 2u8), (1, US, 0, 1)] {
        let t = 24 + team * 332;
        b[t] = number;
        b[t + 1] = colour;
        b[t + 2] = score;
        b[t + 4..t + 6].copy_from_slice(&0x0102u16.to_le_bytes());
        b[t + 7] = b'h'; // coach message
        b[t + 260 + 5] = 0; // coach not a goalkeeper
    }
    // Our player 2: physical contact, 17 s to go, one warning; player 3 goalkeeper.
    let p2 = 24 + 332 + 266 + 6;
    b[p2..p2 + 6].copy_from_slice(&[penalty::PHYSICAL_CONTACT, 17, 1, 0, 0, 0]);
    let p3 = 24 + 332 + 266 + 12;
    b[p3 + 5] = 1;
    b
}

#[test]
fn a_hand_built_688_byte_packet_parses_field_by_field_and_encodes_back_identically() {
    let bytes = hand_built_packet();
    let data = GameControlData::parse(&bytes).expect("parses");
    assert_eq!(data.state, State::Set);
    assert!(!data.first_half);
    assert_eq!(data.secondary_state, SecondaryState::DirectFreekick);
    assert_eq!(data.secondary_state_info, [THEM, 1, 0, 0]);
    assert_eq!(data.secs_remaining, -5, "senders write it as i16");
    assert_eq!((data.teams[0].team_number, data.teams[0].score, data.teams[0].field_player_colour), (THEM, 2, 1));
    assert_eq!(data.teams[1].single_shots, 0x0102);
    assert_eq!(data.teams[1].coach_message[0], b'h');
    let p = data.teams[1].players[1];
    assert_eq!((p.penalty, p.secs_till_unpenalised, p.number_of_warnings), (penalty::PHYSICAL_CONTACT, 17, 1));
    assert!(data.teams[1].players[2].goal_keeper);
    assert_eq!(data.encode(), bytes, "encoding is byte-exact");
}

#[test]
fn broken_packets_are_errors_not_panics() {
    let good = playing(1).encode();
    assert_eq!(GameControlData::parse(&good[..687]), Err(ParseError::Length(687, 688)));
    let mut wrong = good.clone();
    wrong[4] = 11;
    assert_eq!(GameControlData::parse(&wrong), Err(ParseError::Version(11, 12)));
    let mut wrong = good.clone();
    wrong[9] = 7;
    assert_eq!(GameControlData::parse(&wrong), Err(ParseError::State(7)));
    let mut wrong = good;
    wrong[0] = b'X';
    assert!(matches!(GameControlData::parse(&wrong), Err(ParseError::Header(_))));
    for len in [0, 1, 24, 118, 500, 689] {
        let _ = parse_any(&vec![0xAB; len]);
    }
}

#[test]
fn an_spl_version_18_packet_round_trips_and_gives_the_same_view() {
    let mut bytes = vec![0u8; 118];
    bytes[..4].copy_from_slice(b"RGme");
    bytes[4] = 18;
    bytes[5] = 77; // packet number
    bytes[10] = 3; // PLAYING
    bytes[12] = 1; // first half
    bytes[13] = THEM; // kicking team
    bytes[14..16].copy_from_slice(&300i16.to_le_bytes());
    bytes[18] = US; // team 0
    bytes[22] = 2; // score
    bytes[26..28].copy_from_slice(&1200u16.to_le_bytes()); // message budget
    bytes[28 + 2] = 5; // player 2 penalised (2 bytes per player)
    bytes[68] = THEM; // team 1
    let data = SplGameControlData::parse(&bytes).expect("parses");
    assert_eq!(data.encode(), bytes);
    assert_eq!(data.teams[0].message_budget, 1200);
    let view = parse_any(&bytes).expect("view");
    let state = view.game_state(US, 2, TeamColour::Blue, GoalColour::Yellow, Timestamp::ZERO).expect("our game");
    assert_eq!(
        (state.phase, state.our_kick_off, state.penalised, state.our_score),
        (GamePhase::Playing, Some(false), true, 2)
    );
    assert_eq!(state.seconds_remaining, 300);
}

fn receiver(robot: u8) -> GameControllerReceiver {
    GameControllerReceiver::new(ReceiverSettings {
        team: US,
        robot,
        fallback_colour: TeamColour::Blue,
        blue_first_half: GoalColour::Yellow,
        source_timeout: Duration::from_secs(2),
        confirm_packets: 2,
        resync_after_packets: 4,
    })
}

fn controller(last: u8) -> SocketAddr {
    SocketAddr::from(([127, 0, 0, last], 3838))
}

fn at(ms: u64) -> Timestamp {
    Timestamp::from_millis(ms)
}

fn apply(r: &mut GameControllerReceiver, data: &GameControlData, from: SocketAddr, ms: u64) -> Option<GamePhase> {
    match r.receive(&data.encode(), from, at(ms)) {
        GcOutcome::Applied { state, .. } => Some(state.phase),
        GcOutcome::Ignored => None,
    }
}

#[test]
fn the_game_state_of_one_robot() {
    let mut data = playing(1);
    data.teams[0].score = 3;
    data.teams[1].score = 1;
    data.teams[0].players[1].penalty = penalty::PICKUP_OR_INCAPABLE;
    let mut r = receiver(2);
    let GcOutcome::Applied { state, changed } = r.receive(&data.encode(), controller(1), at(10)) else {
        panic!("first packet applies")
    };
    assert!(changed);
    assert_eq!((state.phase, state.first_half, state.our_kick_off), (GamePhase::Playing, true, Some(true)));
    assert_eq!((state.our_score, state.their_score, state.seconds_remaining), (3, 1, 600));
    assert!(state.penalised, "player 2 is penalised");
    assert!(!state.playing(), "a penalised robot does not play");
    assert_eq!(state.opponent_goal, GoalColour::Yellow, "blue attacks yellow in the first half");
    assert_eq!(state.updated_at, at(10));
    assert!(!receiver(1).receive(&data.encode(), controller(1), at(10)).eq(&GcOutcome::Ignored));
}

#[test]
fn drop_ball_is_accepted_in_both_encodings_and_sides_swap_at_half_time() {
    for (kick_off, expected) in [(255u8, None), (0x80, None), (US, Some(true)), (THEM, Some(false))] {
        let mut data = playing(1);
        data.kick_off_team = kick_off;
        data.first_half = false;
        data.teams[0].field_player_colour = 1; // we play red
        let mut r = receiver(1);
        let GcOutcome::Applied { state, .. } = r.receive(&data.encode(), controller(1), at(0)) else {
            panic!("applies")
        };
        assert_eq!(state.our_kick_off, expected, "kick-off team {kick_off}");
        assert_eq!(state.opponent_goal, GoalColour::Yellow, "red attacks blue first, yellow in the second half");
    }
}

#[test]
fn a_game_without_our_team_is_ignored() {
    let mut r = receiver(1);
    let other = GameControlData::new_game(1, 2, 3);
    assert_eq!(r.receive(&other.encode(), controller(1), at(0)), GcOutcome::Ignored);
    assert_eq!(r.counters().not_our_game, 1);
}

#[test]
fn stale_and_duplicate_packets_are_not_acted_on() {
    let mut r = receiver(1);
    let mut set = playing(10);
    set.state = State::Set;
    assert_eq!(apply(&mut r, &set, controller(1), 0), Some(GamePhase::Set));
    assert_eq!(apply(&mut r, &playing(11), controller(1), 500), Some(GamePhase::Playing));
    // The controller repeats the old SET packet (old packet number) for a while.
    assert_eq!(apply(&mut r, &set, controller(1), 600), None);
    assert_eq!(apply(&mut r, &set, controller(1), 700), None);
    assert_eq!(apply(&mut r, &playing(11), controller(1), 800), None, "duplicate number");
    assert_eq!(apply(&mut r, &playing(12), controller(1), 1000), Some(GamePhase::Playing));
    assert_eq!(r.state().map(|s| s.phase), Some(GamePhase::Playing));
    assert_eq!((r.counters().stale, r.counters().duplicate), (2, 1));
}

#[test]
fn a_single_fresh_packet_reverting_the_last_change_needs_confirmation() {
    let mut r = receiver(1);
    let mut set = playing(10);
    set.state = State::Set;
    apply(&mut r, &set, controller(1), 0);
    apply(&mut r, &playing(11), controller(1), 500);
    // A newer-numbered packet saying SET again: held once, applied when the next agrees.
    set.packet_number = 12;
    assert_eq!(apply(&mut r, &set, controller(1), 1000), None);
    assert_eq!(apply(&mut r, &playing(13), controller(1), 1500), Some(GamePhase::Playing), "back to normal");
    set.packet_number = 14;
    assert_eq!(apply(&mut r, &set, controller(1), 2000), None);
    set.packet_number = 15;
    assert_eq!(apply(&mut r, &set, controller(1), 2500), Some(GamePhase::Set), "confirmed by two packets");
    // A goal (READY from PLAYING) is no revert: applied at once; a score going down is held.
    let mut ready = playing(16);
    ready.state = State::Ready;
    ready.teams[0].score = 1;
    assert_eq!(apply(&mut r, &ready, controller(1), 3000), Some(GamePhase::Ready));
    ready.packet_number = 17;
    ready.teams[0].score = 0;
    assert_eq!(apply(&mut r, &ready, controller(1), 3500), None);
    assert_eq!(r.counters().held, 3);
}

#[test]
fn a_second_controller_is_counted_and_ignored_while_the_first_is_alive() {
    let mut r = receiver(1);
    assert!(apply(&mut r, &playing(1), controller(1), 0).is_some());
    let mut finished = playing(200);
    finished.state = State::Finished;
    assert_eq!(apply(&mut r, &finished, controller(2), 100), None);
    assert_eq!(apply(&mut r, &playing(2), controller(1), 500), Some(GamePhase::Playing));
    assert_eq!(apply(&mut r, &finished, controller(2), 2400), None, "first heard 1.9 s ago");
    assert_eq!(r.counters().other_controller, 2);
    // The first controller falls silent: after the timeout the second one is followed.
    finished.packet_number = 201;
    assert_eq!(apply(&mut r, &finished, controller(2), 2600), Some(GamePhase::Finished));
    assert_eq!(r.controller(), Some(controller(2).ip()));
    assert_eq!(r.counters().controller_changes, 1);
}

#[test]
fn a_restarted_controller_is_followed_after_a_few_packets() {
    let mut r = receiver(1);
    apply(&mut r, &playing(100), controller(1), 0);
    let mut ready = playing(0);
    ready.state = State::Ready;
    for (i, expected) in [None, None, None, Some(GamePhase::Ready)].into_iter().enumerate() {
        ready.packet_number = i as u8;
        assert_eq!(apply(&mut r, &ready, controller(1), 500 * (i as u64 + 1)), expected, "packet {i}");
    }
    assert_eq!(r.counters().resynced, 1);
}

#[test]
fn packet_numbers_wrap() {
    let mut r = receiver(1);
    apply(&mut r, &playing(254), controller(1), 0);
    assert!(apply(&mut r, &playing(255), controller(1), 500).is_some());
    assert!(apply(&mut r, &playing(0), controller(1), 1000).is_some());
    assert!(apply(&mut r, &playing(1), controller(1), 1500).is_some());
    assert!(apply(&mut r, &playing(255), controller(1), 2000).is_none());
}

mod random_input {
    use super::*;
    use proptest::prelude::*;

    fn spl_packet() -> Vec<u8> {
        let mut bytes = vec![0u8; 118];
        bytes[..4].copy_from_slice(b"RGme");
        bytes[4] = 18;
        bytes[10] = 3;
        bytes[18] = US;
        bytes[68] = THEM;
        bytes
    }

    proptest! {
        #[test]
        fn no_bytes_panic_the_receiver_or_the_return_parsers(bytes in prop::collection::vec(any::<u8>(), 0..800)) {
            let mut r = receiver(2);
            let _ = r.receive(&bytes, controller(1), at(0));
            let _ = parse_any(&bytes);
            let _ = ReturnMessage::parse(&bytes);
            let _ = SplReturnMessage::parse(&bytes);
        }

        #[test]
        fn no_corruption_of_a_valid_packet_of_either_league_panics_the_receiver(
            changes in prop::collection::vec((0usize..688, any::<u8>()), 1..12), spl in any::<bool>()
        ) {
            let mut bytes = if spl { spl_packet() } else { playing(1).encode() };
            let len = bytes.len();
            for (index, value) in changes {
                bytes[index % len] = value;
            }
            let mut r = receiver(2);
            for ms in [0, 500, 1000] {
                // Only a packet that parses, of a game our team plays in, is ever applied.
                if let GcOutcome::Applied { state, .. } = r.receive(&bytes, controller(1), at(ms)) {
                    let view = parse_any(&bytes).expect("an applied packet parses");
                    let ours = view.teams.iter().find(|t| t.number == US);
                    prop_assert!(ours.is_some());
                    prop_assert_eq!(state.penalised, ours.is_some_and(|t| t.penalties.get(1).is_some_and(|&p| p != 0)));
                }
                bytes[6] = bytes[6].wrapping_add(1);
            }
        }
    }
}
