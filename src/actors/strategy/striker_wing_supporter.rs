//! Striker + wing + supporter (R-STR-7, seed §4.4.2, fig. 4.21): everybody starts as striker;
//! the roles go out with falling priority — striker, wing, supporter, each once — in order of
//! arrival at the ball, ties to the higher robot number; when the striker cannot continue
//! (down, gone, or nobody near the ball for `race_timeout_s`) the others take over — the
//! best-placed one at once, all of them if it has not after `successor_grace_s` — and of
//! several strikers the collapse rule keeps the one furthest on its way to the ball.
//! With `kick_off_striker_from_table` the robot placed at the ball is the kick-off striker and
//! the others take the lesser roles at once, by robot number (higher first).

use super::params::StrategyParams;
use super::rules::{
    able_striker_among_others, beaten_at_ball, current_role, held_by_other, kick_off_taken_by_other, may_race,
    progress_to_ball, striker_ahead, striker_present_among_others, successor, Memory,
};
use super::team_view::{Player, TeamView};
use crate::clock::Timestamp;
use crate::vocabulary::ids::RoleId;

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
    // An able striker, or the kick-off striker whose first packet of the half is still due.
    let striker_left = striker_present_among_others(view, memory);
    let successor_is_me = successor(view) == Some(me.robot);
    match current {
        // 2. Back on its feet after the others took over, the striker takes the best free role.
        RoleId::Striker if memory.replaced_while_down && striker_ahead(view) => best_free_role(view),
        // 3. A striker beaten to the ball takes the best role still free, in order of arrival.
        RoleId::Striker if beaten_at_ball(view) && memory.held(now, params) => role_in_order_of_arrival(view),
        // 4. Several strikers for the collapse time, nobody at the ball yet: all but the one
        //    furthest on its way (behavior ids, R-STR-5; equal: the higher number) give way.
        RoleId::Striker if params.striker_collapse && memory.collapse_due(now, params) && striker_ahead(view) => {
            role_in_order_of_arrival(view)
        }
        RoleId::Striker => RoleId::Striker,
        // 5. The striker cannot continue (down or gone, R-STR-3): the best-placed of the others
        //    takes over at once, every other one if it has not after the grace time.
        RoleId::Wing | RoleId::Supporter
            if !striker_left && (successor_is_me || memory.successor_overdue(now, params)) =>
        {
            RoleId::Striker
        }
        // 6. Nobody near the ball for the race timeout: the best-placed one races the striker,
        //    one racer at a time (rule 4 keeps whichever gets further).
        RoleId::Wing | RoleId::Supporter if memory.race_due(now, params) && may_race(view, successor_is_me, params) => {
            RoleId::Striker
        }
        // 7. Each role once: of two robots with the same role the lower number moves to the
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
        // 8. Coming into play: a striker at the kick-off; a robot returning to a game that has
        //    a striker takes the best free role.
        _ if memory.returning && able_striker_among_others(view) => best_free_role(view),
        // 9. At a kick-off with the striker placed at the ball, the others take the lesser
        //    roles at once: no race of three strikers.
        _ if kick_off_taken_by_other(view, memory) => kick_off_role(view, memory),
        _ => RoleId::Striker,
    }
}

/// The best lesser role no other field player holds (Wing if all are taken: up to two wings).
pub fn best_free_role(view: &TeamView) -> RoleId {
    LESSER_ROLES.into_iter().find(|role| !held_by_other(view, *role)).unwrap_or(RoleId::Wing)
}

/// Not yet in a role the strategy chose (the game state's, or none).
fn coming_into_play(p: &Player) -> bool {
    matches!(p.role, None | Some(RoleId::Inactive | RoleId::KickOffPosition))
}

