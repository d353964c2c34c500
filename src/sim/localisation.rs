//! The 2009 self-localisation as the simulator models it: the true pose in the TEAM frame
//! (+x towards the opponent goal; converted from the absolute frame, so it flips at half time)
//! with noise every frame and occasional jumps (a wrong hypothesis held for a few frames).
//! The 2008 profile has no localisation at all.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use super::config::LocalisationConfig;
use super::field::{AbsolutePose, TeamEnd};
use crate::world::geometry::normalize_angle;
use crate::world::Pose;

/// One robot's localisation error state.
pub struct Localisation {
    config: LocalisationConfig,
    /// A jump in progress: offset (absolute x, y, heading) and frames left.
    jump: Option<((f64, f64, f64), u32)>,
    /// Jumps so far (for metrics).
    pub jumps: u32,
}

impl Localisation {
    pub fn new(config: &LocalisationConfig) -> Self {
        Localisation { config: config.clone(), jump: None, jumps: 0 }
    }

    /// The pose the robot believes in this frame. Random numbers are drawn in a fixed order.
    pub fn estimate(&mut self, truth: AbsolutePose, end: TeamEnd, rng: &mut ChaCha8Rng) -> Pose {
        let c = &self.config;
        let nx: f64 = rng.sample(StandardNormal);
        let ny: f64 = rng.sample(StandardNormal);
        let nh: f64 = rng.sample(StandardNormal);
        let start_jump = rng.gen::<f64>() < c.jump_probability;
        let direction = rng.gen::<f64>() * std::f64::consts::TAU;
        let turn = (2.0 * rng.gen::<f64>() - 1.0) * c.jump_heading;
        if self.jump.is_none() && start_jump && c.jump_frames > 0 {
            let (sin, cos) = direction.sin_cos();
            self.jump = Some(((cos * c.jump_distance, sin * c.jump_distance, turn), c.jump_frames));
            self.jumps += 1;
        }
        let (ox, oy, oh) = match self.jump.as_mut() {
            Some((offset, frames)) => {
                *frames -= 1;
                let offset = *offset;
                if *frames == 0 {
                    self.jump = None;
                }
                offset
            }
            None => (0.0, 0.0, 0.0),
        };
        let noisy = AbsolutePose::new(
            truth.position.x + c.position_noise * nx + ox,
            truth.position.y + c.position_noise * ny + oy,
            normalize_angle(truth.heading + c.heading_noise * nh + oh),
        );
        end.pose_to_team(noisy)
    }
}
