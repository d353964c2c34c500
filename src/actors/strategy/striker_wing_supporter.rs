//! Striker + wing + supporter (R-STR-7, seed §4.4.2, fig. 4.21): everybody starts as striker;
//! the roles go out with falling priority — striker, wing, supporter, each once — in order of
//! arrival at the ball, ties to the higher robot number; when the striker cannot continue
//! (down, gone, or nobody near the ball for `race_timeout_s`) all others become strikers.

use super::params::StrategyParams;
use super::rules::{
    able_striker_among_others, beaten_at_ball, current_role, held_by_other, progress_to_ball, striker_ahead, Memory,
};
use super::team_view::TeamView;
use crate::actors::paths::identification::RoleId;
use crate::clock::Timestamp;

/// The roles after Striker, in priority order.
const LESSER_ROLES: [RoleId; 2] = [RoleId::Wing, RoleId::Supporter];

/// This robot's role in PLAYING, as an ordered override chain (first match wins).
pub fn decide(view: &TeamView, memory: &Memory, now: Timestamp, params: &StrategyParams) -> RoleId {
    let me = view.own();
    let current = current_role(view);
    // 1. R-STR-4: no new role while down or standing up.
    if me.is_down() {
        return current;
    }
    match current {
        // 2. Back on its feet after the others took over, the striker takes the best free role.
        RoleId::Striker if memory.replaced_while_down && striker_ahead(view) => best_free_role(view),
        // 3. A striker beaten to the ball takes the best role still free, in order of arrival.
        RoleId::Striker if beaten_at_ball(view) && memory.held(now, params) => role_in_order_of_arrival(view),
        RoleId::Striker => RoleId::Striker,
        // 4. The striker cannot continue: all others become strikers (R-STR-3).
        RoleId::Wing | RoleId::Supporter if !able_striker_among_others(view) || memory.race_due(now, params) => {
            RoleId::Striker
        }
        // 5. Each role once: of two robots with the same role the lower number moves to the
        //    other one if it is free (the higher number stays, so this cannot ping-pong).
        RoleId::Wing | RoleId::Supporter if memory.held(now, params) => {
            let other = if current == RoleId::Wing { RoleId::Supporter } else { RoleId::Wing };
            let doubled = view.others().any(|p| p.field_player() && p.has_role(current) && p.robot > me.robot);
            if doubled && !held_by_other(view, other) {
                other
            } else {
                current
            }
        }
        RoleId::Wing | RoleId::Supporter => current,
        // 6. Coming into play: a striker at the kick-off; a robot returning to a game that has
        //    a striker takes the best free role.
        _ if memory.returning && able_striker_among_others(view) => best_free_role(view),
        _ => RoleId::Striker,
    }
}

/// The best lesser role no other field player holds (Wing if all are taken: up to two wings).
pub fn best_free_role(view: &TeamView) -> RoleId {
    LESSER_ROLES.into_iter().find(|role| !held_by_other(view, *role)).unwrap_or(RoleId::Wing)
}

