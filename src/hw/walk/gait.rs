//! The omnidirectional gait (R-MOT-3/4/8): foot trajectories from the filtered {f, s, r}.
//!
//! The gait is a sequence of steps; in each step one foot swings and the other supports the
//! body. At the start of a step the step's displacement is latched from the filtered speed
//! (`speed × step duration`): the swing foot travels from where it lifted off to `+d/2` of its
//! stance position, the support foot slides from where it is to `−d/2`, so the body moves by `d`
//! per step and every trajectory is continuous when the speed changes (R-MOT-3: a new speed
//! takes effect within one step, and the walk is never restarted by a new command).
//!
//! * stop: the speed goes to its stop value 0; the next step brings both feet back under the
//!   hips, then the gait stands (R-MOT-4 "the gait settles");
//! * dynamic kick (R-MOT-8): the next swing of the kicking foot is a fast step whose foot is
//!   thrown forwards at mid-swing and pulled back;
//! * ortho-dribble (R-MOT-8): walking sideways with the leading foot ahead of the other.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::config::GaitParameters;
use super::filter::WalkSpeed;
use super::kinematics::FootTarget;
use crate::vocabulary::body::Side;

/// A foot's offset from its stance position (under its hip), in the body frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct FootOffset {
    x: f64,
    y: f64,
    yaw: f64,
}

impl FootOffset {
    fn lerp(self, to: FootOffset, s: f64) -> FootOffset {
        FootOffset {
            x: self.x + (to.x - self.x) * s,
            y: self.y + (to.y - self.y) * s,
            yaw: self.yaw + (to.yaw - self.yaw) * s,
        }
    }
    fn size(self) -> f64 {
        self.x.abs().max(self.y.abs()).max(self.yaw.abs())
    }
}

/// The body displacement the gait intends in one cycle, in the body frame at the cycle's start
/// (metres forwards / left, radians counter-clockwise). The simulator moves the robot by this.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Odometry {
    pub forward: f64,
    pub left: f64,
    pub turn: f64,
}

/// Where the gait is: which step, how far into it, which foot swings.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct GaitPhase {
    /// Steps completed since the walk started.
    pub step: u64,
    /// Progress within the current step, 0 ..= 1.
    pub progress: f64,
    pub swing: Side,
}

/// What one gait cycle produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaitOutput {
    /// Sole targets in each leg's hip frame.
    pub left: FootTarget,
    pub right: FootTarget,
    pub odometry: Odometry,
    /// The walk settled to a stand in this cycle.
    pub stopped: bool,
    /// A dynamic kick ended in this cycle.
    pub kick_finished: Option<Side>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Standing,
    Walking,
    /// Walking with the speed at its stop value until the feet are back under the hips.
    Stopping,
}

/// The step being executed.
#[derive(Debug, Clone, Copy)]
struct Step {
    swing: Side,
    duration: f64,
    elapsed: f64,
    swing_from: FootOffset,
    swing_to: FootOffset,
    support_from: FootOffset,
    support_to: FootOffset,
    kick: bool,
}

/// The gait generator of one robot.
#[derive(Debug, Clone)]
pub struct Gait {
    mode: Mode,
    step: Step,
    steps_done: u64,
    left: FootOffset,
    right: FootOffset,
    kick_requested: Option<Side>,
    /// Stop again after a kick that was started from a stand.
    stop_after_kick: bool,
    ortho: Option<Side>,
}

impl Default for Gait {
    fn default() -> Self {
        Gait::new()
    }
}

impl Gait {
    pub fn new() -> Self {
        let zero = FootOffset::default();
        Gait {
            mode: Mode::Standing,
            step: Step {
                swing: Side::Left,
                duration: 1.0,
                elapsed: 0.0,
                swing_from: zero,
                swing_to: zero,
                support_from: zero,
                support_to: zero,
                kick: false,
            },
            steps_done: 0,
            left: zero,
            right: zero,
            kick_requested: None,
            stop_after_kick: false,
            ortho: None,
        }
    }

    /// True while the feet are stepping (walking or settling after a stop).
    pub fn is_walking(&self) -> bool {
        self.mode != Mode::Standing
    }

