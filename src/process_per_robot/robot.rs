//! One robot's whole stack in its own process (`csbp robot`): the four levels
//! ([`Robot::spawn`]), team communication over real UDP multicast, the GameController link on
//! UDP, and the body — the motion engine on the real-time thread (`hw::realtime`) driving a
//! servo bus:
//!
//! * under `csbp world` ([`BodyLink::World`]) the bus is the world link
//!   ([`RemoteServoBus`]: Dynamixel bytes to the world's emulated chain, the sensor devices
//!   on it too); the camera is the world's frame stream in perception mode `rendered` (pixels,
//!   which the robot's own vision reads), or the world's percepts in mode `model`; the robot
//!   tells the world what its engine intends ([`EngineStatus`]) for the world's physics;
//! * on a real robot ([`BodyLink::Serial`]) the bus is the serial line and the camera the one
//!   `--camera` names, its frames stamped with the head angles measured by the head servos.
//!
//! The same assembly as the in-process match (`arena::play::add_robot`), over real sockets:
//! the team side and the GameController receiver come from [`crate::assembly::wiring`], shared by both.
//! SIGINT/SIGTERM: the walk stops (the real-time thread settles it), the report is written,
//! the log flushed, and `run` returns `Ok`.
//!
//! One file over 400 lines: `run_stack` is the order of the start-up and the shutdown, and the
//! body port and poller it wires are read with it; the steps themselves live in `robot_start`
//! and the camera side in `robot_camera`.

use std::cell::{Cell, RefCell};
use std::net::{Ipv4Addr, SocketAddr};
use std::path::PathBuf;
use std::rc::Rc;
use std::time::Duration;

use actix::{Actor, AsyncContext, Context};
use anyhow::Context as _;

use super::camera_reader::{self, CameraSetup, CameraSpec};
use super::camera_tap::CameraTap;
use super::config::ProcessConfig;
use super::link::{EngineStatus, Message, RemoteServoBus, RobotKey, MAX_DATAGRAM};
use super::report::{GetReport, ReportRecorder};
use super::robot_camera::{receive_camera, robot_vision, CameraSide, ProcessCounts};
pub use super::robot_start::check_only;
use super::robot_start::{open_log, start_body, start_game_controller, start_team_network};
use super::shutdown::ShutdownSignals;
use super::table_watch::TableWatch;
use crate::actors::robot::{Robot, RobotSetup};
use crate::assembly::localisation_side::{localiser_for, LocalisingPerception};
use crate::assembly::robot_config::RobotConfig;
use crate::assembly::wiring;
use crate::clock::Clock;
use crate::hw::bus::ServoBus;
use crate::hw::camera::{HeadJoints, HeadReadback};
use crate::hw::engine::EngineMode;
use crate::hw::realtime::{BodyHardware, RealtimeBody};
use crate::net::game_controller::link::GetGameControllerCounters;
use crate::net::team::GetCounters;
use crate::vocabulary::body::{BodyCommand, BodyEvent, BodyPort, Side, StaticMotion};
use crate::world::BodySensors;
use crate::world::WorldChange;

/// Where the body is.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BodyLink {
    /// Simulated by `csbp world` at this address (loopback).
    World(SocketAddr),
    /// The servo bus on this serial device.
    Serial(String),
}

/// What a robot process is started with.
pub struct RobotOptions {
    pub config: RobotConfig,
    /// The team's robot marked goalkeeper (from its robot files; the captain needs it before the
    /// keeper's first packet shows its Goalkeeper role id). None: no keeper, or not known.
    pub keeper: Option<u8>,
    pub body: BodyLink,
    pub process: ProcessConfig,
    /// Write the event log here.
    pub log: Option<PathBuf>,
    /// Write the JSON exit report here.
    pub report: Option<PathBuf>,
    /// Serve this robot's own view in the live viewer on this port of 127.0.0.1 (0: any free port).
    pub viewer: Option<u16>,
    /// Read frames from this V4L2 device or recorded frame file (`--camera`).
    pub camera: Option<String>,
    /// Publish the camera's frames for the calibration page on this address (`--camera-tap`).
    pub camera_tap: Option<SocketAddr>,
}

