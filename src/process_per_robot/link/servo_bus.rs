//! The robot's side of the servo exchange: a [`ServoBus`] whose line is the world link. Each
//! instruction packet goes to the world in one [`Message::Bus`] datagram; the world feeds it to
//! the robot's emulated servo chain and sends the status packets back in a
//! [`Message::BusReply`]. The protocol handling (answer expected or not, checksums, retries,
//! timeouts) is the same [`Transactor`] the serial bus uses: the engine cannot tell the world
//! link from a serial line.

use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

use super::message::{Message, RobotKey, MAX_DATAGRAM};
use crate::hw::bus::transaction::{BusStatistics, Link, Transactor};
use crate::hw::bus::BusError;
use crate::hw::dynamixel::Instruction;

/// The line: a UDP socket connected to the world, and the answer awaited.
pub struct WorldLine {
    socket: UdpSocket,
    robot: RobotKey,
    response_timeout: Duration,
    /// Wall-clock deadline of the answer awaited (the real-time thread may read std time).
    deadline: Instant,
    /// Status bytes received but not yet handed to the transactor.
    pending: Vec<u8>,
    datagram: Vec<u8>,
    /// Datagrams from the world that were not bus replies for this robot.
    pub foreign: u64,
}

impl WorldLine {
    /// A line over `socket` (bound on loopback) to the world at `world`.
    pub fn connect(
        socket: UdpSocket,
        world: SocketAddr,
        robot: RobotKey,
        response_timeout: Duration,
    ) -> std::io::Result<WorldLine> {
        socket.connect(world)?;
        Ok(WorldLine {
            socket,
            robot,
            response_timeout,
            deadline: Instant::now(),
            pending: Vec::with_capacity(1024),
            datagram: vec![0; MAX_DATAGRAM],
            foreign: 0,
        })
    }

    /// Takes the status bytes of one datagram into `pending`.
    fn take(&mut self, length: usize) {
        match Message::decode(self.datagram.get(..length).unwrap_or(&[])) {
            Ok(Message::BusReply { robot, bytes }) if robot == self.robot => self.pending.extend_from_slice(&bytes),
            _ => self.foreign += 1,
        }
    }
}

impl Link for WorldLine {
    fn discard_input(&mut self) -> Result<(), BusError> {
        self.pending.clear();
        self.socket.set_nonblocking(true)?;
        loop {
            match self.socket.recv(&mut self.datagram) {
                Ok(_) => continue,
                Err(error) if error.kind() == std::io::ErrorKind::WouldBlock => break,
                // A refused earlier datagram (the world not listening yet) is reported here.
                Err(error) if error.kind() == std::io::ErrorKind::ConnectionRefused => continue,
                Err(error) => {
                    self.socket.set_nonblocking(false)?;
                    return Err(error.into());
                }
            }
        }
        self.socket.set_nonblocking(false)?;
        Ok(())
    }

    fn send(&mut self, bytes: &[u8]) -> Result<(), BusError> {
        let message = Message::Bus { robot: self.robot, bytes: bytes.to_vec() };
        let datagram = message.encode().map_err(|_| BusError::Request { reason: "bus message does not encode" })?;
        match self.socket.send(&datagram) {
            Ok(_) => Ok(()),
            // The world is not (yet, or any more) there: like a silent bus.
            Err(error) if error.kind() == std::io::ErrorKind::ConnectionRefused => Ok(()),
            Err(error) => Err(error.into()),
        }
    }

    fn start_response(&mut self) {
        self.deadline = Instant::now() + self.response_timeout;
    }

