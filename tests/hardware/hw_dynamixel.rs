//! Dynamixel protocol 1.0 codec and the emulated servo chain (R-MOT-9).
//!
//! * the byte examples of `shared/protocols/README.md` §2, byte-exact, on both sides;
//! * the emulated servos as the motion layer sees them through `ServoBus`: moving at the
//!   commanded speed capped by the model, torque enable / limit, blocks, external loads, error
//!   bits, fault injection — every fault a typed error;
//! * properties: no byte sequence panics the decoder or the emulator; encode → decode round trips;
//! * the per-cycle bus calls allocate nothing.

use std::time::Duration;

use csbp::hw::bus::emulated::EmulatedChain;
use csbp::hw::bus::emulated_servo::FaultMode;
use csbp::hw::bus::{BusError, GoalCommand, ServoBus};
use csbp::hw::dynamixel::decoder::DecodeEvent;
use csbp::hw::dynamixel::instruction::encode_sync_write;
use csbp::hw::dynamixel::status::encode_status;
use csbp::hw::dynamixel::{Decoder, ErrorBits, Instruction, PacketBuffer};
use csbp::hw::servo::control_table::address;
use csbp::hw::servo::{BodyProfile, ServoModel};
use csbp::vocabulary::body::ServoFaultKind;
use csbp::vocabulary::robot::Generation;
use proptest::prelude::*;

use crate::counting_allocator::allocations;

const PING: [u8; 6] = [0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFB];
const PING_REPLY: [u8; 6] = [0xFF, 0xFF, 0x01, 0x02, 0x00, 0xFC];
const READ_TEMPERATURE: [u8; 8] = [0xFF, 0xFF, 0x01, 0x04, 0x02, 0x2B, 0x01, 0xCC];
const TEMPERATURE_REPLY: [u8; 7] = [0xFF, 0xFF, 0x01, 0x03, 0x00, 0x20, 0xDB];
const SYNC_WRITE: [u8; 28] = [
    0xFF, 0xFF, 0xFE, 0x18, 0x83, 0x1E, 0x04, 0x00, 0x10, 0x00, 0x50, 0x01, 0x01, 0x20, 0x02, 0x60, 0x03, 0x02, 0x30,
    0x00, 0x70, 0x01, 0x03, 0x20, 0x02, 0x80, 0x03, 0x12,
];

fn decode_all(bytes: &[u8]) -> Vec<(u8, u8, Vec<u8>)> {
    let mut decoder = Decoder::new();
    decoder.feed(bytes);
    let mut out = Vec::new();
    while let Some(event) = decoder.next_event() {
        if let DecodeEvent::Frame(f) = event {
            out.push((f.id, f.first, f.parameters.to_vec()));
        }
    }
    out
}

fn chain_2009() -> EmulatedChain {
    match BodyProfile::shipped(Generation::Gen2009) {
        Ok(profile) => EmulatedChain::from_profile(&profile),
        Err(error) => panic!("shipped 2009 profile: {error}"),
    }
}

fn step_for(chain: &mut EmulatedChain, seconds: f64) {
    let steps = (seconds / 0.01).round() as u32;
    for _ in 0..steps {
        chain.step(Duration::from_millis(10));
    }
}

#[test]
fn protocol_notes_examples_encode_byte_exact() {
    let mut packet = PacketBuffer::new();
    assert!(Instruction::Ping.encode(1, &mut packet).is_ok());
    assert_eq!(packet.as_bytes(), &PING);
    assert!(Instruction::Read { address: 0x2B, length: 1 }.encode(1, &mut packet).is_ok());
    assert_eq!(packet.as_bytes(), &READ_TEMPERATURE);
    let goals = [
        (0u8, [0x10, 0x00, 0x50, 0x01]),
        (1, [0x20, 0x02, 0x60, 0x03]),
        (2, [0x30, 0x00, 0x70, 0x01]),
        (3, [0x20, 0x02, 0x80, 0x03]),
    ];
    assert!(encode_sync_write(0x1E, &goals, &mut packet).is_ok());
    assert_eq!(packet.as_bytes(), &SYNC_WRITE);
    assert!(encode_status(1, ErrorBits::NONE, &[], &mut packet).is_ok());
    assert_eq!(packet.as_bytes(), &PING_REPLY);
    assert!(encode_status(1, ErrorBits::NONE, &[0x20], &mut packet).is_ok());
    assert_eq!(packet.as_bytes(), &TEMPERATURE_REPLY);
}

