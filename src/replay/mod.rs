//! Replaying a saved event log: [`timeline::Timeline`] gives the frame at any time from the
//! log's periodic [`snapshot`]s and the events between them; [`player`] plays it into the
//! viewer page with a timeline scrubber; [`logged_frame`]: the robots' camera frames in the log.
pub mod camera_track;
pub mod logged_frame;
pub mod player;
pub mod snapshot;
pub mod timeline;

pub use snapshot::SnapshotWriter;
pub use timeline::Timeline;
