//! The per-robot world model: what one robot believes about the game.
//!
//! Every level reads it through a [`WorldView`]. Only three sides write it, each through its
//! own writer type and only its own part:
//!
//! | writer | part it writes |
//! |---|---|
//! | [`PerceptionWriter`] | [`WorldModel::percepts`], [`WorldModel::sensors`], [`WorldModel::own_ball`] |
//! | [`NetworkWriter`] | [`WorldModel::teammates`] |
//! | [`GameStateWriter`] | [`WorldModel::game`] |
//!
//! The world model lives on the robot's arbiter (one thread) and is shared by `Rc<RefCell<_>>`:
//! reads are free, and there is no lock.

pub mod belief;
pub mod change;
pub mod game_state;
pub mod geometry;
pub mod hypot;
pub mod line_crossing;
pub mod odometry;
pub mod percepts;
pub mod teammates;

use std::cell::{Ref, RefCell};
use std::collections::BTreeMap;
use std::rc::Rc;

pub use belief::{FieldObjects, PoseBelief, PoseCertainty};
pub use change::{WorldChange, WorldChanged};
pub use game_state::{GamePhase, GameState};
pub use geometry::{BodyPosition, FieldPosition, Pose};
pub use percepts::{BodySensors, Percepts, Sighting};
pub use teammates::TeammateState;

use crate::clock::Timestamp;
use crate::vocabulary::robot::RobotIdentity;

/// The ball as this robot itself last saw it, filtered (R-BEH-11).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct OwnBall {
    /// Last seen position in the body frame (at `seen_at`).
    pub body: Option<BodyPosition>,
    /// Last seen position in the field frame, when the robot was localised.
    pub field: Option<FieldPosition>,
    pub seen_at: Option<Timestamp>,
}

/// One robot's view of the game.
#[derive(Debug, Clone)]
pub struct WorldModel {
    pub me: RobotIdentity,
    pub percepts: Percepts,
    pub sensors: BodySensors,
    pub own_ball: OwnBall,
    /// The self-localisation's belief (None: no filter runs, as in the 2008 profile, or the
    /// pose came from the simulator's pose model).
    pub belief: Option<PoseBelief>,
    /// The objects of the last frame and the team ball in the field frame.
    pub field_objects: FieldObjects,
    /// Teammates by robot number (a `BTreeMap`, so iteration order is deterministic).
    pub teammates: BTreeMap<u8, TeammateState>,
    pub game: GameState,
}

impl WorldModel {
    pub fn new(me: RobotIdentity) -> Self {
        WorldModel {
            me,
            percepts: Percepts::default(),
            sensors: BodySensors::default(),
            own_ball: OwnBall::default(),
            belief: None,
            field_objects: FieldObjects::default(),
            teammates: BTreeMap::new(),
            game: GameState::default(),
        }
    }

    /// The robot's own pose, when the profile localises (2009).
    pub fn own_pose(&self) -> Option<Pose> {
        self.percepts.localisation
    }

    /// Teammates heard recently enough to take part in decisions.
    pub fn alive_teammates(&self) -> impl Iterator<Item = &TeammateState> {
        self.teammates.values().filter(|t| !t.lost)
    }
}

/// The shared cell behind the views and writers.
type Shared = Rc<RefCell<WorldModel>>;

/// Read access for the levels and their scenarios.
#[derive(Clone)]
pub struct WorldView(Shared);

impl WorldView {
    pub fn read(&self) -> Ref<'_, WorldModel> {
        self.0.borrow()
    }
}

/// Write access of the perception side: camera percepts and body sensors.
#[derive(Clone)]
pub struct PerceptionWriter(Shared);

impl PerceptionWriter {
    /// Stores a new camera frame and updates the filtered own-ball belief
    /// (new = (1 − old_weight) · measured + old_weight · old, first sample taken as is, R-BEH-11).
    pub fn frame(&self, percepts: Percepts, old_weight: f64) {
        let mut world = self.0.borrow_mut();
        if let Some(ball) = percepts.ball {
            let body = match world.own_ball.body {
                Some(old)
                    if world.own_ball.seen_at.is_some_and(|t| percepts.frame_time.since(t).as_secs_f64() < 0.5) =>
                {
                    BodyPosition::new(
                        (1.0 - old_weight) * ball.body.x + old_weight * old.x,
                        (1.0 - old_weight) * ball.body.y + old_weight * old.y,
                    )
                }
                _ => ball.body,
            };
            world.own_ball.body = Some(body);
            world.own_ball.field = percepts.localisation.map(|pose| pose.to_field(body));
            world.own_ball.seen_at = Some(percepts.frame_time);
        }
        world.percepts = percepts;
    }

    pub fn sensors(&self, sensors: BodySensors) {
        self.0.borrow_mut().sensors = sensors;
    }

    /// Stores the self-localisation's belief and the frame's objects placed by it (written
    /// before [`PerceptionWriter::frame`] of the same frame).
    pub fn localised(&self, belief: Option<PoseBelief>, objects: FieldObjects) {
        let mut world = self.0.borrow_mut();
        world.belief = belief;
        world.field_objects = objects;
    }

    /// The world model as it is (the perception side computes the team ball from the
    /// teammates the network side wrote).
    pub fn read(&self) -> Ref<'_, WorldModel> {
        self.0.borrow()
    }
}

/// Write access of the network side: teammates' states from their packets.
pub struct NetworkWriter(Shared);

impl NetworkWriter {
    pub fn teammate(&self, state: TeammateState) {
        self.0.borrow_mut().teammates.insert(state.robot, state);
    }
}

/// Write access of the game-state side (GameController packets).
pub struct GameStateWriter(Shared);

impl GameStateWriter {
    pub fn set(&self, game: GameState) {
        self.0.borrow_mut().game = game;
    }
}

/// A robot's new world model and the handles to it: the view every level reads and the three
/// writers.
pub struct WorldModelHandles {
    pub view: WorldView,
    pub perception: PerceptionWriter,
    pub network: NetworkWriter,
    pub game_state: GameStateWriter,
}

impl WorldModelHandles {
    pub fn new(me: RobotIdentity) -> Self {
        let shared: Shared = Rc::new(RefCell::new(WorldModel::new(me)));
        WorldModelHandles {
            view: WorldView(shared.clone()),
            perception: PerceptionWriter(shared.clone()),
            network: NetworkWriter(shared.clone()),
            game_state: GameStateWriter(shared),
        }
    }
}
