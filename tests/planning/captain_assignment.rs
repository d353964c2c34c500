//! The captain's role assignment (R-EXT-1 with R-STR-3/4/6/7, R-ROLE-4): scripted team states
//! with the expected roles, and invariants over random team states.

use std::time::Duration;

use csbp::actors::captain::{assign, time_to_ball, AssignmentParams, CaptainParams, Formation, Member, Snapshot};
use csbp::vocabulary::ids::{BehaviorId, RoleId};
use csbp::world::{BodyPosition, FieldPosition, Pose};
use proptest::prelude::*;

fn params() -> AssignmentParams {
    CaptainParams::defaults().expect("captain defaults").assignment
}

/// A robot standing at (x, y) facing +x, seeing the ball (field frame) itself.
fn at(robot: u8, x: f64, y: f64, role: RoleId, ball: FieldPosition) -> Member {
    let pose = Pose { position: FieldPosition { x, y }, heading: 0.0 };
    Member {
        robot,
        role: Some(role),
        behavior: Some(BehaviorId::GoToBall),
        fallen: false,
        penalised: false,
        benched: false,
        keeper: false,
        pose: Some(pose),
        ball_body: Some(pose.to_body(ball)),
        ball_age: Some(Duration::from_millis(100)),
        planned: None,
    }
}

fn snapshot(members: Vec<Member>, ball: FieldPosition) -> Snapshot {
    Snapshot { members, ball: Some(ball), goalkeeper_subtree: true }
}

fn role(roles: &[Option<RoleId>; 11], robot: u8) -> Option<RoleId> {
    roles[usize::from(robot - 1)]
}

const BALL: FieldPosition = FieldPosition { x: 1.0, y: 0.0 };

#[test]
fn the_robot_nearest_in_time_is_striker_the_others_wings() {
    let team = vec![
        at(1, -2.0, 0.0, RoleId::Wing, BALL),
        at(2, 0.5, 0.0, RoleId::Wing, BALL),
        at(3, -1.0, 1.0, RoleId::Wing, BALL),
    ];
    let roles = assign(&snapshot(team, BALL), Formation::StrikerTwoWings, &params());
    assert_eq!(
        [role(&roles, 1), role(&roles, 2), role(&roles, 3)],
        [Some(RoleId::Wing), Some(RoleId::Striker), Some(RoleId::Wing)]
    );
}

#[test]
fn wing_and_supporter_go_out_once_each_in_order_of_time() {
    let team = vec![
        at(1, -2.0, 0.0, RoleId::Striker, BALL),
        at(2, 0.5, 0.0, RoleId::Striker, BALL),
        at(3, -0.5, 0.5, RoleId::Striker, BALL),
    ];
    let roles = assign(&snapshot(team, BALL), Formation::StrikerWingSupporter, &params());
    assert_eq!(
        [role(&roles, 1), role(&roles, 2), role(&roles, 3)],
        [Some(RoleId::Supporter), Some(RoleId::Striker), Some(RoleId::Wing)]
    );
}

#[test]
fn turning_counts_a_robot_facing_away_is_slower() {
    let p = params();
    let facing = at(1, 0.0, 0.0, RoleId::Wing, BALL);
    let away = Member {
        pose: Some(Pose { position: FieldPosition { x: 0.0, y: 0.0 }, heading: std::f64::consts::PI }),
        ball_body: Some(BodyPosition { x: -1.0, y: 0.0 }),
        ..facing
    };
    let difference = time_to_ball(&away, Some(BALL), &p) - time_to_ball(&facing, Some(BALL), &p);
    assert!((difference - std::f64::consts::PI / p.turn_speed_radps).abs() < 1e-9, "{difference}");
}

#[test]
fn the_current_striker_keeps_the_role_within_its_bonus_and_loses_it_beyond() {
    let p = params();
    // Robot 1 striker at 1.0 m, robot 2 wing slightly nearer: 1 keeps it (hysteresis).
    let near_gain = 0.5 * p.striker_bonus_s * p.walk_speed_mps;
    let team = vec![at(1, 0.0, 0.0, RoleId::Striker, BALL), at(2, near_gain, 0.0, RoleId::Wing, BALL)];
    let roles = assign(&snapshot(team, BALL), Formation::StrikerTwoWings, &p);
    assert_eq!(role(&roles, 1), Some(RoleId::Striker));
    assert_eq!(role(&roles, 2), Some(RoleId::Wing));
    // Far nearer than the bonus is worth: robot 2 takes over.
    let far_gain = 2.0 * p.striker_bonus_s * p.walk_speed_mps;
    let team = vec![at(1, -far_gain, 0.0, RoleId::Striker, BALL), at(2, 0.0, 0.0, RoleId::Wing, BALL)];
    let roles = assign(&snapshot(team, BALL), Formation::StrikerTwoWings, &p);
    assert_eq!(role(&roles, 2), Some(RoleId::Striker));
    assert_eq!(role(&roles, 1), Some(RoleId::Wing));
}

