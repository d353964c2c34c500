//! The two perception modes: in `rendered` a robot receives camera frames (pixels) and never
//! percepts, its vision is loaded at start (a corrupt colour table stops the match, naming the
//! file), and a striker scores from what its vision makes of the pixels, localised by its own
//! filter on those percepts; `model` delivers the analytic percepts as before.

use csbp::clock::Clock;
use csbp::sim::config::SimConfig;
use csbp::sim::headless::Headless;
use csbp::sim::perception_mode::PerceptionMode;
use csbp::simulated_match::play::{play, MatchSetup};
use csbp::vocabulary::robot::Generation;

use crate::common::matches::{quick_sim, team};

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("csbp-perception-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn sim(mode: PerceptionMode) -> SimConfig {
    let mut sim = SimConfig::defaults().unwrap();
    sim.perception.mode = mode;
    sim
}

#[test]
fn a_rendered_robot_receives_camera_frames_and_no_percepts() {
    let mut headless =
        Headless::walking(sim(PerceptionMode::Rendered), 3, Generation::Gen2009, Clock::start()).unwrap();
    headless.run_for(1.0);
    for recorder in &headless.recorders {
        let recorder = recorder.0.borrow();
        assert_eq!(recorder.frame_count, 0, "no percepts in rendered mode");
        // 12 fps for a second, less the phase of the first frame.
        assert!(recorder.image_count >= 10, "{} camera frames in a second", recorder.image_count);
    }
    let mut model = Headless::walking(sim(PerceptionMode::Model), 3, Generation::Gen2009, Clock::start()).unwrap();
    model.run_for(1.0);
    let recorder = model.recorders[0].0.borrow();
    assert_eq!(recorder.image_count, 0);
    assert!(recorder.frame_count >= 10);
}

#[test]
fn the_perception_mode_is_a_validated_key() {
    assert_eq!(SimConfig::defaults().unwrap().perception.mode, PerceptionMode::Model);
    let dir = scratch("mode");
    let file = dir.join("bad.toml");
    std::fs::write(&file, "[perception]\nmode = \"pixels\"\n").unwrap();
    let error = SimConfig::load(&[file.as_path()]).unwrap_err().to_string();
    assert!(error.contains("mode") && error.contains("pixels"), "{error}");
}

fn one_striker(mode: PerceptionMode, seconds: f64) -> MatchSetup {
    let mut sim = quick_sim(60.0);
    sim.perception.mode = mode;
    // The percepts from pixels and the pose from the robot's own filter on them: nothing from
    // the simulator's truth.
    sim.localisation.pose = csbp::sim::config::PoseSource::Filter;
    MatchSetup {
        home: team("naive", &[1]),
        away: team("wing_supporter", &[]),
        sim,
        seed: 2,
        faults: Vec::new(),
        limit: Some(std::time::Duration::from_secs_f64(seconds)),
        log_file: None,
        vision_file: None,
        keep_events: false,
    }
}

#[test]
fn a_striker_scores_from_pixels_in_a_short_rendered_match() {
    let outcome = play(&one_striker(PerceptionMode::Rendered, 45.0)).unwrap();
    assert!(outcome.result.score.0 >= 1, "score {:?} after {} s", outcome.result.score, outcome.result.sim_seconds);
}

#[test]
fn a_corrupt_colour_table_stops_a_rendered_match_at_start_naming_the_file() {
    let dir = scratch("table");
    let tables = dir.join("tables");
    std::fs::create_dir_all(tables.join("2009")).unwrap();
    let table = tables.join("2009").join("robot1.ctab");
    std::fs::write(&table, b"not a colour table").unwrap();
    let shipped = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/configs/vision/vision.toml")).unwrap();
    let vision: String = shipped
        .lines()
        .map(|line| {
            if line.starts_with("colour_tables") {
                format!("colour_tables = {:?}", tables.display().to_string())
            } else {
                line.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let vision_file = dir.join("vision.toml");
    std::fs::write(&vision_file, vision).unwrap();
    let mut setup = one_striker(PerceptionMode::Rendered, 10.0);
    setup.vision_file = Some(vision_file);
    let error = format!("{:#}", play(&setup).map(|_| ()).expect_err("the match must not start"));
    assert!(error.contains(&table.display().to_string()) && error.contains("refused"), "{error}");
    // The same setup in model mode needs no table.
    setup.sim.perception.mode = PerceptionMode::Model;
    assert!(play(&setup).is_ok());
}
