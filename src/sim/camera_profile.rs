//! `[perception.genXXXX]` of `configs/sim/perception.toml`: one camera profile of the analytic
//! perception model (`model` mode) — rate, lens, ranges and, per object kind, the detection
//! probability and noise line that `csbp calibrate perception` fits to the vision.

use serde::{Deserialize, Serialize};

use super::perception::ObjectKind;
use crate::config::Validation;

/// `[perception.genXXXX]`: one camera profile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraConfig {
    pub fps: f64,
    pub fov_horizontal: f64,
    pub fov_vertical: f64,
    pub camera_height: f64,
    pub min_range: f64,
    /// The farthest a ball is found (m); from `ball_falloff_start` on it is found ever less
    /// often, linearly down to never here.
    pub ball_max_range: f64,
    pub ball_falloff_start: f64,
    pub goal_max_range: f64,
    pub pole_max_range: f64,
    pub robot_max_range: f64,
    pub feet_min_tilt: f64,
    pub feet_noise: f64,
    pub goal_detection_probability: f64,
    pub goal_noise_base: f64,
    pub goal_noise_per_metre: f64,
    /// The share by which the vision's goal distance comes out too far (the measured body
    /// position is the true one times 1 + this, before the noise). Poles' and robots' are not
    /// modelled: their mean distance errors stay within ±0.5 % (`csbp calibrate perception`).
    pub goal_distance_bias: f64,
    pub pole_detection_probability: f64,
    pub pole_noise_base: f64,
    pub pole_noise_per_metre: f64,
    pub robot_detection_probability: f64,
    pub robot_noise_base: f64,
    pub robot_noise_per_metre: f64,
    /// Per kind: the probability per frame that the vision sees one where there is none, and
    /// the farthest such a sighting is put (uniformly in distance out to it, anywhere in view).
    pub goal_false_positive_rate: f64,
    pub goal_false_range: f64,
    pub pole_false_positive_rate: f64,
    pub pole_false_range: f64,
    pub robot_false_positive_rate: f64,
    pub robot_false_range: f64,
    pub edge_noise: f64,
    pub fov_edge: f64,
    pub image_edge_noise: f64,
    pub ball_false_positive_rate: f64,
    pub ball_detection_probability: f64,
    pub ball_noise_base: f64,
    pub ball_noise_per_metre: f64,
}

/// One object kind's part of a camera profile: what the model draws a detection from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ObjectModel {
    pub detection_probability: f64,
    pub noise_base: f64,
    pub noise_per_metre: f64,
    pub max_range: f64,
    /// The share by which the measured distance comes out too far (goals only; 0 for the others).
    pub distance_bias: f64,
    /// Sightings per frame of one where there is none, and the farthest they are put (m).
    pub false_positive_rate: f64,
    pub false_range: f64,
}

impl CameraConfig {
    /// The share of `ball_detection_probability` left at `distance` (m): all of it up to
    /// `ball_falloff_start`, then falling linearly to none at `ball_max_range`.
    pub fn ball_detection_share(&self, distance: f64) -> f64 {
        let span = self.ball_max_range - self.ball_falloff_start;
        if distance <= self.ball_falloff_start || span <= 1e-9 {
            return if distance <= self.ball_max_range { 1.0 } else { 0.0 };
        }
        ((self.ball_max_range - distance) / span).clamp(0.0, 1.0)
    }

    /// The nearest a false sighting is put (m): where the vision starts finding things.
    pub fn false_near(&self) -> f64 {
        self.min_range.max(0.2)
    }

    /// The detection probability, noise line and range of `kind`.
    pub fn object(&self, kind: ObjectKind) -> ObjectModel {
        let (detection_probability, noise_base, noise_per_metre, max_range) = match kind {
            ObjectKind::Goal => {
                (self.goal_detection_probability, self.goal_noise_base, self.goal_noise_per_metre, self.goal_max_range)
            }
            ObjectKind::Pole => {
                (self.pole_detection_probability, self.pole_noise_base, self.pole_noise_per_metre, self.pole_max_range)
            }
            ObjectKind::Robot => (
                self.robot_detection_probability,
                self.robot_noise_base,
                self.robot_noise_per_metre,
                self.robot_max_range,
            ),
        };
        let distance_bias = if kind == ObjectKind::Goal { self.goal_distance_bias } else { 0.0 };
        let (false_positive_rate, false_range) = match kind {
            ObjectKind::Goal => (self.goal_false_positive_rate, self.goal_false_range),
            ObjectKind::Pole => (self.pole_false_positive_rate, self.pole_false_range),
            ObjectKind::Robot => (self.robot_false_positive_rate, self.robot_false_range),
        };
        ObjectModel {
            detection_probability,
            noise_base,
            noise_per_metre,
            max_range,
            distance_bias,
            false_positive_rate,
            false_range,
        }
    }

