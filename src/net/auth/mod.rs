//! Security of the team packets on an open field network: a truncated HMAC-SHA256 tag with
//! the team key, a per-sender replay window, and counters of everything dropped.

pub mod counters;
pub mod open;
pub mod replay;
pub mod seal;
pub mod tag;
pub mod warning;

pub use counters::PacketCounters;
pub use open::{Opener, Rejection};
pub use replay::{Freshness, ReplayWindow};
pub use seal::{production_first_sequence, Sealer};
pub use tag::Authenticator;
pub use warning::RateLimitedWarning;
