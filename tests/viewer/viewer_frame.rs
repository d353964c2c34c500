//! The viewer's wire format: round trips, size, late joiners, and bad input.

use csbp::replay::snapshot;
use csbp::sim::field::{AbsolutePose, AbsolutePosition};
use csbp::viewer::demo::DemoMatch;
use csbp::viewer::encoding::{FrameDecoder, FrameEncoder};
use csbp::viewer::frame::{Alarm, CameraView, Captain, Frame, PacketLine, RobotFrame, RobotState, TeamFrame, ViewOf};
use csbp::viewer::SimSpeed;
use csbp::vocabulary::body::StaticMotion;
use csbp::vocabulary::ids::{BehaviorId, IdSet, MotionId, RoleId, StrategyId};
use csbp::world::percepts::GoalColour;
use csbp::world::GamePhase;

fn six_robot_frame() -> Frame {
    let camera = CameraView { pan: -0.4, fov: 1.2, range: 3.5 };
    let mut robots = Vec::new();
    for (t, team) in [5u8, 9].into_iter().enumerate() {
        for id in 1..=3u8 {
            let pose = AbsolutePose::new(
                -2.9 + f64::from(id) * 0.77 + t as f64,
                1.95 - f64::from(id) * 0.61,
                3.1 - f64::from(id),
            );
            let mut robot = RobotFrame::new(team, id, pose, camera);
            robot.ids = IdSet {
                motion: Some(MotionId::PlayStatic(StaticMotion::KickLeft)),
                behavior: Some(BehaviorId::GoBehindBall),
                role: Some(if id == 1 { RoleId::Striker } else { RoleId::Wing }),
                strategy: Some(StrategyId::StrikerTwoWings { goalkeeper: t == 1 }),
            };
            robot.ball_belief = (id != 2).then_some(AbsolutePosition::new(0.512, -0.25));
            robots.push(robot);
        }
    }
    robots[4].state = RobotState {
        fallen: true,
        benched: true,
        penalised: false,
        stopped: true,
        dead: true,
        lost: false,
        sensor_fault: true,
    };
    robots[5].state.lost = true;
    robots[4].ids.role = Some(RoleId::Benched);
    Frame {
        time_ms: 123_456,
        phase: GamePhase::Playing,
        first_half: false,
        seconds_remaining: 431,
        speed: SimSpeed::Faster(4),
        teams: vec![
            TeamFrame {
                team: 5,
                attacks: GoalColour::Blue,
                score: 2,
                strategy: Some(StrategyId::Naive),
                captain: Some(Captain { robot: 2, term: 7 }),
            },
            TeamFrame { team: 9, attacks: GoalColour::Yellow, score: 0, strategy: None, captain: None },
        ],
        robots,
        ball: Some(AbsolutePosition::new(1.234, -0.5)),
        packets: vec![PacketLine::to_all(5, 1), PacketLine::delivered(9, 3, &[1, 2])],
        alarms: vec![Alarm { team: 9, robot: 2, text: "cannot stand up: benched".into() }],
        view: None,
    }
}

#[test]
fn a_frame_round_trips_through_the_wire_format() {
    let frame = six_robot_frame();
    let mut encoder = FrameEncoder::new();
    let mut decoder = FrameDecoder::new();
    let wire =
        decoder.decode(&encoder.encode(&frame)).unwrap_or_else(|e| panic!("{e}")).unwrap_or_else(|| panic!("no frame"));
    assert_eq!(
        (wire.time_ms, wire.phase, wire.first_half, wire.seconds_remaining),
        (123_456, GamePhase::Playing, false, 431)
    );
    assert_eq!(wire.speed, SimSpeed::Faster(4));
    assert_eq!(wire.ball, Some((1.234, -0.5)));
    assert_eq!(wire.teams[0].strategy.as_deref(), Some("Naive"));
    assert_eq!(wire.teams[0].captain, Some(Captain { robot: 2, term: 7 }));
    assert_eq!((wire.teams[0].attacks, wire.teams[1].strategy.as_deref()), (GoalColour::Blue, None));
    assert_eq!(wire.robots.len(), 6);
    for (sent, got) in frame.robots.iter().zip(&wire.robots) {
        assert_eq!((got.team, got.id, got.state), (sent.team, sent.id, sent.state));
        assert!((got.x - sent.pose.position.x).abs() <= 0.0005 && (got.y - sent.pose.position.y).abs() <= 0.0005);
        assert!((got.heading - sent.pose.heading).abs() <= 0.0001, "{} vs {}", got.heading, sent.pose.heading);
        assert!(
            (got.camera.pan + 0.4).abs() < 1e-4
                && (got.camera.fov - 1.2).abs() <= 0.5f64.to_radians()
                && (got.camera.range - 3.5).abs() < 1e-9
        );
        assert_eq!(got.ball_belief.is_some(), sent.ball_belief.is_some());
    }
    let striker = &wire.robots[0];
    assert_eq!(striker.role.as_deref(), Some("Striker"));
    assert_eq!(striker.behavior.as_deref(), Some("GoBehindBall"));
    assert_eq!(striker.motion.as_deref(), Some("Play(KickLeft)"));
    assert_eq!(striker.strategy.as_deref(), Some("StrikerTwoWings"));
    assert_eq!(wire.robots[3].strategy.as_deref(), Some("StrikerTwoWings+Keeper"));
    assert_eq!(wire.robots[4].role.as_deref(), Some("Benched"));
    assert_eq!(wire.robots[0].ball_belief, Some((0.512, -0.25)));
    assert_eq!(wire.packets, frame.packets);
    assert_eq!(wire.packets[1].receiver_list(), vec![1, 2], "delivered to robots 1 and 2");
    assert!(wire.robots[5].state.lost && !wire.robots[4].state.lost);
    assert_eq!(wire.view, None);
    assert_eq!(wire.alarms, frame.alarms);
}

