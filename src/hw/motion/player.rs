//! playMotion (R-MOT-1, seed §4.1.1): plays a static motion step by step. At the start of each
//! step it computes, per servo, the moving speed that takes the servo from its present position
//! to the step's target exactly when the step ends, and sends target and speed together.
//!
//! A static motion cannot be interrupted and cannot jump: the player only ever advances to the
//! next step when the current one has run its full duration, and nothing but [`MotionPlayer::cycle`]
//! moves it on (the engine defers every other command until [`PlayerProgress::Finished`]).

use crate::hw::bus::GoalCommand;
use crate::hw::servo::model::{steps_per_second_to_speed_units, SPEED_MAX};

use super::check::Motion;
use super::layout::BodyLayout;
use super::offsets::Offsets;

/// What a player cycle did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlayerProgress {
    /// No motion is playing.
    Idle,
    /// Step `step` (counted from 0) started in this cycle.
    StepStarted { step: usize },
    /// Within step `step`.
    Playing { step: usize },
    /// The last step ended in this cycle; the servos hold its positions.
    Finished,
}

/// The moving speed (control-table units) that covers `from → to` in `seconds`.
/// Never 0 (which would mean "as fast as possible"); capped at the register's maximum.
pub fn step_speed(from: u16, to: u16, seconds: f64) -> u16 {
    let distance = f64::from(from.abs_diff(to));
    if seconds.is_nan() || seconds <= 0.0 {
        return SPEED_MAX;
    }
    let units = steps_per_second_to_speed_units(distance / seconds).ceil();
    units.clamp(1.0, f64::from(SPEED_MAX)) as u16
}

#[derive(Debug, Clone, Copy)]
struct Playing {
    motion: usize,
    step: usize,
    elapsed: f64,
}

/// The static-motion player of one robot.
#[derive(Debug, Clone, Default)]
pub struct MotionPlayer {
    playing: Option<Playing>,
}

impl MotionPlayer {
    pub fn new() -> Self {
        MotionPlayer::default()
    }

    /// Starts motion number `motion` (an index the caller keeps); refused while one plays.
    pub fn start(&mut self, motion: usize) -> bool {
        if self.playing.is_some() {
            return false;
        }
        self.playing = Some(Playing { motion, step: 0, elapsed: f64::NAN });
        true
    }

    pub fn is_playing(&self) -> bool {
        self.playing.is_some()
    }

    /// The motion index and step being played.
    pub fn current(&self) -> Option<(usize, usize)> {
        self.playing.map(|p| (p.motion, p.step))
    }

    /// One cycle of `dt` seconds: writes the goals of the motion's servos into `goals` (indexed
    /// by profile servo), from the servos' `present` positions.
    pub fn cycle(
        &mut self,
        dt: f64,
        motion: &Motion,
        layout: &BodyLayout,
        offsets: &Offsets,
        present: &[u16],
        goals: &mut [GoalCommand],
    ) -> PlayerProgress {
        let Some(mut playing) = self.playing else {
            return PlayerProgress::Idle;
        };
        let mut progress = PlayerProgress::Playing { step: playing.step };
        if playing.elapsed.is_nan() {
            // First cycle of the motion: step 0 starts now.
            playing.elapsed = 0.0;
            progress = PlayerProgress::StepStarted { step: 0 };
            start_step(motion, 0, 0.0, layout, offsets, present, goals);
        } else {
            playing.elapsed += dt.max(0.0);
            let duration = motion.steps.get(playing.step).map(|s| s.duration_s).unwrap_or(0.0);
            // Half a microsecond of slack against the rounding of summed cycle times.
            if playing.elapsed + 5e-7 >= duration {
                let late = (playing.elapsed - duration).max(0.0);
                if playing.step + 1 >= motion.steps.len() {
                    self.playing = None;
                    return PlayerProgress::Finished;
                }
                playing.step += 1;
                playing.elapsed = late;
                progress = PlayerProgress::StepStarted { step: playing.step };
                start_step(motion, playing.step, late, layout, offsets, present, goals);
            }
        }
        self.playing = Some(playing);
        progress
    }
}

/// Targets and speeds of step `step`, which started `late` seconds ago.
fn start_step(
    motion: &Motion,
    step: usize,
    late: f64,
    layout: &BodyLayout,
    offsets: &Offsets,
    present: &[u16],
    goals: &mut [GoalCommand],
) {
    let Some(step) = motion.steps.get(step) else {
        return;
    };
    let remaining = (step.duration_s - late).max(1e-3);
    for (&servo, &angle) in motion.servos.iter().zip(&step.positions) {
        let target = layout.position_of(servo, angle, offsets.of(servo));
        let from = present.get(servo).copied().unwrap_or(target);
        // A speed above the model's no-load speed is as fast as the servo goes: the step then
        // ends late, which `csbp motion show` warns about.
        if let Some(goal) = goals.get_mut(servo) {
            goal.position = target;
            goal.speed = step_speed(from, target, remaining);
        }
    }
}
