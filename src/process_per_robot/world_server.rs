//! `csbp world`: the simulator in REAL time as a server for robot processes.
//!
//! * The world (`sim::world::World`) ticks at the body cycle on a `tokio::time::interval`
//!   (the real clock, not the paused one of the in-process match).
//! * Each robot's body is a [`RemoteBody`]: its emulated servo chain stays here and is served
//!   over the world link (`Bus` datagrams in, `BusReply` out, between ticks); the robot's
//!   engine intentions arrive as `Engine` datagrams.
//! * What a real robot would receive from its camera goes to the robot: in perception mode
//!   `model` a `Frame` of percepts to its control address; in mode `rendered` the rendered
//!   image over the frame stream (`net::frame_stream`, TCP on the world link's port), and the
//!   robot's own vision makes the percepts. GameController packets (HL data version 12, the referee's bytes)
//!   go to a multicast group on the loopback interface, which every robot process joins.
//! * Team packets do not pass through here: the robots talk over real multicast.
//!
//! The match starts when every configured robot has said Hello (or after
//! `process.wait_for_robots_s`). SIGINT/SIGTERM end it: the log is flushed, the summary
//! printed, and `run` returns `Ok`.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4};
use std::path::PathBuf;
use std::rc::Rc;
use std::time::Duration;

use anyhow::Context as _;
use serde::Serialize;
use socket2::{Domain, Protocol, Socket, Type};

use super::config::ProcessConfig;
use super::link::{Message, RobotKey, MAX_DATAGRAM};
use super::remote_body::{RemoteBody, SharedSlot};
use super::shutdown::ShutdownSignals;
use crate::assembly::robot_config::TeamConfig;
use crate::clock::Clock;
use crate::log::EventLog;
use crate::net::frame_stream::{self, FeedCounters, FrameFeed};
use crate::net::transport::IncomingPacket;
use crate::sim::attachment::RobotAttachment;
use crate::sim::config::SimConfig;
use crate::sim::world::{default_start_pose, TeamInfo, World};
use crate::vocabulary::body::BodyEvent;
use crate::vocabulary::robot::TeamColour;
use crate::world::{BodySensors, Percepts};

/// What the world server is started with.
pub struct WorldOptions {
    pub sim: SimConfig,
    pub home: TeamConfig,
    /// None: the home team plays alone (the away side has no robots on the field).
    pub away: Option<TeamConfig>,
    pub seed: u64,
    /// The world link's UDP port on 127.0.0.1 (0: any free port, printed at start).
    pub port: u16,
    /// The GameController port the packets go to (on `process.gamecontroller_group`).
    pub gamecontroller_port: u16,
    pub process: ProcessConfig,
    pub log: Option<PathBuf>,
    pub report: Option<PathBuf>,
    /// Faults scheduled in the world (`--fault`, as `csbp sim --fault`).
    pub faults: Vec<crate::sim::faults::FaultSpec>,
    /// Serve the live viewer on this port of 127.0.0.1 (0: any free port), hearing the teams'
    /// packets where the robots send them.
    pub viewer: Option<(u16, crate::viewer::world_source::TeamListen)>,
}

/// One robot in the summary.
#[derive(Debug, Clone, Serialize)]
pub struct RobotSummary {
    pub team: u8,
    pub robot: u8,
    /// Said Hello (and was welcomed) at some time.
    pub connected: bool,
    pub bus_requests: u64,
    /// Its camera frames on the frame stream (perception mode `rendered`).
    pub frames: FeedCounters,
}

/// What the world prints (one JSON line on stdout) and writes to `--report` when it ends.
#[derive(Debug, Clone, Serialize)]
pub struct WorldSummary {
    pub ticks: u64,
    pub sim_seconds: f64,
    pub score: (u8, u8),
    pub game_controller_packets: u64,
    pub robots: Vec<RobotSummary>,
    pub malformed_datagrams: u64,
}

