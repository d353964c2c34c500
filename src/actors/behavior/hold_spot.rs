//! HoldSpot (baseline `static`): hold a defensive spot facing the opponent goal; when the ball
//! (own camera only, no team data) comes within `engage_distance`, go for it and kick it like
//! ChaseBall; when it is farther than `release_distance` from the spot, return. Runs until
//! switched; ends only with Fallen.
//!
//! | mode | situation (in this order) | reaction |
//! |---|---|---|
//! | any | Fallen from the motion level | Done(Fallen) |
//! | holding | own ball within `engage_distance` of the robot | engage |
//! | holding | otherwise | walk to the spot / stand there (hysteresis) |
//! | engaging | kick under way | let it finish |
//! | engaging | no own ball, or ball farther than `release_distance` from the spot | hold |
//! | engaging | otherwise | chase and kick |

use super::chase_ball::ChaseBall;
use super::go_to_position::steer;
use super::helpers::ball::own_ball;
use super::helpers::drive::{fallen, Hold, Legs};
use super::helpers::field::{obstacles, OPPONENT_GOAL};
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::status::{Report, Status};
use crate::world::FieldPosition;
use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

pub struct HoldSpot {
    spot: FieldPosition,
    engaged: bool,
    chase: ChaseBall,
    hold: Hold,
    legs: Legs,
}

impl HoldSpot {
    /// `spot` in the team's field frame.
    pub fn new(spot: FieldPosition) -> Self {
        HoldSpot { spot, engaged: false, chase: ChaseBall::new(), hold: Hold::default(), legs: Legs::Unknown }
    }

    fn frame(&mut self, ctx: &Ctx<Behavior>) -> Progress {
        let params = &ctx.params().behavior;
        let h = &params.hold_spot;
        let now = ctx.now();
        let (belief, pose, may_walk, obstacles) = {
            let world = ctx.world();
            (own_ball(&world, now, &params.ball), world.own_pose(), world.game.may_walk(), obstacles(&world))
        };
        // Where the ball is relative to the spot (field frame when localised).
        let ball_from_spot = match (belief, pose) {
            (Some(b), Some(_)) => b.field.map(|f| f.distance(self.spot)),
            (Some(b), None) => Some(b.body.distance()),
            (None, _) => None,
        };
        self.engaged = match (self.engaged, belief, ball_from_spot) {
            (true, _, _) if self.chase.kicking() => true,
            (true, Some(_), Some(d)) => d <= h.release_distance,
            (true, _, _) => false,
            (false, Some(b), _) => b.body.distance() < h.engage_distance,
            (false, None, _) => false,
        };
        if self.engaged {
            if self.legs != Legs::Unknown {
                self.legs = Legs::Unknown;
                self.chase.start();
            }
            return self.chase.chase(ctx);
        }
        let Some(pose) = pose else {
            self.legs.stand(ctx);
            return Progress::Running;
        };
        if !may_walk {
            self.legs.stand(ctx);
            return Progress::Running;
        }
        let heading = (OPPONENT_GOAL.y - self.spot.y).atan2(OPPONENT_GOAL.x - self.spot.x);
        let gp = &params.go_to_position;
        let s = steer(pose, self.spot, Some(heading), gp.face_travel_distance, &gp.walk, &obstacles, params);
        self.hold.stand_or_walk(ctx, &mut self.legs, (s.distance, s.heading_error), s.request, gp.hold_tolerances());
        Progress::Running
    }
}

impl Scenario<Behavior> for HoldSpot {
    fn id(&self) -> BehaviorId {
        BehaviorId::HoldSpot
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started | Trigger::Percepts => self.frame(ctx),
            Trigger::Below(_) => {
                if self.engaged {
                    self.chase.motion(&trigger, ctx);
                }
                Progress::Running
            }
            _ => Progress::Running,
        }
    }
}

/// `[planning.behavior.hold_spot]`, documented in `configs/defaults/planning.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HoldSpotParams {
    pub engage_distance: f64,
    pub release_distance: f64,
}

impl Validate for HoldSpotParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.engage_distance, 0.1, 6.0);
        crate::check_range!(v, self.release_distance, self.engage_distance, 8.0);
    }
}
