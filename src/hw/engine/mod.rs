//! The motion engine of one robot: walk (filter, gait, kinematics), static-motion player, head
//! and fall detection, behind [`MotionEngine::command`] and [`MotionEngine::cycle`].
//!
//! The same code runs on the real-time thread ([`crate::hw::realtime`], real time, serial bus)
//! and in the simulator (virtual time, [`crate::hw::bus::emulated::EmulatedChain`]); only the
//! driver differs. The engine reads no clock: time comes in as `dt`.
//!
//! One cycle: decide every servo's goal, then ONE bus transaction (a SYNC_WRITE of goal position
//! and speed to every servo, then a READ of present position / speed / load from each), then the
//! checks that need fresh positions (raise-arms test, standing check). Nothing is allocated in
//! [`MotionEngine::cycle`]; every buffer is sized in [`MotionEngine::new`].
//!
//! What a command does in each mode (R-MOT-1/4/5):
//!
//! | mode            | Walk / Kick / Ortho      | StopWalk   | PlayStatic        | Head     |
//! |-----------------|--------------------------|------------|-------------------|----------|
//! | Ready / Walking | start or change the walk | settle     | walk ends, plays  | at once  |
//! | Static motion   | deferred to its end      | deferred   | deferred          | at once unless the motion moves the head |
//! | Falling         | ignored                  | ignored    | ignored           | ignored  |
//! | Lying           | ignored (stand up first) | ignored    | plays             | at once  |
//!
//! `ShoulderStiffness` applies at once in every mode; `ControlledFall` starts a controlled fall
//! unless one is running or the robot lies.
//!
//! The parts, one concern each: this file holds the engine's state, the command table and the
//! cycle; `modes` the mode transitions, `legs` the legs and the head (kinematics, goals),
//! `checks` the post-motion checks, `bus_io` torque and the read-back, `report` what a
//! cycle reports.

mod bus_io;
mod checks;
mod legs;
mod modes;
mod report;

pub use report::{CycleReport, EventList, ServoReport};

use checks::Check;
use legs::LegServos;

use crate::hw::bus::{BusError, GoalCommand, ServoBus, ServoState, MAX_GOALS_PER_PACKET};
use crate::hw::config::HardwareConfig;
use crate::hw::dynamixel::BROADCAST_ID;
use crate::hw::motion::{BodyLayout, MotionLibrary, MotionPlayer, Offsets, PlayerProgress};
use crate::hw::sensors::SensorDrivers;
use crate::hw::servo::control_table::address;
use crate::hw::servo::model::{
    ceil_up, steps_per_second_to_speed_units, POSITION_RANGE_DEGREES, SPEED_MAX, TORQUE_MAX,
};
use crate::hw::servo::profile::BodyProfile;
use crate::hw::walk::fall::pose_of_tilt;
use crate::hw::walk::{
    forward, inverse, FallDetector, FootPose, FootTarget, Gait, GaitParameters, GaitPhase, HeadTarget, LegAngles,
    Odometry, WalkFilter, WalkSpeed,
};
use crate::vocabulary::body::{
    ArmTestResult, BodyCommand, BodyEvent, LyingPose, ServoFaultKind, ServoFaultReport, Side, StaticMotion, WalkRequest,
};
use crate::vocabulary::robot::Generation;
pub use report::SensorState;

/// The sensor inputs of a cycle, re-exported where the engine's callers look for them.
pub use crate::hw::walk::{BodyInputs, FeetPressure, FootPressure, Tilt};

/// Most servos a body may have (the SYNC_WRITE and the report are sized by it).
pub const MAX_SERVOS: usize = 32;
/// Most events one cycle can report.
pub const MAX_EVENTS: usize = 8;

/// A body the engine cannot drive.
#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    #[error("body profile {profile}: no servo `{servo}` (the {role} needs it)")]
    MissingServo { profile: u16, servo: String, role: &'static str },
    #[error("body profile {profile}: {count} servos, at most {max} supported")]
    TooManyServos { profile: u16, count: usize, max: usize },
    #[error("the motion library is for profile {found}, the body is {expected}")]
    WrongLibrary { expected: u16, found: u16 },
    #[error("the offsets cover {found} servos, the body has {expected}")]
    WrongOffsets { expected: usize, found: usize },
}

/// What the engine is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum EngineMode {
    /// Standing, no walk.
    Ready,
    /// Moving the legs into the walking stance before the first step.
    EnteringStance,
    Walking,
    /// Settling after `StopWalk`.
    Stopping,
    Static(StaticMotion),
    /// A controlled fall (R-MOT-5); `Fallen` follows.
    Falling(LyingPose),
    Lying(LyingPose),
}

