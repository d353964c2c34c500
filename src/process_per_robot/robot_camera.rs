//! The camera side of a robot process: the robot's vision loaded for its camera, and the task
//! that takes the camera thread's news (`camera_reader`) into the world model and raises and
//! clears the camera alarm; and what the process counts for its report.

use std::cell::RefCell;
use std::rc::Rc;

use super::camera_reader::{CameraNews, CameraReport, CameraVision};
use super::link::RobotKey;
use crate::actors::robot::Robot;
use crate::assembly::localisation_side::LocalisingPerception;
use crate::assembly::robot_config::RobotConfig;
use crate::clock::Clock;
use crate::log::{EventLog, MatchEvent};
use crate::world::WorldChange;

/// What the process counts for its report: falls its engine detected, stand-ups it began, and
/// what its camera side saw.
#[derive(Debug, Default)]
pub(super) struct ProcessCounts {
    pub(super) falls: u64,
    pub(super) stand_ups: u64,
    pub(super) camera: CameraReport,
}

/// The robot's vision for its camera: the shipped vision parameters and the robot's colour
/// table (a missing or corrupt table stops the start, naming the file), with the shipped
/// simulated camera's calibration until the camera hands over its own; and the table's file
/// (as the vision config names it, for the table watch).
pub(super) fn robot_vision(config: &RobotConfig, who: &str) -> anyhow::Result<(CameraVision, std::path::PathBuf)> {
    let identity = config.identity();
    let calibration = super::simulated_camera::shipped_calibration(identity.generation)?;
    let lens = calibration
        .lens_for(config.camera.width, config.camera.height)
        .map_err(|e| anyhow::anyhow!("{who}: camera lens: {e}"))?;
    let vision = crate::assembly::robot_vision::load_vision(identity, lens, calibration.mount, None)
        .map_err(|e| anyhow::anyhow!("{who}: vision: {e:#}"))?;
    let table = vision.config.colour_table_file(identity.generation, identity.number);
    Ok((CameraVision::new(vision, calibration), table))
}

/// The actix side of the camera: its news into the world model and the alarms.
pub(super) struct CameraSide {
    pub(super) inbox: tokio::sync::mpsc::UnboundedReceiver<CameraNews>,
    pub(super) perception: Rc<RefCell<LocalisingPerception>>,
    pub(super) robot: Robot,
    pub(super) clock: Clock,
    pub(super) log: EventLog,
    pub(super) key: RobotKey,
    pub(super) counts: Rc<RefCell<ProcessCounts>>,
}

/// Percepts from the robot's own vision go where the world's percepts would (through the
/// localisation, and the levels are told). A camera that fails raises the operator alarm
/// (R-EXT-2's, in the event log and on stderr) once, and clears it when frames come back; the
/// robot plays on meanwhile with its other senses (its last estimate, its teammates' ball).
pub(super) async fn receive_camera(mut side: CameraSide) {
    let who = format!("robot {} of team {}", side.key.robot, side.key.team);
    // A refused table file raised the alarm; the next table taken clears it.
    let mut table_alarm = false;
    while let Some(news) = side.inbox.recv().await {
        let now = side.clock.now();
        match news {
            CameraNews::Seen { mut percepts, restamp } => {
                if restamp {
                    percepts.frame_time = now;
                }
                // A ball the fallen-body rule dropped is no sighting.
                let ball = side.perception.borrow_mut().vision_frame(percepts);
                {
                    let mut counts = side.counts.borrow_mut();
                    counts.camera.percepts += 1;
                    counts.camera.ball_sightings += u64::from(ball);
                }
                side.robot.world_changed(WorldChange::Percepts);
            }
            CameraNews::Lost(error) => {
                side.counts.borrow_mut().camera.alarms += 1;
                let reason = format!("{who} camera alarm: {error}; playing on without the camera");
                tracing::error!("{reason}");
                side.log.record_match(now, side.key.team, side.key.robot, MatchEvent::Alarm { reason });
            }
            CameraNews::Back(source) => {
                side.counts.borrow_mut().camera.resumed += 1;
                let reason = format!("{who} camera: frames from {source} again");
                tracing::warn!("{reason}");
                side.log.record_match(now, side.key.team, side.key.robot, MatchEvent::AlarmCleared { reason });
            }
            CameraNews::Ended(message) => tracing::info!("{who}: {message}"),
            CameraNews::TableReloaded(file) => {
                side.counts.borrow_mut().camera.table_reloads += 1;
                // The operator who saved the table sees it taken (on stdout, like the body's events).
                println!("{who}: colour table {file} reloaded; the vision reads with it from the next frame");
                if std::mem::take(&mut table_alarm) {
                    let reason = format!("{who}: colour table {file} reloaded");
                    side.log.record_match(now, side.key.team, side.key.robot, MatchEvent::AlarmCleared { reason });
                }
            }
            CameraNews::TableRefused(error) => {
                side.counts.borrow_mut().camera.tables_refused += 1;
                table_alarm = true;
                let reason = format!("{who} colour table alarm: {error}");
                tracing::error!("{reason}");
                side.log.record_match(now, side.key.team, side.key.robot, MatchEvent::Alarm { reason });
            }
        }
    }
}
