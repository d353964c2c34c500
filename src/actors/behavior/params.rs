//! `[planning.behavior]`: the named parameters of the behaviors (R-BEH-*), documented in
//! `configs/defaults/planning.toml` (metres, radians, seconds, m/s, rad/s). Each scenario's
//! parameters live beside the scenario and check themselves ([`Validate`]); this file gathers
//! them into the section, with the lens angles the planning assumes and the rules that span
//! two sections.

use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};
use crate::vocabulary::robot::Generation;

pub use super::approach_ball::ApproachBallParams;
pub use super::chase_ball::ChaseBallParams;
pub use super::defend_goal::DefendGoalParams;
pub use super::dribble::DribbleParams;
pub use super::find_ball::FindBallParams;
pub use super::go_to_position::GoToPositionParams;
pub use super::helpers::ball::BallParams;
pub use super::helpers::drive::{WalkGains, WalkSafetyParams};
pub use super::helpers::head_control::HeadParams;
pub use super::helpers::kick_off_rule::KickOffRuleParams;
pub use super::helpers::motor_schema::MotorSchemaParams;
pub use super::hold_spot::HoldSpotParams;
pub use super::kick::KickParams;
pub use super::search_ball::SearchBallParams;
pub use super::stand_up::StandUpParams;
pub use super::support_front::SupportFrontParams;
pub use super::support_side::SupportSideParams;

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
pub struct LensAngles {
    pub fov_horizontal: f64,
    pub fov_vertical: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraParams {
    pub gen2009: LensAngles,
    pub gen2008: LensAngles,
}

impl Validate for LensAngles {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.fov_horizontal, 0.1, 3.5);
        crate::check_range!(v, self.fov_vertical, 0.1, 3.2);
    }
}

impl Validate for CameraParams {
    fn validate(&self, v: &mut Validation) {
        v.section("gen2009", &self.gen2009);
        v.section("gen2008", &self.gen2008);
    }
}

impl CameraParams {
    pub fn lens(&self, generation: Generation) -> LensAngles {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => self.gen2009,
            Generation::Gen2008 => self.gen2008,
        }
    }
}

impl Validate for BehaviorParams {
    fn validate(&self, v: &mut Validation) {
        v.section("camera", &self.camera);
        v.section("head", &self.head);
        v.section("ball", &self.ball);
        v.section("motor_schema", &self.motor_schema);
        v.section("walk_safety", &self.walk_safety);
        v.section("find_ball", &self.find_ball);
        // The scan tilts are head positions: within the head's range.
        v.within("find_ball", |v| {
            let (find_ball, head) = (&self.find_ball, &self.head);
            crate::check_range!(v, find_ball.scan_tilt_2009, head.min_tilt, head.max_tilt);
            crate::check_range!(v, find_ball.scan_tilt_near_2008, head.min_tilt, head.max_tilt);
            crate::check_range!(v, find_ball.scan_tilt_far_2008, head.min_tilt, head.max_tilt);
        });
        v.section("search_ball", &self.search_ball);
        v.section("stand_up", &self.stand_up);
        v.section("go_to_position", &self.go_to_position);
        v.section("approach_ball", &self.approach_ball);
        v.section("dribble", &self.dribble);
        v.section("kick", &self.kick);
        v.section("support_side", &self.support_side);
        v.section("kick_off_rule", &self.kick_off_rule);
        v.section("support_front", &self.support_front);
        v.section("defend_goal", &self.defend_goal);
        v.section("chase_ball", &self.chase_ball);
        v.section("hold_spot", &self.hold_spot);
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
        v.section("behavior", &behavior);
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
        v.section("behavior", &params);
        let keys: Vec<String> = v.into_problems().into_iter().map(|p| p.key).collect();
        assert!(keys.contains(&"behavior.kick.confirmations".to_string()), "{keys:?}");
        assert!(keys.contains(&"behavior.approach_ball.exit_distance".to_string()), "{keys:?}");
    }
}
