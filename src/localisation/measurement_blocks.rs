//! The measurement update four particles at a time: [`super::measurement_update`]'s arithmetic
//! for four particles side by side, so that the predicted positions, distances, spreads and
//! exponents of a block fill one AVX2 register (`measurement_avx2`); on a processor without it
//! the same lanes run one after the other.
//! Each lane does the same operations on the same values in the same order as the particle's own
//! [`super::measurement_update::likelihood`] (no fused multiply-add, the library's `hypot` bits,
//! the same maximum), so the weights are the same bits and the match does not change. The
//! exponential stays one library call per sighting and particle.

use super::config::MeasurementParams;
use super::heading_trig::ParticleTrig;
use super::map::{FieldMap, MapPoint, MapPose};
use super::measurement_update::gauss_exponent;
use super::observation::{LandmarkKind, Observation};
use super::particle::{weigh, Particle};
use crate::world::hypot::corrected;
use crate::world::percepts::GoalColour;

pub(super) const LANES: usize = 4;

/// One sighting with the landmarks that could explain it, in the order the particle's own
/// likelihood takes them; the best exponent of them is the fit.
#[derive(Debug, Clone, Copy)]
struct Sighting {
    observation: Observation,
    candidates: [MapPoint; 4],
    count: usize,
    /// Goals and poles start from their first candidate (a NaN fit stays NaN, as there); posts
    /// from minus infinity (no fit at all is a fit of 0).
    from_first: bool,
}

impl Sighting {
    fn new(observation: &Observation, map: &FieldMap) -> Sighting {
        let colours: &[GoalColour] = match observation.colour {
            Some(GoalColour::Yellow) => &[GoalColour::Yellow],
            Some(GoalColour::Blue) => &[GoalColour::Blue],
            None => &[GoalColour::Yellow, GoalColour::Blue],
        };
        let mut candidates = [MapPoint::default(); 4];
        let mut count = 0;
        let mut add = |point: MapPoint| {
            candidates[count] = point;
            count += 1;
        };
        for &colour in colours {
            match observation.kind {
                LandmarkKind::Goal => add(map.goal(colour)),
                LandmarkKind::Pole => add(map.pole(colour)),
                LandmarkKind::Post => map.posts(colour).into_iter().for_each(&mut add),
            }
        }
        Sighting { observation: *observation, candidates, count, from_first: observation.kind != LandmarkKind::Post }
    }
}

/// Multiplies every particle's weight by the frame's fit of it (the product of its likelihoods,
/// 0 off the carpet) and returns the mean fit, what the sensor resetting compares over time.
pub fn apply(
    particles: &mut [Particle],
    observations: &[Observation],
    map: &FieldMap,
    params: &MeasurementParams,
    trig: &mut ParticleTrig,
) -> f64 {
    let sightings: Vec<Sighting> = observations.iter().map(|o| Sighting::new(o, map)).collect();
    let factors = factors(particles, &sightings, map, params, trig);
    weigh(particles, |index, _| factors.get(index).copied().unwrap_or(0.0))
}

/// Every particle's fit, in blocks (AVX2 where the processor has it).
fn factors(
    particles: &[Particle],
    sightings: &[Sighting],
    map: &FieldMap,
    params: &MeasurementParams,
    trig: &mut ParticleTrig,
) -> Vec<f64> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the processor has AVX2, checked just above.
        return unsafe { factors_avx2(particles, sightings, map, params, trig) };
    }
    factors_in_blocks(particles, sightings, map, params, trig, block_exponents)
}

/// [`factors_in_blocks`] compiled for AVX2, with the exponents of a block in one register.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn factors_avx2(
    particles: &[Particle],
    sightings: &[Sighting],
    map: &FieldMap,
    params: &MeasurementParams,
    trig: &mut ParticleTrig,
) -> Vec<f64> {
    // A closure here has this function's AVX2, so it may call the AVX2 exponents; it is
    // called only by the `factors_in_blocks` below, inlined here, so only where AVX2 was found.
    let exponents = |frame: &Frames, landmark, seen: &Observation, params: &MeasurementParams| {
        super::measurement_avx2::block_exponents(frame, landmark, seen, params)
    };
    factors_in_blocks(particles, sightings, map, params, trig, exponents)
}

