//! Trajectories a person can read: each robot's (and the ball's) path in one half while the
//! game is PLAYING (the walks to the kick-off positions are left out), as line segments broken
//! wherever the referee moved it (penalty removal and return, ball out and placed) or it jumped
//! further than walking allows; the breaks are marks, never lines.

use super::data::{MatchData, Placed, PlacementKind, Sample};
use super::settings::ReportSettings;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackPoint {
    pub time_ms: u64,
    pub x: f64,
    pub y: f64,
}

/// What a mark on a trajectory shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkKind {
    /// Where the half starts.
    Start,
    /// Where the half ends.
    End,
    /// Taken off the field here (penalised).
    Removed,
    /// Put back here.
    Returned,
    /// The ball went out here.
    BallOut,
    /// The ball was put down here.
    BallPlaced,
    /// Appeared here, too far from the previous sample to have walked.
    Jump,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackMark {
    pub at: TrackPoint,
    pub kind: MarkKind,
}

/// One object in one half.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    pub what: Placed,
    pub first_half: bool,
    /// Each a continuous movement; never joined to the next one.
    pub segments: Vec<Vec<TrackPoint>>,
    pub marks: Vec<TrackMark>,
}

impl Track {
    /// Every segment and mark of `what` in one half.
    pub fn of(data: &MatchData, what: Placed, first_half: bool, settings: &ReportSettings) -> Track {
        let placements: Vec<PlacementKind> =
            data.placements.iter().filter(|p| p.what == what).map(|p| p.kind).collect();
        let mut builder = Builder {
            track: Track { what, first_half, segments: Vec::new(), marks: Vec::new() },
            segment: Vec::new(),
            last_seen: None,
            settings: *settings,
        };
        let mut epoch_seen: Option<u32> = None;
        for sample in data.samples.iter().filter(|s| s.first_half == first_half) {
            let (position, epoch) = position_of(sample, what);
            let between =
                epoch_seen.map_or(&[][..], |from| placements.get(from as usize..epoch as usize).unwrap_or(&[]));
            let moved_by_referee = !between.is_empty();
            let point = position.filter(|_| sample.playing).map(|(x, y)| TrackPoint { time_ms: sample.time_ms, x, y });
            let jumped = !moved_by_referee && what != Placed::Ball && builder.jumps_to(point);
            if moved_by_referee || jumped || point.is_none() {
                let end = builder.close();
                for kind in between {
                    let mark = match kind {
                        PlacementKind::Removed => Some(MarkKind::Removed),
                        PlacementKind::BallOut => Some(MarkKind::BallOut),
                        PlacementKind::Returned | PlacementKind::BallPlaced => None,
                    };
                    if let (Some(kind), Some(at)) = (mark, end) {
                        builder.track.marks.push(TrackMark { at, kind });
                    }
                }
            }
            epoch_seen = Some(epoch);
            let Some(point) = point else { continue };
            if builder.segment.is_empty() {
                let placed = between.iter().rev().find_map(|kind| match kind {
                    PlacementKind::Returned => Some(MarkKind::Returned),
                    PlacementKind::BallPlaced => Some(MarkKind::BallPlaced),
                    PlacementKind::Removed | PlacementKind::BallOut => None,
                });
                let first = builder.track.segments.is_empty() && builder.track.marks.is_empty();
                let kind = placed.or(jumped.then_some(MarkKind::Jump)).or(first.then_some(MarkKind::Start));
                if let Some(kind) = kind {
                    builder.track.marks.push(TrackMark { at: point, kind });
                }
            }
            builder.add(point);
        }
        builder.close();
        let end = builder.track.segments.last().and_then(|s| s.last()).copied();
        if let Some(at) = end {
            builder.track.marks.push(TrackMark { at, kind: MarkKind::End });
        }
        builder.track
    }

    /// Every point of every segment.
    pub fn points(&self) -> impl Iterator<Item = &TrackPoint> {
        self.segments.iter().flatten()
    }
}

fn position_of(sample: &Sample, what: Placed) -> (Option<(f64, f64)>, u32) {
    match what {
        Placed::Robot(i) => {
            (sample.robots.get(i).copied().flatten(), sample.robot_placements.get(i).copied().unwrap_or(0))
        }
        Placed::Ball => (sample.ball, sample.ball_placements),
    }
}

struct Builder {
    track: Track,
    segment: Vec<TrackPoint>,
    /// The last sampled point of the open segment (drawn or not).
    last_seen: Option<TrackPoint>,
    settings: ReportSettings,
}

impl Builder {
    fn jumps_to(&self, point: Option<TrackPoint>) -> bool {
        match (self.last_seen, point) {
            (Some(a), Some(b)) if b.time_ms > a.time_ms => {
                let seconds = (b.time_ms - a.time_ms) as f64 / 1000.0;
                distance(a, b) / seconds > self.settings.jump_speed_m_s
            }
            _ => false,
        }
    }

    /// Adds a point, leaving out those too close to the last drawn one.
    fn add(&mut self, point: TrackPoint) {
        let far = self.segment.last().map_or(true, |&last| distance(last, point) >= self.settings.trajectory_step_m);
        if far {
            self.segment.push(point);
        }
        self.last_seen = Some(point);
    }

    /// Ends the open segment (with its last sampled point); returns where it ended.
    fn close(&mut self) -> Option<TrackPoint> {
        let last = self.last_seen.take()?;
        if self.segment.last() != Some(&last) {
            self.segment.push(last);
        }
        self.track.segments.push(std::mem::take(&mut self.segment));
        Some(last)
    }
}

fn distance(a: TrackPoint, b: TrackPoint) -> f64 {
    (a.x - b.x).hypot(a.y - b.y)
}
