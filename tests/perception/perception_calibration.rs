//! The simulator's analytic camera model (`[perception.gen2009]`) agrees with the robot's own
//! vision: a fresh fit on a small set of rendered scenes (other seeds than the shipped fit's)
//! lands within stated tolerances of the shipped parameters — the ball's and the goals',
//! poles' and robots' — and the fit itself recovers a known detection rate, range, falloff,
//! field-of-view edge and noise from synthetic samples.

use csbp::sim::config::{ObjectModel, SimConfig};
use csbp::sim::perception::ObjectKind;
use csbp::sim::render::Renderer;
use csbp::simulated_match::object_calibration::{fit_object, FARTHEST_OBJECT};
use csbp::simulated_match::perception_calibration::{fit, fit_ball, sample, shipped_vision, BallSample};
use csbp::simulated_match::perception_scenes::{ObjectSample, Samples};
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
    // 1200 scenes: the ball's falloff (where it starts, where it ends) needs a few hundred balls
    // beyond 2 m to be told apart from a step.
    let samples = sample(&sim, &vision, 1200, 77).unwrap();
    let shipped = &sim.perception.gen2009;
    let fresh = fit(&samples, shipped);
    println!("fresh fit of {} scenes: {:?}", fresh.scenes, fresh.model);
    within("edge_noise", shipped.edge_noise, fresh.model.edge_noise, 1e-9);
    for object in &fresh.objects {
        let name = object.kind.name();
        let (old, new): (ObjectModel, ObjectModel) = (shipped.object(object.kind), object.model);
        // A detection rate of n samples is known to about sqrt(p (1 - p) / n): four of those.
        let shown = object.by_distance.iter().filter(|b| b.to_m <= new.max_range).map(|b| b.shown).sum::<usize>();
        let p = new.detection_probability;
        let sampling = 4.0 * (p * (1.0 - p) / shown.max(1) as f64).sqrt() + 0.01;
        within(&format!("{name}_detection_probability"), old.detection_probability, p, sampling);
        within(&format!("{name}_max_range (m)"), old.max_range, new.max_range, 1.0);
        // The distance bias (goals; 0 for the others) to within a percent of the distance.
        within(&format!("{name} distance bias"), old.distance_bias, new.distance_bias, 0.01);
        // False sightings per frame: a count of n is known to about sqrt(n); four of those.
        let (rate, scenes) = (new.false_positive_rate.max(old.false_positive_rate), fresh.scenes as f64);
        let sampling = 4.0 * (rate / scenes).sqrt() + 0.002;
        within(&format!("{name}_false_positive_rate"), old.false_positive_rate, new.false_positive_rate, sampling);
        // How far out they lie, when the fresh scenes saw enough of them to tell.
        if object.false_detections >= 5 {
            within(&format!("{name}_false_range (m)"), old.false_range, new.false_range, 1.5);
        }
        for d in [1.0, 3.0, 5.0] {
            let (s, f) = (old.noise_base + old.noise_per_metre * d, new.noise_base + new.noise_per_metre * d);
            within(&format!("{name} noise sigma at {d} m (m)"), s, f, 0.3 * s.max(f) + 0.01);
        }
        assert!(shown >= 100, "{name}: only {shown} in the model's view of {} scenes", fresh.scenes);
    }
    assert_eq!(fresh.objects.len(), ObjectKind::ALL.len());
    let model = &fresh.model;
    within("ball_detection_probability", shipped.ball_detection_probability, model.ball_detection_probability, 0.1);
    // Start and end of the falloff trade against each other (a later start with a nearer end
    // draws nearly the same rates): loose on each, tight on the rate they give.
    within("ball_max_range (m)", shipped.ball_max_range, model.ball_max_range, 1.0);
    within("ball_falloff_start (m)", shipped.ball_falloff_start, model.ball_falloff_start, 0.75);
    // The rate where it matters, near and in the falloff: model p0 · share(d) against p0' · share'(d).
    for d in [1.5, 2.5, 3.25, 4.0] {
        let chance = |c: &csbp::sim::config::CameraConfig| c.ball_detection_probability * c.ball_detection_share(d);
        within(&format!("ball found at {d} m"), chance(shipped), chance(model), 0.15);
    }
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
    let model = fit_ball(&samples, &shipped).model;
    within("ball_detection_probability", 0.8, model.ball_detection_probability, 0.03);
    // A hard edge: the falloff is a step at 3 m (within a grid step).
    within("ball_max_range", 3.0, model.ball_max_range, 0.1);
    within("ball_falloff_start", 3.0, model.ball_falloff_start, 0.1);
    within("fov_edge", 0.7, model.fov_edge, 0.01);
    within("ball_noise_base", 0.02, model.ball_noise_base, 0.01);
    within("ball_noise_per_metre", 0.05, model.ball_noise_per_metre, 0.01);
    within("ball_false_positive_rate", 1.0 / 4001.0, model.ball_false_positive_rate, 1e-6);
}