#[test]
fn protocol_notes_examples_decode_byte_exact() {
    assert_eq!(decode_all(&PING), vec![(1, 0x01, vec![])]);
    assert_eq!(decode_all(&PING_REPLY), vec![(1, 0x00, vec![])]);
    assert_eq!(decode_all(&READ_TEMPERATURE), vec![(1, 0x02, vec![0x2B, 0x01])]);
    assert_eq!(decode_all(&TEMPERATURE_REPLY), vec![(1, 0x00, vec![0x20])]);
    let sync = decode_all(&SYNC_WRITE);
    assert_eq!(sync.len(), 1);
    let (id, first, parameters) = &sync[0];
    assert_eq!((*id, *first), (0xFE, 0x83));
    assert_eq!(
        Instruction::parse(*first, parameters),
        Ok(Instruction::SyncWrite { address: 0x1E, data_length: 4, entries: &SYNC_WRITE[7..27] })
    );
}

#[test]
fn the_emulator_answers_the_protocol_examples_byte_exact() {
    let mut chain = EmulatedChain::new(&[
        (0, ServoModel::Rx28),
        (1, ServoModel::Rx28),
        (2, ServoModel::Rx64),
        (3, ServoModel::Rx64),
    ]);
    let mut replies = Vec::new();
    chain.handle(&PING, &mut replies);
    assert_eq!(replies, PING_REPLY);
    replies.clear();
    chain.handle(&READ_TEMPERATURE, &mut replies);
    assert_eq!(replies, TEMPERATURE_REPLY, "factory temperature 32 °C = 0x20");
    replies.clear();
    chain.handle(&SYNC_WRITE, &mut replies);
    assert!(replies.is_empty(), "SYNC_WRITE goes to 0xFE: no answer");
    let goals: Vec<(u16, u16)> = (0..4)
        .filter_map(|id| chain.servo(id).map(|s| (s.word(address::GOAL_POSITION), s.word(address::MOVING_SPEED))))
        .collect();
    assert_eq!(goals, vec![(0x010, 0x150), (0x220, 0x360), (0x030, 0x170), (0x220, 0x380)]);
}

#[test]
fn split_garbled_and_damaged_instructions_are_handled_like_a_servo() {
    let mut chain = EmulatedChain::new(&[(1, ServoModel::Rx28)]);
    let mut replies = Vec::new();
    // Garbage, then the ping split byte by byte: one answer.
    chain.handle(&[0x00, 0xFF, 0x42], &mut replies);
    for byte in PING {
        chain.handle(&[byte], &mut replies);
    }
    assert_eq!(replies, PING_REPLY);
    // A damaged ping: answered with the checksum bit (0x10).
    replies.clear();
    chain.handle(&[0xFF, 0xFF, 0x01, 0x02, 0x01, 0xFA], &mut replies);
    assert_eq!(decode_all(&replies), vec![(1, ErrorBits::CHECKSUM, vec![])]);
    // An unknown instruction 0x07: answered with the instruction bit (0x40).
    replies.clear();
    let mut packet = PacketBuffer::new();
    let body = [0x01u8, 0x02, 0x07];
    let unknown = [0xFF, 0xFF, body[0], body[1], body[2], csbp::hw::dynamixel::checksum(&body)];
    chain.handle(&unknown, &mut replies);
    assert_eq!(decode_all(&replies), vec![(1, ErrorBits::INSTRUCTION, vec![])]);
    // Broadcast ping: nobody answers.
    replies.clear();
    assert!(Instruction::Ping.encode(0xFE, &mut packet).is_ok());
    chain.handle(packet.as_bytes(), &mut replies);
    assert!(replies.is_empty());
}

#[test]
fn every_servo_of_the_2009_body_answers_with_its_model_number() {
    let mut chain = chain_2009();
    let profile = BodyProfile::shipped(Generation::Gen2009).map_err(|e| e.to_string());
    let Ok(profile) = profile else { panic!("{profile:?}") };
    for spec in &profile.servo {
        assert_eq!(chain.ping(spec.id), Ok(()), "{}", spec.name);
        assert_eq!(chain.read_u16(spec.id, address::MODEL_NUMBER), Ok(spec.model.model_number()), "{}", spec.name);
    }
    assert_eq!(chain.ping(99), Err(BusError::NoAnswer { id: 99 }));
}

