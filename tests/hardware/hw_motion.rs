//! Static motions (R-MOT-1/2/6/8): the shipped files load and are checked, errors name file,
//! step and servo, the player's speeds end each step on time, a static motion cannot be
//! interrupted, and the raise-arms test tells free arms from blocked ones.

use crate::emulator_process;

use std::io::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use csbp::config::default_layers;
use csbp::hw::bus::emulated::EmulatedChain;
use csbp::hw::bus::ServoBus;
use csbp::hw::config::HardwareConfig;
use csbp::hw::engine::{EngineMode, MotionEngine};
use csbp::hw::motion::{
    edit, BodyLayout, Motion, MotionError, MotionFile, MotionLibrary, MotionPlayer, Offsets, PlayerProgress,
};
use csbp::hw::servo::profile::BodyProfile;
use csbp::hw::walk::BodyInputs;
use csbp::vocabulary::body::{BodyCommand, BodyEvent, StaticMotion, WalkRequest};
use csbp::vocabulary::robot::Generation;

fn hardware() -> HardwareConfig {
    let layers = default_layers().map_err(|e| e.to_string());
    let config = layers.and_then(|l| l.section::<HardwareConfig>("hardware").map_err(|e| e.to_string()));
    match config {
        Ok(c) => c,
        Err(e) => panic!("defaults: {e}"),
    }
}

fn body(generation: Generation) -> (BodyProfile, BodyLayout) {
    let profile = BodyProfile::shipped(generation).map_err(|e| e.to_string());
    let profile = match profile {
        Ok(p) => p,
        Err(e) => panic!("profile: {e}"),
    };
    let layout = BodyLayout::from_profile(&profile);
    (profile, layout)
}

fn library(layout: &BodyLayout) -> MotionLibrary {
    match MotionLibrary::shipped(layout) {
        Ok(l) => l,
        Err(e) => panic!("motions: {e}"),
    }
}

fn error_of(text: &str, layout: &BodyLayout) -> String {
    let path = Path::new("configs/motions/2009/test.toml");
    match MotionFile::parse(path, text).and_then(|f| Motion::check(&f, layout)) {
        Ok(_) => String::new(),
        Err(e) => e.to_string(),
    }
}

const GOOD: &str = "description = \"t\"\nprofile = 2009\n\
[[step]]\nduration_s = 0.5\n[step.positions_deg]\nleft_shoulder_pitch = 10.0\nright_shoulder_pitch = 10.0\n\
[[step]]\nduration_s = 0.5\n[step.positions_deg]\nleft_shoulder_pitch = 20.0\nright_shoulder_pitch = 20.0\n";

#[test]
fn shipped_motions_and_offsets_load_for_both_profiles() {
    for (generation, year) in [(Generation::Gen2009, "2009"), (Generation::Gen2008, "2008")] {
        let (_, layout) = body(generation);
        let library = library(&layout);
        for motion in StaticMotion::ALL {
            let m = library.get(motion);
            assert!(m.is_some_and(|m| !m.steps.is_empty() && m.duration_s() > 0.0), "{year} {motion:?}");
        }
        // The idle position moves every servo (R-MOT-6).
        assert_eq!(library.get(StaticMotion::Idle).map(|m| m.servos.len()), Some(layout.len()));
        let offsets = Offsets::load(Path::new(&format!("configs/offsets/example_{year}.toml")), &layout);
        assert!(offsets.as_ref().is_ok_and(|o| o.radians.iter().any(|&r| r != 0.0)), "{year}: {offsets:?}");
    }
}

#[test]
fn bad_motion_files_give_errors_naming_file_step_and_servo() {
    let (_, layout) = body(Generation::Gen2009);
    assert_eq!(error_of(GOOD, &layout), "");
    let unknown = error_of(&GOOD.replacen("right_shoulder_pitch = 20.0", "right_wing = 20.0", 1), &layout);
    assert!(
        unknown.contains("test.toml") && unknown.contains("step 2") && unknown.contains("unknown servo `right_wing`"),
        "{unknown}"
    );
    let missing = error_of(&GOOD.replacen("right_shoulder_pitch = 20.0\n", "", 1), &layout);
    assert!(missing.contains("step 2") && missing.contains("`right_shoulder_pitch` is missing"), "{missing}");
    let no_duration = error_of(&GOOD.replacen("duration_s = 0.5\n", "", 1), &layout);
    assert!(no_duration.contains("step 1") && no_duration.contains("`duration_s` is missing"), "{no_duration}");
    let far = error_of(&GOOD.replacen("= 20.0", "= 400.0", 1), &layout);
    assert!(far.contains("step 2") && far.contains("left_shoulder_pitch") && far.contains("400"), "{far}");
    // The knee's mechanical range from the body profile (±62°).
    let knee = GOOD.replace("left_shoulder_pitch", "left_upper_knee").replacen("= 20.0", "= 80.0", 1);
    assert!(error_of(&knee, &layout).contains("left_upper_knee"), "{}", error_of(&knee, &layout));
    let wrong_profile = error_of(&GOOD.replacen("profile = 2009", "profile = 2008", 1), &layout);
    assert!(wrong_profile.contains("profile 2008, expected 2009"), "{wrong_profile}");
    let offsets = Offsets::parse(Path::new("o.toml"), "[offsets_deg]\nleft_tail = 1.0\n", &layout).map(|_| ());
    assert!(matches!(offsets, Err(MotionError::UnknownOffsetServo { .. })));
}

