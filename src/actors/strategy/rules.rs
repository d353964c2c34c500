//! The rule pieces both role-exchange strategies share, and each robot's strategy memory.
//!
//! Every rule reads only the [`TeamView`] — behavior and role ids, fallen flags — and robot
//! numbers, so every robot that sees the same team state takes the same decision without
//! extra messages (distributed mode, seed §4.4).

use std::time::Duration;

use super::params::{Racers, StrategyParams};
use super::team_view::{Player, TeamView};
use crate::actors::role::params::by_robot_number;
use crate::clock::Timestamp;
use crate::vocabulary::ids::{BehaviorId, RoleId};
use crate::world::FieldPosition;

/// What one robot's strategy remembers between evaluations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Memory {
    /// When this robot got its current role.
    pub role_since: Timestamp,
    /// When a field player last showed a near-ball id (or play started).
    pub last_near_ball: Timestamp,
    /// When this robot last saw two or more able strikers (a race): the next race is due only
    /// a race timeout after it, not as soon as the last one has collapsed.
    pub last_race: Timestamp,
    /// This robot comes back into a game in progress (after a penalty, or its strategy was
    /// started during play) rather than starting with everybody at the kick-off.
    pub returning: bool,
    /// This robot was a striker, fell, and a teammate took over while it was down: once up
    /// again it gives way to that teammate instead of making a second striker.
    pub replaced_while_down: bool,
    /// Since when no able striker is on the field (as this robot sees it).
    pub striker_missing_since: Option<Timestamp>,
    /// At this kick-off, the field player placed nearest the ball ([`kick_off_striker`]): it is
    /// the striker at once and the others start as wings, instead of a race of all. Kept until
    /// the team view shows that robot in a playing role (its first packets of the half still
    /// show Inactive), so nobody takes it for a missing striker meanwhile.
    pub kick_off_striker: Option<u8>,
    /// Since when this robot, an able striker, has seen another able striker (as this robot
    /// sees it): after `striker_collapse_s` the one further behind gives way ([`striker_ahead`]).
    pub crowded_since: Option<Timestamp>,
}

impl Memory {
    /// The current role has been held for the minimum hold time (hysteresis).
    pub fn held(&self, now: Timestamp, params: &StrategyParams) -> bool {
        now.since(self.role_since) >= Duration::from_secs_f64(params.min_role_hold_s)
    }

    /// Nobody has been near the ball for the race timeout (counted from this robot's own last
    /// role change and from the last race too, so a robot that just became wing does not race
    /// at once, and the wings do not race one after the other).
    pub fn race_due(&self, now: Timestamp, params: &StrategyParams) -> bool {
        let since = self.last_near_ball.max(self.role_since).max(self.last_race);
        now.since(since) >= Duration::from_secs_f64(params.race_timeout_s)
    }

    /// This striker has shared the field with another able striker for the collapse time.
    pub fn collapse_due(&self, now: Timestamp, params: &StrategyParams) -> bool {
        self.crowded_since.is_some_and(|since| now.since(since) >= Duration::from_secs_f64(params.striker_collapse_s))
    }

    /// No able striker for the successor grace time: every wing takes over, not only the
    /// chosen successor (in case the robots' views disagree on who that is).
    pub fn successor_overdue(&self, now: Timestamp, params: &StrategyParams) -> bool {
        self.striker_missing_since
            .is_some_and(|since| now.since(since) >= Duration::from_secs_f64(params.successor_grace_s))
    }
}

/// The role this robot runs now (none yet counts as Inactive).
pub fn current_role(view: &TeamView) -> RoleId {
    view.own().role.unwrap_or(RoleId::Inactive)
}

fn able_field(p: &Player) -> bool {
    p.field_player() && !p.is_down()
}

/// Another able field player is a striker at the ball ahead of this robot: this robot is
/// not near the ball, or both are and the other has the higher robot number (R-STR-6/7).
pub fn beaten_at_ball(view: &TeamView) -> bool {
    let me = view.own();
    view.others()
        .filter(|p| able_field(p) && p.has_role(RoleId::Striker) && p.near_ball())
        .any(|p| !me.near_ball() || p.robot > me.robot)
}

