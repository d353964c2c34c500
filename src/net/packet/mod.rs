//! Team packets (R-ARCH-8): the virtual identification path between teammates.
//!
//! [`body`] is what a packet says, [`quantise`] how positions shrink to fit, [`captain`] the
//! captain's room, [`frame`] the byte layout. Sealing (tagging) and opening (verifying) are in
//! [`crate::net::auth`].

pub mod body;
pub mod captain;
pub mod frame;
pub mod quantise;

pub use body::{PacketBody, PacketHeader, TeamPacket};
pub use captain::{CaptainData, MAX_ROBOTS};
pub use frame::{FrameError, MAX_PACKET_LEN};
pub use quantise::{BodyCm, FieldCm, PoseCm};