#[test]
fn text_round_trip_and_edit_keep_the_file_readable() {
    let (_, layout) = body(Generation::Gen2009);
    let path = Path::new("configs/motions/2009/kick_left.toml");
    let file = MotionFile::load(path);
    let Ok(file) = file else { panic!("{file:?}") };
    let again = MotionFile::parse(path, &file.to_text());
    assert_eq!(again.as_ref().ok(), Some(&file));
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let edited = edit::edit_text(path, &text, &layout, 4, "left_hip_pitch", 47.5);
    let Ok(edited) = edited else { panic!("{edited:?}") };
    // Only that value changed; the comments are still there.
    assert!(edited.contains("# step 4: kick: the leg whips forwards"));
    let motion = Motion::check(&MotionFile::parse(path, &edited).unwrap_or_else(|e| panic!("{e}")), &layout);
    let Ok(motion) = motion else { panic!("{motion:?}") };
    let hip = layout.index_of("left_hip_pitch").and_then(|i| motion.column_of(i)).unwrap_or(usize::MAX);
    let value = motion.steps.get(3).and_then(|s| s.positions.get(hip)).copied().unwrap_or(f64::NAN);
    assert!((value.to_degrees() - 47.5).abs() < 1e-9);
    assert_eq!(edited.lines().count(), text.lines().count());
    let bad = edit::edit_text(path, &text, &layout, 9, "left_hip_pitch", 1.0);
    assert!(matches!(bad, Err(MotionError::NoSuchStep { step: 9, steps: 7, .. })), "{bad:?}");
}

/// The player on an emulated chain stepped in time: at every step's end the servos are at its
/// targets, at half time they are not yet (the speed was chosen, not the maximum).
#[test]
fn player_speeds_make_each_step_end_on_time() {
    let (profile, layout) = body(Generation::Gen2009);
    let library = library(&layout);
    let mut chain = EmulatedChain::for_body(&profile);
    let _ = chain.write(0xFE, 24, &[1]);
    let offsets = Offsets::zero(&layout);
    let Some(motion) = library.get(StaticMotion::StandUpFromProne) else { panic!("motion") };
    let mut goals: Vec<_> =
        layout.ids.iter().map(|&id| csbp::hw::bus::GoalCommand { id, position: 512, speed: 1 }).collect();
    let mut present = vec![512u16; layout.len()];
    let mut player = MotionPlayer::new();
    player.start(0);
    let dt = 0.01;
    let mut step_started_at = Vec::new();
    let mut checked_steps = 0;
    let mut previous_step: Option<usize> = None;
    for cycle in 0..2000 {
        let progress = player.cycle(dt, motion, &layout, &offsets, &present, &mut goals);
        let now = f64::from(cycle) * dt;
        if let PlayerProgress::StepStarted { step } | PlayerProgress::Playing { step } = progress {
            if matches!(progress, PlayerProgress::StepStarted { .. }) {
                step_started_at.push((step, now));
            }
            // Half way through a long step, a servo with a long way to go is not there yet.
            if let Some(&(s, start)) = step_started_at.last() {
                let duration = motion.steps.get(s).map(|x| x.duration_s).unwrap_or(0.0);
                if (now - start - duration / 2.0).abs() < dt / 2.0 && s == 2 {
                    let hip = layout.index_of("left_hip_pitch").unwrap_or(0);
                    let target = goals.get(hip).map(|g| g.position).unwrap_or(0);
                    let at = present.get(hip).copied().unwrap_or(0);
                    assert!(at.abs_diff(target) > 30, "half-way: {at} vs {target}");
                }
            }
        }
        // Whenever a new step starts (or the motion ends), the previous one's targets are reached.
        let ended = match progress {
            PlayerProgress::StepStarted { step } if step > 0 => Some(step - 1),
            PlayerProgress::Finished => previous_step,
            _ => None,
        };
        if let Some(done) = ended {
            let step = motion.steps.get(done).unwrap_or_else(|| panic!("step {done}"));
            for (&servo, &angle) in motion.servos.iter().zip(&step.positions) {
                let target = layout.position_of(servo, angle, 0.0);
                let at = present.get(servo).copied().unwrap_or(0);
                assert!(at.abs_diff(target) <= 3, "step {done} servo {}: {at} vs {target}", layout.name(servo));
            }
            checked_steps += 1;
        }
        if let PlayerProgress::StepStarted { step } | PlayerProgress::Playing { step } = progress {
            previous_step = Some(step);
        }
        if progress == PlayerProgress::Finished {
            let total = motion.duration_s();
            assert!((now - total).abs() <= dt + 1e-9, "finished at {now}, motion lasts {total}");
            break;
        }
        if chain.sync_write_goals(&goals).is_err() {
            panic!("sync write");
        }
        chain.step(Duration::from_secs_f64(dt));
        for (slot, &id) in present.iter_mut().zip(&layout.ids) {
            *slot = chain.read_state(id).map(|s| s.position).unwrap_or(0);
        }
    }
    assert_eq!(checked_steps, motion.steps.len());
}

