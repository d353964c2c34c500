//! Simulation parameters: `configs/sim/*.toml` (compiled in as defaults), validated on load.
//!
//! Every tunable of the simulated world is a named key there: field, ball, physics, perception
//! per generation, localisation noise, referee timing, network impairments, invariants, faults.
//!
//! One file on purpose: the list of sections, their compiled-in defaults and the checks that
//! run on load must change together; each section's own struct and rules live beside it
//! (the camera profile, with its per-object-kind model, in `camera_profile.rs`).

use std::path::Path;

use serde::{Deserialize, Serialize};

pub use super::camera_profile::{CameraConfig, ObjectModel};
use crate::config::{ConfigError, Layers, Validation};
use crate::vocabulary::robot::Generation;

/// `[field]`: the KidSize 2009 field (spec §1), metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FieldConfig {
    pub length: f64,
    pub width: f64,
    pub goal_width: f64,
    pub goal_depth: f64,
    pub goal_height: f64,
    pub pole_height: f64,
    pub post_radius: f64,
    pub penalty_area_depth: f64,
    pub penalty_area_width: f64,
    pub penalty_mark_distance: f64,
    pub centre_circle_diameter: f64,
    pub border: f64,
    pub pole_distance_outside: f64,
    pub pole_radius: f64,
    pub line_width: f64,
}

/// `[ball]`: rolling, kicks, bounces.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallConfig {
    pub radius: f64,
    pub deceleration: f64,
    pub rest_speed: f64,
    pub static_kick_speed: f64,
    pub dynamic_kick_speed: f64,
    pub kick_speed_noise: f64,
    pub kick_direction_noise: f64,
    pub kick_reach_forward: f64,
    pub kick_reach_sideways: f64,
    pub post_restitution: f64,
    pub robot_restitution: f64,
}

/// `[physics]`: the robot bodies in the world.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicsConfig {
    pub body_cycle_hz: u32,
    pub robot_radius: f64,
    pub velocity_smoothing_s: f64,
    pub slip_translation: f64,
    pub slip_rotation: f64,
    pub weight_2009: f64,
    pub weight_2008: f64,
    pub push_fall_probability: f64,
    pub collision_fall_speed: f64,
    pub collision_fall_probability: f64,
    pub unstable_rotation: f64,
    pub unstable_sideways: f64,
    pub unstable_fall_rate: f64,
    pub landing_prone: f64,
    pub landing_supine: f64,
    pub landing_side: f64,
    pub stand_up_success_probability: f64,
    pub side_roll_s: f64,
}

impl PhysicsConfig {
    pub fn weight(&self, generation: Generation) -> f64 {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => self.weight_2009,
            Generation::Gen2008 => self.weight_2008,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerceptionConfig {
    /// `perception.mode`: analytic percepts or rendered frames read by the robot's vision.
    pub mode: super::perception_mode::PerceptionMode,
    /// Body cycles from a camera frame's exposure to its delivery to the robot (the camera's
    /// readout and transfer); rendered frames are rendered meanwhile.
    pub delivery_cycles: u32,
    pub gen2009: CameraConfig,
    pub gen2008: CameraConfig,
}

impl PerceptionConfig {
    /// Checks the keys of `[perception]` itself (its profiles check their own).
    pub fn validate(&self, v: &mut Validation) {
        v.range("delivery_cycles", self.delivery_cycles, 1, 10);
    }

    pub fn camera(&self, generation: Generation) -> &CameraConfig {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => &self.gen2009,
            Generation::Gen2008 => &self.gen2008,
        }
    }
}

/// Where a 2009 robot's pose comes from in the simulator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PoseSource {
    /// The robot's own filter: the frames carry no pose (as on a real robot).
    Filter,
    /// The pose model: the true pose with the noise and jumps below, in every frame (fast).
    Model,
}

/// `[localisation]`: where the 2009 pose comes from, and the pose model's errors.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LocalisationConfig {
    pub pose: PoseSource,
    pub position_noise: f64,
    pub heading_noise: f64,
    pub jump_probability: f64,
    pub jump_distance: f64,
    pub jump_heading: f64,
    pub jump_frames: u32,
    /// Fitting the model: an error at least this large (m) is a jump, below it noise.
    pub jump_threshold: f64,
}

