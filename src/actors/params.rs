//! `[planning]` configuration: the named parameters of the scenario library.
//! Each is documented in `configs/defaults/planning.toml`.

use serde::{Deserialize, Serialize};

use crate::config::{Validate, Validation};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlanningParams {
    /// R-EXT-3: deliver the fall straight from the real-time loop to the Role level.
    pub fall_event: bool,
    /// Weight of the old value when filtering measured object positions (R-BEH-11).
    pub position_filter_old_weight: f64,
    /// Period of the strategy's re-evaluation, seconds.
    pub strategy_period_s: f64,
    /// `[planning.role]`: the Role-level scenarios (R-ROLE-*).
    pub role: crate::actors::role::RoleParams,
    /// `[planning.strategy]`: the Strategy-level scenarios (R-STR-*).
    pub strategy: crate::actors::strategy::StrategyParams,
    /// `[planning.motion]`: the Motion-level scenarios (R-MOT-*).
    pub motion: crate::actors::motion::MotionParams,
    /// `[planning.behavior]`: the behaviors (R-BEH-*).
    pub behavior: crate::actors::behavior::BehaviorParams,
}

impl Validate for PlanningParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.position_filter_old_weight, 0.0, 0.99);
        crate::check_range!(v, self.strategy_period_s, 0.01, 10.0);
        v.section("role", &self.role);
        v.section("strategy", &self.strategy);
        v.section("motion", &self.motion);
        v.section("behavior", &self.behavior);
    }
}

impl Default for PlanningParams {
    /// The values of `configs/defaults/planning.toml` (for tests that build robots by hand).
    fn default() -> Self {
        crate::config::default_layers().and_then(|layers| layers.section::<PlanningParams>("planning")).unwrap_or_else(
            |_| PlanningParams {
                fall_event: true,
                position_filter_old_weight: 0.1,
                strategy_period_s: 0.5,
                role: crate::actors::role::RoleParams::fallback(),
                strategy: crate::actors::strategy::StrategyParams::fallback(),
                motion: crate::actors::motion::MotionParams::default(),
                behavior: crate::actors::behavior::BehaviorParams::default(),
            },
        )
    }
}
