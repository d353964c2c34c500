//! `[planning.strategy]`: the named parameters of the Strategy-level scenarios (R-STR-*).
//! Each is documented in `configs/defaults/planning.toml`.

use serde::{Deserialize, Serialize};

use super::time_to_ball::TimeToBallParams;
use crate::config::{Validate, Validation};

/// Who races the striker when nobody has been near the ball for `race_timeout_s` (R-STR-6/7).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Racers {
    /// The best-placed wing (or supporter) only, one racer at a time (csbp's default).
    BestPlaced,
    /// Every wing (and supporter): "both wings become strikers" (seed §4.4.1, the thesis).
    AllWings,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrategyParams {
    /// R-STR-6/7: when no field player has shown a near-ball behavior id for this long (ball
    /// far from the striker, striker unable to continue), the best-placed wing (or supporter)
    /// races the striker to the ball, one racer at a time, seconds.
    pub race_timeout_s: f64,
    /// Hysteresis (R-ARCH-9): a robot keeps a role at least this long before it gives it up
    /// for a lesser one (striker → wing, wing ↔ supporter). Taking over as striker when no
    /// able striker is left (R-STR-3) is never delayed, seconds.
    pub min_role_hold_s: f64,
    /// R-STR-6/7: when the striker is down or gone, only the best-placed wing or supporter
    /// takes over (one striker, not a race of all); if after this long there is still no able
    /// striker (the robots' views disagree on the successor), all of them take over, seconds.
    pub successor_grace_s: f64,
    /// At a kick-off, the field player placed nearest the ball is striker at once and the others
    /// start as wings (no race). Off: all start as striker and race (R-STR-6 as the thesis has it).
    pub kick_off_striker_from_table: bool,
    /// Two or more able strikers, as one of them sees it, for this long: all but the one
    /// furthest on its way to the ball (by behavior id, R-STR-5; equal: the higher robot
    /// number) give way, so a race nobody wins at once still ends with one striker, seconds.
    pub striker_collapse_s: f64,
    /// Who races when the race is due: the best placed only, or all wings (the thesis).
    pub racers: Racers,
    /// The collapse rule above on; off: strikers that have not reached the ball all stay
    /// strikers until one does (the thesis).
    pub striker_collapse: bool,
    /// The reference opponent (`strategy = "time_to_ball"`).
    pub time_to_ball: TimeToBallParams,
}

impl StrategyParams {
    /// The values of `configs/defaults/planning.toml`, for when that file cannot be read
    /// (a test keeps the two equal).
    pub const fn fallback() -> Self {
        StrategyParams {
            race_timeout_s: 20.0,
            min_role_hold_s: 1.0,
            successor_grace_s: 1.0,
            kick_off_striker_from_table: false,
            striker_collapse_s: 2.0,
            racers: Racers::BestPlaced,
            striker_collapse: true,
            time_to_ball: TimeToBallParams::fallback(),
        }
    }
}

impl Validate for StrategyParams {
    fn validate(&self, v: &mut Validation) {
        crate::check_range!(v, self.race_timeout_s, 0.0, 120.0);
        crate::check_range!(v, self.min_role_hold_s, 0.0, 60.0);
        crate::check_range!(v, self.successor_grace_s, 0.0, 1.8);
        crate::check_range!(v, self.striker_collapse_s, 0.5, 30.0);
        v.section("time_to_ball", &self.time_to_ball);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fallback_is_the_defaults_file_and_valid() {
        let layers = crate::config::default_layers().expect("defaults parse");
        let planning: crate::actors::params::PlanningParams = layers.section("planning").expect("planning parses");
        assert_eq!(planning.strategy, StrategyParams::fallback());
        let mut v = Validation::default();
        planning.strategy.validate(&mut v);
        assert!(v.into_problems().is_empty());
    }
}
