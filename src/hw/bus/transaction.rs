//! One request/answer exchange over a byte link, shared by the serial bus and the in-process
//! emulated chain: encode the instruction, send it, wait for the status packet (when the status
//! return level says one comes), check it, retry a bounded number of times.

use crate::hw::dynamixel::decoder::DecodeEvent;
use crate::hw::dynamixel::{Decoder, Instruction, PacketBuffer, BROADCAST_ID};

use super::BusError;

/// A half-duplex byte link to the servos.
pub trait Link {
    /// Drops bytes that arrived outside a transaction (late answers, noise).
    fn discard_input(&mut self) -> Result<(), BusError>;
    /// Sends one packet.
    fn send(&mut self, bytes: &[u8]) -> Result<(), BusError>;
    /// The response timeout starts now.
    fn start_response(&mut self);
    /// Reads what arrived into `buffer`, waiting at most until the response timeout is over;
    /// `Ok(0)` when it is.
    fn receive(&mut self, buffer: &mut [u8]) -> Result<usize, BusError>;
}

/// Counters since creation.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct BusStatistics {
    pub transactions: u64,
    pub retries: u64,
    pub no_answers: u64,
    pub checksum_errors: u64,
    pub bytes_sent: u64,
    pub bytes_received: u64,
}

/// Which instructions the servos answer, by status return level (protocol notes §2).
///
/// | instruction            | level 0 | level 1 | level 2 |
/// |------------------------|---------|---------|---------|
/// | PING                   | answer  | answer  | answer  |
/// | READ                   | —       | answer  | answer  |
/// | WRITE, REG_WRITE, …    | —       | —       | answer  |
/// | anything to 0xFE       | —       | —       | —       |
pub fn answer_expected(id: u8, instruction: &Instruction<'_>, status_return_level: u8) -> bool {
    if id == BROADCAST_ID {
        return false;
    }
    match instruction {
        Instruction::Ping => true,
        Instruction::Read { .. } => status_return_level >= 1,
        Instruction::SyncWrite { .. } => false,
        _ => status_return_level >= 2,
    }
}

/// The client side of the protocol: a reused packet buffer and decoder (no allocation).
#[derive(Debug)]
pub struct Transactor {
    decoder: Decoder,
    packet: PacketBuffer,
    retries: u8,
    status_return_level: u8,
    statistics: BusStatistics,
}

impl Transactor {
    pub fn new(retries: u8, status_return_level: u8) -> Self {
        Self {
            decoder: Decoder::new(),
            packet: PacketBuffer::new(),
            retries,
            status_return_level: status_return_level.min(2),
            statistics: BusStatistics::default(),
        }
    }

    pub fn statistics(&self) -> BusStatistics {
        self.statistics
    }

    pub fn status_return_level(&self) -> u8 {
        self.status_return_level
    }

    /// Sends `instruction` to `id` and awaits its answer; READ data lands in `out`.
    pub fn transact(
        &mut self,
        link: &mut impl Link,
        id: u8,
        instruction: Instruction<'_>,
        out: &mut [u8],
    ) -> Result<(), BusError> {
        if let Instruction::Read { length, .. } = instruction {
            if usize::from(length) != out.len() || length == 0 {
                return Err(BusError::Request { reason: "READ length must be 1..=255 and match the buffer" });
            }
            if id == BROADCAST_ID {
                return Err(BusError::Request { reason: "READ cannot go to the broadcast id" });
            }
        }
        instruction
            .encode(id, &mut self.packet)
            .map_err(|_| BusError::Request { reason: "instruction too long for one packet" })?;
        let expect = answer_expected(id, &instruction, self.status_return_level);
        let mut attempt = 0u8;
        loop {
            self.statistics.transactions += 1;
            link.discard_input()?;
            self.decoder.reset();
            link.send(self.packet.as_bytes())?;
            self.statistics.bytes_sent += self.packet.as_bytes().len() as u64;
            if !expect {
                return Ok(());
            }
            link.start_response();
            let result = self.await_status(link, id, out);
            match result {
                Err(BusError::NoAnswer { .. }) => self.statistics.no_answers += 1,
                Err(BusError::Checksum { .. }) => self.statistics.checksum_errors += 1,
                _ => {}
            }
            match result {
                Err(error) if error.is_transient() && attempt < self.retries => {
                    attempt += 1;
                    self.statistics.retries += 1;
                }
                other => return other,
            }
        }
    }

    fn await_status(&mut self, link: &mut impl Link, id: u8, out: &mut [u8]) -> Result<(), BusError> {
        let mut chunk = [0u8; 128];
        loop {
            while let Some(event) = self.decoder.next_event() {
                match event {
                    DecodeEvent::Frame(frame) if frame.id == id => {
                        let status = frame.as_status();
                        if status.parameters.len() != out.len() && status.errors.is_empty() {
                            return Err(BusError::Malformed { id, reason: "wrong number of parameter bytes" });
                        }
                        if status.parameters.len() == out.len() {
                            out.copy_from_slice(status.parameters);
                        }
                        if !status.errors.is_empty() {
                            return Err(BusError::ServoError { id, errors: status.errors });
                        }
                        return Ok(());
                    }
                    DecodeEvent::BadChecksum { id: damaged, .. } if damaged == id => {
                        return Err(BusError::Checksum { id });
                    }
                    // A stray frame from another servo, or noise: keep waiting.
                    DecodeEvent::Frame(_) | DecodeEvent::BadChecksum { .. } => {}
                }
            }
            let count = link.receive(&mut chunk)?;
            if count == 0 {
                return Err(BusError::NoAnswer { id });
            }
            self.statistics.bytes_received += count as u64;
            // After the events are drained the decoder holds at most one incomplete frame
            // (< 259 bytes), so a chunk always fits; should it not, start over with the chunk.
            let data = chunk.get(..count).unwrap_or(&[]);
            let taken = self.decoder.feed(data);
            if taken < data.len() {
                self.decoder.reset();
                self.decoder.feed(data.get(taken..).unwrap_or(&[]));
            }
        }
    }
}