/// `[referee]`: game timing and the rules the referee applies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RefereeConfig {
    pub half_duration_s: f64,
    pub half_time_break_s: f64,
    pub initial_s: f64,
    pub ready_s: f64,
    pub set_s: f64,
    pub goal_pause_s: f64,
    pub packet_period_s: f64,
    pub blue_attacks_yellow_first_half: bool,
    pub players_per_team: u8,
    pub ball_out_delay_s: f64,
    pub throw_in_back: f64,
    pub corner_inset: f64,
    pub robot_out_penalty_s: f64,
    /// The kick-off rule: the defending team may enter the centre circle this long after the
    /// kick-off whistle even if the kick-off team has not touched the ball.
    pub kick_off_free_s: f64,
}

/// `[sim_network]`: WLAN impairments.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimNetworkConfig {
    pub latency_s: f64,
    pub jitter_s: f64,
    pub loss: f64,
    pub duplication: f64,
    pub reorder: f64,
    pub reorder_delay_s: f64,
    pub max_packet_bytes: usize,
}

/// `[invariants]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InvariantConfig {
    pub robot_overlap_tolerance: f64,
    pub stuck_behavior_s: f64,
    pub stuck_progress_m: f64,
    pub log_first: u32,
    pub truth_log_period_s: f64,
}

/// `[faults]`: the fault schedule, as `--fault` spec strings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultConfig {
    pub schedule: Vec<String>,
}

/// All simulation parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimConfig {
    pub field: FieldConfig,
    pub ball: BallConfig,
    pub physics: PhysicsConfig,
    pub perception: PerceptionConfig,
    pub localisation: LocalisationConfig,
    pub referee: RefereeConfig,
    pub sim_network: SimNetworkConfig,
    pub invariants: InvariantConfig,
    pub faults: FaultConfig,
    pub render: super::render::RenderConfig,
    pub sensors: super::sensors::SimSensorConfig,
}

/// The simulation defaults compiled into the binary, with the path they are known by in errors.
pub const SIM_DEFAULTS: [(&str, &str); 10] = [
    ("configs/sim/field.toml", include_str!("../../configs/sim/field.toml")),
    ("configs/sim/ball.toml", include_str!("../../configs/sim/ball.toml")),
    ("configs/sim/physics.toml", include_str!("../../configs/sim/physics.toml")),
    ("configs/sim/perception.toml", include_str!("../../configs/sim/perception.toml")),
    ("configs/sim/referee.toml", include_str!("../../configs/sim/referee.toml")),
    ("configs/sim/network.toml", include_str!("../../configs/sim/network.toml")),
    ("configs/sim/invariants.toml", include_str!("../../configs/sim/invariants.toml")),
    ("configs/sim/faults.toml", include_str!("../../configs/sim/faults.toml")),
    ("configs/sim/render.toml", include_str!("../../configs/sim/render.toml")),
    ("configs/sim/sensors.toml", include_str!("../../configs/sim/sensors.toml")),
];

impl SimConfig {
    /// The shipped defaults.
    pub fn defaults() -> Result<SimConfig, ConfigError> {
        Self::from_layers(&Self::default_layers()?)
    }

    /// The defaults with `files` merged over them, later over earlier.
    pub fn load(files: &[&Path]) -> Result<SimConfig, ConfigError> {
        let mut layers = Self::default_layers()?;
        for file in files {
            layers.add_file(file)?;
        }
        Self::from_layers(&layers)
    }

    /// The defaults with TOML text merged over them (tests, scripted situations).
    pub fn with_overrides(toml_text: &str) -> Result<SimConfig, ConfigError> {
        let mut layers = Self::default_layers()?;
        layers.add_text(Path::new("<overrides>"), toml_text)?;
        Self::from_layers(&layers)
    }

