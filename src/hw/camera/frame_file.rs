//! Recorded frame sequences (`docs/camera-frames.md`): the file magic `CSBPCAM1`, then per frame
//! a 44-byte little-endian header — marker `FRAM`, pixel format `YUYV`, width, height, exposure
//! (µs), head pan and tilt (f64 radians), payload length — and the YUYV bytes.
//!
//! The reader resynchronises on the `FRAM` marker: a damaged frame is one error (file, frame
//! index, what was expected) and the next good frame is read after it.

use std::fs::File;
use std::io::{BufReader, BufWriter, ErrorKind, Read, Write};
use std::path::Path;
use std::time::Duration;

use super::frame::{CameraFrame, HeadJoints};
use super::image::{yuyv_length, YuyvImage};
use super::source::{CameraError, FrameProblem, FrameSource};
use crate::clock::Timestamp;

/// The first eight bytes of a frame file.
pub const FILE_MAGIC: &[u8; 8] = b"CSBPCAM1";
/// The first four bytes of every frame header.
pub const FRAME_MARKER: &[u8; 4] = b"FRAM";
/// The one pixel format stored.
pub const YUYV_FOURCC: &[u8; 4] = b"YUYV";
/// Bytes of a frame header, marker included.
pub const HEADER_BYTES: usize = 44;
/// Payloads larger than this are taken for a damaged header.
const MAX_PAYLOAD: usize = 64 << 20;

/// Writes frames in the recorded format.
pub struct FrameFileWriter<W: Write> {
    out: W,
}

impl FrameFileWriter<BufWriter<File>> {
    pub fn create(path: &Path) -> std::io::Result<Self> {
        FrameFileWriter::new(BufWriter::new(File::create(path)?))
    }
}

impl<W: Write> FrameFileWriter<W> {
    /// Starts a recording on `out` (writes the file magic).
    pub fn new(mut out: W) -> std::io::Result<Self> {
        out.write_all(FILE_MAGIC)?;
        Ok(FrameFileWriter { out })
    }

    pub fn write_frame(&mut self, frame: &CameraFrame) -> std::io::Result<()> {
        let image = &frame.image;
        let length = u32::try_from(image.bytes().len()).map_err(|_| ErrorKind::InvalidInput)?;
        let mut header = Vec::with_capacity(HEADER_BYTES);
        header.extend_from_slice(FRAME_MARKER);
        header.extend_from_slice(YUYV_FOURCC);
        header.extend_from_slice(&image.width().to_le_bytes());
        header.extend_from_slice(&image.height().to_le_bytes());
        header.extend_from_slice(&(frame.exposure.0.as_micros() as u64).to_le_bytes());
        header.extend_from_slice(&frame.head.pan.to_le_bytes());
        header.extend_from_slice(&frame.head.tilt.to_le_bytes());
        header.extend_from_slice(&length.to_le_bytes());
        self.out.write_all(&header)?;
        self.out.write_all(image.bytes())
    }

    pub fn flush(&mut self) -> std::io::Result<()> {
        self.out.flush()
    }

    pub fn into_inner(self) -> W {
        self.out
    }
}

/// Reads a recorded frame sequence.
pub struct FrameFileReader<R: Read> {
    name: String,
    input: R,
    /// Bytes read so far (for messages).
    offset: u64,
    index: u64,
    /// The marker of the next header was already consumed while resynchronising.
    marker_consumed: bool,
    /// Bytes read ahead that belong to what follows (a truncated frame's successor); read first.
    pending: Vec<u8>,
    ended: bool,
}

impl FrameFileReader<BufReader<File>> {
    /// Opens a recording; a missing file or one that is not a recording is refused.
    pub fn open(path: &Path) -> Result<Self, CameraError> {
        let name = path.display().to_string();
        let file = File::open(path).map_err(|e| CameraError {
            source_name: name.clone(),
            index: 0,
            problem: FrameProblem::Device(format!("cannot open the file: {e}")),
        })?;
        FrameFileReader::new(name, BufReader::new(file))
    }
}

