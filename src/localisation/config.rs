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
    /// The centre of a goal post is this far from the goal's centre line, across the field.
    pub post_offset: f64,
    pub penalty_area_depth: f64,
    pub penalty_area_width: f64,
    pub centre_circle_radius: f64,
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
    pub use_posts: bool,
}

/// The measurement update from points on the painted lines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineParams {
    pub enabled: bool,
    pub max_points: usize,
    pub max_distance: f64,
    pub noise_base: f64,
    pub noise_per_metre: f64,
    pub outlier_weight: f64,
    pub grid_step: f64,
}

/// The measurement update from line crossings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossingParams {
    pub enabled: bool,
    pub max_distance: f64,
    pub noise_base: f64,
    pub noise_per_metre: f64,
    pub outlier_weight: f64,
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
    pub lines: LineParams,
    pub crossings: CrossingParams,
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
        crate::check_range!(v, self.particles, 10, 10_000);
        let m = &self.map;
        v.within("map", |v| {
            crate::check_range!(v, m.half_length, 0.5, 50.0);
            crate::check_range!(v, m.half_width, 0.5, 50.0);
            crate::check_range!(v, m.border, 0.0, 5.0);
            crate::check_range!(v, m.pole_distance, 0.5, 60.0);
            crate::check_range!(v, m.post_offset, 0.05, m.half_width);
            crate::check_range!(v, m.penalty_area_depth, 0.0, m.half_length);
            crate::check_range!(v, m.penalty_area_width, 0.0, 2.0 * m.half_width);
            crate::check_range!(v, m.centre_circle_radius, 0.0, m.half_width);
        });
        let o = &self.motion;
        v.within("motion", |v| {
            crate::check_range!(v, o.translation_noise, 0.0, 2.0);
            crate::check_range!(v, o.rotation_noise, 0.0, 2.0);
            crate::check_range!(v, o.translation_jitter, 0.0, 0.5);
            crate::check_range!(v, o.rotation_jitter, 0.0, 0.5);
            crate::check_range!(v, o.max_translation, 0.01, 5.0);
            crate::check_range!(v, o.max_rotation, 0.01, 6.3);
        });
        let s = &self.measurement;
        v.within("measurement", |v| {
            crate::check_range!(v, s.noise_base, 0.001, 2.0);
            crate::check_range!(v, s.noise_per_metre, 0.0, 2.0);
            crate::check_range!(v, s.outlier_weight, 0.0, 1.0);
            crate::check_range!(v, s.min_distance, 0.0, 5.0);
            crate::check_range!(v, s.max_distance, 0.5, 100.0);
            crate::check_rule!(v, s.max_distance, s.max_distance > s.min_distance, "more than min_distance");
        });
        let l = &self.lines;
        v.within("lines", |v| {
            crate::check_range!(v, l.max_points, 1, 200);
            crate::check_range!(v, l.max_distance, 0.1, 20.0);
            crate::check_range!(v, l.noise_base, 0.001, 2.0);
            crate::check_range!(v, l.noise_per_metre, 0.0, 2.0);
            crate::check_range!(v, l.outlier_weight, 0.0, 1.0);
            crate::check_range!(v, l.grid_step, 0.005, 0.5);
        });
        let c = &self.crossings;
        v.within("crossings", |v| {
            crate::check_range!(v, c.max_distance, 0.1, 20.0);
            crate::check_range!(v, c.noise_base, 0.001, 2.0);
            crate::check_range!(v, c.noise_per_metre, 0.0, 2.0);
            crate::check_range!(v, c.outlier_weight, 0.0, 1.0);
        });
        let r = &self.reset;
        v.within("reset", |v| {
            crate::check_range!(v, r.slow_rate, 0.0001, 1.0);
            crate::check_range!(v, r.fast_rate, 0.0001, 1.0);
            crate::check_rule!(v, r.fast_rate, r.fast_rate > r.slow_rate, "faster than slow_rate");
            crate::check_range!(v, r.max_share, 0.0, 1.0);
            crate::check_range!(v, r.position_noise, 0.0, 2.0);
            crate::check_range!(v, r.heading_noise, 0.0, 3.2);
        });
        let e = &self.estimate;
        v.within("estimate", |v| {
            crate::check_range!(v, e.cluster_radius, 0.05, 5.0);
            crate::check_range!(v, e.cluster_heading, 0.05, 3.2);
            crate::check_range!(v, e.min_cluster_share, 0.0, 1.0);
            crate::check_range!(v, e.localised_sigma, 0.01, 10.0);
            crate::check_range!(v, e.published_sigma, 0.01, 10.0);
            crate::check_rule!(
                v,
                e.published_sigma,
                e.published_sigma >= e.localised_sigma,
                "at least localised_sigma"
            );
            crate::check_range!(v, e.ambiguity_share, 0.0, 1.0);
            crate::check_range!(v, e.unseen_lost_s, 0.1, 600.0);
        });
        let g = &self.game;
        v.within("game", |v| {
            crate::check_rule!(v, g.initial_poses, !g.initial_poses.is_empty(), "at least one pose");
        });
        let inside = |p: &ConfiguredPose| {
            p.x.abs() <= m.half_length + m.border && p.y.abs() <= m.half_width + m.border && p.heading.is_finite()
        };
        v.within("game", |v| {
            crate::check_rule!(v, g.initial_poses, g.initial_poses.iter().all(inside), "poses on the carpet");
            crate::check_rule!(v, g.keeper_initial_pose, inside(&g.keeper_initial_pose), "a pose on the carpet");
            crate::check_range!(v, g.placement_share, 0.0, 1.0);
            crate::check_range!(v, g.placement_position_sigma, 0.0, 2.0);
            crate::check_range!(v, g.placement_heading_sigma, 0.0, 3.2);
            crate::check_range!(v, g.kick_off_share, 0.0, 1.0);
            crate::check_range!(v, g.penalty_return_x, -m.half_length, m.half_length);
            crate::check_range!(v, g.fall_position_sigma, 0.0, 5.0);
            crate::check_range!(v, g.fall_heading_sigma, 0.0, 3.2);
            crate::check_range!(v, g.lifted_pressure_n, 0.0, 100.0);
            crate::check_range!(v, g.lifted_s, 0.0, 60.0);
        });
        let t = &self.team_ball;
        v.within("team_ball", |v| {
            crate::check_range!(v, t.max_age_s, 0.0, 60.0);
            crate::check_range!(v, t.agreement_m, 0.0, 20.0);
            crate::check_range!(v, t.age_scale_s, 0.01, 60.0);
        });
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
