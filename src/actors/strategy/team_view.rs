//! The team as one robot's strategy sees it (R-STR-1/2): its own ids and those its teammates
//! announce over the network, with the team queries whoHasBehavior and whoHasRole.
//!
//! Only players that take part in decisions are in the view: the robot itself and every
//! teammate that is alive (heard recently), not penalised and not benched.

use crate::vocabulary::ids::{BehaviorId, IdSet, RoleId};
use crate::world::WorldModel;

/// One player as the strategy sees it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Player {
    pub robot: u8,
    pub role: Option<RoleId>,
    pub behavior: Option<BehaviorId>,
    /// The robot reports lying on the floor.
    pub fallen: bool,
}

impl Player {
    /// Down or getting up: until its StandUp has succeeded it gets no new role (R-STR-4) and
    /// cannot carry an attack.
    pub fn is_down(&self) -> bool {
        self.fallen || self.behavior == Some(BehaviorId::StandUp)
    }

    /// R-STR-5: near the ball by its behavior id (go behind ball, dribble, kick), never by
    /// raw distance.
    pub fn near_ball(&self) -> bool {
        self.behavior.is_some_and(BehaviorId::is_near_ball)
    }

    /// Plays in the field subtree (the keeper has its own, R-STR-8).
    pub fn field_player(&self) -> bool {
        self.role != Some(RoleId::Goalkeeper)
    }

    pub fn has_role(&self, role: RoleId) -> bool {
        self.role == Some(role)
    }
}

/// The players taking part in decisions, ordered by robot number; `me` is among them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TeamView {
    pub me: u8,
    pub players: Vec<Player>,
}

impl TeamView {
    /// The view from `world` with this robot's own running ids.
    pub fn read(world: &WorldModel, own_ids: IdSet) -> TeamView {
        let me = Player {
            robot: world.me.number,
            role: own_ids.role,
            behavior: own_ids.behavior,
            fallen: world.sensors.fallen,
        };
        let mates = world
            .alive_teammates()
            .filter(|mate| !mate.penalised && !mate.benched && mate.robot != me.robot)
            .map(|mate| Player {
                robot: mate.robot,
                role: mate.ids.role,
                behavior: mate.ids.behavior,
                fallen: mate.fallen,
            });
        TeamView::new(me, mates)
    }

    pub fn new(me: Player, others: impl IntoIterator<Item = Player>) -> TeamView {
        let mut players: Vec<Player> = others.into_iter().filter(|p| p.robot != me.robot).collect();
        players.push(me);
        players.sort_by_key(|p| p.robot);
        TeamView { me: me.robot, players }
    }

    /// This robot.
    pub fn own(&self) -> Player {
        self.players.iter().copied().find(|p| p.robot == self.me).unwrap_or(Player {
            robot: self.me,
            role: None,
            behavior: None,
            fallen: false,
        })
    }

    /// The teammates in the view.
    pub fn others(&self) -> impl Iterator<Item = &Player> + '_ {
        self.players.iter().filter(move |p| p.robot != self.me)
    }

    /// whoHasBehavior (R-STR-2): the robot running behavior `id`; of several, the highest
    /// robot number (the tie rule of the strategies).
    pub fn who_has_behavior(&self, id: BehaviorId) -> Option<u8> {
        self.players.iter().rev().find(|p| p.behavior == Some(id)).map(|p| p.robot)
    }

    /// whoHasRole (R-STR-2): the robot playing role `id`; of several, the highest robot number.
    pub fn who_has_role(&self, id: RoleId) -> Option<u8> {
        self.players.iter().rev().find(|p| p.role == Some(id)).map(|p| p.robot)
    }

    /// Whether any field player shows a near-ball behavior id (R-STR-5).
    pub fn anyone_near_ball(&self) -> bool {
        self.players.iter().any(|p| p.field_player() && p.near_ball())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clock::Timestamp;
    use crate::vocabulary::robot::{Generation, RobotIdentity};
    use crate::world::TeammateState;

    fn mate(robot: u8, role: RoleId, behavior: BehaviorId) -> TeammateState {
        TeammateState {
            robot,
            ids: IdSet { motion: None, behavior: Some(behavior), role: Some(role), strategy: None },
            pose: None,
            ball: None,
            ball_age_ms: 0,
            fallen: false,
            sensor_fault: false,
            penalised: false,
            benched: false,
            heard_at: Timestamp::ZERO,
            lost: false,
        }
    }

    #[test]
    fn only_alive_unpenalised_unbenched_teammates_take_part() {
        let me = RobotIdentity { number: 2, team_number: 1, generation: Generation::Gen2009, goal_keeper: false };
        let mut world = WorldModel::new(me);
        world.teammates.insert(1, mate(1, RoleId::Striker, BehaviorId::Kick));
        world.teammates.insert(3, TeammateState { lost: true, ..mate(3, RoleId::Striker, BehaviorId::Kick) });
        world.teammates.insert(4, TeammateState { penalised: true, ..mate(4, RoleId::Wing, BehaviorId::SupportLeft) });
        world.teammates.insert(5, TeammateState { benched: true, ..mate(5, RoleId::Benched, BehaviorId::Stand) });
        let own = IdSet { behavior: Some(BehaviorId::SupportLeft), role: Some(RoleId::Wing), ..IdSet::default() };
        let view = TeamView::read(&world, own);
        assert_eq!(view.players.iter().map(|p| p.robot).collect::<Vec<_>>(), vec![1, 2]);
        assert_eq!(view.who_has_role(RoleId::Striker), Some(1));
        assert_eq!(view.who_has_behavior(BehaviorId::SupportLeft), Some(2));
        assert_eq!(view.who_has_behavior(BehaviorId::SupportRight), None);
        assert_eq!(view.who_has_role(RoleId::Supporter), None);
    }

    #[test]
    fn queries_break_ties_to_the_higher_robot_number() {
        let player =
            |robot, role, behavior| Player { robot, role: Some(role), behavior: Some(behavior), fallen: false };
        let view = TeamView::new(
            player(2, RoleId::Striker, BehaviorId::GoToBall),
            [player(3, RoleId::Striker, BehaviorId::GoToBall), player(1, RoleId::Striker, BehaviorId::FindBall)],
        );
        assert_eq!(view.who_has_role(RoleId::Striker), Some(3));
        assert_eq!(view.who_has_behavior(BehaviorId::GoToBall), Some(3));
        assert_eq!(view.who_has_behavior(BehaviorId::FindBall), Some(1));
        assert!(!view.anyone_near_ball());
    }

    #[test]
    fn standing_up_counts_as_down_and_near_ball_comes_from_the_id() {
        let standing_up = Player { robot: 1, role: None, behavior: Some(BehaviorId::StandUp), fallen: false };
        assert!(standing_up.is_down());
        let lying = Player { fallen: true, behavior: Some(BehaviorId::Kick), ..standing_up };
        assert!(lying.is_down());
        for (behavior, near) in [
            (BehaviorId::GoToBall, false),
            (BehaviorId::GoBehindBall, true),
            (BehaviorId::Dribble, true),
            (BehaviorId::Kick, true),
            (BehaviorId::SupportLeft, false),
        ] {
            assert_eq!(Player { behavior: Some(behavior), ..standing_up }.near_ball(), near, "{behavior:?}");
        }
    }
}
