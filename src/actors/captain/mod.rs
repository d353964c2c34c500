//! Captain mode (R-EXT-1, seed §5): the alive, unpenalised robot with the lowest number
//! computes the role distribution for the whole team and sends it in its team packets; the
//! players follow it while it is fresh, else they decide for themselves as in §4.4.
//!
//! * [`election`]: the election as a pure state machine (terms, epochs, votes, leases);
//! * [`assignment`]: the captain's role assignment, a pure function keeping R-STR-*;
//! * [`memory`]: what the team's plans said so far (the assignment's hysteresis);
//! * [`plan`]: the follower's side — the captain's plan while fresh, else the distributed tree;
//! * [`actor`]: the [`Captain`] actor of a robot that ties these to the world model and the
//!   team communication;
//! * [`params`]: `[captain]` (`configs/defaults/captain.toml`).

pub mod actor;
pub mod assignment;
pub mod election;
pub mod memory;
pub mod params;
pub mod plan;

pub use actor::{to_team_comm, Captain, CaptainSetup, GetCaptainStatus, Observe, Outgoing};
pub use assignment::{assign, time_to_ball, Formation, Member, Snapshot};
pub use election::{Election, ElectionStatus, ElectionTiming, Mode, NOBODY};
pub use memory::PlanMemory;
pub use params::{AssignmentParams, CaptainParams};
pub use plan::{CaptainPlan, Decision, PlanHandle};
