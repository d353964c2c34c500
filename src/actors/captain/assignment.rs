//! The captain's role assignment for the whole team (R-EXT-1), a pure function that keeps the
//! strategy rules: at least one able striker (R-STR-3), no new role for a fallen robot until its
//! StandUp succeeded (R-STR-4), the goalkeeper fixed (R-ROLE-4, R-STR-8), ties to the higher
//! robot number (R-STR-6/7).
//!
//! Instead of the order of arrival by behavior ids, the captain ranks the able field players by
//! a **time-to-reach-the-ball** estimate:
//!
//! `eta = path length / walk speed + |turn| / turn speed (+ fallen penalty) (+ ball-not-seen penalty)`
//!
//! where the path is measured from the robot's own fresh sighting (body frame, R-BEH-11: near
//! objects by direct sight), else from its pose to the team ball, else it is unknown
//! (`no_position_penalty_s`). Against oscillation (R-ARCH-9) the current striker's estimate gets
//! `striker_bonus_s` off, a current wing `keep_bonus_s`.
//!
//! | # | robot | role |
//! |---|---|---|
//! | 1 | penalised or benched | no order (its own strategy: Inactive / Benched) |
//! | 2 | marked goalkeeper, keeper subtree on | Goalkeeper |
//! | 3 | down (lying or standing up) | unchanged (R-STR-4) |
//! | 4 | able field player with the best estimate | Striker |
//! | 5 | the other able field players | two wings: Wing; wing + supporter: the best Wing, the next Supporter, any more Wing |

use std::time::Duration;

use super::params::AssignmentParams;
use crate::actors::paths::identification::{BehaviorId, RoleId};
use crate::net::packet::MAX_ROBOTS;
use crate::world::{BodyPosition, FieldPosition, Pose};

/// The two role-exchange strategies the captain plans for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Formation {
    /// R-STR-6.
    StrikerTwoWings,
    /// R-STR-7.
    StrikerWingSupporter,
}

/// One robot as the captain sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Member {
    pub robot: u8,
    /// The role it runs now (from its ids).
    pub role: Option<RoleId>,
    pub behavior: Option<BehaviorId>,
    pub fallen: bool,
    pub penalised: bool,
    pub benched: bool,
    /// Marked goalkeeper before kick-off.
    pub keeper: bool,
    pub pose: Option<Pose>,
    /// Its own ball sighting in its body frame, and how old it is.
    pub ball_body: Option<BodyPosition>,
    pub ball_age: Option<Duration>,
}

impl Member {
    /// Lying, or standing up: R-STR-4.
    pub fn is_down(&self) -> bool {
        self.fallen || self.behavior == Some(BehaviorId::StandUp)
    }

    fn sees_ball(&self, params: &AssignmentParams) -> bool {
        self.ball_body.is_some() && self.ball_age.is_some_and(|age| age.as_secs_f64() <= params.ball_seen_max_age_s)
    }
}

/// The team as the captain sees it.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub members: Vec<Member>,
    /// The team's best ball estimate in the field frame.
    pub ball: Option<FieldPosition>,
    pub goalkeeper_subtree: bool,
}

/// Time to reach the ball (seconds), before hysteresis.
pub fn time_to_ball(member: &Member, ball: Option<FieldPosition>, params: &AssignmentParams) -> f64 {
    let walk = |distance: f64, turn: f64| distance / params.walk_speed_mps + turn.abs() / params.turn_speed_radps;
    let mut eta = match (member.ball_body.filter(|_| member.sees_ball(params)), member.pose, ball) {
        (Some(relative), _, _) => walk(relative.distance(), relative.angle()),
        (None, Some(pose), Some(ball)) => {
            let relative = pose.to_body(ball);
            walk(relative.distance(), relative.angle())
        }
        _ => params.no_position_penalty_s,
    };
    if member.is_down() {
        eta += params.fallen_penalty_s;
    }
    if !member.sees_ball(params) {
        eta += params.ball_not_seen_penalty_s;
    }
    eta
}

/// The best of `candidates` by `score` (lower wins), ties to the higher robot number.
fn best<'a>(candidates: impl Iterator<Item = &'a Member>, score: impl Fn(&Member) -> f64) -> Option<u8> {
    candidates
        .map(|m| (score(m), m.robot))
        .min_by(|(a, ra), (b, rb)| a.total_cmp(b).then(rb.cmp(ra)))
        .map(|(_, robot)| robot)
}

/// The role of every robot, at index `number - 1` (None: no order).
pub fn assign(snapshot: &Snapshot, formation: Formation, params: &AssignmentParams) -> [Option<RoleId>; MAX_ROBOTS] {
    let mut roles = [None; MAX_ROBOTS];
    let mut set = |robot: u8, role: Option<RoleId>| {
        if let Some(slot) = usize::from(robot).checked_sub(1).and_then(|i| roles.get_mut(i)) {
            *slot = role;
        }
    };
    let mut able: Vec<&Member> = Vec::new();
    for member in &snapshot.members {
        match member {
            // 1. Out of play: its own strategy decides.
            m if m.penalised || m.benched => set(m.robot, None),
            // 2. R-ROLE-4 / R-STR-8.
            m if snapshot.goalkeeper_subtree && m.keeper => set(m.robot, Some(RoleId::Goalkeeper)),
            // 3. R-STR-4: a robot that is down keeps its role.
            m if m.is_down() => set(m.robot, m.role),
            m => able.push(m),
        }
    }
    let eta = |m: &Member| time_to_ball(m, snapshot.ball, params);
    // 4. The striker: the best estimate, the current striker with its bonus (R-STR-3: there
    //    is one whenever an able field player exists).
    let striker = best(able.iter().copied(), |m| {
        eta(m) - if m.role == Some(RoleId::Striker) { params.striker_bonus_s } else { 0.0 }
    });
    let Some(striker) = striker else { return roles };
    set(striker, Some(RoleId::Striker));
    let rest: Vec<&Member> = able.into_iter().filter(|m| m.robot != striker).collect();
    // 5. The others.
    match formation {
        Formation::StrikerTwoWings => rest.iter().for_each(|m| set(m.robot, Some(RoleId::Wing))),
        Formation::StrikerWingSupporter => {
            let wing = best(rest.iter().copied(), |m| {
                eta(m) - if m.role == Some(RoleId::Wing) { params.keep_bonus_s } else { 0.0 }
            });
            let supporter = best(rest.iter().copied().filter(|m| Some(m.robot) != wing), |m| {
                eta(m) - if m.role == Some(RoleId::Supporter) { params.keep_bonus_s } else { 0.0 }
            });
            for m in &rest {
                let role = if Some(m.robot) == supporter { RoleId::Supporter } else { RoleId::Wing };
                set(m.robot, Some(role));
            }
        }
    }
    roles
}
