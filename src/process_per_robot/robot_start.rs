//! The start-up steps of a robot process (`csbp robot`), each named for what it starts: the
//! event log, the body (engine and bus on the real-time thread, over the world link or a serial
//! bus), the team network and the GameController link. `robot::run_stack` runs them in order.

use std::net::SocketAddr;
use std::rc::Rc;
use std::time::Duration;

use anyhow::Context as _;

use super::link::{RemoteServoBus, RobotKey, WorldLine};
use super::robot::{connect, local_for, BodyLink, RemoteHardware, RobotOptions};
use super::shutdown::ShutdownSignals;
use crate::actors::robot::Robot;
use crate::assembly::robot_config::RobotConfig;
use crate::assembly::wiring;
use crate::clock::Clock;
use crate::hw::bus::self_check::{self, SelfCheck};
use crate::hw::bus::serial::SerialBus;
use crate::hw::engine::MotionEngine;
use crate::hw::motion::{BodyLayout, MotionLibrary};
use crate::hw::realtime::{BusHardware, RealtimeBody, RealtimeOptions};
use crate::hw::servo::profile::BodyProfile;
use crate::log::EventLog;
use crate::net::auth::production_first_sequence;
use crate::net::game_controller::link::{bind_configured, GameControllerLink};
use crate::net::transport::{MulticastEndpoint, MulticastSettings};
use crate::vocabulary::robot::StrategyChoice;

/// The world link of a robot under `csbp world`: the control socket and the world's address.
/// (The body's sensors are read over the tunnelled bus, like on a real robot.)
pub(super) type WorldConnection = (tokio::net::UdpSocket, SocketAddr);

/// The robot's team side: the team communication actor (none for `naive`), the task delivering
/// multicast packets to it, and the captain's plan in captain mode.
#[derive(Default)]
pub(super) struct TeamNetwork {
    _task: Option<crate::net::transport::udp::ReceiveTask>,
    pub(super) comm: Option<actix::Addr<crate::net::team::TeamComm>>,
    pub(super) captain_plan: Option<crate::actors::captain::PlanHandle>,
}

/// The event log, written to `--log` when given (else only hashed).
pub(super) fn open_log(options: &RobotOptions) -> anyhow::Result<EventLog> {
    let log = EventLog::hash_only();
    if let Some(path) = &options.log {
        let file = std::fs::File::create(path).with_context(|| format!("{}: cannot create the log", path.display()))?;
        log.set_sink(Box::new(std::io::BufWriter::new(file)));
    }
    Ok(log)
}

/// The body: engine and bus on the real-time thread, over the world link or a serial bus.
/// None when a signal stopped the process while it waited for the world.
pub(super) async fn start_body(
    options: &RobotOptions,
    key: RobotKey,
    who: &str,
    signals: &mut ShutdownSignals,
) -> anyhow::Result<Option<(RealtimeBody, Option<WorldConnection>)>> {
    let config = &options.config;
    let identity = config.identity();
    let profile = BodyProfile::shipped(identity.generation).map_err(|e| anyhow::anyhow!("{who}: body profile: {e}"))?;
    let layout = BodyLayout::from_profile(&profile);
    let motions = MotionLibrary::shipped(&layout).map_err(|e| anyhow::anyhow!("{who}: motions: {e}"))?;
    // The offsets calibrate a physical robot (R-MOT-2); the bodies of `csbp world` have no
    // mounting errors to correct.
    let offsets = match &options.body {
        BodyLink::Serial(_) => crate::assembly::robot_offsets::robot_offsets(config)
            .map_err(|e| anyhow::anyhow!("{who}: {}: {e}", crate::assembly::robot_offsets::OFFSETS_KEY))?,
        BodyLink::World(_) => None,
    };
    let engine = MotionEngine::new(&profile, &config.hardware, motions, offsets)
        .map_err(|e| anyhow::anyhow!("{who}: motion engine: {e}"))?;
    let rt_options = RealtimeOptions::from_config(&config.hardware);
    match &options.body {
        BodyLink::World(world) => {
            let Some(control) = connect(*world, key, &options.process, signals).await? else {
                return Ok(None);
            };
            let bus_socket = std::net::UdpSocket::bind(local_for(*world))
                .with_context(|| format!("{who}: cannot open the bus socket"))?;
            let line = WorldLine::connect(bus_socket, *world, key, options.process.bus_response_timeout())
                .with_context(|| format!("{who}: cannot connect the bus socket to {world}"))?;
            let bus = RemoteServoBus::new(
                line,
                config.hardware.servo_bus.retries,
                config.hardware.servo_bus.status_return_level,
            );
            let body = RealtimeBody::spawn(engine, RemoteHardware { bus }, rt_options)
                .with_context(|| format!("{who}: cannot start the real-time thread"))?;
            Ok(Some((body, Some((control, *world)))))
        }
        BodyLink::Serial(path) => {
            let mut bus = open_checked_bus(config, path, who)?;
            let present = check_body(&mut bus, &profile, path)?.present_ids();
            bus.apply_settings(&present).map_err(|e| anyhow::anyhow!("{who}: servo bus on {path}: {e}"))?;
            let body = RealtimeBody::spawn(engine, BusHardware(bus), rt_options)
                .with_context(|| format!("{who}: cannot start the real-time thread"))?;
            Ok(Some((body, None)))
        }
    }
}

