//! Little-endian reading and writing of packed C structs, bounds-checked (never panics).

/// Reads a packed struct from a byte slice; every read past the end is an error.
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

/// A read past the end of the packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("packet ends at byte {len}, field at offset {at} needs {need} bytes")]
pub struct ShortPacket {
    pub at: usize,
    pub need: usize,
    pub len: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, at: 0 }
    }
    pub fn offset(&self) -> usize {
        self.at
    }
    pub fn take(&mut self, need: usize) -> Result<&'a [u8], ShortPacket> {
        let error = ShortPacket { at: self.at, need, len: self.bytes.len() };
        let end = self.at.checked_add(need).ok_or(error)?;
        let slice = self.bytes.get(self.at..end).ok_or(error)?;
        self.at = end;
        Ok(slice)
    }
    pub fn u8(&mut self) -> Result<u8, ShortPacket> {
        Ok(self.take(1)?[0])
    }
    pub fn u16(&mut self) -> Result<u16, ShortPacket> {
        let b = self.take(2)?;
        Ok(u16::from_le_bytes([b[0], b[1]]))
    }
    pub fn i16(&mut self) -> Result<i16, ShortPacket> {
        let b = self.take(2)?;
        Ok(i16::from_le_bytes([b[0], b[1]]))
    }
    pub fn f32(&mut self) -> Result<f32, ShortPacket> {
        let b = self.take(4)?;
        Ok(f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    pub fn array<const N: usize>(&mut self) -> Result<[u8; N], ShortPacket> {
        let mut out = [0u8; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }
}

/// Writes a packed struct.
#[derive(Default)]
pub struct Writer {
    pub bytes: Vec<u8>,
}

impl Writer {
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }
    pub fn u16(&mut self, v: u16) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i16(&mut self, v: i16) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f32(&mut self, v: f32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }
    pub fn raw(&mut self, v: &[u8]) {
        self.bytes.extend_from_slice(v);
    }
}