#[test]
fn servos_move_to_the_goal_at_the_commanded_speed() {
    let mut chain = EmulatedChain::new(&[(1, ServoModel::Rx28), (2, ServoModel::Rx64)]);
    // 100 units = 11.1 rpm = 227 steps/s; from 512 to 712 takes 0.88 s.
    let goals = [GoalCommand { id: 1, position: 712, speed: 100 }, GoalCommand { id: 2, position: 312, speed: 0 }];
    assert_eq!(chain.sync_write_goals(&goals), Ok(()));
    step_for(&mut chain, 0.5);
    let state = chain.read_state(1).map_err(|e| e.to_string());
    let Ok(state) = state else { panic!("{state:?}") };
    assert!((624..=626).contains(&state.position), "halfway after 0.5 s: {}", state.position);
    assert!((99..=101).contains(&state.speed), "present speed = moving speed: {}", state.speed);
    // Speed 0 = the RX-64's no-load speed (479 units = 1089 steps/s): there after 0.2 s.
    assert_eq!(chain.read_u16(2, address::PRESENT_POSITION), Ok(312));
    step_for(&mut chain, 0.5);
    assert_eq!(chain.read_u16(1, address::PRESENT_POSITION), Ok(712));
    assert_eq!(chain.read(1, address::MOVING, &mut [0u8]), Ok(()));
    let mut moving = [9u8];
    assert_eq!(chain.read(1, address::MOVING, &mut moving), Ok(()));
    assert_eq!(moving, [0], "no longer moving at the goal");
}

#[test]
fn the_moving_speed_is_capped_by_the_model() {
    let mut chain = EmulatedChain::new(&[(1, ServoModel::Ax12), (2, ServoModel::Rx28)]);
    let goals =
        [GoalCommand { id: 1, position: 1000, speed: 1023 }, GoalCommand { id: 2, position: 1000, speed: 1023 }];
    assert_eq!(chain.sync_write_goals(&goals), Ok(()));
    step_for(&mut chain, 0.1);
    let ax = chain.read_state(1).map(|s| s.position).unwrap_or(0);
    let rx = chain.read_state(2).map(|s| s.position).unwrap_or(0);
    // AX-12: 0.196 s/60° → 60° = 205 steps in 0.196 s → 104 steps in 0.1 s. RX-28: 0.167 s/60° → 122.
    assert!((615..=617).contains(&ax), "AX-12 at {ax}");
    assert!((633..=635).contains(&rx), "RX-28 at {rx}");
}

#[test]
fn torque_enable_and_torque_limit_against_an_external_load() {
    let mut chain = EmulatedChain::new(&[(1, ServoModel::Rx64)]);
    assert_eq!(chain.write_u16(1, address::GOAL_POSITION, 512), Ok(()));
    assert_eq!(chain.set_external_load(1, 0.5), Ok(()));
    step_for(&mut chain, 0.2);
    let state = chain.read_state(1).unwrap_or_default();
    assert_eq!(state.position, 512, "full torque holds half the maximum torque");
    assert!((-513..=-511).contains(&state.load), "it pushes back with 50 %: {}", state.load);
    // Torque off: the joint yields to the load.
    assert_eq!(chain.write(1, address::TORQUE_ENABLE, &[0]), Ok(()));
    step_for(&mut chain, 0.1);
    let limp = chain.read_state(1).unwrap_or_default();
    assert!(limp.position > 550 && limp.load == 0, "limp joint pushed: {limp:?}");
    // Torque back on with a limit of 20 %: back-driven, overload reported, alarm shutdown.
    assert_eq!(chain.write_u16(1, address::TORQUE_LIMIT, 205), Ok(()));
    assert_eq!(chain.write_u16(1, address::GOAL_POSITION, 512), Ok(()));
    chain.step(Duration::from_millis(10));
    let error = chain.read_state(1);
    assert!(matches!(error, Err(BusError::ServoError { id: 1, errors }) if errors.overload()), "{error:?}");
    let report = error.err().and_then(|e| e.fault_report());
    assert_eq!(report.map(|r| r.kind), Some(ServoFaultKind::Overload));
    let mut torque = [9u8];
    let _overloaded = chain.read(1, address::TORQUE_ENABLE, &mut torque);
    assert_eq!(torque, [0], "alarm shutdown (address 18 = overload | overheating) took the torque off");
}

