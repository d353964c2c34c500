//! Team packets: round trips, the 128-byte bound over the largest possible packet, and
//! quantisation.

use csbp::net::auth::{Authenticator, Opener, Sealer};
use csbp::net::packet::frame::{self, HEADER_LEN, TAG_LEN};
use csbp::net::packet::{BodyCm, CaptainData, FieldCm, PacketBody, PoseCm, MAX_PACKET_LEN, MAX_ROBOTS};
use csbp::vocabulary::body::{Side, StaticMotion};
use csbp::vocabulary::ids::{BehaviorId, IdSet, MotionId, RoleId, StrategyId};
use csbp::vocabulary::robot::TeamColour;
use csbp::world::percepts::GoalColour;
use csbp::world::{FieldPosition, Pose};
use proptest::prelude::*;

const KEY: &[u8] = b"0123456789abcdef0123456789abcdef";

fn auth() -> Authenticator {
    Authenticator::with_key(KEY)
}

fn encoded_len<T: serde::Serialize>(value: &T) -> usize {
    use bincode::Options;
    frame::body_options().serialize(value).map(|b| b.len()).unwrap_or(usize::MAX)
}

/// The id of each level whose encoding is the longest.
fn longest<T: serde::Serialize + Copy>(all: &[T]) -> T {
    *all.iter().max_by_key(|v| encoded_len(*v)).expect("non-empty")
}

fn all_motions() -> Vec<MotionId> {
    let mut all = vec![MotionId::Stand, MotionId::Walk, MotionId::Head, MotionId::ControlledFall];
    all.extend(StaticMotion::ALL.iter().map(|m| MotionId::PlayStatic(*m)));
    for side in [Side::Left, Side::Right] {
        all.push(MotionId::DynamicKick(side));
        all.push(MotionId::OrthoDribble(side));
    }
    all
}

fn all_behaviors() -> Vec<BehaviorId> {
    use BehaviorId::*;
    vec![
        Stand,
        FindBall,
        SearchBall,
        StandUp,
        GoToBall,
        GoBehindBall,
        Dribble,
        OrthoDribble,
        Kick,
        SupportLr,
        SupportLeft,
        SupportRight,
        SupportFront,
        GoToPosition,
        DefendGoal,
        ChaseBall,
        HoldSpot,
    ]
}

fn all_roles() -> Vec<RoleId> {
    use RoleId::*;
    vec![Inactive, KickOffPosition, Striker, Wing, Supporter, Goalkeeper, Benched, Chaser, Defender]
}

fn all_strategies() -> Vec<StrategyId> {
    let mut all = vec![StrategyId::Stopped, StrategyId::Naive, StrategyId::Static];
    for goalkeeper in [false, true] {
        all.push(StrategyId::StrikerTwoWings { goalkeeper });
        all.push(StrategyId::StrikerWingSupporter { goalkeeper });
    }
    all
}

/// Every field present, every number at its longest varint encoding.
fn largest_body() -> PacketBody {
    let far = i16::MIN; // zig-zag 65535: the longest i16 varint
    PacketBody {
        ids: IdSet {
            motion: Some(longest(&all_motions())),
            behavior: Some(longest(&all_behaviors())),
            role: Some(longest(&all_roles())),
            strategy: Some(longest(&all_strategies())),
        },
        ball: Some(FieldCm { x: far, y: far }),
        ball_relative: Some(BodyCm { x: far, y: far }),
        ball_age_ms: u16::MAX,
        pose: Some(PoseCm { position: FieldCm { x: far, y: far }, heading_mrad: far }),
        opponent_goal: GoalColour::Blue,
        our_kick_off: Some(false),
        team_colour: TeamColour::Red,
        fallen: true,
        sensor_fault: true,
        penalised: true,
        benched: true,
        captain: Some(CaptainData {
            term: u32::MAX,
            epoch: u16::MAX,
            captain: u8::MAX,
            roles: [Some(longest(&all_roles())); MAX_ROBOTS],
        }),
    }
}

