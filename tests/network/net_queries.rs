//! The strategy's synchronous team queries: the robot itself counts, lost and penalised
//! teammates do not, ties go to the higher robot number.

use csbp::clock::Timestamp;
use csbp::net::team::queries::{count_role, who_has_behavior, who_has_role};
use csbp::vocabulary::ids::{BehaviorId, IdSet, RoleId};
use csbp::vocabulary::robot::{Generation, RobotIdentity};
use csbp::world::{TeammateState, WorldModel};

fn mate(robot: u8, role: RoleId, behavior: BehaviorId, lost: bool, penalised: bool) -> TeammateState {
    TeammateState {
        robot,
        ids: IdSet { role: Some(role), behavior: Some(behavior), ..IdSet::default() },
        pose: None,
        ball: None,
        ball_age_ms: 0,
        fallen: false,
        sensor_fault: false,
        penalised,
        benched: false,
        heard_at: Timestamp::ZERO,
        lost,
    }
}

fn world(me: u8, mates: Vec<TeammateState>) -> WorldModel {
    let mut world = WorldModel::new(RobotIdentity {
        number: me,
        team_number: 1,
        generation: Generation::Gen2009,
        goal_keeper: false,
    });
    for m in mates {
        world.teammates.insert(m.robot, m);
    }
    world
}

fn own(role: RoleId, behavior: BehaviorId) -> IdSet {
    IdSet { role: Some(role), behavior: Some(behavior), ..IdSet::default() }
}

#[test]
fn ties_go_to_the_higher_robot_number_and_the_robot_itself_counts() {
    let w = world(3, vec![mate(1, RoleId::Striker, BehaviorId::GoToBall, false, false)]);
    let me = own(RoleId::Striker, BehaviorId::Kick);
    assert_eq!(who_has_role(&w, &me, RoleId::Striker), Some(3));
    assert_eq!(who_has_behavior(&w, &me, BehaviorId::GoToBall), Some(1));
    assert_eq!(who_has_behavior(&w, &me, BehaviorId::Kick), Some(3));
    assert_eq!(who_has_behavior(&w, &me, BehaviorId::Dribble), None);
    assert_eq!(count_role(&w, &me, RoleId::Striker), 2);
}

#[test]
fn lost_and_penalised_teammates_are_left_out() {
    let w = world(
        1,
        vec![
            mate(2, RoleId::Striker, BehaviorId::GoToBall, true, false),
            mate(3, RoleId::Striker, BehaviorId::GoToBall, false, true),
        ],
    );
    let me = own(RoleId::Wing, BehaviorId::SupportLeft);
    assert_eq!(who_has_role(&w, &me, RoleId::Striker), None);
    assert_eq!(who_has_behavior(&w, &me, BehaviorId::GoToBall), None);
    let mut penalised_me = w.clone();
    penalised_me.game.penalised = true;
    assert_eq!(who_has_role(&penalised_me, &me, RoleId::Wing), None, "a penalised robot is out too");
    assert_eq!(who_has_role(&w, &me, RoleId::Wing), Some(1));
}