/// One robot's motion engine.
pub struct MotionEngine {
    layout: BodyLayout,
    generation: Generation,
    gait_parameters: GaitParameters,
    config: HardwareConfig,
    motions: MotionLibrary,
    offsets: Offsets,
    legs: [LegServos; 2],
    head_servos: (Option<usize>, Option<usize>),
    arm_test_servos: (usize, usize),
    goals: Vec<GoalCommand>,
    present: Vec<ServoState>,
    present_positions: Vec<u16>,
    faults: Vec<Option<ServoFaultKind>>,
    torque: Vec<u16>,
    torque_sent: Vec<u16>,
    filter: WalkFilter,
    gait: Gait,
    head: HeadTarget,
    fall: FallDetector,
    /// The foot pressure modules and the IMU on the bus, read every cycle.
    sensors: SensorDrivers,
    /// What the sensors said this cycle (the feet from the ankle servos without foot modules).
    inputs: BodyInputs,
    player: MotionPlayer,
    mode: EngineMode,
    request: WalkRequest,
    pending: Option<BodyCommand>,
    check: Check,
    /// Pose the robot lay in before the running static motion, if it lay.
    lying_before: Option<LyingPose>,
    /// The gait drives the legs (they are in the walking stance).
    legs_in_stance: bool,
    transition: f64,
    transition_from: [LegAngles; 2],
    pending_kick: Option<Side>,
    last_tilt: Option<crate::hw::walk::Tilt>,
    last_angles: [LegAngles; 2],
    initialised: bool,
    cycles: u64,
    /// Events a command caused, reported with the next cycle.
    queued: EventList,
    report: CycleReport,
}