    /// True while the walk is settling after a stop.
    pub fn is_stopping(&self) -> bool {
        self.mode == Mode::Stopping
    }

    pub fn phase(&self) -> Option<GaitPhase> {
        match self.mode {
            Mode::Standing => None,
            _ => Some(GaitPhase {
                step: self.steps_done,
                progress: (self.step.elapsed / self.step.duration).clamp(0.0, 1.0),
                swing: self.step.swing,
            }),
        }
    }

    /// Starts walking; a walk already running goes on where it is (R-MOT-4: start does not
    /// restart), a settling walk walks on.
    pub fn start(&mut self, gait: &GaitParameters, speed: WalkSpeed) {
        match self.mode {
            Mode::Walking => {}
            Mode::Stopping => self.mode = Mode::Walking,
            Mode::Standing => {
                self.mode = Mode::Walking;
                self.steps_done = 0;
                // Lead with the foot on the side the robot goes to, so the first step opens the stance.
                let swing = if speed.sideways < 0.0 || speed.rotation < 0.0 { Side::Right } else { Side::Left };
                self.begin_step(gait, swing, speed);
            }
        }
        self.stop_after_kick = false;
    }

    /// The speed goes to its stop value; the feet settle under the hips within one step.
    pub fn stop(&mut self) {
        if self.mode == Mode::Walking {
            self.mode = Mode::Stopping;
        }
        self.ortho = None;
    }

    /// Abandons the gait at once (a static motion or a fall takes over the legs).
    pub fn halt(&mut self) {
        *self = Gait::new();
    }

    /// A dynamic kick with `side` at that foot's next swing; from a stand the robot kicks at
    /// once and stands again after the kick.
    pub fn request_kick(&mut self, gait: &GaitParameters, side: Side) {
        self.kick_requested = Some(side);
        if self.mode == Mode::Stopping {
            self.mode = Mode::Walking;
            self.stop_after_kick = true;
        }
        if self.mode == Mode::Standing {
            self.mode = Mode::Walking;
            self.steps_done = 0;
            self.begin_step(gait, side, WalkSpeed::ZERO);
            self.stop_after_kick = true;
        }
    }

    /// Ortho-dribble towards `side` (None ends it).
    pub fn set_ortho(&mut self, side: Option<Side>) {
        self.ortho = side;
    }

    pub fn ortho(&self) -> Option<Side> {
        self.ortho
    }

    /// One cycle of `dt` seconds at the filtered `speed`.
    pub fn cycle(&mut self, gait: &GaitParameters, speed: WalkSpeed, dt: f64) -> GaitOutput {
        let mut output = GaitOutput {
            left: FootTarget::default(),
            right: FootTarget::default(),
            odometry: Odometry::default(),
            stopped: false,
            kick_finished: None,
        };
        let mut sway = 0.0;
        let mut lift = 0.0;
        let mut kick_throw = 0.0;
        if self.mode != Mode::Standing {
            let before = self.support();
            self.step.elapsed += dt.max(0.0);
            if self.step.elapsed >= self.step.duration {
                self.place(1.0);
                self.account(before, &mut output.odometry);
                self.finish_step(gait, speed, &mut output);
            } else {
                let s = self.step.elapsed / self.step.duration;
                self.place(s);
                self.account(before, &mut output.odometry);
            }
            if self.mode != Mode::Standing {
                let s = (self.step.elapsed / self.step.duration).clamp(0.0, 1.0);
                let support_sign = match self.step.swing {
                    Side::Left => -1.0,
                    Side::Right => 1.0,
                };
                sway = support_sign * gait.sway * (PI * s).sin();
                lift = gait.step_height * (PI * s).sin();
                if self.step.kick {
                    kick_throw = gait.kick_reach * (PI * s).sin().powi(2);
                }
            }
        }
        let swing = self.step.swing;
        let walking = self.mode != Mode::Standing;
        let target = |offset: FootOffset, side: Side| {
            let outward = match side {
                Side::Left => gait.foot_spread,
                Side::Right => -gait.foot_spread,
            };
            let swinging = walking && side == swing;
            let z = -gait.walk_height + if swinging { lift } else { 0.0 };
            let x = offset.x + if swinging { kick_throw } else { 0.0 };
            FootTarget { position: Vector3::new(x, outward + offset.y - sway, z), yaw: offset.yaw }
        };
        output.left = target(self.left, Side::Left);
        output.right = target(self.right, Side::Right);
        output
    }

