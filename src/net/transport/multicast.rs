//! UDP multicast with socket2: one socket per robot process, bound to the group port with
//! SO_REUSEADDR + SO_REUSEPORT so several robot processes on one host share it, joined to the
//! group on the configured interface, multicast loop on (processes on one host hear each
//! other, and each robot hears itself: the opener drops its own packets).

use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4};
use std::sync::Arc;

use actix::Recipient;
use socket2::{Domain, Protocol, Socket, Type};
use tokio::net::UdpSocket;

use super::udp::{spawn_receiver, ReceiveTask};
use super::{IncomingPacket, PacketSink};
use crate::net::config::NetworkConfig;

/// Where the team packets go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MulticastSettings {
    pub group: Ipv4Addr,
    pub port: u16,
    /// Interface address to send on and join on (UNSPECIFIED: the kernel's choice).
    pub interface: Ipv4Addr,
    pub ttl: u32,
}

impl MulticastSettings {
    pub fn from_config(config: &NetworkConfig) -> Result<Self, String> {
        let group: Ipv4Addr = config.group.parse().map_err(|e| format!("network.group `{}`: {e}", config.group))?;
        let interface: Ipv4Addr =
            config.interface.parse().map_err(|e| format!("network.interface `{}`: {e}", config.interface))?;
        Ok(MulticastSettings { group, port: config.port, interface, ttl: config.ttl })
    }

    /// The group on the loopback interface only, TTL 0 (tests and benchmarks).
    pub fn loopback(group: Ipv4Addr, port: u16) -> Self {
        MulticastSettings { group, port, interface: Ipv4Addr::LOCALHOST, ttl: 0 }
    }

    fn destination(&self) -> SocketAddr {
        SocketAddr::V4(SocketAddrV4::new(self.group, self.port))
    }
}

/// A bound, joined multicast socket (std, non-blocking).
pub fn open_socket(settings: &MulticastSettings) -> std::io::Result<std::net::UdpSocket> {
    let socket = Socket::new(Domain::IPV4, Type::DGRAM, Some(Protocol::UDP))?;
    socket.set_reuse_address(true)?;
    #[cfg(unix)]
    socket.set_reuse_port(true)?;
    socket.set_nonblocking(true)?;
    socket.bind(&SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::UNSPECIFIED, settings.port)).into())?;
    socket.join_multicast_v4(&settings.group, &settings.interface)?;
    socket.set_multicast_loop_v4(true)?;
    socket.set_multicast_ttl_v4(settings.ttl)?;
    if !settings.interface.is_unspecified() {
        socket.set_multicast_if_v4(&settings.interface)?;
    }
    Ok(socket.into())
}

/// One robot's multicast endpoint: the sending half, and the task feeding its receiver.
pub struct MulticastEndpoint {
    /// A second handle on the receiving socket, for plain non-blocking sends (tokio's
    /// `try_send_to` refuses until the reactor has seen the socket writable).
    socket: std::net::UdpSocket,
    destination: SocketAddr,
}

/// The receiving half of a freshly opened endpoint, not yet delivering anywhere.
pub struct PendingReceiver(std::net::UdpSocket);

impl PendingReceiver {
    /// Starts delivering every datagram to `deliver`. Call inside a tokio runtime (an actix
    /// System). Keep the [`ReceiveTask`]: dropping it stops receiving.
    pub fn deliver_to(self, deliver: Recipient<IncomingPacket>) -> std::io::Result<ReceiveTask> {
        Ok(spawn_receiver(Arc::new(UdpSocket::from_std(self.0)?), deliver))
    }
}

impl MulticastEndpoint {
    /// Opens the socket: the sending half (a [`PacketSink`] for `TeamCommSetup::sink`) and the
    /// receiving half, to be pointed at the actor once it has an address:
    ///
    /// ```text
    /// let (sink, receiver) = MulticastEndpoint::open(&settings)?;
    /// let comm = TeamComm::new(TeamCommSetup { sink: Box::new(sink), .. }).start();
    /// let _task = receiver.deliver_to(comm.clone().recipient())?;
    /// ```
    pub fn open(settings: &MulticastSettings) -> std::io::Result<(MulticastEndpoint, PendingReceiver)> {
        let receiving = open_socket(settings)?;
        let socket = receiving.try_clone()?;
        Ok((MulticastEndpoint { socket, destination: settings.destination() }, PendingReceiver(receiving)))
    }

    /// Opens the socket and starts delivering every datagram to `deliver` at once.
    /// Call inside a tokio runtime (an actix System). Keep the [`ReceiveTask`].
    pub fn start(
        settings: &MulticastSettings,
        deliver: Recipient<IncomingPacket>,
    ) -> std::io::Result<(MulticastEndpoint, ReceiveTask)> {
        let (endpoint, receiver) = Self::open(settings)?;
        Ok((endpoint, receiver.deliver_to(deliver)?))
    }

    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.socket.local_addr()
    }
}

impl PacketSink for MulticastEndpoint {
    fn send(&mut self, bytes: &[u8]) -> std::io::Result<()> {
        self.socket.send_to(bytes, self.destination).map(|_| ())
    }
}
