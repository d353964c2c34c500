//! Monte-Carlo localisation with sensor resetting: the particle set, its updates and its resets.
//!
//! Per camera frame: the odometry since the last frame moves the particles
//! ([`super::motion_update`]); the frame's goals, poles and posts weigh them
//! ([`super::measurement_update`], [`super::post_measurement`]), and so do its points on the
//! painted lines ([`super::line_measurement`]) and their crossings
//! ([`super::crossing_measurement`]); the set is resampled when its weights have degenerated
//! ([`super::resampling`]); a share of it is replaced by poses drawn from the percepts when they
//! fit worse than they used to ([`super::sensor_reset`]); and the estimate is taken
//! ([`super::estimate`]). Game knowledge resets the set to where the rules put the robot
//! ([`MonteCarloFilter::reset_to`], [`MonteCarloFilter::spread`], [`MonteCarloFilter::scatter`]).
//! Every random draw comes from the filter's own seeded generator, in a fixed order.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::Serialize;

use super::config::LocalisationParams;
use super::crossing_measurement::{self, MapCrossing};
use super::estimate::{estimate_with, MapEstimate};
use super::heading_trig::ParticleTrig;
use super::input_check::{self, Rejections};
use super::line_map::LineMap;
use super::map::{FieldMap, MapPose};
use super::particle::{normalise, Particle};
use super::sensor_reset::{draw, FitAverages};
use super::{line_measurement, measurement_blocks, measurement_update, motion_update, resampling};
use crate::world::geometry::normalize_angle;
use crate::world::odometry::OdometryStep;
use crate::world::{Percepts, PoseCertainty};

/// How often the set was reset, by cause.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct ResetCounts {
    /// Frames in which particles were replaced by poses drawn from the percepts.
    pub sensor: u64,
    /// Resets by game knowledge (GameController states, penalties, falls, pick-ups).
    pub game: u64,
}

/// A hypothesis of where the robot is, for a reset: the pose and the share of particles on it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hypothesis {
    pub pose: MapPose,
    pub share: f64,
}

pub struct MonteCarloFilter {
    params: LocalisationParams,
    map: FieldMap,
    /// Distances to the nearest line: one table for every filter of the process on this map.
    lines: std::sync::Arc<LineMap>,
    crossings: Vec<MapCrossing>,
    particles: Vec<Particle>,
    /// The buffer resampling draws into (kept: no allocation per resampling).
    spare: Vec<Particle>,
    /// The particles' headings' sines and cosines, remembered between the updates.
    trig: ParticleTrig,
    rng: ChaCha8Rng,
    fit: FitAverages,
    estimate: Option<MapEstimate>,
    /// How well the estimate's mirror image explains the percepts, relative to the estimate
    /// (an average over the frames with landmarks; 1 for a colour-blind camera).
    mirror_evidence: f64,
    /// The last reset by game knowledge put the robot in a known half, which the percepts
    /// (colour-blind) may be unable to tell; scattering forgets it.
    half_known: bool,
    /// When the camera last saw a landmark (None: not yet).
    landmark_seen_at: Option<crate::clock::Timestamp>,
    pub rejected: Rejections,
    pub resets: ResetCounts,
}

impl MonteCarloFilter {
    /// A filter that knows nothing yet: particles all over the carpet.
    pub fn new(params: &LocalisationParams, seed: u64) -> MonteCarloFilter {
        let mut filter = MonteCarloFilter {
            params: params.clone(),
            map: FieldMap::new(&params.map),
            lines: LineMap::shared(&params.map, &params.lines),
            crossings: crossing_measurement::map_crossings(&params.map),
            particles: Vec::with_capacity(params.particles),
            spare: Vec::with_capacity(params.particles),
            trig: ParticleTrig::default(),
            rng: ChaCha8Rng::seed_from_u64(seed),
            fit: FitAverages::default(),
            estimate: None,
            mirror_evidence: 0.0,
            half_known: false,
            landmark_seen_at: None,
            rejected: Rejections::default(),
            resets: ResetCounts::default(),
        };
        filter.fill_uniform();
        filter.resets.game = 0;
        filter
    }

