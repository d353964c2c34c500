//! The robot's side of the frame stream: a [`FrameSource`] that connects to the world, says
//! hello, takes the welcome's camera calibration and reads the frames, blocking on the camera
//! thread. Every problem is one [`CameraError`] naming the stream and what was expected:
//!
//! * no frame within the stall timeout: `Stalled` (the connection stays; the next call waits
//!   again, so frames that come back are read on);
//! * a frame whose size does not fit its length, or another pixel format: that frame is
//!   skipped by its length (the boundaries hold);
//! * no `FRAM` header where a frame starts, or the stream closed inside a frame (truncated):
//!   the connection is dropped and opened again (the world starts each connection at a frame
//!   boundary);
//! * the world not there, or it refused the robot: retried every reconnect interval.

use std::io::{ErrorKind, Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use super::handshake::{HandshakeError, Hello, Welcome, WelcomeStatus, VERSION, WELCOME_BYTES};
use crate::hw::camera::frame_file::HEADER_BYTES;
use crate::hw::camera::{CameraCalibration, CameraError, CameraFrame, FrameHeader, FrameProblem, FrameSource};

/// How the robot waits for frames.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StreamSettings {
    /// No frame this long: the stream has stalled.
    pub stall_timeout: Duration,
    /// Between two attempts to (re)connect.
    pub reconnect_interval: Duration,
}

/// The frames of one robot from the world at one address.
pub struct WorldFrameStream {
    address: SocketAddr,
    hello: Hello,
    settings: StreamSettings,
    name: String,
    /// Who serves the frames, in errors ("the world", "the robot").
    peer: &'static str,
    stream: Option<TcpStream>,
    /// Bytes received and not yet part of a whole frame.
    pending: Vec<u8>,
    chunk: Vec<u8>,
    index: u64,
    frame_period_ms: u64,
    /// The latest welcome's calibration, shared with the vision.
    calibration: Arc<Mutex<Option<CameraCalibration>>>,
    /// The world serves no frames (mode `model`): the stream has ended.
    ended: bool,
}

impl WorldFrameStream {
    pub fn new(address: SocketAddr, team: u8, robot: u8, settings: StreamSettings) -> WorldFrameStream {
        WorldFrameStream {
            address,
            hello: Hello { team, robot },
            settings,
            name: format!("world frame stream tcp://{address} (robot {robot} of team {team})"),
            peer: "the world",
            stream: None,
            pending: Vec::new(),
            chunk: vec![0; 64 << 10],
            index: 0,
            frame_period_ms: 0,
            calibration: Arc::default(),
            ended: false,
        }
    }

    /// The same stream under another name in its errors, served by `peer` (a robot's camera
    /// tap for the calibration page: "the robot").
    pub fn named(mut self, name: String, peer: &'static str) -> WorldFrameStream {
        self.name = name;
        self.peer = peer;
        self
    }

    /// The camera calibration of the latest welcome (None before the first).
    pub fn calibration(&self) -> Arc<Mutex<Option<CameraCalibration>>> {
        self.calibration.clone()
    }

    fn error(&mut self, problem: FrameProblem) -> CameraError {
        let error = CameraError { source_name: self.name.clone(), index: self.index, problem };
        self.index += 1;
        error
    }

    fn disconnect(&mut self) {
        self.stream = None;
        self.pending.clear();
    }

    /// Connects and shakes hands. `Ok(false)`: the world serves no frames.
    fn connect(&mut self) -> Result<bool, FrameProblem> {
        let wait = self.settings.reconnect_interval.max(Duration::from_millis(10));
        let mut stream = TcpStream::connect_timeout(&self.address, wait)
            .map_err(|e| FrameProblem::Device(format!("cannot connect: {e}")))?;
        let _ = stream.set_nodelay(true);
        stream.set_read_timeout(Some(self.settings.stall_timeout)).map_err(|e| FrameProblem::Device(e.to_string()))?;
        stream.write_all(&self.hello.encode()).map_err(|e| FrameProblem::Device(format!("hello not sent: {e}")))?;
        let mut bytes = [0u8; WELCOME_BYTES];
        stream.read_exact(&mut bytes).map_err(|e| FrameProblem::Device(format!("no welcome: {e}")))?;
        let welcome = Welcome::decode(&bytes).map_err(|e| match e {
            HandshakeError::Version(theirs) => FrameProblem::Device(format!(
                "{} speaks frame stream version {theirs}, this build {VERSION}",
                self.peer
            )),
            other => FrameProblem::BadHeader(format!("welcome: {other}")),
        })?;
        match welcome.status {
            WelcomeStatus::Frames => {}
            WelcomeStatus::NoFrames => return Ok(false),
            WelcomeStatus::UnknownRobot => {
                return Err(FrameProblem::Device(format!("{} has no such robot", self.peer)))
            }
            WelcomeStatus::VersionRefused => {
                return Err(FrameProblem::Device(format!("{} refused frame stream version {VERSION}", self.peer)))
            }
        }
        if let Ok(mut calibration) = self.calibration.lock() {
            *calibration = Some(welcome.calibration);
        }
        self.frame_period_ms = u64::from(welcome.frame_period_ms);
        self.stream = Some(stream);
        self.pending.clear();
        Ok(true)
    }

