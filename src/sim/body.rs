//! One robot's body in the world: its hardware layer (engine + emulated servos) stepped cycle by
//! cycle, moved on the floor by what the servos actually did, and the physics fed back.
//!
//! * **Moving**: the support foot (the lower sole) is held to the floor; the body moves by the
//!   opposite of that foot's displacement in the body frame between two cycles (forward
//!   kinematics of the legs' present positions), plus slip noise. The walk's intended
//!   odometry is only compared with it ([`SimBody::odometry_error`]).
//! * **Posture** ([`Posture`]): standing, falling (the weight shifts to toes or heels, the tilt
//!   grows), lying (feet unloaded; a prone robot's arms are blocked by the floor), powered off.
//! * **Stand-up**: a stand-up motion succeeds only if it is the one for the pose, with
//!   `physics.stand_up_success_probability`; a wrong one leaves the robot down and is a hazard.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::config::PhysicsConfig;
use super::field::AbsolutePose;
use super::hardware::{FootPoint, HardwareState, SimulatedHardware};
use super::sensors::{BodyLoad, SensorModel};
use crate::hw::walk::fall::Tilt;
use crate::vocabulary::body::{BodyCommand, BodyEvent, BodyPort, LyingPose, StaticMotion};
use crate::world::hypot::hypot;

/// How the body is on the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Posture {
    Standing,
    /// Falling over towards `pose`; lands after `remaining` seconds.
    Falling {
        pose: LyingPose,
        remaining: f64,
    },
    /// Lying; `since` seconds so far; `stand_up` is the outcome drawn when a stand-up motion
    /// started (Some(true): it will bring the robot up when it ends).
    Lying {
        pose: LyingPose,
        since: f64,
        stand_up: Option<bool>,
    },
    /// Powered off (killed): lies limp.
    Off,
}

/// Why a robot fell (for the log).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FallCause {
    Push,
    Collision,
    UnstableWalk,
    PowerOff,
}

/// Body events for the world: what changed physically this cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Physical {
    Landed(LyingPose),
    StoodUp,
    /// A stand-up motion not matching the pose was played (hardware hazard).
    WrongStandUp {
        pose: LyingPose,
        motion: StaticMotion,
    },
    StandUpFailed,
    RolledOver(LyingPose),
}

/// The commands the Motion level queued through the [`BodyPort`], drained by the world.
#[derive(Clone, Default)]
pub struct CommandQueue(Rc<RefCell<VecDeque<BodyCommand>>>);

impl CommandQueue {
    pub fn drain(&self) -> Vec<BodyCommand> {
        self.0.borrow_mut().drain(..).collect()
    }
    pub fn is_empty(&self) -> bool {
        self.0.borrow().is_empty()
    }
}

/// The world's body port for a robot's Motion level.
pub struct SimBodyPort(pub CommandQueue);

impl BodyPort for SimBodyPort {
    fn command(&mut self, command: BodyCommand) {
        (self.0).0.borrow_mut().push_back(command);
    }
}

/// One robot's body.
pub struct SimBody {
    pub hardware: Box<dyn SimulatedHardware>,
    pub commands: CommandQueue,
    pub pose: AbsolutePose,
    pub posture: Posture,
    /// Velocity (m/s, absolute), smoothed over about a step (the sway within a step averaged out).
    pub velocity: (f64, f64),
    pub state: HardwareState,
    previous: Option<(FootPoint, FootPoint)>,
    pub weight: f64,
    /// The odometry cross-check: the walk's intended displacement against the actual one, summed
    /// per one-second window as |intended − actual| (m) and |intended − actual turn| (rad).
    pub odometry_error: (f64, f64),
    /// The current window: actual (dx, dy, turn), intended (dx, dy, turn), seconds.
    window: [f64; 7],
    /// Accumulated actual path length (m).
    pub distance_walked: f64,
    /// Accumulated intended path length (m), the walk's own odometry.
    pub distance_intended: f64,
    /// What the robot's sensor devices read of this body (written into its devices).
    pub sensors: Option<SensorModel>,
    /// Events of the last cycle (hardware → Motion level).
    pub events: Vec<BodyEvent>,
    arms_blocked: (bool, bool),
    foot_advance: (f64, f64),
}

