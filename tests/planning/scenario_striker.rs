//! Scenario tests of the scenario library in the simulator: the striker.

use crate::common;

use common::matches::*;
use csbp::vocabulary::ids::RoleId;

/// Team numbers of the shipped configurations.
const TWO_WINGS: u8 = 11;

#[test]
fn a_lone_striker_scores_from_kick_off_against_an_empty_field_within_60_s() {
    let outcome = play_scripted(team("two_wings", &[1]), team("naive", &[]), quick_sim(120.0), 3, &[], Some(90.0));
    let events = events(&outcome);
    let start = playing_start_ms(events).expect("the game reached PLAYING");
    let first = goals(events).into_iter().find(|(_, t)| *t == TWO_WINGS);
    let (at, _) = first.unwrap_or_else(|| panic!("no goal; result {:?}", outcome.result));
    assert!(at - start <= 60_000, "scored {} s after kick-off", (at - start) / 1000);
    // Alone, it is the striker all the time it plays.
    assert_eq!(role_at(events, TWO_WINGS, 1, at), Some(RoleId::Striker));
}

#[test]
fn the_2008_profile_finds_the_ball_and_scores() {
    let outcome =
        play_scripted(team("two_wings_2008", &[1]), team("naive", &[]), quick_sim(300.0), 5, &[], Some(200.0));
    let events = events(&outcome);
    let start = playing_start_ms(events).expect("the game reached PLAYING");
    let first = goals(events).into_iter().find(|(_, t)| *t == 15);
    let (at, _) = first.unwrap_or_else(|| panic!("no goal; result {:?}", outcome.result));
    eprintln!("2008 striker scored {} s after kick-off", (at - start) / 1000);
}
