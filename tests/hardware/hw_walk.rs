//! The walk (R-MOT-3/4/5/7/8): leg kinematics of both generations, the central filter, start
//! without restart, stop to a stable stand, a non-leg servo failure, and fall detection.

use std::time::Duration;

use csbp::config::default_layers;
use csbp::hw::bus::emulated::EmulatedChain;
use csbp::hw::bus::emulated_servo::FaultMode;
use csbp::hw::config::HardwareConfig;
use csbp::hw::engine::{EngineMode, MotionEngine};
use csbp::hw::motion::{BodyLayout, MotionLibrary};
use csbp::hw::servo::profile::BodyProfile;
use csbp::hw::walk::{
    forward, inverse, BodyInputs, FeetPressure, FootPressure, FootTarget, LegAngles, Tilt, WalkFilter,
};
use csbp::vocabulary::body::{BodyCommand, BodyEvent, LyingPose, ServoFaultKind, Side, StaticMotion, WalkRequest};
use csbp::vocabulary::robot::Generation;
use nalgebra::Vector3;

fn hardware() -> HardwareConfig {
    match default_layers().map_err(|e| e.to_string()).and_then(|l| l.section("hardware").map_err(|e| e.to_string())) {
        Ok(c) => c,
        Err(e) => panic!("defaults: {e}"),
    }
}

fn engine(generation: Generation) -> (MotionEngine, EmulatedChain, BodyLayout) {
    let profile = BodyProfile::shipped(generation).unwrap_or_else(|e| panic!("{e}"));
    let layout = BodyLayout::from_profile(&profile);
    let library = MotionLibrary::shipped(&layout).unwrap_or_else(|e| panic!("{e}"));
    let engine = MotionEngine::new(&profile, &hardware(), library, None).unwrap_or_else(|e| panic!("{e}"));
    (engine, EmulatedChain::for_body(&profile), layout)
}

const DT: f64 = 0.01;

fn standing() -> BodyInputs {
    let foot = FootPressure { front: 7.0, back: 7.0 };
    BodyInputs { feet: Some(FeetPressure { left: foot, right: foot }), tilt: None }
}

fn run(engine: &mut MotionEngine, chain: &mut EmulatedChain, cycles: usize, inputs: &BodyInputs) -> Vec<BodyEvent> {
    let mut events = Vec::new();
    for _ in 0..cycles {
        crate::feel::feel(engine, chain, inputs);
        events.extend(engine.cycle(DT, chain).events.iter());
        chain.step(Duration::from_secs_f64(DT));
    }
    events
}

/// Idle, then walking at `forward` m/s.
fn walking(generation: Generation, forward: f64) -> (MotionEngine, EmulatedChain, BodyLayout) {
    let (mut engine, mut chain, layout) = engine(generation);
    run(&mut engine, &mut chain, 2, &standing());
    engine.command(BodyCommand::PlayStatic(StaticMotion::Idle));
    run(&mut engine, &mut chain, 160, &standing());
    engine.command(BodyCommand::Walk(WalkRequest { forward, sideways: 0.0, rotation: 0.0, inertia: 0.0 }));
    run(&mut engine, &mut chain, 100, &standing());
    assert_eq!(engine.mode(), EngineMode::Walking);
    (engine, chain, layout)
}

