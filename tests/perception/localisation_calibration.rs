//! The filter in the loop of a whole (short) simulated match, and the simulator's pose model
//! fitted to it: the errors stay under stated bounds, and the shipped model parameters agree
//! with a fresh fit within stated tolerances.

use std::path::Path;

use csbp::sim::config::PoseSource;
use csbp::simulated_match::localisation_calibration::fit;
use csbp::simulated_match::localisation_errors::{measure, summarise};
use csbp::simulated_match::setup::{build, MatchOptions};

/// A 120-second match (two 60 s halves) of the default teams with the filter in the loop.
fn short_match() -> Vec<csbp::simulated_match::localisation_errors::PoseSample> {
    let options = MatchOptions { seed: 3, duration_s: Some(120.0), ..MatchOptions::default() };
    let mut setup =
        build(Path::new("configs/two_wings/team.toml"), Path::new("configs/wing_supporter/team.toml"), &options)
            .unwrap();
    setup.sim.localisation.pose = PoseSource::Filter;
    measure(&setup).unwrap().samples
}

#[test]
fn in_a_match_the_filter_keeps_the_pose_and_the_shipped_pose_model_agrees_with_a_fresh_fit() {
    let samples = short_match();
    let summary = summarise(&samples);
    println!("{summary:?}");
    assert!(summary.samples > 1000, "{summary:?}");
    assert!(summary.position_p50_m < 0.25 && summary.position_p95_m < 0.8, "{summary:?}");
    assert!(summary.heading_p50_rad < 0.1 && summary.heading_p95_rad < 0.4, "{summary:?}");
    assert!(summary.unpublished_share < 0.1, "{summary:?}");

    let shipped = csbp::sim::config::SimConfig::defaults().unwrap().localisation;
    let fresh = fit(&samples, &shipped).model;
    println!("fresh fit: {fresh:?}");
    let within = |name: &str, shipped: f64, fresh: f64, relative: f64, absolute: f64| {
        assert!(
            (shipped - fresh).abs() <= relative * shipped.abs().max(fresh.abs()) + absolute,
            "{name}: shipped {shipped}, fresh fit {fresh} (tolerance {relative} relative + {absolute})"
        );
    };
    // Noise: 35 %; jumps (a handful in two minutes): their rate within a factor ~3, their size
    // and length within a factor 2.5.
    within("position_noise", shipped.position_noise, fresh.position_noise, 0.35, 0.0);
    within("heading_noise", shipped.heading_noise, fresh.heading_noise, 0.35, 0.0);
    within("jump_probability", shipped.jump_probability, fresh.jump_probability, 0.7, 0.001);
    within("jump_distance", shipped.jump_distance, fresh.jump_distance, 0.6, 0.1);
    within("jump_heading", shipped.jump_heading, fresh.jump_heading, 0.6, 0.1);
    within("jump_frames", f64::from(shipped.jump_frames), f64::from(fresh.jump_frames), 0.6, 2.0);
}

#[test]
fn the_2008_profile_has_no_localiser_and_the_2009_profile_has_one() {
    use csbp::assembly::localisation_side::localiser_for;
    use csbp::assembly::robot_config::load_team;
    let old = load_team(Path::new("configs/two_wings_2008/team.toml")).unwrap();
    assert!(old.robots.iter().all(|r| localiser_for(r, 1).is_none()));
    let new = load_team(Path::new("configs/two_wings/team.toml")).unwrap();
    assert!(new.robots.iter().all(|r| localiser_for(r, 1).is_some()));
}