/// Robot 1 the current striker 1 m behind robot 2 (a wing), both seeing the ball: far more than
/// the striker bonus is worth.
fn striker_far_behind(p: &AssignmentParams) -> Vec<Member> {
    let behind = 4.0 * p.striker_bonus_s * p.walk_speed_mps;
    vec![at(1, 0.5 - behind, 0.0, RoleId::Striker, BALL), at(2, 0.5, 0.0, RoleId::Wing, BALL)]
}

#[test]
fn a_robot_just_made_striker_keeps_the_role_for_the_minimum_hold() {
    let p = AssignmentParams { min_hold_s: 4.0, ..params() };
    let held = |seconds: f64| Some((RoleId::Striker, Duration::from_secs_f64(seconds)));
    let mut team = striker_far_behind(&p);
    team[0].planned = held(1.0);
    let roles = assign(&snapshot(team.clone(), BALL), Formation::StrikerTwoWings, &p);
    assert_eq!([role(&roles, 1), role(&roles, 2)], [Some(RoleId::Striker), Some(RoleId::Wing)], "held");
    team[0].planned = held(5.0);
    let roles = assign(&snapshot(team, BALL), Formation::StrikerTwoWings, &p);
    assert_eq!([role(&roles, 1), role(&roles, 2)], [Some(RoleId::Wing), Some(RoleId::Striker)], "hold over");
}

#[test]
fn a_striker_at_the_ball_keeps_the_role_whatever_the_estimates() {
    let p = params();
    let mut team = striker_far_behind(&p);
    team[0].behavior = Some(BehaviorId::Kick);
    let roles = assign(&snapshot(team.clone(), BALL), Formation::StrikerTwoWings, &p);
    assert_eq!(role(&roles, 1), Some(RoleId::Striker), "R-STR-5: near the ball by its behavior id");
    // Going to the ball is not near it.
    team[0].behavior = Some(BehaviorId::GoToBall);
    let roles = assign(&snapshot(team, BALL), Formation::StrikerTwoWings, &p);
    assert_eq!(role(&roles, 2), Some(RoleId::Striker));
}

#[test]
fn the_role_the_plans_gave_counts_before_the_lagging_role_id() {
    // The last plan made robot 2 striker; its id still shows Wing, robot 1's still Striker. The
    // bonus goes to robot 2, so the next plan does not undo the last one.
    let p = AssignmentParams { min_hold_s: 0.0, ..params() };
    let gain = 0.5 * p.striker_bonus_s * p.walk_speed_mps;
    let mut team = vec![at(1, 0.5 + gain, 0.0, RoleId::Striker, BALL), at(2, 0.5, 0.0, RoleId::Wing, BALL)];
    team[0].planned = Some((RoleId::Wing, Duration::from_millis(100)));
    team[1].planned = Some((RoleId::Striker, Duration::from_millis(100)));
    let roles = assign(&snapshot(team, BALL), Formation::StrikerTwoWings, &p);
    assert_eq!([role(&roles, 1), role(&roles, 2)], [Some(RoleId::Wing), Some(RoleId::Striker)]);
}

#[test]
fn a_fallen_robot_keeps_its_role_and_an_able_one_becomes_striker() {
    let fallen = Member { fallen: true, ..at(2, 0.9, 0.0, RoleId::Striker, BALL) };
    let standing_up = Member { behavior: Some(BehaviorId::StandUp), ..at(3, 0.8, 0.0, RoleId::Wing, BALL) };
    let team = vec![at(1, -2.0, 0.0, RoleId::Wing, BALL), fallen, standing_up];
    let roles = assign(&snapshot(team, BALL), Formation::StrikerWingSupporter, &params());
    assert_eq!(role(&roles, 2), Some(RoleId::Striker), "R-STR-4: unchanged while down");
    assert_eq!(role(&roles, 3), Some(RoleId::Wing), "R-STR-4: unchanged while standing up");
    assert_eq!(role(&roles, 1), Some(RoleId::Striker), "R-STR-3: an able striker");
}

#[test]
fn the_keeper_is_fixed_and_penalised_or_benched_robots_get_no_order() {
    let keeper = Member { keeper: true, ..at(1, 0.9, 0.0, RoleId::Goalkeeper, BALL) };
    let penalised = Member { penalised: true, ..at(2, 0.9, 0.0, RoleId::Striker, BALL) };
    let benched = Member { benched: true, ..at(3, 0.9, 0.0, RoleId::Benched, BALL) };
    let team = vec![keeper, penalised, benched, at(4, -2.0, 0.0, RoleId::Wing, BALL)];
    let roles = assign(&snapshot(team, BALL), Formation::StrikerTwoWings, &params());
    assert_eq!(role(&roles, 1), Some(RoleId::Goalkeeper));
    assert_eq!(role(&roles, 2), None);
    assert_eq!(role(&roles, 3), None);
    assert_eq!(role(&roles, 4), Some(RoleId::Striker));
}

