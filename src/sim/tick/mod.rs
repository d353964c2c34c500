//! One world tick (one body cycle): faults, bodies, kicks, collisions, ball, referee,
//! GameController packets, camera frames, sensors, invariants. Plus the delivery of team
//! packets at their arrival times.
//!
//! This file holds the order of a tick; each system is in its own part: `fault_injection`,
//! `bodies`, `contacts` (kicks, collisions, ball), `obstacles` (robots against posts, poles and
//! goal nets), `referee_bridge` (referee and GameController), `camera`, `checks` (ground-truth
//! samples, invariants).

mod bodies;
mod camera;
mod checks;
mod contacts;
mod fault_injection;
mod obstacles;
mod referee_bridge;

use rand::Rng;
use rand_distr::StandardNormal;

use super::body::{FallCause, Physical};
use super::field::{AbsolutePose, AbsolutePosition};
use super::invariants::{BALL_OUTSIDE_FIELD, PACKET_TOO_LONG, WRONG_STAND_UP};
use super::network::Partition;
use super::perception::{HeadAngles, Scene, Viewer};
use super::referee::{Observation, RefereeAction};
use super::world::World;
use crate::clock::Timestamp;
use crate::log::MatchEvent;
use crate::net::transport::IncomingPacket;
use crate::sim::ball::MovingCircle;
use crate::sim::faults::FaultKind;
use crate::vocabulary::body::{Side, StaticMotion};
use crate::world::{BodyPosition, BodySensors, Percepts};

/// Robots this close (m) beyond touching still count as one continuing contact.
const CONTACT_MARGIN: f64 = 0.03;
/// Extra passes that push overlapping robots apart after the contact pass: in a cluster of three
/// or more, separating one pair can push a robot into a third one.
const SEPARATION_PASSES: usize = 4;

impl World {
    /// Match time of the next tick.
    pub fn now_ms(&self) -> u64 {
        self.ticks * self.dt_ms
    }

    /// Runs one body cycle of the whole world.
    pub fn tick(&mut self) {
        let now_ms = self.now_ms();
        let at = Timestamp::from_millis(now_ms);
        let dt = self.dt_ms as f64 / 1000.0;
        self.apply_faults(now_ms);
        self.cycle_bodies(now_ms, dt);
        self.kicks();
        self.collisions(at);
        self.keep_off_obstacles();
        self.step_ball(dt);
        self.run_referee(now_ms);
        self.send_game_controller(now_ms);
        self.camera_frames(now_ms);
        self.check_invariants(at);
        self.log_truth(now_ms);
        self.ticks += 1;
    }

    /// Delivers every team packet due by now to its robot.
    pub fn deliver_packets(&mut self, now: Timestamp) {
        let due = self.network.borrow_mut().due(now);
        for delivery in due {
            let (team, from) = match self.robots.get(delivery.from.0) {
                Some(r) => (r.identity.team_number, r.identity.number),
                None => continue,
            };
            let port = 10_038;
            if let Some(robot) = self.robots.iter_mut().find(|r| r.endpoint == delivery.to) {
                if let (true, Some(attachment)) = (robot.powered, robot.attachment.as_mut()) {
                    attachment.team_packet(IncomingPacket {
                        bytes: delivery.bytes.to_vec(),
                        from: super::transport::robot_address(team, from, port),
                    });
                }
            }
        }
    }

    fn log_robot(&self, index: usize, event: MatchEvent) {
        let r = &self.robots[index];
        self.log.record_match(Timestamp::from_millis(self.now_ms()), r.identity.team_number, r.identity.number, event);
    }
}
