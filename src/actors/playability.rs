//! R-EXT-2: the role judges whether its robot can still play, and the judgement travels up the
//! status path (Role → Strategy) as [`Detail::Unplayable`] / [`Detail::PlayableAgain`].
//!
//! [`PlayabilityJudge`] is plain data a role owns: it is told what happened and answers with the
//! detail to report (via `Ctx::report`) when its judgement changes.
//!
//! | observation | counter | unplayable when | clears when |
//! |---|---|---|---|
//! | FindBall failed | failures in a row | ≥ `find_ball_failures` | FindBall succeeds, or the ball is seen |
//! | a stand-up attempt failed (StandUp's [`Detail::StandUpFailed`]) | failed attempts in a row | ≥ `stand_up_failures` | StandUp succeeded |
//! | servo error | errors within `servo_window_s` | ≥ `servo_errors` | no servo error for `servo_window_s` |
//!
//! The robot is unplayable while any reason holds; the first reason is reported when it starts,
//! PlayableAgain once the last one has cleared.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::clock::Timestamp;
use crate::config::{Layers, Validate, Validation};
use crate::vocabulary::status::{Detail, Unplayability};

/// `[playability]` (documented in `configs/defaults/captain.toml`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlayabilityParams {
    pub find_ball_failures: u8,
    pub stand_up_failures: u8,
    pub servo_errors: u8,
    pub servo_window_s: f64,
}

impl PlayabilityParams {
    pub fn from_layers(layers: &Layers) -> Result<Self, crate::config::ConfigError> {
        let params: PlayabilityParams = layers.section("playability")?;
        let mut v = Validation::default();
        params.validate(&mut v);
        layers.check("playability", v)?;
        Ok(params)
    }

    /// The values of the defaults file.
    pub fn defaults() -> Result<Self, crate::config::ConfigError> {
        let (name, text) = crate::actors::captain::params::DEFAULTS_FILE;
        let mut layers = Layers::new();
        layers.add_text(std::path::Path::new(name), text)?;
        Self::from_layers(&layers)
    }

    fn window(&self) -> Duration {
        Duration::from_secs_f64(if self.servo_window_s.is_finite() { self.servo_window_s.max(0.0) } else { 0.0 })
    }
}

impl Validate for PlayabilityParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.find_ball_failures, 1, 100);
        crate::check_range!(v, self.stand_up_failures, 1, 100);
        crate::check_range!(v, self.servo_errors, 1, 200);
        crate::check_range!(v, self.servo_window_s, 0.1, 600.0);
    }
}

/// What a role tells its judge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Observation {
    FindBallFailed,
    FindBallSucceeded,
    /// The ball is in view (any behavior): the camera works.
    BallSeen,
    /// One stand-up attempt failed; the robot is still down and StandUp carries on.
    StandUpFailed,
    /// StandUp succeeded: the robot stands again.
    StoodUp,
    ServoError,
}

#[derive(Debug, Clone)]
pub struct PlayabilityJudge {
    params: PlayabilityParams,
    find_ball_failures: u8,
    /// Failed stand-up attempts since the robot last stood.
    stand_up_failures: u8,
    servo_errors: VecDeque<Timestamp>,
    /// The reasons holding now, in the order they started.
    active: Vec<Unplayability>,
}

fn same_kind(a: Unplayability, b: Unplayability) -> bool {
    std::mem::discriminant(&a) == std::mem::discriminant(&b)
}

impl PlayabilityJudge {
    pub fn new(params: PlayabilityParams) -> Self {
        PlayabilityJudge {
            params,
            find_ball_failures: 0,
            stand_up_failures: 0,
            servo_errors: VecDeque::new(),
            active: Vec::new(),
        }
    }

    /// Whether the robot is judged unable to play, and why (the first reason).
    pub fn unplayable(&self) -> Option<Unplayability> {
        self.active.first().copied()
    }

