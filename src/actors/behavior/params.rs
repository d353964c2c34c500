//! `[planning.behavior]`: the named parameters of the behaviors (R-BEH-*). Each is documented
//! in `configs/defaults/planning.toml`. Metres, radians, seconds, m/s, rad/s.

use serde::{Deserialize, Serialize};

use crate::config::Validation;
use crate::vocabulary::robot::Generation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BehaviorParams {
    pub camera: CameraParams,
    pub head: HeadParams,
    pub ball: BallParams,
    pub motor_schema: MotorSchemaParams,
    pub walk_safety: WalkSafetyParams,
    pub find_ball: FindBallParams,
    pub search_ball: SearchBallParams,
    pub stand_up: StandUpParams,
    pub go_to_position: GoToPositionParams,
    pub approach_ball: ApproachBallParams,
    pub dribble: DribbleParams,
    pub kick: KickParams,
    pub support_side: SupportSideParams,
    pub kick_off_rule: KickOffRuleParams,
    pub support_front: SupportFrontParams,
    pub defend_goal: DefendGoalParams,
    pub chase_ball: ChaseBallParams,
    pub hold_spot: HoldSpotParams,
}

/// The lens opening angles the planning assumes per generation (must match the body profile).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lens {
    pub fov_horizontal: f64,
    pub fov_vertical: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraParams {
    pub gen2009: Lens,
    pub gen2008: Lens,
}

