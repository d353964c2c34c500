//! How team packets travel. The team-communication actor only knows two things:
//!
//! * it **sends** through a [`PacketSink`] (`Box<dyn PacketSink>`): the bytes of one sealed
//!   packet, to every robot on the network (a broadcast; receivers filter);
//! * it **receives** [`IncomingPacket`] messages on its actix address
//!   (`Recipient<IncomingPacket>`), one per datagram, bytes as they arrived.
//!
//! Two implementations carry exactly the same bytes: [`multicast`] (UDP multicast with
//! socket2, production and the multi-process tests) and the simulator's in-process network
//! (`crate::sim::network`), which implements [`PacketSink`] and delivers `IncomingPacket`s
//! with latency, loss, duplication and reordering of its own.
//!
//! [`pacing`] decides when the next packet goes out (send rate and message budget).

pub mod multicast;
pub mod pacing;
pub mod udp;

use std::net::SocketAddr;

pub use multicast::{MulticastEndpoint, MulticastSettings, PendingReceiver};
pub use pacing::SendPacer;
pub use udp::ReceiveTask;

/// Sends the bytes of one packet to the whole network.
pub trait PacketSink {
    /// Hands `bytes` to the network. An error is counted and warned about by the caller; the
    /// next packet is sent as usual (UDP is lossy anyway).
    fn send(&mut self, bytes: &[u8]) -> std::io::Result<()>;
}

/// One datagram as it arrived. `from` is the sender's socket address (the simulator gives
/// each robot a fixed made-up address, e.g. `10.0.<team>.<robot>:<port>`).
#[derive(Debug, Clone, PartialEq, Eq, actix::Message)]
#[rtype(result = "()")]
pub struct IncomingPacket {
    pub bytes: Vec<u8>,
    pub from: SocketAddr,
}
