//! The RoboCup GameController: Humanoid League data version 12 ([`hl`], parsed and encoded,
//! so the simulated referee sends the very same packets), the version 2 return message
//! ([`return_message`]), the SPL data version 18 ([`spl`]) and its return version 4
//! ([`spl_return`]), the robot's
//! [`GameControllerReceiver`] (packets → [`crate::world::GameState`], stale and second-controller
//! handling) and the UDP [`link`] actor.

pub mod bytes;
pub mod codes;
pub mod hl;
pub mod link;
pub mod receiver;
pub mod return_message;
pub mod spl;
pub mod spl_return;
pub mod view;

pub use codes::{SecondaryState, State};
pub use hl::{GameControlData, ParseError, RobotInfo, TeamInfo};
pub use link::{bind_configured, bind_socket, GameControllerLink, GetGameControllerCounters, SendReturn};
pub use receiver::{GameControllerCounters, GameControllerReceiver, GcOutcome, ReceiverSettings};
pub use return_message::{ReturnKind, ReturnMessage};
pub use spl::SplGameControlData;
pub use spl_return::SplReturnMessage;
pub use view::{opponent_goal, parse_any, League, RefereeView};
