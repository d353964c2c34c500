//! The offensive ↔ defensive variant (R-STR-9, seed §3.2.4): robots A and B both start as
//! striker; as soon as A reaches the ball, B's strategy notices (A's near-ball behavior id,
//! R-STR-5) and switches B from Striker to the goalkeeper role, so A attacks undisturbed while
//! B defends the goal. With a third robot the roles go out in order of arrival: the first at the
//! ball keeps Striker, the one furthest behind falls back to defend the goal (once), any other
//! plays Wing beside the striker.
//!
//! The defender leaves the goal only when the team needs a striker: the striker is down or gone
//! (R-STR-3) and no wing can take over. It is a field player (nobody is marked `goal_keeper`
//! in this variant: the goalkeeper subtree of R-STR-8 does not apply).

use super::params::StrategyParams;
use super::rules::{beaten_at_ball, current_role, progress_to_ball, striker_ahead, Memory};
use super::team_view::{Player, TeamView};
use crate::clock::Timestamp;
use crate::vocabulary::ids::{BehaviorId, RoleId};

/// The goalkeeper-like defence of this variant.
pub const DEFENCE: RoleId = RoleId::Goalkeeper;

fn able(p: &Player) -> bool {
    !p.is_down()
}

fn other_with(view: &TeamView, role: RoleId) -> bool {
    view.others().any(|p| p.has_role(role))
}

fn able_striker_among_others(view: &TeamView) -> bool {
    view.others().any(|p| able(p) && p.has_role(RoleId::Striker))
}

/// The robot that takes over when no able striker is left: the best-placed wing, else the
/// defender (ties to the higher number).
fn successor(view: &TeamView) -> Option<u8> {
    let placed = |p: &Player| match p.behavior {
        Some(id) if id.is_near_ball() => 3,
        Some(BehaviorId::SupportLeft | BehaviorId::SupportRight | BehaviorId::SupportLr | BehaviorId::GoToBall) => 2,
        _ => 1,
    };
    let candidates = |role: RoleId| {
        view.players
            .iter()
            .filter(move |p| able(p) && p.has_role(role))
            .max_by_key(|p| (placed(p), p.robot))
            .map(|p| p.robot)
    };
    candidates(RoleId::Wing).or_else(|| candidates(DEFENCE))
}

/// A striker beaten to the ball: it falls back to defend the goal unless another robot
/// defends already or another beaten striker is further behind (that one falls back).
fn after_losing(view: &TeamView) -> RoleId {
    let me = view.own();
    let mine = (progress_to_ball(me.behavior), me.robot);
    let further_behind = view.others().any(|p| {
        able(p) && p.has_role(RoleId::Striker) && !p.near_ball() && (progress_to_ball(p.behavior), p.robot) < mine
    });
    if other_with(view, DEFENCE) || further_behind {
        RoleId::Wing
    } else {
        DEFENCE
    }
}

