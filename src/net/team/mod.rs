//! Team communication: the [`TeamComm`] actor of a robot and one [`TeammateProxy`] actor per
//! remote teammate, plus the strategy's synchronous [`queries`] on the world model.
//!
//! Wiring (one robot, on its arbiter):
//!
//! ```text
//! let comm = TeamComm::new(TeamCommSetup::from_config(identity, colour, &network_config, clock, world.view.clone(),
//!     world.network, notify, sink, first_sequence)?).start();
//! robot.tap_ids(comm.clone().recipient());           // ids → packets
//! transport delivers IncomingPacket → comm           // packets → proxies → world model
//! ```

pub mod comm;
pub mod messages;
pub mod proxy;
pub mod queries;
pub mod state;

pub use comm::{TeamComm, TeamCommSetup};
pub use messages::{
    AllReports, GetCounters, Heard, LatestReport, SetCaptainData, TeammateReport, WhoHasBehavior, WhoHasRole,
};
pub use proxy::TeammateProxy;
pub use queries::{who_has_behavior, who_has_role};