impl SimBody {
    pub fn new(hardware: Box<dyn SimulatedHardware>, pose: AbsolutePose, weight: f64) -> SimBody {
        SimBody {
            hardware,
            commands: CommandQueue::default(),
            pose,
            posture: Posture::Standing,
            velocity: (0.0, 0.0),
            state: HardwareState::default(),
            previous: None,
            weight,
            odometry_error: (0.0, 0.0),
            window: [0.0; 7],
            distance_walked: 0.0,
            distance_intended: 0.0,
            sensors: None,
            events: Vec::new(),
            arms_blocked: (false, false),
            foot_advance: (0.0, 0.0),
        }
    }

    /// A port for the Motion level that queues into this body.
    pub fn port(&self) -> SimBodyPort {
        SimBodyPort(self.commands.clone())
    }

    /// How far the foot moved forwards (body frame) in the last cycle.
    pub fn foot_advance(&self, side: crate::vocabulary::body::Side) -> f64 {
        match side {
            crate::vocabulary::body::Side::Left => self.foot_advance.0,
            crate::vocabulary::body::Side::Right => self.foot_advance.1,
        }
    }

    pub fn standing(&self) -> bool {
        self.posture == Posture::Standing
    }

    pub fn down(&self) -> bool {
        !self.standing()
    }

    /// Starts a fall towards a landing pose drawn from the configured weights.
    pub fn fall(&mut self, physics: &PhysicsConfig, rng: &mut ChaCha8Rng) -> bool {
        let draw = rng.gen::<f64>() * (physics.landing_prone + physics.landing_supine + physics.landing_side);
        if self.posture != Posture::Standing {
            return false;
        }
        let pose = if draw < physics.landing_prone {
            LyingPose::Prone
        } else if draw < physics.landing_prone + physics.landing_supine {
            LyingPose::Supine
        } else {
            LyingPose::Side
        };
        self.posture = Posture::Falling { pose, remaining: 0.3 };
        true
    }

    /// A fall just started by a push towards absolute heading `direction` at `speed` (m/s):
    /// the robot falls the way it is pushed — prone when pushed from behind (along its heading),
    /// supine from the front, on its side from either side — and is moved that way by the
    /// distance it slides while falling, slowing evenly to rest as it lands (speed × remaining
    /// fall time / 2, applied at once). No effect unless falling.
    pub fn pushed_towards(&mut self, direction: f64, speed: f64) {
        let Posture::Falling { remaining, .. } = self.posture else { return };
        let relative = crate::world::geometry::normalize_angle(direction - self.pose.heading);
        // match table: where the push comes from (relative to the heading) → the lying pose.
        let pose = match relative.abs() {
            a if a <= std::f64::consts::FRAC_PI_4 => LyingPose::Prone,
            a if a >= 3.0 * std::f64::consts::FRAC_PI_4 => LyingPose::Supine,
            _ => LyingPose::Side,
        };
        self.posture = Posture::Falling { pose, remaining };
        if speed.is_finite() && direction.is_finite() {
            let slide = speed.max(0.0) * remaining / 2.0;
            self.pose.position.x += slide * direction.cos();
            self.pose.position.y += slide * direction.sin();
        }
    }

    pub fn power(&mut self, on: bool) {
        self.hardware.set_powered(on);
        match (on, self.posture) {
            (false, _) => self.posture = Posture::Off,
            (true, Posture::Off) => {
                self.posture = Posture::Lying { pose: LyingPose::Prone, since: 0.0, stand_up: None };
            }
            _ => {}
        }
    }