#[test]
fn without_any_ball_ties_go_to_the_higher_number() {
    let blind =
        |robot| Member { ball_body: None, ball_age: None, pose: None, ..at(robot, 0.0, 0.0, RoleId::Wing, BALL) };
    let team = Snapshot { members: vec![blind(1), blind(2), blind(3)], ball: None, goalkeeper_subtree: false };
    let roles = assign(&team, Formation::StrikerTwoWings, &params());
    assert_eq!(role(&roles, 3), Some(RoleId::Striker));
    assert_eq!([role(&roles, 1), role(&roles, 2)], [Some(RoleId::Wing), Some(RoleId::Wing)]);
}

fn arbitrary_member(robot: u8) -> impl Strategy<Value = Member> {
    let roles = prop::sample::select(vec![RoleId::Striker, RoleId::Wing, RoleId::Supporter, RoleId::Inactive]);
    let behaviors =
        prop::sample::select(vec![BehaviorId::FindBall, BehaviorId::GoToBall, BehaviorId::StandUp, BehaviorId::Kick]);
    (roles, behaviors, any::<bool>(), 0u8..10, -3.0f64..3.0, -2.0f64..2.0, any::<bool>(), any::<bool>()).prop_map(
        move |(role, behavior, fallen, flags, x, y, sees, has_pose)| {
            let mut m = at(robot, x, y, role, BALL);
            m.behavior = Some(behavior);
            m.fallen = fallen && flags < 3;
            m.penalised = flags == 3;
            m.benched = flags == 4;
            m.keeper = flags == 5;
            if m.keeper {
                m.role = Some(RoleId::Goalkeeper);
            }
            if !sees {
                m.ball_body = None;
                m.ball_age = None;
            }
            if !has_pose {
                m.pose = None;
            }
            // Some robots were given a role by the plans (possibly another than they show).
            m.planned = match flags {
                6 => Some((RoleId::Striker, Duration::from_secs_f64(x.abs()))),
                7 => Some((RoleId::Wing, Duration::from_secs_f64(y.abs()))),
                _ => None,
            };
            m
        },
    )
}

fn arbitrary_team() -> impl Strategy<Value = Vec<Member>> {
    (1usize..=5).prop_flat_map(|n| (1..=n as u8).map(arbitrary_member).collect::<Vec<_>>())
}

proptest! {
    #[test]
    fn the_strategy_rules_hold_for_any_team(team in arbitrary_team(), two_wings in any::<bool>(), keeper_tree in any::<bool>()) {
        let formation = if two_wings { Formation::StrikerTwoWings } else { Formation::StrikerWingSupporter };
        let snapshot = Snapshot { members: team.clone(), ball: Some(BALL), goalkeeper_subtree: keeper_tree };
        let roles = assign(&snapshot, formation, &params());
        let able: Vec<&Member> = team.iter()
            .filter(|m| !(m.penalised || m.benched || m.is_down() || (keeper_tree && m.keeper)))
            .collect();
        // R-STR-3: exactly one able striker whenever an able field player exists.
        let able_strikers = able.iter().filter(|m| role(&roles, m.robot) == Some(RoleId::Striker)).count();
        prop_assert_eq!(able_strikers, usize::from(!able.is_empty()));
        for m in &team {
            let r = role(&roles, m.robot);
            if m.penalised || m.benched {
                prop_assert_eq!(r, None);
            } else if keeper_tree && m.keeper {
                prop_assert_eq!(r, Some(RoleId::Goalkeeper));
            } else if m.is_down() {
                prop_assert_eq!(r, m.role, "R-STR-4");
            } else {
                prop_assert!(matches!(r, Some(RoleId::Striker | RoleId::Wing | RoleId::Supporter)));
                prop_assert!(r != Some(RoleId::Goalkeeper));
            }
        }
        // Each lesser role once in wing + supporter (extra players are wings).
        if formation == Formation::StrikerWingSupporter {
            let supporters = able.iter().filter(|m| role(&roles, m.robot) == Some(RoleId::Supporter)).count();
            prop_assert_eq!(supporters, usize::from(able.len() >= 3));
        } else {
            prop_assert!(able.iter().all(|m| role(&roles, m.robot) != Some(RoleId::Supporter)));
        }
    }

    #[test]
    fn the_assignment_does_not_depend_on_the_order_of_the_members(team in arbitrary_team()) {
        let forward = Snapshot { members: team.clone(), ball: Some(BALL), goalkeeper_subtree: true };
        let mut reversed_members = team;
        reversed_members.reverse();
        let reversed = Snapshot { members: reversed_members, ..forward.clone() };
        prop_assert_eq!(
            assign(&forward, Formation::StrikerWingSupporter, &params()),
            assign(&reversed, Formation::StrikerWingSupporter, &params())
        );
    }
}
