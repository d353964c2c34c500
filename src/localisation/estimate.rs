//! The estimate from the particles: the heaviest cluster (particles near one pose), its mean
//! and covariance, and how much weight sits on its mirror image through the centre spot — the
//! pose a colour-blind robot cannot tell from it. Candidate centres are every k-th particle
//! (at most `CANDIDATES`), so the cost stays linear in the particles.

use super::config::EstimateParams;
use super::heading_trig::ParticleTrig;
use super::map::MapPose;
use super::particle::Particle;
use crate::world::geometry::normalize_angle;
use crate::world::PoseCertainty;

const CANDIDATES: usize = 32;

/// Candidates summed in one pass over the particles: eight, two AVX2 registers of sums, so that
/// two independent additions overlap per particle.
const BLOCK: usize = 8;

/// The estimate in the map frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapEstimate {
    pub pose: MapPose,
    /// Covariance of (x, y, heading).
    pub covariance: [[f64; 3]; 3],
    /// Weight of the cluster (the weights sum to 1).
    pub share: f64,
    /// Weight near the mirrored pose, relative to the cluster's.
    pub mirror_share: f64,
    pub certainty: PoseCertainty,
}

fn near(a: MapPose, b: MapPose, params: &EstimateParams) -> bool {
    let (dx, dy) = (a.x - b.x, a.y - b.y);
    dx * dx + dy * dy <= params.cluster_radius * params.cluster_radius
        && normalize_angle(a.heading - b.heading).abs() <= params.cluster_heading
}

fn weight_near(particles: &[Particle], centre: MapPose, params: &EstimateParams) -> f64 {
    particles.iter().filter(|p| near(p.pose, centre, params)).map(|p| p.weight).sum()
}

/// The weight near each candidate centre, all of them in one pass over the particles. Each sum
/// adds its particles in their order, as [`weight_near`] does (a particle not near adds zero,
/// which leaves a sum's bits alone), so the sums are the same; but they are independent chains
/// the processor overlaps instead of one long chain per candidate. Wrapped headings differ by
/// at most a turn, so the wrap needs no division there; a heading outside the wrapped range
/// takes the general path.
fn weights_near(particles: &[Particle], centres: &[MapPose], params: &EstimateParams) -> [f64; CANDIDATES] {
    let mut sums = [0.0; CANDIDATES];
    let wrapped = |heading: f64| (-std::f64::consts::PI..=std::f64::consts::PI).contains(&heading);
    if centres.len() > CANDIDATES
        || !particles.iter().all(|p| wrapped(p.pose.heading))
        || !centres.iter().all(|c| wrapped(c.heading))
    {
        for (sum, centre) in sums.iter_mut().zip(centres) {
            *sum = weight_near(particles, *centre, params);
        }
        return sums;
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the processor has AVX2, checked just above.
        return unsafe { sums_in_blocks_avx2(particles, centres, params) };
    }
    sums_in_blocks(particles, centres, params)
}

/// [`sums_in_blocks`] compiled for AVX2: four candidates' sums in one register, two registers
/// per block. The same operations on the same values in the same order (no fused multiply-add),
/// so the same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn sums_in_blocks_avx2(particles: &[Particle], centres: &[MapPose], params: &EstimateParams) -> [f64; CANDIDATES] {
    sums_in_blocks(particles, centres, params)
}

/// The sums for at most [`CANDIDATES`] centres, all headings wrapped.
#[inline(always)]
fn sums_in_blocks(particles: &[Particle], centres: &[MapPose], params: &EstimateParams) -> [f64; CANDIDATES] {
    let mut sums = [0.0; CANDIDATES];
    let radius_squared = params.cluster_radius * params.cluster_radius;
    // A block of candidates at a time: its sums in registers, no branch per particle. For wrapped
    // headings the turn between two of them is within a turn either way, so its wrapped size
    // is the smaller of |turn| and a turn minus |turn|, the same bits as the wrap (a turn minus
    // |turn| is exactly |turn ∓ a turn|); a weight not near is masked to zero. The centres'
    // coordinates lie in one array each, lane by lane.
    for (block, block_sums) in centres.chunks(BLOCK).zip(sums.chunks_mut(BLOCK)) {
        let (mut x, mut y, mut heading) = ([0.0f64; BLOCK], [0.0f64; BLOCK], [0.0f64; BLOCK]);
        for (lane, centre) in block.iter().enumerate().take(BLOCK) {
            (x[lane], y[lane], heading[lane]) = (centre.x, centre.y, centre.heading);
        }
        let mut acc = [0.0f64; BLOCK];
        for particle in particles {
            let pose = particle.pose;
            let weight = particle.weight.to_bits();
            for lane in 0..BLOCK {
                let (dx, dy) = (pose.x - x[lane], pose.y - y[lane]);
                let turn = (pose.heading - heading[lane]).abs();
                let turn = turn.min(std::f64::consts::TAU - turn);
                let is_near = (dx * dx + dy * dy <= radius_squared) & (turn <= params.cluster_heading);
                let mask = u64::from(is_near).wrapping_neg();
                acc[lane] += f64::from_bits(weight & mask);
            }
        }
        for (out, sum) in block_sums.iter_mut().zip(acc) {
            *out = sum;
        }
    }
    sums
}

/// The estimate of a weighted particle set (weights summing to 1); None for an empty set.
pub fn estimate(particles: &[Particle], params: &EstimateParams) -> Option<MapEstimate> {
    estimate_with(particles, params, &mut ParticleTrig::default())
}