    /// Reads until `want` bytes are pending or the stall timeout has passed.
    fn fill(&mut self, want: usize, deadline: Instant) -> Result<(), FrameProblem> {
        while self.pending.len() < want {
            let peer = self.peer;
            let Some(stream) = self.stream.as_mut() else {
                return Err(FrameProblem::Device("not connected".into()));
            };
            let now = Instant::now();
            if now >= deadline {
                return Err(self.stalled());
            }
            let _ = stream.set_read_timeout(Some((deadline - now).max(Duration::from_millis(1))));
            let room = (want - self.pending.len()).min(self.chunk.len());
            match stream.read(&mut self.chunk[..room]) {
                Ok(0) => {
                    let got = self.pending.len();
                    self.disconnect();
                    return Err(if got == 0 {
                        FrameProblem::Device(format!("{peer} closed the stream"))
                    } else {
                        FrameProblem::Truncated { expected: want, got }
                    });
                }
                Ok(count) => self.pending.extend_from_slice(&self.chunk[..count]),
                Err(error) if matches!(error.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {}
                Err(error) if error.kind() == ErrorKind::Interrupted => {}
                Err(error) => {
                    self.disconnect();
                    return Err(FrameProblem::Device(error.to_string()));
                }
            }
        }
        Ok(())
    }

    fn stalled(&self) -> FrameProblem {
        FrameProblem::Stalled {
            waited_ms: self.settings.stall_timeout.as_millis() as u64,
            period_ms: self.frame_period_ms,
            reopening: false,
        }
    }

    fn read_frame(&mut self) -> Result<CameraFrame, FrameProblem> {
        let deadline = Instant::now() + self.settings.stall_timeout;
        self.fill(HEADER_BYTES, deadline)?;
        let mut bytes = [0u8; HEADER_BYTES];
        bytes.copy_from_slice(&self.pending[..HEADER_BYTES]);
        let header = match FrameHeader::parse(&bytes) {
            Ok(header) => header,
            Err(problem) => {
                // The frame boundaries are lost: a new connection starts at one again.
                self.disconnect();
                return Err(problem);
            }
        };
        let total = HEADER_BYTES + header.length;
        self.fill(total, deadline)?;
        let pixels = self.pending[HEADER_BYTES..total].to_vec();
        self.pending.drain(..total);
        header.frame(pixels)
    }
}

impl FrameSource for WorldFrameStream {
    fn name(&self) -> &str {
        &self.name
    }

