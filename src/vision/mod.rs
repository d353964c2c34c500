//! Colour vision: a camera frame in, the [`Percepts`](crate::world::Percepts) of the planning
//! stack out, the same on a real robot, a recorded sequence and the simulator's renderer.
//!
//! 1. a [colour table](colour_table) (YUV → colour class, [a file per robot](table_file));
//! 2. [scan-line segmentation](runs) on a subsampled grid, run-length coded, and [blobs];
//! 3. detectors: the [ball] (circle fit at full resolution around a grid blob), [goals] and their
//!    posts, the striped [poles], [robots] with their team markers, the [field border and line
//!    points](field_lines) and the [line crossings](line_crossings) of lines fitted to them;
//! 4. [geometry]: a pixel's ray through the lens, turned by head tilt and pan (seed eq. 4.1), met
//!    with the floor (or the plane at ball height) → body frame; the ball's size as a second
//!    distance, fused;
//! 5. [calibration]: a colour table from labelled frames (`csbp vision calibrate`).

pub mod ball;
pub mod blobs;
pub mod calibration;
pub mod circle_fit;
pub mod colour_table;
pub mod config;
pub mod detections;
pub mod feet;
pub mod field_lines;
pub mod geometry;
pub mod goals;
pub mod hand_made;
pub mod labelled_frame;
pub mod line_crossings;
pub mod percepts;
pub mod pipeline;
pub mod poles;
pub mod robots;
pub mod runs;
pub mod table_file;

pub use colour_table::{ChannelBits, ColourTable};
pub use config::VisionConfig;
pub use detections::Detections;
pub use labelled_frame::LabelledFrame;
pub use pipeline::{Vision, VisionError};
