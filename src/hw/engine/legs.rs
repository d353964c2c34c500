//! The legs and the head: the walk cycle through the inverse kinematics, the servo goals of
//! each leg joint, the leg angles read back, the head's goals.

use super::*;

/// The leg joints in [`LegAngles`] order; `knee_lower` is absent on a one-knee leg.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct LegServos {
    pub(super) hip_yaw: usize,
    pub(super) hip_roll: usize,
    pub(super) hip_pitch: usize,
    pub(super) knee_upper: usize,
    pub(super) knee_lower: Option<usize>,
    pub(super) ankle_pitch: usize,
    pub(super) ankle_roll: usize,
}

/// The moving speed that covers `from → to` within `dt` (never 0, which means "maximum").
pub(super) fn speed_for(from: u16, to: u16, dt: f64) -> u16 {
    if dt.is_nan() || dt <= 0.0 {
        return SPEED_MAX;
    }
    let steps_per_second = f64::from(from.abs_diff(to)) / dt;
    ceil_up(steps_per_second_to_speed_units(steps_per_second)).clamp(1.0, f64::from(SPEED_MAX)) as u16
}

pub(super) fn lerp_angles(from: &LegAngles, to: &LegAngles, s: f64) -> LegAngles {
    let l = |a: f64, b: f64| a + (b - a) * s;
    LegAngles {
        hip_yaw: l(from.hip_yaw, to.hip_yaw),
        hip_roll: l(from.hip_roll, to.hip_roll),
        hip_pitch: l(from.hip_pitch, to.hip_pitch),
        knee_upper: l(from.knee_upper, to.knee_upper),
        knee_lower: l(from.knee_lower, to.knee_lower),
        ankle_pitch: l(from.ankle_pitch, to.ankle_pitch),
        ankle_roll: l(from.ankle_roll, to.ankle_roll),
    }
}

impl MotionEngine {
    /// Where the feet are for the given present positions (profile order), in each hip's frame
    /// (see [`crate::hw::walk::kinematics`]); the offsets of this robot are removed.
    pub fn feet_from_positions(&self, positions: &[u16]) -> (FootPose, FootPose) {
        let leg = &self.gait_parameters.leg;
        let left = forward(leg, &self.leg_angles_from(positions, Side::Left));
        let right = forward(leg, &self.leg_angles_from(positions, Side::Right));
        (left, right)
    }

    /// The hip joint's position in the body frame (metres from the point between the hips).
    pub fn hip_origin(&self, side: Side) -> nalgebra::Vector3<f64> {
        let y = self.gait_parameters.leg.hip_offset;
        match side {
            Side::Left => nalgebra::Vector3::new(0.0, y, 0.0),
            Side::Right => nalgebra::Vector3::new(0.0, -y, 0.0),
        }
    }

    // ---- commands ------------------------------------------------------------------------

    pub(super) fn walk_cycle(&mut self, dt: f64, inputs: &BodyInputs) {
        if let Some(pose) = self.fall.observe(&self.config.fall, inputs, dt) {
            let pose = match inputs.tilt {
                Some(tilt) if self.config.fall.use_tilt => pose_of_tilt(tilt),
                _ => pose,
            };
            self.start_fall(pose);
            return;
        }
        match self.mode {
            EngineMode::EnteringStance => {
                self.transition += dt;
                let duration = self.config.walk.stance_transition_s;
                let s = if duration > 0.0 { (self.transition / duration).min(1.0) } else { 1.0 };
                let stance = self.gait.cycle(&self.gait_parameters, WalkSpeed::ZERO, 0.0);
                let targets = [stance.left, stance.right];
                for (index, side) in [Side::Left, Side::Right].into_iter().enumerate() {
                    let Some(target) = targets.get(index) else { continue };
                    let to = self.solve(target, index);
                    let from = self.transition_from.get(index).copied().unwrap_or_default();
                    self.set_leg_goals(side, &lerp_angles(&from, &to, s), dt);
                }
                if s >= 1.0 {
                    self.legs_in_stance = true;
                    self.mode = EngineMode::Walking;
                    match self.pending_kick.take() {
                        Some(side) => self.gait.request_kick(&self.gait_parameters, side),
                        None => self.gait.start(&self.gait_parameters, self.filter.current()),
                    }
                }
            }
            EngineMode::Walking | EngineMode::Stopping | EngineMode::Ready => {
                if !self.legs_in_stance {
                    // Standing in a static motion's posture: the legs hold it.
                    return;
                }
                let speed = if self.mode == EngineMode::Walking {
                    self.filter.step(&self.request, &self.gait_parameters, self.config.walk.inertia_period_s, dt)
                } else {
                    WalkSpeed::ZERO
                };
                let output = self.gait.cycle(&self.gait_parameters, speed, dt);
                self.report.odometry = output.odometry;
                let targets = [output.left, output.right];
                for (index, side) in [Side::Left, Side::Right].into_iter().enumerate() {
                    let Some(target) = targets.get(index) else { continue };
                    let angles = self.solve(target, index);
                    self.set_leg_goals(side, &angles, dt);
                }
                if let Some(side) = output.kick_finished {
                    self.report.events.push(BodyEvent::DynamicKickFinished(side));
                }
                if output.stopped {
                    self.mode = EngineMode::Ready;
                    self.filter.reset();
                    self.report.events.push(BodyEvent::WalkStopped);
                } else if self.gait.is_stopping() {
                    self.mode = EngineMode::Stopping;
                } else if self.gait.is_walking() {
                    self.mode = EngineMode::Walking;
                }
            }
            _ => {}
        }
    }