/// Another able field striker is further on its way to the ball than this robot (by
/// behavior id; equal: the higher number). A striker that was replaced while down, or that has
/// shared the field with other strikers for the collapse time, gives way only to such a one,
/// so two strikers can never both give way to each other.
pub fn striker_ahead(view: &TeamView) -> bool {
    let me = view.own();
    let mine = (progress_to_ball(me.behavior), me.robot);
    view.others()
        .filter(|p| able_field(p) && p.has_role(RoleId::Striker))
        .any(|p| (progress_to_ball(p.behavior), p.robot) > mine)
}

/// The race is due and nobody is near the ball now: this wing (or supporter) races the striker —
/// every one of them (`racers = "all_wings"`, the thesis: "both wings become strikers"), or
/// only the best placed, one racer at a time (`"best_placed"`).
pub fn may_race(view: &TeamView, successor_is_me: bool, params: &StrategyParams) -> bool {
    !view.anyone_near_ball()
        && match params.racers {
            Racers::AllWings => true,
            Racers::BestPlaced => successor_is_me && able_strikers_among_others(view) <= 1,
        }
}

/// Some other field player can carry the attack: a striker that is not down (R-STR-3).
pub fn able_striker_among_others(view: &TeamView) -> bool {
    view.others().any(|p| able_field(p) && p.has_role(RoleId::Striker))
}

/// How many other field players are strikers and not down.
pub fn able_strikers_among_others(view: &TeamView) -> usize {
    view.others().filter(|p| able_field(p) && p.has_role(RoleId::Striker)).count()
}

/// Some other field player carries the attack or is about to: an able striker, or the kick-off
/// striker of this half that has not yet announced its role ([`kick_off_taken_by_other`]).
pub fn striker_present_among_others(view: &TeamView, memory: &Memory) -> bool {
    able_striker_among_others(view) || kick_off_taken_by_other(view, memory)
}

/// The kick-off striker remembered in `memory` has shown up in the view with a role the
/// strategy chose (or is gone from it): the memory has served its purpose.
pub fn kick_off_striker_settled(view: &TeamView, memory: &Memory) -> bool {
    memory.kick_off_striker.is_some_and(|striker| {
        !view.players.iter().any(|p| {
            p.robot == striker
                && able_field(p)
                && matches!(p.role, None | Some(RoleId::Inactive | RoleId::KickOffPosition))
        })
    })
}

/// Another field player holds `role` (down or not: a fallen player keeps its role, R-STR-4).
pub fn held_by_other(view: &TeamView, role: RoleId) -> bool {
    view.others().any(|p| p.field_player() && p.has_role(role))
}

/// The field player whose kick-off position (`positions`, by robot number) lies nearest the
/// ball on the centre spot; ties to the higher number. Every robot computes it from the same
/// table and team view, so all agree without extra messages.
pub fn kick_off_striker(view: &TeamView, positions: &[FieldPosition]) -> Option<u8> {
    let millimetres = |robot: u8| {
        let position = by_robot_number(positions, robot);
        (position.x.hypot(position.y) * 1000.0).round() as i64
    };
    view.players
        .iter()
        .filter(|p| able_field(p))
        .min_by_key(|p| (millimetres(p.robot), std::cmp::Reverse(p.robot)))
        .map(|p| p.robot)
}

/// Coming into play at a kick-off, another robot is the kick-off striker and can play it (not
/// down, not already settled as a wing or supporter): this robot starts as a wing.
pub fn kick_off_taken_by_other(view: &TeamView, memory: &Memory) -> bool {
    let me = view.own();
    memory.kick_off_striker.is_some_and(|striker| {
        striker != me.robot
            && view.others().any(|p| {
                p.robot == striker
                    && able_field(p)
                    && !matches!(p.role, Some(RoleId::Wing | RoleId::Supporter | RoleId::Benched))
            })
    })
}

