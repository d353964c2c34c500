pub mod bus;
pub mod config;
pub mod dynamixel;
pub mod engine;
pub mod motion;
pub mod realtime;
pub mod servo;
pub mod walk;