/// [`estimate`] with the particles' remembered headings' sines and cosines.
pub fn estimate_with(particles: &[Particle], params: &EstimateParams, trig: &mut ParticleTrig) -> Option<MapEstimate> {
    let stride = particles.len().div_ceil(CANDIDATES).max(1);
    let mut slots = [MapPose::default(); CANDIDATES];
    let mut count = 0;
    for (slot, particle) in slots.iter_mut().zip(particles.iter().step_by(stride)) {
        *slot = particle.pose;
        count += 1;
    }
    let centres = &slots[..count];
    let sums = weights_near(particles, centres, params);
    let mut best: Option<(f64, MapPose)> = None;
    for (&weight, &centre) in sums.iter().zip(centres) {
        if best.map_or(true, |(w, _)| weight > w) {
            best = Some((weight, centre));
        }
    }
    // The best sum is the cluster's weight: its members' weights added in their order.
    let (share, centre) = best?;
    let members = || particles.iter().filter(move |p| near(p.pose, centre, params));
    if share <= 0.0 {
        return None;
    }
    // Weighted mean; the heading as a mean of unit vectors.
    let (mut x, mut y, mut sin, mut cos) = (0.0, 0.0, 0.0, 0.0);
    for (index, p) in particles.iter().enumerate().filter(|(_, p)| near(p.pose, centre, params)) {
        let (heading_sin, heading_cos) = trig.sin_cos(index, p.pose.heading);
        x += p.weight * p.pose.x;
        y += p.weight * p.pose.y;
        sin += p.weight * heading_sin;
        cos += p.weight * heading_cos;
    }
    let pose = MapPose { x: x / share, y: y / share, heading: sin.atan2(cos) };
    let mut covariance = [[0.0; 3]; 3];
    for p in members() {
        let d = [p.pose.x - pose.x, p.pose.y - pose.y, normalize_angle(p.pose.heading - pose.heading)];
        for (i, row) in covariance.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell += p.weight * d[i] * d[j] / share;
            }
        }
    }
    let mirror_share = weight_near(particles, pose.mirrored(), params) / share;
    let sigma = {
        let [[a, b, _], [_, d, _], _] = covariance;
        ((a + d) / 2.0 + ((a - d) * (a - d) / 4.0 + b * b).sqrt()).max(0.0).sqrt()
    };
    let certainty = if mirror_share >= params.ambiguity_share {
        PoseCertainty::Ambiguous
    } else if share >= params.min_cluster_share && sigma <= params.localised_sigma {
        PoseCertainty::Localised
    } else if sigma <= params.published_sigma {
        PoseCertainty::Uncertain
    } else {
        PoseCertainty::Lost
    };
    Some(MapEstimate { pose, covariance, share, mirror_share, certainty })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;

    fn cloud(centres: &[(MapPose, usize)]) -> Vec<Particle> {
        let total: usize = centres.iter().map(|c| c.1).sum();
        let mut particles = Vec::new();
        for &(centre, count) in centres {
            for k in 0..count {
                let offset = (k as f64 / count as f64 - 0.5) * 0.1;
                let pose = MapPose { x: centre.x + offset, y: centre.y - offset, heading: centre.heading + offset };
                particles.push(Particle { pose, weight: 1.0 / total as f64 });
            }
        }
        particles
    }

    #[test]
    fn one_tight_cluster_is_localised_and_two_mirrored_ones_are_ambiguous() {
        let params = LocalisationParams::defaults().unwrap().estimate;
        let pose = MapPose { x: 1.5, y: 0.5, heading: 0.3 };
        let one = estimate(&cloud(&[(pose, 100)]), &params).unwrap();
        assert_eq!(one.certainty, PoseCertainty::Localised);
        assert!((one.pose.x - 1.5).abs() < 0.05 && (one.pose.heading - 0.3).abs() < 0.05);
        let two = estimate(&cloud(&[(pose, 60), (pose.mirrored(), 40)]), &params).unwrap();
        assert_eq!(two.certainty, PoseCertainty::Ambiguous);
        assert!(two.mirror_share > 0.5);
    }
    /// The sums of one pass are those of one pass per candidate, bit for bit (headings at the
    /// ends of the wrapped range included): the estimate, and so the match, stays the same.
    #[test]
    fn one_pass_sums_are_the_sums_candidate_by_candidate() {
        use rand::{Rng, SeedableRng};
        let params = LocalisationParams::defaults().unwrap().estimate;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let pi = std::f64::consts::PI;
        let mut particles: Vec<Particle> = (0..200)
            .map(|k| {
                let heading = match k % 3 {
                    0 => rng.gen_range(-pi..=pi),
                    1 => {
                        if k % 2 == 0 {
                            pi
                        } else {
                            -pi
                        }
                    }
                    _ => rng.gen_range(2.5..pi),
                };
                let pose = MapPose { x: rng.gen_range(-0.6..0.6), y: rng.gen_range(-0.6..0.6), heading };
                Particle { pose, weight: rng.gen::<f64>() * 1e-2 }
            })
            .collect();
        let centres: Vec<MapPose> = particles.iter().step_by(7).map(|p| p.pose).collect();
        let check = |particles: &[Particle]| {
            let sums = weights_near(particles, &centres, &params);
            for (k, centre) in centres.iter().enumerate() {
                assert_eq!(sums[k].to_bits(), weight_near(particles, *centre, &params).to_bits(), "centre {k}");
            }
        };
        check(&particles);
        // A heading outside the wrapped range takes the general path, with the same sums.
        particles[5].pose.heading = 4.0;
        check(&particles);
    }
}