/// The wing (or supporter) that takes over when the striker is down or gone: the one best
/// placed by its behavior id (beside the ball, looking for it, anything else), ties to the
/// higher number.
pub fn successor(view: &TeamView) -> Option<u8> {
    let placed = |behavior: Option<BehaviorId>| match behavior {
        Some(id) if id.is_near_ball() => 4,
        Some(BehaviorId::SupportLeft | BehaviorId::SupportRight | BehaviorId::SupportFront) => 3,
        Some(BehaviorId::SupportLr | BehaviorId::GoToBall | BehaviorId::GoToPosition) => 2,
        Some(BehaviorId::FindBall | BehaviorId::SearchBall) => 1,
        _ => 0,
    };
    view.players
        .iter()
        .filter(|p| able_field(p) && (p.has_role(RoleId::Wing) || p.has_role(RoleId::Supporter)))
        .max_by_key(|p| (placed(p.behavior), p.robot))
        .map(|p| p.robot)
}

/// How far a striker has got on its way to the ball, from its behavior id ("order of
/// arrival", R-STR-7): at the ball, going to it, looking for it, anything else.
pub fn progress_to_ball(behavior: Option<BehaviorId>) -> u8 {
    match behavior {
        Some(id) if id.is_near_ball() => 3,
        Some(BehaviorId::GoToBall) => 2,
        Some(BehaviorId::FindBall | BehaviorId::SearchBall) => 1,
        _ => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn player(robot: u8, role: RoleId, behavior: BehaviorId) -> Player {
        Player { robot, role: Some(role), behavior: Some(behavior), fallen: false }
    }

    #[test]
    fn beaten_by_a_striker_at_the_ball_ties_to_the_higher_number() {
        let near = |robot| player(robot, RoleId::Striker, BehaviorId::GoBehindBall);
        let going = |robot| player(robot, RoleId::Striker, BehaviorId::GoToBall);
        assert!(beaten_at_ball(&TeamView::new(going(3), [near(1)])));
        assert!(!beaten_at_ball(&TeamView::new(near(3), [near(1)])));
        assert!(beaten_at_ball(&TeamView::new(near(1), [near(3)])));
        // A wing at the ball, or a fallen striker, beats nobody.
        assert!(!beaten_at_ball(&TeamView::new(going(1), [player(2, RoleId::Wing, BehaviorId::Kick)])));
        let fallen = Player { fallen: true, ..near(2) };
        assert!(!beaten_at_ball(&TeamView::new(going(1), [fallen])));
    }

    #[test]
    fn timers() {
        let params = StrategyParams {
            race_timeout_s: 10.0,
            min_role_hold_s: 4.0,
            successor_grace_s: 1.0,
            kick_off_striker_from_table: false,
            striker_collapse_s: 2.0,
            ..StrategyParams::fallback()
        };
        let at = |s: u64| Timestamp::from_millis(s * 1000);
        let memory = Memory { role_since: at(5), last_near_ball: at(2), ..Memory::default() };
        assert!(!memory.held(at(8), &params));
        assert!(memory.held(at(9), &params));
        assert!(!memory.race_due(at(14), &params));
        assert!(memory.race_due(at(15), &params));
        let missing = Memory { striker_missing_since: Some(at(20)), ..memory };
        assert!(!missing.successor_overdue(at(20), &params));
        assert!(missing.successor_overdue(at(21), &params));
        assert!(!memory.successor_overdue(at(100), &params));
        let crowded = Memory { crowded_since: Some(at(30)), ..memory };
        assert!(!crowded.collapse_due(at(31), &params));
        assert!(crowded.collapse_due(at(32), &params));
        assert!(!memory.collapse_due(at(100), &params));
    }

    #[test]
    fn the_successor_is_the_best_placed_able_wing_ties_to_the_higher_number() {
        let view = TeamView::new(
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            [player(2, RoleId::Striker, BehaviorId::StandUp), player(3, RoleId::Wing, BehaviorId::SearchBall)],
        );
        assert_eq!(successor(&view), Some(1));
        let view = TeamView::new(
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            [player(3, RoleId::Wing, BehaviorId::SupportRight)],
        );
        assert_eq!(successor(&view), Some(3));
        let fallen = Player { fallen: true, ..player(3, RoleId::Wing, BehaviorId::SupportRight) };
        assert_eq!(successor(&TeamView::new(player(1, RoleId::Striker, BehaviorId::Kick), [fallen])), None);
    }
}
