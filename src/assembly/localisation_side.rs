//! The robot's self-localisation put together from its configuration, and run where the
//! percepts enter its world model: a camera frame that carries no pose (a real robot's, or the
//! simulator's with `pose = "filter"`) gets the filter's; one that carries a pose (the
//! simulator's pose model, `pose = "model"`) keeps it, and the filter is switched off.

use crate::clock::Timestamp;
use crate::localisation::game_knowledge::GamePlaces;
use crate::localisation::Localiser;
use crate::vocabulary::body::BodyEvent;
use crate::vocabulary::robot::Generation;
use crate::world::{BodySensors, PerceptionWriter, Percepts};

use super::robot_config::RobotConfig;

/// The localiser of a robot (the 2009 profile; the 2008 profile has none, as the seed says).
/// `seed`: the robot's seed (`wiring::robot_seed`).
pub fn localiser_for(config: &RobotConfig, seed: u64) -> Option<Localiser> {
    let identity = config.identity();
    if identity.generation != Generation::Gen2009 {
        return None;
    }
    let role = &config.planning.role;
    let keeper = identity.goal_keeper.then_some(role.keeper_position);
    let params = &config.localisation;
    let places =
        GamePlaces::for_robot(&params.game, identity.number, keeper, &role.kick_off_ours, &role.kick_off_theirs);
    Some(Localiser::new(params, places, seed ^ params.seed))
}

/// The perception side of a robot with its localiser: what the body and the camera deliver,
/// into the world model.
pub struct LocalisingPerception {
    pub writer: PerceptionWriter,
    pub localiser: Option<Localiser>,
    /// `planning.position_filter_old_weight` (R-BEH-11).
    pub old_weight: f64,
}

impl LocalisingPerception {
    /// A frame the robot's own vision read: as [`Self::frame`], but while the real-time loop
    /// reports the body fallen it brings no detections (a camera on a lying body looks along
    /// the floor or up, and the vision's geometry assumes an upright body). Returns whether
    /// the ball the frame shows (if any) was taken.
    pub fn vision_frame(&mut self, percepts: Percepts) -> bool {
        let fallen = self.writer.read().sensors.fallen;
        let percepts = if fallen { percepts.without_detections() } else { percepts };
        let ball = percepts.ball.is_some();
        self.frame(percepts);
        ball
    }

    pub fn frame(&mut self, mut percepts: Percepts) {
        if percepts.localisation.is_some() {
            // The simulator's pose model: its frames without a pose (a blind camera, a robot
            // off the field) carry none on purpose, and the filter stays off for good.
            self.localiser = None;
        } else {
            if let Some(localiser) = self.localiser.as_mut() {
                let localised = {
                    let world = self.writer.read();
                    localiser.frame(&percepts, &world)
                };
                percepts.localisation = localised.pose();
                self.writer.localised(localised.belief, localised.objects);
            }
        }
        self.writer.frame(percepts, self.old_weight);
    }

    pub fn sensors(&mut self, sensors: BodySensors, now: Timestamp) {
        if let Some(localiser) = self.localiser.as_mut() {
            localiser.body_sensors(&sensors, now);
        }
        self.writer.sensors(sensors);
    }

    pub fn body_event(&mut self, event: BodyEvent) {
        if let Some(localiser) = self.localiser.as_mut() {
            localiser.body_event(event);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vocabulary::robot::RobotIdentity;
    use crate::world::percepts::{ImagePoint, Sighting};
    use crate::world::{BodyPosition, WorldModelHandles};

    #[test]
    fn a_fallen_robot_takes_no_ball_from_its_vision() {
        let me = RobotIdentity { number: 2, team_number: 7, generation: Generation::Gen2008, goal_keeper: false };
        let handles = WorldModelHandles::new(me);
        let mut side = LocalisingPerception { writer: handles.perception, localiser: None, old_weight: 0.5 };
        let seen = || Percepts {
            ball: Some(Sighting { image: ImagePoint { x: 160.0, y: 200.0 }, body: BodyPosition::new(0.8, 0.1) }),
            ..Percepts::default()
        };
        assert!(side.vision_frame(seen()), "upright: the ball is taken");
        side.sensors(BodySensors { fallen: true, ..BodySensors::default() }, Timestamp::from_millis(100));
        assert!(!side.vision_frame(seen()), "fallen: the frame brings no ball");
        side.sensors(BodySensors::default(), Timestamp::from_millis(200));
        assert!(side.vision_frame(seen()), "up again");
    }
}
