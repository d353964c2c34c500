//! A packet on the stack: at most 4 + 255 bytes (LEN is one byte), so no allocation is needed to
//! build or hold one — the real-time loop encodes into a reused [`PacketBuffer`].

/// The longest possible packet: header (2) + id + LEN + LEN bytes (255 at most).
pub const MAX_PACKET: usize = 4 + 255;

/// The protocol 1.0 checksum over the bytes after the header and before the checksum:
/// `!(ID + LEN + B + ΣP) & 0xFF`.
pub fn checksum(body: &[u8]) -> u8 {
    !byte_sum(body)
}

/// The sum of the bytes, modulo 256.
fn byte_sum(bytes: &[u8]) -> u8 {
    bytes.iter().fold(0u8, |acc, b| acc.wrapping_add(*b))
}

/// Why a packet could not be built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum PacketError {
    /// More parameters than LEN (one byte) can count.
    #[error("{parameters} parameter bytes do not fit in one packet (at most 253)")]
    TooLong { parameters: usize },
}

/// One encoded packet, header to checksum.
#[derive(Clone)]
pub struct PacketBuffer {
    bytes: [u8; MAX_PACKET],
    length: usize,
    /// The sum of the bytes after the header so far, kept as they are written: summing them
    /// again from the buffer read back bytes stored a moment before, one word over several
    /// byte stores, which the processor cannot forward and waits for.
    sum: u8,
}

impl Default for PacketBuffer {
    fn default() -> Self {
        Self { bytes: [0; MAX_PACKET], length: 0, sum: 0 }
    }
}

impl std::fmt::Debug for PacketBuffer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "PacketBuffer[")?;
        for (i, b) in self.as_bytes().iter().enumerate() {
            if i > 0 {
                write!(f, " ")?;
            }
            write!(f, "{b:02X}")?;
        }
        write!(f, "]")
    }
}

impl PacketBuffer {
    pub fn new() -> Self {
        Self::default()
    }

    /// The encoded bytes.
    pub fn as_bytes(&self) -> &[u8] {
        self.bytes.get(..self.length).unwrap_or(&[])
    }

    /// Starts a packet `FF FF id LEN first` for `parameters` parameter bytes to follow.
    pub(crate) fn begin(&mut self, id: u8, first: u8, parameters: usize) -> Result<(), PacketError> {
        if parameters > 253 {
            return Err(PacketError::TooLong { parameters });
        }
        // LEN counts the parameters, the first byte and the checksum.
        let length = (parameters + 2) as u8;
        self.bytes[0] = 0xFF;
        self.bytes[1] = 0xFF;
        self.bytes[2] = id;
        self.bytes[3] = length;
        self.bytes[4] = first;
        self.length = 5;
        self.sum = id.wrapping_add(length).wrapping_add(first);
        Ok(())
    }

    /// Appends parameter bytes; `begin` reserved room for them.
    pub(crate) fn push(&mut self, data: &[u8]) {
        let end = (self.length + data.len()).min(MAX_PACKET - 1);
        let take = end - self.length;
        if let (Some(target), Some(source)) = (self.bytes.get_mut(self.length..end), data.get(..take)) {
            target.copy_from_slice(source);
            self.sum = self.sum.wrapping_add(byte_sum(source));
        }
        self.length = end;
    }

    /// Appends one parameter byte.
    pub(crate) fn push_byte(&mut self, byte: u8) {
        self.push(&[byte]);
    }

    /// Writes the checksum (of the sum kept while writing); the packet is complete.
    pub(crate) fn finish(&mut self) {
        if let Some(slot) = self.bytes.get_mut(self.length) {
            *slot = !self.sum;
            self.length += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checksum_of_the_ping_example() {
        // FF FF 01 02 01 FB: !(0x01 + 0x02 + 0x01) = 0xFB.
        assert_eq!(checksum(&[0x01, 0x02, 0x01]), 0xFB);
    }

    /// The checksum kept while writing is the one of the written bytes, for every split of the
    /// parameters into pushes and for a packet cut at the longest length.
    #[test]
    fn the_kept_checksum_is_the_checksum_of_the_bytes() {
        let parameters: Vec<u8> = (0..=252u8).map(|k| k.wrapping_mul(37).wrapping_add(11)).collect();
        for (count, split) in [(0, 0), (1, 0), (1, 1), (7, 3), (100, 99), (253, 128)] {
            let mut packet = PacketBuffer::new();
            assert!(packet.begin(0xFE, 0x83, count).is_ok());
            packet.push(&parameters[..split]);
            packet.push(&parameters[split..count]);
            packet.finish();
            let bytes = packet.as_bytes();
            let (body, last) = (&bytes[2..bytes.len() - 1], bytes[bytes.len() - 1]);
            assert_eq!(last, checksum(body), "{count} parameters split at {split}");
        }
        // More bytes than were announced are cut at the longest packet; the sum counts only those.
        let mut packet = PacketBuffer::new();
        assert!(packet.begin(1, 3, 253).is_ok());
        packet.push(&[0xAB; 300]);
        packet.finish();
        let bytes = packet.as_bytes();
        assert_eq!(bytes.len(), MAX_PACKET);
        assert_eq!(bytes[MAX_PACKET - 1], checksum(&bytes[2..MAX_PACKET - 1]));
    }

    #[test]
    fn too_many_parameters_is_an_error() {
        let mut packet = PacketBuffer::new();
        assert_eq!(packet.begin(1, 3, 254), Err(PacketError::TooLong { parameters: 254 }));
        assert!(packet.begin(1, 3, 253).is_ok());
    }
}
