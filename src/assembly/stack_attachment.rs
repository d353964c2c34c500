//! How a full planning stack is attached to a simulated body: the simulator delivers what a
//! real robot would receive ([`RobotAttachment`]), and this attachment hands it to the robot's
//! levels, its perception side (with the self-localisation), its team-communication actor and
//! its GameController receiver.

use actix::Recipient;

use super::localisation_side::LocalisingPerception;
use crate::actors::robot::Robot;
use crate::clock::Clock;
use crate::net::transport::IncomingPacket;
use crate::sim::attachment::RobotAttachment;
use crate::vocabulary::body::BodyEvent;
use crate::world::{BodySensors, Percepts, WorldChange};

/// The network side's GameController receiver: parses the packet bytes, writes the game state
/// and tells the robot.
pub type GameControllerParser = Box<dyn FnMut(&[u8])>;

/// The attachment of a full planning stack: the [`Robot`], its perception side, the
/// recipient of its team-communication actor and a GameController receiver (the network
/// side's packet parser that writes the game state and tells the robot).
pub struct StackAttachment {
    pub robot: Robot,
    pub perception: LocalisingPerception,
    pub clock: Clock,
    pub team_inbox: Option<Recipient<IncomingPacket>>,
    pub game_controller: GameControllerParser,
}

impl RobotAttachment for StackAttachment {
    fn body_event(&mut self, event: BodyEvent) {
        self.perception.body_event(event);
        self.robot.body_event(event);
    }

    fn camera_frame(&mut self, percepts: Percepts) {
        self.perception.frame(percepts);
        self.robot.world_changed(WorldChange::Percepts);
    }

    fn body_sensors(&mut self, sensors: BodySensors) {
        self.perception.sensors(sensors, self.clock.now());
    }

    fn game_controller(&mut self, bytes: &[u8]) {
        (self.game_controller)(bytes);
    }

    fn team_packet(&mut self, packet: IncomingPacket) {
        if let Some(inbox) = &self.team_inbox {
            inbox.do_send(packet);
        }
    }
}