#[test]
fn the_fit_recovers_a_known_falloff_of_the_ball() {
    // Found 9 times in 10 up to 2 m, then ever less often, linearly to never at 4 m (the
    // samples found in turn so that each distance gets its share).
    let mut samples = Vec::new();
    for k in 0..6000 {
        let distance = 0.25 + 4.5 * (k % 97) as f64 / 97.0;
        let share = ((4.0 - distance) / 2.0).clamp(0.0, 1.0);
        let chance = 0.9 * share;
        // A low-discrepancy draw: the fractional part of k times the golden ratio.
        let draw = (k as f64 * 0.618_033_988_75).fract();
        samples.push(synthetic(distance, 0.2, draw < chance, 0.01));
    }
    let shipped = SimConfig::defaults().unwrap().perception.gen2009;
    let model = fit_ball(&samples, &shipped).model;
    within("ball_detection_probability", 0.9, model.ball_detection_probability, 0.03);
    within("ball_falloff_start", 2.0, model.ball_falloff_start, 0.2);
    within("ball_max_range", 4.0, model.ball_max_range, 0.2);
    for d in [1.0, 2.5, 3.0, 3.5] {
        let expected = 0.9 * ((4.0 - d) / 2.0_f64).clamp(0.0, 1.0);
        within(
            &format!("found at {d} m"),
            expected,
            model.ball_detection_probability * model.ball_detection_share(d),
            0.05,
        );
    }
}

#[test]
fn the_fit_recovers_a_known_object_rate_range_and_noise() {
    // Robots found 9 times in 10 up to 4 m and within the image, never beyond; per-axis error
    // 0.01 + 0.03 m per metre. Nearer than 1 m found only half the time (as a near goal whose
    // posts leave the image): the range is read from the best-seen distance outwards.
    let mut objects = Vec::new();
    for k in 0..6000 {
        let distance = 0.25 + 6.5 * (k % 97) as f64 / 97.0;
        let border = (k % 89) as f64 / 89.0;
        let found = distance < 4.0 && if distance < 1.0 { k % 2 == 0 } else { k % 10 != 0 };
        let error = 0.01 + 0.03 * distance;
        objects.push(ObjectSample {
            kind: ObjectKind::Robot,
            visible: true,
            distance,
            bearing: 0.3,
            border,
            error: found.then_some((error, -error)),
        });
    }
    // 1000 scenes, with 7 false robots at 0.5 to 1.1 m (mean 0.8 m) and one beyond the range.
    let scene = BallSample { visible: false, distance: 1.0, border: 0.0, error: None, false_ball: false };
    let false_robots = vec![0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 9.0];
    let samples = Samples { balls: vec![scene; 1000], objects, false_objects: [vec![], vec![], false_robots] };
    let shipped = SimConfig::defaults().unwrap().perception.gen2009;
    let fitted = fit_object(&samples, ObjectKind::Robot, 1.0, &shipped);
    let model = fitted.model;
    within("robot_max_range", 4.0, model.max_range, 0.01);
    within("robot_noise_base", 0.01, model.noise_base, 0.01);
    within("robot_noise_per_metre", 0.03, model.noise_per_metre, 0.005);
    // Inside 4 m: 0.9 beyond 1 m, 0.5 nearer (a ninth of the samples inside).
    let expected = (0.5 * 0.75 + 0.9 * 3.0) / 3.75;
    within("robot_detection_probability", expected, model.detection_probability, 0.03);
    assert_eq!(fitted.false_detections, 8);
    within("robot_false_positive_rate", 0.008, model.false_positive_rate, 1e-9);
    // Uniform from the nearest (0.2 m) out to the range has the mean of those within it.
    within("robot_false_range", 0.2 + 2.0 * (0.8 - 0.2), model.false_range, 1e-9);
    assert_eq!(fit_object(&samples, ObjectKind::Pole, 1.0, &shipped).model.false_positive_rate, 0.0);
    // Never dropping: the range is the farthest the scenes bin.
    let always: Vec<ObjectSample> =
        samples.objects.iter().map(|s| ObjectSample { error: Some((0.01, 0.01)), ..*s }).collect();
    let always = Samples { objects: always, ..samples.clone() };
    within(
        "robot_max_range (never dropping)",
        FARTHEST_OBJECT,
        fit_object(&always, ObjectKind::Robot, 1.0, &shipped).model.max_range,
        1e-9,
    );
}

#[test]
fn the_fit_recovers_a_known_goal_distance_bias_and_the_noise_around_it() {
    // Goals seen 3 % too far, with a per-axis noise of 0.02 m around that (alternating signs
    // across the direction), at bearings all round.
    let (bias, noise) = (0.03, 0.02);
    let objects: Vec<ObjectSample> = (0..6000)
        .map(|k| {
            let distance = 0.5 + 5.5 * (k % 97) as f64 / 97.0;
            let bearing = -1.5 + 3.0 * (k % 89) as f64 / 89.0;
            let (cos, sin) = (bearing.cos(), bearing.sin());
            let side = if k % 2 == 0 { noise } else { -noise };
            let along = bias * distance + if k % 4 < 2 { noise } else { -noise };
            ObjectSample {
                kind: ObjectKind::Goal,
                visible: true,
                distance,
                bearing,
                border: 0.2,
                error: Some((along * cos - side * sin, along * sin + side * cos)),
            }
        })
        .collect();
    let samples = Samples { balls: Vec::new(), objects, false_objects: Default::default() };
    let shipped = SimConfig::defaults().unwrap().perception.gen2009;
    let model = fit_object(&samples, ObjectKind::Goal, 1.0, &shipped).model;
    within("goal distance bias", bias, model.distance_bias, 0.002);
    for d in [1.0, 3.0, 5.0] {
        within(&format!("goal noise at {d} m"), noise, model.noise_base + model.noise_per_metre * d, 0.005);
    }
    // The other kinds carry none.
    assert_eq!(fit_object(&samples, ObjectKind::Robot, 1.0, &shipped).model.distance_bias, 0.0);
}