/// Reads until `buffer` is full or the input ends; the count read.
fn read_full(input: &mut impl Read, buffer: &mut [u8]) -> std::io::Result<usize> {
    let mut filled = 0;
    while filled < buffer.len() {
        match input.read(&mut buffer[filled..]) {
            Ok(0) => break,
            Ok(n) => filled += n,
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(filled)
}

fn le_u32(bytes: &[u8], at: usize) -> u32 {
    let mut word = [0u8; 4];
    word.copy_from_slice(&bytes[at..at + 4]);
    u32::from_le_bytes(word)
}

fn le_u64(bytes: &[u8], at: usize) -> u64 {
    let mut word = [0u8; 8];
    word.copy_from_slice(&bytes[at..at + 8]);
    u64::from_le_bytes(word)
}

impl<R: Read> FrameFileReader<R> {
    /// A reader over `input` known as `name` in messages; checks the file magic.
    pub fn new(name: String, mut input: R) -> Result<Self, CameraError> {
        let mut magic = [0u8; 8];
        let got = read_full(&mut input, &mut magic).map_err(|e| CameraError {
            source_name: name.clone(),
            index: 0,
            problem: FrameProblem::Device(e.to_string()),
        })?;
        if got < magic.len() || &magic != FILE_MAGIC {
            return Err(CameraError {
                source_name: name,
                index: 0,
                problem: FrameProblem::BadHeader(format!(
                    "not a frame recording: it does not start with {:?}",
                    String::from_utf8_lossy(FILE_MAGIC)
                )),
            });
        }
        Ok(FrameFileReader {
            name,
            input,
            offset: 8,
            index: 0,
            marker_consumed: false,
            pending: Vec::new(),
            ended: false,
        })
    }

    fn error(&mut self, problem: FrameProblem) -> CameraError {
        let error = CameraError { source_name: self.name.clone(), index: self.index, problem };
        self.index += 1;
        error
    }

    fn read(&mut self, buffer: &mut [u8]) -> Result<usize, CameraError> {
        let from_pending = self.pending.len().min(buffer.len());
        buffer[..from_pending].copy_from_slice(&self.pending[..from_pending]);
        self.pending.drain(..from_pending);
        match read_full(&mut self.input, &mut buffer[from_pending..]) {
            Ok(n) => {
                let n = n + from_pending;
                self.offset += n as u64;
                Ok(n)
            }
            Err(e) => {
                self.ended = true;
                Err(self.error(FrameProblem::Device(e.to_string())))
            }
        }
    }

    /// Skips `count` bytes; false when the input ended first.
    fn skip(&mut self, count: usize) -> Result<bool, CameraError> {
        let mut left = count;
        let mut chunk = [0u8; 4096];
        while left > 0 {
            let want = left.min(chunk.len());
            let got = self.read(&mut chunk[..want])?;
            if got < want {
                return Ok(false);
            }
            left -= got;
        }
        Ok(true)
    }

    /// Reads on to just after the next marker; the bytes skipped, and whether one was found.
    fn resynchronise(&mut self, window: [u8; 4]) -> Result<(u64, bool), CameraError> {
        let mut window = window;
        let mut skipped = 0u64;
        let mut byte = [0u8; 1];
        loop {
            if self.read(&mut byte)? == 0 {
                return Ok((skipped + 4, false));
            }
            window = [window[1], window[2], window[3], byte[0]];
            skipped += 1;
            if &window == FRAME_MARKER {
                return Ok((skipped, true));
            }
        }
    }

    fn read_frame(&mut self) -> Result<Option<CameraFrame>, CameraError> {
        let mut header = [0u8; HEADER_BYTES];
        let start = self.offset;
        let have = if self.marker_consumed {
            header[..4].copy_from_slice(FRAME_MARKER);
            self.marker_consumed = false;
            4
        } else {
            0
        };
        let got = have + self.read(&mut header[have..4])?;
        if got == 0 {
            self.ended = true;
            return Ok(None);
        }
        if got < 4 {
            self.ended = true;
            return Err(self.error(FrameProblem::Truncated { expected: HEADER_BYTES, got }));
        }
        if &header[..4] != FRAME_MARKER {
            let mut window = [0u8; 4];
            window.copy_from_slice(&header[..4]);
            let (skipped, found) = self.resynchronise(window)?;
            self.marker_consumed = found;
            self.ended = !found;
            return Err(self.error(FrameProblem::NoHeader { offset: start, skipped }));
        }
        let got = 4 + self.read(&mut header[4..])?;
        if got < HEADER_BYTES {
            self.ended = true;
            return Err(self.error(FrameProblem::Truncated { expected: HEADER_BYTES, got }));
        }
        let (width, height) = (le_u32(&header, 8), le_u32(&header, 12));
        let exposure = Timestamp(Duration::from_micros(le_u64(&header, 16)));
        let pan = f64::from_bits(le_u64(&header, 24));
        let tilt = f64::from_bits(le_u64(&header, 32));
        let length = le_u32(&header, 40) as usize;
        if length > MAX_PAYLOAD {
            // The length itself is damaged: find the next header instead of trusting it.
            return Err(self.error(FrameProblem::BadHeader(format!(
                "payload length {length} is over the {MAX_PAYLOAD}-byte limit"
            ))));
        }
        let fourcc = &header[4..8];
        let problem = if fourcc != YUYV_FOURCC {
            Some(FrameProblem::UnsupportedFormat { found: String::from_utf8_lossy(fourcc).into_owned() })
        } else if !(pan.is_finite() && tilt.is_finite()) {
            Some(FrameProblem::BadHeader(format!("head angles pan {pan}, tilt {tilt} are not numbers")))
        } else {
            match yuyv_length(width, height) {
                Err(e) => Some(FrameProblem::BadHeader(e.to_string())),
                Ok(expected) if expected != length => {
                    Some(FrameProblem::WrongSize { width, height, expected, got: length })
                }
                Ok(_) => None,
            }
        };
        if let Some(problem) = problem {
            if !self.skip(length)? {
                self.ended = true;
            }
            return Err(self.error(problem));
        }
        let mut bytes = vec![0u8; length];
        let got = self.read(&mut bytes)?;
        if got < length {
            self.ended = true;
            return Err(self.error(FrameProblem::Truncated { expected: length, got }));
        }
        if let Some(got) = self.next_header_inside(&bytes)? {
            return Err(self.error(FrameProblem::Truncated { expected: length, got }));
        }
        let image = match YuyvImage::from_bytes(width, height, bytes) {
            Ok(image) => image,
            Err(e) => return Err(self.error(FrameProblem::BadHeader(e.to_string()))),
        };
        self.index += 1;
        Ok(Some(CameraFrame { exposure, image, head: HeadJoints { pan, tilt } }))
    }
}

impl<R: Read> FrameFileReader<R> {
    /// A frame shorter than its header said swallows the next frame's header: when no header
    /// follows the payload but one starts inside it, the payload ends there. Those bytes are
    /// given back to be read next; the frame's true length is returned.
    fn next_header_inside(&mut self, payload: &[u8]) -> Result<Option<usize>, CameraError> {
        let mut next = [0u8; 4];
        let got = self.read(&mut next)?;
        self.offset -= got as u64;
        let mut rest = next[..got].to_vec();
        rest.append(&mut self.pending);
        self.pending = rest;
        if got == 0 || &next == FRAME_MARKER {
            return Ok(None);
        }
        let mut pattern = [0u8; 8];
        pattern[..4].copy_from_slice(FRAME_MARKER);
        pattern[4..].copy_from_slice(YUYV_FOURCC);
        let Some(at) = payload.windows(8).position(|w| w == pattern) else { return Ok(None) };
        let mut rest = payload[at..].to_vec();
        self.offset -= rest.len() as u64;
        rest.append(&mut self.pending);
        self.pending = rest;
        Ok(Some(at))
    }
}

impl<R: Read> FrameSource for FrameFileReader<R> {
    fn name(&self) -> &str {
        &self.name
    }

    fn next_frame(&mut self) -> Result<Option<CameraFrame>, CameraError> {
        if self.ended {
            return Ok(None);
        }
        self.read_frame()
    }
}
