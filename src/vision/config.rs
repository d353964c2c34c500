//! `configs/vision/vision.toml`: every tunable of the vision, validated on load with the key path.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::config::{ConfigError, Layers, Validation};
use crate::vocabulary::robot::Generation;

/// The shipped file.
pub const VISION_FILE: &str = "configs/vision/vision.toml";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VisionConfig {
    pub colour_tables: PathBuf,
    pub column_spacing: u32,
    pub row_spacing: u32,
    pub sample_step: u32,
    pub scan_start_elevation: f64,
    pub absorb_single_samples: bool,
    pub ball: BallParams,
    pub goals: GoalParams,
    pub poles: PoleParams,
    pub robots: RobotParams,
    pub lines: LineParams,
    pub crossings: CrossingParams,
    pub confidence: ConfidenceParams,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallParams {
    pub radius: f64,
    pub min_pixels: u32,
    pub window_margin: u32,
    pub edge_sigma_px: f64,
    pub centre_sigma_px: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalParams {
    pub goal_width: f64,
    pub post_radius: f64,
    pub min_samples: u32,
    pub width_tolerance: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoleParams {
    pub radius: f64,
    pub min_band_samples: u32,
    pub band_gap_px: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotParams {
    pub radius: f64,
    pub min_samples: u32,
    pub marker_margin_px: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineParams {
    pub max_line_run_px: u32,
    pub border_min_samples: u32,
}

/// The line crossings (`line_crossings.rs`): lines fitted to the line points, where they meet.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossingParams {
    pub enabled: bool,
    pub max_distance: f64,
    pub tolerance_base: f64,
    pub tolerance_per_metre: f64,
    pub min_points: usize,
    pub min_length: f64,
    pub min_pair_distance: f64,
    pub max_point_gap: f64,
    pub max_points: usize,
    pub max_lines: usize,
    pub iterations: usize,
    pub support_points: usize,
    pub end_margin: f64,
    pub max_gap: f64,
    pub max_angle_error: f64,
    pub merge_distance: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConfidenceParams {
    pub min_percept: f64,
}

impl VisionConfig {
    /// Loads and validates a vision file (by the asset lookup).
    pub fn load(file: &Path) -> Result<VisionConfig, ConfigError> {
        let mut layers = Layers::new();
        layers.add_file(file)?;
        let config: VisionConfig = layers.section("vision")?;
        let mut validation = Validation::default();
        config.validate(&mut validation);
        layers.check("vision", validation)?;
        Ok(config)
    }

    /// The shipped `configs/vision/vision.toml`.
    pub fn shipped() -> Result<VisionConfig, ConfigError> {
        VisionConfig::load(Path::new(VISION_FILE))
    }

    /// The colour table file of one robot.
    pub fn colour_table_file(&self, generation: Generation, number: u8) -> PathBuf {
        let generation = match generation {
            Generation::Gen2009 | Generation::Gen2010 => "2009",
            Generation::Gen2008 => "2008",
        };
        self.colour_tables.join(generation).join(format!("robot{number}.ctab"))
    }

    pub fn validate(&self, v: &mut Validation) {
        v.range("column_spacing", self.column_spacing, 1, 64);
        v.range("row_spacing", self.row_spacing, 1, 64);
        v.range("sample_step", self.sample_step, 1, 16);
        v.range("scan_start_elevation", self.scan_start_elevation, 0.0, 1.5);
        v.range("ball.radius", self.ball.radius, 0.01, 0.2);
        v.range("ball.min_pixels", self.ball.min_pixels, 1, 1000);
        v.range("ball.window_margin", self.ball.window_margin, 1, 64);
        v.range("ball.edge_sigma_px", self.ball.edge_sigma_px, 0.01, 10.0);
        v.range("ball.centre_sigma_px", self.ball.centre_sigma_px, 0.01, 10.0);
        v.range("goals.goal_width", self.goals.goal_width, 0.2, 5.0);
        v.range("goals.post_radius", self.goals.post_radius, 0.0, 0.3);
        v.range("goals.min_samples", self.goals.min_samples, 1, 1000);
        v.range("goals.width_tolerance", self.goals.width_tolerance, 0.01, 1.0);
        v.range("poles.radius", self.poles.radius, 0.0, 0.5);
        v.range("poles.min_band_samples", self.poles.min_band_samples, 1, 1000);
        v.range("poles.band_gap_px", self.poles.band_gap_px, 0, 64);
        v.range("robots.radius", self.robots.radius, 0.0, 0.5);
        v.range("robots.min_samples", self.robots.min_samples, 1, 10_000);
        v.range("robots.marker_margin_px", self.robots.marker_margin_px, 0, 64);
        v.range("lines.max_line_run_px", self.lines.max_line_run_px, 1, 256);
        v.range("lines.border_min_samples", self.lines.border_min_samples, 1, 256);
        let c = &self.crossings;
        v.range("crossings.max_distance", c.max_distance, 0.1, 20.0);
        v.range("crossings.tolerance_base", c.tolerance_base, 0.001, 1.0);
        v.range("crossings.tolerance_per_metre", c.tolerance_per_metre, 0.0, 1.0);
        v.range("crossings.min_points", c.min_points, 2, 1000);
        v.range("crossings.min_length", c.min_length, 0.01, 10.0);
        v.range("crossings.min_pair_distance", c.min_pair_distance, 0.01, 10.0);
        v.range("crossings.max_point_gap", c.max_point_gap, 0.01, 10.0);
        v.range("crossings.max_points", c.max_points, 2, 100_000);
        v.range("crossings.max_lines", c.max_lines, 0, 32);
        v.range("crossings.iterations", c.iterations, 1, 10_000);
        v.range("crossings.support_points", c.support_points, 2, 10_000);
        v.range("crossings.end_margin", c.end_margin, 0.0, 2.0);
        v.range("crossings.max_gap", c.max_gap, 0.0, 2.0);
        v.range("crossings.max_angle_error", c.max_angle_error, 0.0, 0.78);
        v.range("crossings.merge_distance", c.merge_distance, 0.0, 2.0);
        v.range("confidence.min_percept", self.confidence.min_percept, 0.0, 1.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shipped_file_loads_and_names_each_robots_table() {
        let config = VisionConfig::shipped().unwrap();
        assert_eq!(config.colour_table_file(Generation::Gen2009, 2), Path::new("configs/vision/2009/robot2.ctab"));
    }
}