    /// The physical load and tilt of the body now, for its sensor devices.
    pub fn load(&self) -> BodyLoad {
        let w = self.weight;
        match self.posture {
            Posture::Standing => {
                let (l, r) = (self.state.left_foot.z, self.state.right_foot.z);
                // The lower sole carries the weight; within 5 mm both share it.
                let share_left = (0.5 + (r - l) / 0.01).clamp(0.0, 1.0);
                BodyLoad { feet: [w * share_left, w * (1.0 - share_left)], toes: 0.5, tilt: Tilt::default(), weight: w }
            }
            Posture::Falling { pose, remaining } => {
                let lean = (0.3 - remaining).max(0.0) / 0.3 * 1.2;
                let (toes, tilt) = match pose {
                    LyingPose::Prone => (0.95, Tilt { pitch: lean, roll: 0.0 }),
                    LyingPose::Supine => (0.05, Tilt { pitch: -lean, roll: 0.0 }),
                    LyingPose::Side => (0.5, Tilt { pitch: 0.0, roll: lean }),
                };
                let on_feet = w * (remaining / 0.3).clamp(0.0, 1.0);
                BodyLoad { feet: [on_feet / 2.0, on_feet / 2.0], toes, tilt, weight: w }
            }
            Posture::Lying { pose, .. } => BodyLoad { feet: [0.0; 2], toes: 0.5, tilt: lying_tilt(pose), weight: w },
            Posture::Off => BodyLoad { feet: [0.0; 2], toes: 0.5, tilt: lying_tilt(LyingPose::Prone), weight: w },
        }
    }

    /// One body cycle: commands in, hardware cycle, floor contact, posture. Returns the
    /// physical changes (the hardware's own events are in `self.events`).
    pub fn cycle(&mut self, dt: f64, physics: &PhysicsConfig, rng: &mut ChaCha8Rng, out: &mut Vec<Physical>) {
        for command in self.commands.drain() {
            self.hardware.command(command);
        }
        let load = self.load();
        if let Some(model) = self.sensors.as_mut() {
            let readings = model.read(&load, dt);
            self.hardware.feel(&readings);
        }
        self.events.clear();
        self.state = self.hardware.cycle(dt, &mut self.events);
        // Slip draws are made every cycle, whatever the posture (fixed draw order).
        let slip = (rng.sample::<f64, _>(rand_distr::StandardNormal), rng.sample::<f64, _>(rand_distr::StandardNormal));
        let slip_turn: f64 = rng.sample(rand_distr::StandardNormal);
        let feet = (self.state.left_foot, self.state.right_foot);
        let previous = self.previous.replace(feet);
        self.foot_advance = previous.map_or((0.0, 0.0), |(l, r)| (feet.0.x - l.x, feet.1.x - r.x));
        let moving = self.posture == Posture::Standing;
        if !moving {
            self.velocity = (0.0, 0.0);
        }
        match self.posture {
            Posture::Standing => {
                if let Some(before) = previous {
                    self.step_on_support(before, feet, dt, physics, (slip.0, slip.1, slip_turn));
                }
            }
            Posture::Falling { pose, remaining } => {
                let remaining = remaining - dt;
                self.posture = if remaining <= 0.0 {
                    out.push(Physical::Landed(pose));
                    Posture::Lying { pose, since: 0.0, stand_up: None }
                } else {
                    Posture::Falling { pose, remaining }
                };
            }
            Posture::Lying { pose, since, stand_up } => self.lying(pose, since + dt, stand_up, physics, rng, out),
            Posture::Off => {}
        }
        self.update_arms();
    }

    fn lying(
        &mut self,
        pose: LyingPose,
        since: f64,
        mut stand_up: Option<bool>,
        physics: &PhysicsConfig,
        rng: &mut ChaCha8Rng,
        out: &mut Vec<Physical>,
    ) {
        let draw = rng.gen::<f64>();
        let motion = self.state.playing;
        // A stand-up motion starts: decide its outcome once.
        if let (None, Some(m @ (StaticMotion::StandUpFromProne | StaticMotion::StandUpFromSupine))) = (stand_up, motion)
        {
            let right = matches!(
                (pose, m),
                (LyingPose::Prone, StaticMotion::StandUpFromProne)
                    | (LyingPose::Supine, StaticMotion::StandUpFromSupine)
            );
            if !right {
                out.push(Physical::WrongStandUp { pose, motion: m });
            }
            stand_up = Some(right && draw < physics.stand_up_success_probability);
        }
        let finished = self.events.iter().any(|e| {
            matches!(e, BodyEvent::MotionFinished(StaticMotion::StandUpFromProne | StaticMotion::StandUpFromSupine))
        });
        if finished {
            if stand_up == Some(true) {
                self.posture = Posture::Standing;
                self.previous = None;
                out.push(Physical::StoodUp);
                return;
            }
            out.push(Physical::StandUpFailed);
            stand_up = None;
        }
        let (pose, since) = if pose == LyingPose::Side && since >= physics.side_roll_s && stand_up.is_none() {
            let rolled = if draw < 0.5 { LyingPose::Prone } else { LyingPose::Supine };
            out.push(Physical::RolledOver(rolled));
            (rolled, 0.0)
        } else {
            (pose, since)
        };
        self.posture = Posture::Lying { pose, since, stand_up };
    }

