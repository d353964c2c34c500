//! The real-time actor: the engine on a pinned thread at 200 Hz with the emulated chain; counts
//! (cycles, lateness samples, events), not timing, are asserted.

use std::time::{Duration, Instant};

use csbp::config::default_layers;
use csbp::hw::bus::emulated::EmulatedChain;
use csbp::hw::config::HardwareConfig;
use csbp::hw::engine::{EngineMode, MotionEngine};
use csbp::hw::motion::{BodyLayout, MotionLibrary};
use csbp::hw::realtime::{EmulatedHardware, RealtimeBody, RealtimeOptions};
use csbp::hw::servo::profile::BodyProfile;
use csbp::hw::walk::{BodyInputs, FeetPressure, FootPressure};
use csbp::vocabulary::body::{BodyCommand, BodyEvent, BodyPort, StaticMotion, WalkRequest};
use csbp::vocabulary::robot::Generation;

use crate::counting_allocator::allocations;

fn wait_for_event(body: &mut RealtimeBody, wanted: BodyEvent, seen: &mut Vec<BodyEvent>) -> bool {
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(10) {
        body.drain_events(|e| seen.push(e));
        if seen.contains(&wanted) {
            return true;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    false
}

#[test]
fn the_real_time_loop_runs_the_engine_at_200_hz() {
    let hardware: HardwareConfig = default_layers()
        .map_err(|e| e.to_string())
        .and_then(|l| l.section("hardware").map_err(|e| e.to_string()))
        .unwrap_or_else(|e| panic!("{e}"));
    let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
    let layout = BodyLayout::from_profile(&profile);
    let library = MotionLibrary::shipped(&layout).unwrap_or_else(|e| panic!("{e}"));
    let raise = library.get(StaticMotion::RaiseArms).map(|m| m.duration_s()).unwrap_or(0.0);
    let engine = MotionEngine::new(&profile, &hardware, library, None).unwrap_or_else(|e| panic!("{e}"));
    let mut chain = EmulatedChain::for_body(&profile);
    chain.set_feet_standing(14.0);
    let emulated = EmulatedHardware { chain };
    let mut options = RealtimeOptions::from_config(&hardware);
    options.rate_hz = 200;
    options.record_lateness = 10_000;
    let mut body = RealtimeBody::spawn(engine, emulated, options).unwrap_or_else(|e| panic!("{e}"));
    let mut seen = Vec::new();
    body.command(BodyCommand::PlayStatic(StaticMotion::RaiseArms));
    assert!(wait_for_event(&mut body, BodyEvent::MotionFinished(StaticMotion::RaiseArms), &mut seen), "{seen:?}");
    // The motion lasts `raise` seconds of engine time: at 200 Hz that many cycles at least ran.
    assert!(body.cycles() as f64 >= raise * 200.0, "{} cycles", body.cycles());
    assert!(
        seen.iter().any(|e| matches!(e, BodyEvent::ArmsTested(t) if t.left_reached && t.right_reached)),
        "{seen:?}"
    );
    body.command(BodyCommand::Walk(WalkRequest { forward: 0.1, ..WalkRequest::default() }));
    let start = Instant::now();
    while body.state().mode != EngineMode::Walking && start.elapsed() < Duration::from_secs(10) {
        std::thread::sleep(Duration::from_millis(5));
    }
    assert_eq!(body.state().mode, EngineMode::Walking);
    let cycles = body.cycles();
    let stats = body.shutdown();
    // Shutdown stopped the walk: the loop ran on until it settled.
    assert!(stats.cycles > cycles, "{} ≤ {cycles}", stats.cycles);
    assert_eq!(stats.lateness.count, stats.cycles + 1, "one lateness sample per deadline");
    assert_eq!(stats.lateness.samples().len() as u64, stats.lateness.count.min(10_000));
    assert_eq!(stats.dropped_events, 0);
    let (p50, p99, max) = stats.lateness.percentiles();
    assert!(p50 <= p99 && p99 <= max);
    eprintln!("200 Hz: {} cycles, lateness p50 {p50} µs p99 {p99} µs max {max} µs, {:?}", stats.cycles, stats.setup);
}

/// The engine's cycle allocates nothing after construction: walking, a static motion, a servo
/// fault and a fall, cycle after cycle on the emulated chain.
#[test]
fn an_engine_cycle_allocates_nothing() {
    let hardware: HardwareConfig = default_layers()
        .map_err(|e| e.to_string())
        .and_then(|l| l.section("hardware").map_err(|e| e.to_string()))
        .unwrap_or_else(|e| panic!("{e}"));
    let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
    let layout = BodyLayout::from_profile(&profile);
    let library = MotionLibrary::shipped(&layout).unwrap_or_else(|e| panic!("{e}"));
    let mut engine = MotionEngine::new(&profile, &hardware, library, None).unwrap_or_else(|e| panic!("{e}"));
    let mut chain = EmulatedChain::for_body(&profile);
    let foot = FootPressure { front: 7.0, back: 7.0 };
    let standing = BodyInputs { feet: Some(FeetPressure { left: foot, right: foot }), tilt: None };
    let air = BodyInputs { feet: Some(FeetPressure::default()), tilt: None };
    let elbow = layout.index_of("left_elbow").and_then(|i| layout.ids.get(i).copied()).unwrap_or(0);
    let dt = Duration::from_millis(10);
    let mut events = 0usize;
    // `n` cycles; returns the allocations made inside `MotionEngine::cycle` (this thread's count
    // around each call; the emulated chain's step is not counted).
    let mut cycle = |engine: &mut MotionEngine, chain: &mut EmulatedChain, inputs: &BodyInputs, n: usize| {
        let mut inside = 0;
        for _ in 0..n {
            crate::feel::feel(engine, chain, inputs);
            let before = allocations();
            let report = engine.cycle(0.01, chain);
            events += report.events.len();
            inside += allocations() - before;
            chain.step(dt);
        }
        inside
    };
    cycle(&mut engine, &mut chain, &standing, 2);
    let mut inside = 0;
    engine.command(BodyCommand::PlayStatic(StaticMotion::Idle));
    inside += cycle(&mut engine, &mut chain, &standing, 200);
    engine.command(BodyCommand::Walk(WalkRequest { forward: 0.1, sideways: 0.02, rotation: 0.2, inertia: 0.3 }));
    inside += cycle(&mut engine, &mut chain, &standing, 200);
    let _ = chain.set_failed(elbow, Some(csbp::hw::bus::emulated_servo::FaultMode::Overload));
    inside += cycle(&mut engine, &mut chain, &standing, 50);
    inside += cycle(&mut engine, &mut chain, &air, 100);
    assert!(events >= 3, "idle finished, servo fault, fallen: {events} events");
    assert_eq!(inside, 0, "allocations inside MotionEngine::cycle");
    // The counter does count: one allocation on this thread is seen.
    let before = allocations();
    let probe: Vec<u8> = Vec::with_capacity(64);
    let after = allocations();
    drop(std::hint::black_box(probe));
    assert_eq!(after, before + 1);
}
