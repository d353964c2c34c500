//! One whole match in one process: the simulated world and both teams' full planning stacks
//! (four levels each, team communication through the simulated network, the game state from
//! GameController packets), all on one actix arbiter on tokio's paused clock. A match is a
//! pure function of its configurations and seed.

use std::cell::RefCell;
use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::PathBuf;
use std::rc::Rc;
use std::time::Duration;

use anyhow::Context as _;
use serde::Serialize;

use super::frame_log::{FrameLog, FrameLogging};
use super::metrics::{Metrics, MetricsTracker};
use crate::actors::robot::{Robot, RobotSetup};
use crate::assembly::localisation_side::{localiser_for, LocalisingPerception};
use crate::assembly::robot_config::{RobotConfig, TeamConfig};
use crate::assembly::robot_vision::load_vision;
use crate::assembly::sight::SightSlot;
use crate::assembly::stack_attachment::StackAttachment;
use crate::assembly::wiring;
use crate::clock::Clock;
use crate::log::{Event, EventLog};
use crate::net::game_controller::receiver::GcOutcome;
use crate::sim::config::SimConfig;
use crate::sim::engine_body::EngineBody;
use crate::sim::faults::FaultSpec;
use crate::sim::metrics::MatchResult;
use crate::sim::perception_mode::PerceptionMode;
use crate::sim::world::{default_start_pose, TeamInfo, World};
use crate::world::WorldChange;
use crate::world::WorldView;

/// Everything a match is a function of.
#[derive(Clone)]
pub struct MatchSetup {
    pub home: TeamConfig,
    pub away: TeamConfig,
    pub sim: SimConfig,
    pub seed: u64,
    pub faults: Vec<FaultSpec>,
    /// Stop after this much match time (None: play the whole match).
    pub limit: Option<Duration>,
    /// Write the event log to this file.
    pub log_file: Option<PathBuf>,
    /// Hand the decoded event log back in the outcome (scenario tests read it).
    pub keep_events: bool,
    /// The robots' vision parameters in perception mode `rendered` (None: the shipped
    /// `configs/vision/vision.toml`, whose colour tables each robot loads at start).
    pub vision_file: Option<PathBuf>,
}

/// What a match produced.
#[derive(Debug, Clone, Serialize)]
pub struct MatchOutcome {
    pub home: String,
    pub away: String,
    pub result: MatchResult,
    pub metrics: Metrics,
    pub wall_seconds: f64,
    /// The event log, when `MatchSetup::keep_events` asked for it.
    #[serde(skip)]
    pub events: Option<Vec<Event>>,
}

/// The address the simulated GameController sends from (robots check it like a real one).
const REFEREE: SocketAddr = SocketAddr::new(IpAddr::V4(Ipv4Addr::new(10, 0, 0, 1)), 3838);

/// Plays a match to its end (or to `setup.limit`).
pub fn play(setup: &MatchSetup) -> anyhow::Result<MatchOutcome> {
    play_with(setup, None, None)
}

/// [`play`], logging what the robots' cameras saw (`csbp sim --log-frames`, perception mode
/// `rendered`).
pub fn play_logging_frames(setup: &MatchSetup, frames: Option<FrameLogging>) -> anyhow::Result<MatchOutcome> {
    play_with(setup, None, frames)
}

/// What [`play_live`] calls after every body cycle (see [`crate::sim::run::run_observed`]).
pub type Observer = Box<dyn FnMut(&mut World) -> crate::sim::run::Flow>;

/// Builds the observer once the world and the robots (in world order) are assembled.
pub type MakeObserver<'a> = Box<dyn FnOnce(&World, &[Robot]) -> anyhow::Result<Observer> + 'a>;

/// Like [`MakeObserver`], also given each robot's world model (in world order) to read.
pub type MakeWatcher<'a> = Box<dyn FnOnce(&World, &[Robot], &[WorldView]) -> anyhow::Result<Observer> + 'a>;

/// What an observer of the whole match may look at, every robot in world order.
pub struct Watched<'a> {
    pub world: &'a World,
    pub robots: &'a [Robot],
    /// Each robot's world model.
    pub views: &'a [WorldView],
    /// What each robot's vision last saw (None: the robot receives model percepts, no image).
    pub sights: &'a [Option<SightSlot>],
}

/// Like [`MakeWatcher`], given everything of [`Watched`].
pub type MakeSeer<'a> = Box<dyn FnOnce(&Watched<'_>) -> anyhow::Result<Observer> + 'a>;

