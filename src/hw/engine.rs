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

use crate::hw::bus::{BusError, GoalCommand, ServoBus, ServoState, MAX_GOALS_PER_PACKET};
use crate::hw::config::HardwareConfig;
use crate::hw::dynamixel::BROADCAST_ID;
use crate::hw::motion::{BodyLayout, MotionLibrary, MotionPlayer, Offsets, PlayerProgress};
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

/// One servo in the cycle report.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ServoReport {
    pub id: u8,
    /// Goal position sent this cycle.
    pub goal: u16,
    /// Present position / speed / load as last read.
    pub present: ServoState,
    /// The servo's fault in this cycle's read (None: answered cleanly).
    pub fault: Option<ServoFaultKind>,
}

/// The events of one cycle (fixed capacity, no allocation).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventList {
    items: [Option<BodyEvent>; MAX_EVENTS],
    len: usize,
    /// Events beyond the capacity (lost).
    pub overflow: u32,
}

impl EventList {
    fn push(&mut self, event: BodyEvent) {
        match self.items.get_mut(self.len) {
            Some(slot) => {
                *slot = Some(event);
                self.len += 1;
            }
            None => self.overflow += 1,
        }
    }

    fn clear(&mut self) {
        *self = EventList::default();
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn iter(&self) -> impl Iterator<Item = BodyEvent> + '_ {
        self.items.iter().take(self.len).filter_map(|e| *e)
    }
}

/// What one cycle did: the events, the intended odometry and the servos' state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleReport {
    /// Cycles since the engine was made (1 for the first).
    pub cycle: u64,
    pub mode: EngineMode,
    pub events: EventList,
    /// Body displacement the walk intended in this cycle (body frame).
    pub odometry: Odometry,
    /// The filtered walk speed.
    pub walk_speed: WalkSpeed,
    pub phase: Option<GaitPhase>,
    /// Head target (pan, tilt) in radians.
    pub head: (f64, f64),
    /// Servos in profile order; `servo_count` are valid.
    pub servos: [ServoReport; MAX_SERVOS],
    pub servo_count: usize,
    /// The SYNC_WRITE of this cycle failed (the reads still ran).
    pub write_error: Option<BusError>,
}

impl CycleReport {
    fn empty() -> Self {
        CycleReport {
            cycle: 0,
            mode: EngineMode::Ready,
            events: EventList::default(),
            odometry: Odometry::default(),
            walk_speed: WalkSpeed::ZERO,
            phase: None,
            head: (0.0, 0.0),
            servos: [ServoReport::default(); MAX_SERVOS],
            servo_count: 0,
            write_error: None,
        }
    }

    pub fn servos(&self) -> &[ServoReport] {
        self.servos.get(..self.servo_count).unwrap_or(&[])
    }
}

/// The leg joints in [`LegAngles`] order; `knee_lower` is absent on a one-knee leg.
#[derive(Debug, Clone, Copy, Default)]
struct LegServos {
    hip_yaw: usize,
    hip_roll: usize,
    hip_pitch: usize,
    knee_upper: usize,
    knee_lower: Option<usize>,
    ankle_pitch: usize,
    ankle_roll: usize,
}

