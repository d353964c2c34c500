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
//! (`no_position_penalty_s`).
//!
//! Against oscillation (R-ARCH-9) the assignment holds on to the *current* roles: the roles the
//! team's plans gave (`Member::planned`, from [`super::memory::PlanMemory`]; the robots' own ids
//! lag a plan), else the roles the robots run. A current striker at the ball (a near-ball
//! behavior id, R-STR-5) keeps the role; a robot given its role less than `min_hold_s` ago keeps
//! it; otherwise the current striker's estimate gets `striker_bonus_s` off, a current wing or
//! supporter `keep_bonus_s`.
//!
//! | # | robot | role |
//! |---|---|---|
//! | 1 | penalised or benched | no order (its own strategy: Inactive / Benched) |
//! | 2 | marked goalkeeper, keeper subtree on | Goalkeeper |
//! | 3 | down (lying or standing up) | unchanged (R-STR-4) |
//! | 4a | able current striker at the ball (go-behind-ball, dribble, kick) | Striker |
//! | 4b | else an able current striker given the role less than `min_hold_s` ago | Striker |
//! | 4c | else the able field player with the best estimate (current striker: − `striker_bonus_s`) | Striker |
//! | 5 | the other able field players | two wings: Wing; wing + supporter: Wing and Supporter once each — one holding it (< `min_hold_s`) keeps it, else the best estimate (current holder: − `keep_bonus_s`) — any more Wing |
//!
//! Ties (4a–5) go to the higher robot number.

use std::time::Duration;

use super::params::AssignmentParams;
use crate::net::packet::MAX_ROBOTS;
use crate::vocabulary::ids::{BehaviorId, RoleId};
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
    /// The role the team's plans give it and for how long ([`super::memory::PlanMemory`]);
    /// None: no plan named it (yet).
    pub planned: Option<(RoleId, Duration)>,
}

impl Member {
    /// Lying, or standing up: R-STR-4.
    pub fn is_down(&self) -> bool {
        self.fallen || self.behavior == Some(BehaviorId::StandUp)
    }

    /// The role the hysteresis holds on to: the plans' role, else the one it runs.
    pub fn current(&self) -> Option<RoleId> {
        self.planned.map(|(role, _)| role).or(self.role)
    }

    /// It was given `role` less than `min_hold_s` ago.
    fn holds(&self, role: RoleId, params: &AssignmentParams) -> bool {
        self.planned.is_some_and(|(planned, held)| planned == role && held.as_secs_f64() < params.min_hold_s)
    }

    /// At the ball by its behavior id (R-STR-5: go-behind-ball, dribble, kick).
    fn near_ball(&self) -> bool {
        matches!(
            self.behavior,
            Some(BehaviorId::GoBehindBall | BehaviorId::Dribble | BehaviorId::OrthoDribble | BehaviorId::Kick)
        )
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
    let is_striker = |m: &&Member| m.current() == Some(RoleId::Striker);
    // 4. The striker (R-STR-3: there is one whenever an able field player exists).
    let striker = best(able.iter().copied().filter(is_striker).filter(|m| m.near_ball()), eta)
        .or_else(|| best(able.iter().copied().filter(|m| m.holds(RoleId::Striker, params)), eta))
        .or_else(|| best(able.iter().copied(), |m| eta(m) - if is_striker(&m) { params.striker_bonus_s } else { 0.0 }));
    let Some(striker) = striker else { return roles };
    set(striker, Some(RoleId::Striker));
    let rest: Vec<&Member> = able.into_iter().filter(|m| m.robot != striker).collect();
    // 5. The others.
    match formation {
        Formation::StrikerTwoWings => rest.iter().for_each(|m| set(m.robot, Some(RoleId::Wing))),
        Formation::StrikerWingSupporter => {
            // Held first, else the best estimate with the bonus of the current holder.
            let once = |role: RoleId, taken: Option<u8>| {
                let free = || rest.iter().copied().filter(move |m| Some(m.robot) != taken);
                best(free().filter(|m| m.holds(role, params)), eta).or_else(|| {
                    best(free(), |m| eta(m) - if m.current() == Some(role) { params.keep_bonus_s } else { 0.0 })
                })
            };
            let wing = once(RoleId::Wing, None);
            let supporter = once(RoleId::Supporter, wing);
            for m in &rest {
                let role = if Some(m.robot) == supporter { RoleId::Supporter } else { RoleId::Wing };
                set(m.robot, Some(role));
            }
        }
    }
    roles
}
