//! The viewer of `csbp world --viewer`: the real-time world server's ground truth (robots, ball,
//! score, clock, game state, head pan) with what the world hears of the robot processes on the
//! teams' multicast groups (their scenario ids, ball beliefs, captain and term, and each packet
//! as a short-lived line).
//!
//! Operator controls: kill, revive and push (with a direction) reach the bodies through the
//! world's faults. The world runs in real time, so there is no pause, step or speed; strategy
//! switching belongs to each robot process (`csbp robot --viewer`). The hello tells the page.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::io::Write;
use std::net::Ipv4Addr;
use std::rc::Rc;

use super::frame::{Captain, Frame, PacketLine};
use super::hello::{Hello, Mode, TeamInfo};
use super::tracker::EventTracker;
use super::world_frame::{self, body_fault};
use super::{serve, ViewerHandle};
use crate::assembly::robot_config::TeamConfig;
use crate::net::auth::tag::Authenticator;
use crate::net::auth::Opener;
use crate::net::transport::multicast::{open_socket, MulticastSettings};
use crate::sim::world::World;
use crate::vocabulary::ids::{IdSet, StrategyId};
use crate::world::FieldPosition;

/// Match time between two frames (about 30 frames per second in real time).
pub const FRAME_PERIOD_MS: u64 = 33;

/// Where the world listens to the teams' packets (the robots' `--team-port` and
/// `--group-interface`; None: the team's configuration).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TeamListen {
    pub port: Option<u16>,
    pub interface: Option<Ipv4Addr>,
}

/// What the world heard of one robot.
#[derive(Debug, Clone, Default)]
struct HeardRobot {
    ids: IdSet,
    /// Its ball belief in its team's field frame.
    ball: Option<FieldPosition>,
    benched: bool,
}

#[derive(Debug, Default)]
struct Heard {
    robots: BTreeMap<(u8, u8), HeardRobot>,
    captains: BTreeMap<u8, Captain>,
    lines: Vec<PacketLine>,
    accepted: u64,
}

/// The world server's viewer.
pub struct WorldViewer {
    viewer: ViewerHandle,
    tracker: Rc<RefCell<EventTracker>>,
    sides: [u8; 2],
    heard: Rc<RefCell<Heard>>,
    next_frame_ms: u64,
    listeners: Vec<actix_rt::task::JoinHandle<()>>,
}

impl WorldViewer {
    /// Serves the page on 127.0.0.1:`port` (0: any free port), prints `viewer: <url>` and starts
    /// listening to the teams' packets. Call inside the world's actix system.
    pub fn start(port: u16, world: &World, teams: &[&TeamConfig], listen: TeamListen) -> anyhow::Result<WorldViewer> {
        let sides = world_frame::sides(world);
        let infos: Vec<TeamInfo> =
            teams.iter().map(|t| world_frame::team_info(t.team().number, &t.team().name, t.team().colour)).collect();
        let viewer = serve(port, Hello::new(Mode::World, world_frame::geometry(world), infos))?;
        println!("viewer: {}", viewer.url());
        std::io::stdout().flush()?;
        let initial = world_frame::initial_frame(world, sides);
        viewer.send_frame(initial.clone());
        let tracker = world_frame::track_log(&world.log, initial);
        let heard = Rc::new(RefCell::new(Heard::default()));
        let mut listeners = Vec::new();
        for team in teams {
            match listen_to(team, listen, heard.clone()) {
                Ok(Some(task)) => listeners.push(task),
                Ok(None) => {}
                Err(error) => tracing::warn!(team = team.team().number, "viewer: team packets not heard: {error}"),
            }
        }
        Ok(WorldViewer { viewer, tracker, sides, heard, next_frame_ms: 0, listeners })
    }

    pub fn url(&self) -> String {
        self.viewer.url()
    }

    /// After every tick: the page's body commands become the world's faults; a frame every
    /// [`FRAME_PERIOD_MS`] of match time.
    pub fn after_tick(&mut self, world: &mut World) {
        while let Ok(command) = self.viewer.commands.try_recv() {
            match body_fault(self.sides, &command) {
                Some((kind, text)) => {
                    tracing::info!("viewer command: {command:?}");
                    world.inject(kind, text);
                }
                None => tracing::warn!("viewer: {command:?} is not available in the world server (real time)"),
            }
        }
        if world.now_ms() >= self.next_frame_ms {
            self.next_frame_ms = world.now_ms() + FRAME_PERIOD_MS;
            let frame = self.frame(world);
            self.viewer.send_frame(frame);
        }
    }

