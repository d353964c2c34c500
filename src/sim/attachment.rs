//! How a robot's planning stack is attached to its simulated body: the world calls one
//! [`RobotAttachment`] per robot with everything a real robot would receive — body events,
//! camera frames, body sensors, GameController packets, team packets. Robots see nothing else
//! of the world (ground truth stays in the simulator).

use crate::hw::camera::CameraFrame;
use crate::net::transport::IncomingPacket;
use crate::vocabulary::body::BodyEvent;
use crate::world::{BodySensors, Percepts, Pose};

/// A rendered camera frame as a robot's camera delivers it (perception mode `rendered`).
#[derive(Debug, Clone)]
pub struct CameraImage {
    pub frame: CameraFrame,
    /// The self-localisation's pose, still the simulator's localisation model (the vision does
    /// not localise): a stand-in until a localisation filter runs on the robot.
    pub pose_oracle: Option<Pose>,
}

/// What the world delivers to one robot.
pub trait RobotAttachment {
    /// An event of the robot's body (hardware layer → Motion level).
    fn body_event(&mut self, event: BodyEvent);
    /// A new camera frame as percepts (perception mode `model`).
    fn camera_frame(&mut self, percepts: Percepts);
    /// A new camera frame as pixels (perception mode `rendered`): the robot's vision reads it.
    fn camera_image(&mut self, image: CameraImage);
    /// The body sensors, every body cycle.
    fn body_sensors(&mut self, sensors: BodySensors);
    /// A GameController data packet (the bytes a real field would broadcast on port 3838).
    fn game_controller(&mut self, bytes: &[u8]);
    /// A team packet from a teammate, through the simulated network.
    fn team_packet(&mut self, packet: IncomingPacket);
}

/// Records what a robot received (tests and the headless benchmark: bodies without planning).
#[derive(Debug, Default, Clone)]
pub struct Recorder {
    pub body_events: Vec<BodyEvent>,
    pub frames: Vec<Percepts>,
    pub images: Vec<CameraImage>,
    pub last_sensors: Option<BodySensors>,
    pub game_controller_packets: Vec<Vec<u8>>,
    pub team_packets: Vec<IncomingPacket>,
    /// Keep only counts for frames and packets (long runs).
    pub counts_only: bool,
    pub frame_count: u64,
    pub image_count: u64,
    pub team_packet_count: u64,
}

/// A [`Recorder`] shared with the test that reads it.
#[derive(Clone, Default)]
pub struct SharedRecorder(pub std::rc::Rc<std::cell::RefCell<Recorder>>);

impl RobotAttachment for SharedRecorder {
    fn body_event(&mut self, event: BodyEvent) {
        self.0.borrow_mut().body_events.push(event);
    }
    fn camera_frame(&mut self, percepts: Percepts) {
        let mut r = self.0.borrow_mut();
        r.frame_count += 1;
        if !r.counts_only {
            r.frames.push(percepts);
        }
    }
    fn camera_image(&mut self, image: CameraImage) {
        let mut r = self.0.borrow_mut();
        r.image_count += 1;
        if !r.counts_only {
            r.images.push(image);
        }
    }
    fn body_sensors(&mut self, sensors: BodySensors) {
        self.0.borrow_mut().last_sensors = Some(sensors);
    }
    fn game_controller(&mut self, bytes: &[u8]) {
        let mut r = self.0.borrow_mut();
        if !r.counts_only {
            r.game_controller_packets.push(bytes.to_vec());
        }
    }
    fn team_packet(&mut self, packet: IncomingPacket) {
        let mut r = self.0.borrow_mut();
        r.team_packet_count += 1;
        if !r.counts_only {
            r.team_packets.push(packet);
        }
    }
}
