//! `RoboCupGameControlReturnData`, SPL return version 4 (32 bytes): robot → an SPL
//! GameController (data version 18) on port 3939. Unlike the Humanoid League's version 2 it
//! has no message kind: a robot that sends it is alive, and it carries what the controller
//! shows — fallen, the robot's pose and the ball it saw.
//!
//! | offset | type | field |
//! |---|---|---|
//! | 0 | char[4] | "RGrt" |
//! | 4 | u8 | version = 4 |
//! | 5 | u8 | playerNum (from 1) |
//! | 6 | u8 | teamNum |
//! | 7 | u8 | fallen (1 fallen, 0 can play) |
//! | 8 | f32[3] | pose: x, y (mm, field centre, +x towards the goal attacked), θ (rad) |
//! | 20 | f32 | ballAge (s since the ball was seen, −1 never) |
//! | 24 | f32[2] | ball relative to the robot (mm, +x forwards, +y left) |

use super::bytes::{Reader, Writer};
use crate::clock::Timestamp;
use crate::world::WorldModel;

pub const HEADER: [u8; 4] = *b"RGrt";
pub const VERSION: u8 = 4;
pub const RETURN_LEN: usize = 32;

/// One SPL return message, in the protocol's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplReturnMessage {
    /// Player number, from 1.
    pub player: u8,
    pub team: u8,
    pub fallen: bool,
    /// x mm, y mm, heading rad in the team's field frame (zeros when not localised).
    pub pose: [f32; 3],
    /// Seconds since the robot saw the ball; −1 if it never did.
    pub ball_age_s: f32,
    /// The ball in the body frame, mm (zeros when never seen).
    pub ball: [f32; 2],
}

impl SplReturnMessage {
    /// What robot `player` of `team` reports from its world model at `now`. The field frame
    /// of csbp is the SPL's (+x towards the opponent goal): metres become millimetres.
    pub fn from_world(team: u8, player: u8, world: &WorldModel, now: Timestamp) -> Self {
        let millimetres = |metres: f64| (metres * 1000.0) as f32;
        let pose = world
            .own_pose()
            .map_or([0.0; 3], |pose| [millimetres(pose.position.x), millimetres(pose.position.y), pose.heading as f32]);
        let (ball_age_s, ball) = match (world.own_ball.seen_at, world.own_ball.body) {
            (Some(seen), Some(body)) => (now.since(seen).as_secs_f32(), [millimetres(body.x), millimetres(body.y)]),
            _ => (-1.0, [0.0; 2]),
        };
        SplReturnMessage { player, team, fallen: world.sensors.fallen, pose, ball_age_s, ball }
    }

    pub fn encode(&self) -> [u8; RETURN_LEN] {
        let mut w = Writer::default();
        w.raw(&HEADER);
        w.u8(VERSION);
        w.u8(self.player);
        w.u8(self.team);
        w.u8(u8::from(self.fallen));
        for v in self.pose.iter().chain([self.ball_age_s].iter()).chain(self.ball.iter()) {
            w.f32(*v);
        }
        let mut out = [0u8; RETURN_LEN];
        // The writer wrote exactly RETURN_LEN bytes: 8 + 6 × 4.
        for (slot, byte) in out.iter_mut().zip(w.bytes) {
            *slot = byte;
        }
        out
    }

    /// Parses a version 4 return message; None if it is not one (any `fallen` other than 0 is
    /// taken as fallen).
    pub fn parse(bytes: &[u8]) -> Option<Self> {
        if bytes.len() != RETURN_LEN {
            return None;
        }
        let mut r = Reader::new(bytes);
        if r.array::<4>().ok()? != HEADER || r.u8().ok()? != VERSION {
            return None;
        }
        let player = r.u8().ok()?;
        let team = r.u8().ok()?;
        let fallen = r.u8().ok()? != 0;
        let pose = [r.f32().ok()?, r.f32().ok()?, r.f32().ok()?];
        let ball_age_s = r.f32().ok()?;
        let ball = [r.f32().ok()?, r.f32().ok()?];
        Some(SplReturnMessage { player, team, fallen, pose, ball_age_s, ball })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vocabulary::robot::{Generation, RobotIdentity};
    use crate::world::{BodyPosition, FieldPosition, Pose};

    #[test]
    fn a_robot_that_never_saw_the_ball_reports_age_minus_one() {
        let me = RobotIdentity { number: 3, team_number: 5, generation: Generation::Gen2009, goal_keeper: false };
        let mut world = WorldModel::new(me);
        let message = SplReturnMessage::from_world(5, 3, &world, Timestamp::from_millis(1000));
        assert_eq!(message.ball_age_s, -1.0);
        assert_eq!((message.pose, message.ball, message.fallen), ([0.0; 3], [0.0; 2], false));
        world.percepts.localisation = Some(Pose { position: FieldPosition::new(1.0, -0.5), heading: 0.5 });
        world.own_ball.seen_at = Some(Timestamp::from_millis(500));
        world.own_ball.body = Some(BodyPosition::new(0.25, 0.0));
        world.sensors.fallen = true;
        let message = SplReturnMessage::from_world(5, 3, &world, Timestamp::from_millis(2000));
        assert_eq!(message.pose, [1000.0, -500.0, 0.5]);
        assert_eq!((message.ball_age_s, message.ball, message.fallen), (1.5, [250.0, 0.0], true));
        assert_eq!(SplReturnMessage::parse(&message.encode()), Some(message));
    }
}
