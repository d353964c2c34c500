//! The reference opponent: distributed role assignment by **estimated time to reach the ball**,
//! with hysteresis, and **position-based supporting roles** — the scheme today's strong RoboCup
//! teams describe in their public team reports and code-release documentation (B-Human,
//! HULKs). Written from those descriptions, not from their code.
//!
//! Every robot computes the whole team's assignment from its own world model (its own pose and
//! ball, its teammates' broadcast poses and ball sightings) and takes its own part; robots that
//! see the same team state agree without extra messages.
//!
//! 1. **Striker**: the able field player with the lowest estimate
//!    `distance to ball / walk speed + |bearing| / turn speed (+ ball not seen) (+ position unknown)`;
//!    the current striker's estimate is `striker_bonus_s` lower, and a current striker at the
//!    ball (near-ball behavior id) keeps the role (hysteresis against oscillation). Ties go to
//!    the higher robot number.
//! 2. **Supporting roles by position**: of the others, the one whose pose lies nearest its
//!    defensive spot (`role.defender_spots`) relative to its distance to the ball becomes
//!    Defender (exactly one), the others Wing (beside the ball). The current holder's cost is
//!    `keep_bonus_m` lower. A team of striker + one other keeps that one back as Defender.
//!
//! Robots that are down keep their role (R-STR-4, in [`super::team_strategy`]) and are left out;
//! a robot whose position is unknown has the `no_position_penalty_s` estimate.

use serde::{Deserialize, Serialize};

use super::team_view::TeamView;
use crate::actors::role::params::by_robot_number;
use crate::clock::Timestamp;
use crate::config::{Validate, Validation};
use crate::vocabulary::ids::RoleId;
use crate::world::{FieldPosition, Pose, WorldModel};

/// `[planning.strategy.time_to_ball]`: the reference opponent's estimate and hysteresis.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeToBallParams {
    pub walk_speed_mps: f64,
    pub turn_speed_radps: f64,
    /// Added when the robot's own ball sighting is older than `ball_seen_max_age_s`.
    pub ball_not_seen_penalty_s: f64,
    pub ball_seen_max_age_s: f64,
    /// The estimate of a robot whose pose (or the ball) is unknown.
    pub no_position_penalty_s: f64,
    /// Hysteresis: the current striker's estimate is this much lower, seconds.
    pub striker_bonus_s: f64,
    /// Hysteresis: the current Defender's (or Wing's) position cost is this much lower, metres.
    pub keep_bonus_m: f64,
}

impl TimeToBallParams {
    /// The values of `configs/defaults/planning.toml`.
    pub const fn fallback() -> Self {
        TimeToBallParams {
            walk_speed_mps: 0.25,
            turn_speed_radps: 1.0,
            ball_not_seen_penalty_s: 3.0,
            ball_seen_max_age_s: 2.0,
            no_position_penalty_s: 20.0,
            striker_bonus_s: 3.0,
            keep_bonus_m: 0.5,
        }
    }
}

impl Validate for TimeToBallParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.walk_speed_mps, 0.01, 2.0);
        crate::check_range!(v, self.turn_speed_radps, 0.01, 10.0);
        crate::check_range!(v, self.ball_not_seen_penalty_s, 0.0, 60.0);
        crate::check_range!(v, self.ball_seen_max_age_s, 0.1, 30.0);
        crate::check_range!(v, self.no_position_penalty_s, 0.0, 600.0);
        crate::check_range!(v, self.striker_bonus_s, 0.0, 60.0);
        crate::check_range!(v, self.keep_bonus_m, 0.0, 10.0);
    }
}

/// Where one player is, as this robot knows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub robot: u8,
    pub pose: Option<Pose>,
    /// Its own ball sighting is fresh.
    pub sees_ball: bool,
}

/// The positions the assignment reads: every player's placement and the team ball.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FieldView {
    pub placements: Vec<Placement>,
    /// The own sighting, else the freshest one a teammate shares.
    pub ball: Option<FieldPosition>,
}

