//! The shared vocabulary: the types every layer speaks, at the bottom so that nobody has to reach
//! up for them.
//!
//! * [`ids`]: scenario ids and the id message (the identification path's words);
//! * [`status`]: statuses and the status message (the status path's words);
//! * [`body`]: body commands and body events (the words between the Motion level and a body);
//! * [`robot`]: who a robot is (generation, identity, team colour, strategy choice).

pub mod body;
pub mod ids;
pub mod robot;
pub mod status;
