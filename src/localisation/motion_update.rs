//! The motion update: every particle moves by the walk's odometry of the frame, with noise
//! growing with the step (slip, the gait's sway), so the cloud widens where the robot walks
//! without seeing landmarks.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

use super::config::MotionParams;
use super::heading_trig::ParticleTrig;
use super::particle::Particle;
use crate::world::geometry::normalize_angle;
use crate::world::odometry::OdometryStep;

/// Moves every particle by `step` (body frame) plus noise. Three draws per particle, in order.
pub fn apply(
    particles: &mut [Particle],
    step: OdometryStep,
    params: &MotionParams,
    rng: &mut ChaCha8Rng,
    trig: &mut ParticleTrig,
) {
    let translation = step.forward.hypot(step.left);
    let sigma_translation = params.translation_jitter + params.translation_noise * translation;
    let sigma_rotation = params.rotation_jitter + params.rotation_noise * step.turn.abs();
    for (index, particle) in particles.iter_mut().enumerate() {
        let nf: f64 = rng.sample(StandardNormal);
        let nl: f64 = rng.sample(StandardNormal);
        let nt: f64 = rng.sample(StandardNormal);
        let forward = step.forward + sigma_translation * nf;
        let left = step.left + sigma_translation * nl;
        let pose = &mut particle.pose;
        let (sin, cos) = trig.sin_cos(index, pose.heading);
        pose.x += cos * forward - sin * left;
        pose.y += sin * forward + cos * left;
        pose.heading = normalize_angle(pose.heading + step.turn + sigma_rotation * nt);
    }
}