fn run(engine: &mut MotionEngine, chain: &mut EmulatedChain, cycles: usize, events: &mut Vec<BodyEvent>) {
    let dt = 0.01;
    for _ in 0..cycles {
        // Standing on both feet: no fall while the motions play.
        let foot = csbp::hw::walk::FootPressure { front: 7.0, back: 7.0 };
        let standing = BodyInputs { feet: Some(csbp::hw::walk::FeetPressure { left: foot, right: foot }), tilt: None };
        crate::feel::feel(engine, chain, &standing);
        let report = engine.cycle(dt, chain);
        events.extend(report.events.iter());
        chain.step(Duration::from_secs_f64(dt));
    }
}

#[test]
fn a_static_motion_cannot_be_interrupted() {
    let (profile, layout) = body(Generation::Gen2009);
    let library = library(&layout);
    let kick = library.get(StaticMotion::KickLeft).map(|m| m.duration_s()).unwrap_or(0.0);
    let mut engine = MotionEngine::new(&profile, &hardware(), library, None).unwrap_or_else(|e| panic!("{e}"));
    let mut chain = EmulatedChain::for_body(&profile);
    let mut events = Vec::new();
    run(&mut engine, &mut chain, 2, &mut events);
    engine.command(BodyCommand::PlayStatic(StaticMotion::KickLeft));
    run(&mut engine, &mut chain, 50, &mut events);
    // Mid-kick: a walk, a stop and another motion all wait for the kick to end.
    engine.command(BodyCommand::Walk(WalkRequest { forward: 0.1, ..WalkRequest::default() }));
    engine.command(BodyCommand::StopWalk);
    engine.command(BodyCommand::PlayStatic(StaticMotion::RaiseArms));
    assert_eq!(engine.mode(), EngineMode::Static(StaticMotion::KickLeft));
    let cycles_left = ((kick / 0.01).round() as usize).saturating_sub(50);
    run(&mut engine, &mut chain, cycles_left.saturating_sub(3), &mut events);
    assert_eq!(engine.mode(), EngineMode::Static(StaticMotion::KickLeft), "the kick is still playing");
    assert!(events.is_empty(), "{events:?}");
    run(&mut engine, &mut chain, 6, &mut events);
    assert_eq!(events.first(), Some(&BodyEvent::MotionFinished(StaticMotion::KickLeft)));
    // The last command given during the kick runs after it.
    assert_eq!(engine.mode(), EngineMode::Static(StaticMotion::RaiseArms));
}

/// R-BEH-3: minimal shoulder stiffness, raise arms; free arms reach the target, arms blocked
/// by the floor (lying on the front) do not.
#[test]
fn raise_arms_tells_free_arms_from_blocked_ones() {
    for blocked in [false, true] {
        let (profile, layout) = body(Generation::Gen2009);
        let library = library(&layout);
        let mut engine = MotionEngine::new(&profile, &hardware(), library, None).unwrap_or_else(|e| panic!("{e}"));
        let mut chain = EmulatedChain::for_body(&profile);
        let mut events = Vec::new();
        run(&mut engine, &mut chain, 2, &mut events);
        if blocked {
            // The floor stops the arms 20° forwards.
            for name in ["left_shoulder_pitch", "right_shoulder_pitch"] {
                let index = layout.index_of(name).unwrap_or(0);
                let limit = layout.position_of(index, 20f64.to_radians(), 0.0);
                let id = layout.ids.get(index).copied().unwrap_or(0);
                assert!(chain.set_blocked(id, Some(limit)).is_ok());
            }
        }
        engine.command(BodyCommand::ShoulderStiffness(0.0));
        engine.command(BodyCommand::PlayStatic(StaticMotion::RaiseArms));
        run(&mut engine, &mut chain, 150, &mut events);
        let tested = events.iter().find_map(|e| match e {
            BodyEvent::ArmsTested(t) => Some(*t),
            _ => None,
        });
        let tested = tested.unwrap_or_else(|| panic!("no ArmsTested in {events:?}"));
        assert_eq!((tested.left_reached, tested.right_reached), (!blocked, !blocked), "blocked = {blocked}");
        assert!(events.contains(&BodyEvent::MotionFinished(StaticMotion::RaiseArms)));
    }
}

