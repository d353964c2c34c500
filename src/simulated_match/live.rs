//! A whole match watched in the live viewer (`csbp sim --viewer`): the match of
//! [`super::play`], still on the paused-clock arbiter (the same deterministic simulation), with
//! a pacing observer after every body cycle that
//!
//! * holds virtual time to the page's speed (real time, ×N, paused, single steps),
//! * drains the page's operator commands and applies them through the operator's paths,
//! * sends a frame about 30 times a second of wall time — ground truth, each robot's belief of
//!   the ball and of its own pose (from its world model), the head pan, and the team packets
//!   delivered since the previous frame (noted by the simulated network) —,
//! * shows each robot's camera image with its vision's detections when the page asks (perception
//!   mode `rendered`; in mode `model` the page says there is no image), and
//! * writes a replay snapshot into the event log every 2 s of match time, and
//! * when the match is over, writes its report, serves it at `/report` (the page shows a link)
//!   and keeps the viewer up until Enter is pressed.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::io::Write;
use std::rc::Rc;
use std::time::{Duration, Instant};

use super::frame_log::FrameLogging;
use super::play::{play_seen, MatchOutcome, MatchSetup, Observer, Watched};
use crate::actors::paths::control::OperatorHandle;
use crate::actors::robot::Robot;
use crate::actors::strategy::{bring_back_order, strategy_for};
use crate::assembly::robot_config::TeamConfig;
use crate::log::{Event, EventLog};
use crate::replay::SnapshotWriter;
use crate::sim::run::Flow;
use crate::sim::world::World;
use crate::viewer::belief::belief_frame;
use crate::viewer::frame::PacketLine;
use crate::viewer::hello::{Hello, Mode};
use crate::viewer::labels::choice_of;
use crate::viewer::tracker::EventTracker;
use crate::viewer::world_frame::{self, body_fault, fill, initial_frame};
use crate::viewer::{serve, Frame, Pacer, SimSpeed, ViewerCommand, ViewerHandle};
use crate::vocabulary::ids::StrategyId;
use crate::vocabulary::robot::StrategyChoice;
use crate::world::WorldView;

/// Frames per second of wall time sent to the page.
const FRAMES_PER_SECOND: u64 = 30;
/// Match time between two replay snapshots in the log.
const SNAPSHOT_PERIOD_MS: u64 = 2_000;
/// How far virtual time may run ahead of what the wall clock allows when the simulation is
/// slower than the asked speed (no catching up in a burst afterwards).
const MAX_LEAD_MS: u64 = 100;
/// Longest single sleep of the pacing loop (keeps it responsive to commands).
const MAX_SLEEP: Duration = Duration::from_millis(4);

/// Writes the report page of a finished match from its events (`csbp sim --viewer` passes the
/// report layer's writer; this layer knows no report).
pub type ReportWriter = Box<dyn FnOnce(&MatchSetup, &[Event]) -> anyhow::Result<String>>;

/// Serves the viewer on 127.0.0.1:`port` (0: any free port), prints `viewer: <url>` on stdout
/// and plays the match at the page's pace; when the match is over, `report` writes the page the
/// viewer then serves at `/report`. `frames`: log the robots' camera frames (`--log-frames`).
pub fn play_with_viewer(
    setup: &MatchSetup,
    port: u16,
    report: ReportWriter,
    frames: Option<FrameLogging>,
) -> anyhow::Result<MatchOutcome> {
    let teams = [&setup.home, &setup.away]
        .iter()
        .map(|t| world_frame::team_info(t.team().number, &t.team().name, t.team().colour))
        .collect();
    let field = crate::viewer::hello::FieldGeometry::new(
        &setup.sim.field,
        setup.sim.ball.radius,
        setup.sim.physics.robot_radius,
    );
    let viewer = serve(port, Hello::new(Mode::Live, field, teams))?;
    println!("viewer: {}", viewer.url());
    std::io::stdout().flush()?;
    let strategies: BTreeMap<u8, StrategyId> =
        [&setup.home, &setup.away].iter().map(|t| (t.team().number, configured_strategy(t))).collect();
    let report = EndReport { setup: setup.clone(), limit_ms: setup.limit.map(|l| l.as_millis() as u64), write: report };
    play_seen(
        setup,
        Box::new(move |watched: &Watched<'_>| -> anyhow::Result<Observer> {
            show_cameras(&viewer, watched);
            let mut live = Live::new(viewer, watched.world, watched.robots, watched.views, strategies);
            let mut report = Some(report);
            Ok(Box::new(move |world: &mut World| {
                let flow = live.observe(world);
                let over =
                    report.as_ref().is_some_and(|r| world.is_over() || r.limit_ms.is_some_and(|l| world.now_ms() >= l));
                if let (true, Some(report)) = (over, report.take()) {
                    report.serve(&live.viewer, &live.log);
                }
                flow
            }))
        }),
        frames,
    )
}

