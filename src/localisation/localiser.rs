//! The robot's localisation as the perception side runs it: the filter, fed with the body
//! sensors' odometry and the camera's percepts, reset by game knowledge, and what it publishes —
//! the pose (when it is sure enough), the belief, and the frame's objects and the team ball in
//! the field frame.

use serde::Serialize;

use super::config::{GameParams, LocalisationParams};
use super::filter::{MonteCarloFilter, ResetCounts};
use super::game_knowledge::{GamePlaces, GameWatch};
use super::input_check::Rejections;
use super::map::TeamSide;
use super::team_ball::{self, BallEstimate};
use crate::clock::Timestamp;
use crate::vocabulary::body::BodyEvent;
use crate::world::odometry::Odometry;
use crate::world::{BodySensors, FieldObjects, Percepts, PoseBelief, PoseCertainty, WorldModel};

/// What one frame's update publishes.
#[derive(Debug, Clone, PartialEq)]
pub struct Localised {
    /// The belief (None only before the filter's first estimate).
    pub belief: Option<PoseBelief>,
    pub objects: FieldObjects,
}

/// Counters of one robot's localisation.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct LocaliserCounts {
    pub frames: u64,
    pub rejected: Rejections,
    pub resets: ResetCounts,
}

pub struct Localiser {
    filter: MonteCarloFilter,
    watch: GameWatch,
    places: GamePlaces,
    /// The odometry of the last body-sensor reading, and the one the last frame used.
    odometry: Option<Odometry>,
    odometry_at_frame: Option<Odometry>,
    frames: u64,
    /// The filter's game-knowledge parameters, kept beside it (they never change) so that an
    /// update lends them to the watch without copying them.
    game: GameParams,
}

impl Localiser {
    pub fn new(params: &LocalisationParams, places: GamePlaces, seed: u64) -> Localiser {
        Localiser {
            filter: MonteCarloFilter::new(params, seed),
            watch: GameWatch::default(),
            places,
            odometry: None,
            odometry_at_frame: None,
            frames: 0,
            game: params.game.clone(),
        }
    }

    pub fn filter(&self) -> &MonteCarloFilter {
        &self.filter
    }

    pub fn watch(&self) -> &GameWatch {
        &self.watch
    }

    pub fn counts(&self) -> LocaliserCounts {
        LocaliserCounts { frames: self.frames, rejected: self.filter.rejected, resets: self.filter.resets }
    }

    /// The body sensors of one body cycle.
    pub fn body_sensors(&mut self, sensors: &BodySensors, now: Timestamp) {
        self.odometry = Some(sensors.odometry);
        self.watch.sensors(sensors, now, &self.game, &mut self.filter);
    }

    /// A body event (a fall).
    pub fn body_event(&mut self, event: BodyEvent) {
        self.watch.body_event(event, &self.game, &mut self.filter);
    }

    /// One camera frame: game knowledge, odometry since the last frame, the percepts; then what
    /// is published, read against the world model as it is before this frame is stored.
    pub fn frame(&mut self, percepts: &Percepts, world: &WorldModel) -> Localised {
        self.frames += 1;
        self.watch.game(&world.game, &self.places, &self.game, &mut self.filter);
        if let (Some(now), Some(before)) = (self.odometry, self.odometry_at_frame) {
            self.filter.odometry(now.since(before));
        }
        self.odometry_at_frame = self.odometry;
        let estimate = self.filter.frame(percepts);
        let side = TeamSide { opponent_goal: world.game.opponent_goal };
        let belief = estimate.map(|e| PoseBelief {
            pose: side.pose_to_team(e.pose),
            covariance: e.covariance,
            certainty: e.certainty,
            mirror_share: e.mirror_share,
        });
        let pose = belief.filter(|b| matches!(b.certainty, PoseCertainty::Localised | PoseCertainty::Uncertain));
        let pose = pose.map(|b| b.pose);
        let ball = pose.zip(percepts.ball).map(|(p, ball)| p.to_field(ball.body));
        let obstacles = match pose {
            Some(p) => percepts.robots.iter().map(|r| p.to_field(r.sighting.body)).collect(),
            None => Vec::new(),
        };
        let now = percepts.frame_time;
        let own = match ball {
            Some(position) => Some(BallEstimate { position, age_s: 0.0 }),
            None => world
                .own_ball
                .field
                .zip(world.own_ball.seen_at)
                .map(|(position, at)| BallEstimate { position, age_s: now.since(at).as_secs_f64() }),
        };
        let estimates = team_ball::estimates(world, own, now);
        let team_ball = team_ball::fuse(&estimates, &self.filter.params().team_ball);
        Localised { belief, objects: FieldObjects { ball, obstacles, team_ball } }
    }
}

impl Localised {
    /// The pose the levels get (`Percepts::localisation`): only when the filter is sure enough.
    pub fn pose(&self) -> Option<crate::world::Pose> {
        self.belief
            .filter(|b| matches!(b.certainty, PoseCertainty::Localised | PoseCertainty::Uncertain))
            .map(|b| b.pose)
    }
}
