//! `csbp sim --log-frames`: the robots' camera frames into the event log, for the viewer's
//! replay to show what each robot saw. Off by default (it changes the log and its hash, and it
//! is large): each robot's frame at most every `period_ms` of match time, every `subsample`-th
//! pixel as a PNG, with the detections of the robot's own vision and its localisation belief.
//! Recording reads what the robots already made; nothing in the match changes.

use crate::assembly::sight::SightSlot;
use crate::clock::Timestamp;
use crate::log::{EventLog, MatchEvent};
use crate::replay::logged_frame;
use crate::sim::world::World;
use crate::viewer::belief::belief_frame;
use crate::world::WorldView;

/// How the frames are logged.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrameLogging {
    /// Match time between two logged frames of one robot.
    pub period_ms: u64,
    /// Every `subsample`-th pixel of every `subsample`-th row is kept.
    pub subsample: u32,
}

impl Default for FrameLogging {
    /// Two frames a second per robot at half the camera's resolution.
    fn default() -> Self {
        FrameLogging { period_ms: 500, subsample: 2 }
    }
}

struct Logged {
    team: u8,
    robot: u8,
    side: usize,
    view: WorldView,
    sight: SightSlot,
    next_ms: u64,
    last_exposure_ms: Option<u64>,
}

/// The recorder, called after every body cycle.
pub struct FrameLog {
    logging: FrameLogging,
    log: EventLog,
    robots: Vec<Logged>,
    /// Frames and bytes logged so far.
    pub frames: u64,
    pub bytes: u64,
}

impl FrameLog {
    /// Records the robots that see pixels (`sights`, in world order beside `views`).
    pub fn new(logging: FrameLogging, world: &World, views: &[WorldView], sights: &[Option<SightSlot>]) -> FrameLog {
        let robots: Vec<Logged> = world
            .robots
            .iter()
            .zip(views)
            .zip(sights)
            .filter_map(|((robot, view), sight)| {
                Some(Logged {
                    team: robot.identity.team_number,
                    robot: robot.identity.number,
                    side: robot.team,
                    view: view.clone(),
                    sight: sight.clone()?,
                    next_ms: 0,
                    last_exposure_ms: None,
                })
            })
            .collect();
        if robots.is_empty() {
            tracing::warn!("--log-frames: no robot sees pixels (perception mode model): no frame is logged");
        }
        FrameLog { logging, log: world.log.clone(), robots, frames: 0, bytes: 0 }
    }

    pub fn observe(&mut self, world: &World) {
        let now_ms = world.now_ms();
        for robot in &mut self.robots {
            if now_ms < robot.next_ms {
                continue;
            }
            let Some(seen) = robot.sight.latest() else { continue };
            let exposure_ms = seen.frame.exposure.as_millis();
            if robot.last_exposure_ms == Some(exposure_ms) {
                continue;
            }
            let belief = robot.view.read().belief.map(|b| belief_frame(&b, world.end_of(robot.side)));
            match logged_frame::record(&seen, self.logging.subsample, belief) {
                Ok(record) => {
                    let bytes = logged_frame::encode(&record);
                    self.frames += 1;
                    self.bytes += bytes.len() as u64;
                    let at = Timestamp::from_millis(now_ms);
                    self.log.record_match(at, robot.team, robot.robot, MatchEvent::CameraFrame(bytes));
                }
                Err(error) => tracing::warn!(%error, robot = robot.robot, team = robot.team, "frame not logged"),
            }
            robot.last_exposure_ms = Some(exposure_ms);
            robot.next_ms = now_ms + self.logging.period_ms.max(1);
        }
    }
}
