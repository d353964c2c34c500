//! The live viewer: a web page (served by the binary, no build step, no CDN) that draws the
//! match from compact binary frames over a WebSocket and sends operator commands back.
//!
//! * [`frame`]: what the simulation hands the viewer ([`Frame`]);
//! * [`encoding`]: the binary wire format of frames (its byte primitives in `wire_bytes`);
//! * [`command`]: what the page sends back ([`ViewerCommand`], [`SimSpeed`]);
//! * [`server`]: [`serve`] → [`ViewerHandle`] (actix-web on its own thread, real time);
//! * [`pace`]: virtual time to run per real time under the speed control;
//! * [`demo`]: a small kinematic match that feeds the viewer without the simulator;
//! * [`world_frame`]: frames from the simulator's ground truth (sim and world server);
//! * [`world_source`]: the viewer of `csbp world --viewer`;
//! * [`robot_source`]: the viewer of `csbp robot --viewer` (one robot's own view);
//! * [`belief`]: a robot's localisation belief as the page draws it;
//! * [`cameras`], [`picture`]: a robot's camera image with its detections;
//! * [`calibration`], [`calibration_page`]: the colour calibration page of a real robot.
pub mod belief;
pub mod calibration;
pub mod calibration_page;
pub mod cameras;
pub mod command;
pub mod demo;
pub mod encoding;
pub mod frame;
pub mod hello;
pub mod labels;
pub mod pace;
pub mod picture;
pub mod robot_source;
pub mod server;
pub mod tracker;
mod wire_bytes;
pub mod world_frame;
pub mod world_source;

pub use command::{SimSpeed, ViewerCommand};
pub use frame::Frame;
pub use hello::Hello;
pub use pace::Pacer;
pub use server::{serve, ViewerHandle};