/// Runs the robot until SIGINT or SIGTERM.
pub fn run(options: RobotOptions) -> anyhow::Result<()> {
    let system = crate::actor_system::real_time_system();
    system.block_on(async {
        let result = run_stack(options).await;
        if result.is_err() {
            // A start-up step failed after earlier steps had started actors: let them start
            // inside the runtime (an actor first polled while the runtime shuts down panics with
            // "no reactor running"), then stop with the step's error alone.
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
        result
    })
}

/// The engine on the real-time thread, shared by the Motion level's port and the poller;
/// taken out at shutdown.
type SharedBody = Rc<RefCell<Option<RealtimeBody>>>;

/// The steps of a robot process, in order: log, body, planning stack, the world's side,
/// team network, GameController, report and viewer; then wait for a signal and shut down.
async fn run_stack(options: RobotOptions) -> anyhow::Result<()> {
    let mut signals = ShutdownSignals::install().context("cannot install the SIGINT/SIGTERM handlers")?;
    let config = &options.config;
    let identity = config.identity();
    let key = RobotKey { team: identity.team_number, robot: identity.number };
    let who = format!("robot {} of team {}", identity.number, config.team.name);
    let clock = Clock::start();
    let log = open_log(&options)?;
    let Some((body, world_link)) = start_body(&options, key, &who, &mut signals).await? else {
        return Ok(());
    };
    let body: SharedBody = Rc::new(RefCell::new(Some(body)));
    let kick: Rc<Cell<Option<Side>>> = Rc::default();
    let counts: Rc<RefCell<ProcessCounts>> = Rc::default();
    // A real robot tells its operator what its body does (the world's viewer does that otherwise).
    let console = matches!(options.body, BodyLink::Serial(_));

    // The planning stack.
    let model = crate::world::WorldModelHandles::new(identity);
    let robot = Robot::spawn(RobotSetup {
        identity,
        params: config.planning.clone(),
        clock,
        world: model.view.clone(),
        body: Box::new(SharedPort { body: body.clone(), kick: kick.clone(), console, counts: counts.clone() }),
        log: log.clone(),
        seed: wiring::robot_seed(0, identity.team_number, identity.number),
    });

    // The perception side: frames and the engine's sensing into the world model, through the
    // robot's own localisation.
    let perception = Rc::new(RefCell::new(LocalisingPerception {
        writer: model.perception,
        localiser: localiser_for(config, wiring::robot_seed(0, identity.team_number, identity.number)),
        old_weight: config.planning.position_filter_old_weight,
    }));

    // The world's side: frames in, the engine's intentions out.
    let mut tasks = Vec::new();
    let control = match world_link {
        Some((control, world)) => {
            let control = Rc::new(control);
            tasks.push(actix_rt::spawn(receive_world(control.clone(), perception.clone(), robot.clone(), clock)));
            Some((control, world))
        }
        None => None,
    };
    // The camera: `--camera`, or the world's frame stream; the robot's own vision on its frames.
    let camera_spec = match (&options.camera, &options.body) {
        (Some(spec), _) => Some(CameraSpec::Local(spec.clone())),
        (None, BodyLink::World(address)) => {
            Some(CameraSpec::World { address: *address, team: key.team, robot: key.robot })
        }
        (None, BodyLink::Serial(_)) => None,
    };
    let mut tap = None;
    let camera = match camera_spec {
        Some(spec) => {
            let (news, inbox) = tokio::sync::mpsc::unbounded_channel();
            let (vision, table_file) = robot_vision(config, &who)?;
            if let (Some(address), Some(calibration)) = (options.camera_tap, vision.calibration()) {
                let period = super::camera_tap::frame_period_ms(config.camera.fps);
                let started = CameraTap::start(address, calibration, period, options.process.frame_write_timeout())
                    .with_context(|| who.clone())?;
                // The line the calibration page's operator (and the tests) look for.
                println!("{who}: camera tap on tcp://{}", started.address);
                tap = Some(started);
            }
            let reader = camera_reader::start(CameraSetup {
                spec,
                config: config.camera.clone(),
                clock,
                stream: options.process.frame_stream(),
                vision: Some(vision),
                news,
                tap: tap.as_ref().map(|tap| tap.feed.clone()),
                table: Some(TableWatch { file: table_file, poll: options.process.colour_table_poll() }),
            });
            tasks.push(actix_rt::spawn(receive_camera(CameraSide {
                inbox,
                perception: perception.clone(),
                robot: robot.clone(),
                clock,
                log: log.clone(),
                key,
                counts: counts.clone(),
            })));
            Some(reader)
        }
        None => {
            anyhow::ensure!(
                options.camera_tap.is_none(),
                "{who}: --camera-tap: this robot has no camera (give --camera DEVICE_OR_FILE)"
            );
            None
        }
    };
    let _poller = BodyPoller {
        head: camera.as_ref().map(|reader| reader.head.clone()),
        perception,
        clock,
        body: body.clone(),
        kick,
        robot: robot.clone(),
        control: control.clone(),
        key,
        period: options.process.engine_status_period(),
        console,
        counts: counts.clone(),
    }
    .start();

    let team = start_team_network(&options, &who, clock, &model.view, model.network, &robot, &log)?;
    let gc_link = start_game_controller(config, &who, clock, &model.view, model.game_state, &robot)?;
    let recorder =
        ReportRecorder::new(clock, model.view.clone(), options.process.report_period(), key.team, key.robot).start();
    robot.tap_ids(recorder.clone().recipient());
    let _viewer = match options.viewer {
        Some(port) => Some(crate::viewer::robot_source::start(
            crate::viewer::robot_source::RobotViewerSetup {
                port,
                config: config.clone(),
                clock,
                world: model.view.clone(),
                operator: robot.operator(),
                log: log.clone(),
                captain_plan: team.captain_plan.clone(),
            },
            &robot,
        )?),
        None => None,
    };
    robot.operator().switch_strategy(wiring::strategy_for_robot(config, team.captain_plan.clone()));
    tracing::info!(robot = identity.number, team = identity.team_number, "running");

    let signal = signals.wait().await;
    tracing::info!(%signal, "stopping: the walk stops, the log is flushed");
    // The real-time thread stops the walk and lets it settle (bounded), then ends.
    let taken = body.borrow_mut().take();
    let stats = taken.map(RealtimeBody::shutdown).unwrap_or_default();
    let mut report = recorder.send(GetReport).await.unwrap_or_default();
    report.body_cycles = stats.cycles;
    report.body_overruns = stats.overruns;
    {
        let counts = counts.borrow();
        report.falls_detected = counts.falls;
        report.stand_ups_started = counts.stand_ups;
        if let Some(reader) = &camera {
            let mut camera = counts.camera;
            camera.frames = reader.counters.frames.load(std::sync::atomic::Ordering::Relaxed);
            camera.errors = reader.counters.errors.load(std::sync::atomic::Ordering::Relaxed);
            report.camera = Some(camera);
        }
        report.camera_tap = tap.as_ref().map(CameraTap::counters);
    }
    if let Some(comm) = &team.comm {
        report.team_packets = comm.send(GetCounters).await.ok();
    }
    report.game_controller = gc_link.send(GetGameControllerCounters).await.unwrap_or_default();
    if let Some((control, world)) = &control {
        if let Ok(bytes) = Message::Bye(key).encode() {
            let _ = control.send_to(&bytes, *world).await;
        }
    }
    for task in tasks {
        task.abort();
    }
    log.flush();
    if let Some(path) = &options.report {
        let text = serde_json::to_string_pretty(&report)?;
        std::fs::write(path, text).with_context(|| format!("{}: cannot write the report", path.display()))?;
    }
    Ok(())
}

/// A local address of the same kind as the world's (loopback for a loopback world).
pub(super) fn local_for(world: SocketAddr) -> SocketAddr {
    match world {
        SocketAddr::V4(v4) if v4.ip().is_loopback() => SocketAddr::new(Ipv4Addr::LOCALHOST.into(), 0),
        SocketAddr::V4(_) => SocketAddr::new(Ipv4Addr::UNSPECIFIED.into(), 0),
        SocketAddr::V6(_) => SocketAddr::new(std::net::Ipv6Addr::UNSPECIFIED.into(), 0),
    }
}

/// Says Hello until the world welcomes the robot. `None`: a stop signal came first.
pub(super) async fn connect(
    world: SocketAddr,
    key: RobotKey,
    process: &ProcessConfig,
    signals: &mut ShutdownSignals,
) -> anyhow::Result<Option<tokio::net::UdpSocket>> {
    let socket = tokio::net::UdpSocket::bind(local_for(world)).await.context("cannot open the world control socket")?;
    let hello = Message::Hello(key).encode()?;
    let deadline = tokio::time::Instant::now() + process.connect_timeout();
    let mut buffer = vec![0u8; MAX_DATAGRAM];
    let mut ticker = tokio::time::interval(process.hello_interval());
    loop {
        tokio::select! {
            _ = signals.wait() => return Ok(None),
            _ = tokio::time::sleep_until(deadline) => anyhow::bail!(
                "the world at {world} did not welcome robot {} of team {} within {} s",
                key.robot, key.team, process.connect_timeout_s
            ),
            _ = ticker.tick() => {
                // Refused while the world is not up yet: try again at the next tick.
                let _ = socket.send_to(&hello, world).await;
            }
            received = socket.recv_from(&mut buffer) => match received.map(|(n, _)| Message::decode(buffer.get(..n).unwrap_or(&[]))) {
                Ok(Ok(Message::Welcome(k))) if k == key => return Ok(Some(socket)),
                Ok(Ok(Message::Unknown(k))) if k == key => anyhow::bail!(
                    "the world at {world} has no robot {} of team {} in its match", key.robot, key.team
                ),
                _ => {}
            },
        }
    }
}

/// The real-time thread's hardware under the world: the bus over the link, with the body's
/// sensor devices on it (the world's chain holds them, like the servos).
pub(super) struct RemoteHardware {
    pub(super) bus: RemoteServoBus,
}

impl BodyHardware for RemoteHardware {
    fn bus(&mut self) -> &mut dyn ServoBus {
        &mut self.bus
    }
}

/// The Motion level's body port: into the real-time thread's command queue. Remembers a
/// dynamic kick for the engine status (the world's ball physics needs the kicking foot).
struct SharedPort {
    body: SharedBody,
    kick: Rc<Cell<Option<Side>>>,
    console: bool,
    counts: Rc<RefCell<ProcessCounts>>,
}

impl BodyPort for SharedPort {
    fn command(&mut self, command: BodyCommand) {
        if let BodyCommand::PlayStatic(StaticMotion::StandUpFromProne | StaticMotion::StandUpFromSupine) = command {
            self.counts.borrow_mut().stand_ups += 1;
        }
        if let (true, BodyCommand::PlayStatic(motion)) = (self.console, command) {
            super::body_console::say(format_args!("body: playing {}", motion.file_name()));
        }
        if let BodyCommand::DynamicKick(side) = command {
            self.kick.set(Some(side));
        }
        if let Some(body) = self.body.borrow_mut().as_mut() {
            body.command(command);
        }
    }
}

/// Reads the world's datagrams on the control socket: camera frames (to the world model
/// through the localisation, and the levels are told).
async fn receive_world(
    socket: Rc<tokio::net::UdpSocket>,
    perception: Rc<RefCell<LocalisingPerception>>,
    robot: Robot,
    clock: Clock,
) {
    let mut buffer = vec![0u8; MAX_DATAGRAM];
    let mut malformed = 0u64;
    loop {
        let length = match socket.recv(&mut buffer).await {
            Ok(length) => length,
            Err(error) => {
                tracing::debug!(%error, "world link receive failed; retrying");
                tokio::time::sleep(Duration::from_millis(50)).await;
                continue;
            }
        };
        match Message::decode(buffer.get(..length).unwrap_or(&[])) {
            Ok(Message::Frame(mut percepts)) => {
                // The world stamps frames with its match time; this robot's clock is its own
                // (started with the process). The image was taken just now, on loopback.
                percepts.frame_time = clock.now();
                perception.borrow_mut().frame(percepts);
                robot.world_changed(WorldChange::Percepts);
            }
            Ok(_) => {}
            Err(error) => {
                malformed += 1;
                if malformed.is_power_of_two() {
                    tracing::warn!(%error, malformed, "malformed datagram on the world link dropped");
                }
            }
        }
    }
}

/// Polls the real-time thread: its body events go to the robot, what the engine sensed to the
/// world model (fallen, foot pressure, sensor faults: from the robot's own sensor devices; the
/// head angles the head servos measured), and (under the world) what the engine does goes to
/// the world.
struct BodyPoller {
    /// The camera's stamp of the head angles at exposure (a V4L2 camera reads it).
    head: Option<HeadReadback>,
    perception: Rc<RefCell<LocalisingPerception>>,
    clock: Clock,
    body: SharedBody,
    kick: Rc<Cell<Option<Side>>>,
    robot: Robot,
    control: Option<(Rc<tokio::net::UdpSocket>, SocketAddr)>,
    key: RobotKey,
    period: Duration,
    /// Body events on stdout (a real robot).
    console: bool,
    counts: Rc<RefCell<ProcessCounts>>,
}

impl BodyPoller {
    fn poll(&mut self) {
        let mut events = Vec::new();
        let status = {
            let mut guard = self.body.borrow_mut();
            let Some(body) = guard.as_mut() else { return };
            body.drain_events(|event| events.push(event));
            let report = body.state();
            let feet = report.sensors.feet.unwrap_or_default();
            let (head_pan, head_tilt) = report.head_present;
            if let Some(head) = &self.head {
                head.set(HeadJoints { pan: head_pan, tilt: head_tilt });
            }
            let sensed = BodySensors {
                head_pan,
                head_tilt,
                foot_pressure: [feet.left.total(), feet.right.total()],
                fallen: report.fallen(),
                sensor_fault: report.sensors.fault,
                odometry: report.travelled,
            };
            self.perception.borrow_mut().sensors(sensed, self.clock.now());
            let walking =
                matches!(report.mode, EngineMode::Walking | EngineMode::Stopping | EngineMode::EnteringStance);
            let playing = match report.mode {
                EngineMode::Static(motion) => Some(motion),
                _ => None,
            };
            (report.odometry, playing, walking)
        };
        for event in events {
            if let BodyEvent::Fallen(_) = event {
                self.counts.borrow_mut().falls += 1;
            }
            if self.console {
                super::body_console::tell(&event);
            }
            if let BodyEvent::DynamicKickFinished(_) = event {
                self.kick.set(None);
            }
            self.perception.borrow_mut().body_event(event);
            self.robot.body_event(event);
        }
        let (odometry, playing, walking) = status;
        if !walking {
            self.kick.set(None);
        }
        let Some((socket, world)) = &self.control else { return };
        let status = EngineStatus {
            forward: odometry.forward,
            left: odometry.left,
            turn: odometry.turn,
            playing,
            dynamic_kick: self.kick.get(),
        };
        if let Ok(bytes) = (Message::Engine { robot: self.key, status }).encode() {
            // Non-blocking; a lost status is replaced by the next one.
            let _ = socket.try_send_to(&bytes, *world);
        }
    }
}

impl Actor for BodyPoller {
    type Context = Context<Self>;
    fn started(&mut self, ctx: &mut Context<Self>) {
        ctx.run_interval(self.period, |poller, _| poller.poll());
    }
}