    fn next_frame(&mut self) -> Result<Option<CameraFrame>, CameraError> {
        if self.ended {
            return Ok(None);
        }
        if self.stream.is_none() {
            match self.connect() {
                Ok(true) => {}
                Ok(false) => {
                    self.ended = true;
                    return Ok(None);
                }
                Err(problem) => {
                    std::thread::sleep(self.settings.reconnect_interval);
                    return Err(self.error(problem));
                }
            }
        }
        match self.read_frame() {
            Ok(frame) => {
                self.index += 1;
                Ok(Some(frame))
            }
            Err(problem) => Err(self.error(problem)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clock::Timestamp;
    use crate::hw::camera::{CameraMount, HeadJoints, LensKind, Yuv, YuyvImage};
    use std::net::TcpListener;

    fn welcome() -> Welcome {
        Welcome {
            version: VERSION,
            status: WelcomeStatus::Frames,
            calibration: CameraCalibration {
                lens: LensKind::Equidistant,
                horizontal_fov: 3.1,
                mount: CameraMount { height: 0.4 },
            },
            frame_period_ms: 50,
        }
    }

    fn frame(shade: u8) -> CameraFrame {
        CameraFrame {
            exposure: Timestamp::from_millis(u64::from(shade)),
            image: YuyvImage::filled(4, 2, Yuv { y: shade, u: 128, v: 128 }).unwrap(),
            head: HeadJoints { pan: 0.1, tilt: 0.2 },
        }
    }

    fn bytes_of(frame: &CameraFrame) -> Vec<u8> {
        let mut bytes = FrameHeader::encode(frame).to_vec();
        bytes.extend_from_slice(frame.image.bytes());
        bytes
    }

    /// A world stand-in on a thread: welcomes each connection and writes its script's bytes
    /// (one script per connection), with a pause where a script has `None`.
    fn world(scripts: Vec<Vec<Option<Vec<u8>>>>) -> SocketAddr {
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let address = listener.local_addr().unwrap();
        std::thread::spawn(move || {
            for script in scripts {
                let (mut stream, _) = listener.accept().unwrap();
                let mut hello = [0u8; 7];
                stream.read_exact(&mut hello).unwrap();
                assert_eq!(Hello::decode(&hello).unwrap(), Hello { team: 12, robot: 1 });
                stream.write_all(&welcome().encode()).unwrap();
                for step in script {
                    match step {
                        Some(bytes) => stream.write_all(&bytes).unwrap(),
                        None => std::thread::sleep(Duration::from_millis(150)),
                    }
                }
                std::thread::sleep(Duration::from_millis(20));
            }
        });
        address
    }

    fn stream_to(address: SocketAddr) -> WorldFrameStream {
        let settings =
            StreamSettings { stall_timeout: Duration::from_millis(80), reconnect_interval: Duration::from_millis(10) };
        WorldFrameStream::new(address, 12, 1, settings)
    }

    #[test]
    fn frames_arrive_and_a_stall_is_reported_and_the_frames_after_it_are_read() {
        let address = world(vec![vec![Some(bytes_of(&frame(10))), None, Some(bytes_of(&frame(20)))]]);
        let mut stream = stream_to(address);
        assert_eq!(stream.next_frame().unwrap(), Some(frame(10)));
        assert_eq!(stream.calibration().lock().unwrap().unwrap(), welcome().calibration);
        let stalled = stream.next_frame().unwrap_err();
        assert!(
            matches!(stalled.problem, FrameProblem::Stalled { waited_ms: 80, period_ms: 50, reopening: false }),
            "{stalled}"
        );
        assert!(stalled.to_string().contains(&format!("tcp://{address}")), "{stalled}");
        // The pause was longer than the stall timeout; the next frame is read on the same stream.
        let mut next = stream.next_frame();
        if next.is_err() {
            next = stream.next_frame();
        }
        assert_eq!(next.unwrap(), Some(frame(20)));
    }

    #[test]
    fn a_wrongly_sized_frame_is_skipped_and_a_truncated_one_reconnects() {
        let mut wrong = bytes_of(&frame(30));
        wrong[40..44].copy_from_slice(&12u32.to_le_bytes());
        wrong.truncate(HEADER_BYTES + 12);
        let mut cut = bytes_of(&frame(40));
        cut.truncate(HEADER_BYTES + 5);
        let address =
            world(vec![vec![Some(wrong), Some(bytes_of(&frame(31))), Some(cut)], vec![Some(bytes_of(&frame(50)))]]);
        let mut stream = stream_to(address);
        let error = stream.next_frame().unwrap_err();
        assert!(
            matches!(error.problem, FrameProblem::WrongSize { width: 4, height: 2, expected: 16, got: 12 }),
            "{error}"
        );
        assert_eq!(stream.next_frame().unwrap(), Some(frame(31)), "the boundaries hold after a wrong size");
        let error = stream.next_frame().unwrap_err();
        assert!(matches!(error.problem, FrameProblem::Truncated { expected: 60, got: 49 }), "{error}");
        assert_eq!(stream.next_frame().unwrap(), Some(frame(50)), "a new connection after a truncated frame");
    }

    #[test]
    fn a_world_without_frames_ends_the_stream() {
        let listener = TcpListener::bind("127.0.0.1:0").unwrap();
        let address = listener.local_addr().unwrap();
        std::thread::spawn(move || {
            let (mut stream, _) = listener.accept().unwrap();
            let mut hello = [0u8; 7];
            stream.read_exact(&mut hello).unwrap();
            stream.write_all(&Welcome::refusal(WelcomeStatus::NoFrames).encode()).unwrap();
        });
        assert_eq!(stream_to(address).next_frame().unwrap(), None);
    }
}
