//! Walk (R-MOT-4/5): the omnidirectional walk, commanded by {f, s, r} + inertia.
//!
//! *Start* only switches the motion if the walk is not already running: a switch to a Walk
//! while a Walk runs has the same id, so the level keeps the running one and hands it the new
//! request ([`Scenario::adopt`]); it is sent as a new `Walk` command — a speed change, never a
//! restart (R-ARCH-7). *Stop* is the [`super::Stand`] scenario. The central filter of the triple
//! belongs to the walk engine behind the body port.
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `Walk(request)` |
//! | adopt(newer walk) | send `Walk(newer request)` if it differs |
//! | body `Fallen` (the engine fell in a controlled way) | Done(Fallen) |
//! | anything else | keep walking |

use crate::actors::levels::Motion;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::{BodyCommand, BodyEvent, WalkRequest};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Report, Status};

pub struct Walk {
    request: WalkRequest,
}

impl Walk {
    pub fn new(request: WalkRequest) -> Self {
        Walk { request }
    }
    pub fn request(&self) -> WalkRequest {
        self.request
    }
}

impl Scenario<Motion> for Walk {
    fn id(&self) -> MotionId {
        MotionId::Walk
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.body().port().command(BodyCommand::Walk(self.request));
                Progress::Running
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            _ => Progress::Running,
        }
    }

    fn adopt(&mut self, newer: Box<dyn Scenario<Motion>>, ctx: &mut Ctx<Motion>) -> Progress {
        if let Ok(newer) = newer.into_any().downcast::<Walk>() {
            if newer.request != self.request {
                self.request = newer.request;
                ctx.body().port().command(BodyCommand::Walk(self.request));
            }
        }
        Progress::Running
    }
}
