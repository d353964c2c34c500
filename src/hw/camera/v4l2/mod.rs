//! The robot's camera through Video4Linux2: YUYV at the configured size and rate, memory-mapped
//! streaming buffers, exposure and white balance set as `[camera]` says. Each frame is stamped
//! with the clock's time and the latest head angles read back from the servos.
//!
//! A frame of the wrong size is one error and the next frame is read; a camera that delivers
//! nothing for `stall_timeout_ms`, or whose device vanished, is closed and reopened every
//! `reopen_interval_ms` until it is back.
//!
//! The structures are declared here (`raw.rs`) over nix's ioctl macros: the `v4l` crate
//! generates them with bindgen and so needs libclang on every build machine, and `linuxvideo`
//! needs a newer Rust than this crate's `rust-version`.

mod raw;

use std::fs::{File, OpenOptions};
use std::os::fd::{AsFd, AsRawFd};
use std::time::Duration;

use nix::poll::{poll, PollFd, PollFlags, PollTimeout};

use super::config::CameraConfig;
use super::frame::CameraFrame;
use super::image::{yuyv_length, YuyvImage};
use super::source::{CameraError, FrameProblem, FrameSource, HeadReadback};
use crate::clock::Clock;

/// Buffers the driver fills in turn.
const BUFFERS: u32 = 4;

/// One mapped driver buffer.
struct Mapping {
    address: *mut libc::c_void,
    length: usize,
}

/// An open, streaming device.
struct Stream {
    file: File,
    buffers: Vec<Mapping>,
}

impl Drop for Stream {
    fn drop(&mut self) {
        let kind = raw::BUF_TYPE_VIDEO_CAPTURE as libc::c_int;
        // SAFETY: the descriptor is open (owned by `self.file`) and `kind` lives across the call.
        let _ = unsafe { raw::stream_off(self.file.as_raw_fd(), &kind) };
        for mapping in &self.buffers {
            // SAFETY: each mapping was returned by a successful mmap of exactly this length and
            // is unmapped once, here; no slice into it outlives `next_frame`.
            unsafe { libc::munmap(mapping.address, mapping.length) };
        }
    }
}

/// A V4L2 camera as a frame source.
pub struct V4l2Camera {
    config: CameraConfig,
    name: String,
    clock: Clock,
    head: HeadReadback,
    stream: Option<Stream>,
    index: u64,
}

fn problem(what: &str, error: impl std::fmt::Display) -> FrameProblem {
    FrameProblem::Device(format!("{what}: {error}"))
}

impl V4l2Camera {
    /// A camera on `device` (the config's own when None). It is opened at the first frame.
    pub fn new(config: &CameraConfig, device: Option<&str>, clock: Clock, head: HeadReadback) -> V4l2Camera {
        let name = device.unwrap_or(&config.device).to_string();
        V4l2Camera { config: config.clone(), name, clock, head, stream: None, index: 0 }
    }

    fn error(&mut self, problem: FrameProblem) -> CameraError {
        let error = CameraError { source_name: self.name.clone(), index: self.index, problem };
        self.index += 1;
        error
    }