/// How a block's exponents of one landmark are computed: [`block_exponents`] lane by lane, or
/// in one AVX2 register.
type Exponents = fn(&Frames, MapPoint, &Observation, &MeasurementParams) -> [f64; LANES];

/// The fits block by block, 0 off the carpet (a short last block's missing lanes are computed on
/// defaults and left out).
#[inline(always)]
fn factors_in_blocks(
    particles: &[Particle],
    sightings: &[Sighting],
    map: &FieldMap,
    params: &MeasurementParams,
    trig: &mut ParticleTrig,
    exponents: Exponents,
) -> Vec<f64> {
    let mut all = Vec::with_capacity(particles.len());
    for (block_index, block) in particles.chunks(LANES).enumerate() {
        let first = block_index * LANES;
        let mut frame = Frames { x: [0.0; LANES], y: [0.0; LANES], sin: [0.0; LANES], cos: [1.0; LANES] };
        let mut on_carpet = [false; LANES];
        for (lane, particle) in block.iter().enumerate() {
            let MapPose { x, y, heading } = particle.pose;
            if map.on_carpet(x, y) {
                on_carpet[lane] = true;
                (frame.sin[lane], frame.cos[lane]) = trig.sin_cos(first + lane, heading);
                (frame.x[lane], frame.y[lane]) = (x, y);
            }
        }
        let factors = block_factors(&frame, sightings, params, exponents);
        for lane in 0..block.len() {
            all.push(if on_carpet[lane] { factors[lane] } else { 0.0 });
        }
    }
    all
}

/// Four particles' body frames, lane by lane.
pub(super) struct Frames {
    pub(super) x: [f64; LANES],
    pub(super) y: [f64; LANES],
    pub(super) sin: [f64; LANES],
    pub(super) cos: [f64; LANES],
}

/// The product of every sighting's fit, for each lane (in the sightings' order).
#[inline(always)]
fn block_factors(
    frame: &Frames,
    sightings: &[Sighting],
    params: &MeasurementParams,
    block_exponents: Exponents,
) -> [f64; LANES] {
    let floor = params.outlier_weight;
    let mut factors = [1.0; LANES];
    for sighting in sightings {
        let mut best = [f64::NEG_INFINITY; LANES];
        for (k, &candidate) in sighting.candidates[..sighting.count].iter().enumerate() {
            let exponents = block_exponents(frame, candidate, &sighting.observation, params);
            if k == 0 && sighting.from_first {
                best = exponents;
            } else {
                for lane in 0..LANES {
                    best[lane] = best[lane].max(exponents[lane]);
                }
            }
        }
        for lane in 0..LANES {
            factors[lane] *= floor + (1.0 - floor) * best[lane].exp();
        }
    }
    factors
}

