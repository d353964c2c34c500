//! From the robot's world model to its packet body, and from a teammate's packet to the
//! [`TeammateState`] the world model holds.

use crate::clock::Timestamp;
use crate::net::packet::{BodyCm, CaptainData, FieldCm, PacketBody, PoseCm, TeamPacket};
use crate::vocabulary::ids::{IdSet, RoleId};
use crate::vocabulary::robot::TeamColour;
use crate::world::{TeammateState, WorldModel};

/// What this robot tells its teammates now.
pub fn body_from_world(
    world: &WorldModel,
    ids: &IdSet,
    team_colour: TeamColour,
    captain: Option<CaptainData>,
    now: Timestamp,
) -> PacketBody {
    let ball_seen = world.own_ball.seen_at;
    let age_ms = ball_seen.map_or(0, |t| now.since(t).as_millis().min(u128::from(u16::MAX)) as u16);
    PacketBody {
        ids: *ids,
        ball: ball_seen.and(world.own_ball.field).map(FieldCm::from_field),
        ball_relative: ball_seen.and(world.own_ball.body).map(BodyCm::from_body),
        ball_age_ms: age_ms,
        pose: world.own_pose().map(PoseCm::from_pose),
        opponent_goal: world.game.opponent_goal,
        our_kick_off: world.game.our_kick_off,
        team_colour,
        fallen: world.sensors.fallen,
        sensor_fault: world.sensors.sensor_fault,
        penalised: world.game.penalised,
        benched: ids.role == Some(RoleId::Benched),
        captain,
    }
}

/// A teammate's state from its latest packet.
pub fn teammate_from_packet(packet: &TeamPacket, heard_at: Timestamp, lost: bool) -> TeammateState {
    let body = &packet.body;
    TeammateState {
        robot: packet.header.robot,
        ids: body.ids,
        pose: body.pose.map(PoseCm::to_pose),
        ball: body.ball.map(FieldCm::to_field),
        ball_age_ms: u32::from(body.ball_age_ms),
        fallen: body.fallen,
        sensor_fault: body.sensor_fault,
        penalised: body.penalised,
        benched: body.benched,
        heard_at,
        lost,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::net::packet::PacketHeader;
    use crate::world::percepts::GoalColour;

    #[test]
    fn a_teammate_announcing_a_sensor_fault_is_known_to_have_one() {
        let header = PacketHeader { team: 12, robot: 2, sequence: 7 };
        let healthy = PacketBody::empty(TeamColour::Red, GoalColour::Yellow);
        let faulty = PacketBody { sensor_fault: true, ..healthy };
        // Through the wire format, as a teammate's packet arrives.
        for (body, expected) in [(healthy, false), (faulty, true)] {
            let bytes = crate::net::packet::frame::encode_unsigned(&header, &body).unwrap();
            let decoded = crate::net::packet::frame::decode_body(&bytes[13..]).unwrap();
            let mate = teammate_from_packet(&TeamPacket { header, body: decoded }, Timestamp::ZERO, false);
            assert_eq!(mate.sensor_fault, expected);
        }
    }
}
