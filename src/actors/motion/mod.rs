//! The Motion-level scenarios (R-MOT-*): thin scenario actors over the body port. Only this
//! level drives actuators (R-ARCH-4).
//!
//! * [`Walk`] (start: speed changes, never a restart), [`Stand`] (stop the walk);
//! * [`PlayStatic`] (a static motion, not interruptible), [`StaticKick`], [`DynamicKick`];
//! * [`Head`] (head alone), [`OrthoDribble`], [`ControlledFall`];
//! * [`OneShot`]: the shape of the one-command scenarios above;
//! * [`ArmTest`] and [`GetUp`]: the motion parts of the StandUp behavior (R-BEH-3).

pub mod arm_test;
pub mod controlled_fall;
pub mod get_up;
pub mod head;
pub mod kick;
pub mod one_shot;
pub mod ortho_dribble;
pub mod params;
pub mod play_static;
pub mod stand;
pub mod timeout;
pub mod walk;

pub use arm_test::ArmTest;
pub use controlled_fall::ControlledFall;
pub use get_up::GetUp;
pub use head::Head;
pub use kick::{DynamicKick, StaticKick};
pub use one_shot::{OneShot, OneShotMotion};
pub use ortho_dribble::OrthoDribble;
pub use params::MotionParams;
pub use play_static::PlayStatic;
pub use stand::Stand;
pub use walk::Walk;