/// Runs the world until SIGINT or SIGTERM.
pub fn run(options: WorldOptions) -> anyhow::Result<()> {
    let system = crate::actor_system::real_time_system();
    system.block_on(serve(options))
}

/// The shared sending half of the link socket.
type Sender = Rc<std::net::UdpSocket>;

/// What the world delivers to a remote robot, sent over the link.
struct RemoteAttachment {
    slot: SharedSlot,
    socket: Sender,
    /// The latest GameController packet, sent once per tick to the group.
    game_controller: Rc<RefCell<Option<Vec<u8>>>>,
    /// The robot's frame stream.
    frames: std::sync::Arc<FrameFeed>,
}

impl RemoteAttachment {
    fn send(&self, message: &Message) {
        let Some(address) = self.slot.borrow().address else { return };
        match message.encode() {
            Ok(bytes) => {
                // Non-blocking: a datagram the robot does not take now is replaced by the next.
                if let Err(error) = self.socket.send_to(&bytes, address) {
                    tracing::debug!(%error, %address, "world link datagram not sent");
                }
            }
            Err(error) => tracing::warn!(%error, "world link message does not encode"),
        }
    }
}

impl RobotAttachment for RemoteAttachment {
    fn body_event(&mut self, _event: BodyEvent) {
        // Body events are raised by the robot's own engine, in its process.
    }
    fn camera_frame(&mut self, percepts: Percepts) {
        self.send(&Message::Frame(percepts));
    }
    fn camera_image(&mut self, image: crate::sim::attachment::CameraImage) {
        // Pixels only: the simulator's pose model stays here, the robot localises itself.
        self.frames.publish(&image.frame);
    }
    fn body_sensors(&mut self, _sensors: BodySensors) {
        // A robot process reads its sensor devices over the tunnelled bus and makes its body
        // sensors itself; the world tells it nothing of its body.
    }
    fn game_controller(&mut self, bytes: &[u8]) {
        *self.game_controller.borrow_mut() = Some(bytes.to_vec());
    }
    fn team_packet(&mut self, _packet: IncomingPacket) {
        // Robot processes exchange team packets over real multicast, not through the world.
    }
}

/// The GameController sender: a socket with multicast on loopback, TTL 0.
fn game_controller_socket() -> std::io::Result<std::net::UdpSocket> {
    let socket = Socket::new(Domain::IPV4, Type::DGRAM, Some(Protocol::UDP))?;
    socket.set_multicast_if_v4(&Ipv4Addr::LOCALHOST)?;
    socket.set_multicast_loop_v4(true)?;
    socket.set_multicast_ttl_v4(0)?;
    socket.set_nonblocking(true)?;
    socket.bind(&SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::LOCALHOST, 0)).into())?;
    Ok(socket.into())
}

