//! Which stand-up motion the robot plays, seen from the servo side alone: the emulator knows no
//! command, only the goals and positions on its chain. A stand-up is recognised by its first
//! step (every servo of the motion commanded to that step's pose: a pose only this motion
//! holds) followed by its last step reached (the servos there).

use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::motion::{BodyLayout, Motion, MotionLibrary};
use crate::vocabulary::body::StaticMotion;

/// A commanded or present angle counts as a step's when this close (radians): the goals are the
/// step's exactly, up to position rounding; the present positions stop on them.
const MATCH_TOLERANCE: f64 = 0.05;

/// One stand-up motion's signature: its first and last poses, as (servo index, bus id, angle).
#[derive(Debug, Clone)]
struct Signature {
    motion: StaticMotion,
    first: Vec<(usize, u8, f64)>,
    last: Vec<(usize, u8, f64)>,
    /// The first step was commanded since the last reset.
    begun: bool,
}

/// Watches the chain for the two stand-up motions.
#[derive(Debug, Clone)]
pub struct StandUpWatch {
    layout: BodyLayout,
    signatures: Vec<Signature>,
}

fn pose(motion: &Motion, step: Option<&crate::hw::motion::MotionStep>, layout: &BodyLayout) -> Vec<(usize, u8, f64)> {
    let Some(step) = step else { return Vec::new() };
    motion
        .servos
        .iter()
        .zip(&step.positions)
        .filter_map(|(&servo, &angle)| layout.ids.get(servo).map(|&id| (servo, id, angle)))
        .collect()
}

impl StandUpWatch {
    pub fn new(layout: BodyLayout, motions: &MotionLibrary) -> StandUpWatch {
        let signatures = [StaticMotion::StandUpFromProne, StaticMotion::StandUpFromSupine]
            .into_iter()
            .filter_map(|kind| {
                let motion = motions.get(kind)?;
                Some(Signature {
                    motion: kind,
                    first: pose(motion, motion.steps.first(), &layout),
                    last: pose(motion, motion.steps.last(), &layout),
                    begun: false,
                })
            })
            .collect();
        StandUpWatch { layout, signatures }
    }

    /// Forgets motions begun (the body fell again, or stood up).
    pub fn reset(&mut self) {
        for signature in &mut self.signatures {
            signature.begun = false;
        }
    }

    /// One look at the chain: the stand-up motion that has just reached its last pose, if any.
    pub fn observe(&mut self, chain: &EmulatedChain) -> Option<StaticMotion> {
        let layout = &self.layout;
        let matches = |pose: &[(usize, u8, f64)], goal: bool| {
            !pose.is_empty()
                && pose.iter().all(|&(servo, id, angle)| {
                    chain.servo(id).is_some_and(|s| {
                        let position = if goal { s.goal_position() } else { s.present_position() };
                        (layout.angle_of(servo, position, 0.0) - angle).abs() <= MATCH_TOLERANCE
                    })
                })
        };
        let mut finished = None;
        for signature in &mut self.signatures {
            if matches(&signature.first, true) {
                signature.begun = true;
            } else if signature.begun && matches(&signature.last, false) {
                signature.begun = false;
                finished = Some(signature.motion);
            }
        }
        finished
    }
}