/// Puts each robot's camera on the viewer's board; in perception mode `model` the robots get
/// percepts, not images, and the page says so.
pub fn show_cameras(viewer: &ViewerHandle, watched: &Watched<'_>) {
    let cameras = viewer.cameras();
    for (robot, sight) in watched.world.robots.iter().zip(watched.sights) {
        if let Some(sight) = sight {
            cameras.watch(robot.identity.team_number, robot.identity.number, sight.clone());
        }
    }
    cameras.set_no_image(
        "perception mode model: the robots receive analytic percepts, no camera image \
         (play with --perception rendered to see what the robots see)",
    );
}

/// The report written when the match is over.
struct EndReport {
    setup: MatchSetup,
    limit_ms: Option<u64>,
    write: ReportWriter,
}

impl EndReport {
    /// Writes the report from the log so far, serves it at `/report` and waits for Enter (or the
    /// end of standard input) before the viewer stops.
    fn serve(self, viewer: &ViewerHandle, log: &EventLog) {
        let events = log.events();
        match (self.write)(&self.setup, &events) {
            Ok(html) => {
                viewer.set_report(html);
                println!("match over; report: {}report (press Enter to stop the viewer)", viewer.url());
                let _ = std::io::stdout().flush();
                let mut line = String::new();
                let _ = std::io::stdin().read_line(&mut line);
            }
            Err(e) => tracing::warn!("viewer: the match report could not be written: {e}"),
        }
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
        StrategyChoice::OffensiveDefensive => StrategyId::OffensiveDefensive,
        StrategyChoice::TimeToBall => StrategyId::TimeToBall,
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
    /// Each robot's world model, in world order (its ball belief is drawn).
    views: Vec<WorldView>,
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
    fn new(
        viewer: ViewerHandle,
        world: &World,
        robots: &[Robot],
        views: &[WorldView],
        strategies: BTreeMap<u8, StrategyId>,
    ) -> Live {
        let period = Duration::from_millis(1000 / FRAMES_PER_SECOND);
        let sides = world_frame::sides(world);
        let tracker: Rc<RefCell<EventTracker>> = world_frame::track_log(&world.log, initial_frame(world, sides));
        // Noting deliveries changes nothing in the match (no draw, no order).
        world.network.borrow_mut().note_deliveries();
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
            views: views.to_vec(),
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
            // R-EXT-2: the running strategy adopts the same-id order and clears the bench.
            ViewerCommand::BringBack { team, robot } => {
                let choice = self.strategies.get(&team).copied().and_then(choice_of);
                if let (Some(control), Some((choice, goalkeeper))) = (self.control(team, robot), choice) {
                    control.operator.switch_strategy(bring_back_order(choice, goalkeeper));
                }
            }
            // The world's faults: whether a pushed robot falls is the simulator's draw; the
            // page's direction decides which way it falls and slides.
            ViewerCommand::KillRobot { .. } | ViewerCommand::ReviveRobot { .. } | ViewerCommand::PushRobot { .. } => {
                match body_fault(self.sides, &command) {
                    Some((kind, text)) => world.inject(kind, text),
                    None => tracing::warn!("viewer: no such robot in this match: {command:?}"),
                }
            }
            // Speed and steps went to the pacer; seeking is for replays.
            ViewerCommand::SetSpeed(_) | ViewerCommand::Step | ViewerCommand::Seek { .. } => {}
        }
    }

    fn control(&self, team: u8, robot: u8) -> Option<&Control> {
        self.controls.iter().find(|c| c.team == team && c.number == robot)
    }

    /// The tracker's picture with everything the world knows better filled in.
    fn snapshot_frame(&self, world: &World) -> Frame {
        let mut frame = self.tracker.borrow().frame.clone();
        frame.alarms.clear();
        frame.packets.clear();
        fill(&mut frame, world, self.sides);
        frame.speed = self.pacer.speed;
        self.fill_beliefs(&mut frame, world);
        frame
    }

    /// Each robot's own filtered ball and localisation belief, from its team's field frame.
    fn fill_beliefs(&self, frame: &mut Frame, world: &World) {
        for ((robot, sim), view) in frame.robots.iter_mut().zip(&world.robots).zip(&self.views) {
            let model = view.read();
            let end = world.end_of(sim.team);
            robot.ball_belief = model.own_ball.field.map(|b| end.to_absolute(b));
            robot.pose_belief = model.belief.map(|b| belief_frame(&b, end));
        }
    }

    fn frame(&self, world: &World) -> Frame {
        let mut frame = self.tracker.borrow_mut().take_frame();
        fill(&mut frame, world, self.sides);
        frame.speed = self.pacer.speed;
        self.fill_beliefs(&mut frame, world);
        // One line per sender, to every teammate that got its packet since the last frame.
        let mut lines: BTreeMap<(u8, u8), PacketLine> = BTreeMap::new();
        for (team, from, to) in world.network.borrow_mut().take_noted() {
            lines.entry((team, from)).or_insert_with(|| PacketLine::to_all(team, from)).add_receiver(to);
        }
        frame.packets.extend(lines.into_values());
        frame
    }
}
