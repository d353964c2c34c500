//! A whole match watched in the live viewer (`csbp sim --viewer`): the match of
//! [`super::play`], still on the paused-clock arbiter (the same deterministic simulation), with
//! a pacing observer after every body cycle that
//!
//! * holds virtual time to the page's speed (real time, ×N, paused, single steps),
//! * drains the page's operator commands and applies them through the operator's paths,
//! * sends a frame about 30 times a second of wall time, and
//! * writes a replay snapshot into the event log every 2 s of match time.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::io::Write;
use std::rc::Rc;
use std::time::{Duration, Instant};

use super::play::{play_live, MatchOutcome, MatchSetup, Observer};
use crate::actors::paths::control::OperatorHandle;
use crate::actors::paths::identification::StrategyId;
use crate::actors::robot::Robot;
use crate::actors::strategy::strategy_for;
use crate::config::{StrategyChoice, TeamColour, TeamConfig};
use crate::log::{EventKind, EventLog, MatchEvent};
use crate::replay::SnapshotWriter;
use crate::sim::faults::{FaultKind, RobotRef, TeamRef};
use crate::sim::run::Flow;
use crate::sim::world::World;
use crate::viewer::frame::{Alarm, CameraView, Captain, RobotFrame, TeamFrame};
use crate::viewer::hello::{FieldGeometry, Hello, Mode, TeamInfo};
use crate::viewer::tracker::EventTracker;
use crate::viewer::{serve, Frame, Pacer, SimSpeed, ViewerCommand, ViewerHandle};

/// Frames per second of wall time sent to the page.
const FRAMES_PER_SECOND: u64 = 30;
/// Match time between two replay snapshots in the log.
const SNAPSHOT_PERIOD_MS: u64 = 2_000;
/// How far virtual time may run ahead of what the wall clock allows when the simulation is
/// slower than the asked speed (no catching up in a burst afterwards).
const MAX_LEAD_MS: u64 = 100;
/// Longest single sleep of the pacing loop (keeps it responsive to commands).
const MAX_SLEEP: Duration = Duration::from_millis(4);

/// Serves the viewer on 127.0.0.1:`port` (0: any free port), prints `viewer: <url>` on stdout
/// and plays the match at the page's pace.
pub fn play_with_viewer(setup: &MatchSetup, port: u16) -> anyhow::Result<MatchOutcome> {
    let teams = [&setup.home, &setup.away]
        .iter()
        .map(|t| TeamInfo { team: t.team().number, name: t.team().name.clone(), colour: css_colour(t).into() })
        .collect();
    let field = FieldGeometry::new(&setup.sim.field, setup.sim.ball.radius, setup.sim.physics.robot_radius);
    let viewer = serve(port, Hello::new(Mode::Live, field, teams))?;
    println!("viewer: {}", viewer.url());
    std::io::stdout().flush()?;
    let strategies: BTreeMap<u8, StrategyId> =
        [&setup.home, &setup.away].iter().map(|t| (t.team().number, configured_strategy(t))).collect();
    play_live(
        setup,
        Box::new(move |world: &World, robots: &[Robot]| -> anyhow::Result<Observer> {
            let mut live = Live::new(viewer, world, robots, strategies);
            Ok(Box::new(move |world: &mut World| live.observe(world)))
        }),
    )
}

fn css_colour(team: &TeamConfig) -> &'static str {
    match team.team().colour {
        TeamColour::Blue => "#1e88e5",
        TeamColour::Red => "#e53935",
    }
}

/// The strategy id a team's configuration starts with.
fn configured_strategy(team: &TeamConfig) -> StrategyId {
    let goalkeeper = team.team().goalkeeper_subtree;
    match team.team().strategy {
        StrategyChoice::StrikerTwoWings => StrategyId::StrikerTwoWings { goalkeeper },
        StrategyChoice::StrikerWingSupporter => StrategyId::StrikerWingSupporter { goalkeeper },
        StrategyChoice::Naive => StrategyId::Naive,
        StrategyChoice::Static => StrategyId::Static,
    }
}