/// The strikers beaten at the ball share the free lesser roles in order of arrival: the
/// nearer to the ball by behavior id (at it, going to it, looking for it) gets the better
/// role, ties to the higher robot number. Every robot computes the same order.
fn role_in_order_of_arrival(view: &TeamView) -> RoleId {
    let me = view.own();
    let winner = view
        .players
        .iter()
        .filter(|p| p.field_player() && !p.is_down() && p.has_role(RoleId::Striker) && p.near_ball())
        .map(|p| p.robot)
        .max();
    let mut losers: Vec<_> = view
        .players
        .iter()
        .filter(|p| p.field_player() && !p.is_down() && p.has_role(RoleId::Striker) && Some(p.robot) != winner)
        .map(|p| (std::cmp::Reverse(progress_to_ball(p.behavior)), std::cmp::Reverse(p.robot)))
        .collect();
    losers.sort();
    let place = losers.iter().position(|(_, robot)| robot.0 == me.robot).unwrap_or(0);
    let free: Vec<RoleId> = LESSER_ROLES.into_iter().filter(|role| !held_by_other(view, *role)).collect();
    free.get(place).copied().unwrap_or(RoleId::Wing)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::paths::identification::BehaviorId;
    use crate::actors::strategy::team_view::Player;
    use proptest::prelude::*;

    const PARAMS: StrategyParams = StrategyParams {
        race_timeout_s: 10.0,
        min_role_hold_s: 4.0,
        successor_grace_s: 1.0,
        kick_off_striker_from_table: false,
    };

    fn at(seconds: u64) -> Timestamp {
        Timestamp::from_millis(seconds * 1000)
    }

    fn player(robot: u8, role: RoleId, behavior: BehaviorId) -> Player {
        Player { robot, role: Some(role), behavior: Some(behavior), fallen: false }
    }

    fn settled() -> Memory {
        Memory { role_since: at(0), last_near_ball: at(100), returning: false, ..Memory::default() }
    }

    fn everybody_decides(team: &[Player]) -> Vec<RoleId> {
        team.iter().map(|me| decide(&TeamView::new(*me, team.iter().copied()), &settled(), at(100), &PARAMS)).collect()
    }

    #[test]
    fn roles_go_out_once_each_in_order_of_arrival() {
        // 2 is at the ball, 3 is walking to it, 1 is still looking for it.
        let team = [
            player(1, RoleId::Striker, BehaviorId::FindBall),
            player(2, RoleId::Striker, BehaviorId::GoBehindBall),
            player(3, RoleId::Striker, BehaviorId::GoToBall),
        ];
        assert_eq!(everybody_decides(&team), vec![RoleId::Supporter, RoleId::Striker, RoleId::Wing]);
        // Equal progress: the higher number arrives "first".
        let team = [
            player(1, RoleId::Striker, BehaviorId::GoToBall),
            player(2, RoleId::Striker, BehaviorId::GoToBall),
            player(3, RoleId::Striker, BehaviorId::Kick),
        ];
        assert_eq!(everybody_decides(&team), vec![RoleId::Supporter, RoleId::Wing, RoleId::Striker]);
    }

    #[test]
    fn a_late_loser_takes_the_role_still_free() {
        let team = [
            player(1, RoleId::Striker, BehaviorId::GoToBall),
            player(2, RoleId::Striker, BehaviorId::Dribble),
            player(3, RoleId::Wing, BehaviorId::SupportLeft),
        ];
        assert_eq!(everybody_decides(&team), vec![RoleId::Supporter, RoleId::Striker, RoleId::Wing]);
    }

    #[test]
    fn when_the_striker_cannot_continue_all_others_become_strikers() {
        let fallen = Player { fallen: true, ..player(2, RoleId::Striker, BehaviorId::Dribble) };
        let team = [
            player(1, RoleId::Supporter, BehaviorId::SupportFront),
            fallen,
            player(3, RoleId::Wing, BehaviorId::SupportLr),
        ];
        assert_eq!(everybody_decides(&team), vec![RoleId::Striker, RoleId::Striker, RoleId::Striker]);
        // Nobody near the ball for the race timeout: the same.
        let team = [
            player(1, RoleId::Supporter, BehaviorId::SupportFront),
            player(2, RoleId::Striker, BehaviorId::SearchBall),
            player(3, RoleId::Wing, BehaviorId::SupportLr),
        ];
        let stale = Memory { role_since: at(0), last_near_ball: at(80), returning: false, ..Memory::default() };
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &stale, at(95), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Striker, RoleId::Striker, RoleId::Striker]);
    }

    #[test]
    fn doubled_roles_are_resolved_by_the_lower_number_moving() {
        let team = [
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            player(2, RoleId::Striker, BehaviorId::Kick),
            player(3, RoleId::Wing, BehaviorId::SupportRight),
        ];
        assert_eq!(everybody_decides(&team), vec![RoleId::Supporter, RoleId::Striker, RoleId::Wing]);
        let team = [
            player(1, RoleId::Supporter, BehaviorId::SupportFront),
            player(2, RoleId::Striker, BehaviorId::Kick),
            player(3, RoleId::Supporter, BehaviorId::SupportFront),
        ];
        assert_eq!(everybody_decides(&team), vec![RoleId::Wing, RoleId::Striker, RoleId::Supporter]);
    }

    #[test]
    fn a_returning_robot_takes_the_free_role() {
        let back = player(1, RoleId::Inactive, BehaviorId::Stand);
        let returning = Memory { returning: true, ..settled() };
        let others = [player(2, RoleId::Striker, BehaviorId::Kick), player(3, RoleId::Wing, BehaviorId::SupportLeft)];
        assert_eq!(decide(&TeamView::new(back, others), &returning, at(100), &PARAMS), RoleId::Supporter);
        let others =
            [player(2, RoleId::Striker, BehaviorId::Kick), player(3, RoleId::Supporter, BehaviorId::SupportFront)];
        assert_eq!(decide(&TeamView::new(back, others), &returning, at(100), &PARAMS), RoleId::Wing);
    }

    proptest! {
        #[test]
        fn for_any_team_state_some_able_robot_is_striker_and_fallen_keep_their_role(
            team in crate::actors::strategy::striker_two_wings::tests::arbitrary_team(),
            since in 0u64..30, near in 0u64..30, returning in any::<bool>(), now in 0u64..40
        ) {
            let memory = Memory { role_since: at(since), last_near_ball: at(near), returning, ..Memory::default() };
            let decided: Vec<(Player, RoleId)> = team.iter()
                .map(|me| (*me, decide(&TeamView::new(*me, team.iter().copied()), &memory, at(now), &PARAMS)))
                .collect();
            if team.iter().any(|p| !p.is_down()) {
                prop_assert!(decided.iter().any(|(p, role)| !p.is_down() && *role == RoleId::Striker), "{decided:?}");
            }
            for (p, role) in &decided {
                if p.is_down() {
                    prop_assert_eq!(*role, p.role.unwrap_or(RoleId::Inactive));
                }
            }
        }

        #[test]
        fn three_racing_strikers_end_with_each_role_once(
            behaviors in prop::collection::vec(prop::sample::select(vec![
                BehaviorId::FindBall, BehaviorId::SearchBall, BehaviorId::GoToBall,
                BehaviorId::GoBehindBall, BehaviorId::Kick,
            ]), 3)
        ) {
            let team: Vec<Player> = behaviors.iter().enumerate()
                .map(|(i, b)| player(i as u8 + 1, RoleId::Striker, *b)).collect();
            let mut roles = everybody_decides(&team);
            if team.iter().any(|p| p.near_ball()) {
                roles.sort();
                prop_assert_eq!(roles, vec![RoleId::Striker, RoleId::Wing, RoleId::Supporter]);
            } else {
                prop_assert_eq!(roles, vec![RoleId::Striker; 3]);
            }
        }
    }
}