    fn frame(&self, world: &World) -> Frame {
        let mut frame = self.tracker.borrow_mut().take_frame();
        world_frame::fill(&mut frame, world, self.sides);
        let mut heard = self.heard.borrow_mut();
        for robot in frame.robots.iter_mut() {
            let Some(h) = heard.robots.get(&(robot.team, robot.id)) else { continue };
            robot.ids = h.ids;
            robot.state.benched = h.benched;
            robot.state.stopped = h.ids.strategy == Some(StrategyId::Stopped);
            let side = self.sides.iter().position(|&t| t == robot.team).unwrap_or(0);
            robot.ball_belief = h.ball.map(|b| world.end_of(side).to_absolute(b));
        }
        for team in frame.teams.iter_mut() {
            if let Some(captain) = heard.captains.get(&team.team) {
                team.captain = Some(*captain);
            }
            // The team's strategy as its robots announce it (the first one heard that runs one).
            team.strategy = heard
                .robots
                .iter()
                .filter(|((t, _), _)| *t == team.team)
                .find_map(|(_, h)| h.ids.strategy.filter(|s| *s != crate::vocabulary::ids::StrategyId::Stopped))
                .or(team.strategy);
        }
        frame.packets.append(&mut heard.lines);
        frame
    }

    /// Team packets accepted so far (for tests and the log).
    pub fn packets_heard(&self) -> u64 {
        self.heard.borrow().accepted
    }
}

impl Drop for WorldViewer {
    fn drop(&mut self) {
        for listener in &self.listeners {
            listener.abort();
        }
    }
}

/// Listens to one team's multicast group (None: the team plays without team communication).
fn listen_to(
    team: &TeamConfig,
    listen: TeamListen,
    heard: Rc<RefCell<Heard>>,
) -> anyhow::Result<Option<actix_rt::task::JoinHandle<()>>> {
    let Some(robot) = team.robots.first() else { return Ok(None) };
    if team.team().strategy == crate::vocabulary::robot::StrategyChoice::Naive {
        return Ok(None);
    }
    let mut settings = MulticastSettings::from_config(&robot.network).map_err(|e| anyhow::anyhow!("{e}"))?;
    if let Some(port) = listen.port {
        settings.port = port;
    }
    if let Some(interface) = listen.interface {
        settings.interface = interface;
    }
    let auth = Authenticator::from_config(&robot.network).map_err(|e| anyhow::anyhow!("{e}"))?;
    let number = team.team().number;
    // Robot number 0 is nobody: every teammate's packet is someone else's.
    let mut opener = Opener::new(number, 0, auth);
    let socket = tokio::net::UdpSocket::from_std(open_socket(&settings)?)?;
    Ok(Some(actix_rt::spawn(async move {
        let mut buffer = vec![0u8; 2048];
        loop {
            let length = match socket.recv(&mut buffer).await {
                Ok(length) => length,
                Err(error) => {
                    tracing::debug!(%error, "viewer: team packet receive failed");
                    continue;
                }
            };
            // Other teams' packets, forgeries and repeats are the opener's to drop.
            let Ok(packet) = opener.open(buffer.get(..length).unwrap_or(&[])) else { continue };
            let mut heard = heard.borrow_mut();
            heard.accepted += 1;
            let from = packet.header.robot;
            let body = packet.body;
            heard.robots.insert(
                (number, from),
                HeardRobot { ids: body.ids, ball: body.ball.map(|b| b.to_field()), benched: body.benched },
            );
            if let Some(captain) = body.captain {
                let newer = heard.captains.get(&number).map_or(true, |c| c.term <= captain.term);
                if newer && captain.captain != 0 {
                    heard.captains.insert(number, Captain { robot: captain.captain, term: captain.term });
                }
            }
            if heard.lines.len() < 64 {
                heard.lines.push(PacketLine::to_all(number, from));
            }
        }
    })))
}