#[test]
fn the_largest_possible_packet_fits_the_spl_limit_with_header_and_tag() {
    let body = largest_body();
    let mut sealer = Sealer::new(u8::MAX, 11, u64::MAX, auth());
    let bytes = sealer.seal(&body).expect("the largest packet encodes");
    assert!(bytes.len() <= MAX_PACKET_LEN, "{} bytes > {MAX_PACKET_LEN}", bytes.len());
    assert_eq!(bytes.len(), HEADER_LEN + encoded_len(&body) + TAG_LEN);
    println!("largest team packet: {} bytes", bytes.len());
}

#[test]
fn a_sealed_packet_opens_to_the_same_content() {
    let body = largest_body();
    let mut sealer = Sealer::new(9, 3, 41, auth());
    let bytes = sealer.seal(&body).expect("encodes");
    let mut opener = Opener::new(9, 1, auth());
    let packet = opener.open(&bytes).expect("opens");
    assert_eq!(packet.body, body);
    assert_eq!((packet.header.team, packet.header.robot, packet.header.sequence), (9, 3, 41));
    assert_eq!(sealer.next_sequence(), 42);
}

#[test]
fn an_empty_body_is_small() {
    let body = PacketBody::empty(TeamColour::Blue, GoalColour::Yellow);
    let bytes = Sealer::new(1, 1, 0, auth()).seal(&body).expect("encodes");
    // 45 with the sensor-fault flag (one byte more than before it).
    assert!(bytes.len() <= 45, "{} bytes", bytes.len());
}

#[test]
fn positions_travel_to_the_centimetre() {
    let pose = Pose::new(-2.87, 1.234, -2.5);
    let back = PoseCm::from_pose(pose).to_pose();
    assert!((back.position.x + 2.87).abs() < 0.005 && (back.position.y - 1.23).abs() < 0.005);
    assert!((back.heading + 2.5).abs() < 0.0005);
    let ball = FieldCm::from_field(FieldPosition::new(3.0, -2.0));
    assert_eq!(ball, FieldCm { x: 300, y: -200 });
}

fn arbitrary_body() -> impl Strategy<Value = PacketBody> {
    let point = (any::<i16>(), any::<i16>());
    (
        (
            prop::option::of(prop::sample::select(all_motions())),
            prop::option::of(prop::sample::select(all_behaviors())),
            prop::option::of(prop::sample::select(all_roles())),
            prop::option::of(prop::sample::select(all_strategies())),
        ),
        prop::option::of(point),
        prop::option::of(point),
        any::<u16>(),
        prop::option::of((point, any::<i16>())),
        any::<bool>(),
        prop::option::of(any::<bool>()),
        any::<[bool; 4]>(),
        prop::option::of((
            any::<u32>(),
            any::<u16>(),
            any::<u8>(),
            prop::array::uniform11(prop::option::of(prop::sample::select(all_roles()))),
        )),
    )
        .prop_map(|((m, b, r, s), ball, rel, age, pose, blue, kick, flags, captain)| PacketBody {
            ids: IdSet { motion: m, behavior: b, role: r, strategy: s },
            ball: ball.map(|(x, y)| FieldCm { x, y }),
            ball_relative: rel.map(|(x, y)| BodyCm { x, y }),
            ball_age_ms: age,
            pose: pose.map(|((x, y), h)| PoseCm { position: FieldCm { x, y }, heading_mrad: h }),
            opponent_goal: if blue { GoalColour::Blue } else { GoalColour::Yellow },
            our_kick_off: kick,
            team_colour: if flags[3] { TeamColour::Red } else { TeamColour::Blue },
            fallen: flags[0],
            sensor_fault: flags[0] && flags[2],
            penalised: flags[1],
            benched: flags[2],
            captain: captain.map(|(term, epoch, captain, roles)| CaptainData { term, epoch, captain, roles }),
        })
}

proptest! {
    #[test]
    fn every_packet_round_trips_within_the_limit(body in arbitrary_body(), team in any::<u8>(),
                                                 robot in 1u8..=11, sequence in any::<u64>()) {
        let bytes = Sealer::new(team, robot, sequence, auth()).seal(&body).expect("encodes");
        prop_assert!(bytes.len() <= MAX_PACKET_LEN);
        let me = if robot == 1 { 2 } else { 1 };
        let packet = Opener::new(team, me, auth()).open(&bytes).expect("opens");
        prop_assert_eq!(packet.body, body);
        prop_assert_eq!(packet.header.sequence, sequence);
    }
}
