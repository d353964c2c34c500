//! The GameController link of one robot: an actor that receives the controller's packets on
//! UDP port 3838 (broadcast, and optionally a multicast group), keeps the robot's
//! [`GameState`](crate::world::GameState) up to date through the [`GameStateWriter`] and
//! tells the levels (`WorldChange::Game`) when something that matters changed, and sends the
//! return message at `return_rate_hz` to the controller it follows, on port 3939: the
//! Humanoid League's version 2 (ALIVE) to an HL controller, the SPL's version 4 (fallen, pose,
//! ball: [`super::spl_return`], from the robot's world model) to an SPL controller.

use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4};
use std::rc::Rc;
use std::sync::Arc;
use std::time::Duration;

use actix::{Actor, AsyncContext, Context, Handler, MessageResult};
use socket2::{Domain, Protocol, Socket, Type};
use tokio::net::UdpSocket;

use super::receiver::{GameControllerCounters, GameControllerReceiver, GcOutcome};
use super::return_message::{ReturnKind, ReturnMessage};
use super::spl_return::SplReturnMessage;
use super::view::League;
use crate::clock::Clock;
use crate::net::config::NetworkConfig;
use crate::net::transport::udp::{spawn_receiver, ReceiveTask};
use crate::net::transport::IncomingPacket;
use crate::world::WorldChange;
use crate::world::WorldChanged;
use crate::world::{GameStateWriter, WorldView};

/// Sends one return message now (e.g. MAN_PENALISE from an operator button).
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "()")]
pub struct SendReturn(pub ReturnKind);

/// The counters of the link's receiver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "GameControllerCounters")]
pub struct GetGameControllerCounters;

/// Where return messages go.
pub struct ReturnChannel {
    /// A second handle on the receiving socket (plain non-blocking sends).
    pub socket: std::net::UdpSocket,
    pub port: u16,
    pub interval: Duration,
}

pub struct GameControllerLink {
    receiver: GameControllerReceiver,
    writer: GameStateWriter,
    notify: Rc<dyn WorldChanged>,
    clock: Clock,
    team: u8,
    player: u8,
    returns: Option<ReturnChannel>,
    /// Return messages sent.
    returns_sent: u64,
    /// The robot's world model, for the SPL return message (without it an SPL controller
    /// gets no return messages).
    world: Option<WorldView>,
    task: Option<ReceiveTask>,
}

/// A socket on the GameController port shared by every robot process of the host
/// (SO_REUSEADDR + SO_REUSEPORT, broadcast allowed), joined to `group` on `interface` if given.
pub fn bind_socket(port: u16, group: Option<(Ipv4Addr, Ipv4Addr)>) -> std::io::Result<std::net::UdpSocket> {
    let socket = Socket::new(Domain::IPV4, Type::DGRAM, Some(Protocol::UDP))?;
    socket.set_reuse_address(true)?;
    #[cfg(unix)]
    socket.set_reuse_port(true)?;
    socket.set_broadcast(true)?;
    socket.set_nonblocking(true)?;
    socket.bind(&SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::UNSPECIFIED, port)).into())?;
    if let Some((group, interface)) = group {
        socket.join_multicast_v4(&group, &interface)?;
        socket.set_multicast_loop_v4(true)?;
    }
    Ok(socket.into())
}

/// [`bind_socket`] as `[network.gamecontroller]` says: its port, and its `listen_group`
/// (joined on `network.interface`) when set.
pub fn bind_configured(config: &NetworkConfig) -> std::io::Result<std::net::UdpSocket> {
    let invalid = |what: &str| std::io::Error::new(std::io::ErrorKind::InvalidInput, what.to_string());
    let gc = &config.gamecontroller;
    let group = if gc.listen_group.is_empty() {
        None
    } else {
        let group = gc.listen_group.parse().map_err(|_| invalid("network.gamecontroller.listen_group"))?;
        let interface = config.interface.parse().map_err(|_| invalid("network.interface"))?;
        Some((group, interface))
    };
    bind_socket(gc.port, group)
}

