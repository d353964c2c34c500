//! `[hardware.walk]`: the central filter, the gait of each generation and its leg geometry.

use serde::{Deserialize, Serialize};

use super::kinematics::LegGeometry;
use crate::config::Validation;
use crate::vocabulary::robot::Generation;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WalkConfig {
    /// The inertia of a walk request is the share of the previous filtered command kept per
    /// this period (seconds); the filter is thereby independent of the loop rate.
    pub inertia_period_s: f64,
    /// A walk started from another posture (e.g. the straight idle position) first moves the
    /// legs into the walking stance over this time (seconds).
    pub stance_transition_s: f64,
    pub gen2009: GaitParameters,
    pub gen2008: GaitParameters,
}

impl WalkConfig {
    pub fn validate(&self, v: &mut Validation) {
        v.range("walk.inertia_period_s", self.inertia_period_s, 0.001, 1.0);
        v.range("walk.stance_transition_s", self.stance_transition_s, 0.0, 5.0);
        self.gen2009.validate(v, "walk.gen2009");
        self.gen2008.validate(v, "walk.gen2008");
    }

    pub fn gait(&self, generation: Generation) -> &GaitParameters {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => &self.gen2009,
            Generation::Gen2008 => &self.gen2008,
        }
    }
}

/// One generation's gait (R-MOT-4/8). Speeds in m/s and rad/s, lengths in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitParameters {
    /// Duration of one step (one foot's swing), seconds; a gait cycle is two steps.
    pub step_duration_s: f64,
    /// Height of the hip joints above the soles while walking and standing.
    pub walk_height: f64,
    /// Extra lateral distance of each sole from straight below its hip.
    pub foot_spread: f64,
    /// Highest lift of a swinging foot.
    pub step_height: f64,
    /// Lateral shift of the body over the support foot, at mid-step.
    pub sway: f64,
    /// Filter limits: |(f, s)| is limited to `max_speed_vector`, then each component to its range.
    pub max_speed_vector: f64,
    pub max_forward: f64,
    pub max_backward: f64,
    pub max_sideways: f64,
    pub max_rotation: f64,
    /// The rotation–sideways guard (R-MOT-4: rotating while walking sideways is a known
    /// instability). The sideways speed is limited to
    /// `sideways_guard_speed + sideways_guard_slope * (sideways_guard_rotation - |r|)`, at most
    /// `max_sideways`, at least 0: a straight line in the (|r|, |s|) plane through the guard point,
    /// so the allowed set is convex (a gait step blending two allowed commands stays allowed).
    /// rad/s: the rotation at which the sideways limit is `sideways_guard_speed`.
    pub sideways_guard_rotation: f64,
    /// m/s: the sideways limit at `sideways_guard_rotation`.
    pub sideways_guard_speed: f64,
    /// (m/s) per (rad/s): how fast the sideways limit falls as the rotation grows.
    pub sideways_guard_slope: f64,
    /// Below this step length (m) and step turn (rad) a stopping walk counts as settled.
    pub settle_tolerance: f64,
    /// Dynamic kick: how far the swing foot is thrown forwards at mid-swing.
    pub kick_reach: f64,
    /// Dynamic kick: step duration of the kicking step (a fast swing), seconds.
    pub kick_step_duration_s: f64,
    /// Ortho-dribble: sideways speed (m/s) and how far the leading foot is ahead of the other.
    pub ortho_sideways_speed: f64,
    pub ortho_stagger: f64,
    pub leg: LegGeometry,
}

impl GaitParameters {
    /// The largest sideways speed (m/s) the central filter lets through at rotation `rotation`
    /// (rad/s): the rotation–sideways guard, within `max_sideways`.
    pub fn sideways_limit(&self, rotation: f64) -> f64 {
        let guard =
            self.sideways_guard_speed + self.sideways_guard_slope * (self.sideways_guard_rotation - rotation.abs());
        guard.clamp(0.0, self.max_sideways.max(0.0))
    }

    /// Checks ranges; keys are reported under `prefix` (e.g. `walk.gen2009`).
    pub fn validate(&self, v: &mut Validation, prefix: &str) {
        let key = |name: &str| format!("{prefix}.{name}");
        v.range(&key("step_duration_s"), self.step_duration_s, 0.05, 2.0);
        v.range(&key("walk_height"), self.walk_height, 0.05, 1.0);
        v.range(&key("foot_spread"), self.foot_spread, -0.05, 0.1);
        v.range(&key("step_height"), self.step_height, 0.0, 0.1);
        v.range(&key("sway"), self.sway, 0.0, 0.1);
        v.range(&key("max_speed_vector"), self.max_speed_vector, 0.0, 1.0);
        v.range(&key("max_forward"), self.max_forward, 0.0, 1.0);
        v.range(&key("max_backward"), self.max_backward, 0.0, 1.0);
        v.range(&key("max_sideways"), self.max_sideways, 0.0, 1.0);
        v.range(&key("max_rotation"), self.max_rotation, 0.0, 5.0);
        v.range(&key("sideways_guard_rotation"), self.sideways_guard_rotation, 0.0, 5.0);
        v.range(&key("sideways_guard_speed"), self.sideways_guard_speed, 0.0, self.max_sideways.max(0.0));
        v.range(&key("sideways_guard_slope"), self.sideways_guard_slope, 0.01, 10.0);
        v.range(&key("settle_tolerance"), self.settle_tolerance, 0.0, 0.05);
        v.range(&key("kick_reach"), self.kick_reach, 0.0, 0.2);
        v.range(&key("kick_step_duration_s"), self.kick_step_duration_s, 0.05, 2.0);
        v.range(&key("ortho_sideways_speed"), self.ortho_sideways_speed, 0.0, self.max_sideways.max(0.0));
        v.range(&key("ortho_stagger"), self.ortho_stagger, 0.0, 0.2);
        self.leg.validate(v, &key("leg"));
        // The stance must be reachable with room to step and lift.
        let stance = self.walk_height - self.leg.foot_height;
        v.rule(
            &key("walk_height"),
            stance > self.leg.min_reach() && self.walk_height < self.leg.max_reach() + self.leg.foot_height,
            "a hip height the leg can reach with a bent knee",
        );
        v.rule(
            &key("max_sideways"),
            self.max_sideways * self.step_duration_s < 2.0 * (self.leg.hip_offset + self.foot_spread),
            "a sideways step shorter than the distance between the feet",
        );
    }
}