    fn default_layers() -> Result<Layers, ConfigError> {
        let mut layers = Layers::new();
        for (name, text) in SIM_DEFAULTS {
            layers.add_text(Path::new(name), text)?;
        }
        Ok(layers)
    }

    fn from_layers(layers: &Layers) -> Result<SimConfig, ConfigError> {
        let config: SimConfig = layers.section("")?;
        type Check<'a> = (&'a str, &'a dyn Fn(&mut Validation));
        let checks: [Check; 12] = [
            ("field", &|v| config.field.validate(v)),
            ("ball", &|v| config.ball.validate(v)),
            ("physics", &|v| config.physics.validate(v)),
            ("perception", &|v| config.perception.validate(v)),
            ("perception.gen2009", &|v| config.perception.gen2009.validate(v)),
            ("perception.gen2008", &|v| config.perception.gen2008.validate(v)),
            ("localisation", &|v| config.localisation.validate(v)),
            ("referee", &|v| config.referee.validate(v)),
            ("sim_network", &|v| config.sim_network.validate(v)),
            ("invariants", &|v| config.invariants.validate(v)),
            ("render", &|v| config.render.validate(v)),
            ("sensors", &|v| config.sensors.validate(v)),
        ];
        for (key, check) in checks {
            let mut v = Validation::default();
            check(&mut v);
            layers.check(key, v)?;
        }
        let mut v = Validation::default();
        for (index, spec) in config.faults.schedule.iter().enumerate() {
            if let Err(message) = super::faults::FaultSpec::parse(spec) {
                v.rule(&format!("schedule[{index}]"), false, &message);
            }
        }
        layers.check("faults", v)?;
        Ok(config)
    }
}

impl FieldConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("length", self.length, 1.0, 20.0);
        v.range("width", self.width, 1.0, 15.0);
        v.range("goal_width", self.goal_width, 0.2, self.width);
        v.range("goal_depth", self.goal_depth, 0.1, 2.0);
        v.range("goal_height", self.goal_height, 0.1, 3.0);
        v.range("pole_height", self.pole_height, 0.1, 3.0);
        v.range("post_radius", self.post_radius, 0.005, 0.3);
        v.range("penalty_area_depth", self.penalty_area_depth, 0.1, self.length / 2.0);
        v.range("penalty_area_width", self.penalty_area_width, self.goal_width, self.width);
        v.range("penalty_mark_distance", self.penalty_mark_distance, 0.1, self.length / 2.0);
        v.range("centre_circle_diameter", self.centre_circle_diameter, 0.1, self.width);
        v.range("border", self.border, 0.1, 5.0);
        v.range("pole_distance_outside", self.pole_distance_outside, 0.0, self.border + 1.0);
        v.range("pole_radius", self.pole_radius, 0.01, 0.5);
        v.range("line_width", self.line_width, 0.01, 0.2);
    }
}

impl BallConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("radius", self.radius, 0.01, 0.2);
        v.range("deceleration", self.deceleration, 0.01, 10.0);
        v.range("rest_speed", self.rest_speed, 0.0, 0.5);
        v.range("static_kick_speed", self.static_kick_speed, 0.1, 10.0);
        v.range("dynamic_kick_speed", self.dynamic_kick_speed, 0.1, 10.0);
        v.range("kick_speed_noise", self.kick_speed_noise, 0.0, 1.0);
        v.range("kick_direction_noise", self.kick_direction_noise, 0.0, 1.0);
        v.range("kick_reach_forward", self.kick_reach_forward, 0.0, 0.5);
        v.range("kick_reach_sideways", self.kick_reach_sideways, 0.0, 0.5);
        v.range("post_restitution", self.post_restitution, 0.0, 1.0);
        v.range("robot_restitution", self.robot_restitution, 0.0, 1.0);
    }
}

