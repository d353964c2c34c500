//! Plays a timeline into the viewer in real time: the page's speed buttons and its timeline
//! scrubber (`Seek`) drive the replay clock; operator commands that change a live match are
//! answered by ignoring them (the page hides them in replay mode).

use std::time::{Duration, Instant};

use super::camera_track::CameraTrack;
use super::timeline::Timeline;
use crate::viewer::cameras::CameraBoard;
use crate::viewer::{Pacer, SimSpeed, ViewerCommand, ViewerHandle};

/// Where the replay clock stands.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayClock {
    pub time_ms: u64,
    pub pacer: Pacer,
    start_ms: u64,
    end_ms: u64,
}

impl ReplayClock {
    pub fn new(timeline: &Timeline, frame_ms: u64) -> ReplayClock {
        ReplayClock {
            time_ms: timeline.start_ms,
            pacer: Pacer::new(SimSpeed::RealTime, frame_ms),
            start_ms: timeline.start_ms,
            end_ms: timeline.end_ms,
        }
    }

    /// Takes a command from the page; true if it was a replay command.
    pub fn apply(&mut self, command: &ViewerCommand) -> bool {
        if let ViewerCommand::Seek { time_ms } = *command {
            self.time_ms = time_ms.clamp(self.start_ms, self.end_ms);
            return true;
        }
        self.pacer.apply(command)
    }

    /// Advances the clock by the real time that passed; stops at the end of the log.
    pub fn advance(&mut self, real: Duration) {
        self.time_ms = (self.time_ms + self.pacer.advance(real)).min(self.end_ms);
    }
}

/// Runs the replay until `limit` of real time has passed (None: until the viewer stops).
pub fn play(timeline: &Timeline, viewer: &mut ViewerHandle, fps: u32, limit: Option<Duration>) -> anyhow::Result<()> {
    let period = Duration::from_secs_f64(1.0 / f64::from(fps.clamp(1, 120)));
    let mut clock = ReplayClock::new(timeline, period.as_millis().max(1) as u64);
    let start = Instant::now();
    let mut last = start;
    let mut sent_ms: Option<u64> = None;
    if timeline.cameras.is_empty() {
        viewer.cameras().set_no_image(
            "this log carries no camera frames (record one with csbp sim --perception rendered --log-frames)",
        );
    }
    while limit.map_or(true, |l| start.elapsed() < l) {
        while let Ok(command) = viewer.commands.try_recv() {
            if !clock.apply(&command) {
                tracing::info!("replay: ignoring {command:?} (the log cannot be changed)");
            }
        }
        let now = Instant::now();
        clock.advance(now - last);
        last = now;
        // After a jump back the alarms of the new position are shown again.
        let since = sent_ms.filter(|&s| s <= clock.time_ms);
        let mut frame = timeline.frame_at(clock.time_ms, since)?;
        frame.speed = clock.pacer.speed;
        if sent_ms != Some(clock.time_ms) || frame.speed != SimSpeed::Paused {
            show_frames(timeline, viewer.cameras(), clock.time_ms);
            viewer.send_frame(frame);
        }
        sent_ms = Some(clock.time_ms);
        std::thread::sleep(period.saturating_sub(now.elapsed()));
    }
    Ok(())
}

/// Puts each robot's logged camera frame of `time_ms` on the board (decoded only when it changes).
pub fn show_frames(timeline: &Timeline, board: &CameraBoard, time_ms: u64) {
    for (team, robot) in timeline.cameras.robots() {
        let Some(index) = timeline.cameras.frame_at(team, robot, time_ms) else {
            board.forget_logged(team, robot);
            continue;
        };
        if board.logged_event(team, robot) == Some(index) {
            continue;
        }
        match CameraTrack::record(timeline.events(), index) {
            Ok(record) => board.show_logged(team, robot, record.shot(index)),
            Err(error) => tracing::warn!(%error, team, robot, "replay: camera frame not shown"),
        }
    }
}