#[test]
fn a_robot_view_names_its_robot_and_costs_two_bytes() {
    let mut frame = six_robot_frame();
    let truth = FrameEncoder::new().encode(&frame).len();
    frame.view = Some(ViewOf { team: 9, robot: 3 });
    frame.robots[2].state.lost = true;
    let bytes = FrameEncoder::new().encode(&frame);
    assert_eq!(bytes.len(), truth + 2);
    let wire = FrameDecoder::new().decode(&bytes).ok().flatten().unwrap_or_else(|| panic!("no frame"));
    assert_eq!(wire.view, Some(ViewOf { team: 9, robot: 3 }));
    assert!(wire.robots[2].state.lost);
    assert_eq!(wire.robots.len(), 6);
    assert!((wire.robots[1].x - frame.robots[1].pose.position.x).abs() <= 0.0005);
}

#[test]
fn frames_are_compact_once_the_names_are_known() {
    let frame = six_robot_frame();
    let mut encoder = FrameEncoder::new();
    let first = encoder.encode(&frame).len();
    let steady = encoder.encode(&frame).len();
    assert!(first > steady + 50, "the first frame carries the names ({first} vs {steady} bytes)");
    // 6 robots at 30 frames/s: well under 10 kB/s, against ~3 kB per frame as JSON.
    assert_eq!(steady, 198, "version 3: 198 bytes for this 6-robot frame (version 2: 192, version 1: 202)");
    let json = serde_json::to_vec(&frame).map(|j| j.len()).unwrap_or(0);
    assert!(json > 8 * steady, "JSON {json} bytes vs binary {steady}");
}

#[test]
fn a_late_page_decodes_with_the_name_table() {
    let mut encoder = FrameEncoder::new();
    let frame = six_robot_frame();
    encoder.encode(&frame);
    let steady = encoder.encode(&frame);
    let mut late = FrameDecoder::new();
    let error = late.decode(&steady).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.contains("unknown name index"), "{error}");
    assert_eq!(late.decode(&encoder.name_table()).ok(), Some(None));
    let wire = late.decode(&steady).ok().flatten().unwrap_or_else(|| panic!("no frame after the name table"));
    assert_eq!(wire.robots[0].role.as_deref(), Some("Striker"));
}

#[test]
fn broken_messages_are_errors_not_panics() {
    let mut encoder = FrameEncoder::new();
    let bytes = encoder.encode(&six_robot_frame());
    for cut in 0..bytes.len() {
        assert!(FrameDecoder::new().decode(&bytes[..cut]).is_err(), "a frame cut at {cut} decoded");
    }
    let mut longer = bytes.clone();
    longer.push(0);
    let error = FrameDecoder::new().decode(&longer).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.contains("left over"), "{error}");
    let mut version = bytes.clone();
    version[1] = 99;
    assert!(FrameDecoder::new().decode(&version).is_err());
    // Every single-byte corruption is handled (decoded or refused) without a panic.
    for at in 0..bytes.len() {
        let mut corrupt = bytes.clone();
        corrupt[at] ^= 0xA5;
        let _ = FrameDecoder::new().decode(&corrupt);
    }
}