    /// The floor blocks the arms of a robot lying on its front (both) or side (the lower one).
    fn update_arms(&mut self) {
        let blocked = match self.posture {
            Posture::Lying { pose: LyingPose::Prone, .. } => (true, true),
            Posture::Lying { pose: LyingPose::Side, .. } => (false, true),
            _ => (false, false),
        };
        if blocked != self.arms_blocked {
            self.arms_blocked = blocked;
            self.hardware.set_arms_blocked(blocked.0, blocked.1);
        }
    }

    /// Holds the support foot to the floor and moves the body by what the legs did.
    fn step_on_support(
        &mut self,
        before: (FootPoint, FootPoint),
        now: (FootPoint, FootPoint),
        dt: f64,
        physics: &PhysicsConfig,
        slip: (f64, f64, f64),
    ) {
        // Support: the lower sole now.
        let (was, is) = if now.0.z <= now.1.z { (before.0, now.0) } else { (before.1, now.1) };
        // The support foot stays put in the world: the body turned by −Δyaw of the foot and
        // moved so that the foot's position is unchanged.
        let turn = -(is.yaw - was.yaw);
        let (sin, cos) = turn.sin_cos();
        // Foot now in the body frame of the cycle start: rotate by the turn.
        let rotated = (cos * is.x - sin * is.y, sin * is.x + cos * is.y);
        let mut forward = was.x - rotated.0;
        let mut left = was.y - rotated.1;
        let step = hypot(forward, left);
        forward += physics.slip_translation * step * slip.0;
        left += physics.slip_translation * step * slip.1;
        let turn = turn + physics.slip_rotation * turn.abs() * slip.2;
        let intended = self.state.intended;
        self.distance_intended += hypot(intended.forward, intended.left);
        let (sin, cos) = self.pose.heading.sin_cos();
        let w = &mut self.window;
        w[0] += cos * forward - sin * left;
        w[1] += sin * forward + cos * left;
        w[2] += turn;
        w[3] += cos * intended.forward - sin * intended.left;
        w[4] += sin * intended.forward + cos * intended.left;
        w[5] += intended.turn;
        w[6] += dt;
        if w[6] >= 1.0 {
            self.odometry_error.0 += hypot(w[0] - w[3], w[1] - w[4]);
            self.odometry_error.1 += (w[2] - w[5]).abs();
            *w = [0.0; 7];
        }
        let start = self.pose.position;
        self.pose.position = self.pose.body_to_absolute(forward, left);
        self.pose.heading = crate::world::geometry::normalize_angle(self.pose.heading + turn);
        let (dx, dy) = (self.pose.position.x - start.x, self.pose.position.y - start.y);
        self.distance_walked += hypot(dx, dy);
        if dt > 0.0 {
            let alpha = (dt / physics.velocity_smoothing_s).min(1.0);
            self.velocity = (
                self.velocity.0 + alpha * (dx / dt - self.velocity.0),
                self.velocity.1 + alpha * (dy / dt - self.velocity.1),
            );
        }
    }
}

fn lying_tilt(pose: LyingPose) -> Tilt {
    match pose {
        LyingPose::Prone => Tilt { pitch: 1.5, roll: 0.0 },
        LyingPose::Supine => Tilt { pitch: -1.5, roll: 0.0 },
        LyingPose::Side => Tilt { pitch: 0.0, roll: 1.5 },
    }
}