    /// IK for one leg; an unreachable target keeps the previous angles.
    pub(super) fn solve(&mut self, target: &FootTarget, leg: usize) -> LegAngles {
        let previous = self.last_angles.get(leg).copied().unwrap_or_default();
        let angles = inverse(&self.gait_parameters.leg, target).unwrap_or(previous);
        if let Some(slot) = self.last_angles.get_mut(leg) {
            *slot = angles;
        }
        angles
    }

    pub(super) fn crouch_angles(&self) -> LegAngles {
        let leg = &self.gait_parameters.leg;
        let reach = leg.min_reach() + 0.6 * (leg.max_reach() - leg.min_reach());
        let target = FootTarget { position: nalgebra::Vector3::new(0.0, 0.0, -(reach + leg.foot_height)), yaw: 0.0 };
        inverse(leg, &target).unwrap_or_default()
    }

    /// Writes one leg's goals from kinematic angles, at the speed that arrives in `dt`.
    pub(super) fn set_leg_goals(&mut self, side: Side, angles: &LegAngles, dt: f64) {
        let leg = match side {
            Side::Left => self.legs[0],
            Side::Right => self.legs[1],
        };
        // Roll and yaw are anatomical "outwards": the right leg's kinematic sign is mirrored.
        let mirror = match side {
            Side::Left => 1.0,
            Side::Right => -1.0,
        };
        let knee_lower = if leg.knee_lower.is_some() { angles.knee_lower } else { 0.0 };
        let knee_upper = if leg.knee_lower.is_some() { angles.knee_upper } else { angles.knee() };
        let joints = [
            (Some(leg.hip_yaw), mirror * angles.hip_yaw),
            (Some(leg.hip_roll), mirror * angles.hip_roll),
            (Some(leg.hip_pitch), angles.hip_pitch),
            (Some(leg.knee_upper), knee_upper),
            (leg.knee_lower, knee_lower),
            (Some(leg.ankle_pitch), angles.ankle_pitch),
            (Some(leg.ankle_roll), mirror * angles.ankle_roll),
        ];
        for (servo, angle) in joints {
            let Some(servo) = servo else { continue };
            let position = self.layout.position_of(servo, angle, self.offsets.of(servo));
            let from = self.goals.get(servo).map(|g| g.position).unwrap_or(position);
            if let Some(goal) = self.goals.get_mut(servo) {
                goal.position = position;
                goal.speed = speed_for(from, position, dt);
            }
        }
    }

    pub(super) fn leg_angles_from(&self, positions: &[u16], side: Side) -> LegAngles {
        let (leg, mirror) = match side {
            Side::Left => (self.legs[0], 1.0),
            Side::Right => (self.legs[1], -1.0),
        };
        let angle = |servo: usize| {
            let position = positions.get(servo).copied().unwrap_or(512);
            self.layout.angle_of(servo, position, self.offsets.of(servo))
        };
        let (knee_upper, knee_lower) = match leg.knee_lower {
            Some(lower) => (angle(leg.knee_upper), angle(lower)),
            None => (angle(leg.knee_upper) / 2.0, angle(leg.knee_upper) / 2.0),
        };
        LegAngles {
            hip_yaw: mirror * angle(leg.hip_yaw),
            hip_roll: mirror * angle(leg.hip_roll),
            hip_pitch: angle(leg.hip_pitch),
            knee_upper,
            knee_lower,
            ankle_pitch: angle(leg.ankle_pitch),
            ankle_roll: mirror * angle(leg.ankle_roll),
        }
    }

    pub(super) fn head_goals(&mut self) {
        let head_by_motion = match self.mode {
            EngineMode::Static(motion) => self.motion_moves_head(motion),
            EngineMode::Falling(_) => true,
            _ => false,
        };
        if head_by_motion {
            return;
        }
        // The head servos' speed in control-table units.
        let steps_per_second = self.config.head.speed.to_degrees() * 1024.0 / POSITION_RANGE_DEGREES;
        let speed = ceil_up(steps_per_second_to_speed_units(steps_per_second)).clamp(1.0, f64::from(SPEED_MAX)) as u16;
        for (servo, angle) in [(self.head_servos.0, self.head.pan), (self.head_servos.1, self.head.tilt)] {
            let Some(servo) = servo else { continue };
            let position = self.layout.position_of(servo, angle, self.offsets.of(servo));
            if let Some(goal) = self.goals.get_mut(servo) {
                goal.position = position;
                goal.speed = speed;
            }
        }
    }

    // ---- bus -----------------------------------------------------------------------------
}
