//! The messages of the team-communication side.

use crate::clock::Timestamp;
use crate::net::auth::PacketCounters;
use crate::net::packet::{CaptainData, TeamPacket};
use crate::vocabulary::ids::{BehaviorId, RoleId};

/// Which robot runs this behavior (→ robot number; ties to the higher number). A proxy answers
/// for its teammate (None when lost or penalised); `TeamComm` for the whole team, itself included.
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "Option<u8>")]
pub struct WhoHasBehavior(pub BehaviorId);

/// Which robot plays this role (→ robot number; ties to the higher number).
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "Option<u8>")]
pub struct WhoHasRole(pub RoleId);

/// A teammate's latest packet and what the proxy makes of it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TeammateReport {
    pub packet: TeamPacket,
    pub heard_at: Timestamp,
    pub lost: bool,
}

/// The proxy's latest report (None before the first packet).
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "Option<TeammateReport>")]
pub struct LatestReport;

/// Every teammate's latest report, by robot number (for the captain).
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "Vec<TeammateReport>")]
pub struct AllReports;

/// The captain data this robot sends from now on (None: none).
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "()")]
pub struct SetCaptainData(pub Option<CaptainData>);

/// The packet counters so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "PacketCounters")]
pub struct GetCounters;

/// A verified packet of the proxy's teammate (sent by `TeamComm`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, actix::Message)]
#[rtype(result = "()")]
pub struct Heard(pub TeamPacket);
