//! FindBall (R-BEH-1, seed §4.1.1, fig. 4.2): from a fixed position, look at the current
//! image; a seen ball is centred (centerBall) and the behavior ends Success. Otherwise one head
//! scan pattern is run exactly once, one image per step; still no ball: Failure.
//!
//! * 2009 (~180° lens): a horizontal scan;
//! * 2008 (80° lens): a 2-D square-wave scan — pan columns, the tilt toggling between the
//!   near and far levels, one image per change of amplitude.
//!
//! The step sizes come from the opening angle: step = fov · (1 − overlap).
//!
//! | state | percept frame | next |
//! |---|---|---|
//! | any | Fallen from the motion level | Done(Fallen) |
//! | any | ball seen, centred (or at the head limit, or `center_frames_max` spent) | Done(Success) |
//! | any | ball seen, not centred | centre it (centerBall) |
//! | centring | ball gone | resume the scan at its current step |
//! | scanning | no ball, head not yet at the step and frames left | wait |
//! | scanning | no ball, this step's image taken, steps left | next step |
//! | scanning | no ball, last step's image taken | Done(Failure, BallLost) |

use super::helpers::drive::{fallen, Legs};
use super::helpers::head_control::{at_limit, center_ball, centred};
use super::params::{BehaviorParams, HeadParams, LensAngles};
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::robot::Generation;
use crate::vocabulary::status::{Detail, Report, Status};
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Scanning,
    Centring,
}

pub struct FindBall {
    state: State,
    steps: Vec<(f64, f64)>,
    step: usize,
    frames_at_step: u32,
    centre_frames: u32,
    legs: Legs,
}

impl FindBall {
    pub fn new() -> Self {
        FindBall {
            state: State::Scanning,
            steps: Vec::new(),
            step: 0,
            frames_at_step: 0,
            centre_frames: 0,
            legs: Legs::Unknown,
        }
    }

    fn command_step(&mut self, ctx: &Ctx<Behavior>) {
        if let Some(&(pan, tilt)) = self.steps.get(self.step) {
            ctx.motion().head(pan, tilt);
        }
        self.frames_at_step = 0;
    }

    fn frame(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let lens = params.camera.lens(ctx.me().generation);
        let (ball, sensors) = {
            let world = ctx.world();
            (world.percepts.ball, world.sensors)
        };
        if let Some(ball) = ball {
            self.state = State::Centring;
            if centred(ball.image, &params.head)
                || at_limit(sensors.head_pan, ball.image, &params.head)
                || self.centre_frames >= params.find_ball.center_frames_max
            {
                return Progress::Done(Report::new(Status::Success));
            }
            self.centre_frames += 1;
            let (pan, tilt) = center_ball(sensors.head_pan, sensors.head_tilt, ball.image, lens, &params.head);
            ctx.motion().head(pan, tilt);
            return Progress::Running;
        }
        match self.state {
            State::Centring => {
                self.state = State::Scanning;
                self.command_step(ctx);
                Progress::Running
            }
            State::Scanning => {
                self.frames_at_step += 1;
                let Some(&(pan, tilt)) = self.steps.get(self.step) else {
                    return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
                };
                let tolerance = ctx.params().motion.head_tolerance_rad;
                let arrived =
                    (sensors.head_pan - pan).abs() <= tolerance && (sensors.head_tilt - tilt).abs() <= tolerance;
                if !arrived && self.frames_at_step < params.find_ball.settle_frames_max {
                    return Progress::Running;
                }
                // This frame is the step's image, and it shows no ball.
                self.step += 1;
                if self.step >= self.steps.len() {
                    return Progress::Done(Report::with(Status::Failure, Detail::BallLost));
                }
                self.command_step(ctx);
                Progress::Running
            }
        }
    }
}

impl Default for FindBall {
    fn default() -> Self {
        Self::new()
    }
}