/// After a static motion: the check it is followed by.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Check {
    None,
    /// After a stand-up motion: both feet must carry weight within the configured time.
    Standing {
        elapsed: f64,
        pose: LyingPose,
    },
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

    /// One cycle of `dt` seconds with ONE bus transaction; `inputs` are the body's sensors.
    pub fn cycle(&mut self, dt: f64, bus: &mut dyn ServoBus, inputs: &BodyInputs) -> &CycleReport {
        self.cycles += 1;
        self.report.events = self.queued;
        self.queued.clear();
        self.report.odometry = Odometry::default();
        self.report.write_error = None;
        let dt = if dt.is_finite() { dt.max(0.0) } else { 0.0 };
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

    fn motion_moves_head(&self, motion: StaticMotion) -> bool {
        let Some(m) = self.motions.get(motion) else { return false };
        [self.head_servos.0, self.head_servos.1].into_iter().flatten().any(|servo| m.column_of(servo).is_some())
    }

    fn set_shoulder_stiffness(&mut self, stiffness: f64) {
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

    fn start_walk(&mut self) {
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

    fn enter_stance(&mut self) {
        self.transition_from = [
            self.leg_angles_from(&self.present_positions, Side::Left),
            self.leg_angles_from(&self.present_positions, Side::Right),
        ];
        self.transition = 0.0;
        self.mode = EngineMode::EnteringStance;
    }

    fn stop_walk(&mut self) {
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

    fn kick(&mut self, side: Side) {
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

    fn play(&mut self, motion: StaticMotion) {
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

    fn start_fall(&mut self, pose: LyingPose) {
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
    fn guess_pose(&self) -> LyingPose {
        match self.last_tilt {
            Some(tilt) if self.config.fall.use_tilt => pose_of_tilt(tilt),
            _ => self.fall.guess(),
        }
    }

    // ---- cycles --------------------------------------------------------------------------

    fn static_cycle(&mut self, dt: f64, motion: StaticMotion) -> Option<StaticMotion> {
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

    /// The motion's last step has ended (positions just read back).
    fn after_motion(&mut self, motion: StaticMotion) {
        self.report.events.push(BodyEvent::MotionFinished(motion));
        let lying = self.lying_before.take();
        self.mode = match lying {
            Some(pose) => EngineMode::Lying(pose),
            None => EngineMode::Ready,
        };
        self.fall.reset();
        match motion {
            StaticMotion::RaiseArms => {
                let result = self.arm_test();
                self.report.events.push(BodyEvent::ArmsTested(result));
                // Minimal stiffness only for the duration of the test (seed §4.1.3).
                self.set_shoulder_stiffness(1.0);
            }
            StaticMotion::StandUpFromProne | StaticMotion::StandUpFromSupine => {
                let pose = lying.unwrap_or(LyingPose::Prone);
                self.check = Check::Standing { elapsed: 0.0, pose };
                // Standing or not is decided by the check, not by the pose before the motion.
                self.mode = EngineMode::Lying(pose);
            }
            _ => {}
        }
        if let Some(command) = self.pending.take() {
            self.command(command);
        }
    }

    fn arm_test(&self) -> ArmTestResult {
        let tolerance = self.config.motion.arm_reached_tolerance_deg.to_radians();
        let reached = |servo: usize| {
            let Some(motion) = self.motions.get(StaticMotion::RaiseArms) else { return false };
            let (Some(column), Some(last)) = (motion.column_of(servo), motion.steps.last()) else { return false };
            let Some(&target) = last.positions.get(column) else { return false };
            let present = self.layout.angle_of(
                servo,
                self.present_positions.get(servo).copied().unwrap_or(512),
                self.offsets.of(servo),
            );
            self.faults.get(servo).copied().flatten().is_none() && (present - target).abs() <= tolerance
        };
        ArmTestResult { left_reached: reached(self.arm_test_servos.0), right_reached: reached(self.arm_test_servos.1) }
    }

    fn standing_check(&mut self, dt: f64, inputs: &BodyInputs) {
        let Check::Standing { elapsed, pose } = self.check else { return };
        if !matches!(self.mode, EngineMode::Lying(_)) {
            self.check = Check::None;
            return;
        }
        let standing = match inputs.both_feet_loaded(&self.config.fall) {
            Some(loaded) => loaded,
            None => self.ankles_loaded(),
        };
        if standing {
            self.check = Check::None;
            self.mode = EngineMode::Ready;
            self.fall.reset();
            self.report.events.push(BodyEvent::Standing);
        } else if elapsed + dt >= self.config.fall.standing_check_s {
            self.check = Check::None;
            self.report.events.push(BodyEvent::Fallen(pose));
        } else {
            self.check = Check::Standing { elapsed: elapsed + dt, pose };
        }
    }

    /// Without foot sensors (2008): both ankle pitch servos carry load (seed §4.1.3).
    fn ankles_loaded(&self) -> bool {
        let threshold = self.config.fall.ankle_load_standing * f64::from(TORQUE_MAX);
        self.legs.iter().all(|leg| {
            self.present
                .get(leg.ankle_pitch)
                .map(|s| f64::from(s.load.unsigned_abs() as u16) >= threshold)
                .unwrap_or(false)
        })
    }

    fn fallen_cycle(&mut self, dt: f64) {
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

    fn walk_cycle(&mut self, dt: f64, inputs: &BodyInputs) {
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
    fn solve(&mut self, target: &FootTarget, leg: usize) -> LegAngles {
        let previous = self.last_angles.get(leg).copied().unwrap_or_default();
        let angles = inverse(&self.gait_parameters.leg, target).unwrap_or(previous);
        if let Some(slot) = self.last_angles.get_mut(leg) {
            *slot = angles;
        }
        angles
    }

    fn crouch_angles(&self) -> LegAngles {
        let leg = &self.gait_parameters.leg;
        let reach = leg.min_reach() + 0.6 * (leg.max_reach() - leg.min_reach());
        let target = FootTarget { position: nalgebra::Vector3::new(0.0, 0.0, -(reach + leg.foot_height)), yaw: 0.0 };
        inverse(leg, &target).unwrap_or_default()
    }

    /// Writes one leg's goals from kinematic angles, at the speed that arrives in `dt`.
    fn set_leg_goals(&mut self, side: Side, angles: &LegAngles, dt: f64) {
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

    fn leg_angles_from(&self, positions: &[u16], side: Side) -> LegAngles {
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

    fn head_goals(&mut self) {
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

    /// Torque limits that changed since they were last sent: one SYNC_WRITE.
    fn send_torque(&mut self, bus: &mut dyn ServoBus) {
        if self.torque == self.torque_sent {
            return;
        }
        let mut entries = [0u8; MAX_SERVOS * 3];
        let mut count = 0;
        for ((&id, &torque), slot) in self.layout.ids.iter().zip(&self.torque).zip(entries.chunks_exact_mut(3)) {
            let [low, high] = torque.min(TORQUE_MAX).to_le_bytes();
            slot.copy_from_slice(&[id, low, high]);
            count += 1;
        }
        let data = entries.get(..count * 3).unwrap_or(&[]);
        if bus.sync_write_raw(address::TORQUE_LIMIT, 2, data).is_ok() {
            self.torque_sent.copy_from_slice(&self.torque);
        }
    }

    /// Reads every servo; a new fault becomes one `ServoFault` event.
    fn read_all(&mut self, bus: &mut dyn ServoBus) {
        let mut results = [Err(BusError::NoAnswer { id: 0 }); MAX_SERVOS];
        bus.read_states(self.layout.ids.get(..MAX_SERVOS).unwrap_or(&self.layout.ids), &mut results);
        for index in 0..self.layout.len() {
            let Some(&id) = self.layout.ids.get(index) else { continue };
            let Some(&result) = results.get(index) else { continue };
            let fault = match result {
                Ok(state) => {
                    if let Some(slot) = self.present.get_mut(index) {
                        *slot = state;
                    }
                    if let Some(slot) = self.present_positions.get_mut(index) {
                        *slot = state.position;
                    }
                    None
                }
                Err(error) => fault_kind(&error),
            };
            let before = self.faults.get(index).copied().flatten();
            if fault.is_some() && fault != before {
                if let Some(kind) = fault {
                    self.report.events.push(BodyEvent::ServoFault(ServoFaultReport { servo_id: id, kind }));
                }
            }
            if let Some(slot) = self.faults.get_mut(index) {
                *slot = fault;
            }
        }
    }

    fn finish_report(&mut self) {
        self.report.cycle = self.cycles;
        self.report.mode = self.mode;
        self.report.walk_speed = self.filter.current();
        self.report.phase = self.gait.phase();
        self.report.head = (self.head.pan, self.head.tilt);
        for (index, slot) in self.report.servos.iter_mut().enumerate().take(self.layout.len()) {
            slot.goal = self.goals.get(index).map(|g| g.position).unwrap_or(0);
            slot.present = self.present.get(index).copied().unwrap_or_default();
            slot.fault = self.faults.get(index).copied().flatten();
        }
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

/// The fault a failed read stands for.
fn fault_kind(error: &BusError) -> Option<ServoFaultKind> {
    error.fault_report().map(|r| r.kind).or(Some(ServoFaultKind::NoAnswer))
}

/// The moving speed that covers `from → to` within `dt` (never 0, which means "maximum").
fn speed_for(from: u16, to: u16, dt: f64) -> u16 {
    if dt.is_nan() || dt <= 0.0 {
        return SPEED_MAX;
    }
    let steps_per_second = f64::from(from.abs_diff(to)) / dt;
    ceil_up(steps_per_second_to_speed_units(steps_per_second)).clamp(1.0, f64::from(SPEED_MAX)) as u16
}

fn lerp_angles(from: &LegAngles, to: &LegAngles, s: f64) -> LegAngles {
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
