//! [`ServoBus`] on a real serial port (USB2Dynamixel, RS-485 adapter, or a pseudo-terminal):
//! baud rate from the configuration, a response timeout per answer, bounded retries, the
//! status return level the servos are set to.

use std::io::{Read, Write};
use std::time::{Duration, Instant};

use crate::hw::dynamixel::{Instruction, BROADCAST_ID};
use crate::hw::servo::control_table::address;

use super::transaction::{BusStatistics, Link, Transactor};
use super::{BusError, ServoBus, ServoBusConfig};

/// The port could not be opened.
#[derive(Debug, thiserror::Error)]
#[error("serial port {path} at {baud_rate} bps: {message}")]
pub struct OpenError {
    pub path: String,
    pub baud_rate: u32,
    pub message: String,
}

/// The line: the port and the response deadline of the answer awaited.
pub struct SerialLink {
    port: Box<dyn serialport::SerialPort>,
    response_timeout: Duration,
    deadline: Instant,
}

impl Link for SerialLink {
    fn discard_input(&mut self) -> Result<(), BusError> {
        self.port
            .clear(serialport::ClearBuffer::Input)
            .map_err(|e| BusError::Io { kind: std::io::Error::from(e).kind() })
    }

    fn send(&mut self, bytes: &[u8]) -> Result<(), BusError> {
        self.port.write_all(bytes)?;
        self.port.flush()?;
        Ok(())
    }

    fn start_response(&mut self) {
        self.deadline = Instant::now() + self.response_timeout;
    }

    fn receive(&mut self, buffer: &mut [u8]) -> Result<usize, BusError> {
        let now = Instant::now();
        if now >= self.deadline {
            return Ok(0);
        }
        self.port
            .set_timeout(self.deadline - now)
            .map_err(|e| BusError::Io { kind: std::io::Error::from(e).kind() })?;
        match self.port.read(buffer) {
            Ok(count) => Ok(count),
            Err(error) if error.kind() == std::io::ErrorKind::TimedOut => Ok(0),
            Err(error) if error.kind() == std::io::ErrorKind::Interrupted => Ok(0),
            Err(error) => Err(error.into()),
        }
    }
}

/// The serial servo bus.
pub struct SerialBus {
    link: SerialLink,
    transactor: Transactor,
    config: ServoBusConfig,
}

impl std::fmt::Debug for SerialBus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SerialBus").field("port", &self.link.port.name()).field("config", &self.config).finish()
    }
}

impl SerialBus {
    /// Opens `path` at `baud_rate` (8N1, no flow control).
    pub fn open(path: &str, baud_rate: u32, config: &ServoBusConfig) -> Result<SerialBus, OpenError> {
        let response_timeout = Duration::from_micros(u64::from(config.response_timeout_us));
        let port = serialport::new(path, baud_rate)
            .data_bits(serialport::DataBits::Eight)
            .parity(serialport::Parity::None)
            .stop_bits(serialport::StopBits::One)
            .flow_control(serialport::FlowControl::None)
            .timeout(response_timeout)
            .open()
            .map_err(|e| OpenError { path: path.to_string(), baud_rate, message: e.to_string() })?;
        Ok(SerialBus {
            link: SerialLink { port, response_timeout, deadline: Instant::now() },
            transactor: Transactor::new(config.retries, config.status_return_level),
            config: config.clone(),
        })
    }

    /// Sets every servo to the configured status return level and return delay (at start-up),
    /// by broadcast WRITEs — never answered, whatever level the servos had — then pings each
    /// id (PING is answered at every level) to check it is there.
    pub fn apply_settings(&mut self, ids: &[u8]) -> Result<(), BusError> {
        self.write(BROADCAST_ID, address::STATUS_RETURN_LEVEL, &[self.config.status_return_level])?;
        self.write(BROADCAST_ID, address::RETURN_DELAY_TIME, &[self.config.return_delay_register()])?;
        for id in ids.iter().copied().filter(|id| *id != BROADCAST_ID) {
            self.ping(id)?;
        }
        Ok(())
    }

    pub fn statistics(&self) -> BusStatistics {
        self.transactor.statistics()
    }

    fn transact(&mut self, id: u8, instruction: Instruction<'_>, out: &mut [u8]) -> Result<(), BusError> {
        self.transactor.transact(&mut self.link, id, instruction, out)
    }
}

crate::servo_bus_via_transact!(SerialBus);