/// The pan columns of a scan: evenly spaced over ±max_pan, at most `step` apart, starting at
/// the side nearer the current pan.
fn columns(step: f64, head: &HeadParams, current_pan: f64) -> Vec<f64> {
    let span = 2.0 * head.max_pan;
    let n = if span <= 1e-9 { 1 } else { (span / step.max(1e-3)).ceil() as usize + 1 };
    let mut pans: Vec<f64> =
        (0..n).map(|i| if n == 1 { 0.0 } else { -head.max_pan + span * i as f64 / (n - 1) as f64 }).collect();
    if current_pan > 0.0 {
        pans.reverse();
    }
    pans
}

/// The scan pattern (pan, tilt) of a generation (R-BEH-1).
pub fn scan_pattern(generation: Generation, params: &BehaviorParams, current_pan: f64) -> Vec<(f64, f64)> {
    let lens: LensAngles = params.camera.lens(generation);
    let scan = &params.find_ball;
    let pans = columns(lens.fov_horizontal * (1.0 - scan.overlap), &params.head, current_pan);
    match generation {
        Generation::Gen2009 | Generation::Gen2010 => pans.into_iter().map(|pan| (pan, scan.scan_tilt_2009)).collect(),
        Generation::Gen2008 => {
            // Tilt levels from near to far, at most one vertical step apart.
            let (near, far) = (scan.scan_tilt_near_2008, scan.scan_tilt_far_2008);
            let step = lens.fov_vertical * (1.0 - scan.overlap);
            let levels = ((near - far).abs() / step.max(1e-3)).ceil() as usize + 1;
            let tilts: Vec<f64> = (0..levels)
                .map(|i| if levels == 1 { near } else { near + (far - near) * i as f64 / (levels - 1) as f64 })
                .collect();
            // Square wave: each column runs the tilts in the direction the previous one ended.
            let mut pattern = Vec::new();
            for (i, pan) in pans.into_iter().enumerate() {
                let column: Vec<f64> = if i % 2 == 0 { tilts.clone() } else { tilts.iter().rev().copied().collect() };
                pattern.extend(column.into_iter().map(|tilt| (pan, tilt)));
            }
            pattern
        }
    }
}

impl Scenario<Behavior> for FindBall {
    fn id(&self) -> BehaviorId {
        BehaviorId::FindBall
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started => {
                // The scan runs from a fixed position.
                self.legs.stand(ctx);
                let pan = ctx.world().sensors.head_pan;
                self.steps = scan_pattern(ctx.me().generation, &ctx.params().behavior, pan);
                self.step = 0;
                if ctx.world().percepts.ball.is_some() {
                    self.frame(ctx)
                } else {
                    self.command_step(ctx);
                    Progress::Running
                }
            }
            Trigger::Percepts => self.frame(ctx),
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.find_ball]`, documented in `configs/defaults/planning.toml`.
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

impl Validate for FindBallParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.overlap, 0.0, 0.9);
        crate::check_range!(v, self.settle_frames_max, 1, 100);
        crate::check_range!(v, self.center_frames_max, 1, 100);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_2009_scan_is_horizontal_and_the_2008_scan_a_square_wave() {
        let params = BehaviorParams::default();
        let wide = scan_pattern(Generation::Gen2009, &params, 0.0);
        assert!(wide.len() >= 2);
        assert!(wide.iter().all(|&(_, tilt)| tilt == params.find_ball.scan_tilt_2009));
        let narrow = scan_pattern(Generation::Gen2008, &params, 0.0);
        assert!(narrow.len() > wide.len());
        // Every step changes exactly one of pan and tilt (one image per change of amplitude).
        for pair in narrow.windows(2) {
            let pan_changed = pair[0].0 != pair[1].0;
            let tilt_changed = pair[0].1 != pair[1].1;
            assert!(pan_changed ^ tilt_changed, "{pair:?}");
        }
        // Neighbouring columns are at most one opening angle (less the overlap) apart.
        let step = params.camera.gen2008.fov_horizontal * (1.0 - params.find_ball.overlap);
        for pair in narrow.windows(2) {
            assert!((pair[0].0 - pair[1].0).abs() <= step + 1e-9);
        }
    }
}