impl PhysicsConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("body_cycle_hz", self.body_cycle_hz, 10, 1000);
        v.range("robot_radius", self.robot_radius, 0.03, 0.5);
        v.range("velocity_smoothing_s", self.velocity_smoothing_s, 0.001, 5.0);
        v.range("slip_translation", self.slip_translation, 0.0, 1.0);
        v.range("slip_rotation", self.slip_rotation, 0.0, 1.0);
        v.range("weight_2009", self.weight_2009, 1.0, 200.0);
        v.range("weight_2008", self.weight_2008, 1.0, 200.0);
        v.range("push_fall_probability", self.push_fall_probability, 0.0, 1.0);
        v.range("collision_fall_speed", self.collision_fall_speed, 0.0, 10.0);
        v.range("collision_fall_probability", self.collision_fall_probability, 0.0, 1.0);
        v.range("unstable_rotation", self.unstable_rotation, 0.0, 20.0);
        v.range("unstable_sideways", self.unstable_sideways, 0.0, 5.0);
        v.range("unstable_fall_rate", self.unstable_fall_rate, 0.0, 100.0);
        v.range("landing_prone", self.landing_prone, 0.0, 1.0);
        v.range("landing_supine", self.landing_supine, 0.0, 1.0);
        v.range("landing_side", self.landing_side, 0.0, 1.0);
        v.rule(
            "landing_prone",
            self.landing_prone + self.landing_supine + self.landing_side > 0.0,
            "landing weights with a positive sum",
        );
        v.range("stand_up_success_probability", self.stand_up_success_probability, 0.0, 1.0);
        v.range("side_roll_s", self.side_roll_s, 0.0, 60.0);
    }
}

impl LocalisationConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("position_noise", self.position_noise, 0.0, 2.0);
        v.range("heading_noise", self.heading_noise, 0.0, 2.0);
        v.range("jump_probability", self.jump_probability, 0.0, 1.0);
        v.range("jump_distance", self.jump_distance, 0.0, 10.0);
        v.range("jump_heading", self.jump_heading, 0.0, std::f64::consts::PI);
        v.range("jump_frames", self.jump_frames, 0, 10_000);
        v.range("jump_threshold", self.jump_threshold, 0.05, 10.0);
    }
}

impl RefereeConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("half_duration_s", self.half_duration_s, 1.0, 3600.0);
        v.range("half_time_break_s", self.half_time_break_s, 0.0, 3600.0);
        v.range("initial_s", self.initial_s, 0.0, 600.0);
        v.range("ready_s", self.ready_s, 0.0, 600.0);
        v.range("set_s", self.set_s, 0.0, 600.0);
        v.range("goal_pause_s", self.goal_pause_s, 0.0, 600.0);
        v.range("packet_period_s", self.packet_period_s, 0.05, 10.0);
        v.range("players_per_team", self.players_per_team, 1, 11);
        v.range("ball_out_delay_s", self.ball_out_delay_s, 0.0, 60.0);
        v.range("throw_in_back", self.throw_in_back, 0.0, 5.0);
        v.range("corner_inset", self.corner_inset, 0.0, 5.0);
        v.range("robot_out_penalty_s", self.robot_out_penalty_s, 0.0, 600.0);
        v.range("kick_off_free_s", self.kick_off_free_s, 0.0, 60.0);
    }
}

impl SimNetworkConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("latency_s", self.latency_s, 0.0, 10.0);
        v.range("jitter_s", self.jitter_s, 0.0, self.latency_s.max(0.0) + 10.0);
        v.range("loss", self.loss, 0.0, 1.0);
        v.range("duplication", self.duplication, 0.0, 1.0);
        v.range("reorder", self.reorder, 0.0, 1.0);
        v.range("reorder_delay_s", self.reorder_delay_s, 0.0, 10.0);
        v.range("max_packet_bytes", self.max_packet_bytes, 16, 65_507);
    }
}

impl InvariantConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("robot_overlap_tolerance", self.robot_overlap_tolerance, 0.0, 0.5);
        v.range("stuck_behavior_s", self.stuck_behavior_s, 1.0, 3600.0);
        v.range("stuck_progress_m", self.stuck_progress_m, 0.0, 10.0);
        v.range("log_first", self.log_first, 0, 1000);
        v.range("truth_log_period_s", self.truth_log_period_s, 0.02, 3600.0);
    }
}