async fn serve(options: WorldOptions) -> anyhow::Result<()> {
    let mut signals = ShutdownSignals::install().context("cannot install the SIGINT/SIGTERM handlers")?;
    let clock = Clock::start();
    let log = EventLog::hash_only();
    if let Some(path) = &options.log {
        let file = std::fs::File::create(path).with_context(|| format!("{}: cannot create the log", path.display()))?;
        log.set_sink(Box::new(std::io::BufWriter::new(file)));
    }
    let info = |team: &TeamConfig| TeamInfo { number: team.team().number, colour: team.team().colour };
    let home = info(&options.home);
    let away = options.away.as_ref().map(info).unwrap_or(TeamInfo {
        number: home.number.wrapping_add(1).max(1),
        colour: match home.colour {
            TeamColour::Blue => TeamColour::Red,
            TeamColour::Red => TeamColour::Blue,
        },
    });
    let rendered = options.sim.perception.mode == crate::sim::perception_mode::PerceptionMode::Rendered;
    let mut world = World::new(options.sim.clone(), options.seed, home, away, clock, log.clone(), &options.faults)
        .map_err(|e| anyhow::anyhow!("the simulation cannot start: {e}"))?;

    let link = std::net::UdpSocket::bind(SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::LOCALHOST, options.port)))
        .with_context(|| format!("cannot bind the world link on 127.0.0.1:{}", options.port))?;
    link.set_nonblocking(true)?;
    let sender: Sender = Rc::new(link.try_clone()?);
    let link = tokio::net::UdpSocket::from_std(link)?;
    let address = link.local_addr()?;
    // The frame stream listens on the same port number, over TCP.
    let frame_listener = tokio::net::TcpListener::bind(address)
        .await
        .with_context(|| format!("cannot bind the frame stream on tcp://{address}"))?;
    let group: Ipv4Addr = options
        .process
        .gamecontroller_group
        .parse()
        .map_err(|_| anyhow::anyhow!("process.gamecontroller_group is not an IPv4 address"))?;
    let gc_socket = game_controller_socket().context("cannot open the GameController socket")?;
    let gc_destination = SocketAddr::V4(SocketAddrV4::new(group, options.gamecontroller_port));
    let outbox: Rc<RefCell<Option<Vec<u8>>>> = Rc::default();

    let mut slots: BTreeMap<RobotKey, SharedSlot> = BTreeMap::new();
    let mut feeds: BTreeMap<(u8, u8), std::sync::Arc<FrameFeed>> = BTreeMap::new();
    let teams: Vec<&TeamConfig> = std::iter::once(&options.home).chain(options.away.as_ref()).collect();
    for (side, team) in teams.iter().enumerate() {
        for config in &team.robots {
            let identity = config.identity();
            let key = RobotKey { team: identity.team_number, robot: identity.number };
            let (body, slot) = RemoteBody::shipped(key, identity.generation)
                .map_err(|e| anyhow::anyhow!("robot {} of team {}: body: {e}", identity.number, config.team.name))?;
            let start = default_start_pose(identity.number, identity.goal_keeper);
            let handles = world.add_robot(side, identity, Box::new(body), start);
            let camera = rendered.then(|| super::simulated_camera::calibration(identity.generation, &options.sim));
            let frames = FrameFeed::new(camera);
            feeds.insert((key.team, key.robot), frames.clone());
            world.attach(
                handles.index,
                Box::new(RemoteAttachment {
                    slot: slot.clone(),
                    socket: sender.clone(),
                    game_controller: outbox.clone(),
                    frames,
                }),
            );
            slots.insert(key, slot);
        }
    }
    let feeds = Rc::new(feeds);
    let _frame_server = actix_rt::spawn(frame_stream::feed::serve(
        frame_listener,
        feeds.clone(),
        options.process.frame_write_timeout(),
    ));
    // The line the test harness and operators wait for.
    println!(
        "world listening on {address}, GameController to {gc_destination}, {} robots, {}",
        slots.len(),
        if rendered { format!("camera frames on tcp://{address}") } else { "model percepts".to_string() }
    );
    tracing::info!(%address, robots = slots.len(), "world listening");
    let mut viewer = match options.viewer {
        Some((port, listen)) => Some(crate::viewer::world_source::WorldViewer::start(port, &world, &teams, listen)?),
        None => None,
    };

    let world = Rc::new(RefCell::new(world));
    let tick = Duration::from_millis(world.borrow().tick_ms().max(1));
    let mut ticker = tokio::time::interval(tick);
    ticker.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Burst);
    let wait_deadline = tokio::time::Instant::now() + options.process.wait_for_robots();
    let mut running = false;
    let mut over_reported = false;
    let mut malformed = 0u64;
    let mut buffer = vec![0u8; MAX_DATAGRAM];
    loop {
        tokio::select! {
            signal = signals.wait() => {
                tracing::info!(%signal, "stopping the world");
                break;
            }
            _ = tokio::time::sleep_until(wait_deadline), if !running => {
                tracing::warn!("not every robot said Hello in time; the match starts all the same");
                running = true;
                ticker.reset();
            }
            _ = ticker.tick(), if running => {
                let mut w = world.borrow_mut();
                if w.is_over() {
                    if !over_reported {
                        over_reported = true;
                        tracing::info!("the match is over; the world keeps serving the bodies");
                    }
                    continue;
                }
                w.tick();
                if let Some(viewer) = viewer.as_mut() {
                    viewer.after_tick(&mut w);
                }
                drop(w);
                if let Some(bytes) = outbox.borrow_mut().take() {
                    if let Err(error) = gc_socket.send_to(&bytes, gc_destination) {
                        tracing::debug!(%error, "GameController packet not sent");
                    }
                }
            }
            received = link.recv_from(&mut buffer) => {
                let (length, from) = match received {
                    Ok(received) => received,
                    // An ICMP "port unreachable" of an earlier datagram to a robot gone.
                    Err(error) => {
                        tracing::debug!(%error, "world link receive failed");
                        continue;
                    }
                };
                let message = match Message::decode(buffer.get(..length).unwrap_or(&[])) {
                    Ok(message) => message,
                    Err(error) => {
                        malformed += 1;
                        if malformed.is_power_of_two() {
                            tracing::warn!(%error, %from, malformed, "malformed datagram on the world link dropped");
                        }
                        continue;
                    }
                };
                let reply = handle(&slots, message, from);
                if let Some(reply) = reply {
                    if let Ok(bytes) = reply.encode() {
                        let _ = sender.send_to(&bytes, from);
                    }
                }
                if !running && slots.values().all(|s| s.borrow().address.is_some()) {
                    tracing::info!("every robot is here; kick-off");
                    running = true;
                    ticker.reset();
                }
            }
        }
    }
    log.flush();
    let w = world.borrow();
    let result = w.result();
    let summary = WorldSummary {
        ticks: result.ticks,
        sim_seconds: result.sim_seconds,
        score: result.score,
        game_controller_packets: result.game_controller_packets,
        robots: slots
            .iter()
            .map(|(key, slot)| {
                let slot = slot.borrow();
                RobotSummary {
                    team: key.team,
                    robot: key.robot,
                    connected: slot.welcomed,
                    bus_requests: slot.bus_requests,
                    frames: feeds.get(&(key.team, key.robot)).map(|f| f.counters()).unwrap_or_default(),
                }
            })
            .collect(),
        malformed_datagrams: malformed,
    };
    println!("{}", serde_json::to_string(&summary)?);
    if let Some(path) = &options.report {
        std::fs::write(path, serde_json::to_string_pretty(&summary)?)
            .with_context(|| format!("{}: cannot write the report", path.display()))?;
    }
    Ok(())
}