/// This robot's role in PLAYING, as an ordered override chain (first match wins).
pub fn decide(view: &TeamView, memory: &Memory, now: Timestamp, params: &StrategyParams) -> RoleId {
    let me = view.own();
    let current = current_role(view);
    // 1. R-STR-4: no new role while down or standing up.
    if me.is_down() {
        return current;
    }
    let striker_left = able_striker_among_others(view);
    let successor_is_me = successor(view) == Some(me.robot);
    let someone_at_ball = view.others().any(|p| able(p) && p.has_role(RoleId::Striker) && p.near_ball());
    match current {
        // 2. Back up after a teammate replaced it: the striker gives way.
        RoleId::Striker if memory.replaced_while_down && striker_ahead(view) => after_losing(view),
        // 3. R-STR-9: another robot reached the ball first (ties: the higher number keeps it).
        RoleId::Striker if beaten_at_ball(view) && memory.held(now, params) => after_losing(view),
        // 4. Several strikers for the collapse time, nobody at the ball: the ones behind give way.
        RoleId::Striker if params.striker_collapse && memory.collapse_due(now, params) && striker_ahead(view) => {
            after_losing(view)
        }
        RoleId::Striker => RoleId::Striker,
        // 5. R-STR-3: no able striker: the best-placed wing (else the defender) takes over at
        //    once, everybody after the successor grace time.
        RoleId::Wing | DEFENCE if !striker_left && (successor_is_me || memory.successor_overdue(now, params)) => {
            RoleId::Striker
        }
        // 6. The defence once: of two defenders the lower number moves up as wing; a wing falls
        //    back when the striker is at the ball and nobody defends (the lowest-numbered wing).
        DEFENCE if memory.held(now, params) && view.others().any(|p| p.has_role(DEFENCE) && p.robot > me.robot) => {
            RoleId::Wing
        }
        RoleId::Wing
            if someone_at_ball
                && !other_with(view, DEFENCE)
                && memory.held(now, params)
                && !view.others().any(|p| able(p) && p.has_role(RoleId::Wing) && p.robot < me.robot) =>
        {
            DEFENCE
        }
        RoleId::Wing | DEFENCE => current,
        // 7. Coming into play: all start as striker (the thesis' example); a robot returning to a
        //    game that has a striker defends if nobody does, else plays wing.
        _ if memory.returning && striker_left => {
            if other_with(view, DEFENCE) {
                RoleId::Wing
            } else {
                DEFENCE
            }
        }
        _ => RoleId::Striker,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> StrategyParams {
        StrategyParams { min_role_hold_s: 4.0, ..StrategyParams::fallback() }
    }

    fn at(seconds: u64) -> Timestamp {
        Timestamp::from_millis(seconds * 1000)
    }

    fn player(robot: u8, role: RoleId, behavior: BehaviorId) -> Player {
        Player { robot, role: Some(role), behavior: Some(behavior), fallen: false }
    }

    fn settled() -> Memory {
        Memory { role_since: at(0), last_near_ball: at(100), ..Memory::default() }
    }

    fn everybody(team: &[Player], memory: &Memory) -> Vec<RoleId> {
        team.iter().map(|me| decide(&TeamView::new(*me, team.iter().copied()), memory, at(100), &params())).collect()
    }

    #[test]
    fn b_falls_back_to_defend_the_goal_when_a_reaches_the_ball() {
        let a = player(1, RoleId::Striker, BehaviorId::GoBehindBall);
        let b = player(2, RoleId::Striker, BehaviorId::GoToBall);
        assert_eq!(everybody(&[a, b], &settled()), vec![RoleId::Striker, DEFENCE]);
        // Neither at the ball yet: both stay strikers.
        let a = player(1, RoleId::Striker, BehaviorId::GoToBall);
        assert_eq!(everybody(&[a, b], &settled()), vec![RoleId::Striker, RoleId::Striker]);
    }

    #[test]
    fn with_three_the_one_furthest_behind_defends_the_other_plays_wing() {
        let team = [
            player(1, RoleId::Striker, BehaviorId::GoToBall),
            player(2, RoleId::Striker, BehaviorId::Kick),
            player(3, RoleId::Striker, BehaviorId::SearchBall),
        ];
        assert_eq!(everybody(&team, &settled()), vec![RoleId::Wing, RoleId::Striker, DEFENCE]);
        // A defender already there: the other beaten striker plays wing.
        let team = [team[0], team[1], player(3, DEFENCE, BehaviorId::DefendGoal)];
        assert_eq!(everybody(&team, &settled()), vec![RoleId::Wing, RoleId::Striker, DEFENCE]);
    }

    #[test]
    fn the_defender_comes_out_only_when_no_wing_can_take_over() {
        let down = Player { fallen: true, ..player(1, RoleId::Striker, BehaviorId::StandUp) };
        let team = [down, player(2, RoleId::Wing, BehaviorId::SupportLeft), player(3, DEFENCE, BehaviorId::DefendGoal)];
        assert_eq!(everybody(&team, &settled()), vec![RoleId::Striker, RoleId::Striker, DEFENCE]);
        let team = [down, player(3, DEFENCE, BehaviorId::DefendGoal)];
        assert_eq!(everybody(&team, &settled()), vec![RoleId::Striker, RoleId::Striker]);
    }

    #[test]
    fn the_defence_is_given_once() {
        let team = [
            player(1, DEFENCE, BehaviorId::DefendGoal),
            player(2, RoleId::Striker, BehaviorId::Dribble),
            player(3, DEFENCE, BehaviorId::DefendGoal),
        ];
        assert_eq!(everybody(&team, &settled()), vec![RoleId::Wing, RoleId::Striker, DEFENCE]);
        // Nobody defends while the striker is at the ball: the lower-numbered wing falls back.
        let team = [
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            player(2, RoleId::Striker, BehaviorId::Dribble),
            player(3, RoleId::Wing, BehaviorId::SupportRight),
        ];
        assert_eq!(everybody(&team, &settled()), vec![DEFENCE, RoleId::Striker, RoleId::Wing]);
    }
}
