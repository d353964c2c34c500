//! The engine's modes (R-MOT-1/4/5): starting and stopping the walk, kicks, static motions,
//! falls, and what a cycle does in the static and fallen modes.

use super::*;

impl MotionEngine {
    pub(super) fn motion_moves_head(&self, motion: StaticMotion) -> bool {
        let Some(m) = self.motions.get(motion) else { return false };
        [self.head_servos.0, self.head_servos.1].into_iter().flatten().any(|servo| m.column_of(servo).is_some())
    }

    pub(super) fn set_shoulder_stiffness(&mut self, stiffness: f64) {
        let stiffness = if stiffness.is_finite() { stiffness.clamp(0.0, 1.0) } else { 1.0 };
        let minimum = self.config.motion.shoulder_minimum_torque;
        let share = minimum + (1.0 - minimum) * stiffness;
        let value = (share * f64::from(TORQUE_MAX)).round() as u16;
        for servo in [self.arm_test_servos.0, self.arm_test_servos.1] {
            if let Some(t) = self.torque.get_mut(servo) {
                *t = value;
            }
        }
    }

    pub(super) fn start_walk(&mut self) {
        match self.mode {
            EngineMode::Walking | EngineMode::EnteringStance => {}
            EngineMode::Stopping => {
                self.gait.start(&self.gait_parameters, self.filter.current());
                self.mode = EngineMode::Walking;
            }
            _ => {
                if self.legs_in_stance {
                    self.gait.start(&self.gait_parameters, self.filter.current());
                    self.mode = EngineMode::Walking;
                } else {
                    self.enter_stance();
                }
            }
        }
    }

    pub(super) fn enter_stance(&mut self) {
        self.transition_from = [
            self.leg_angles_from(&self.present_positions, Side::Left),
            self.leg_angles_from(&self.present_positions, Side::Right),
        ];
        self.transition = 0.0;
        self.mode = EngineMode::EnteringStance;
    }

    pub(super) fn stop_walk(&mut self) {
        self.request = WalkRequest::default();
        self.filter.reset();
        match self.mode {
            EngineMode::Walking => {
                self.gait.stop();
                self.mode = EngineMode::Stopping;
            }
            EngineMode::EnteringStance => {
                // Not a step taken yet: the robot stands where the transition got it.
                self.mode = EngineMode::Ready;
                self.legs_in_stance = false;
                self.pending_kick = None;
                self.queued.push(BodyEvent::WalkStopped);
            }
            // Already standing: the stand is there at once.
            EngineMode::Ready => self.queued.push(BodyEvent::WalkStopped),
            _ => {}
        }
    }

    pub(super) fn kick(&mut self, side: Side) {
        match self.mode {
            EngineMode::Walking | EngineMode::Stopping | EngineMode::Ready if self.legs_in_stance => {
                self.gait.request_kick(&self.gait_parameters, side);
                self.mode = EngineMode::Walking;
            }
            EngineMode::EnteringStance => self.pending_kick = Some(side),
            _ => {
                // From another posture: into the stance first, then the kick step.
                self.pending_kick = Some(side);
                self.enter_stance();
            }
        }
    }

    pub(super) fn play(&mut self, motion: StaticMotion) {
        self.lying_before = match self.mode {
            EngineMode::Lying(pose) => Some(pose),
            _ => None,
        };
        self.gait.halt();
        self.filter.reset();
        self.request = WalkRequest::default();
        self.legs_in_stance = false;
        self.check = Check::None;
        self.pending_kick = None;
        self.player = MotionPlayer::new();
        self.player.start(MotionLibrary::index_of(motion));
        self.mode = EngineMode::Static(motion);
    }

    pub(super) fn start_fall(&mut self, pose: LyingPose) {
        if matches!(self.mode, EngineMode::Falling(_) | EngineMode::Lying(_)) {
            return;
        }
        self.gait.halt();
        self.filter.reset();
        self.request = WalkRequest::default();
        self.legs_in_stance = false;
        self.pending_kick = None;
        self.transition = 0.0;
        let fall_torque = (self.config.fall.fall_torque * f64::from(TORQUE_MAX)).round() as u16;
        for t in &mut self.torque {
            *t = fall_torque;
        }
        // Knees bent, arms at the sides, head up: the fall is short and the head protected.
        let crouch = self.crouch_angles();
        for side in [Side::Left, Side::Right] {
            self.set_leg_goals(side, &crouch, 0.3);
        }
        self.mode = EngineMode::Falling(pose);
    }

    /// How the robot will lie: from the tilt when there is one, else from the feet.
    pub(super) fn guess_pose(&self) -> LyingPose {
        match self.last_tilt {
            Some(tilt) if self.config.fall.use_tilt => pose_of_tilt(tilt),
            _ => self.fall.guess(),
        }
    }

    // ---- cycles --------------------------------------------------------------------------

    pub(super) fn static_cycle(&mut self, dt: f64, motion: StaticMotion) -> Option<StaticMotion> {
        let Some(m) = self.motions.get(motion) else {
            self.mode = EngineMode::Ready;
            return Some(motion);
        };
        let progress = self.player.cycle(dt, m, &self.layout, &self.offsets, &self.present_positions, &mut self.goals);
        match progress {
            PlayerProgress::Finished | PlayerProgress::Idle => Some(motion),
            PlayerProgress::StepStarted { .. } | PlayerProgress::Playing { .. } => None,
        }
    }

    pub(super) fn fallen_cycle(&mut self, dt: f64) {
        if let EngineMode::Falling(pose) = self.mode {
            self.transition += dt;
            if self.transition >= self.config.fall.controlled_fall_s {
                self.transition = 0.0;
                self.mode = EngineMode::Lying(pose);
                for t in &mut self.torque {
                    *t = TORQUE_MAX;
                }
                self.report.events.push(BodyEvent::Fallen(pose));
            }
        }
    }
}