/// At a kick-off another robot is the striker: the lesser roles still free go out by robot
/// number among the robots coming into play, the higher number first (the tie rule). Every
/// robot computes the same order; one that already took its role is no longer counted and
/// its role is no longer free.
fn kick_off_role(view: &TeamView, memory: &Memory) -> RoleId {
    let me = view.own();
    let ahead = view
        .others()
        .filter(|p| {
            p.field_player()
                && !p.is_down()
                && coming_into_play(p)
                && p.robot > me.robot
                && Some(p.robot) != memory.kick_off_striker
        })
        .count();
    let free: Vec<RoleId> = LESSER_ROLES.into_iter().filter(|role| !held_by_other(view, *role)).collect();
    free.get(ahead).or(free.last()).copied().unwrap_or(RoleId::Wing)
}

/// The strikers beaten at the ball share the free lesser roles in order of arrival: the
/// nearer to the ball by behavior id (at it, going to it, looking for it) gets the better
/// role, ties to the higher robot number. The one furthest on its way keeps Striker. Every
/// robot computes the same order.
fn role_in_order_of_arrival(view: &TeamView) -> RoleId {
    let me = view.own();
    let arrival = |p: &Player| (progress_to_ball(p.behavior), p.robot);
    let strikers: Vec<&Player> =
        view.players.iter().filter(|p| p.field_player() && !p.is_down() && p.has_role(RoleId::Striker)).collect();
    let winner = strikers.iter().map(|p| arrival(p)).max().map(|(_, robot)| robot);
    let mut losers: Vec<_> =
        strikers.iter().filter(|p| Some(p.robot) != winner).map(|p| std::cmp::Reverse(arrival(p))).collect();
    losers.sort();
    let place = losers.iter().position(|loser| loser.0 .1 == me.robot).unwrap_or(0);
    let free: Vec<RoleId> = LESSER_ROLES.into_iter().filter(|role| !held_by_other(view, *role)).collect();
    free.get(place).copied().unwrap_or(RoleId::Wing)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::strategy::team_view::Player;
    use crate::vocabulary::ids::BehaviorId;
    use proptest::prelude::*;

    const PARAMS: StrategyParams = StrategyParams {
        race_timeout_s: 10.0,
        min_role_hold_s: 4.0,
        successor_grace_s: 1.0,
        kick_off_striker_from_table: false,
        striker_collapse_s: 2.0,
        ..StrategyParams::fallback()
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
    fn when_the_striker_cannot_continue_the_best_placed_takes_over_then_all_others() {
        let fallen = Player { fallen: true, ..player(2, RoleId::Striker, BehaviorId::Dribble) };
        let team = [
            player(1, RoleId::Supporter, BehaviorId::SupportFront),
            fallen,
            player(3, RoleId::Wing, BehaviorId::SupportLr),
        ];
        // The supporter, in front of the ball, is better placed than the wing still choosing a side.
        assert_eq!(everybody_decides(&team), vec![RoleId::Striker, RoleId::Striker, RoleId::Wing]);
        // Still no able striker after the grace time (the views disagreed): all others take over.
        let overdue = Memory { striker_missing_since: Some(at(98)), ..settled() };
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &overdue, at(100), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Striker, RoleId::Striker, RoleId::Striker]);
        // Nobody near the ball for the race timeout: the best-placed one races the striker.
        let team = [
            player(1, RoleId::Supporter, BehaviorId::SupportFront),
            player(2, RoleId::Striker, BehaviorId::SearchBall),
            player(3, RoleId::Wing, BehaviorId::SupportLr),
        ];
        let stale = Memory { role_since: at(0), last_near_ball: at(80), returning: false, ..Memory::default() };
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &stale, at(95), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Striker, RoleId::Striker, RoleId::Wing]);
        // Once it races, the other does not join: one racer at a time.
        let racing = [player(1, RoleId::Striker, BehaviorId::GoToBall), team[1], team[2]];
        assert_eq!(decide(&TeamView::new(team[2], racing), &stale, at(95), &PARAMS), RoleId::Wing);
    }

    #[test]
    fn several_strikers_nobody_at_the_ball_collapse_in_order_of_arrival() {
        let team = [
            player(1, RoleId::Striker, BehaviorId::GoToBall),
            player(2, RoleId::Striker, BehaviorId::FindBall),
            player(3, RoleId::Striker, BehaviorId::GoToBall),
        ];
        let crowded = |since| Memory { crowded_since: Some(at(since)), ..settled() };
        let roles = |memory: Memory| -> Vec<RoleId> {
            team.iter().map(|me| decide(&TeamView::new(*me, team), &memory, at(100), &PARAMS)).collect()
        };
        assert_eq!(roles(crowded(99)), vec![RoleId::Striker; 3]);
        // 3 keeps Striker (going to the ball, higher number), 1 next on its way gets Wing.
        assert_eq!(roles(crowded(98)), vec![RoleId::Wing, RoleId::Supporter, RoleId::Striker]);
    }

    #[test]
    fn at_the_kick_off_the_others_take_the_lesser_roles_by_number() {
        let coming = |robot| player(robot, RoleId::Inactive, BehaviorId::Stand);
        let team = [coming(1), coming(2), coming(3)];
        let memory = Memory { kick_off_striker: Some(2), ..settled() };
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &memory, at(100), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Supporter, RoleId::Striker, RoleId::Wing]);
        // Robot 3 already took Wing (its packet arrived): robot 1 still takes the Supporter.
        let team = [coming(1), coming(2), player(3, RoleId::Wing, BehaviorId::FindBall)];
        assert_eq!(decide(&TeamView::new(team[0], team), &memory, at(100), &PARAMS), RoleId::Supporter);
        // The Wing waits for the kick-off striker's first packet instead of taking over.
        let team = [player(1, RoleId::Supporter, BehaviorId::FindBall), coming(2), team[2]];
        let waiting = Memory { striker_missing_since: Some(at(90)), ..memory };
        assert_eq!(decide(&TeamView::new(team[2], team), &waiting, at(100), &PARAMS), RoleId::Wing);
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
            since in 0u64..30, near in 0u64..30, returning in any::<bool>(), now in 0u64..40,
            crowded in prop::option::of(0u64..40), missing in prop::option::of(0u64..40),
            kick_off in prop::option::of(1u8..=4), race in 0u64..30
        ) {
            let memory = Memory {
                role_since: at(since),
                last_near_ball: at(near),
                last_race: at(race),
                returning,
                crowded_since: crowded.map(at),
                striker_missing_since: missing.map(at),
                kick_off_striker: kick_off,
                ..Memory::default()
            };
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
        fn after_the_collapse_time_three_strikers_end_with_each_role_once(
            behaviors in prop::collection::vec(prop::sample::select(vec![
                BehaviorId::FindBall, BehaviorId::SearchBall, BehaviorId::GoToBall, BehaviorId::Stand,
            ]), 3)
        ) {
            // Nobody at the ball: the one furthest on its way keeps Striker, the others share
            // wing and supporter in order of arrival.
            let team: Vec<Player> = behaviors.iter().enumerate()
                .map(|(i, b)| player(i as u8 + 1, RoleId::Striker, *b)).collect();
            let crowded = Memory { crowded_since: Some(at(90)), ..settled() };
            let roles: Vec<RoleId> =
                team.iter().map(|me| decide(&TeamView::new(*me, team.iter().copied()), &crowded, at(100), &PARAMS)).collect();
            let best = team.iter().max_by_key(|p| (progress_to_ball(p.behavior), p.robot)).map(|p| p.robot);
            let striker = team.iter().zip(&roles).filter(|(_, r)| **r == RoleId::Striker).map(|(p, _)| p.robot);
            prop_assert_eq!(striker.collect::<Vec<_>>(), best.into_iter().collect::<Vec<_>>());
            let mut sorted = roles.clone();
            sorted.sort();
            prop_assert_eq!(sorted, vec![RoleId::Striker, RoleId::Wing, RoleId::Supporter], "{:?}", roles);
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