    /// Takes in an observation; returns the detail to report upward when the judgement changed.
    pub fn observe(&mut self, observation: Observation, now: Timestamp) -> Option<Detail> {
        let before = self.unplayable();
        match observation {
            Observation::FindBallFailed => {
                self.find_ball_failures = self.find_ball_failures.saturating_add(1);
                if self.find_ball_failures >= self.params.find_ball_failures {
                    self.raise(Unplayability::BallNeverFound(self.find_ball_failures));
                }
            }
            Observation::FindBallSucceeded | Observation::BallSeen => {
                self.find_ball_failures = 0;
                self.clear(Unplayability::BallNeverFound(0));
            }
            Observation::StandUpFailed => {
                self.stand_up_failures = self.stand_up_failures.saturating_add(1);
                if self.stand_up_failures >= self.params.stand_up_failures {
                    self.raise(Unplayability::CannotStandUp(self.stand_up_failures));
                }
            }
            Observation::StoodUp => {
                self.stand_up_failures = 0;
                self.clear(Unplayability::CannotStandUp(0));
            }
            Observation::ServoError => {
                self.servo_errors.push_back(now);
                self.forget_old_servo_errors(now);
                let count = u8::try_from(self.servo_errors.len()).unwrap_or(u8::MAX);
                if count >= self.params.servo_errors {
                    self.raise(Unplayability::ServoErrors(count));
                }
            }
        }
        self.change(before)
    }

    /// Time passing: servo errors older than the window are forgotten, and with none left in
    /// the window the servo judgement clears.
    pub fn tick(&mut self, now: Timestamp) -> Option<Detail> {
        let before = self.unplayable();
        self.forget_old_servo_errors(now);
        if self.servo_errors.is_empty() {
            self.clear(Unplayability::ServoErrors(0));
        }
        self.change(before)
    }

    /// The operator brings the robot back: every reason and counter is cleared.
    pub fn reset(&mut self) -> Option<Detail> {
        let before = self.unplayable();
        *self = PlayabilityJudge::new(self.params.clone());
        self.change(before)
    }

    fn forget_old_servo_errors(&mut self, now: Timestamp) {
        let window = self.params.window();
        while self.servo_errors.front().is_some_and(|t| now.since(*t) >= window) {
            self.servo_errors.pop_front();
        }
    }

    fn raise(&mut self, reason: Unplayability) {
        match self.active.iter_mut().find(|r| same_kind(**r, reason)) {
            Some(existing) => *existing = reason,
            None => self.active.push(reason),
        }
    }

    fn clear(&mut self, kind: Unplayability) {
        self.active.retain(|r| !same_kind(*r, kind));
    }

    fn change(&self, before: Option<Unplayability>) -> Option<Detail> {
        match (before, self.unplayable()) {
            (None, Some(reason)) => Some(Detail::Unplayable(reason)),
            (Some(_), None) => Some(Detail::PlayableAgain),
            _ => None,
        }
    }
}

/// The judge of one robot, shared by every role its strategy starts: the judgement and its
/// counters survive role switches (the Benched role keeps watching for the condition to clear).
/// Scenarios are `Send`, hence the `Arc<Mutex<_>>`; on one arbiter it is never contended.
#[derive(Debug, Clone)]
pub struct JudgeHandle {
    inner: Arc<Mutex<(PlayabilityJudge, Option<Timestamp>)>>,
}

impl JudgeHandle {
    pub fn new(params: PlayabilityParams) -> Self {
        JudgeHandle { inner: Arc::new(Mutex::new((PlayabilityJudge::new(params), None))) }
    }

    fn lock(&self) -> MutexGuard<'_, (PlayabilityJudge, Option<Timestamp>)> {
        self.inner.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    pub fn observe(&self, observation: Observation, now: Timestamp) -> Option<Detail> {
        self.lock().0.observe(observation, now)
    }

    pub fn tick(&self, now: Timestamp) -> Option<Detail> {
        self.lock().0.tick(now)
    }

    /// The robot's own latest ball sighting: a sighting newer than the last one seen here is
    /// [`Observation::BallSeen`].
    pub fn sighting(&self, seen_at: Option<Timestamp>, now: Timestamp) -> Option<Detail> {
        let mut inner = self.lock();
        match seen_at {
            Some(seen) if inner.1.map_or(true, |last| seen > last) => {
                inner.1 = Some(seen);
                inner.0.observe(Observation::BallSeen, now)
            }
            _ => None,
        }
    }

    pub fn reset(&self) -> Option<Detail> {
        self.lock().0.reset()
    }

    pub fn unplayable(&self) -> Option<Unplayability> {
        self.lock().0.unplayable()
    }
}
