//! How a full planning stack is attached to a simulated body: the simulator delivers what a
//! real robot would receive ([`RobotAttachment`]), and this attachment hands it to the robot's
//! levels, its perception side (with the self-localisation), its team-communication actor and
//! its GameController receiver. A robot that perceives from pixels runs its own [`Vision`] here
//! on each camera frame and writes the percepts where the model's percepts go.

use actix::Recipient;

use super::localisation_side::LocalisingPerception;
use super::sight::{SeenFrame, SightSlot};
use crate::actors::robot::Robot;
use crate::clock::Clock;
use crate::net::transport::IncomingPacket;
use crate::sim::attachment::{CameraImage, RobotAttachment};
use crate::vision::Vision;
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
    /// The robot's vision (perception mode `rendered`; None: it receives model percepts).
    pub vision: Option<Vision>,
    /// Where the frame the vision read goes with its detections, for whoever watches (None:
    /// nobody does).
    pub sight: Option<SightSlot>,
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

    fn camera_image(&mut self, image: CameraImage) {
        let Some(vision) = &self.vision else {
            tracing::warn!(robot = self.robot.identity().number, "a camera frame but no vision: frame dropped");
            return;
        };
        match vision.see(&image.frame) {
            Ok((mut percepts, detections)) => {
                percepts.localisation = image.pose_oracle;
                self.perception.vision_frame(percepts);
                self.robot.world_changed(WorldChange::Percepts);
                if let Some(sight) = &self.sight {
                    sight.put(SeenFrame { frame: image.frame, detections });
                }
            }
            // A frame the vision cannot read: the robot keeps what it saw last and plays on.
            Err(error) => tracing::warn!(%error, robot = self.robot.identity().number, "camera frame not read"),
        }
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
