//! Striker + two wings (R-STR-6, seed §4.4.1, fig. 4.20): everybody starts as striker; the
//! first at the ball keeps Striker, the others become wings, left and right; if nobody shows a
//! near-ball id for `race_timeout_s` the wings race again — one at a time: the best-placed wing
//! joins the striker and the collapse rule keeps whichever of the two is further on its way to
//! the ball; a robot returning to play joins as a wing — SupportSide's id negotiation gives it
//! the free side.
//!
//! (One file on purpose: the decision table is short; most of this file is its tests.)

use super::params::StrategyParams;
use super::rules::{
    able_striker_among_others, beaten_at_ball, current_role, kick_off_taken_by_other, may_race, striker_ahead,
    striker_present_among_others, successor, Memory,
};
use super::team_view::TeamView;
use crate::clock::Timestamp;
use crate::vocabulary::ids::RoleId;

/// This robot's role in PLAYING, as an ordered override chain (first match wins).
pub fn decide(view: &TeamView, memory: &Memory, now: Timestamp, params: &StrategyParams) -> RoleId {
    let me = view.own();
    let current = current_role(view);
    // 1. R-STR-4: no new role while down or standing up (the 2009 deadlock).
    if me.is_down() {
        return current;
    }
    // An able striker, or the kick-off striker whose first packet of the half is still due.
    let striker_left = striker_present_among_others(view, memory);
    let successor_is_me = successor(view) == Some(me.robot);
    match current {
        // 2. Back on its feet after a teammate replaced it, the striker gives way.
        RoleId::Striker if memory.replaced_while_down && striker_ahead(view) => RoleId::Wing,
        // 3. The striker gives way to a striker at the ball before it (ties: higher number),
        //    once it has held the role for the minimum hold time.
        RoleId::Striker if beaten_at_ball(view) && memory.held(now, params) => RoleId::Wing,
        // 4. Two strikers for the collapse time and this one is not the furthest on its way
        //    to the ball (behavior ids, R-STR-5; equal: the higher number keeps it).
        RoleId::Striker if params.striker_collapse && memory.collapse_due(now, params) && striker_ahead(view) => {
            RoleId::Wing
        }
        RoleId::Striker => RoleId::Striker,
        // 5. No able striker left (R-STR-3): the best-placed wing takes over at once (within
        //    the next packet), every wing if the successor has not after the grace time.
        RoleId::Wing if !striker_left && successor_is_me => RoleId::Striker,
        RoleId::Wing if !striker_left && memory.successor_overdue(now, params) => RoleId::Striker,
        // 6. Nobody near the ball for the race timeout: the best-placed wing races the striker
        //    (rule 4 then keeps the one that gets further; both wings at once would mean three
        //    strikers for the whole race). One racer at a time: once it runs as striker, the
        //    other wing — now the only one, so the "best placed" — stays.
        RoleId::Wing if memory.race_due(now, params) && may_race(view, successor_is_me, params) => RoleId::Striker,
        RoleId::Wing => RoleId::Wing,
        // 7. Coming into play: at the kick-off everybody is a striker; a robot returning to
        //    a game that has a striker joins as a wing.
        _ if memory.returning && able_striker_among_others(view) => RoleId::Wing,
        // 8. At the kick-off the robot placed nearest the ball is the striker at once and the
        //    others start as wings: no race, no kick-off with three strikers.
        _ if kick_off_taken_by_other(view, memory) => RoleId::Wing,
        _ => RoleId::Striker,
    }
}

#[cfg(test)]
pub(crate) mod tests {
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

    /// Settled memory: role held long, someone near the ball just now.
    fn settled() -> Memory {
        Memory { role_since: at(0), last_near_ball: at(100), returning: false, ..Memory::default() }
    }

