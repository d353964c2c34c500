//! Stand-ups of a robot whose motion engine runs in its own process (`csbp robot --world`),
//! in lockstep in one test process: the world (`sim::world::World`) holds the robot's body as a
//! `RemoteBody`; the robot's `MotionEngine` drives it over the world link's bytes (every bus
//! transaction is a `Bus` datagram encoded, decoded and served by `RemoteSlot::serve_bus`, the
//! answer a `BusReply` the same way) — its foot pressure modules included, which the world's
//! chain holds and the world's physics sets — and tells the world what it plays as an
//! `EngineStatus`, as `process::robot` does. The world sends the robot nothing of its body.
//! A stand-in for the Motion level plays the StandUp behavior's sequence (idle position, arm
//! test, the stand-up motion the arm test points to, arm test again after a failed attempt).
//!
//! Pushed over, the remote robot must stand up in the world as the in-process one does
//! (`tests/simulation/sim_standup.rs`): the world learns that the stand-up motion ended from the status
//! alone, since the robot's engine events stay in the robot process.

use std::rc::Rc;

use csbp::clock::Clock;
use csbp::hw::bus::transaction::{Link, Transactor};
use csbp::hw::bus::BusError;
use csbp::hw::config::HardwareConfig;
use csbp::hw::dynamixel::Instruction;
use csbp::hw::engine::{EngineMode, MotionEngine};
use csbp::hw::motion::{BodyLayout, MotionLibrary};
use csbp::hw::servo::profile::BodyProfile;
use csbp::log::EventLog;
use csbp::process_per_robot::link::{EngineStatus, Message, RobotKey};
use csbp::process_per_robot::remote_body::{RemoteBody, SharedSlot};
use csbp::sim::config::SimConfig;
use csbp::sim::faults::FaultSpec;
use csbp::sim::world::{TeamInfo, World};
use csbp::vocabulary::body::{ArmTestResult, BodyCommand, BodyEvent, LyingPose, StaticMotion};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::Pose;

const KEY: RobotKey = RobotKey { team: 5, robot: 1 };

/// The robot's bus line: each packet through the link codec to the world's slot and back.
struct LinkToWorld {
    slot: SharedSlot,
    pending: Vec<u8>,
}

impl Link for LinkToWorld {
    fn discard_input(&mut self) -> Result<(), BusError> {
        self.pending.clear();
        Ok(())
    }

    fn send(&mut self, bytes: &[u8]) -> Result<(), BusError> {
        let datagram = Message::Bus { robot: KEY, bytes: bytes.to_vec() }.encode().expect("a bus datagram encodes");
        let Ok(Message::Bus { bytes, .. }) = Message::decode(&datagram) else { panic!("a bus datagram decodes") };
        let replies = self.slot.borrow_mut().serve_bus(&bytes);
        if !replies.is_empty() {
            let reply = Message::BusReply { robot: KEY, bytes: replies }.encode().expect("a reply encodes");
            let Ok(Message::BusReply { bytes, .. }) = Message::decode(&reply) else { panic!("a reply decodes") };
            self.pending.extend_from_slice(&bytes);
        }
        Ok(())
    }

    fn start_response(&mut self) {}

    fn receive(&mut self, buffer: &mut [u8]) -> Result<usize, BusError> {
        let count = self.pending.len().min(buffer.len());
        buffer[..count].copy_from_slice(&self.pending[..count]);
        self.pending.drain(..count);
        Ok(count)
    }
}

/// The robot's servo bus over that line (as `process::link::RemoteServoBus` over UDP).
struct WorldBus {
    line: LinkToWorld,
    transactor: Transactor,
}

impl WorldBus {
    fn transact(&mut self, id: u8, instruction: Instruction<'_>, out: &mut [u8]) -> Result<(), BusError> {
        self.transactor.transact(&mut self.line, id, instruction, out)
    }
}

csbp::servo_bus_via_transact!(WorldBus);

/// Where the stand-in Motion level is in the StandUp behavior's sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Step {
    Up,
    Idle,
    ArmTest,
    GetUp(StaticMotion),
}

/// The robot process: its engine on the bus, the Motion level stand-in, what it saw.
struct RobotProcess {
    engine: MotionEngine,
    bus: WorldBus,
    slot: SharedSlot,
    step: Step,
    arm_test_stiffness: f64,
    events: Vec<BodyEvent>,
    /// Stand-up motions commanded.
    attempts: u32,
}

