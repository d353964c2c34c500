//! How a full planning stack is attached to a simulated body: the simulator delivers what a
//! real robot would receive ([`RobotAttachment`]), and this attachment hands it to the robot's
//! levels, its perception writer, its team-communication actor and its GameController receiver.

use actix::Recipient;

use crate::actors::robot::Robot;
use crate::net::transport::IncomingPacket;
use crate::sim::attachment::RobotAttachment;
use crate::vocabulary::body::BodyEvent;
use crate::world::{BodySensors, PerceptionWriter, Percepts, WorldChange};

/// The network side's GameController receiver: parses the packet bytes, writes the game state
/// and tells the robot.
pub type GameControllerParser = Box<dyn FnMut(&[u8])>;

/// The attachment of a full planning stack: the [`Robot`], its perception writer, the
/// recipient of its team-communication actor and a GameController receiver (the network
/// side's packet parser that writes the game state and tells the robot).
pub struct StackAttachment {
    pub robot: Robot,
    pub perception: PerceptionWriter,
    /// `planning.position_filter_old_weight` (R-BEH-11).
    pub old_weight: f64,
    pub team_inbox: Option<Recipient<IncomingPacket>>,
    pub game_controller: GameControllerParser,
}

impl RobotAttachment for StackAttachment {
    fn body_event(&mut self, event: BodyEvent) {
        self.robot.body_event(event);
    }

    fn camera_frame(&mut self, percepts: Percepts) {
        self.perception.frame(percepts, self.old_weight);
        self.robot.world_changed(WorldChange::Percepts);
    }

    fn body_sensors(&mut self, sensors: BodySensors) {
        self.perception.sensors(sensors);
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