    pub fn params(&self) -> &LocalisationParams {
        &self.params
    }

    pub fn map(&self) -> &FieldMap {
        &self.map
    }

    pub fn particles(&self) -> &[Particle] {
        &self.particles
    }

    /// The last estimate (None before the first update of a fresh set).
    pub fn estimate(&self) -> Option<MapEstimate> {
        self.estimate
    }

    fn uniform_pose(&mut self) -> MapPose {
        let m = &self.params.map;
        let (l, w) = (m.half_length + m.border, m.half_width + m.border);
        let x = (2.0 * self.rng.gen::<f64>() - 1.0) * l;
        let y = (2.0 * self.rng.gen::<f64>() - 1.0) * w;
        let heading = self.rng.gen::<f64>() * std::f64::consts::TAU - std::f64::consts::PI;
        MapPose { x, y, heading }
    }

    fn fill_uniform(&mut self) {
        let count = self.params.particles;
        self.particles.clear();
        self.half_known = false;
        for _ in 0..count {
            let pose = self.uniform_pose();
            self.particles.push(Particle { pose, weight: 1.0 / count as f64 });
        }
        self.after_reset();
    }

    fn after_reset(&mut self) {
        self.fit.clear();
        self.resets.game += 1;
        self.estimate = self.take_estimate();
    }

    fn take_estimate(&mut self) -> Option<MapEstimate> {
        self.trig.fit(self.particles.len());
        estimate_with(&self.particles, &self.params.estimate, &mut self.trig)
    }

    fn around(&mut self, pose: MapPose, position_sigma: f64, heading_sigma: f64) -> MapPose {
        let nx: f64 = self.rng.sample(StandardNormal);
        let ny: f64 = self.rng.sample(StandardNormal);
        let nh: f64 = self.rng.sample(StandardNormal);
        MapPose {
            x: pose.x + position_sigma * nx,
            y: pose.y + position_sigma * ny,
            heading: normalize_angle(pose.heading + heading_sigma * nh),
        }
    }

    /// The odometry of one frame (checked: a jump is rejected and counted).
    pub fn odometry(&mut self, step: OdometryStep) {
        if let Some(step) = input_check::odometry(step, &self.params, &mut self.rejected) {
            self.trig.fit(self.particles.len());
            motion_update::apply(&mut self.particles, step, &self.params.motion, &mut self.rng, &mut self.trig);
        }
    }