    fn open(&self) -> Result<Stream, FrameProblem> {
        let file = OpenOptions::new().read(true).write(true).open(&self.name).map_err(|e| problem("cannot open", e))?;
        let fd = file.as_raw_fd();
        // SAFETY: the structure is integers and unions of integers: all zeros is a valid value.
        let mut capability: raw::Capability = unsafe { std::mem::zeroed() };
        // SAFETY: `fd` is open while `file` lives; the pointer is to a live structure of the type the request encodes.
        unsafe { raw::query_capability(fd, &mut capability) }.map_err(|e| problem("not a V4L2 device", e))?;
        let caps = if capability.capabilities & raw::CAP_DEVICE_CAPS != 0 {
            capability.device_caps
        } else {
            capability.capabilities
        };
        if caps & raw::CAP_VIDEO_CAPTURE == 0 || caps & raw::CAP_STREAMING == 0 {
            return Err(FrameProblem::Device("the device cannot stream video capture".into()));
        }
        // SAFETY: the structure is integers and unions of integers: all zeros is a valid value.
        let mut format: raw::Format = unsafe { std::mem::zeroed() };
        format.kind = raw::BUF_TYPE_VIDEO_CAPTURE;
        format.fmt.pix = raw::PixFormat {
            width: self.config.width,
            height: self.config.height,
            pixelformat: raw::PIX_FMT_YUYV,
            field: raw::FIELD_NONE,
            // SAFETY: an all-zero PixFormat is valid (plain integers).
            ..unsafe { std::mem::zeroed() }
        };
        // SAFETY: `fd` is open while `file` lives; the pointer is to a live structure of the type the request encodes.
        unsafe { raw::set_format(fd, &mut format) }.map_err(|e| problem("setting the format", e))?;
        // SAFETY: the driver filled the `pix` member for a video-capture format.
        let granted = unsafe { format.fmt.pix };
        if granted.pixelformat != raw::PIX_FMT_YUYV {
            let found = String::from_utf8_lossy(&granted.pixelformat.to_le_bytes()).into_owned();
            return Err(FrameProblem::UnsupportedFormat { found });
        }
        if (granted.width, granted.height) != (self.config.width, self.config.height) {
            return Err(FrameProblem::Device(format!(
                "the driver offers {}×{}, the config asks for {}×{}",
                granted.width, granted.height, self.config.width, self.config.height
            )));
        }
        self.set_rate_and_controls(fd);
        let mut request = raw::RequestBuffers {
            count: BUFFERS,
            kind: raw::BUF_TYPE_VIDEO_CAPTURE,
            memory: raw::MEMORY_MMAP,
            capabilities: 0,
            flags: 0,
        };
        // SAFETY: `fd` is open while `file` lives; the pointer is to a live structure of the type the request encodes.
        unsafe { raw::request_buffers(fd, &mut request) }.map_err(|e| problem("requesting buffers", e))?;
        let mut stream = Stream { file, buffers: Vec::new() };
        for index in 0..request.count {
            let mut buffer = Self::buffer(index);
            // SAFETY: `fd` is open while `file` lives; the pointer is to a live structure of the type the request encodes.
            unsafe { raw::query_buffer(fd, &mut buffer) }.map_err(|e| problem("querying a buffer", e))?;
            // SAFETY: for MMAP buffers the driver sets the `offset` member.
            let offset = unsafe { buffer.m.offset };
            let length = buffer.length as usize;
            // SAFETY: a shared read mapping of the driver's buffer at the offset it gave.
            let address = unsafe {
                libc::mmap(
                    std::ptr::null_mut(),
                    length,
                    libc::PROT_READ | libc::PROT_WRITE,
                    libc::MAP_SHARED,
                    fd,
                    offset as libc::off_t,
                )
            };
            if address == libc::MAP_FAILED {
                return Err(problem("mapping a buffer", std::io::Error::last_os_error()));
            }
            stream.buffers.push(Mapping { address, length });
            // SAFETY: `fd` is open while `file` lives; the pointer is to a live structure of the type the request encodes.
            unsafe { raw::queue_buffer(fd, &mut buffer) }.map_err(|e| problem("queueing a buffer", e))?;
        }
        let kind = raw::BUF_TYPE_VIDEO_CAPTURE as libc::c_int;
        // SAFETY: `fd` is open while `file` lives; the pointer is to a live structure of the type the request encodes.
        unsafe { raw::stream_on(fd, &kind) }.map_err(|e| problem("starting the stream", e))?;
        Ok(stream)
    }

    fn buffer(index: u32) -> raw::Buffer {
        // SAFETY: an all-zero v4l2_buffer is valid (integers, a timeval, a union of integers).
        let mut buffer: raw::Buffer = unsafe { std::mem::zeroed() };
        buffer.index = index;
        buffer.kind = raw::BUF_TYPE_VIDEO_CAPTURE;
        buffer.memory = raw::MEMORY_MMAP;
        buffer
    }

    /// Frame rate, exposure, white balance: a camera without such a control keeps its own
    /// (said once in the log, not an error).
    fn set_rate_and_controls(&self, fd: i32) {
        // SAFETY: an all-zero v4l2_streamparm is valid.
        let mut parm: raw::StreamParm = unsafe { std::mem::zeroed() };
        parm.kind = raw::BUF_TYPE_VIDEO_CAPTURE;
        let denominator = (self.config.fps * 1000.0).round() as u32;
        parm.parm.capture = raw::CaptureParm {
            capability: raw::CAPTURE_TIMEPERFRAME,
            capturemode: 0,
            timeperframe: raw::Fraction { numerator: 1000, denominator },
            extendedmode: 0,
            readbuffers: 0,
            reserved: [0; 4],
        };
        // SAFETY: `fd` is open and `parm` is a live v4l2_streamparm.
        if let Err(e) = unsafe { raw::set_stream_parameters(fd, &mut parm) } {
            tracing::warn!(device = %self.name, "camera: frame rate {} fps not set: {e}", self.config.fps);
        }
        let mut controls = Vec::new();
        if self.config.exposure_us > 0 {
            controls.push((raw::CID_EXPOSURE_AUTO, raw::EXPOSURE_MANUAL, "manual exposure"));
            controls.push((raw::CID_EXPOSURE_ABSOLUTE, (self.config.exposure_us / 100).max(1) as i32, "exposure"));
        } else {
            controls.push((raw::CID_EXPOSURE_AUTO, raw::EXPOSURE_APERTURE_PRIORITY, "automatic exposure"));
        }
        if self.config.white_balance_k > 0 {
            controls.push((raw::CID_AUTO_WHITE_BALANCE, 0, "manual white balance"));
            controls.push((raw::CID_WHITE_BALANCE_TEMPERATURE, self.config.white_balance_k as i32, "white balance"));
        } else {
            controls.push((raw::CID_AUTO_WHITE_BALANCE, 1, "automatic white balance"));
        }
        for (id, value, what) in controls {
            let mut control = raw::Control { id, value };
            // SAFETY: `fd` is open and `control` is a live v4l2_control.
            if let Err(e) = unsafe { raw::set_control(fd, &mut control) } {
                tracing::warn!(device = %self.name, "camera: {what} ({value}) not set: {e}");
            }
        }
    }