#[test]
fn a_blocked_joint_stops_at_the_block_and_pushes_at_its_torque_limit() {
    let mut chain = EmulatedChain::new(&[(5, ServoModel::Rx28)]);
    assert_eq!(chain.set_blocked(5, Some(600)), Ok(()));
    assert_eq!(chain.write_u16(5, address::TORQUE_LIMIT, 300), Ok(()));
    assert_eq!(chain.write_u16(5, address::GOAL_POSITION, 800), Ok(()));
    step_for(&mut chain, 1.0);
    let state = chain.read_state(5).unwrap_or_default();
    assert_eq!((state.position, state.load, state.speed), (600, 300, 0));
    // Away from the block it moves freely; freed, it reaches the goal.
    assert_eq!(chain.set_blocked(5, None), Ok(()));
    step_for(&mut chain, 1.0);
    assert_eq!(chain.read_state(5).map(|s| s.position), Ok(800));
    assert_eq!(
        chain.set_blocked(77, Some(1)).map_err(|e| e.to_string()),
        Err("no emulated servo with id 77 on the chain".into())
    );
}

#[test]
fn out_of_range_values_set_error_bits_and_are_not_applied() {
    let mut chain = chain_2009();
    let profile = BodyProfile::shipped(Generation::Gen2009).ok();
    let head_tilt = profile.as_ref().and_then(|p| p.servo("head_tilt")).map(|s| (s.id, s.max_position));
    let Some((id, max)) = head_tilt else { panic!("head_tilt in the 2009 profile") };
    let before = chain.read_u16(id, address::GOAL_POSITION);
    let range = chain.write_u16(id, address::GOAL_POSITION, 2000);
    assert!(matches!(range, Err(BusError::ServoError { errors, .. }) if errors.range()), "{range:?}");
    let angle = chain.write_u16(id, address::GOAL_POSITION, max + 1);
    assert!(matches!(angle, Err(BusError::ServoError { errors, .. }) if errors.angle_limit()), "{angle:?}");
    assert_eq!(chain.read_u16(id, address::GOAL_POSITION), before, "refused writes change nothing");
    let read_only = chain.write_u16(id, address::PRESENT_POSITION, 100);
    assert!(matches!(read_only, Err(BusError::ServoError { errors, .. }) if errors.range()), "{read_only:?}");
    let past_end = chain.read(id, 49, &mut [0u8; 4]);
    assert!(matches!(past_end, Err(BusError::ServoError { errors, .. }) if errors.range()), "{past_end:?}");
}

#[test]
fn reg_write_waits_for_action() {
    let mut chain = EmulatedChain::new(&[(1, ServoModel::Rx28), (2, ServoModel::Rx28)]);
    assert_eq!(chain.reg_write(1, address::GOAL_POSITION, &700u16.to_le_bytes()), Ok(()));
    assert_eq!(chain.reg_write(2, address::GOAL_POSITION, &300u16.to_le_bytes()), Ok(()));
    assert_eq!(chain.read_u16(1, address::GOAL_POSITION), Ok(512));
    assert_eq!(chain.read(1, address::REGISTERED, &mut [0u8]), Ok(()));
    assert_eq!(chain.action(0xFE), Ok(()));
    assert_eq!(chain.read_u16(1, address::GOAL_POSITION), Ok(700));
    assert_eq!(chain.read_u16(2, address::GOAL_POSITION), Ok(300));
    let again = chain.action(1);
    assert!(matches!(again, Err(BusError::ServoError { errors, .. }) if errors.instruction()), "{again:?}");
}

#[test]
fn injected_faults_become_typed_errors() {
    let mut chain = chain_2009();
    assert_eq!(chain.set_failed(3, Some(FaultMode::NoAnswer)), Ok(()));
    assert_eq!(chain.ping(3), Err(BusError::NoAnswer { id: 3 }));
    assert_eq!(
        chain.read_state(3).err().and_then(|e| e.fault_report()).map(|r| r.kind),
        Some(ServoFaultKind::NoAnswer)
    );
    assert_eq!(chain.set_failed(4, Some(FaultMode::CorruptChecksum)), Ok(()));
    assert_eq!(chain.ping(4), Err(BusError::Checksum { id: 4 }));
    assert_eq!(chain.set_failed(5, Some(FaultMode::Overheating)), Ok(()));
    let hot = chain.read_state(5);
    assert!(matches!(hot, Err(BusError::ServoError { id: 5, errors }) if errors.overheating()), "{hot:?}");
    assert_eq!(chain.set_failed(6, Some(FaultMode::InputVoltage)), Ok(()));
    assert_eq!(chain.ping(6).err().and_then(|e| e.fault_report()).map(|r| r.kind), Some(ServoFaultKind::InputVoltage));
    // The rest of the bus goes on: a SYNC_WRITE still reaches the healthy servos.
    let goals: Vec<GoalCommand> = (1..=21).map(|id| GoalCommand { id, position: 520, speed: 0 }).collect();
    assert_eq!(chain.sync_write_goals(&goals), Ok(()));
    step_for(&mut chain, 0.2);
    assert_eq!(chain.read_state(21).map(|s| s.position), Ok(520));
    assert_eq!(chain.set_failed(3, None), Ok(()));
    assert_eq!(chain.ping(3), Ok(()));
}