#[test]
fn out_of_range_values_are_clamped_not_wrapped() {
    let mut frame = six_robot_frame();
    frame.robots[0].pose.position.x = 1e9;
    frame.robots[1].pose.position.y = f64::NAN;
    frame.robots[2].pose.heading = 7.0;
    let mut encoder = FrameEncoder::new();
    let wire = FrameDecoder::new().decode(&encoder.encode(&frame)).ok().flatten().unwrap_or_else(|| panic!("no frame"));
    assert!((wire.robots[0].x - 32.767).abs() < 1e-9);
    assert_eq!(wire.robots[1].y, 0.0);
    assert!((wire.robots[2].heading - (7.0 - std::f64::consts::TAU)).abs() < 1e-3);
}

#[test]
fn snapshots_round_trip_and_refuse_other_versions() {
    let frame = six_robot_frame();
    let bytes = snapshot::encode(&frame);
    assert_eq!(snapshot::decode(&bytes).ok(), Some(frame));
    let mut other = bytes.clone();
    other[0] = 42;
    assert!(snapshot::decode(&other).err().map(|e| e.to_string()).unwrap_or_default().contains("version 42"));
    assert!(snapshot::decode(&bytes[..bytes.len() / 2]).is_err());
    assert!(snapshot::decode(&[]).is_err());
}

#[test]
fn the_demo_match_plays_and_obeys_the_operator() {
    use csbp::viewer::ViewerCommand;
    let camera = CameraView { pan: 0.0, fov: 1.0, range: 3.0 };
    let mut a = DemoMatch::new(4, camera);
    let mut b = DemoMatch::new(4, camera);
    a.advance(3_000);
    for _ in 0..300 {
        b.advance(10);
    }
    assert_eq!(a.frame(), b.frame(), "a pure function of seed and virtual time");
    let start = a.frame();
    a.advance(2_000);
    let later = a.frame();
    let moved = start.robots.iter().zip(&later.robots).any(|(p, q)| p.pose.position.distance(q.pose.position) > 0.2);
    assert!(moved, "robots walk");
    assert!(!later.packets.is_empty(), "robots send team packets");
    a.apply(&ViewerCommand::SwitchStrategy { team: 1, strategy: StrategyId::Naive });
    a.apply(&ViewerCommand::KillRobot { team: 2, robot: 3 });
    a.advance(100);
    let frame = a.frame();
    assert_eq!(a.strategy(1), Some(StrategyId::Naive));
    assert!(frame.robots.iter().filter(|r| r.team == 1).all(|r| r.ids.role == Some(RoleId::Chaser)));
    let dead = frame.robot(2, 3).map(|r| (r.state.dead, r.state.benched, r.ids.role));
    assert_eq!(dead, Some((true, true, Some(RoleId::Benched))));
    assert_eq!(frame.alarms.len(), 1, "killing raises an alarm");
}

#[test]
fn a_pose_belief_travels_with_its_robot_and_costs_fifteen_bytes() {
    use csbp::viewer::frame::BeliefFrame;
    use csbp::world::PoseCertainty;
    let mut frame = six_robot_frame();
    let without = FrameEncoder::new().encode(&frame).len();
    let belief = BeliefFrame {
        pose: AbsolutePose::new(-1.25, 0.75, 2.5),
        major: 0.31,
        minor: 0.04,
        axis: -0.7,
        heading_sigma: 0.12,
        certainty: PoseCertainty::Ambiguous,
    };
    frame.robots[2].pose_belief = Some(belief);
    let bytes = FrameEncoder::new().encode(&frame);
    assert_eq!(bytes.len(), without + 15);
    let wire = FrameDecoder::new().decode(&bytes).unwrap().unwrap();
    let got = wire.robots[2].pose_belief.expect("the belief is in the frame");
    assert!(wire.robots.iter().enumerate().all(|(i, r)| (i == 2) == r.pose_belief.is_some()));
    assert!((got.pose.position.x + 1.25).abs() < 5e-4 && (got.pose.position.y - 0.75).abs() < 5e-4);
    assert!((got.pose.heading - 2.5).abs() < 1e-4 && (got.axis + 0.7).abs() < 1e-4);
    assert!((got.major - 0.31).abs() < 5e-4 && (got.minor - 0.04).abs() < 5e-4);
    assert!((got.heading_sigma - 0.12).abs() < 1e-4);
    assert_eq!(got.certainty, PoseCertainty::Ambiguous);
    // The page's decoder reads the same layout.
    let page = include_str!("../../src/viewer/static/viewer.js");
    assert!(page.contains("(more & 1)") && page.contains("version !== 3"), "viewer.js decodes pose beliefs");
}