    /// Waits for and copies out one frame of the open stream.
    fn capture(&mut self) -> Result<CameraFrame, FrameProblem> {
        let expected = yuyv_length(self.config.width, self.config.height).map_err(|e| problem("config", e))?;
        let Some(stream) = self.stream.as_ref() else {
            return Err(FrameProblem::Device("not open".into()));
        };
        let waited_ms = self.config.stall_timeout_ms;
        let timeout = PollTimeout::try_from(Duration::from_millis(waited_ms)).unwrap_or(PollTimeout::MAX);
        let mut fds = [PollFd::new(stream.file.as_fd(), PollFlags::POLLIN)];
        match poll(&mut fds, timeout) {
            Ok(0) => {
                return Err(FrameProblem::Stalled { waited_ms, period_ms: self.config.period_ms(), reopening: true })
            }
            Ok(_) => {}
            Err(e) => return Err(problem("waiting for a frame", e)),
        }
        let fd = stream.file.as_raw_fd();
        let mut buffer = Self::buffer(0);
        // SAFETY: `fd` is open and `buffer` is a live v4l2_buffer.
        unsafe { raw::dequeue_buffer(fd, &mut buffer) }.map_err(|e| problem("dequeueing a frame", e))?;
        let exposure = self.clock.now();
        let used = buffer.bytesused as usize;
        let bytes = stream.buffers.get(buffer.index as usize).map(|mapping| {
            // SAFETY: the driver handed this buffer back filled; it stays mapped and is not
            // queued again until after the copy.
            let all = unsafe { std::slice::from_raw_parts(mapping.address as *const u8, mapping.length) };
            all.get(..used.min(all.len())).map(<[u8]>::to_vec).unwrap_or_default()
        });
        let damaged = buffer.flags & raw::BUF_FLAG_ERROR != 0;
        // SAFETY: as above; the buffer goes back to the driver.
        unsafe { raw::queue_buffer(fd, &mut buffer) }.map_err(|e| problem("queueing a buffer", e))?;
        let Some(bytes) = bytes else {
            return Err(FrameProblem::Device(format!("the driver returned unknown buffer {}", buffer.index)));
        };
        if damaged || bytes.len() < expected {
            return Err(FrameProblem::Truncated { expected, got: bytes.len() });
        }
        let (width, height) = (self.config.width, self.config.height);
        let image = YuyvImage::from_bytes(width, height, bytes).map_err(|_| FrameProblem::WrongSize {
            width,
            height,
            expected,
            got: used,
        })?;
        Ok(CameraFrame { exposure, image, head: self.head.latest() })
    }
}

impl FrameSource for V4l2Camera {
    fn name(&self) -> &str {
        &self.name
    }

    fn next_frame(&mut self) -> Result<Option<CameraFrame>, CameraError> {
        if self.stream.is_none() {
            match self.open() {
                Ok(stream) => self.stream = Some(stream),
                Err(problem) => {
                    // Not there (yet, or again): wait before the next attempt.
                    std::thread::sleep(Duration::from_millis(self.config.reopen_interval_ms));
                    return Err(self.error(problem));
                }
            }
        }
        match self.capture() {
            Ok(frame) => {
                self.index += 1;
                Ok(Some(frame))
            }
            Err(problem) => {
                if !matches!(problem, FrameProblem::Truncated { .. } | FrameProblem::WrongSize { .. }) {
                    // Stalled or gone: close it; the next call reopens it.
                    self.stream = None;
                }
                Err(self.error(problem))
            }
        }
    }
}
