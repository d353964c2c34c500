//! A particle: one pose hypothesis and its weight.

use super::map::MapPose;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Particle {
    pub pose: MapPose,
    /// Importance weight; the set's weights sum to 1 after every update.
    pub weight: f64,
}

/// Scales the weights to sum to 1 (all equal when every weight vanished).
pub fn normalise(particles: &mut [Particle]) {
    let total: f64 = particles.iter().map(|p| p.weight).sum();
    let count = particles.len().max(1) as f64;
    if total > 0.0 && total.is_finite() {
        particles.iter_mut().for_each(|p| p.weight /= total);
    } else {
        particles.iter_mut().for_each(|p| p.weight = 1.0 / count);
    }
}

/// Multiplies every particle's weight by `factor` of it (and its index in the set); returns the
/// mean factor (how well the frame's measurement fits the set, what the sensor resetting
/// compares over time).
pub fn weigh(particles: &mut [Particle], mut factor: impl FnMut(usize, &Particle) -> f64) -> f64 {
    let mut fit_sum = 0.0;
    for (index, particle) in particles.iter_mut().enumerate() {
        let factor = factor(index, particle);
        fit_sum += factor;
        particle.weight *= factor;
    }
    fit_sum / particles.len().max(1) as f64
}
