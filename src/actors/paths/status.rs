//! The status path (R-ARCH-6, R-EXT-2): the status of a level goes up one level.
//!
//! The statuses and the [`StatusUpdate`] message are vocabulary ([`crate::vocabulary::status`]):
//! the event log and the network speak them too. Each level actor sends its scenario's status to
//! the level above ([`crate::actors::level`]).

pub use crate::vocabulary::status::{Detail, Report, Status, StatusUpdate, Unplayability};
