//! The camera: what one frame is (exposure time, a YUYV image, the head joint angles read back
//! at exposure), the lens models that map rays to pixels, and where the camera sits on the body.
//!
//! The same types serve the real camera, a recorded frame sequence and the simulator's renderer,
//! so the vision cannot tell them apart.

pub mod colour_class;
pub mod frame;
pub mod image;
pub mod lens;
pub mod mount;

pub use colour_class::ColourClass;
pub use frame::{CameraFrame, HeadJoints};
pub use image::{FrameError, Yuv, YuyvImage};
pub use lens::{Lens, LensError, LensKind, PixelPoint};
pub use mount::{BodyVector, CameraMount, CameraRay};
