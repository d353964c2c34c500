//! StandAndWatch (the behavior with id `Stand`; the motion level's `Stand` is what it switches
//! to): stop walking and stand still — the game is not playing, the robot is penalised or
//! benched. The head keeps watching the ball (or looks ahead). It runs until the role switches
//! it; it ends only with Fallen.
//!
//! | trigger | reaction |
//! |---|---|
//! | started | stop the walk (motion Stand) |
//! | Fallen from the motion level | Done(Fallen) |
//! | percept frame, ball seen | centre it |
//! | percept frame, no ball | head to the front at the walk tilt |

use super::helpers::drive::{fallen, Legs};
use super::helpers::head_control::center_ball;
use crate::actors::levels::Behavior;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::ids::BehaviorId;
use crate::vocabulary::status::{Report, Status};

pub struct StandAndWatch {
    legs: Legs,
    looking_ahead: bool,
}

impl StandAndWatch {
    pub fn new() -> Self {
        StandAndWatch { legs: Legs::Unknown, looking_ahead: false }
    }
}

impl Default for StandAndWatch {
    fn default() -> Self {
        Self::new()
    }
}

impl Scenario<Behavior> for StandAndWatch {
    fn id(&self) -> BehaviorId {
        BehaviorId::Stand
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Behavior>) -> Progress {
        if fallen(&trigger) {
            return Progress::Done(Report::new(Status::Fallen));
        }
        match trigger {
            Trigger::Started => {
                self.legs.stand(ctx);
                Progress::Running
            }
            Trigger::Percepts => {
                let params = &ctx.params().behavior;
                let (ball, sensors) = {
                    let world = ctx.world();
                    (world.percepts.ball, world.sensors)
                };
                match ball {
                    Some(ball) => {
                        let lens = params.camera.lens(ctx.me().generation);
                        let (pan, tilt) =
                            center_ball(sensors.head_pan, sensors.head_tilt, ball.image, lens, &params.head);
                        ctx.motion().head(pan, tilt);
                        self.looking_ahead = false;
                    }
                    None if !self.looking_ahead => {
                        ctx.motion().head(0.0, params.head.walk_tilt);
                        self.looking_ahead = true;
                    }
                    None => {}
                }
                Progress::Running
            }
            _ => Progress::Running,
        }
    }
}