impl GameControllerLink {
    /// A link fed by `IncomingPacket` messages (the simulator, tests); no return messages.
    pub fn new(
        receiver: GameControllerReceiver,
        writer: GameStateWriter,
        notify: Rc<dyn WorldChanged>,
        clock: Clock,
        team: u8,
        player: u8,
    ) -> Self {
        GameControllerLink {
            receiver,
            writer,
            notify,
            clock,
            team,
            player,
            returns: None,
            returns_sent: 0,
            world: None,
            task: None,
        }
    }

    /// Reads the robot's state from `world` for the SPL return message.
    pub fn with_world(mut self, world: WorldView) -> Self {
        self.world = Some(world);
        self
    }

    /// Starts the link on a UDP socket (see [`bind_socket`]): it reads the socket and sends
    /// ALIVE to the controller's address on `return_port` every `return_interval`.
    /// Call inside an actix System.
    pub fn start_udp(
        self,
        socket: std::net::UdpSocket,
        return_port: u16,
        return_interval: Duration,
    ) -> std::io::Result<actix::Addr<Self>> {
        let sending = socket.try_clone()?;
        let socket = Arc::new(UdpSocket::from_std(socket)?);
        let mut link = self;
        link.returns = Some(ReturnChannel { socket: sending, port: return_port, interval: return_interval });
        Ok(GameControllerLink::create(move |ctx| {
            link.task = Some(spawn_receiver(socket, ctx.address().recipient()));
            link
        }))
    }

    /// The return message for the controller followed now; None before the first packet, and
    /// for an SPL controller without a world model or for a kind other than ALIVE (SPL version
    /// 4 has no message kinds: sending it is being alive).
    fn return_bytes(&self, kind: ReturnKind) -> Option<Vec<u8>> {
        match self.receiver.league()? {
            League::Humanoid => {
                Some(ReturnMessage { team: self.team, player: self.player, message: kind }.encode().to_vec())
            }
            League::StandardPlatform if kind == ReturnKind::Alive => {
                let world = self.world.as_ref()?.read();
                Some(SplReturnMessage::from_world(self.team, self.player, &world, self.clock.now()).encode().to_vec())
            }
            League::StandardPlatform => None,
        }
    }

    fn send_return(&mut self, kind: ReturnKind) {
        let (Some(port), Some(controller)) = (self.returns.as_ref().map(|r| r.port), self.receiver.controller()) else {
            return;
        };
        let Some(message) = self.return_bytes(kind) else { return };
        let Some(returns) = &self.returns else { return };
        match returns.socket.send_to(&message, SocketAddr::new(controller, port)) {
            Ok(_) => self.returns_sent += 1,
            Err(error) => tracing::debug!(%error, "GameController return message not sent"),
        }
    }
}

impl Actor for GameControllerLink {
    type Context = Context<Self>;
    fn started(&mut self, ctx: &mut Context<Self>) {
        if let Some(interval) = self.returns.as_ref().map(|r| r.interval) {
            ctx.run_interval(interval, |link, _| link.send_return(ReturnKind::Alive));
        }
    }
    fn stopped(&mut self, _: &mut Context<Self>) {
        self.task = None;
    }
}

impl Handler<IncomingPacket> for GameControllerLink {
    type Result = ();
    fn handle(&mut self, packet: IncomingPacket, _: &mut Context<Self>) {
        if let GcOutcome::Applied { state, changed } =
            self.receiver.receive(&packet.bytes, packet.from, self.clock.now())
        {
            self.writer.set(state);
            if changed {
                self.notify.world_changed(WorldChange::Game);
            }
        }
    }
}

impl Handler<SendReturn> for GameControllerLink {
    type Result = ();
    fn handle(&mut self, SendReturn(kind): SendReturn, _: &mut Context<Self>) {
        self.send_return(kind);
    }
}

impl Handler<GetGameControllerCounters> for GameControllerLink {
    type Result = MessageResult<GetGameControllerCounters>;
    fn handle(&mut self, _: GetGameControllerCounters, _: &mut Context<Self>) -> Self::Result {
        MessageResult(GameControllerCounters { returns_sent: self.returns_sent, ..*self.receiver.counters() })
    }
}