    /// One camera frame's percepts (checked: bad sightings are rejected and counted).
    pub fn frame(&mut self, percepts: &Percepts) -> Option<MapEstimate> {
        let observations = input_check::observations(percepts, &self.params, &self.map, &mut self.rejected);
        let line_points = line_measurement::points(&percepts.marks.line_points, &self.params.lines, &mut self.rejected);
        let crossings =
            crossing_measurement::usable(&percepts.marks.crossings, &self.params.crossings, &mut self.rejected);
        let lines_seen = !line_points.is_empty() || !crossings.is_empty();
        if !observations.is_empty() || lines_seen {
            self.trig.fit(self.particles.len());
            let trig = &mut self.trig;
            let mut fit = 1.0;
            if !observations.is_empty() {
                let params = &self.params.measurement;
                fit *= measurement_blocks::apply(&mut self.particles, &observations, &self.map, params, trig);
            }
            if !line_points.is_empty() {
                // The frame's fit for the sensor resetting: the product of the two means
                // stands in for the mean of the products.
                fit *=
                    line_measurement::apply(&mut self.particles, &line_points, &self.lines, &self.params.lines, trig);
            }
            if !crossings.is_empty() {
                let params = &self.params.crossings;
                fit *= crossing_measurement::apply(&mut self.particles, &crossings, &self.crossings, params);
            }
            normalise(&mut self.particles);
            let share = self.fit.update(fit, &self.params.reset);
            let count = self.particles.len();
            if resampling::effective_count(&self.particles) < count as f64 / 2.0 {
                resampling::resample(&mut self.particles, &mut self.spare, &mut self.rng);
            }
            let replace = (share * count as f64).round() as usize;
            if let Some(stride) = count.checked_div(replace) {
                self.resets.sensor += 1;
                for index in (0..count).step_by(stride.max(1)).take(replace) {
                    if let Some(pose) = draw(&observations, &self.map, &self.params.reset, &mut self.rng) {
                        self.particles[index] = Particle { pose, weight: 1.0 / count as f64 };
                    }
                }
                normalise(&mut self.particles);
            }
        }
        self.estimate = self.take_estimate();
        if let Some(e) = self.estimate.as_mut() {
            if !observations.is_empty() {
                let fit = |pose: MapPose| -> f64 {
                    let m = &self.params.measurement;
                    observations.iter().map(|o| measurement_update::likelihood(pose, o, &self.map, m)).product()
                };
                let ratio = (fit(e.pose.mirrored()) / fit(e.pose).max(f64::MIN_POSITIVE)).min(1.0);
                self.mirror_evidence += self.params.reset.fast_rate * (ratio - self.mirror_evidence);
            }
            if !observations.is_empty() || lines_seen {
                self.landmark_seen_at = Some(percepts.frame_time);
            }
            // A camera that sees no landmark for long (broken, covered): odometry alone is
            // not a pose to act on.
            let unseen = self.landmark_seen_at.map(|at| percepts.frame_time.since(at).as_secs_f64());
            if unseen.is_some_and(|s| s > self.params.estimate.unseen_lost_s) {
                e.certainty = PoseCertainty::Lost;
            }
            // The percepts cannot tell the estimate from its mirror, and nothing else did.
            if !self.half_known && self.mirror_evidence >= self.params.estimate.ambiguity_share {
                e.certainty = PoseCertainty::Ambiguous;
                e.mirror_share = e.mirror_share.max(self.mirror_evidence);
            }
        }
        self.estimate
    }

    /// Resets the set to these hypotheses (shares are normalised), each spread by the sigmas.
    pub fn reset_to(&mut self, hypotheses: &[Hypothesis], position_sigma: f64, heading_sigma: f64) {
        let total: f64 = hypotheses.iter().map(|h| h.share.max(0.0)).sum();
        if hypotheses.is_empty() || total <= 0.0 {
            self.fill_uniform();
            return;
        }
        let count = self.params.particles;
        self.particles.clear();
        let mut cumulative = 0.0;
        let mut index = 0;
        for k in 0..count {
            // Particle k goes to the hypothesis whose share interval holds its slot.
            let slot = (k as f64 + 0.5) / count as f64 * total;
            while index + 1 < hypotheses.len() && cumulative + hypotheses[index].share.max(0.0) < slot {
                cumulative += hypotheses[index].share.max(0.0);
                index += 1;
            }
            let pose = self.around(hypotheses[index].pose, position_sigma, heading_sigma);
            self.particles.push(Particle { pose, weight: 1.0 / count as f64 });
        }
        self.half_known = true;
        self.after_reset();
    }

    /// Replaces `share` of the particles by poses around `pose` (a likely place the percepts
    /// have to confirm).
    pub fn inject(&mut self, pose: MapPose, share: f64, position_sigma: f64, heading_sigma: f64) {
        let count = self.particles.len();
        let replace = (share.clamp(0.0, 1.0) * count as f64).round() as usize;
        let Some(stride) = count.checked_div(replace) else { return };
        for index in (0..count).step_by(stride.max(1)).take(replace) {
            let drawn = self.around(pose, position_sigma, heading_sigma);
            self.particles[index] = Particle { pose: drawn, weight: 1.0 / count as f64 };
        }
        normalise(&mut self.particles);
        self.after_reset();
    }

    /// Widens the set where it is (after a fall: the robot slid and turned while falling).
    pub fn spread(&mut self, position_sigma: f64, heading_sigma: f64) {
        for index in 0..self.particles.len() {
            let pose = self.around(self.particles[index].pose, position_sigma, heading_sigma);
            self.particles[index].pose = pose;
        }
        self.after_reset();
    }

    /// Scatters the set over the whole carpet (kidnapped: picked up and put down anywhere).
    pub fn scatter(&mut self) {
        self.fill_uniform();
    }
}