impl FieldView {
    pub fn read(world: &WorldModel, now: Timestamp, params: &TimeToBallParams) -> FieldView {
        let fresh_ms = (params.ball_seen_max_age_s * 1000.0) as u128;
        let own_fresh = world.own_ball.seen_at.is_some_and(|seen| now.since(seen).as_millis() <= fresh_ms);
        let mut placements = vec![Placement { robot: world.me.number, pose: world.own_pose(), sees_ball: own_fresh }];
        for mate in world.alive_teammates().filter(|m| m.robot != world.me.number) {
            let age = u128::from(mate.ball_age_ms) + now.since(mate.heard_at).as_millis();
            placements.push(Placement {
                robot: mate.robot,
                pose: mate.pose,
                sees_ball: mate.ball.is_some() && age <= fresh_ms,
            });
        }
        let shared = world
            .alive_teammates()
            .filter_map(|mate| mate.ball.map(|ball| (mate.ball_age_ms, std::cmp::Reverse(mate.robot), ball)))
            .min_by_key(|(age, robot, _)| (*age, *robot))
            .map(|(_, _, ball)| ball);
        FieldView { placements, ball: world.own_ball.field.filter(|_| own_fresh).or(shared).or(world.own_ball.field) }
    }

    fn placement(&self, robot: u8) -> Option<&Placement> {
        self.placements.iter().find(|p| p.robot == robot)
    }
}

/// Estimated seconds for `robot` to reach the ball (before hysteresis).
pub fn time_to_ball(field: &FieldView, robot: u8, params: &TimeToBallParams) -> f64 {
    let Some(placement) = field.placement(robot) else { return params.no_position_penalty_s };
    let eta = match (placement.pose, field.ball) {
        (Some(pose), Some(ball)) => {
            let relative = pose.to_body(ball);
            relative.distance() / params.walk_speed_mps + relative.angle().abs() / params.turn_speed_radps
        }
        _ => params.no_position_penalty_s,
    };
    eta + if placement.sees_ball { 0.0 } else { params.ball_not_seen_penalty_s }
}

/// The lowest by `score`, ties to the higher robot number.
fn lowest(candidates: impl Iterator<Item = u8>, score: impl Fn(u8) -> f64) -> Option<u8> {
    candidates
        .map(|robot| (score(robot), robot))
        .min_by(|(a, ra), (b, rb)| a.total_cmp(b).then(rb.cmp(ra)))
        .map(|(_, r)| r)
}

