//! Keeps a [`Frame`] up to date from the event log: ids, phase, half, score, falls, penalties,
//! ground-truth poses, alarms. The replay uses it between snapshots; a live match can feed it
//! through [`crate::log::EventLog::tap`] and only fill in what the log does not carry
//! (camera, ball beliefs, packets, captain) before sending the frame.

use crate::log::{Event, EventKind, MatchEvent};
use crate::sim::field::{AbsolutePose, AbsolutePosition};
use crate::viewer::frame::{Alarm, RobotState};
use crate::viewer::Frame;
use crate::vocabulary::ids::{Level, RoleId, ScenarioId, StrategyId};
use crate::world::GamePhase;

/// A frame kept current by events.
#[derive(Debug, Clone, PartialEq)]
pub struct EventTracker {
    pub frame: Frame,
    half_over: bool,
}

impl EventTracker {
    /// Starts from `initial` (teams and robots in world order).
    pub fn new(initial: Frame) -> EventTracker {
        EventTracker { frame: initial, half_over: false }
    }

    /// Applies one event; alarms it raises are added to `frame.alarms` (take them per frame).
    pub fn apply(&mut self, event: &Event) {
        apply(&mut self.frame, event, &mut self.half_over);
        if let Some(text) = alarm_text(event) {
            self.frame.alarms.push(Alarm { team: event.team, robot: event.robot, text });
        }
        self.frame.time_ms = self.frame.time_ms.max(event.time_ms);
    }

    /// The frame to send now; its alarms and packets are handed out once.
    pub fn take_frame(&mut self) -> Frame {
        let frame = self.frame.clone();
        self.frame.alarms.clear();
        self.frame.packets.clear();
        frame
    }
}

pub(crate) fn truth_pose(x_cm: i32, y_cm: i32, heading_mrad: i32) -> AbsolutePose {
    AbsolutePose::new(f64::from(x_cm) / 100.0, f64::from(y_cm) / 100.0, f64::from(heading_mrad) / 1000.0)
}

/// The page shows these events as alarms.
pub(crate) fn alarm_text(event: &Event) -> Option<String> {
    match &event.kind {
        EventKind::Match(MatchEvent::Hazard(text)) => Some(format!("hazard: {text}")),
        EventKind::Match(MatchEvent::StandUpFailed) => Some("stand-up failed".into()),
        EventKind::Match(MatchEvent::Invariant(name)) => Some(format!("invariant: {name}")),
        EventKind::Match(MatchEvent::Fault(text)) => Some(format!("fault: {text}")),
        _ => None,
    }
}

/// Applies one event to the frame.
pub(crate) fn apply(frame: &mut Frame, event: &Event, half_over: &mut bool) {
    let (team, id) = (event.team, event.robot);
    // match table: event → what it changes in the picture.
    match (&event.kind, event.level) {
        (EventKind::Id(scenario), Some(level)) => {
            if let Some(robot) = frame.robot_mut(team, id) {
                robot.ids.set(level, *scenario);
                if level == Level::Role {
                    robot.state.benched = robot.ids.role == Some(RoleId::Benched);
                }
            }
            if let (Level::Strategy, Some(ScenarioId::Strategy(strategy))) = (level, scenario) {
                if *strategy != StrategyId::Stopped {
                    if let Some(t) = frame.team_mut(team) {
                        t.strategy = Some(*strategy);
                    }
                }
                if let Some(robot) = frame.robot_mut(team, id) {
                    robot.state.stopped = *strategy == StrategyId::Stopped;
                }
            }
        }
        (EventKind::Match(MatchEvent::Phase(phase)), _) => {
            if frame.phase == GamePhase::Finished && *phase != GamePhase::Finished && !*half_over {
                *half_over = true;
                frame.first_half = false;
                for t in frame.teams.iter_mut() {
                    t.attacks = t.attacks.other();
                }
            }
            frame.phase = *phase;
        }
        (EventKind::Match(MatchEvent::Goal { team: scoring }), _) => {
            if let Some(t) = frame.team_mut(*scoring) {
                t.score = t.score.saturating_add(1);
            }
        }
        (EventKind::Match(MatchEvent::Fall(_)), _) => set_state(frame, team, id, |s| s.fallen = true),
        (EventKind::Match(MatchEvent::StoodUp), _) => set_state(frame, team, id, |s| s.fallen = false),
        (EventKind::Match(MatchEvent::Penalised), _) => set_state(frame, team, id, |s| s.penalised = true),
        (EventKind::Match(MatchEvent::Unpenalised), _) => set_state(frame, team, id, |s| s.penalised = false),
        (EventKind::Match(MatchEvent::BallOut), _) => frame.ball = None,
        (EventKind::Match(MatchEvent::BallPlaced { x_cm, y_cm }), _) => {
            frame.ball = Some(AbsolutePosition::new(f64::from(*x_cm) / 100.0, f64::from(*y_cm) / 100.0));
        }
        (EventKind::Match(MatchEvent::GroundTruth { ball, robots }), _) => {
            if robots.len() == frame.robots.len() {
                for (robot, &(x, y, heading)) in frame.robots.iter_mut().zip(robots) {
                    robot.pose = truth_pose(x, y, heading);
                }
            }
            if frame.ball.is_some() {
                frame.ball = Some(AbsolutePosition::new(f64::from(ball.0) / 100.0, f64::from(ball.1) / 100.0));
            }
        }
        _ => {}
    }
}