#[test]
fn status_return_level_decides_what_is_answered() {
    let mut chain = EmulatedChain::new(&[(1, ServoModel::Rx28)]);
    assert_eq!(chain.write(1, address::STATUS_RETURN_LEVEL, &[1]), Ok(()));
    let mut packet = PacketBuffer::new();
    let mut replies = Vec::new();
    assert!(Instruction::Write { address: address::LED, data: &[1] }.encode(1, &mut packet).is_ok());
    chain.handle(packet.as_bytes(), &mut replies);
    assert!(replies.is_empty(), "level 1: WRITE is not answered");
    assert!(Instruction::Read { address: address::LED, length: 1 }.encode(1, &mut packet).is_ok());
    chain.handle(packet.as_bytes(), &mut replies);
    assert_eq!(decode_all(&replies), vec![(1, 0, vec![1])], "level 1: READ is, and the LED write took effect");
    // The in-process client told the same level: a WRITE does not wait for an answer.
    chain.set_client_status_return_level(1);
    assert_eq!(chain.write(1, address::LED, &[0]), Ok(()));
    assert_eq!(chain.read(1, address::LED, &mut [0u8]), Ok(()));
}

#[test]
fn a_read_cycle_answers_as_the_reads_one_by_one_whichever_servos_it_reads() {
    let mut chain = chain_2009();
    let goals: Vec<GoalCommand> =
        (1..=21).map(|id| GoalCommand { id, position: 480 + u16::from(id), speed: 0 }).collect();
    assert_eq!(chain.sync_write_goals(&goals), Ok(()));
    step_for(&mut chain, 0.3);
    assert_eq!(chain.set_failed(7, Some(FaultMode::NoAnswer)), Ok(()));
    // The same list twice (its packets reused), others, a servo not on the chain, the first again.
    let lists: [&[u8]; 6] =
        [&[1, 2, 3, 7, 21], &[1, 2, 3, 7, 21], &[21, 3, 1], &[4, 99, 5], &[1, 2], &[1, 2, 3, 7, 21]];
    for ids in lists {
        let mut cycle = [Err(BusError::NoAnswer { id: 0 }); 5];
        chain.read_states(ids, &mut cycle);
        for (&id, got) in ids.iter().zip(&cycle) {
            assert_eq!(*got, chain.read_state(id), "servo {id} of {ids:?}");
        }
        assert_eq!(cycle[0].map(|s| s.position), chain.read_state(ids[0]).map(|s| s.position));
    }
    let mut cycle = [Err(BusError::NoAnswer { id: 0 }); 3];
    chain.read_states(&[21, 3, 1], &mut cycle);
    assert_eq!(cycle.map(|r| r.map(|s| s.position)), [Ok(501), Ok(483), Ok(481)]);
}

#[test]
fn one_bus_cycle_allocates_nothing() {
    let mut chain = chain_2009();
    let goals: Vec<GoalCommand> = (1..=21).map(|id| GoalCommand { id, position: 500, speed: 200 }).collect();
    // Warm-up.
    assert_eq!(chain.sync_write_goals(&goals), Ok(()));
    let _ = chain.read_state(1);
    let before = allocations();
    for _ in 0..10 {
        assert_eq!(chain.sync_write_goals(&goals), Ok(()));
        chain.step(Duration::from_millis(10));
        for id in 1..=21 {
            assert!(chain.read_state(id).is_ok());
        }
        assert_eq!(chain.ping(99), Err(BusError::NoAnswer { id: 99 }));
    }
    assert_eq!(allocations() - before, 0, "allocations in ten bus cycles");
}

