//! Frames from the simulator's ground truth ([`crate::sim::world::World`]): the picture the
//! in-process match (`csbp sim --viewer`) and the real-time world server (`csbp world
//! --viewer`) both send. Poses, the ball, score, clock and game state are exact every frame;
//! the camera's field of view follows the head pan of the body; ids, captain and alarms come
//! from the event log through an [`EventTracker`] ([`track_log`]).

use std::cell::RefCell;
use std::rc::Rc;

use super::frame::{Alarm, CameraView, Captain, Frame, RobotFrame, TeamFrame};
use super::hello::{FieldGeometry, TeamInfo};
use super::tracker::EventTracker;
use crate::log::{EventKind, EventLog, MatchEvent};
use crate::sim::faults::{FaultKind, RobotRef, TeamRef};
use crate::sim::world::World;
use crate::viewer::ViewerCommand;
use crate::vocabulary::robot::TeamColour;

/// Team numbers of the home (index 0) and away (index 1) side.
pub fn sides(world: &World) -> [u8; 2] {
    [0, 1].map(|side| world.robots.iter().find(|r| r.team == side).map_or(side as u8, |r| r.identity.team_number))
}

/// The field as the page draws it.
pub fn geometry(world: &World) -> FieldGeometry {
    FieldGeometry::new(&world.config.field, world.config.ball.radius, world.config.physics.robot_radius)
}

/// The page's team list: number, name, CSS colour of the robots.
pub fn team_info(number: u8, name: &str, colour: TeamColour) -> TeamInfo {
    let colour = match colour {
        TeamColour::Blue => "#1e88e5",
        TeamColour::Red => "#e53935",
    };
    TeamInfo { team: number, name: name.to_string(), colour: colour.into() }
}

/// Teams (home, away) and robots in world order, standing where the world put them.
pub fn initial_frame(world: &World, sides: [u8; 2]) -> Frame {
    let teams = (0..2)
        .map(|side| TeamFrame {
            team: sides[side],
            attacks: world.end_of(side).attacks,
            score: 0,
            strategy: None,
            captain: None,
        })
        .collect();
    let robots = world
        .robots
        .iter()
        .map(|r| {
            let camera = world.config.perception.camera(r.identity.generation);
            let view = CameraView { pan: 0.0, fov: camera.fov_horizontal, range: camera.ball_max_range };
            RobotFrame::new(r.identity.team_number, r.identity.number, r.body.pose, view)
        })
        .collect();
    let mut frame = Frame { teams, robots, first_half: true, ..Frame::default() };
    fill(&mut frame, world, sides);
    frame
}

/// Ground truth, game state, score and the head pan from the world (exact, every frame).
/// `frame.robots` are in world order.
pub fn fill(frame: &mut Frame, world: &World, sides: [u8; 2]) {
    let state = &world.referee.state;
    frame.time_ms = world.now_ms();
    frame.phase = state.phase;
    frame.first_half = state.first_half;
    frame.seconds_remaining = state.seconds_remaining;
    for (side, &number) in sides.iter().enumerate() {
        if let Some(team) = frame.team_mut(number) {
            team.score = state.teams[side].score;
            team.attacks = world.end_of(side).attacks;
        }
    }
    for (robot, sim) in frame.robots.iter_mut().zip(&world.robots) {
        robot.pose = sim.body.pose;
        robot.camera.pan = sim.body.state.head_pan;
        robot.state.fallen = sim.body.down() || !sim.powered;
        robot.state.dead = !sim.powered;
        robot.state.penalised = sim.removed;
    }
    frame.ball = world.ball_in_play.then_some(world.ball.position);
}

/// A tracker of `log`'s events, started from `initial`: ids, phases, falls and penalties, plus
/// what the tracker alone does not follow — the captain election and the benched robots' alarms.
pub fn track_log(log: &EventLog, initial: Frame) -> Rc<RefCell<EventTracker>> {
    let tracker = Rc::new(RefCell::new(EventTracker::new(initial)));
    let tap = tracker.clone();
    log.tap(Box::new(move |event| {
        let mut tracker = tap.borrow_mut();
        tracker.apply(event);
        match &event.kind {
            EventKind::Match(MatchEvent::Captain { term, captain, issuing }) => {
                let captain = if *issuing { Some(event.robot) } else { *captain };
                if let (Some(robot), Some(team)) = (captain, tracker.frame.team_mut(event.team)) {
                    if team.captain.map_or(true, |c| c.term <= *term) {
                        team.captain = Some(Captain { robot, term: *term });
                    }
                }
            }
            EventKind::Match(MatchEvent::Alarm { reason }) => {
                tracker.frame.alarms.push(Alarm { team: event.team, robot: event.robot, text: reason.clone() });
            }
            _ => {}
        }
    }));
    tracker
}

/// The world's fault for a body command of the page (kill, revive, push), if it is one.
pub fn body_fault(sides: [u8; 2], command: &ViewerCommand) -> Option<(FaultKind, String)> {
    let side = |team: u8| match sides.iter().position(|&t| t == team) {
        Some(0) => Some(TeamRef::Home),
        Some(_) => Some(TeamRef::Away),
        None => None,
    };
    let robot = |team: u8, number: u8| side(team).map(|team| RobotRef { team, number });
    // match table: command → fault and how the log names it.
    match *command {
        ViewerCommand::KillRobot { team, robot: number } => {
            Some((FaultKind::Kill(robot(team, number)?), format!("viewer: kill {team}:{number}")))
        }
        ViewerCommand::ReviveRobot { team, robot: number } => {
            Some((FaultKind::Revive(robot(team, number)?), format!("viewer: revive {team}:{number}")))
        }
        ViewerCommand::PushRobot { team, robot: number, direction, speed } => Some((
            FaultKind::PushToward { robot: robot(team, number)?, direction, speed },
            format!("viewer: push {team}:{number} towards {:.0}° at {speed:.2} m/s", direction.to_degrees()),
        )),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_commands_become_faults_of_the_right_side() {
        let sides = [7, 3];
        let push = ViewerCommand::PushRobot { team: 3, robot: 2, direction: 1.0, speed: 1.5 };
        let (kind, text) = body_fault(sides, &push).unwrap_or_else(|| panic!("no fault"));
        assert_eq!(
            kind,
            FaultKind::PushToward { robot: RobotRef { team: TeamRef::Away, number: 2 }, direction: 1.0, speed: 1.5 }
        );
        assert!(text.contains("push 3:2 towards 57°"), "{text}");
        let kill = ViewerCommand::KillRobot { team: 7, robot: 1 };
        assert_eq!(
            body_fault(sides, &kill).map(|f| f.0),
            Some(FaultKind::Kill(RobotRef { team: TeamRef::Home, number: 1 }))
        );
        assert_eq!(body_fault(sides, &ViewerCommand::KillRobot { team: 9, robot: 1 }), None, "no such team");
        assert_eq!(body_fault(sides, &ViewerCommand::Step), None);
    }
}
