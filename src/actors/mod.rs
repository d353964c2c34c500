//! The planning stack as actors: four levels, their scenarios, the three paths between them.
//!
//! * [`levels`]: Motion, Behavior, Role, Strategy (R-ARCH-3);
//! * [`paths`]: control (switch, down), status (up one level), identification (ids, up to all
//!   higher levels and out to the teammates);
//! * [`level`]: the level actor, one active scenario at a time;
//! * [`scenario`]: the scenario trait and the actor that runs one;
//! * [`robot`]: one robot's four levels wired together.

pub mod behavior;
pub mod captain;
pub mod level;
pub mod levels;
pub mod motion;
pub mod params;
pub mod paths;
pub mod playability;
pub mod robot;
pub mod role;
pub mod scenario;
pub mod strategy;