/// This robot's role in PLAYING.
pub fn decide(
    view: &TeamView,
    field: &FieldView,
    defender_spots: &[FieldPosition],
    params: &TimeToBallParams,
) -> RoleId {
    let me = view.own();
    if me.is_down() {
        return me.role.unwrap_or(RoleId::Inactive);
    }
    let able: Vec<_> = view.players.iter().filter(|p| p.field_player() && !p.is_down()).copied().collect();
    let current = |robot: u8| able.iter().find(|p| p.robot == robot).and_then(|p| p.role);
    // 1. The striker.
    let at_ball = able.iter().filter(|p| p.has_role(RoleId::Striker) && p.near_ball()).map(|p| p.robot);
    let eta = |robot: u8| time_to_ball(field, robot, params);
    let striker = lowest(at_ball, eta).or_else(|| {
        lowest(able.iter().map(|p| p.robot), |robot| {
            eta(robot) - if current(robot) == Some(RoleId::Striker) { params.striker_bonus_s } else { 0.0 }
        })
    });
    if striker == Some(me.robot) {
        return RoleId::Striker;
    }
    // 2. One Defender by position, the others Wing.
    let position = |robot: u8| field.placement(robot).and_then(|p| p.pose).map(|pose| pose.position);
    let to_ball = |robot: u8| match (position(robot), field.ball) {
        (Some(at), Some(ball)) => at.distance(ball),
        _ => 0.0,
    };
    let to_spot = |robot: u8| position(robot).map_or(0.0, |at| at.distance(by_robot_number(defender_spots, robot)));
    let cost = |robot: u8| {
        // How much better suited to defend than to support.
        let bonus = match current(robot) {
            Some(RoleId::Defender) => -params.keep_bonus_m,
            Some(RoleId::Wing) => params.keep_bonus_m,
            _ => 0.0,
        };
        to_spot(robot) - to_ball(robot) + bonus
    };
    let others = able.iter().map(|p| p.robot).filter(|robot| Some(*robot) != striker);
    match lowest(others, cost) {
        Some(defender) if defender == me.robot => RoleId::Defender,
        _ => RoleId::Wing,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actors::strategy::team_view::Player;
    use crate::vocabulary::ids::BehaviorId;

    fn player(robot: u8, role: RoleId, behavior: BehaviorId) -> Player {
        Player { robot, role: Some(role), behavior: Some(behavior), fallen: false }
    }

    fn at(robot: u8, x: f64, y: f64) -> Placement {
        Placement { robot, pose: Some(Pose { position: FieldPosition::new(x, y), heading: 0.0 }), sees_ball: true }
    }

    const SPOTS: [FieldPosition; 1] = [FieldPosition::new(-2.0, 0.0)];

    fn roles(team: &[Player], field: &FieldView) -> Vec<RoleId> {
        let params = TimeToBallParams::fallback();
        team.iter().map(|me| decide(&TeamView::new(*me, team.iter().copied()), field, &SPOTS, &params)).collect()
    }

    #[test]
    fn the_nearest_to_the_ball_strikes_the_one_nearest_its_defensive_spot_defends() {
        let team = [
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            player(2, RoleId::Wing, BehaviorId::SupportRight),
            player(3, RoleId::Wing, BehaviorId::SupportLeft),
        ];
        let field = FieldView {
            placements: vec![at(1, 0.5, 0.0), at(2, -1.8, 0.2), at(3, 0.0, 1.0)],
            ball: Some(FieldPosition::new(1.0, 0.0)),
        };
        assert_eq!(roles(&team, &field), vec![RoleId::Striker, RoleId::Defender, RoleId::Wing]);
    }

    #[test]
    fn the_current_striker_keeps_the_role_within_its_bonus_and_always_at_the_ball() {
        let ball = Some(FieldPosition::new(1.0, 0.0));
        // Robot 3 is 0.5 m (2 s) further than robot 1 but is the striker: it keeps it.
        let field = FieldView { placements: vec![at(1, 0.5, 0.0), at(2, -1.8, 0.0), at(3, 0.0, 0.0)], ball };
        let team = [
            player(1, RoleId::Wing, BehaviorId::SupportLeft),
            player(2, RoleId::Defender, BehaviorId::HoldSpot),
            player(3, RoleId::Striker, BehaviorId::GoToBall),
        ];
        assert_eq!(roles(&team, &field), vec![RoleId::Wing, RoleId::Defender, RoleId::Striker]);
        // 4 m further (16 s): the nearer robot takes over.
        let far = FieldView { placements: vec![at(1, 0.5, 0.0), at(2, -1.8, 0.0), at(3, -3.0, 0.0)], ball };
        assert_eq!(roles(&team, &far)[0], RoleId::Striker);
        // ... unless the striker is at the ball by its behavior id.
        let team = [team[0], team[1], player(3, RoleId::Striker, BehaviorId::Dribble)];
        assert_eq!(roles(&team, &far), vec![RoleId::Wing, RoleId::Defender, RoleId::Striker]);
    }

    #[test]
    fn a_fallen_player_keeps_its_role_and_is_left_out() {
        let fallen = Player { fallen: true, ..player(1, RoleId::Striker, BehaviorId::StandUp) };
        let team = [
            fallen,
            player(2, RoleId::Defender, BehaviorId::HoldSpot),
            player(3, RoleId::Wing, BehaviorId::SupportLeft),
        ];
        let field = FieldView {
            placements: vec![at(1, 0.9, 0.0), at(2, -1.8, 0.0), at(3, 0.0, 1.0)],
            ball: Some(FieldPosition::new(1.0, 0.0)),
        };
        assert_eq!(roles(&team, &field), vec![RoleId::Striker, RoleId::Defender, RoleId::Striker]);
    }
}
