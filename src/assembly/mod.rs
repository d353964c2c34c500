//! Where a robot is assembled: its whole configuration and the wiring of its planning stack to
//! a body, a world model, the team network and the GameController — the same steps for a robot
//! process on a real bus and for a robot in a simulated match.
//!
//! * [`robot_config`]: `RobotConfig` (every subsystem's section) and the team loader;
//! * [`robot_offsets`]: the robot's servo offset file (R-MOT-2);
//! * [`wiring`]: the parts both kinds of robot wire alike (team communication, GameController,
//!   captain);
//! * [`localisation_side`]: the perception side with the self-localisation;
//! * [`stack_attachment`]: a planning stack attached to a simulated body;
//! * [`robot_vision`]: a simulated robot's own vision when it perceives from rendered pixels;
//! * [`sight`]: the frame a robot's vision last read and what it found there (for the viewer).

pub mod localisation_side;
pub mod robot_config;
pub mod robot_offsets;
pub mod robot_vision;
pub mod sight;
pub mod stack_attachment;
pub mod wiring;