    #[test]
    fn all_start_as_strikers_the_first_at_the_ball_keeps_it_ties_to_the_higher_number() {
        let kick_off = |robot| player(robot, RoleId::KickOffPosition, BehaviorId::Stand);
        let view = TeamView::new(kick_off(1), [kick_off(2), kick_off(3)]);
        assert_eq!(decide(&view, &Memory::default(), at(0), &PARAMS), RoleId::Striker);
        let striker = |robot, behavior| player(robot, RoleId::Striker, behavior);
        let views = [
            TeamView::new(
                striker(1, BehaviorId::GoToBall),
                [striker(2, BehaviorId::GoBehindBall), striker(3, BehaviorId::GoToBall)],
            ),
            TeamView::new(
                striker(2, BehaviorId::GoBehindBall),
                [striker(1, BehaviorId::GoToBall), striker(3, BehaviorId::GoToBall)],
            ),
            TeamView::new(
                striker(3, BehaviorId::GoToBall),
                [striker(1, BehaviorId::GoToBall), striker(2, BehaviorId::GoBehindBall)],
            ),
        ];
        let roles: Vec<RoleId> = views.iter().map(|v| decide(v, &settled(), at(100), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Wing, RoleId::Striker, RoleId::Wing]);
        // Two at the ball at once: the higher number keeps Striker.
        let tie = TeamView::new(striker(2, BehaviorId::GoBehindBall), [striker(3, BehaviorId::Kick)]);
        assert_eq!(decide(&tie, &settled(), at(100), &PARAMS), RoleId::Wing);
        let tie = TeamView::new(striker(3, BehaviorId::Kick), [striker(2, BehaviorId::GoBehindBall)]);
        assert_eq!(decide(&tie, &settled(), at(100), &PARAMS), RoleId::Striker);
    }

    #[test]
    fn the_minimum_hold_time_delays_giving_way() {
        let view = TeamView::new(
            player(1, RoleId::Striker, BehaviorId::GoToBall),
            [player(2, RoleId::Striker, BehaviorId::Kick)],
        );
        let fresh = Memory { role_since: at(10), last_near_ball: at(12), returning: false, ..Memory::default() };
        assert_eq!(decide(&view, &fresh, at(12), &PARAMS), RoleId::Striker);
        assert_eq!(decide(&view, &fresh, at(14), &PARAMS), RoleId::Wing);
    }