/// The configuration choice behind a strategy id (None: `Stopped`, which is not a strategy).
fn choice_of(strategy: StrategyId) -> Option<(StrategyChoice, bool)> {
    match strategy {
        StrategyId::Stopped => None,
        StrategyId::StrikerTwoWings { goalkeeper } => Some((StrategyChoice::StrikerTwoWings, goalkeeper)),
        StrategyId::StrikerWingSupporter { goalkeeper } => Some((StrategyChoice::StrikerWingSupporter, goalkeeper)),
        StrategyId::Naive => Some((StrategyChoice::Naive, false)),
        StrategyId::Static => Some((StrategyChoice::Static, false)),
    }
}

/// One robot the operator controls.
struct Control {
    team: u8,
    number: u8,
    operator: OperatorHandle,
}

/// The pacing observer.
struct Live {
    viewer: ViewerHandle,
    pacer: Pacer,
    tracker: Rc<RefCell<EventTracker>>,
    controls: Vec<Control>,
    /// The strategy each team runs (StartRobot switches it back on).
    strategies: BTreeMap<u8, StrategyId>,
    /// Team number of the home (index 0) and away (index 1) side.
    sides: [u8; 2],
    snapshots: SnapshotWriter,
    log: EventLog,
    /// Virtual time the wall clock allows so far.
    allowed_ms: u64,
    last_wall: Instant,
    next_frame: Instant,
    period: Duration,
}

