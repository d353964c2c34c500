//! The dynamic walk (R-MOT-3/4/5/7/8): central filter, omnidirectional gait, leg kinematics,
//! head and fall detection. The engine ([`crate::hw::engine`]) puts them together.

pub mod config;
pub mod fall;
pub mod filter;
pub mod gait;
pub mod head;
pub mod kinematics;

pub use config::{GaitParameters, WalkConfig};
pub use fall::{BodyInputs, FallConfig, FallDetector, FeetPressure, FootPressure, Tilt};
pub use filter::{WalkFilter, WalkSpeed};
pub use gait::{Gait, GaitOutput, GaitPhase, Odometry};
pub use head::{center_ball, CameraOpening, HeadConfig, HeadTarget, ImageOffset};
pub use kinematics::{forward, inverse, FootPose, FootTarget, LegAngles, LegGeometry, Unreachable};