impl MotionEngine {
    /// An engine for a body with its motions; offsets default to zero when `offsets` is None.
    pub fn new(
        profile: &BodyProfile,
        config: &HardwareConfig,
        motions: MotionLibrary,
        offsets: Option<Offsets>,
    ) -> Result<MotionEngine, EngineError> {
        let layout = BodyLayout::from_profile(profile);
        let year = layout.profile;
        if layout.len() > MAX_SERVOS || layout.len() > MAX_GOALS_PER_PACKET {
            return Err(EngineError::TooManyServos { profile: year, count: layout.len(), max: MAX_SERVOS });
        }
        if motions.profile() != year {
            return Err(EngineError::WrongLibrary { expected: year, found: motions.profile() });
        }
        let offsets = offsets.unwrap_or_else(|| Offsets::zero(&layout));
        if offsets.radians.len() != layout.len() {
            return Err(EngineError::WrongOffsets { expected: layout.len(), found: offsets.radians.len() });
        }
        let find = |name: &str, role: &'static str| {
            layout.index_of(name).ok_or_else(|| EngineError::MissingServo {
                profile: year,
                servo: name.to_string(),
                role,
            })
        };
        let double_knee = layout.index_of("left_upper_knee").is_some();
        let mut legs = [LegServos::default(); 2];
        for (leg, side) in legs.iter_mut().zip(["left", "right"]) {
            let joint = |j: &str| format!("{side}_{j}");
            *leg = LegServos {
                hip_yaw: find(&joint("hip_yaw"), "walk")?,
                hip_roll: find(&joint("hip_roll"), "walk")?,
                hip_pitch: find(&joint("hip_pitch"), "walk")?,
                knee_upper: find(&joint(if double_knee { "upper_knee" } else { "knee" }), "walk")?,
                knee_lower: if double_knee { Some(find(&joint("lower_knee"), "walk")?) } else { None },
                ankle_pitch: find(&joint("ankle_pitch"), "walk")?,
                ankle_roll: find(&joint("ankle_roll"), "walk")?,
            };
        }
        let arm_test_servos = (
            find(&config.motion.left_arm_test_servo, "raise-arms test")?,
            find(&config.motion.right_arm_test_servo, "raise-arms test")?,
        );
        let count = layout.len();
        let mut report = CycleReport::empty();
        report.servo_count = count;
        for (slot, &id) in report.servos.iter_mut().zip(&layout.ids) {
            slot.id = id;
        }
        let goals = layout.ids.iter().map(|&id| GoalCommand { id, position: 512, speed: 1 }).collect();
        Ok(MotionEngine {
            generation: profile.generation,
            gait_parameters: config.walk.gait(profile.generation).clone(),
            config: config.clone(),
            head_servos: (layout.index_of("head_pan"), layout.index_of("head_tilt")),
            layout,
            motions,
            offsets,
            legs,
            arm_test_servos,
            goals,
            present: vec![ServoState::default(); count],
            present_positions: vec![512; count],
            faults: vec![None; count],
            torque: vec![TORQUE_MAX; count],
            torque_sent: vec![TORQUE_MAX; count],
            filter: WalkFilter::new(),
            gait: Gait::new(),
            head: HeadTarget::default(),
            fall: FallDetector::new(),
            sensors: SensorDrivers::new(&profile.sensor, &config.sensors),
            inputs: BodyInputs::default(),
            player: MotionPlayer::new(),
            mode: EngineMode::Ready,
            request: WalkRequest::default(),
            pending: None,
            check: Check::None,
            lying_before: None,
            legs_in_stance: false,
            transition: 0.0,
            transition_from: [LegAngles::default(); 2],
            pending_kick: None,
            last_tilt: None,
            last_angles: [LegAngles::default(); 2],
            initialised: false,
            cycles: 0,
            queued: EventList::default(),
            report,
        })
    }

    pub fn layout(&self) -> &BodyLayout {
        &self.layout
    }

    pub fn generation(&self) -> Generation {
        self.generation
    }

    pub fn mode(&self) -> EngineMode {
        self.mode
    }

    /// The gait's phase while the walk runs (it continues across `Walk` commands).
    pub fn phase(&self) -> Option<GaitPhase> {
        self.gait.phase()
    }

    /// True while the legs step (walking or settling).
    pub fn is_walking(&self) -> bool {
        matches!(self.mode, EngineMode::Walking | EngineMode::Stopping | EngineMode::EnteringStance)
    }

    /// The last cycle's report.
    pub fn last_report(&self) -> &CycleReport {
        &self.report
    }

    /// Takes a command from the Motion level (see the table in the module docs).
    pub fn command(&mut self, command: BodyCommand) {
        match (self.mode, command) {
            (_, BodyCommand::ShoulderStiffness(stiffness)) => self.set_shoulder_stiffness(stiffness),
            (EngineMode::Falling(_), _) => {}
            (EngineMode::Static(motion), BodyCommand::Head { pan, tilt }) => {
                let moves_head = self.motion_moves_head(motion);
                if !moves_head {
                    self.head.point(&self.config.head, pan, tilt);
                } else {
                    self.pending = Some(command);
                }
            }
            (EngineMode::Static(_), _) => self.pending = Some(command),
            (EngineMode::Lying(_), BodyCommand::PlayStatic(motion)) => self.play(motion),
            (EngineMode::Lying(_), BodyCommand::Head { pan, tilt }) => {
                self.head.point(&self.config.head, pan, tilt);
            }
            (EngineMode::Lying(_), _) => {}
            (_, BodyCommand::Head { pan, tilt }) => {
                self.head.point(&self.config.head, pan, tilt);
            }
            (_, BodyCommand::Walk(request)) => {
                self.request = request;
                self.gait.set_ortho(None);
                self.start_walk();
            }
            (_, BodyCommand::OrthoDribble(side)) => {
                self.gait.set_ortho(Some(side));
                self.start_walk();
            }
            (_, BodyCommand::DynamicKick(side)) => self.kick(side),
            (_, BodyCommand::StopWalk) => self.stop_walk(),
            (_, BodyCommand::PlayStatic(motion)) => self.play(motion),
            (_, BodyCommand::ControlledFall) => self.start_fall(self.guess_pose()),
        }
    }

    /// One cycle of `dt` seconds with ONE bus transaction: the sensor devices' reads, the
    /// goals' SYNC_WRITE, the servos' reads.
    pub fn cycle(&mut self, dt: f64, bus: &mut dyn ServoBus) -> &CycleReport {
        self.cycles += 1;
        self.report.events = self.queued;
        self.queued.clear();
        self.report.odometry = Odometry::default();
        self.report.write_error = None;
        let dt = if dt.is_finite() { dt.max(0.0) } else { 0.0 };
        let inputs = self.sense(bus, dt);
        let inputs = &inputs;
        self.last_tilt = inputs.tilt;
        if !self.initialised {
            // First cycle: learn where the servos are, hold them there, then switch torque on.
            self.read_all(bus);
            for (goal, &position) in self.goals.iter_mut().zip(&self.present_positions) {
                goal.position = position;
                goal.speed = 1;
            }
            let _broadcast = bus.write(BROADCAST_ID, address::TORQUE_ENABLE, &[1]);
            self.initialised = true;
            // Booted lying (powered on again on the floor): the feet carry nothing. The robot
            // knows at once, as it would after a fall, instead of standing for a detection time.
            // Only foot modules can tell at boot: the ankle servos' torque is off until now, and
            // a servo without torque carries no load.
            if self.sensors.has_feet()
                && self.sensors.feet_answering()
                && inputs.both_feet_loaded(&self.config.fall) == Some(false)
                && inputs.feet.is_some_and(|f| f.left.total() + f.right.total() < self.config.fall.foot_loaded_n)
            {
                let pose = self.guess_pose();
                self.mode = EngineMode::Lying(pose);
                self.report.events.push(BodyEvent::Fallen(pose));
            }
            self.finish_report();
            return &self.report;
        }
        let mut finished = None;
        match self.mode {
            EngineMode::Static(motion) => finished = self.static_cycle(dt, motion),
            EngineMode::Falling(_) | EngineMode::Lying(_) => self.fallen_cycle(dt),
            EngineMode::Ready | EngineMode::EnteringStance | EngineMode::Walking | EngineMode::Stopping => {
                self.walk_cycle(dt, inputs)
            }
        }
        self.head_goals();
        self.send_torque(bus);
        if let Err(error) = bus.sync_write_goals(&self.goals) {
            self.report.write_error = Some(error);
        }
        self.read_all(bus);
        if let Some(motion) = finished {
            self.after_motion(motion);
        }
        self.standing_check(dt, inputs);
        self.finish_report();
        &self.report
    }
}

impl std::fmt::Debug for MotionEngine {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MotionEngine")
            .field("profile", &self.layout.profile)
            .field("mode", &self.mode)
            .field("cycles", &self.cycles)
            .finish()
    }
}