    #[test]
    fn nobody_near_the_ball_for_the_race_timeout_makes_the_best_placed_wing_race_again() {
        let team = [
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            player(2, RoleId::Striker, BehaviorId::GoToBall),
            player(3, RoleId::Wing, BehaviorId::SupportRight),
        ];
        let memory = Memory { role_since: at(0), last_near_ball: at(20), returning: false, ..Memory::default() };
        let roles = |now| -> Vec<RoleId> {
            team.iter().map(|me| decide(&TeamView::new(*me, team), &memory, at(now), &PARAMS)).collect()
        };
        assert_eq!(roles(29), vec![RoleId::Wing, RoleId::Striker, RoleId::Wing]);
        // Both wings beside the ball: the higher number races; the other stays on its side.
        assert_eq!(roles(30), vec![RoleId::Wing, RoleId::Striker, RoleId::Striker]);
        // A wing that sees the ball (SupportSide) is better placed than one looking for it.
        let team = [team[0], team[1], player(3, RoleId::Wing, BehaviorId::SearchBall)];
        let racer: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &memory, at(30), &PARAMS)).collect();
        assert_eq!(racer, vec![RoleId::Striker, RoleId::Striker, RoleId::Wing]);
    }

    #[test]
    fn two_strikers_neither_at_the_ball_collapse_to_the_one_further_on_its_way() {
        let team = [
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            player(2, RoleId::Striker, BehaviorId::GoToBall),
            player(3, RoleId::Striker, BehaviorId::SearchBall),
        ];
        let crowded = |since| Memory { crowded_since: Some(at(since)), ..settled() };
        let roles = |memory: Memory| -> Vec<RoleId> {
            team.iter().map(|me| decide(&TeamView::new(*me, team), &memory, at(100), &PARAMS)).collect()
        };
        // Not yet for the collapse time: both stay strikers.
        assert_eq!(roles(crowded(99)), vec![RoleId::Wing, RoleId::Striker, RoleId::Striker]);
        // Then the one going to the ball keeps it, though the other has the higher number.
        assert_eq!(roles(crowded(98)), vec![RoleId::Wing, RoleId::Striker, RoleId::Wing]);
        // Equally far: the higher number keeps it.
        let team = [team[0], team[1], player(3, RoleId::Striker, BehaviorId::GoToBall)];
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &crowded(90), at(100), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Wing, RoleId::Wing, RoleId::Striker]);
    }

    #[test]
    fn at_the_kick_off_a_wing_waits_for_the_kick_off_strikers_first_packet() {
        // Play has started; robot 2 (the kick-off striker) still announces Inactive.
        let team = [
            player(1, RoleId::Wing, BehaviorId::FindBall),
            player(2, RoleId::Inactive, BehaviorId::Stand),
            player(3, RoleId::Wing, BehaviorId::FindBall),
        ];
        let memory = Memory { kick_off_striker: Some(2), striker_missing_since: Some(at(90)), ..settled() };
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &memory, at(100), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Wing, RoleId::Striker, RoleId::Wing]);
        // Without that memory robot 3, the successor, would take it for a missing striker.
        let memory = Memory { kick_off_striker: None, ..settled() };
        assert_eq!(decide(&TeamView::new(team[2], team), &memory, at(100), &PARAMS), RoleId::Striker);
    }

    #[test]
    fn a_fallen_striker_is_replaced_at_once_and_keeps_its_own_role() {
        let fallen_striker = Player { fallen: true, ..player(2, RoleId::Striker, BehaviorId::Kick) };
        let wing = player(1, RoleId::Wing, BehaviorId::SupportLeft);
        let fresh = Memory { role_since: at(99), last_near_ball: at(99), returning: false, ..Memory::default() };
        assert_eq!(decide(&TeamView::new(wing, [fallen_striker]), &fresh, at(100), &PARAMS), RoleId::Striker);
        // The striker itself, standing up, keeps Striker whatever the others do (R-STR-4).
        let getting_up = player(2, RoleId::Striker, BehaviorId::StandUp);
        let striker_at_ball = player(3, RoleId::Striker, BehaviorId::Kick);
        assert_eq!(
            decide(&TeamView::new(getting_up, [striker_at_ball]), &settled(), at(100), &PARAMS),
            RoleId::Striker
        );
    }

    #[test]
    fn only_the_best_placed_wing_takes_over_and_the_replaced_striker_gives_way_once_up() {
        let fallen_striker = player(2, RoleId::Striker, BehaviorId::StandUp);
        let beside = player(1, RoleId::Wing, BehaviorId::SupportLeft);
        let searching = player(3, RoleId::Wing, BehaviorId::SearchBall);
        let fresh = Memory { role_since: at(99), last_near_ball: at(99), ..Memory::default() };
        let team = [beside, fallen_striker, searching];
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &fresh, at(100), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Striker, RoleId::Striker, RoleId::Wing]);
        // Still no able striker after the grace time (views disagreed): every wing takes over.
        let overdue = Memory { striker_missing_since: Some(at(98)), ..fresh };
        assert_eq!(decide(&TeamView::new(searching, team), &overdue, at(100), &PARAMS), RoleId::Striker);
        // Robot 2 is up again; robot 1 replaced it: 2 gives way at once, without hold time.
        let up = player(2, RoleId::Striker, BehaviorId::FindBall);
        let team = [player(1, RoleId::Striker, BehaviorId::GoToBall), up, searching];
        let replaced = Memory { replaced_while_down: true, ..fresh };
        assert_eq!(decide(&TeamView::new(up, team), &replaced, at(100), &PARAMS), RoleId::Wing);
    }

    #[test]
    fn at_the_kick_off_the_robot_nearest_the_ball_is_striker_at_once_the_others_wings() {
        let kick_off = |robot| player(robot, RoleId::Inactive, BehaviorId::Stand);
        let table = [
            crate::world::FieldPosition::new(-0.8, 0.9),
            crate::world::FieldPosition::new(-0.25, 0.0),
            crate::world::FieldPosition::new(-0.8, -0.9),
        ];
        let team = [kick_off(1), kick_off(2), kick_off(3)];
        let striker = super::super::rules::kick_off_striker(&TeamView::new(team[0], team), &table);
        assert_eq!(striker, Some(2));
        let memory = Memory { kick_off_striker: striker, ..settled() };
        let roles: Vec<RoleId> =
            team.iter().map(|me| decide(&TeamView::new(*me, team), &memory, at(100), &PARAMS)).collect();
        assert_eq!(roles, vec![RoleId::Wing, RoleId::Striker, RoleId::Wing]);
        // The designated robot is down (or gone from the view): everybody starts as striker.
        let down = [kick_off(1), Player { fallen: true, ..kick_off(2) }, kick_off(3)];
        assert_eq!(decide(&TeamView::new(down[0], down), &memory, at(100), &PARAMS), RoleId::Striker);
        assert_eq!(decide(&TeamView::new(kick_off(1), [kick_off(3)]), &memory, at(100), &PARAMS), RoleId::Striker);
        // Equal distances: the higher number.
        let table = [crate::world::FieldPosition::new(-0.8, 0.9), crate::world::FieldPosition::new(-0.8, -0.9)];
        let pair = [kick_off(1), kick_off(2)];
        assert_eq!(super::super::rules::kick_off_striker(&TeamView::new(pair[0], pair), &table), Some(2));
    }

    #[test]
    fn a_returning_robot_joins_as_wing() {
        let back = player(3, RoleId::Inactive, BehaviorId::Stand);
        let others =
            [player(1, RoleId::Striker, BehaviorId::Dribble), player(2, RoleId::Wing, BehaviorId::SupportLeft)];
        let returning = Memory { returning: true, ..settled() };
        assert_eq!(decide(&TeamView::new(back, others), &returning, at(100), &PARAMS), RoleId::Wing);
        // With no able striker around it is the striker.
        let others = [Player { fallen: true, ..others[0] }, others[1]];
        assert_eq!(decide(&TeamView::new(back, others), &returning, at(100), &PARAMS), RoleId::Striker);
    }

    #[test]
    fn flickering_near_ball_ids_do_not_make_roles_oscillate() {
        // Robot 2 is striker; its ApproachBall drops between "go behind ball" and "go to ball"
        // every 0.5 s (R-BEH-4). Wing 1 decides every 0.5 s for two minutes: no switch.
        let mut role = RoleId::Wing;
        let mut memory = Memory { role_since: at(0), last_near_ball: at(0), returning: false, ..Memory::default() };
        let mut switches = 0;
        for step in 0..240u64 {
            let now = Timestamp::from_millis(step * 500);
            let behavior = if step % 2 == 0 { BehaviorId::GoBehindBall } else { BehaviorId::GoToBall };
            let view = TeamView::new(
                player(1, role, BehaviorId::SupportLeft),
                [player(2, RoleId::Striker, behavior), player(3, RoleId::Wing, BehaviorId::SupportRight)],
            );
            if view.anyone_near_ball() {
                memory.last_near_ball = now;
            }
            let next = decide(&view, &memory, now, &PARAMS);
            if next != role {
                switches += 1;
                role = next;
                memory.role_since = now;
            }
        }
        assert_eq!(switches, 0);
    }

    fn arbitrary_player(robot: u8) -> impl Strategy<Value = Player> {
        let roles = prop::sample::select(vec![
            Some(RoleId::Striker),
            Some(RoleId::Wing),
            Some(RoleId::Inactive),
            Some(RoleId::KickOffPosition),
            Some(RoleId::Supporter),
            None,
        ]);
        let behaviors = prop::sample::select(vec![
            Some(BehaviorId::FindBall),
            Some(BehaviorId::SearchBall),
            Some(BehaviorId::GoToBall),
            Some(BehaviorId::GoBehindBall),
            Some(BehaviorId::Dribble),
            Some(BehaviorId::Kick),
            Some(BehaviorId::StandUp),
            Some(BehaviorId::SupportLr),
            Some(BehaviorId::SupportLeft),
            Some(BehaviorId::Stand),
            None,
        ]);
        (roles, behaviors, any::<bool>()).prop_map(move |(role, behavior, fallen)| Player {
            robot,
            role,
            behavior,
            fallen,
        })
    }

    pub(crate) fn arbitrary_team() -> impl Strategy<Value = Vec<Player>> {
        (1usize..=4).prop_flat_map(|n| (1..=n as u8).map(arbitrary_player).collect::<Vec<_>>())
    }

    fn arbitrary_memory() -> impl Strategy<Value = Memory> {
        (
            (0u64..30, 0u64..30, 0u64..30),
            any::<bool>(),
            any::<bool>(),
            prop::option::of(0u64..40),
            prop::option::of(0u64..40),
        )
            .prop_map(|((since, near, race), returning, replaced_while_down, missing, crowded)| Memory {
                role_since: at(since),
                last_near_ball: at(near),
                last_race: at(race),
                returning,
                replaced_while_down,
                striker_missing_since: missing.map(at),
                kick_off_striker: None,
                crowded_since: crowded.map(at),
            })
    }

    /// Every robot decides from the same team state (its own memory each).
    fn decisions(team: &[Player], memories: &[Memory], now: Timestamp) -> Vec<(Player, RoleId)> {
        team.iter()
            .zip(memories.iter().cycle())
            .map(|(me, memory)| (*me, decide(&TeamView::new(*me, team.iter().copied()), memory, now, &PARAMS)))
            .collect()
    }

    proptest! {
        #[test]
        fn for_any_team_state_some_able_robot_is_striker(
            team in arbitrary_team(), memories in prop::collection::vec(arbitrary_memory(), 1..5), now in 0u64..40,
            kick_off in prop::option::of(1u8..=4)
        ) {
            // Every robot computes the same kick-off striker from the same table.
            let memories: Vec<Memory> =
                memories.into_iter().map(|m| Memory { kick_off_striker: kick_off, ..m }).collect();
            let decided = decisions(&team, &memories, at(now));
            if team.iter().any(|p| !p.is_down()) {
                prop_assert!(decided.iter().any(|(p, role)| !p.is_down() && *role == RoleId::Striker), "{decided:?}");
            }
        }

        #[test]
        fn a_fallen_robots_role_is_unchanged(
            team in arbitrary_team(), memories in prop::collection::vec(arbitrary_memory(), 1..5), now in 0u64..40
        ) {
            for (player, role) in decisions(&team, &memories, at(now)) {
                if player.is_down() {
                    prop_assert_eq!(role, player.role.unwrap_or(RoleId::Inactive));
                }
            }
        }

        #[test]
        fn after_the_collapse_time_exactly_the_striker_furthest_on_its_way_remains(
            team in arbitrary_team(), first in 0usize..4
        ) {
            // All able, strikers or wings (one striker at least), nobody at the ball, every
            // striker has seen the others for the collapse time; no race due.
            let mut team: Vec<Player> = team.into_iter().map(|p| Player {
                fallen: false,
                role: Some(if p.role == Some(RoleId::Wing) { RoleId::Wing } else { RoleId::Striker }),
                behavior: match p.behavior {
                    Some(b) if b.is_near_ball() || b == BehaviorId::StandUp => Some(BehaviorId::GoToBall),
                    other => other,
                },
                ..p
            }).collect();
            let index = first % team.len();
            team[index].role = Some(RoleId::Striker);
            let crowded = Memory { crowded_since: Some(at(90)), ..settled() };
            let decided = decisions(&team, &[crowded], at(100));
            let strikers: Vec<u8> = decided.iter().filter(|(_, r)| *r == RoleId::Striker).map(|(p, _)| p.robot).collect();
            let best = team.iter().filter(|p| p.has_role(RoleId::Striker))
                .max_by_key(|p| (super::super::rules::progress_to_ball(p.behavior), p.robot)).map(|p| p.robot);
            prop_assert_eq!(strikers, best.into_iter().collect::<Vec<_>>(), "{:?}", decided);
        }

        #[test]
        fn with_someone_at_the_ball_exactly_one_striker_remains(
            team in arbitrary_team(), near in 0usize..4
        ) {
            // All able, strikers or wings, one striker showing a near-ball id; settled timers.
            let mut team: Vec<Player> = team.into_iter().map(|p| Player {
                fallen: false,
                role: Some(if p.role == Some(RoleId::Wing) { RoleId::Wing } else { RoleId::Striker }),
                behavior: if p.behavior.is_some_and(BehaviorId::is_near_ball) || p.behavior == Some(BehaviorId::StandUp) {
                    Some(BehaviorId::GoToBall)
                } else { p.behavior },
                ..p
            }).collect();
            let index = near % team.len();
            team[index].role = Some(RoleId::Striker);
            team[index].behavior = Some(BehaviorId::Dribble);
            let decided = decisions(&team, &[settled()], at(100));
            let strikers: Vec<u8> = decided.iter().filter(|(_, r)| *r == RoleId::Striker).map(|(p, _)| p.robot).collect();
            prop_assert_eq!(strikers, vec![team[index].robot]);
        }
    }
}
