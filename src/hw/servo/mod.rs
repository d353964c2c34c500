//! The servos: models and their data, the control table, and the body profiles that say which
//! servo (name, id, model) sits where.

pub mod control_table;
pub mod model;
pub mod profile;

pub use model::ServoModel;
pub use profile::{BodyProfile, ServoSpec};
