//! One request/answer exchange over a byte link, shared by the serial bus and the in-process
//! emulated chain: encode the instruction, send it, wait for the status packet (when the status
//! return level says one comes), check it, retry a bounded number of times.

use crate::hw::dynamixel::decoder::DecodeEvent;
use crate::hw::dynamixel::scan::scan;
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
    /// Everything that arrived so far, where it lies, taken at once (not returned by a later
    /// [`Link::receive`]): for a link that holds its input in memory (the in-process chain),
    /// so an answer is decoded without a copy. `None` (the default): read through `receive`.
    fn take_received(&mut self) -> Option<&[u8]> {
        None
    }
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

    /// Counts one exchange made without [`Transactor::transact`] (the in-process chain's read
    /// cycle, [`crate::hw::bus::emulated`]) as a transaction without retries would count it.
    pub(crate) fn count_exchange(&mut self, sent: usize, received: usize, outcome: &Result<(), BusError>) {
        self.statistics.transactions += 1;
        self.statistics.bytes_sent += sent as u64;
        self.statistics.bytes_received += received as u64;
        match outcome {
            Err(BusError::NoAnswer { .. }) => self.statistics.no_answers += 1,
            Err(BusError::Checksum { .. }) => self.statistics.checksum_errors += 1,
            _ => {}
        }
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
        if self.decoder.buffered() == 0 {
            if let Some(mut rest) = link.take_received() {
                self.statistics.bytes_received += rest.len() as u64;
                loop {
                    let found = scan(rest);
                    rest = rest.get(found.skipped..).unwrap_or(&[]);
                    let Some((event, used)) = found.found else {
                        // An incomplete frame: the rest of it may still come through `receive`.
                        self.decoder.feed(rest);
                        break;
                    };
                    if let Some(outcome) = status_outcome(event, id, out) {
                        return outcome;
                    }
                    rest = rest.get(used..).unwrap_or(&[]);
                }
            }
        }
        let mut chunk = [0u8; 128];
        loop {
            while let Some(event) = self.decoder.next_event() {
                if let Some(outcome) = status_outcome(event, id, out) {
                    return outcome;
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

/// The outcome of awaiting servo `id`'s status when `answer` is everything that arrived (no
/// more comes): the first frame that settles it, or no answer.
pub(crate) fn status_from(answer: &[u8], id: u8, out: &mut [u8]) -> Result<(), BusError> {
    let mut rest = answer;
    loop {
        let found = scan(rest);
        rest = rest.get(found.skipped..).unwrap_or(&[]);
        let Some((event, used)) = found.found else { return Err(BusError::NoAnswer { id }) };
        if let Some(outcome) = status_outcome(event, id, out) {
            return outcome;
        }
        rest = rest.get(used..).unwrap_or(&[]);
    }
}

/// What a decoded frame means for a transaction awaiting servo `id`'s status: its outcome, or
/// `None` for a stray frame from another servo or noise (keep waiting). READ data lands in `out`.
fn status_outcome(event: DecodeEvent<'_>, id: u8, out: &mut [u8]) -> Option<Result<(), BusError>> {
    match event {
        DecodeEvent::Frame(frame) if frame.id == id => {
            let status = frame.as_status();
            if status.parameters.len() != out.len() && status.errors.is_empty() {
                return Some(Err(BusError::Malformed { id, reason: "wrong number of parameter bytes" }));
            }
            if status.parameters.len() == out.len() {
                out.copy_from_slice(status.parameters);
            }
            if !status.errors.is_empty() {
                return Some(Err(BusError::ServoError { id, errors: status.errors }));
            }
            Some(Ok(()))
        }
        DecodeEvent::BadChecksum { id: damaged, .. } if damaged == id => Some(Err(BusError::Checksum { id })),
        DecodeEvent::Frame(_) | DecodeEvent::BadChecksum { .. } => None,
    }
}