fn set_state(frame: &mut Frame, team: u8, id: u8, change: impl FnOnce(&mut RobotState)) {
    if let Some(robot) = frame.robot_mut(team, id) {
        change(&mut robot.state);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::viewer::frame::{CameraView, RobotFrame, TeamFrame};
    use crate::world::percepts::GoalColour;

    fn event(time_ms: u64, team: u8, robot: u8, level: Option<Level>, kind: EventKind) -> Event {
        Event { time_ms, team, robot, level, kind }
    }

    #[test]
    fn events_update_the_frame_and_alarms_are_handed_out_once() {
        let team = |team, attacks| TeamFrame { team, attacks, score: 0, strategy: None, captain: None };
        let mut tracker = EventTracker::new(Frame {
            teams: vec![team(4, GoalColour::Yellow), team(8, GoalColour::Blue)],
            robots: vec![RobotFrame::new(4, 1, AbsolutePose::default(), CameraView::default())],
            ball: Some(AbsolutePosition::default()),
            first_half: true,
            ..Frame::default()
        });
        let role = |r| EventKind::Id(Some(ScenarioId::Role(r)));
        tracker.apply(&event(10, 4, 1, Some(Level::Role), role(RoleId::Benched)));
        tracker.apply(&event(
            20,
            4,
            1,
            Some(Level::Strategy),
            EventKind::Id(Some(ScenarioId::Strategy(StrategyId::Naive))),
        ));
        tracker.apply(&event(30, 8, 2, None, EventKind::Match(MatchEvent::Goal { team: 8 })));
        tracker.apply(&event(40, 4, 1, None, EventKind::Match(MatchEvent::Hazard("kick while lying".into()))));
        tracker.apply(&event(50, 0, 0, None, EventKind::Match(MatchEvent::Phase(GamePhase::Finished))));
        tracker.apply(&event(60, 0, 0, None, EventKind::Match(MatchEvent::Phase(GamePhase::Initial))));
        tracker.apply(&event(
            70,
            0,
            0,
            None,
            EventKind::Match(MatchEvent::GroundTruth { ball: (50, -20), robots: vec![(100, 0, 1571)] }),
        ));
        let frame = tracker.take_frame();
        let robot = &frame.robots[0];
        assert!(robot.state.benched);
        assert_eq!(robot.ids.role, Some(RoleId::Benched));
        assert_eq!(frame.team(4).and_then(|t| t.strategy), Some(StrategyId::Naive));
        assert_eq!(frame.team(8).map(|t| t.score), Some(1));
        assert_eq!(frame.alarms, vec![Alarm { team: 4, robot: 1, text: "hazard: kick while lying".into() }]);
        assert!(!frame.first_half, "a new phase after FINISHED starts the second half");
        assert_eq!(frame.team(4).map(|t| t.attacks), Some(GoalColour::Blue), "ends swapped");
        assert!((robot.pose.position.x - 1.0).abs() < 1e-9 && (robot.pose.heading - 1.571).abs() < 1e-9);
        assert_eq!(frame.ball, Some(AbsolutePosition::new(0.5, -0.2)));
        assert_eq!(frame.time_ms, 70);
        assert!(tracker.take_frame().alarms.is_empty(), "alarms go out once");
    }
}
