//! Low-variance (systematic) resampling: one random offset, then particles drawn at equal
//! steps along the cumulative weights — the cloud keeps its shape with the least sampling
//! noise, and one draw per frame keeps the random sequence short.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::particle::Particle;

/// Replaces `particles` by a resampled set of the same size with equal weights. `spare` is
/// the buffer the set is drawn into (its contents are dropped); it gets the old set back, so a
/// filter that keeps it allocates nothing per resampling.
pub fn resample(particles: &mut Vec<Particle>, spare: &mut Vec<Particle>, rng: &mut ChaCha8Rng) {
    let count = particles.len();
    if count == 0 {
        return;
    }
    let step = 1.0 / count as f64;
    let offset = rng.gen::<f64>() * step;
    let drawn = spare;
    drawn.clear();
    let mut cumulative = particles[0].weight;
    let mut index = 0;
    for k in 0..count {
        let target = offset + k as f64 * step;
        while cumulative < target && index + 1 < count {
            index += 1;
            cumulative += particles[index].weight;
        }
        drawn.push(Particle { pose: particles[index].pose, weight: step });
    }
    std::mem::swap(particles, drawn);
}

/// The effective number of particles, 1 / Σ w² (weights summing to 1).
pub fn effective_count(particles: &[Particle]) -> f64 {
    let squares: f64 = particles.iter().map(|p| p.weight * p.weight).sum();
    if squares > 0.0 {
        1.0 / squares
    } else {
        0.0
    }
}
