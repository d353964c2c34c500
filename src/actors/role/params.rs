//! `[planning.role]`: the named parameters of the Role-level scenarios (R-ROLE-*).
//! Each is documented in `configs/defaults/planning.toml`.

use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};
use crate::world::FieldPosition;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoleParams {
    /// Half the field length: the opponent goal's centre is at (this, 0) in the field frame, metres.
    pub field_half_length_m: f64,
    /// Half the field width (positions in the tables must lie inside), metres.
    pub field_half_width_m: f64,
    /// Striker (R-ROLE-1, R-BEH-5): the distance to the opponent goal from which it shoots;
    /// farther away it dribbles to this distance first, metres.
    pub shot_distance_m: f64,
    /// Striker: dribble only when the goal is farther than the shot distance plus this margin,
    /// so a robot just outside the shot distance shoots instead of starting a dribble, metres.
    pub dribble_margin_m: f64,
    /// Supporter (R-ROLE-3): walk straight to the ball first (GoToPosition) when it is farther
    /// than this; nearer, start SupportFront at once, metres.
    pub supporter_go_to_ball_min_m: f64,
    /// Loop guard (R-ARCH-9): this many behavior ends without virtual time passing means the
    /// state machine is spinning (e.g. every behavior fails at once); the role stands still
    /// until its next tick and starts over.
    pub loop_guard_ends: u32,
    /// The roles' tick period: how long the loop guard pauses, seconds.
    pub tick_s: f64,
    /// READY (KickOffPosition): field players' positions when we have the kick-off; entry i is
    /// robot number i + 1, robots beyond the table take the last entry.
    pub kick_off_ours: Vec<FieldPosition>,
    /// READY: field players' positions when the opponent (or nobody: drop ball) has the kick-off.
    pub kick_off_theirs: Vec<FieldPosition>,
    /// READY: the goalkeeper's position (R-ROLE-4), and its spot in the goal.
    pub keeper_position: FieldPosition,
    /// Baseline `static` (Defender): the defensive spot by robot number, as the kick-off tables.
    pub defender_spots: Vec<FieldPosition>,
}

impl RoleParams {
    fn inside(&self, p: FieldPosition) -> bool {
        p.x.is_finite()
            && p.y.is_finite()
            && p.x.abs() <= self.field_half_length_m
            && p.y.abs() <= self.field_half_width_m
    }

    /// The values of `configs/defaults/planning.toml`, for when that file cannot be read
    /// (a test keeps the two equal).
    pub fn fallback() -> Self {
        let at = FieldPosition::new;
        RoleParams {
            field_half_length_m: 3.0,
            field_half_width_m: 2.0,
            shot_distance_m: 5.0,
            dribble_margin_m: 0.3,
            supporter_go_to_ball_min_m: 0.8,
            loop_guard_ends: 8,
            tick_s: 1.0,
            kick_off_ours: vec![at(-0.25, 0.0), at(-0.8, 0.9), at(-0.8, -0.9)],
            kick_off_theirs: vec![at(-0.8, 0.0), at(-1.2, 0.9), at(-1.2, -0.9)],
            keeper_position: at(-2.8, 0.0),
            defender_spots: vec![at(-2.2, 0.0), at(-1.6, 0.8), at(-1.6, -0.8)],
        }
    }

    /// The opponent goal's centre in the field frame.
    pub fn opponent_goal(&self) -> FieldPosition {
        FieldPosition::new(self.field_half_length_m, 0.0)
    }
}

impl Validate for RoleParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.field_half_length_m, 1.0, 10.0);
        crate::check_range!(v, self.field_half_width_m, 1.0, 10.0);
        crate::check_range!(v, self.shot_distance_m, 0.2, 6.0);
        crate::check_range!(v, self.dribble_margin_m, 0.0, 2.0);
        crate::check_range!(v, self.supporter_go_to_ball_min_m, 0.0, 6.0);
        crate::check_range!(v, self.loop_guard_ends, 2, 1000);
        crate::check_range!(v, self.tick_s, 0.05, 10.0);
        // Each table: at least one position, all inside the field, all in the own half.
        let table_rules = |table: &[FieldPosition]| {
            [
                (!table.is_empty(), "at least one position"),
                (table.iter().all(|p| self.inside(*p)), "positions inside the field"),
                (table.iter().all(|p| p.x <= 0.0), "positions in the own half (x <= 0)"),
            ]
        };
        for (holds, message) in table_rules(&self.kick_off_ours) {
            crate::check_rule!(v, self.kick_off_ours, holds, message);
        }
        for (holds, message) in table_rules(&self.kick_off_theirs) {
            crate::check_rule!(v, self.kick_off_theirs, holds, message);
        }
        for (holds, message) in table_rules(&self.defender_spots) {
            crate::check_rule!(v, self.defender_spots, holds, message);
        }
        crate::check_rule!(v, self.keeper_position, self.inside(self.keeper_position), "a position inside the field");
        crate::check_rule!(v, self.keeper_position, self.keeper_position.x < 0.0, "a position in the own half (x < 0)");
    }
}

/// Entry `number - 1` of a position table, or its last entry for robots beyond it.
pub fn by_robot_number(table: &[FieldPosition], number: u8) -> FieldPosition {
    let index = usize::from(number.max(1) - 1);
    table.get(index).or(table.last()).copied().unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fallback_is_the_defaults_file_and_valid() {
        let layers = crate::config::default_layers().expect("defaults parse");
        let planning: crate::actors::params::PlanningParams = layers.section("planning").expect("planning parses");
        assert_eq!(planning.role, RoleParams::fallback());
        let mut v = Validation::default();
        planning.role.validate(&mut v);
        assert!(v.into_problems().is_empty());
    }

    #[test]
    fn positions_outside_the_field_or_in_the_opponent_half_are_rejected() {
        let mut params = RoleParams::fallback();
        params.kick_off_ours[0] = FieldPosition::new(0.5, 0.0);
        params.defender_spots.clear();
        params.keeper_position = FieldPosition::new(-3.5, 0.0);
        let mut v = Validation::default();
        v.section("role", &params);
        let keys: Vec<String> = v.into_problems().into_iter().map(|p| p.key).collect();
        assert!(keys.contains(&"role.kick_off_ours".to_string()), "{keys:?}");
        assert!(keys.contains(&"role.defender_spots".to_string()), "{keys:?}");
        assert!(keys.contains(&"role.keeper_position".to_string()), "{keys:?}");
    }

    #[test]
    fn robots_beyond_the_table_take_its_last_entry() {
        let table = [FieldPosition::new(-0.3, 0.0), FieldPosition::new(-1.0, 1.0)];
        assert_eq!(by_robot_number(&table, 1), table[0]);
        assert_eq!(by_robot_number(&table, 2), table[1]);
        assert_eq!(by_robot_number(&table, 7), table[1]);
        assert_eq!(by_robot_number(&[], 3), FieldPosition::default());
    }
}