    /// This profile with `kind`'s detection probability, noise line, range and false sightings
    /// set to `model` (and the goals' distance bias).
    pub fn with_object(&self, kind: ObjectKind, model: ObjectModel) -> CameraConfig {
        let mut config = self.clone();
        let fields = match kind {
            ObjectKind::Goal => (
                &mut config.goal_detection_probability,
                &mut config.goal_noise_base,
                &mut config.goal_noise_per_metre,
                &mut config.goal_max_range,
            ),
            ObjectKind::Pole => (
                &mut config.pole_detection_probability,
                &mut config.pole_noise_base,
                &mut config.pole_noise_per_metre,
                &mut config.pole_max_range,
            ),
            ObjectKind::Robot => (
                &mut config.robot_detection_probability,
                &mut config.robot_noise_base,
                &mut config.robot_noise_per_metre,
                &mut config.robot_max_range,
            ),
        };
        (*fields.0, *fields.1, *fields.2, *fields.3) =
            (model.detection_probability, model.noise_base, model.noise_per_metre, model.max_range);
        let false_fields = match kind {
            ObjectKind::Goal => (&mut config.goal_false_positive_rate, &mut config.goal_false_range),
            ObjectKind::Pole => (&mut config.pole_false_positive_rate, &mut config.pole_false_range),
            ObjectKind::Robot => (&mut config.robot_false_positive_rate, &mut config.robot_false_range),
        };
        (*false_fields.0, *false_fields.1) = (model.false_positive_rate, model.false_range);
        if kind == ObjectKind::Goal {
            config.goal_distance_bias = model.distance_bias;
        }
        config
    }
}

impl CameraConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("fps", self.fps, 0.5, 120.0);
        v.range("fov_horizontal", self.fov_horizontal, 0.1, std::f64::consts::TAU);
        v.range("fov_vertical", self.fov_vertical, 0.1, std::f64::consts::PI);
        v.range("camera_height", self.camera_height, 0.1, 2.0);
        v.range("min_range", self.min_range, 0.0, 1.0);
        v.range("ball_max_range", self.ball_max_range, self.min_range, 20.0);
        v.range("ball_falloff_start", self.ball_falloff_start, self.min_range, self.ball_max_range);
        v.range("goal_max_range", self.goal_max_range, self.min_range, 30.0);
        v.range("pole_max_range", self.pole_max_range, self.min_range, 30.0);
        v.range("robot_max_range", self.robot_max_range, self.min_range, 20.0);
        v.range("feet_min_tilt", self.feet_min_tilt, -1.6, 1.6);
        v.range("feet_noise", self.feet_noise, 0.0, 1.0);
        for kind in ObjectKind::ALL {
            let model = self.object(kind);
            let name = kind.name();
            v.range(&format!("{name}_detection_probability"), model.detection_probability, 0.0, 1.0);
            v.range(&format!("{name}_noise_base"), model.noise_base, 0.0, 1.0);
            v.range(&format!("{name}_noise_per_metre"), model.noise_per_metre, 0.0, 1.0);
            v.range(&format!("{name}_false_positive_rate"), model.false_positive_rate, 0.0, 1.0);
            v.range(&format!("{name}_false_range"), model.false_range, self.min_range, model.max_range);
        }
        v.range("goal_distance_bias", self.goal_distance_bias, -0.3, 0.3);
        v.range("edge_noise", self.edge_noise, 0.0, 5.0);
        v.range("fov_edge", self.fov_edge, 0.1, 1.0);
        v.range("image_edge_noise", self.image_edge_noise, 0.0, 10.0);
        v.range("ball_false_positive_rate", self.ball_false_positive_rate, 0.0, 1.0);
        v.range("ball_detection_probability", self.ball_detection_probability, 0.0, 1.0);
        v.range("ball_noise_base", self.ball_noise_base, 0.0, 1.0);
        v.range("ball_noise_per_metre", self.ball_noise_per_metre, 0.0, 1.0);
    }
}