impl RobotProcess {
    fn new(slot: SharedSlot) -> RobotProcess {
        let profile = BodyProfile::shipped(Generation::Gen2009).expect("the shipped 2009 profile");
        let layers = csbp::config::default_layers().expect("the default configs");
        let config: HardwareConfig = layers.section("hardware").expect("[hardware]");
        let planning: csbp::actors::params::PlanningParams = layers.section("planning").expect("[planning]");
        let motions = MotionLibrary::shipped(&BodyLayout::from_profile(&profile)).expect("the shipped motions");
        let engine = MotionEngine::new(&profile, &config, motions, None).expect("an engine");
        let bus = WorldBus {
            line: LinkToWorld { slot: slot.clone(), pending: Vec::new() },
            transactor: Transactor::new(config.servo_bus.retries, config.servo_bus.status_return_level),
        };
        RobotProcess {
            engine,
            bus,
            slot,
            step: Step::Up,
            arm_test_stiffness: planning.motion.arm_test_shoulder_stiffness,
            events: Vec::new(),
            attempts: 0,
        }
    }

    /// One real-time cycle: the engine on the bus (sensor devices and servos), the status to
    /// the world (what `process::robot::BodyPoller` sends), the events to the Motion level.
    fn cycle(&mut self, dt: f64) {
        let report = self.engine.cycle(dt, &mut self.bus);
        let playing = match report.mode {
            EngineMode::Static(motion) => Some(motion),
            _ => None,
        };
        let odometry = report.odometry;
        let events: Vec<BodyEvent> = report.events.iter().collect();
        self.slot.borrow_mut().engine = EngineStatus {
            forward: odometry.forward,
            left: odometry.left,
            turn: odometry.turn,
            playing,
            dynamic_kick: None,
        };
        for event in events {
            self.events.push(event);
            self.react(event);
        }
    }

    fn play(&mut self, motion: StaticMotion) {
        self.engine.command(BodyCommand::PlayStatic(motion));
    }

    fn arm_test(&mut self) {
        self.engine.command(BodyCommand::ShoulderStiffness(self.arm_test_stiffness));
        self.play(StaticMotion::RaiseArms);
        self.step = Step::ArmTest;
    }

    /// The StandUp behavior's table (src/actors/behavior/stand_up.rs) for the events that drive it.
    fn react(&mut self, event: BodyEvent) {
        match (self.step, event) {
            (Step::Up, BodyEvent::Fallen(_)) => {
                self.play(StaticMotion::Idle);
                self.step = Step::Idle;
            }
            (Step::Idle, BodyEvent::MotionFinished(StaticMotion::Idle)) => self.arm_test(),
            (Step::ArmTest, BodyEvent::ArmsTested(test)) => {
                self.engine.command(BodyCommand::ShoulderStiffness(1.0));
                let motion = match test {
                    ArmTestResult { left_reached: true, right_reached: true } => Some(StaticMotion::StandUpFromSupine),
                    ArmTestResult { left_reached: false, right_reached: false } => Some(StaticMotion::StandUpFromProne),
                    _ => None,
                };
                match motion {
                    Some(motion) => {
                        self.attempts += 1;
                        self.play(motion);
                        self.step = Step::GetUp(motion);
                    }
                    None => self.arm_test(),
                }
            }
            (Step::GetUp(_), BodyEvent::Standing) => self.step = Step::Up,
            (Step::GetUp(_), BodyEvent::Fallen(_)) => self.arm_test(),
            _ => {}
        }
    }
}

