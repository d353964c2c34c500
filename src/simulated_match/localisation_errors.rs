//! The self-localisation measured against the truth in a simulated match: every camera period,
//! each 2009 robot on the field and standing is compared — the pose it believes (its world
//! model's) against where its body is (the world's ground truth, in the robot's team frame).
//! Only the measurement reads the truth; the robots never do.

use serde::Serialize;

use super::play::{play_watched, MatchOutcome, MatchSetup};
use crate::sim::field::TeamEnd;
use crate::sim::run::Flow;
use crate::vocabulary::robot::Generation;
use crate::world::geometry::normalize_angle;

/// One comparison: the position and heading error (None: the robot published no pose).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PoseSample {
    pub time_s: f64,
    /// World index of the robot.
    pub robot: usize,
    pub error: Option<(f64, f64)>,
}

/// All samples of a match and its outcome.
pub struct Measured {
    pub samples: Vec<PoseSample>,
    pub outcome: MatchOutcome,
    /// The period between samples (seconds): the 2009 camera period.
    pub period_s: f64,
}

/// Plays `setup` and samples every robot's pose error once per 2009 camera period.
pub fn measure(setup: &MatchSetup) -> anyhow::Result<Measured> {
    let samples = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
    let fps = setup.sim.perception.gen2009.fps;
    let period_ms = (1000.0 / fps).round().max(1.0) as u64;
    let sink = samples.clone();
    let outcome = play_watched(
        setup,
        Box::new(move |_, _, views| {
            let views = views.to_vec();
            let mut next_ms = period_ms;
            Ok(Box::new(move |world: &mut crate::sim::world::World| {
                let now_ms = world.ticks * world.tick_ms();
                if now_ms >= next_ms {
                    next_ms += period_ms;
                    for (index, robot) in world.robots.iter().enumerate() {
                        let on_field = !robot.removed && robot.powered && robot.body.standing();
                        if robot.identity.generation != Generation::Gen2009 || !on_field {
                            continue;
                        }
                        let Some(view) = views.get(index) else { continue };
                        // Compared on the field itself: the believed pose is in the team frame
                        // of the goal the robot believes it attacks (the GameController's last
                        // word, a packet behind the referee at half time).
                        let (believed, attacks) = {
                            let model = view.read();
                            (model.own_pose(), model.game.opponent_goal)
                        };
                        let truth = robot.body.pose;
                        let error = believed.map(|b| {
                            let b = TeamEnd { attacks }.pose_to_absolute(b);
                            (b.position.distance(truth.position), normalize_angle(b.heading - truth.heading).abs())
                        });
                        sink.borrow_mut().push(PoseSample { time_s: now_ms as f64 / 1000.0, robot: index, error });
                    }
                }
                Flow::Continue
            }))
        }),
    )?;
    let samples = samples.borrow().clone();
    Ok(Measured { samples, outcome, period_s: period_ms as f64 / 1000.0 })
}

/// The p-quantile (0..1) of `values` (nearest rank); 0 for none.
pub fn quantile(values: &mut [f64], p: f64) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    values.sort_by(f64::total_cmp);
    let rank = ((p * values.len() as f64).ceil() as usize).clamp(1, values.len());
    values[rank - 1]
}

/// The summary a person reads.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ErrorSummary {
    pub samples: usize,
    /// Share of samples without a published pose.
    pub unpublished_share: f64,
    pub position_p50_m: f64,
    pub position_p95_m: f64,
    pub heading_p50_rad: f64,
    pub heading_p95_rad: f64,
}

pub fn summarise(samples: &[PoseSample]) -> ErrorSummary {
    let errors: Vec<(f64, f64)> = samples.iter().filter_map(|s| s.error).collect();
    let mut position: Vec<f64> = errors.iter().map(|e| e.0).collect();
    let mut heading: Vec<f64> = errors.iter().map(|e| e.1).collect();
    ErrorSummary {
        samples: samples.len(),
        unpublished_share: if samples.is_empty() { 0.0 } else { 1.0 - errors.len() as f64 / samples.len() as f64 },
        position_p50_m: quantile(&mut position, 0.5),
        position_p95_m: quantile(&mut position, 0.95),
        heading_p50_rad: quantile(&mut heading, 0.5),
        heading_p95_rad: quantile(&mut heading, 0.95),
    }
}