impl CameraParams {
    pub fn lens(&self, generation: Generation) -> Lens {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => self.gen2009,
            Generation::Gen2008 => self.gen2008,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeadParams {
    pub max_pan: f64,
    pub min_tilt: f64,
    pub max_tilt: f64,
    pub walk_tilt: f64,
    pub center_tolerance: f64,
    pub center_gain: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BallParams {
    pub lost_s: f64,
    pub remember_s: f64,
    pub team_ball_max_age_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorSchemaParams {
    pub goal_weight: f64,
    pub obstacle_weight: f64,
    pub obstacle_radius: f64,
}

/// Rotation and sideways walking together are unstable (R-MOT-4): behaviors keep
/// |r| / `rotation` + |s| / `sideways` ≤ 1 (rad/s, m/s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkSafetyParams {
    pub sideways: f64,
    pub rotation: f64,
}

/// How a behavior turns a position error into a walk request (before the central filter).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkGains {
    pub forward_gain: f64,
    pub sideways_gain: f64,
    pub rotation_gain: f64,
    pub max_speed: f64,
    pub max_rotation: f64,
    pub inertia: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FindBallParams {
    pub overlap: f64,
    pub scan_tilt_2009: f64,
    pub scan_tilt_near_2008: f64,
    pub scan_tilt_far_2008: f64,
    pub settle_frames_max: u32,
    pub center_frames_max: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SearchBallParams {
    pub retarget_distance: f64,
    pub head_step_frames: u32,
    pub look_around_rotation: f64,
    pub look_around_s: f64,
    pub own_goal_stop_distance: f64,
    pub goal_search_s: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StandUpParams {
    pub standing_pressure_n: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoToPositionParams {
    pub position_tolerance: f64,
    pub heading_tolerance: f64,
    pub restart_distance: f64,
    pub face_travel_distance: f64,
    pub no_pose_s: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ApproachBallParams {
    pub behind_distance: f64,
    pub arc_gain: f64,
    pub enter_distance: f64,
    pub enter_angle: f64,
    pub exit_distance: f64,
    pub exit_angle: f64,
    pub success_x_tolerance: f64,
    pub success_y_tolerance: f64,
    pub success_angle_tolerance: f64,
    pub confirm_frames: u32,
    pub turn_in_place_angle: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DribbleParams {
    pub ball_ahead_of_feet: f64,
    pub push_speed: f64,
    pub obstacle_ahead_distance: f64,
    pub obstacle_half_width: f64,
    pub obstacle_clear_frames: u32,
    pub ball_too_far: f64,
    pub feet_fallback_s: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KickParams {
    pub ball_ahead_of_foot: f64,
    pub tolerance_x: f64,
    pub tolerance_y: f64,
    pub confirmations: u32,
    pub switch_margin: f64,
    pub feet_fallback_s: f64,
    pub fallback_foot_x: f64,
    pub fallback_foot_y: f64,
    pub ball_too_far: f64,
    pub relax_after_s: f64,
    pub relax_per_s: f64,
    pub use_dynamic_kick: bool,
    pub dynamic_kick_robot_distance: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportSideParams {
    pub ahead: f64,
    pub side: f64,
    pub neutral_min_s: f64,
    pub stop_tolerance: f64,
    pub restart_tolerance: f64,
    pub walk: WalkGains,
}

/// The kick-off rule (see [`super::helpers::kick_off_rule`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KickOffRuleParams {
    pub circle_radius: f64,
    pub margin: f64,
    pub ball_on_spot_distance: f64,
    pub free_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportFrontParams {
    pub front_distance: f64,
    pub clear_offset: f64,
    pub clear_hold_s: f64,
    pub stop_tolerance: f64,
    pub restart_tolerance: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DefendGoalParams {
    pub line_offset: f64,
    pub max_y: f64,
    pub ball_follow_factor: f64,
    pub dive_distance: f64,
    pub dive_min_offset: f64,
    pub dive_approach_speed: f64,
    pub clear_distance: f64,
    pub stop_tolerance: f64,
    pub restart_tolerance: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChaseBallParams {
    pub kick_distance: f64,
    pub kick_half_width: f64,
    pub kick_angle_tolerance: f64,
    pub search_rotation: f64,
    pub walk: WalkGains,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HoldSpotParams {
    pub engage_distance: f64,
    pub release_distance: f64,
}

impl BehaviorParams {
    pub fn validate(&self, v: &mut Validation) {
        let b = "behavior";
        for (name, lens) in [("gen2009", self.camera.gen2009), ("gen2008", self.camera.gen2008)] {
            v.range(&format!("{b}.camera.{name}.fov_horizontal"), lens.fov_horizontal, 0.1, 3.5);
            v.range(&format!("{b}.camera.{name}.fov_vertical"), lens.fov_vertical, 0.1, 3.2);
        }
        let h = &self.head;
        v.range("behavior.head.max_pan", h.max_pan, 0.0, 2.5);
        v.range("behavior.head.min_tilt", h.min_tilt, -1.6, 1.6);
        v.range("behavior.head.max_tilt", h.max_tilt, -1.6, 1.6);
        v.rule("behavior.head.max_tilt", h.max_tilt >= h.min_tilt, "max_tilt >= min_tilt");
        v.range("behavior.head.walk_tilt", h.walk_tilt, h.min_tilt, h.max_tilt);
        v.range("behavior.head.center_tolerance", h.center_tolerance, 0.0, 1.0);
        v.range("behavior.head.center_gain", h.center_gain, 0.05, 1.0);
        v.range("behavior.ball.lost_s", self.ball.lost_s, 0.05, 10.0);
        v.range("behavior.ball.remember_s", self.ball.remember_s, 0.0, 30.0);
        v.range("behavior.ball.team_ball_max_age_s", self.ball.team_ball_max_age_s, 0.0, 30.0);
        let m = &self.motor_schema;
        v.range("behavior.motor_schema.goal_weight", m.goal_weight, 0.0, 10.0);
        v.range("behavior.motor_schema.obstacle_weight", m.obstacle_weight, 0.0, 10.0);
        v.range("behavior.motor_schema.obstacle_radius", m.obstacle_radius, 0.0, 3.0);
        v.range("behavior.walk_safety.sideways", self.walk_safety.sideways, 0.01, 1.0);
        v.range("behavior.walk_safety.rotation", self.walk_safety.rotation, 0.05, 10.0);
        let f = &self.find_ball;
        v.range("behavior.find_ball.overlap", f.overlap, 0.0, 0.9);
        v.range("behavior.find_ball.scan_tilt_2009", f.scan_tilt_2009, h.min_tilt, h.max_tilt);
        v.range("behavior.find_ball.scan_tilt_near_2008", f.scan_tilt_near_2008, h.min_tilt, h.max_tilt);
        v.range("behavior.find_ball.scan_tilt_far_2008", f.scan_tilt_far_2008, h.min_tilt, h.max_tilt);
        v.range("behavior.find_ball.settle_frames_max", f.settle_frames_max, 1, 100);
        v.range("behavior.find_ball.center_frames_max", f.center_frames_max, 1, 100);
        let s = &self.search_ball;
        v.range("behavior.search_ball.retarget_distance", s.retarget_distance, 0.01, 5.0);
        v.range("behavior.search_ball.head_step_frames", s.head_step_frames, 1, 100);
        v.range("behavior.search_ball.look_around_rotation", s.look_around_rotation, 0.05, 3.0);
        v.range("behavior.search_ball.look_around_s", s.look_around_s, 0.5, 120.0);
        v.range("behavior.search_ball.own_goal_stop_distance", s.own_goal_stop_distance, 0.2, 6.0);
        v.range("behavior.search_ball.goal_search_s", s.goal_search_s, 0.5, 120.0);
        gains(v, "behavior.search_ball.walk", &s.walk);
        v.range("behavior.stand_up.standing_pressure_n", self.stand_up.standing_pressure_n, 0.0, 100.0);
        let g = &self.go_to_position;
        v.range("behavior.go_to_position.position_tolerance", g.position_tolerance, 0.01, 2.0);
        v.range("behavior.go_to_position.heading_tolerance", g.heading_tolerance, 0.01, 3.2);
        v.range("behavior.go_to_position.restart_distance", g.restart_distance, g.position_tolerance, 5.0);
        v.range("behavior.go_to_position.face_travel_distance", g.face_travel_distance, 0.0, 10.0);
        v.range("behavior.go_to_position.no_pose_s", g.no_pose_s, 0.1, 60.0);
        gains(v, "behavior.go_to_position.walk", &g.walk);
        let a = &self.approach_ball;
        v.range("behavior.approach_ball.behind_distance", a.behind_distance, 0.05, 1.0);
        v.range("behavior.approach_ball.arc_gain", a.arc_gain, 0.0, 2.0);
        v.range("behavior.approach_ball.enter_distance", a.enter_distance, 0.1, 3.0);
        v.range("behavior.approach_ball.enter_angle", a.enter_angle, 0.01, 3.2);
        v.range("behavior.approach_ball.exit_distance", a.exit_distance, a.enter_distance, 5.0);
        v.range("behavior.approach_ball.exit_angle", a.exit_angle, a.enter_angle, 3.2);
        v.range("behavior.approach_ball.success_x_tolerance", a.success_x_tolerance, 0.005, 0.5);
        v.range("behavior.approach_ball.success_y_tolerance", a.success_y_tolerance, 0.005, 0.5);
        v.range("behavior.approach_ball.success_angle_tolerance", a.success_angle_tolerance, 0.01, 1.5);
        v.range("behavior.approach_ball.confirm_frames", a.confirm_frames, 1, 100);
        v.range("behavior.approach_ball.turn_in_place_angle", a.turn_in_place_angle, 0.3, 3.2);
        gains(v, "behavior.approach_ball.walk", &a.walk);
        let d = &self.dribble;
        v.range("behavior.dribble.ball_ahead_of_feet", d.ball_ahead_of_feet, 0.0, 0.5);
        v.range("behavior.dribble.push_speed", d.push_speed, 0.0, 1.0);
        v.range("behavior.dribble.obstacle_ahead_distance", d.obstacle_ahead_distance, 0.05, 3.0);
        v.range("behavior.dribble.obstacle_half_width", d.obstacle_half_width, 0.01, 1.0);
        v.range("behavior.dribble.obstacle_clear_frames", d.obstacle_clear_frames, 1, 100);
        v.range("behavior.dribble.ball_too_far", d.ball_too_far, 0.1, 5.0);
        v.range("behavior.dribble.feet_fallback_s", d.feet_fallback_s, 0.0, 10.0);
        gains(v, "behavior.dribble.walk", &d.walk);
        let k = &self.kick;
        v.range("behavior.kick.ball_ahead_of_foot", k.ball_ahead_of_foot, 0.0, 0.5);
        v.range("behavior.kick.tolerance_x", k.tolerance_x, 0.005, 0.5);
        v.range("behavior.kick.tolerance_y", k.tolerance_y, 0.005, 0.5);
        v.range("behavior.kick.confirmations", k.confirmations, 1, 50);
        v.range("behavior.kick.switch_margin", k.switch_margin, 0.0, 0.5);
        v.range("behavior.kick.feet_fallback_s", k.feet_fallback_s, 0.0, 10.0);
        v.range("behavior.kick.fallback_foot_x", k.fallback_foot_x, -0.3, 0.3);
        v.range("behavior.kick.fallback_foot_y", k.fallback_foot_y, 0.0, 0.3);
        v.range("behavior.kick.ball_too_far", k.ball_too_far, 0.1, 5.0);
        v.range("behavior.kick.relax_after_s", k.relax_after_s, 0.0, 60.0);
        v.range("behavior.kick.relax_per_s", k.relax_per_s, 0.0, 10.0);
        v.range("behavior.kick.dynamic_kick_robot_distance", k.dynamic_kick_robot_distance, 0.0, 3.0);
        gains(v, "behavior.kick.walk", &k.walk);
        let w = &self.support_side;
        v.range("behavior.support_side.ahead", w.ahead, -3.0, 3.0);
        v.range("behavior.support_side.side", w.side, 0.1, 3.0);
        v.range("behavior.support_side.neutral_min_s", w.neutral_min_s, 0.0, 10.0);
        v.range("behavior.support_side.stop_tolerance", w.stop_tolerance, 0.01, 2.0);
        v.range("behavior.support_side.restart_tolerance", w.restart_tolerance, w.stop_tolerance, 5.0);
        gains(v, "behavior.support_side.walk", &w.walk);
        let o = &self.kick_off_rule;
        v.range("behavior.kick_off_rule.circle_radius", o.circle_radius, 0.0, 3.0);
        v.range("behavior.kick_off_rule.margin", o.margin, 0.0, 2.0);
        v.range("behavior.kick_off_rule.ball_on_spot_distance", o.ball_on_spot_distance, 0.01, 1.0);
        v.range("behavior.kick_off_rule.free_s", o.free_s, 0.0, 60.0);
        let p = &self.support_front;
        v.range("behavior.support_front.front_distance", p.front_distance, 0.1, 3.0);
        v.range("behavior.support_front.clear_offset", p.clear_offset, 0.1, 3.0);
        v.range("behavior.support_front.clear_hold_s", p.clear_hold_s, 0.0, 30.0);
        v.range("behavior.support_front.stop_tolerance", p.stop_tolerance, 0.01, 2.0);
        v.range("behavior.support_front.restart_tolerance", p.restart_tolerance, p.stop_tolerance, 5.0);
        gains(v, "behavior.support_front.walk", &p.walk);
        let k = &self.defend_goal;
        v.range("behavior.defend_goal.line_offset", k.line_offset, 0.0, 1.5);
        v.range("behavior.defend_goal.max_y", k.max_y, 0.0, 2.0);
        v.range("behavior.defend_goal.ball_follow_factor", k.ball_follow_factor, 0.0, 1.0);
        v.range("behavior.defend_goal.dive_distance", k.dive_distance, 0.0, 3.0);
        v.range("behavior.defend_goal.dive_min_offset", k.dive_min_offset, 0.0, 1.0);
        v.range("behavior.defend_goal.dive_approach_speed", k.dive_approach_speed, 0.0, 10.0);
        v.range("behavior.defend_goal.clear_distance", k.clear_distance, 0.0, 3.0);
        v.range("behavior.defend_goal.stop_tolerance", k.stop_tolerance, 0.01, 2.0);
        v.range("behavior.defend_goal.restart_tolerance", k.restart_tolerance, k.stop_tolerance, 5.0);
        gains(v, "behavior.defend_goal.walk", &k.walk);
        let c = &self.chase_ball;
        v.range("behavior.chase_ball.kick_distance", c.kick_distance, 0.05, 1.0);
        v.range("behavior.chase_ball.kick_half_width", c.kick_half_width, 0.01, 0.5);
        v.range("behavior.chase_ball.kick_angle_tolerance", c.kick_angle_tolerance, 0.01, 3.2);
        v.range("behavior.chase_ball.search_rotation", c.search_rotation, 0.05, 3.0);
        gains(v, "behavior.chase_ball.walk", &c.walk);
        let o = &self.hold_spot;
        v.range("behavior.hold_spot.engage_distance", o.engage_distance, 0.1, 6.0);
        v.range("behavior.hold_spot.release_distance", o.release_distance, o.engage_distance, 8.0);
    }
}

impl Default for BehaviorParams {
    /// The values of the compiled-in `configs/defaults/planning.toml`.
    fn default() -> Self {
        compiled_default("planning.behavior")
    }
}

/// A section of the defaults compiled into the binary. They are part of the program, not
/// outside input, and a test checks that they load, so failing here is a build defect.
pub fn compiled_default<T: serde::de::DeserializeOwned>(key: &str) -> T {
    match crate::config::default_layers().and_then(|layers| layers.section::<T>(key)) {
        Ok(value) => value,
        Err(error) => panic!("the compiled-in defaults are broken: {error}"),
    }
}

fn gains(v: &mut Validation, key: &str, g: &WalkGains) {
    v.range(&format!("{key}.forward_gain"), g.forward_gain, 0.0, 20.0);
    v.range(&format!("{key}.sideways_gain"), g.sideways_gain, 0.0, 20.0);
    v.range(&format!("{key}.rotation_gain"), g.rotation_gain, 0.0, 20.0);
    v.range(&format!("{key}.max_speed"), g.max_speed, 0.0, 2.0);
    v.range(&format!("{key}.max_rotation"), g.max_rotation, 0.0, 10.0);
    v.range(&format!("{key}.inertia"), g.inertia, 0.0, 0.99);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::motion::MotionParams;

    #[test]
    fn the_shipped_defaults_load_and_validate() {
        let layers = crate::config::default_layers().expect("the compiled-in defaults parse");
        let behavior: BehaviorParams = layers.section("planning.behavior").expect("[planning.behavior] loads");
        let motion: MotionParams = layers.section("planning.motion").expect("[planning.motion] loads");
        let mut v = Validation::default();
        behavior.validate(&mut v);
        motion.validate(&mut v);
        let problems: Vec<String> =
            v.into_problems().into_iter().map(|p| format!("{} = {}: {}", p.key, p.value, p.expected)).collect();
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(BehaviorParams::default(), behavior);
    }

    #[test]
    fn an_out_of_range_value_is_named() {
        let mut params = BehaviorParams::default();
        params.kick.confirmations = 0;
        params.approach_ball.exit_distance = params.approach_ball.enter_distance / 2.0;
        let mut v = Validation::default();
        params.validate(&mut v);
        let keys: Vec<String> = v.into_problems().into_iter().map(|p| p.key).collect();
        assert!(keys.contains(&"behavior.kick.confirmations".to_string()), "{keys:?}");
        assert!(keys.contains(&"behavior.approach_ball.exit_distance".to_string()), "{keys:?}");
    }
}
