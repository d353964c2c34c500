//! Thesis mode: each deliberate deviation of the tuned strategies (R-STR-6/7) is a named option
//! whose thesis value gives the thesis' behaviour; `configs/thesis/` sets all of them.

use csbp::actors::strategy::params::{Racers, StrategyParams};
use csbp::actors::strategy::rules::Memory;
use csbp::actors::strategy::{striker_two_wings, striker_wing_supporter, Player, TeamView};
use csbp::assembly::robot_config::load_team;
use csbp::clock::Timestamp;
use csbp::vocabulary::ids::{BehaviorId, RoleId};

fn at(seconds: u64) -> Timestamp {
    Timestamp::from_millis(seconds * 1000)
}

fn player(robot: u8, role: RoleId, behavior: BehaviorId) -> Player {
    Player { robot, role: Some(role), behavior: Some(behavior), fallen: false }
}

fn tuned() -> StrategyParams {
    StrategyParams { race_timeout_s: 10.0, ..StrategyParams::fallback() }
}

fn two_wings(team: &[Player], memory: &Memory, now: u64, params: &StrategyParams) -> Vec<RoleId> {
    team.iter()
        .map(|me| striker_two_wings::decide(&TeamView::new(*me, team.iter().copied()), memory, at(now), params))
        .collect()
}

/// Striker 2 walks after the ball it kicked away; both wings beside it; nobody near the ball.
fn ball_away() -> [Player; 3] {
    [
        player(1, RoleId::Wing, BehaviorId::SupportLeft),
        player(2, RoleId::Striker, BehaviorId::GoToBall),
        player(3, RoleId::Wing, BehaviorId::SupportRight),
    ]
}

#[test]
fn all_wings_race_in_thesis_mode_only_the_best_placed_in_the_tuned_one() {
    let memory = Memory { role_since: at(0), last_near_ball: at(20), ..Memory::default() };
    use RoleId::{Striker, Wing};
    assert_eq!(two_wings(&ball_away(), &memory, 30, &tuned()), vec![Wing, Striker, Striker]);
    let thesis = StrategyParams { racers: Racers::AllWings, ..tuned() };
    assert_eq!(two_wings(&ball_away(), &memory, 30, &thesis), vec![Striker, Striker, Striker]);
    // Not before the race timeout.
    assert_eq!(two_wings(&ball_away(), &memory, 29, &thesis), vec![Wing, Striker, Wing]);
}

#[test]
fn a_zero_race_timeout_races_as_soon_as_nobody_is_near_the_ball_and_never_while_somebody_is() {
    let thesis = StrategyParams { racers: Racers::AllWings, race_timeout_s: 0.0, ..tuned() };
    let memory = Memory { role_since: at(29), last_near_ball: at(29), ..Memory::default() };
    use RoleId::{Striker, Wing};
    assert_eq!(two_wings(&ball_away(), &memory, 30, &thesis), vec![Striker, Striker, Striker]);
    let at_ball = [ball_away()[0], player(2, Striker, BehaviorId::Dribble), ball_away()[2]];
    let now = Memory { last_near_ball: at(30), ..memory };
    assert_eq!(two_wings(&at_ball, &now, 30, &thesis), vec![Wing, Striker, Wing]);
}

#[test]
fn without_the_collapse_rule_strikers_that_have_not_reached_the_ball_all_stay() {
    let team = [
        player(1, RoleId::Wing, BehaviorId::SupportLeft),
        player(2, RoleId::Striker, BehaviorId::GoToBall),
        player(3, RoleId::Striker, BehaviorId::SearchBall),
    ];
    let crowded =
        Memory { role_since: at(0), last_near_ball: at(100), crowded_since: Some(at(90)), ..Memory::default() };
    use RoleId::{Striker, Wing};
    assert_eq!(two_wings(&team, &crowded, 100, &tuned()), vec![Wing, Striker, Wing]);
    let thesis = StrategyParams { striker_collapse: false, ..tuned() };
    assert_eq!(two_wings(&team, &crowded, 100, &thesis), vec![Wing, Striker, Striker]);
    let supporter: Vec<RoleId> = team
        .iter()
        .map(|me| striker_wing_supporter::decide(&TeamView::new(*me, team), &crowded, at(100), &thesis))
        .collect();
    assert_eq!(supporter, vec![Wing, Striker, Striker]);
}

#[test]
fn the_thesis_team_sets_every_option_to_the_thesis_value_and_wrong_values_are_named() {
    let team = load_team(std::path::Path::new("configs/thesis/team.toml")).expect("thesis team loads");
    for robot in &team.robots {
        let s = &robot.planning.strategy;
        assert_eq!(s.racers, Racers::AllWings);
        assert_eq!(s.race_timeout_s, 0.0);
        assert_eq!(s.successor_grace_s, 0.0);
        assert!(!s.kick_off_striker_from_table);
        assert!(!s.striker_collapse);
    }
    let tuned = load_team(std::path::Path::new("configs/two_wings/team.toml")).expect("tuned team loads");
    assert_eq!(tuned.robots[0].planning.strategy.racers, Racers::BestPlaced);
    assert!(tuned.robots[0].planning.strategy.striker_collapse);

    let folder = std::env::temp_dir().join(format!("csbp-thesis-mode-{}", std::process::id()));
    std::fs::create_dir_all(&folder).expect("temp folder");
    std::fs::write(folder.join("robot1.toml"), "[robot]\nnumber = 1\ngeneration = 2009\ngoal_keeper = false\n")
        .expect("robot file");
    let team_text = "[team]\nname = \"x\"\nnumber = 40\ncolour = \"blue\"\nstrategy = \"striker_two_wings\"\n\
                     goalkeeper_subtree = false\ncaptain = false\nrobots = [1]\n\n[planning.strategy]\nracers = \"everybody\"\n";
    std::fs::write(folder.join("team.toml"), team_text).expect("team file");
    let error = load_team(&folder.join("team.toml")).err().map(|e| e.to_string()).unwrap_or_default();
    assert!(error.contains("team.toml") && error.contains("planning.strategy.racers"), "{error}");
    let _ = std::fs::remove_dir_all(&folder);
}
