//! The camera: what one frame is (exposure time, a YUYV image, the head joint angles read back
//! at exposure), the lens models that map rays to pixels, where the camera sits on the body, and
//! the frame sources (`FrameSource`): the V4L2 device, a recorded frame file, the simulator.
//!
//! The same types serve the real camera, a recorded frame sequence and the simulator's renderer,
//! so the vision cannot tell them apart.

pub mod calibration;
pub mod colour_class;
pub mod config;
pub mod frame;
pub mod frame_file;
pub mod frame_header;
pub mod image;
pub mod lens;
pub mod mount;
pub mod source;
#[cfg(target_os = "linux")]
pub mod v4l2;

pub use calibration::CameraCalibration;
pub use colour_class::ColourClass;
pub use config::CameraConfig;
pub use frame::{CameraFrame, HeadJoints};
pub use frame_file::{FrameFileReader, FrameFileWriter};
pub use frame_header::FrameHeader;
pub use image::{FrameError, Yuv, YuyvImage};
pub use lens::{Lens, LensError, LensKind, PixelPoint};
pub use mount::{BodyVector, CameraMount, CameraRay};
pub use source::{CameraError, FrameProblem, FrameSource, HeadReadback};