/// The serial bus with the servos' status return level and return delay set (broadcast, never
/// answered), ready for the self-check.
pub(super) fn open_checked_bus(config: &RobotConfig, path: &str, who: &str) -> anyhow::Result<SerialBus> {
    let mut bus = SerialBus::open(path, config.hardware.baud_rate, &config.hardware.servo_bus)?;
    bus.apply_settings(&[]).map_err(|e| anyhow::anyhow!("{who}: servo bus on {path}: {e}"))?;
    Ok(bus)
}

/// The self-check of every device of the profile on the bus: the table on stdout, and an error
/// naming the first required device missing (a leg servo, a foot sensor).
pub(super) fn check_body(bus: &mut SerialBus, profile: &BodyProfile, path: &str) -> anyhow::Result<SelfCheck> {
    let check = SelfCheck::run(bus, &self_check::expected_devices(profile));
    println!("self-check of the body on {path} (profile {}):\n{}", u16::from(profile.generation), check.table());
    check.verdict().with_context(|| format!("servo bus on {path}"))?;
    Ok(check)
}

/// `csbp robot --check`: only the self-check of the body on `path`. `Ok` when the robot may
/// start; the error names the first required device missing.
pub fn check_only(config: &RobotConfig, path: &str) -> anyhow::Result<()> {
    let who = format!("robot {} of team {}", config.identity().number, config.team.name);
    let profile =
        BodyProfile::shipped(config.identity().generation).map_err(|e| anyhow::anyhow!("{who}: body profile: {e}"))?;
    let mut bus = open_checked_bus(config, path, &who)?;
    check_body(&mut bus, &profile, path).map(|_| ())
}

/// Team communication over real multicast (the baseline `naive` plays without it), with the
/// captain in captain mode (R-EXT-1): the same wiring as the in-process match
/// (`assembly::wiring`).
pub(super) fn start_team_network(
    options: &RobotOptions,
    who: &str,
    clock: Clock,
    world: &crate::world::WorldView,
    network: crate::world::NetworkWriter,
    robot: &Robot,
    log: &EventLog,
) -> anyhow::Result<TeamNetwork> {
    let config = &options.config;
    if config.team.strategy == StrategyChoice::Naive {
        return Ok(TeamNetwork::default());
    }
    let settings = MulticastSettings::from_config(&config.network).map_err(|e| anyhow::anyhow!("{who}: {e}"))?;
    let (sink, receiver) = MulticastEndpoint::open(&settings).with_context(|| {
        format!(
            "{who}: cannot open the team multicast socket {}:{} on {}",
            settings.group, settings.port, settings.interface
        )
    })?;
    let identity = config.identity();
    let side = wiring::start_team_side(wiring::TeamSideSetup {
        config,
        clock,
        world: world.clone(),
        network,
        robot,
        sink: Box::new(sink),
        first_sequence: production_first_sequence(),
        keeper: options.keeper.or(config.robot.goal_keeper.then_some(identity.number)),
        log,
    })
    .map_err(|e| anyhow::anyhow!("{who}: network: {e}"))?;
    let Some(side) = side else {
        return Ok(TeamNetwork::default());
    };
    Ok(TeamNetwork {
        _task: Some(receiver.deliver_to(side.comm.clone().recipient())?),
        comm: Some(side.comm),
        captain_plan: side.captain_plan,
    })
}

/// The GameController link on UDP: packets to the game state, return messages back.
pub(super) fn start_game_controller(
    config: &RobotConfig,
    who: &str,
    clock: Clock,
    world: &crate::world::WorldView,
    game_state: crate::world::GameStateWriter,
    robot: &Robot,
) -> anyhow::Result<actix::Addr<GameControllerLink>> {
    let identity = config.identity();
    let gc = &config.network.gamecontroller;
    let receiver = wiring::game_controller_receiver(config);
    let gc_socket = bind_configured(&config.network)
        .with_context(|| format!("{who}: cannot open the GameController socket on port {}", gc.port))?;
    Ok(GameControllerLink::new(
        receiver,
        game_state,
        Rc::new(robot.clone()),
        clock,
        identity.team_number,
        identity.number,
    )
    .with_world(world.clone())
    .start_udp(gc_socket, gc.return_port, Duration::from_secs_f64(1.0 / gc.return_rate_hz))?)
}
