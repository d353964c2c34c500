//! The simulator's analytic camera model (`[perception.gen2009]`) agrees with the robot's own
//! vision: a fresh fit on a small set of rendered scenes (other seeds than the shipped fit's)
//! lands within stated tolerances of the shipped parameters, and the fit itself recovers a
//! known detection rate, range and field-of-view edge from synthetic samples.

use csbp::sim::config::SimConfig;
use csbp::sim::render::Renderer;
use csbp::simulated_match::perception_calibration::{fit, sample, shipped_vision, BallSample};
use csbp::vocabulary::robot::Generation;

fn within(name: &str, shipped: f64, fresh: f64, absolute: f64) {
    assert!(
        (shipped - fresh).abs() <= absolute,
        "{name}: shipped {shipped}, fresh fit {fresh} (tolerance ±{absolute}): rerun `csbp calibrate perception`"
    );
}

#[test]
fn the_shipped_camera_model_agrees_with_a_fresh_fit_to_the_vision() {
    let sim = SimConfig::defaults().unwrap();
    let renderer = Renderer::for_profile(Generation::Gen2009, &sim).unwrap();
    let vision = shipped_vision(&renderer).unwrap();
    let samples = sample(&sim, &vision, 300, 77).unwrap();
    let shipped = &sim.perception.gen2009;
    let fresh = fit(&samples, shipped);
    println!("fresh fit of {} scenes: {:?}", fresh.scenes, fresh.model);
    let model = &fresh.model;
    within("ball_detection_probability", shipped.ball_detection_probability, model.ball_detection_probability, 0.1);
    within("ball_max_range (m)", shipped.ball_max_range, model.ball_max_range, 0.75);
    within("fov_edge", shipped.fov_edge, model.fov_edge, 0.15);
    within("ball_false_positive_rate", shipped.ball_false_positive_rate, model.ball_false_positive_rate, 0.04);
    // The noise where it matters, at 1 m and 3 m near the image centre, and at the border.
    let sigma = |c: &csbp::sim::config::CameraConfig, d: f64, border: f64| {
        (c.ball_noise_base + c.ball_noise_per_metre * d) * (1.0 + c.image_edge_noise * border * border)
    };
    for (d, border) in [(1.0, 0.0), (3.0, 0.0), (2.0, 0.8)] {
        let (s, f) = (sigma(shipped, d, border), sigma(model, d, border));
        within(&format!("noise sigma at {d} m, border {border} (m)"), s, f, 0.5 * s.max(f) + 0.01);
    }
}

/// A synthetic sample: seen with `found`, at `distance` and border share `border`.
fn synthetic(distance: f64, border: f64, found: bool, error: f64) -> BallSample {
    BallSample { visible: true, distance, border, error: found.then_some((error, -error)), false_ball: false }
}

#[test]
fn the_fit_recovers_a_known_rate_range_edge_and_noise() {
    let mut samples = Vec::new();
    // Found 4 times in 5 up to 3 m and within 0.7 of the border, never beyond; per-axis error
    // 0.02 + 0.05 m per metre.
    for k in 0..4000 {
        let distance = 0.25 + 4.5 * (k % 97) as f64 / 97.0;
        let border = (k % 89) as f64 / 89.0;
        let inside = distance < 3.0 && border < 0.7;
        let found = inside && k % 5 != 0;
        samples.push(synthetic(distance, border, found, 0.02 + 0.05 * distance));
    }
    samples.push(BallSample { visible: false, distance: 1.0, border: 0.0, error: None, false_ball: true });
    let shipped = SimConfig::defaults().unwrap().perception.gen2009;
    let model = fit(&samples, &shipped).model;
    within("ball_detection_probability", 0.8, model.ball_detection_probability, 0.03);
    within("ball_max_range", 3.0, model.ball_max_range, 0.01);
    within("fov_edge", 0.7, model.fov_edge, 0.01);
    within("ball_noise_base", 0.02, model.ball_noise_base, 0.01);
    within("ball_noise_per_metre", 0.05, model.ball_noise_per_metre, 0.01);
    within("ball_false_positive_rate", 1.0 / 4001.0, model.ball_false_positive_rate, 1e-6);
}