#[test]
fn the_2008_body_plays_its_motions_too() {
    let (profile, layout) = body(Generation::Gen2008);
    let library = library(&layout);
    let idle = library.get(StaticMotion::Idle).map(|m| m.duration_s()).unwrap_or(0.0);
    let mut engine = MotionEngine::new(&profile, &hardware(), library, None).unwrap_or_else(|e| panic!("{e}"));
    let mut chain = EmulatedChain::for_body(&profile);
    let mut events = Vec::new();
    run(&mut engine, &mut chain, 2, &mut events);
    engine.command(BodyCommand::PlayStatic(StaticMotion::Idle));
    run(&mut engine, &mut chain, (idle / 0.01) as usize + 5, &mut events);
    assert_eq!(events, vec![BodyEvent::MotionFinished(StaticMotion::Idle)]);
    // Every servo is in the straight posture of the idle motion.
    let report = engine.last_report();
    for servo in report.servos() {
        assert!(servo.present.position.abs_diff(servo.goal) <= 3, "{servo:?}");
    }
}

/// The motion program over a real serial line: `csbp motion record` reads the servos of
/// `csbp servo-emulator` through its pty step by step, the file it writes shows, edits and plays.
#[test]
fn record_show_edit_and_play_over_the_servo_emulator() {
    let emulator = emulator_process::EmulatorProcess::start("2008");
    let out = std::env::temp_dir().join(format!("csbp-recorded-{}.toml", std::process::id()));
    let csbp = env!("CARGO_BIN_EXE_csbp");
    let mut record = Command::new(csbp)
        .args(["motion", "record"])
        .arg(&out)
        .args(["--device", &emulator.path, "--profile", "2008"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{e}"));
    if let Some(stdin) = record.stdin.as_mut() {
        let _ = stdin.write_all(b"\n0.5\nabc\nq\n");
    }
    let output = record.wait_with_output().unwrap_or_else(|e| panic!("{e}"));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "record: {stderr}");
    assert!(stderr.contains("`abc`: expected a duration"), "{stderr}");
    let (_, layout) = body(Generation::Gen2008);
    let motion = Motion::load(&out, &layout).unwrap_or_else(|e| panic!("{e}"));
    // Two steps, every servo, the emulated servos in the middle of their range (within one
    // position step of 0°), durations as typed.
    assert_eq!(motion.steps.len(), 2);
    assert_eq!(motion.servos.len(), 18);
    assert_eq!(motion.steps.iter().map(|s| s.duration_s).collect::<Vec<_>>(), vec![1.0, 0.5]);
    let text = std::fs::read_to_string(&out).unwrap_or_default();
    assert!(motion.steps.iter().all(|s| s.positions.iter().all(|p| p.to_degrees().abs() < 0.3)), "{text}");
    let edit = Command::new(csbp)
        .args(["motion", "edit"])
        .arg(&out)
        .args(["--step", "2", "--servo", "left_shoulder_pitch", "--position", "-30"])
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(edit.status.success(), "{}", String::from_utf8_lossy(&edit.stderr));
    let play = Command::new(csbp)
        .args(["motion", "play"])
        .arg(&out)
        .args(["--device", &emulator.path])
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let played = String::from_utf8_lossy(&play.stdout);
    assert!(play.status.success(), "{}", String::from_utf8_lossy(&play.stderr));
    // The edited step was played to its target on the emulated servo.
    let last = played.lines().find(|l| l.starts_with("step  2")).unwrap_or_default().to_string();
    let miss: f64 = last
        .split("largest miss ")
        .nth(1)
        .and_then(|r| r.split('°').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN);
    assert!(miss < 1.0, "{played}");
    let show = Command::new(csbp).args(["motion", "show"]).arg(&out).output().unwrap_or_else(|e| panic!("{e}"));
    assert!(String::from_utf8_lossy(&show.stdout).contains("-30.0"));
    let _ = std::fs::remove_file(&out);
    let _status = emulator.stop();
}
