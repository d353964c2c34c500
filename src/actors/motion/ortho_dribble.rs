//! OrthoDribble (R-MOT-8, seed fig. 4.11): one foot in front of the other while walking
//! sideways, pushing the ball to that side. A walk function: it runs until the behavior
//! switches to another motion (a Walk takes over without a restart).
//!
//! | trigger | reaction |
//! |---|---|
//! | started | send `OrthoDribble(side)` |
//! | body `Fallen` | Done(Fallen) |
//! | anything else | keep dribbling sideways |

use crate::actors::levels::Motion;
use crate::actors::scenario::{Ctx, Progress, Scenario, Trigger};
use crate::vocabulary::body::{BodyCommand, BodyEvent, Side};
use crate::vocabulary::ids::MotionId;
use crate::vocabulary::status::{Report, Status};

pub struct OrthoDribble {
    side: Side,
}

impl OrthoDribble {
    /// `side`: the direction the ball is pushed (and the robot walks).
    pub fn new(side: Side) -> Self {
        OrthoDribble { side }
    }
}

impl Scenario<Motion> for OrthoDribble {
    fn id(&self) -> MotionId {
        MotionId::OrthoDribble(self.side)
    }

    fn react(&mut self, trigger: Trigger, ctx: &mut Ctx<Motion>) -> Progress {
        match trigger {
            Trigger::Started => {
                ctx.body().port().command(BodyCommand::OrthoDribble(self.side));
                Progress::Running
            }
            Trigger::Body(BodyEvent::Fallen(_)) => Progress::Done(Report::new(Status::Fallen)),
            _ => Progress::Running,
        }
    }
}
