//! `[localisation]` (configs/defaults/localisation.toml): every tunable of the filter, validated
//! with its key path.

use serde::{Deserialize, Serialize};

use crate::config::{Layers, Validation};

/// A pose in the team's field frame as the configuration writes it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfiguredPose {
    pub x: f64,
    pub y: f64,
    pub heading: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapParams {
    pub half_length: f64,
    pub half_width: f64,
    pub border: f64,
    pub pole_distance: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionParams {
    pub translation_noise: f64,
    pub rotation_noise: f64,
    pub translation_jitter: f64,
    pub rotation_jitter: f64,
    pub max_translation: f64,
    pub max_rotation: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasurementParams {
    pub noise_base: f64,
    pub noise_per_metre: f64,
    pub outlier_weight: f64,
    pub min_distance: f64,
    pub max_distance: f64,
    pub goal_colours: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResetParams {
    pub slow_rate: f64,
    pub fast_rate: f64,
    pub max_share: f64,
    pub position_noise: f64,
    pub heading_noise: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EstimateParams {
    pub cluster_radius: f64,
    pub cluster_heading: f64,
    pub min_cluster_share: f64,
    pub localised_sigma: f64,
    pub published_sigma: f64,
    pub ambiguity_share: f64,
    pub unseen_lost_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GameParams {
    pub initial_poses: Vec<ConfiguredPose>,
    pub keeper_initial_pose: ConfiguredPose,
    pub placement_share: f64,
    pub placement_position_sigma: f64,
    pub placement_heading_sigma: f64,
    pub kick_off_share: f64,
    pub penalty_return_x: f64,
    pub fall_position_sigma: f64,
    pub fall_heading_sigma: f64,
    pub lifted_pressure_n: f64,
    pub lifted_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TeamBallParams {
    pub max_age_s: f64,
    pub agreement_m: f64,
    pub age_scale_s: f64,
}

/// The whole `[localisation]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LocalisationParams {
    pub particles: usize,
    pub seed: u64,
    pub map: MapParams,
    pub motion: MotionParams,
    pub measurement: MeasurementParams,
    pub reset: ResetParams,
    pub estimate: EstimateParams,
    pub game: GameParams,
    pub team_ball: TeamBallParams,
}

impl LocalisationParams {
    /// The shipped defaults (`configs/defaults/localisation.toml`).
    pub fn defaults() -> Result<Self, crate::config::ConfigError> {
        Self::from_layers(&crate::config::default_layers()?)
    }

    pub fn from_layers(layers: &Layers) -> Result<Self, crate::config::ConfigError> {
        let params: LocalisationParams = layers.section("localisation")?;
        let mut v = Validation::default();
        params.validate(&mut v);
        layers.check("localisation", v)?;
        Ok(params)
    }

    pub fn validate(&self, v: &mut Validation) {
        v.range("particles", self.particles, 10, 10_000);
        let m = &self.map;
        v.range("map.half_length", m.half_length, 0.5, 50.0);
        v.range("map.half_width", m.half_width, 0.5, 50.0);
        v.range("map.border", m.border, 0.0, 5.0);
        v.range("map.pole_distance", m.pole_distance, 0.5, 60.0);
        let o = &self.motion;
        v.range("motion.translation_noise", o.translation_noise, 0.0, 2.0);
        v.range("motion.rotation_noise", o.rotation_noise, 0.0, 2.0);
        v.range("motion.translation_jitter", o.translation_jitter, 0.0, 0.5);
        v.range("motion.rotation_jitter", o.rotation_jitter, 0.0, 0.5);
        v.range("motion.max_translation", o.max_translation, 0.01, 5.0);
        v.range("motion.max_rotation", o.max_rotation, 0.01, 6.3);
        let s = &self.measurement;
        v.range("measurement.noise_base", s.noise_base, 0.001, 2.0);
        v.range("measurement.noise_per_metre", s.noise_per_metre, 0.0, 2.0);
        v.range("measurement.outlier_weight", s.outlier_weight, 0.0, 1.0);
        v.range("measurement.min_distance", s.min_distance, 0.0, 5.0);
        v.range("measurement.max_distance", s.max_distance, 0.5, 100.0);
        v.rule("measurement.max_distance", s.max_distance > s.min_distance, "more than min_distance");
        let r = &self.reset;
        v.range("reset.slow_rate", r.slow_rate, 0.0001, 1.0);
        v.range("reset.fast_rate", r.fast_rate, 0.0001, 1.0);
        v.rule("reset.fast_rate", r.fast_rate > r.slow_rate, "faster than slow_rate");
        v.range("reset.max_share", r.max_share, 0.0, 1.0);
        v.range("reset.position_noise", r.position_noise, 0.0, 2.0);
        v.range("reset.heading_noise", r.heading_noise, 0.0, 3.2);
        let e = &self.estimate;
        v.range("estimate.cluster_radius", e.cluster_radius, 0.05, 5.0);
        v.range("estimate.cluster_heading", e.cluster_heading, 0.05, 3.2);
        v.range("estimate.min_cluster_share", e.min_cluster_share, 0.0, 1.0);
        v.range("estimate.localised_sigma", e.localised_sigma, 0.01, 10.0);
        v.range("estimate.published_sigma", e.published_sigma, 0.01, 10.0);
        v.rule("estimate.published_sigma", e.published_sigma >= e.localised_sigma, "at least localised_sigma");
        v.range("estimate.ambiguity_share", e.ambiguity_share, 0.0, 1.0);
        v.range("estimate.unseen_lost_s", e.unseen_lost_s, 0.1, 600.0);
        let g = &self.game;
        v.rule("game.initial_poses", !g.initial_poses.is_empty(), "at least one pose");
        let inside = |p: &ConfiguredPose| {
            p.x.abs() <= m.half_length + m.border && p.y.abs() <= m.half_width + m.border && p.heading.is_finite()
        };
        v.rule("game.initial_poses", g.initial_poses.iter().all(inside), "poses on the carpet");
        v.rule("game.keeper_initial_pose", inside(&g.keeper_initial_pose), "a pose on the carpet");
        v.range("game.placement_share", g.placement_share, 0.0, 1.0);
        v.range("game.placement_position_sigma", g.placement_position_sigma, 0.0, 2.0);
        v.range("game.placement_heading_sigma", g.placement_heading_sigma, 0.0, 3.2);
        v.range("game.kick_off_share", g.kick_off_share, 0.0, 1.0);
        v.range("game.penalty_return_x", g.penalty_return_x, -m.half_length, m.half_length);
        v.range("game.fall_position_sigma", g.fall_position_sigma, 0.0, 5.0);
        v.range("game.fall_heading_sigma", g.fall_heading_sigma, 0.0, 3.2);
        v.range("game.lifted_pressure_n", g.lifted_pressure_n, 0.0, 100.0);
        v.range("game.lifted_s", g.lifted_s, 0.0, 60.0);
        let t = &self.team_ball;
        v.range("team_ball.max_age_s", t.max_age_s, 0.0, 60.0);
        v.range("team_ball.agreement_m", t.agreement_m, 0.0, 20.0);
        v.range("team_ball.age_scale_s", t.age_scale_s, 0.01, 60.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn the_shipped_section_is_valid() {
        LocalisationParams::defaults().unwrap();
    }

    #[test]
    fn a_bad_value_is_refused_with_its_key_path() {
        let mut layers = crate::config::default_layers().unwrap();
        layers.add_text(Path::new("bad.toml"), "[localisation.reset]\nmax_share = 1.5\n").unwrap();
        let error = LocalisationParams::from_layers(&layers).unwrap_err().to_string();
        assert!(error.contains("localisation.reset.max_share"), "{error}");
        assert!(error.contains("bad.toml"), "{error}");
    }
}