fn instruction_strategy() -> impl Strategy<Value = (u8, u8, Vec<u8>)> {
    // (id, instruction code, parameters) of well-formed instructions.
    prop_oneof![
        (0u8..=253).prop_map(|id| (id, 0x01, vec![])),
        (0u8..=253, any::<u8>(), 1u8..=255).prop_map(|(id, a, l)| (id, 0x02, vec![a, l])),
        (0u8..=253, proptest::collection::vec(any::<u8>(), 2..200)).prop_map(|(id, p)| (id, 0x03, p)),
        (0u8..=253, proptest::collection::vec(any::<u8>(), 2..200)).prop_map(|(id, p)| (id, 0x04, p)),
        (0u8..=253).prop_map(|id| (id, 0x05, vec![])),
        (1u8..=4, 1usize..=40, any::<u8>()).prop_map(|(l, n, a)| {
            let mut p = vec![a, l];
            for i in 0..n {
                p.push(i as u8);
                p.extend(vec![i as u8 ^ 0x5A; usize::from(l)]);
            }
            (0xFE, 0x83, p)
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn no_byte_sequence_panics_the_decoder(bytes in proptest::collection::vec(any::<u8>(), 0..2000), split in 1usize..64) {
        let mut decoder = Decoder::new();
        for chunk in bytes.chunks(split) {
            let mut rest = chunk;
            while !rest.is_empty() {
                let taken = decoder.feed(rest);
                rest = &rest[taken..];
                while decoder.next_event().is_some() {}
            }
        }
        prop_assert!(decoder.buffered() <= csbp::hw::dynamixel::decoder::CAPACITY);
    }

    #[test]
    fn no_byte_sequence_panics_the_emulator(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        let mut chain = EmulatedChain::new(&[(0, ServoModel::Rx28), (1, ServoModel::Ax12), (0xFF, ServoModel::Rx64)]);
        let mut replies = Vec::new();
        chain.handle(&bytes, &mut replies);
        chain.step(Duration::from_millis(10));
        // Whatever came in, what goes out is well-formed status packets.
        let mut decoder = Decoder::new();
        decoder.feed(&replies);
        while let Some(event) = decoder.next_event() {
            prop_assert!(matches!(event, DecodeEvent::Frame(_)), "{event:?}");
        }
    }

    #[test]
    fn instructions_round_trip_through_garbage_and_splits(
        (id, code, parameters) in instruction_strategy(),
        garbage in proptest::collection::vec(any::<u8>(), 0..40),
        split in 1usize..16,
    ) {
        let instruction = Instruction::parse(code, &parameters);
        prop_assert!(instruction.is_ok(), "{instruction:?}");
        let Ok(instruction) = instruction else { return Ok(()) };
        let mut packet = PacketBuffer::new();
        prop_assert!(instruction.encode(id, &mut packet).is_ok());
        // Garbage without a header in front, then the packet in pieces.
        let mut stream: Vec<u8> = garbage.iter().map(|b| if *b == 0xFF { 0 } else { *b }).collect();
        stream.extend_from_slice(packet.as_bytes());
        let mut decoder = Decoder::new();
        let mut found = Vec::new();
        for chunk in stream.chunks(split) {
            decoder.feed(chunk);
            while let Some(event) = decoder.next_event() {
                if let DecodeEvent::Frame(frame) = event {
                    found.push((frame.id, frame.first, frame.parameters.to_vec()));
                }
            }
        }
        prop_assert_eq!(found.len(), 1);
        let (decoded_id, decoded_code, decoded_parameters) = &found[0];
        prop_assert_eq!(Instruction::parse(*decoded_code, decoded_parameters), Ok(instruction));
        prop_assert_eq!(*decoded_id, id);
    }

    #[test]
    fn status_packets_round_trip(id in 0u8..=253, errors in 0u8..0x80, parameters in proptest::collection::vec(any::<u8>(), 0..100)) {
        let mut packet = PacketBuffer::new();
        prop_assert!(encode_status(id, ErrorBits(errors), &parameters, &mut packet).is_ok());
        prop_assert_eq!(decode_all(packet.as_bytes()), vec![(id, errors, parameters)]);
    }

    #[test]
    fn a_flipped_byte_is_never_taken_for_the_packet(
        (id, code, parameters) in instruction_strategy(),
        position in any::<prop::sample::Index>(),
        flip in 1u8..=255,
    ) {
        let Ok(instruction) = Instruction::parse(code, &parameters) else { return Ok(()) };
        let mut packet = PacketBuffer::new();
        prop_assert!(instruction.encode(id, &mut packet).is_ok());
        let mut bytes = packet.as_bytes().to_vec();
        let index = 2 + position.index(bytes.len() - 2);
        bytes[index] ^= flip;
        for (decoded_id, decoded_code, decoded_parameters) in decode_all(&bytes) {
            let same = decoded_id == id && decoded_code == code && decoded_parameters == parameters;
            prop_assert!(!same, "a damaged packet decoded as the original");
        }
    }
}
