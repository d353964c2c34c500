//! The simulated network's side of the transport traits: a robot's team-communication actor
//! sends through a [`SimPacketSink`] (a `net::transport::PacketSink`), and receives
//! `net::transport::IncomingPacket`s that the world delivers at their arrival time.

use std::cell::RefCell;
use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4};
use std::rc::Rc;

use super::network::{EndpointId, SimNetwork};
use crate::clock::Clock;
use crate::net::transport::PacketSink;

/// One robot's sending half on the simulated network.
pub struct SimPacketSink {
    pub(crate) network: Rc<RefCell<SimNetwork>>,
    pub(crate) endpoint: EndpointId,
    pub(crate) clock: Clock,
}

impl PacketSink for SimPacketSink {
    fn send(&mut self, bytes: &[u8]) -> std::io::Result<()> {
        self.network.borrow_mut().send(self.endpoint, bytes, self.clock.now());
        Ok(())
    }
}

/// The made-up address a simulated robot sends from: `10.0.<team>.<robot>:<port>`.
pub fn robot_address(team_number: u8, robot: u8, port: u16) -> SocketAddr {
    SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::new(10, 0, team_number, robot), port))
}
