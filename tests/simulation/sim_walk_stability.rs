//! The known walk instability (R-MOT-4): the simulator makes a robot that rotates fast while
//! walking sideways fall (`physics.unstable_*`), and the central walk filter keeps every command
//! that goes the normal way (body port → motion engine → filter → gait) out of that corner.

use csbp::clock::Clock;
use csbp::log::EventLog;
use csbp::sim::attachment::SharedRecorder;
use csbp::sim::config::SimConfig;
use csbp::sim::engine_body::EngineBody;
use csbp::sim::hardware::{HardwareState, IntendedOdometry, SensorReadings, SimulatedHardware};
use csbp::sim::world::{TeamInfo, World};
use csbp::vocabulary::body::{BodyCommand, BodyEvent, BodyPort, WalkRequest};
use csbp::vocabulary::robot::{Generation, RobotIdentity, TeamColour};
use csbp::world::Pose;

/// Hardware without the walk engine: it reports that it walks exactly at the given sideways
/// speed and rotation, as a body commanded past the central filter would.
struct RawWalk {
    sideways: f64,
    rotation: f64,
}

impl SimulatedHardware for RawWalk {
    fn command(&mut self, _command: BodyCommand) {}
    fn feel(&mut self, _readings: &SensorReadings) {}
    fn cycle(&mut self, dt: f64, _events: &mut Vec<BodyEvent>) -> HardwareState {
        HardwareState {
            intended: IntendedOdometry { forward: 0.0, left: self.sideways * dt, turn: self.rotation * dt },
            ..HardwareState::default()
        }
    }
    fn set_arms_blocked(&mut self, _left: bool, _right: bool) {}
    fn set_powered(&mut self, _powered: bool) {}
    fn fail_servo(&mut self, _servo_id: u8) {}
    fn corrupt_device(&mut self, _device_id: u8) {}
}

fn world() -> World {
    // Referee off the way: the robots are only walking.
    let config = SimConfig::with_overrides("[referee]\ninitial_s = 600.0\n").unwrap_or_else(|e| panic!("{e}"));
    let home = TeamInfo { number: 5, colour: TeamColour::Blue };
    let away = TeamInfo { number: 7, colour: TeamColour::Red };
    World::new(config, 11, home, away, Clock::start(), EventLog::in_memory(), &[]).unwrap_or_else(|e| panic!("{e}"))
}

fn identity(number: u8) -> RobotIdentity {
    RobotIdentity { number, team_number: 5, generation: Generation::Gen2009, goal_keeper: false }
}

#[test]
fn a_raw_fast_turn_while_walking_sideways_falls() {
    let mut world = world();
    let physics = world.config.physics.clone();
    let unstable = RawWalk { sideways: physics.unstable_sideways * 2.0, rotation: physics.unstable_rotation * 1.5 };
    let stable = RawWalk { sideways: physics.unstable_sideways * 2.0, rotation: physics.unstable_rotation * 0.5 };
    for (number, hardware) in [(1, unstable), (2, stable)] {
        let handles = world.add_robot(0, identity(number), Box::new(hardware), Pose::new(-1.0, f64::from(number), 0.0));
        world.attach(handles.index, Box::new(SharedRecorder::default()));
    }
    world.run_for(30.0);
    assert_eq!(world.robots[0].metrics.falls_unstable, 1, "falls at 0.5/s, then lies (no stand-up motion)");
    assert_eq!(world.robots[1].metrics.falls_unstable, 0, "sideways walking alone is stable");
}

#[test]
fn the_walk_filter_keeps_commanded_walks_out_of_the_unstable_corner() {
    let mut world = world();
    let mut ports = Vec::new();
    for number in 1..=3 {
        let body = EngineBody::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let handles =
            world.add_robot(0, identity(number), Box::new(body), Pose::new(-1.5, f64::from(number) - 2.0, 0.0));
        world.attach(handles.index, Box::new(SharedRecorder::default()));
        ports.push(handles.body_port);
    }
    // What a behavior circling the ball would ask for: full sideways and full rotation, in both
    // directions, switched every few seconds (the inertia blends successive commands).
    let requests = [(0.0, 1.0, 1.0), (0.1, -1.0, 1.0), (0.0, 1.0, -0.8), (0.05, 0.6, 0.7)];
    let mut turned = [0.0f64; 3];
    for round in 0..12 {
        for (index, port) in ports.iter_mut().enumerate() {
            let (forward, sideways, rotation) = requests[(round + index) % requests.len()];
            port.command(BodyCommand::Walk(WalkRequest { forward, sideways, rotation, inertia: 0.5 }));
        }
        let before: Vec<f64> = world.robots.iter().map(|r| r.body.pose.heading).collect();
        world.run_for(5.0);
        for (index, robot) in world.robots.iter().enumerate() {
            turned[index] += (robot.body.pose.heading - before[index]).abs();
        }
    }
    for (robot, turned) in world.robots.iter().zip(turned) {
        assert_eq!(robot.metrics.falls_unstable, 0, "robot {}: {:?}", robot.identity.number, robot.metrics);
        assert!(robot.body.distance_walked > 1.0 && turned > 1.0, "robot {} walked and turned", robot.identity.number);
    }
}