impl Live {
    fn new(viewer: ViewerHandle, world: &World, robots: &[Robot], strategies: BTreeMap<u8, StrategyId>) -> Live {
        let period = Duration::from_millis(1000 / FRAMES_PER_SECOND);
        let sides = [0, 1]
            .map(|side| world.robots.iter().find(|r| r.team == side).map_or(side as u8, |r| r.identity.team_number));
        let tracker = Rc::new(RefCell::new(EventTracker::new(initial_frame(world, sides))));
        let tap = tracker.clone();
        world.log.tap(Box::new(move |event| {
            let mut tracker = tap.borrow_mut();
            tracker.apply(event);
            // What the tracker does not follow: the captain election and the benched robots' alarms.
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
        // Robots come in world order.
        let controls = world
            .robots
            .iter()
            .zip(robots)
            .map(|(r, robot)| Control {
                team: r.identity.team_number,
                number: r.identity.number,
                operator: robot.operator(),
            })
            .collect();
        let now = Instant::now();
        Live {
            viewer,
            pacer: Pacer::new(SimSpeed::RealTime, period.as_millis() as u64),
            tracker,
            controls,
            strategies,
            sides,
            snapshots: SnapshotWriter::new(SNAPSHOT_PERIOD_MS),
            log: world.log.clone(),
            allowed_ms: world.now_ms(),
            last_wall: now,
            next_frame: now,
            period,
        }
    }

    /// After every body cycle. This is the driver loop of the simulation (not an actor): it
    /// sleeps the thread (std::thread::sleep) while virtual time is ahead of what the page's
    /// speed allows; no actor runs meanwhile and the paused clock does not move.
    fn observe(&mut self, world: &mut World) -> Flow {
        if self.snapshots.due(world.now_ms()) {
            let frame = self.snapshot_frame(world);
            self.snapshots.offer(&self.log, &frame);
        }
        loop {
            while let Ok(command) = self.viewer.commands.try_recv() {
                tracing::info!("viewer command: {command:?}");
                if !self.pacer.apply(&command) {
                    self.apply(world, command);
                }
            }
            let now = Instant::now();
            self.allowed_ms += self.pacer.advance(now - self.last_wall);
            self.last_wall = now;
            let sim_ms = world.now_ms();
            self.allowed_ms = self.allowed_ms.min(sim_ms + MAX_LEAD_MS);
            if now >= self.next_frame {
                let frame = self.frame(world);
                self.viewer.send_frame(frame);
                self.next_frame = now + self.period;
            }
            if sim_ms < self.allowed_ms {
                return Flow::Continue;
            }
            std::thread::sleep(self.next_frame.saturating_duration_since(Instant::now()).min(MAX_SLEEP));
        }
    }

    /// An operator command from the page.
    fn apply(&mut self, world: &mut World, command: ViewerCommand) {
        // match table: command → the operator's path it takes.
        match command {
            ViewerCommand::SwitchStrategy { team, strategy } => match choice_of(strategy) {
                Some((choice, goalkeeper)) => {
                    self.strategies.insert(team, strategy);
                    for control in self.controls.iter().filter(|c| c.team == team) {
                        control.operator.switch_strategy(strategy_for(choice, goalkeeper));
                    }
                }
                None => self.controls.iter().filter(|c| c.team == team).for_each(|c| c.operator.stop()),
            },
            ViewerCommand::StopRobot { team, robot } => {
                if let Some(control) = self.control(team, robot) {
                    control.operator.stop();
                }
            }
            ViewerCommand::StartRobot { team, robot } => {
                let choice = self.strategies.get(&team).copied().and_then(choice_of);
                if let (Some(control), Some((choice, goalkeeper))) = (self.control(team, robot), choice) {
                    control.operator.switch_strategy(strategy_for(choice, goalkeeper));
                }
            }
            ViewerCommand::KillRobot { team, robot } => self.inject(world, team, robot, "kill", FaultKind::Kill),
            ViewerCommand::ReviveRobot { team, robot } => self.inject(world, team, robot, "revive", FaultKind::Revive),
            // The world's push fault: whether the robot falls is the simulator's draw, so the
            // page's direction and speed are not used.
            ViewerCommand::PushRobot { team, robot, .. } => self.inject(world, team, robot, "push", FaultKind::Push),
            // Speed and steps went to the pacer; seeking is for replays.
            ViewerCommand::SetSpeed(_) | ViewerCommand::Step | ViewerCommand::Seek { .. } => {}
        }
    }

    fn control(&self, team: u8, robot: u8) -> Option<&Control> {
        self.controls.iter().find(|c| c.team == team && c.number == robot)
    }

    fn inject(&self, world: &mut World, team: u8, number: u8, name: &str, kind: fn(RobotRef) -> FaultKind) {
        let side = match self.sides.iter().position(|&t| t == team) {
            Some(0) => TeamRef::Home,
            Some(_) => TeamRef::Away,
            None => {
                tracing::warn!("viewer: no team {team} in this match");
                return;
            }
        };
        world.inject(kind(RobotRef { team: side, number }), format!("viewer: {name} {team}:{number}"));
    }

    /// The tracker's picture with everything the world knows better filled in.
    fn snapshot_frame(&self, world: &World) -> Frame {
        let mut frame = self.tracker.borrow().frame.clone();
        frame.alarms.clear();
        frame.packets.clear();
        fill(&mut frame, world, self.sides);
        frame.speed = self.pacer.speed;
        frame
    }

    fn frame(&self, world: &World) -> Frame {
        let mut frame = self.tracker.borrow_mut().take_frame();
        fill(&mut frame, world, self.sides);
        frame.speed = self.pacer.speed;
        frame
    }
}

/// Teams (home, away) and robots in world order, standing where the world put them.
fn initial_frame(world: &World, sides: [u8; 2]) -> Frame {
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

/// Ground truth, game state and score from the world (exact, every frame).
fn fill(frame: &mut Frame, world: &World, sides: [u8; 2]) {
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
        robot.state.fallen = sim.body.down() || !sim.powered;
        robot.state.dead = !sim.powered;
        robot.state.penalised = sim.removed;
    }
    frame.ball = world.ball_in_play.then_some(world.ball.position);
}
