//! Perception from the robot's own senses: colour vision on camera images, self-localisation.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod localisation_calibration;
mod localisation_game;
mod localisation_harness;
mod localisation_lines;
mod localisation_tracking;
mod painter;
mod perception_calibration;
mod vision_colour_table;
mod vision_geometry;
mod vision_painted;
mod vision_rendered;