    fn receive(&mut self, buffer: &mut [u8]) -> Result<usize, BusError> {
        loop {
            if !self.pending.is_empty() {
                let count = self.pending.len().min(buffer.len());
                if let (Some(out), Some(bytes)) = (buffer.get_mut(..count), self.pending.get(..count)) {
                    out.copy_from_slice(bytes);
                }
                self.pending.drain(..count);
                return Ok(count);
            }
            let now = Instant::now();
            if now >= self.deadline {
                return Ok(0);
            }
            self.socket.set_read_timeout(Some(self.deadline - now))?;
            match self.socket.recv(&mut self.datagram) {
                Ok(length) => self.take(length),
                Err(error)
                    if matches!(
                        error.kind(),
                        std::io::ErrorKind::WouldBlock
                            | std::io::ErrorKind::TimedOut
                            | std::io::ErrorKind::Interrupted
                            | std::io::ErrorKind::ConnectionRefused
                    ) =>
                {
                    continue
                }
                Err(error) => return Err(error.into()),
            }
        }
    }
}

/// The servo bus of a robot body simulated by `csbp world`.
pub struct RemoteServoBus {
    line: WorldLine,
    transactor: Transactor,
}

impl RemoteServoBus {
    /// `retries` and `status_return_level` as for a serial bus (`[hardware.servo_bus]`).
    pub fn new(line: WorldLine, retries: u8, status_return_level: u8) -> Self {
        RemoteServoBus { line, transactor: Transactor::new(retries, status_return_level) }
    }

    pub fn statistics(&self) -> BusStatistics {
        self.transactor.statistics()
    }

    fn transact(&mut self, id: u8, instruction: Instruction<'_>, out: &mut [u8]) -> Result<(), BusError> {
        self.transactor.transact(&mut self.line, id, instruction, out)
    }
}

crate::servo_bus_via_transact!(RemoteServoBus);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::bus::emulated::EmulatedChain;
    use crate::hw::bus::ServoBus;
    use crate::hw::servo::control_table::address;
    use crate::hw::servo::model::ServoModel;

    const KEY: RobotKey = RobotKey { team: 5, robot: 1 };

    /// A world stand-in on a thread: answers `requests` Bus datagrams from an emulated chain.
    fn serve(requests: usize) -> (SocketAddr, std::thread::JoinHandle<EmulatedChain>) {
        let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
        let address = socket.local_addr().unwrap();
        let handle = std::thread::spawn(move || {
            let mut chain = EmulatedChain::new(&[(1, ServoModel::Rx28), (2, ServoModel::Rx28)]);
            let mut buffer = vec![0; MAX_DATAGRAM];
            for _ in 0..requests {
                let (length, from) = socket.recv_from(&mut buffer).unwrap();
                let Ok(Message::Bus { robot, bytes }) = Message::decode(&buffer[..length]) else { continue };
                let mut replies = Vec::new();
                chain.handle(&bytes, &mut replies);
                if !replies.is_empty() {
                    socket.send_to(&Message::BusReply { robot, bytes: replies }.encode().unwrap(), from).unwrap();
                }
            }
            chain
        });
        (address, handle)
    }

    fn bus_to(world: SocketAddr, timeout_ms: u64) -> RemoteServoBus {
        let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
        let line = WorldLine::connect(socket, world, KEY, Duration::from_millis(timeout_ms)).unwrap();
        RemoteServoBus::new(line, 0, 2)
    }

    #[test]
    fn reads_and_writes_reach_the_world_chain() {
        let (world, server) = serve(4);
        let mut bus = bus_to(world, 2000);
        bus.ping(1).unwrap();
        bus.write_u16(2, address::GOAL_POSITION, 700).unwrap();
        assert_eq!(bus.read_u16(2, address::GOAL_POSITION).unwrap(), 700);
        assert_eq!(bus.read_state(1).unwrap().position, 512);
        let chain = server.join().unwrap();
        assert_eq!(chain.servo(2).unwrap().goal_position(), 700);
    }

    #[test]
    fn a_missing_servo_is_no_answer_and_a_silent_world_too() {
        let (world, server) = serve(1);
        let mut bus = bus_to(world, 50);
        assert_eq!(bus.ping(9), Err(BusError::NoAnswer { id: 9 }));
        server.join().unwrap();
        // The world stand-in has gone: no answer within the timeout, no panic.
        assert_eq!(bus.read_state(1), Err(BusError::NoAnswer { id: 1 }));
    }
}