#[test]
fn inverse_then_forward_kinematics_round_trip_for_both_legs() {
    let config = hardware();
    for generation in [Generation::Gen2009, Generation::Gen2008] {
        let leg = config.walk.gait(generation).leg;
        let height = config.walk.gait(generation).walk_height;
        let mut checked = 0;
        for ix in -4..=4 {
            for iy in -3..=3 {
                for iz in 0..4 {
                    for yaw in [-0.3, 0.0, 0.25] {
                        let target = FootTarget {
                            position: Vector3::new(
                                f64::from(ix) * 0.015,
                                f64::from(iy) * 0.012,
                                -height + f64::from(iz) * 0.012,
                            ),
                            yaw,
                        };
                        let Ok(angles) = inverse(&leg, &target) else { continue };
                        let pose = forward(&leg, &angles);
                        assert!(
                            (pose.position - target.position).norm() < 1e-9,
                            "{generation:?} {target:?} → {pose:?}"
                        );
                        assert!((pose.yaw() - yaw).abs() < 1e-9);
                        assert!(pose.tilt() < 1e-6, "the sole stays flat");
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 500, "{generation:?}: only {checked} targets reachable");
        // And back: FK then IK gives the same angles for a flat-foot posture.
        let angles = LegAngles {
            hip_yaw: 0.1,
            hip_roll: 0.05,
            hip_pitch: 0.5,
            knee_upper: 0.45,
            knee_lower: 0.45,
            ankle_pitch: 0.5 - 0.9,
            ankle_roll: -0.05,
        };
        let pose = forward(&leg, &angles);
        let target = FootTarget { position: pose.position, yaw: pose.yaw() };
        let again = inverse(&leg, &target).unwrap_or_default();
        assert!((again.knee() - 0.9).abs() < 1e-9 && (again.hip_pitch - 0.5).abs() < 1e-9, "{again:?}");
    }
}

#[test]
fn the_filter_limits_scales_and_normalises() {
    let config = hardware();
    let gait = config.walk.gait(Generation::Gen2008).clone();
    let mut filter = WalkFilter::new();
    // |(f, s)| above the limit: the direction is kept, the length cut, then each component.
    let request = WalkRequest { forward: 1.0, sideways: 1.0, rotation: 9.0, inertia: 0.0 };
    let speed = filter.step(&request, &gait, config.walk.inertia_period_s, DT);
    let limited = gait.max_speed_vector / 2f64.sqrt();
    assert!((speed.forward - limited.min(gait.max_forward)).abs() < 1e-12);
    assert!(speed.sideways.abs() <= gait.sideways_limit(gait.max_rotation) + 1e-12);
    assert_eq!(speed.rotation, gait.max_rotation);
    // 2008: backwards is slower than forwards.
    filter.reset();
    let back = filter.step(&WalkRequest { forward: -1.0, ..WalkRequest::default() }, &gait, 0.1, DT);
    assert_eq!(back.forward, -gait.max_backward);
    // Inertia: the command moves gradually, more slowly the larger the inertia.
    let mut slow = WalkFilter::new();
    let mut fast = WalkFilter::new();
    let go = |inertia| WalkRequest { forward: 0.1, sideways: 0.0, rotation: 0.0, inertia };
    let a = slow.step(&go(0.9), &gait, 0.1, DT).forward;
    let b = fast.step(&go(0.3), &gait, 0.1, DT).forward;
    assert!(a > 0.0 && a < b && b < 0.1, "{a} {b}");
    for _ in 0..500 {
        slow.step(&go(0.9), &gait, 0.1, DT);
    }
    assert!((slow.current().forward - 0.1).abs() < 1e-3);
    let garbage = WalkFilter::new().step(&WalkRequest { forward: f64::NAN, ..WalkRequest::default() }, &gait, 0.1, DT);
    assert_eq!(garbage.forward, 0.0);
}

/// R-MOT-4: rotation and sideways walking together is a known instability. Whatever a behavior
/// requests, and however the inertia blends successive requests, the filtered command never
/// rotates faster than the simulator's `unstable_rotation` while walking sideways faster than its
/// `unstable_sideways` (configs/sim/physics.toml), and the guard only costs sideways speed.
#[test]
fn the_filter_keeps_rotation_and_sideways_walking_apart() {
    let config = hardware();
    let physics = csbp::sim::config::SimConfig::defaults().unwrap_or_else(|e| panic!("{e}")).physics;
    for generation in [Generation::Gen2009, Generation::Gen2008] {
        let gait = config.walk.gait(generation).clone();
        // Without rotation the whole sideways range is there; at full rotation none of it.
        assert_eq!(gait.sideways_limit(0.0), gait.max_sideways);
        assert!(gait.sideways_limit(gait.max_rotation) < physics.unstable_sideways);
        let mut filter = WalkFilter::new();
        let mut worst: f64 = 0.0;
        let requests = [(0.0, 1.0, 1.0), (0.0, -1.0, 0.7), (0.2, 0.3, -0.65), (0.0, 1.0, 0.0), (0.1, 0.0, 1.0)];
        for inertia in [0.0, 0.5, 0.9] {
            for step in 0..400 {
                // Switch between the requests every 0.2 s: the inertia blends them.
                let (forward, sideways, rotation) = requests[(step / 20) % requests.len()];
                let request = WalkRequest { forward, sideways, rotation, inertia };
                let speed = filter.step(&request, &gait, config.walk.inertia_period_s, DT);
                assert!(speed.sideways.abs() <= gait.sideways_limit(speed.rotation) + 1e-12, "{speed:?}");
                let unstable = speed.rotation.abs() > physics.unstable_rotation
                    && speed.sideways.abs() > physics.unstable_sideways;
                assert!(!unstable, "{generation:?} inertia {inertia}: {speed:?}");
                worst = worst.max(speed.sideways.abs().min(speed.rotation.abs()));
            }
        }
        assert!(worst > 0.0, "the requests did combine rotation and sideways walking");
        // The rotation is not cut by the guard, only the sideways speed.
        filter.reset();
        let turn = WalkRequest { forward: 0.0, sideways: 1.0, rotation: 1.0, inertia: 0.0 };
        assert_eq!(filter.step(&turn, &gait, config.walk.inertia_period_s, DT).rotation, gait.max_rotation);
    }
}

#[test]
fn start_while_walking_does_not_restart_the_gait() {
    let (mut engine, mut chain, _) = walking(Generation::Gen2009, 0.1);
    let before = engine.phase().unwrap_or_else(|| panic!("walking has a phase"));
    assert!(before.step >= 2, "{before:?}");
    engine.command(BodyCommand::Walk(WalkRequest { forward: 0.2, sideways: 0.05, rotation: 0.0, inertia: 0.0 }));
    run(&mut engine, &mut chain, 1, &standing());
    let after = engine.phase().unwrap_or_else(|| panic!("still walking"));
    assert_eq!(after.step, before.step, "same step");
    assert!(after.progress > before.progress || after.step > before.step);
    // The faster speed takes effect: odometry per cycle grows within two steps.
    let mut travelled = 0.0;
    for _ in 0..100 {
        travelled += engine.cycle(DT, &mut chain).odometry.forward;
        chain.step(Duration::from_secs_f64(DT));
    }
    assert!(travelled > 0.15, "1 s at 0.2 m/s, travelled {travelled}");
}

#[test]
fn stop_settles_to_a_stable_stand() {
    for generation in [Generation::Gen2009, Generation::Gen2008] {
        let (mut engine, mut chain, layout) = walking(generation, 0.15);
        engine.command(BodyCommand::StopWalk);
        let step = hardware().walk.gait(generation).step_duration_s;
        let events = run(&mut engine, &mut chain, ((2.0 * step) / DT) as usize + 2, &standing());
        assert!(events.contains(&BodyEvent::WalkStopped), "{generation:?}: {events:?}");
        assert_eq!(engine.mode(), EngineMode::Ready);
        // A stand: both soles flat and level, under the hips, the legs hold still.
        run(&mut engine, &mut chain, 20, &standing());
        let positions: Vec<u16> = engine.last_report().servos().iter().map(|s| s.present.position).collect();
        let (left, right) = engine.feet_from_positions(&positions);
        assert!((left.position.z - right.position.z).abs() < 0.004, "{left:?} {right:?}");
        assert!(left.position.x.abs() < 0.006 && right.position.x.abs() < 0.006, "{left:?} {right:?}");
        assert!(left.tilt() < 0.03 && right.tilt() < 0.03);
        let goals: Vec<u16> = engine.last_report().servos().iter().map(|s| s.goal).collect();
        run(&mut engine, &mut chain, 10, &standing());
        let later: Vec<u16> = engine.last_report().servos().iter().map(|s| s.goal).collect();
        assert_eq!(goals, later, "{generation:?}: the stand holds still");
        let odometry = engine.cycle(DT, &mut chain).odometry;
        assert_eq!((odometry.forward, odometry.left, odometry.turn), (0.0, 0.0, 0.0));
        // A stop while standing is answered at once (a behavior waiting for it never hangs).
        engine.command(BodyCommand::StopWalk);
        assert_eq!(run(&mut engine, &mut chain, 1, &standing()), vec![BodyEvent::WalkStopped]);
        assert!(layout.len() >= 18);
    }
}

#[test]
fn a_failed_arm_servo_is_reported_and_the_walk_goes_on() {
    let (mut engine, mut chain, layout) = walking(Generation::Gen2009, 0.1);
    let elbow = layout.index_of("left_elbow").unwrap_or(0);
    let id = layout.ids.get(elbow).copied().unwrap_or(0);
    assert!(chain.set_failed(id, Some(FaultMode::NoAnswer)).is_ok());
    let phase = engine.phase().map(|p| p.step).unwrap_or(0);
    let events = run(&mut engine, &mut chain, 100, &standing());
    let faults: Vec<_> = events.iter().filter(|e| matches!(e, BodyEvent::ServoFault(_))).collect();
    assert_eq!(faults.len(), 1, "reported once: {events:?}");
    assert!(
        matches!(faults.first(), Some(BodyEvent::ServoFault(f)) if f.servo_id == id && f.kind == ServoFaultKind::NoAnswer)
    );
    assert_eq!(engine.mode(), EngineMode::Walking);
    assert!(engine.phase().map(|p| p.step).unwrap_or(0) >= phase + 3, "the gait steps on");
    let report = engine.last_report();
    assert_eq!(report.servos().get(elbow).and_then(|s| s.fault), Some(ServoFaultKind::NoAnswer));
    assert!(report.servos().iter().enumerate().all(|(i, s)| i == elbow || s.fault.is_none()));
}

#[test]
fn feet_without_weight_are_a_fall_then_a_controlled_fall_then_fallen() {
    let (mut engine, mut chain, _) = walking(Generation::Gen2009, 0.1);
    // Weight on the toes, then no weight at all: falling forwards.
    let toes = FootPressure { front: 12.0, back: 1.0 };
    let leaning = BodyInputs { feet: Some(FeetPressure { left: toes, right: toes }), tilt: None };
    run(&mut engine, &mut chain, 5, &leaning);
    let air = BodyInputs { feet: Some(FeetPressure::default()), tilt: None };
    let events = run(&mut engine, &mut chain, 5, &air);
    assert!(events.is_empty(), "not yet: {events:?}");
    run(&mut engine, &mut chain, 10, &air);
    assert_eq!(engine.mode(), EngineMode::Falling(LyingPose::Prone));
    let events = run(&mut engine, &mut chain, 60, &air);
    assert_eq!(events, vec![BodyEvent::Fallen(LyingPose::Prone)]);
    assert_eq!(engine.mode(), EngineMode::Lying(LyingPose::Prone));
    assert!(engine.phase().is_none(), "the walk terminated");
    // Lying: a walk is refused, a stand-up motion plays; both feet loaded again → Standing.
    engine.command(BodyCommand::Walk(WalkRequest { forward: 0.1, ..WalkRequest::default() }));
    assert_eq!(engine.mode(), EngineMode::Lying(LyingPose::Prone));
    engine.command(BodyCommand::PlayStatic(StaticMotion::StandUpFromProne));
    let events = run(&mut engine, &mut chain, 740, &air);
    assert!(events.contains(&BodyEvent::MotionFinished(StaticMotion::StandUpFromProne)));
    assert_eq!(events.last(), Some(&BodyEvent::Fallen(LyingPose::Prone)), "feet still unloaded: {events:?}");
    engine.command(BodyCommand::PlayStatic(StaticMotion::StandUpFromProne));
    // The feet stay unloaded until the motion has played to its end, then carry the robot.
    let mut events = Vec::new();
    for _ in 0..1000 {
        events.extend(run(&mut engine, &mut chain, 1, &air));
        if events.contains(&BodyEvent::MotionFinished(StaticMotion::StandUpFromProne)) {
            break;
        }
    }
    events.extend(run(&mut engine, &mut chain, 20, &standing()));
    assert_eq!(events.last(), Some(&BodyEvent::Standing), "{events:?}");
    assert_eq!(engine.mode(), EngineMode::Ready);
}

#[test]
fn a_tilt_beyond_the_limit_is_a_fall_in_its_direction() {
    // The 2010 body's IMU: the accelerometer says the body leans back, the filter follows.
    let (mut engine, mut chain, _) = walking(Generation::Gen2010, 0.0);
    let back = BodyInputs { feet: standing().feet, tilt: Some(Tilt { pitch: -0.9, roll: 0.1 }) };
    let events = run(&mut engine, &mut chain, 150, &back);
    assert_eq!(events, vec![BodyEvent::Fallen(LyingPose::Supine)]);
}

#[test]
fn dynamic_kick_and_ortho_dribble_are_walk_functions() {
    let (mut engine, mut chain, _) = walking(Generation::Gen2009, 0.05);
    engine.command(BodyCommand::DynamicKick(Side::Right));
    let events = run(&mut engine, &mut chain, 80, &standing());
    assert!(events.contains(&BodyEvent::DynamicKickFinished(Side::Right)), "{events:?}");
    assert_eq!(engine.mode(), EngineMode::Walking, "the walk goes on after the kick");
    engine.command(BodyCommand::OrthoDribble(Side::Left));
    run(&mut engine, &mut chain, 60, &standing());
    let mut left = 0.0;
    for _ in 0..100 {
        left += engine.cycle(DT, &mut chain).odometry.left;
        chain.step(Duration::from_secs_f64(DT));
    }
    assert!(left > 0.05, "ortho-dribble walks sideways: {left}");
    // The head moves independently of the walk and is clamped to the league maximum.
    engine.command(BodyCommand::Head { pan: 3.0, tilt: 0.2 });
    let report = *engine.cycle(DT, &mut chain);
    assert_eq!(report.head, (hardware().head.max_pan, 0.2));
    assert_eq!(report.mode, EngineMode::Walking);
}