    fn support(&self) -> FootOffset {
        match self.step.swing {
            Side::Left => self.right,
            Side::Right => self.left,
        }
    }

    /// Puts both feet where the step is at progress `s`.
    fn place(&mut self, s: f64) {
        let smooth = (1.0 - (PI * s).cos()) / 2.0;
        let swing = self.step.swing_from.lerp(self.step.swing_to, smooth);
        let support = self.step.support_from.lerp(self.step.support_to, s);
        match self.step.swing {
            Side::Left => {
                self.left = swing;
                self.right = support;
            }
            Side::Right => {
                self.right = swing;
                self.left = support;
            }
        }
    }

    /// The body moves opposite to its support foot.
    fn account(&self, before: FootOffset, odometry: &mut Odometry) {
        let after = self.support();
        odometry.forward += before.x - after.x;
        odometry.left += before.y - after.y;
        odometry.turn += before.yaw - after.yaw;
    }

    fn finish_step(&mut self, gait: &GaitParameters, speed: WalkSpeed, output: &mut GaitOutput) {
        let overshoot = self.step.elapsed - self.step.duration;
        self.steps_done += 1;
        if self.step.kick {
            output.kick_finished = Some(self.step.swing);
            if self.stop_after_kick {
                self.stop_after_kick = false;
                self.mode = Mode::Stopping;
            }
        }
        let next = match self.step.swing {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        };
        let speed = if self.mode == Mode::Stopping { WalkSpeed::ZERO } else { speed };
        let settled = self.left.size() <= gait.settle_tolerance && self.right.size() <= gait.settle_tolerance;
        if self.mode == Mode::Stopping && settled {
            self.mode = Mode::Standing;
            self.left = FootOffset::default();
            self.right = FootOffset::default();
            self.step.elapsed = 0.0;
            output.stopped = true;
            return;
        }
        self.begin_step(gait, next, speed);
        self.step.elapsed = overshoot.min(self.step.duration * 0.5);
    }

    fn begin_step(&mut self, gait: &GaitParameters, swing: Side, speed: WalkSpeed) {
        let kick = self.kick_requested == Some(swing) && self.mode == Mode::Walking;
        if kick {
            self.kick_requested = None;
        }
        let duration = if kick { gait.kick_step_duration_s } else { gait.step_duration_s };
        let speed = match self.ortho {
            Some(side) if self.mode == Mode::Walking => WalkSpeed {
                forward: 0.0,
                sideways: match side {
                    Side::Left => gait.ortho_sideways_speed,
                    Side::Right => -gait.ortho_sideways_speed,
                },
                rotation: 0.0,
            },
            _ => speed,
        };
        let d = FootOffset {
            x: speed.forward * gait.step_duration_s,
            y: speed.sideways * gait.step_duration_s,
            yaw: speed.rotation * gait.step_duration_s,
        };
        // Ortho-dribble: the leading foot (towards the dribble side) ahead of the other.
        let stagger = |side: Side| match self.ortho {
            Some(lead) if self.mode == Mode::Walking => {
                if lead == side {
                    gait.ortho_stagger / 2.0
                } else {
                    -gait.ortho_stagger / 2.0
                }
            }
            _ => 0.0,
        };
        let support_side = match swing {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        };
        let half = |sign: f64, side: Side| FootOffset {
            x: sign * d.x / 2.0 + stagger(side),
            y: sign * d.y / 2.0,
            yaw: sign * d.yaw / 2.0,
        };
        let (swing_from, support_from) = match swing {
            Side::Left => (self.left, self.right),
            Side::Right => (self.right, self.left),
        };
        self.step = Step {
            swing,
            duration,
            elapsed: 0.0,
            swing_from,
            swing_to: half(1.0, swing),
            support_from,
            support_to: half(-1.0, support_side),
            kick,
        };
    }
}
