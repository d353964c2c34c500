//! The frame stream's two handshake messages, fixed-size and little-endian. A robot opens the
//! connection with a [`Hello`]; the world answers with one [`Welcome`] and, when its status is
//! [`WelcomeStatus::Frames`], the frames follow, each a 44-byte `FRAM` header and its pixels
//! (`hw::camera::FrameHeader`).

use crate::hw::camera::{CameraCalibration, CameraMount, LensKind};

/// The first four bytes of both handshake messages.
pub const MAGIC: [u8; 4] = *b"CSBF";
/// The protocol version this build speaks.
pub const VERSION: u8 = 1;
/// Bytes of a [`Hello`].
pub const HELLO_BYTES: usize = 7;
/// Bytes of a [`Welcome`].
pub const WELCOME_BYTES: usize = 27;

/// Robot → world: "send me the frames of this robot".
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Hello {
    pub team: u8,
    pub robot: u8,
}

/// What the world says to a hello.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WelcomeStatus {
    /// Frames follow.
    Frames = 0,
    /// No such robot in the world's match.
    UnknownRobot = 1,
    /// The world runs perception mode `model`: no pixels, the percepts come over the world link.
    NoFrames = 2,
    /// The hello's protocol version is not this world's (the welcome carries the world's).
    VersionRefused = 3,
}

/// World → robot: the answer to a hello, with the calibration of the robot's simulated camera
/// and its frame period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Welcome {
    pub version: u8,
    pub status: WelcomeStatus,
    pub calibration: CameraCalibration,
    pub frame_period_ms: u32,
}

/// Bytes that are not a handshake message of this protocol.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum HandshakeError {
    #[error("does not start with the magic bytes CSBF")]
    Magic,
    #[error("protocol version {0}, this build speaks version {VERSION}")]
    Version(u8),
    #[error("unknown {field} {value}")]
    Unknown { field: &'static str, value: u8 },
    #[error("calibration is not usable: {0}")]
    Calibration(String),
}

fn header(bytes: &[u8]) -> Result<(), HandshakeError> {
    if bytes.get(..4) != Some(&MAGIC[..]) {
        return Err(HandshakeError::Magic);
    }
    Ok(())
}

impl Hello {
    pub fn encode(&self) -> [u8; HELLO_BYTES] {
        [MAGIC[0], MAGIC[1], MAGIC[2], MAGIC[3], VERSION, self.team, self.robot]
    }

    /// A hello of this version; `Version` for one of another (the world then refuses it).
    pub fn decode(bytes: &[u8; HELLO_BYTES]) -> Result<Hello, HandshakeError> {
        header(bytes)?;
        match bytes[4] {
            VERSION => Ok(Hello { team: bytes[5], robot: bytes[6] }),
            other => Err(HandshakeError::Version(other)),
        }
    }
}

fn f64_at(bytes: &[u8; WELCOME_BYTES], at: usize) -> f64 {
    let mut word = [0u8; 8];
    word.copy_from_slice(&bytes[at..at + 8]);
    f64::from_le_bytes(word)
}

impl Welcome {
    /// A refusal (the calibration fields are zero).
    pub fn refusal(status: WelcomeStatus) -> Welcome {
        Welcome {
            version: VERSION,
            status,
            calibration: CameraCalibration {
                lens: LensKind::Equidistant,
                horizontal_fov: 0.0,
                mount: CameraMount { height: 0.0 },
            },
            frame_period_ms: 0,
        }
    }

    pub fn encode(&self) -> [u8; WELCOME_BYTES] {
        let mut bytes = [0u8; WELCOME_BYTES];
        bytes[..4].copy_from_slice(&MAGIC);
        bytes[4] = self.version;
        bytes[5] = self.status as u8;
        bytes[6] = match self.calibration.lens {
            LensKind::Equidistant => 0,
            LensKind::Rectilinear => 1,
        };
        bytes[7..15].copy_from_slice(&self.calibration.horizontal_fov.to_le_bytes());
        bytes[15..23].copy_from_slice(&self.calibration.mount.height.to_le_bytes());
        bytes[23..27].copy_from_slice(&self.frame_period_ms.to_le_bytes());
        bytes
    }

    /// A welcome. Another version is returned as it came (status `VersionRefused`): the caller
    /// names both versions.
    pub fn decode(bytes: &[u8; WELCOME_BYTES]) -> Result<Welcome, HandshakeError> {
        header(bytes)?;
        let status = match bytes[5] {
            0 => WelcomeStatus::Frames,
            1 => WelcomeStatus::UnknownRobot,
            2 => WelcomeStatus::NoFrames,
            3 => WelcomeStatus::VersionRefused,
            value => return Err(HandshakeError::Unknown { field: "welcome status", value }),
        };
        if bytes[4] != VERSION {
            return Err(HandshakeError::Version(bytes[4]));
        }
        let lens = match bytes[6] {
            0 => LensKind::Equidistant,
            1 => LensKind::Rectilinear,
            value => return Err(HandshakeError::Unknown { field: "lens kind", value }),
        };
        let calibration = CameraCalibration {
            lens,
            horizontal_fov: f64_at(bytes, 7),
            mount: CameraMount { height: f64_at(bytes, 15) },
        };
        let mut period = [0u8; 4];
        period.copy_from_slice(&bytes[23..27]);
        let frame_period_ms = u32::from_le_bytes(period);
        if status == WelcomeStatus::Frames {
            let fov = calibration.horizontal_fov;
            let height = calibration.mount.height;
            if !(fov.is_finite() && fov > 0.0 && height.is_finite() && height > 0.0 && frame_period_ms > 0) {
                return Err(HandshakeError::Calibration(format!(
                    "opening angle {fov} rad, camera height {height} m, frame period {frame_period_ms} ms"
                )));
            }
        }
        Ok(Welcome { version: bytes[4], status, calibration, frame_period_ms })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hello_is_byte_exact_and_another_version_is_named() {
        let hello = Hello { team: 12, robot: 3 };
        assert_eq!(hello.encode(), [b'C', b'S', b'B', b'F', 1, 12, 3]);
        assert_eq!(Hello::decode(&hello.encode()), Ok(hello));
        assert_eq!(Hello::decode(b"CSBF\x07\x0c\x03"), Err(HandshakeError::Version(7)));
        assert_eq!(Hello::decode(b"CSBW\x01\x0c\x03"), Err(HandshakeError::Magic));
    }

    #[test]
    fn welcome_round_trips_and_a_bad_calibration_is_refused() {
        let welcome = Welcome {
            version: VERSION,
            status: WelcomeStatus::Frames,
            calibration: CameraCalibration {
                lens: LensKind::Rectilinear,
                horizontal_fov: 1.4,
                mount: CameraMount { height: 0.45 },
            },
            frame_period_ms: 83,
        };
        let bytes = welcome.encode();
        assert_eq!(&bytes[..7], &[b'C', b'S', b'B', b'F', 1, 0, 1]);
        assert_eq!(&bytes[23..], &83u32.to_le_bytes());
        assert_eq!(Welcome::decode(&bytes), Ok(welcome));
        let refusal = Welcome::refusal(WelcomeStatus::NoFrames);
        assert_eq!(Welcome::decode(&refusal.encode()), Ok(refusal));
        let mut zero = welcome;
        zero.calibration.horizontal_fov = 0.0;
        assert!(matches!(Welcome::decode(&zero.encode()), Err(HandshakeError::Calibration(_))));
        let mut lens = bytes;
        lens[6] = 9;
        assert_eq!(Welcome::decode(&lens), Err(HandshakeError::Unknown { field: "lens kind", value: 9 }));
    }
}