/// [`gauss_exponent`] of one landmark for each lane: the four in a register, then the rare lane
/// outside the inlined `hypot`'s range again on its own with the library's.
#[inline(always)]
fn block_exponents(frame: &Frames, landmark: MapPoint, seen: &Observation, params: &MeasurementParams) -> [f64; LANES] {
    let mut exponents = [0.0; LANES];
    let mut in_range = [true; LANES];
    let mut predicted = [(0.0, 0.0); LANES];
    for lane in 0..LANES {
        let (dx, dy) = (landmark.x - frame.x[lane], landmark.y - frame.y[lane]);
        let (sin, cos) = (frame.sin[lane], frame.cos[lane]);
        let (forward, left) = (cos * dx + sin * dy, -sin * dx + cos * dy);
        let (distance, usable) = corrected(forward, left);
        let sigma = params.noise_base + params.noise_per_metre * distance;
        let (along, across) = (forward - seen.forward, left - seen.left);
        let squared = along * along + across * across;
        exponents[lane] = -0.5 * squared / (sigma * sigma);
        in_range[lane] = usable;
        predicted[lane] = (forward, left);
    }
    for lane in 0..LANES {
        if !in_range[lane] {
            exponents[lane] = gauss_exponent(predicted[lane], seen, params);
        }
    }
    exponents
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::localisation::config::LocalisationParams;
    use crate::localisation::measurement_update::likelihood;
    use rand::{Rng, SeedableRng};

    /// Every kind and colour of sighting, particles on and off the carpet, on a landmark (a
    /// distance of 0, the library's `hypot`) and a set whose size is no multiple of four: the
    /// weights and the mean fit are those of each particle's own likelihood, bit for bit.
    #[test]
    fn blocks_weigh_every_particle_as_its_own_likelihood_does() {
        let params = LocalisationParams::defaults().unwrap();
        let map = FieldMap::new(&params.map);
        let m = &params.measurement;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let kinds = [LandmarkKind::Goal, LandmarkKind::Pole, LandmarkKind::Post];
        let colours = [Some(GoalColour::Yellow), Some(GoalColour::Blue), None];
        let observations: Vec<Observation> = kinds
            .iter()
            .flat_map(|&kind| colours.iter().map(move |&colour| (kind, colour)))
            .map(|(kind, colour)| Observation {
                kind,
                colour,
                forward: rng.gen_range(0.2..5.0),
                left: rng.gen_range(-2.0..2.0),
            })
            .collect();
        for count in [1, 4, 7, 203] {
            let particles: Vec<Particle> = (0..count)
                .map(|k| {
                    let pose = match k % 5 {
                        0 => MapPose { x: 9.0, y: 0.0, heading: 0.1 },
                        1 => {
                            let goal = map.goal(GoalColour::Yellow);
                            MapPose { x: goal.x, y: goal.y, heading: 0.0 }
                        }
                        _ => MapPose {
                            x: rng.gen_range(-3.5..3.5),
                            y: rng.gen_range(-2.5..2.5),
                            heading: rng.gen_range(-3.2..3.2),
                        },
                    };
                    Particle { pose, weight: rng.gen_range(0.001..0.01) }
                })
                .collect();
            for frame in [&observations[..], &observations[..3], &observations[6..], &[]] {
                let expected: Vec<f64> = particles
                    .iter()
                    .map(|p| match map.on_carpet(p.pose.x, p.pose.y) {
                        true => frame.iter().map(|o| likelihood(p.pose, o, &map, m)).product(),
                        false => 0.0,
                    })
                    .collect();
                let weights: Vec<f64> = particles.iter().zip(&expected).map(|(p, f)| p.weight * f).collect();
                let mean = expected.iter().sum::<f64>() / count as f64;
                // The dispatched update (AVX2 where the processor has it), then the portable one.
                for path in 0..2 {
                    let mut weighed = particles.clone();
                    let fit = match path {
                        0 => apply(&mut weighed, frame, &map, m, &mut ParticleTrig::default()),
                        _ => {
                            let sightings: Vec<Sighting> = frame.iter().map(|o| Sighting::new(o, &map)).collect();
                            let trig = &mut ParticleTrig::default();
                            let factors = factors_in_blocks(&weighed, &sightings, &map, m, trig, block_exponents);
                            weigh(&mut weighed, |index, _| factors[index])
                        }
                    };
                    let case = format!("path {path}, {count} particles, {} sightings", frame.len());
                    assert_eq!(fit.to_bits(), mean.to_bits(), "{case}");
                    for (k, (particle, weight)) in weighed.iter().zip(&weights).enumerate() {
                        assert_eq!(particle.weight.to_bits(), weight.to_bits(), "particle {k}, {case}");
                    }
                }
            }
        }
    }
}