/// [`play`] with an observer of every body cycle.
pub fn play_live(setup: &MatchSetup, make: MakeObserver<'_>) -> anyhow::Result<MatchOutcome> {
    play_with(setup, Some(Box::new(move |watched: &Watched<'_>| make(watched.world, watched.robots))), None)
}

/// [`play_live`] for an observer that reads the robots' beliefs.
pub fn play_watched(setup: &MatchSetup, make: MakeWatcher<'_>) -> anyhow::Result<MatchOutcome> {
    play_with(
        setup,
        Some(Box::new(move |watched: &Watched<'_>| make(watched.world, watched.robots, watched.views))),
        None,
    )
}

/// [`play_watched`] for an observer that also reads what the robots saw (the live viewer,
/// `crate::simulated_match::live`), logging the robots' camera frames if `frames` asks for it.
pub fn play_seen(setup: &MatchSetup, make: MakeSeer<'_>, frames: Option<FrameLogging>) -> anyhow::Result<MatchOutcome> {
    play_with(setup, Some(make), frames)
}

fn play_with(
    setup: &MatchSetup,
    make: Option<MakeSeer<'_>>,
    frames: Option<FrameLogging>,
) -> anyhow::Result<MatchOutcome> {
    let started = std::time::Instant::now();
    let system = crate::actor_system::paused_system();
    let outcome = system.block_on(play_on_arbiter(setup, make, frames));
    let (result, metrics, events) = outcome?;
    Ok(MatchOutcome {
        home: setup.home.team().name.clone(),
        away: setup.away.team().name.clone(),
        result,
        metrics,
        wall_seconds: started.elapsed().as_secs_f64(),
        events: setup.keep_events.then_some(events),
    })
}

async fn play_on_arbiter(
    setup: &MatchSetup,
    make: Option<MakeSeer<'_>>,
    frames: Option<FrameLogging>,
) -> anyhow::Result<(MatchResult, Metrics, Vec<Event>)> {
    let clock = Clock::start();
    let teams = [setup.home.team().number, setup.away.team().number];
    let members: Vec<(u8, u8)> = [&setup.home, &setup.away]
        .iter()
        .flat_map(|t| t.robots.iter().map(|r| (r.team.number, r.robot.number)))
        .collect();
    // The log keeps its events in memory only for those who read them back: the caller
    // (`keep_events`) and observers (the live viewer's snapshots and end report). The metrics
    // are taken from the log's tap as the events are recorded, so a plain match holds neither
    // the encoded log nor a decoded copy of it (the hash and the log file are the same).
    let log = if setup.keep_events || make.is_some() { EventLog::in_memory() } else { EventLog::hash_only() };
    let tracker = Rc::new(RefCell::new(MetricsTracker::new(&teams, &members)));
    let feed = tracker.clone();
    log.tap(Box::new(move |event| feed.borrow_mut().observe(event)));
    if let Some(path) = &setup.log_file {
        let file = std::fs::File::create(path).with_context(|| format!("{}: cannot create the log", path.display()))?;
        log.set_sink(Box::new(std::io::BufWriter::new(file)));
    }
    let info = |team: &TeamConfig| TeamInfo { number: team.team().number, colour: team.team().colour };
    let mut world = World::new(
        setup.sim.clone(),
        setup.seed,
        info(&setup.home),
        info(&setup.away),
        clock,
        log.clone(),
        &setup.faults,
    )
    .map_err(|e| anyhow::anyhow!("the simulation cannot start: {e}"))?;

    let (mut robots, mut views, mut sights) = (Vec::new(), Vec::new(), Vec::new());
    for (side, team) in [&setup.home, &setup.away].into_iter().enumerate() {
        let keeper = team.robots.iter().find(|r| r.robot.goal_keeper).map(|r| r.robot.number);
        for config in &team.robots {
            let (robot, view, sight) = add_robot(&mut world, side, config, keeper, clock, &log, setup)?;
            robots.push(robot);
            views.push(view);
            sights.push(sight);
        }
    }
    let mut frame_log = frames.map(|logging| FrameLog::new(logging, &world, &views, &sights));
    let world = Rc::new(RefCell::new(world));
    let mut observe = match make {
        None => None,
        Some(make) => {
            let watched = Watched { world: &world.borrow(), robots: &robots, views: &views, sights: &sights };
            Some(make(&watched)?)
        }
    };
    let result = match (&mut observe, &mut frame_log) {
        (None, None) => crate::sim::run::run(world.clone(), setup.limit).await,
        (observe, frame_log) => {
            let mut both = |world: &mut World| {
                if let Some(frame_log) = frame_log.as_mut() {
                    frame_log.observe(world);
                }
                match observe.as_mut() {
                    Some(observe) => observe(world),
                    None => crate::sim::run::Flow::Continue,
                }
            };
            crate::sim::run::run_observed(world.clone(), setup.limit, &mut both).await
        }
    };
    drop(observe);
    log.flush();
    let end_ms = (result.sim_seconds * 1000.0).round() as u64;
    let metrics = std::mem::take(&mut *tracker.borrow_mut()).finish(end_ms);
    let events = if setup.keep_events { log.events() } else { Vec::new() };
    drop(robots);
    Ok((result, metrics, events))
}

/// Builds one robot: its simulated body through the real hardware layer, its planning stack,
/// its team communication (with the captain actor in captain mode, R-EXT-1) and its
/// game-state side, and attaches them to the world. `keeper`: the team's robot marked goalkeeper.
/// Returns the stack, a view of its world model and, when it sees pixels, the slot of what it saw.
fn add_robot(
    world: &mut World,
    side: usize,
    config: &RobotConfig,
    keeper: Option<u8>,
    clock: Clock,
    log: &EventLog,
    setup: &MatchSetup,
) -> anyhow::Result<(Robot, WorldView, Option<SightSlot>)> {
    let seed = setup.seed;
    let identity = config.identity();
    // The robot's own vision when it perceives from pixels, loaded before anything starts: a
    // missing or corrupt colour table stops the match here, naming the file.
    let vision = match setup.sim.perception.mode {
        PerceptionMode::Model => None,
        PerceptionMode::Rendered => {
            // The camera's calibration: the simulated camera's lens and mount.
            let camera = crate::sim::render::Renderer::for_profile(identity.generation, &setup.sim)?;
            let (lens, mount) = (*camera.lens(), camera.mount());
            Some(load_vision(identity, lens, mount, setup.vision_file.as_deref()).map_err(|e| {
                anyhow::anyhow!("robot {} of team {}: vision: {e:#}", identity.number, config.team.name)
            })?)
        }
    };
    let sight = vision.is_some().then(SightSlot::new);
    let who = || format!("robot {} of team {}", identity.number, config.team.name);
    let offsets = crate::assembly::robot_offsets::robot_offsets(config)
        .map_err(|e| anyhow::anyhow!("{}: {}: {e}", who(), crate::assembly::robot_offsets::OFFSETS_KEY))?;
    let hardware = EngineBody::shipped_with_offsets(identity.generation, offsets)
        .map_err(|e| anyhow::anyhow!("{}: body: {e}", who()))?;
    let start = default_start_pose(identity.number, identity.goal_keeper);
    let handles = world.add_robot(side, identity, Box::new(hardware), start);
    let model = crate::world::WorldModelHandles::new(identity);
    let robot = Robot::spawn(RobotSetup {
        identity,
        params: config.planning.clone(),
        clock,
        world: model.view.clone(),
        body: Box::new(handles.body_port),
        log: log.clone(),
        seed: wiring::robot_seed(seed, identity.team_number, identity.number),
    });

    // Team communication (the baseline `naive` plays without it), with the captain actor in
    // captain mode (R-EXT-1): the same wiring as a robot process (`assembly::wiring`).
    let team_side = wiring::start_team_side(wiring::TeamSideSetup {
        config,
        clock,
        world: model.view.clone(),
        network: model.network,
        robot: &robot,
        sink: Box::new(handles.packet_sink),
        first_sequence: 0,
        keeper,
        log,
    })
    .map_err(|e| anyhow::anyhow!("robot {} of team {}: network: {e}", identity.number, config.team.name))?;
    let (team_inbox, captain_plan) = match team_side {
        Some(side) => (Some(side.comm.recipient()), side.captain_plan),
        None => (None, None),
    };

    // The game-state side: GameController packets → world model → the levels.
    let mut receiver = wiring::game_controller_receiver(config);
    let game_state = model.game_state;
    let notify = robot.clone();
    let game_controller = Box::new(move |bytes: &[u8]| {
        if let GcOutcome::Applied { state, changed } = receiver.receive(bytes, REFEREE, clock.now()) {
            game_state.set(state);
            if changed {
                notify.world_changed(WorldChange::Game);
            }
        }
    });

    world.attach(
        handles.index,
        Box::new(StackAttachment {
            robot: robot.clone(),
            perception: LocalisingPerception {
                writer: model.perception,
                localiser: localiser_for(config, wiring::robot_seed(seed, identity.team_number, identity.number)),
                old_weight: config.planning.position_filter_old_weight,
            },
            clock,
            team_inbox,
            game_controller,
            vision,
            sight: sight.clone(),
        }),
    );
    robot.operator().switch_strategy(wiring::strategy_for_robot(config, captain_plan));
    Ok((robot, model.view, sight))
}