/// One remote 2009 robot in a world with `physics` overrides and `faults`, and its process.
fn remote_robot(physics: &str, faults: &[&str]) -> (World, RobotProcess) {
    let config = SimConfig::with_overrides(&format!("[physics]\n{physics}")).unwrap_or_else(|e| panic!("{e}"));
    let home = TeamInfo { number: KEY.team, colour: TeamColour::Blue };
    let away = TeamInfo { number: 7, colour: TeamColour::Red };
    let faults: Vec<FaultSpec> = faults.iter().map(|f| FaultSpec::parse(f).unwrap_or_else(|e| panic!("{e}"))).collect();
    let mut world = World::new(config, 3, home, away, Clock::start(), EventLog::in_memory(), &faults)
        .unwrap_or_else(|e| panic!("{e}"));
    let identity =
        RobotIdentity { number: KEY.robot, team_number: KEY.team, generation: Generation::Gen2009, goal_keeper: false };
    let (body, slot) = RemoteBody::shipped(KEY, Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
    world.add_robot(0, identity, Box::new(body), Pose::new(-1.0, 0.0, 0.0));
    let robot = RobotProcess::new(Rc::clone(&slot));
    (world, robot)
}

/// Runs `seconds` in lockstep: per world tick, the robot's real-time cycles (100 Hz), then the
/// world's body cycle.
fn run(world: &mut World, robot: &mut RobotProcess, seconds: f64) {
    let tick_ms = world.tick_ms();
    let robot_cycles = (tick_ms / 10).max(1);
    let robot_dt = tick_ms as f64 / 1000.0 / robot_cycles as f64;
    let ticks = (seconds * 1000.0 / tick_ms as f64).round() as u64;
    for _ in 0..ticks {
        for _ in 0..robot_cycles {
            robot.cycle(robot_dt);
        }
        world.run_ticks(1);
    }
}

fn landing(prone: bool, success: f64) -> String {
    let (p, s) = if prone { (1.0, 0.0) } else { (0.0, 1.0) };
    format!("landing_prone = {p}\nlanding_supine = {s}\nlanding_side = 0.0\nstand_up_success_probability = {success}\n")
}

#[test]
fn a_remote_robot_pushed_onto_its_front_stands_up_with_the_prone_motion() {
    let (mut world, mut robot) = remote_robot(&landing(true, 1.0), &["push:blue:1@1"]);
    run(&mut world, &mut robot, 4.0);
    assert!(world.robots[0].body.down(), "the push must floor the robot");
    assert!(robot.events.contains(&BodyEvent::Fallen(LyingPose::Prone)), "events: {:?}", robot.events);
    run(&mut world, &mut robot, 16.0);
    assert!(robot.events.contains(&BodyEvent::ArmsTested(ArmTestResult { left_reached: false, right_reached: false })));
    let metrics = &world.result().robots[0];
    assert!(
        world.robots[0].body.standing(),
        "the world must stand the robot up; world posture {:?}, events: {:?}",
        world.robots[0].body.posture,
        robot.events
    );
    assert_eq!(robot.step, Step::Up, "the robot's own engine must report standing");
    assert_eq!((metrics.falls, metrics.standups, metrics.failed_standups, metrics.wrong_standups), (1, 1, 0, 0));
    assert_eq!(robot.attempts, 1);
}

#[test]
fn a_remote_robot_pushed_onto_its_back_stands_up_with_the_supine_motion() {
    let (mut world, mut robot) = remote_robot(&landing(false, 1.0), &["push:blue:1@1"]);
    run(&mut world, &mut robot, 20.0);
    assert!(robot.events.contains(&BodyEvent::ArmsTested(ArmTestResult { left_reached: true, right_reached: true })));
    assert!(robot.events.contains(&BodyEvent::MotionFinished(StaticMotion::StandUpFromSupine)));
    let metrics = &world.result().robots[0];
    assert!(world.robots[0].body.standing(), "events: {:?}", robot.events);
    assert_eq!((metrics.falls, metrics.standups, metrics.wrong_standups), (1, 1, 0));
}

#[test]
fn every_failed_remote_stand_up_is_drawn_again_and_the_robot_gets_up_in_the_end() {
    // Half the attempts fail: each attempt must be a new draw in the world (a failed one ends
    // as StandUpFailed, the next one may succeed), for every one of four falls.
    // An attempt takes about 9 s; 80 s between the pushes leave room for 8 attempts a fall.
    let pushes = ["push:blue:1@1", "push:blue:1@81", "push:blue:1@161", "push:blue:1@241"];
    let (mut world, mut robot) = remote_robot(&landing(true, 0.5), &pushes);
    run(&mut world, &mut robot, 320.0);
    let metrics = &world.result().robots[0];
    assert_eq!(metrics.falls, 4);
    assert_eq!(metrics.standups, 4, "every fall must end standing: {metrics:?}");
    assert_eq!(metrics.failed_standups + metrics.standups, robot.attempts, "one outcome per attempt: {metrics:?}");
    assert!(metrics.failed_standups >= 1, "with p = 0.5 some attempt fails: {metrics:?}");
    assert!(world.robots[0].body.standing());
}

#[test]
fn a_remote_robot_reads_its_feet_over_the_link_and_falls_back_to_its_ankles_when_one_goes_silent() {
    use csbp::vocabulary::body::{SensorFaultKind, SensorFaultReport};
    let faults = ["sensor:blue:1:112:silent@1", "push:blue:1@3"];
    let (mut world, mut robot) = remote_robot(&landing(true, 1.0), &faults);
    run(&mut world, &mut robot, 0.9);
    assert!(robot.engine.last_report().sensors.foot_modules, "both foot modules answer over the link");
    assert!(robot.engine.last_report().sensors.feet.is_some_and(|f| f.left.total() > 5.0 && f.right.total() > 5.0));
    run(&mut world, &mut robot, 1.5);
    let silent = BodyEvent::SensorFault(SensorFaultReport { device_id: 112, kind: SensorFaultKind::NoAnswer });
    assert_eq!(robot.events.iter().filter(|e| **e == silent).count(), 1, "events: {:?}", robot.events);
    assert!(!robot.events.iter().any(|e| matches!(e, BodyEvent::Fallen(_))), "no false fall: {:?}", robot.events);
    run(&mut world, &mut robot, 3.0);
    assert!(world.robots[0].body.down());
    assert!(robot.events.iter().any(|e| matches!(e, BodyEvent::Fallen(_))), "felt by the ankles: {:?}", robot.events);
}
