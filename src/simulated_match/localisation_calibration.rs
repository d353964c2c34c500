//! Fitting the simulator's pose model (`[localisation]` in configs/sim/perception.toml) to the
//! filter's measured errors: matches are played with `pose = "filter"`, every robot's error is
//! sampled once per camera frame ([`super::localisation_errors`]), and the model's parameters
//! are read off the samples —
//!
//! * errors below `jump_threshold` are the noise: per-axis position sigma and heading sigma;
//! * runs of errors at or above it are jumps: their count per frame, their mean position error,
//!   twice their mean heading error (the model draws the jump's turn uniformly in ± that),
//!   their mean length in frames.
//!
//! Samples without a published pose are left out of the fit (the model always publishes) and
//! reported as a share.

use serde::Serialize;

use super::localisation_errors::{summarise, ErrorSummary, PoseSample};
use crate::sim::config::LocalisationConfig;

/// The fitted model and what it was fitted from.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fit {
    pub model: LocalisationConfig,
    pub summary: ErrorSummary,
    pub jumps: usize,
}

/// Fits the model to `samples` (one per robot and camera frame, in time order), keeping the
/// rest of `shipped` (the pose source, the threshold).
pub fn fit(samples: &[PoseSample], shipped: &LocalisationConfig) -> Fit {
    let threshold = shipped.jump_threshold;
    let (mut noise_position, mut noise_heading, mut good) = (0.0, 0.0, 0usize);
    let (mut jump_position, mut jump_heading, mut bad) = (0.0, 0.0, 0usize);
    let mut runs = 0usize;
    let mut in_run: std::collections::BTreeMap<usize, (bool, f64)> = std::collections::BTreeMap::new();
    let period = samples
        .windows(2)
        .filter_map(|w| (w[1].time_s > w[0].time_s).then_some(w[1].time_s - w[0].time_s))
        .fold(f64::INFINITY, f64::min);
    for sample in samples {
        let Some((position, heading)) = sample.error else {
            in_run.insert(sample.robot, (false, sample.time_s));
            continue;
        };
        let (was_bad, last) = in_run.get(&sample.robot).copied().unwrap_or((false, f64::NEG_INFINITY));
        let consecutive = sample.time_s - last <= 1.5 * period;
        if position >= threshold {
            bad += 1;
            jump_position += position;
            jump_heading += heading;
            if !(was_bad && consecutive) {
                runs += 1;
            }
            in_run.insert(sample.robot, (true, sample.time_s));
        } else {
            good += 1;
            noise_position += position * position;
            noise_heading += heading * heading;
            in_run.insert(sample.robot, (false, sample.time_s));
        }
    }
    let mean = |sum: f64, n: usize| if n == 0 { 0.0 } else { sum / n as f64 };
    let model = LocalisationConfig {
        position_noise: (mean(noise_position, good) / 2.0).sqrt(),
        heading_noise: mean(noise_heading, good).sqrt(),
        jump_probability: mean(runs as f64, good + bad),
        jump_distance: mean(jump_position, bad),
        jump_heading: (2.0 * mean(jump_heading, bad)).min(std::f64::consts::PI),
        jump_frames: mean(bad as f64, runs).round() as u32,
        ..shipped.clone()
    };
    Fit { model, summary: summarise(samples), jumps: runs }
}

/// The fitted values as the lines of `[localisation]` they replace.
pub fn as_toml(model: &LocalisationConfig) -> String {
    format!(
        "position_noise = {:.3}\nheading_noise = {:.3}\njump_probability = {:.4}\njump_distance = {:.2}\njump_heading = {:.2}\njump_frames = {}\n",
        model.position_noise,
        model.heading_noise,
        model.jump_probability,
        model.jump_distance,
        model.jump_heading,
        model.jump_frames
    )
}
