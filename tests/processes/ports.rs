//! Ports for the processes under test, assigned by the OS and never released while they run:
//!
//! * the world link: `csbp world --port 0` binds a port of the OS's choosing and prints it
//!   (`world listening on 127.0.0.1:PORT, …`); the robots are pointed at what it printed;
//! * the ports the processes share (team packets, GameController packets): the test binds one
//!   with SO_REUSEADDR + SO_REUSEPORT on 127.0.0.1 port 0 and holds it until the processes are
//!   gone ([`HeldPort`]); the processes join that port as the robots of one host share it (they
//!   bind 0.0.0.0:PORT with the same options). The held socket is bound to 127.0.0.1, so the
//!   multicast datagrams (to the group's address) are not delivered to it.
//!
//! No port is picked, released and then bound again, so no other program can take one in
//! between.

use std::net::{Ipv4Addr, SocketAddr, SocketAddrV4, UdpSocket};

use socket2::{Domain, Protocol, Socket, Type};

/// A UDP port the OS assigned, held (and shareable) while this value lives.
pub struct HeldPort {
    _socket: UdpSocket,
    pub port: u16,
}

impl HeldPort {
    pub fn bind() -> HeldPort {
        let held = || -> std::io::Result<(UdpSocket, u16)> {
            let socket = Socket::new(Domain::IPV4, Type::DGRAM, Some(Protocol::UDP))?;
            socket.set_reuse_address(true)?;
            socket.set_reuse_port(true)?;
            socket.bind(&SocketAddr::V4(SocketAddrV4::new(Ipv4Addr::LOCALHOST, 0)).into())?;
            let socket: UdpSocket = socket.into();
            let port = socket.local_addr()?.port();
            Ok((socket, port))
        };
        let (socket, port) = held().unwrap_or_else(|e| panic!("cannot hold a UDP port on 127.0.0.1: {e}"));
        HeldPort { _socket: socket, port }
    }
}

/// The world link's port in the world's first line (`world listening on 127.0.0.1:PORT, …`).
pub fn world_link_port(line: &str) -> Option<u16> {
    let address = line.strip_prefix("world listening on ")?.split(',').next()?;
    address.parse::<SocketAddr>().ok().map(|a| a.port())
}

/// Multi-process tests run one at a time: each starts several real-time processes, and the
/// machine running the tests may have few cores.
pub fn one_multi_process_test_at_a_time() -> std::sync::MutexGuard<'static, ()> {
    static MACHINE: std::sync::Mutex<()> = std::sync::Mutex::new(());
    // A test that failed while holding the lock poisons it; the next one may run all the same.
    MACHINE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}