/// One datagram from a robot; the answer to send back to its sender, if one.
fn handle(slots: &BTreeMap<RobotKey, SharedSlot>, message: Message, from: SocketAddr) -> Option<Message> {
    match message {
        Message::Hello(key) => match slots.get(&key) {
            Some(slot) => {
                let mut slot = slot.borrow_mut();
                if slot.address != Some(from) {
                    tracing::info!(team = key.team, robot = key.robot, %from, "robot connected");
                }
                slot.address = Some(from);
                slot.welcomed = true;
                Some(Message::Welcome(key))
            }
            None => {
                tracing::warn!(team = key.team, robot = key.robot, %from, "Hello from a robot not in the match");
                Some(Message::Unknown(key))
            }
        },
        Message::Bus { robot, bytes } => {
            let replies = slots.get(&robot)?.borrow_mut().serve_bus(&bytes);
            (!replies.is_empty()).then_some(Message::BusReply { robot, bytes: replies })
        }
        Message::Engine { robot, status } => {
            if let Some(slot) = slots.get(&robot) {
                slot.borrow_mut().engine = status;
            }
            None
        }
        Message::Bye(key) => {
            if let Some(slot) = slots.get(&key) {
                tracing::info!(team = key.team, robot = key.robot, "robot left");
                slot.borrow_mut().address = None;
            }
            None
        }
        // World → robot messages sent to the world are ignored.
        Message::Welcome(_) | Message::Unknown(_) | Message::BusReply { .. } | Message::Frame(_) => None,
    }
}
