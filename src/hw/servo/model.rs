//! The three Dynamixel models the robots use, with their data (spec §1, seed fig. 1.2/1.6) and
//! the unit conversions of the control table (protocol notes §2).

use serde::{Deserialize, Serialize};

/// A servo model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum ServoModel {
    #[serde(rename = "AX-12")]
    Ax12,
    #[serde(rename = "RX-28")]
    Rx28,
    #[serde(rename = "RX-64")]
    Rx64,
}

/// Positions 0..=1023 span 300°, 512 is the centre.
pub const POSITION_RANGE_DEGREES: f64 = 300.0;
pub const POSITION_MAX: u16 = 1023;
pub const POSITION_CENTRE: u16 = 512;
/// One moving-speed / present-speed unit, in rpm.
pub const SPEED_UNIT_RPM: f64 = 0.111;
/// Largest moving-speed value; 0 means "as fast as the model can".
pub const SPEED_MAX: u16 = 1023;
/// Largest torque / load magnitude (100 %); load bit 10 gives the direction.
pub const TORQUE_MAX: u16 = 1023;
pub const LOAD_DIRECTION_BIT: u16 = 1 << 10;

impl ServoModel {
    pub const ALL: [ServoModel; 3] = [ServoModel::Ax12, ServoModel::Rx28, ServoModel::Rx64];

    /// The model number at control-table address 0.
    pub fn model_number(self) -> u16 {
        match self {
            ServoModel::Ax12 => 12,
            ServoModel::Rx28 => 28,
            ServoModel::Rx64 => 64,
        }
    }

    pub fn from_model_number(number: u16) -> Option<ServoModel> {
        ServoModel::ALL.into_iter().find(|m| m.model_number() == number)
    }

    pub fn name(self) -> &'static str {
        match self {
            ServoModel::Ax12 => "AX-12",
            ServoModel::Rx28 => "RX-28",
            ServoModel::Rx64 => "RX-64",
        }
    }

    /// Mass in grams.
    pub fn mass_grams(self) -> f64 {
        match self {
            ServoModel::Ax12 => 55.0,
            ServoModel::Rx28 => 72.0,
            ServoModel::Rx64 => 125.0,
        }
    }

    /// Maximum torque as the thesis lists it (16.5 / 28.3 / 64.4 "Nm"); the ROBOTIS data sheets
    /// give the same numbers in kgf·cm, which is what the servos deliver.
    pub fn max_torque_rating(self) -> f64 {
        match self {
            ServoModel::Ax12 => 16.5,
            ServoModel::Rx28 => 28.3,
            ServoModel::Rx64 => 64.4,
        }
    }

    /// The supply voltage the torque rating is given at.
    pub fn rated_voltage(self) -> f64 {
        match self {
            ServoModel::Ax12 => 10.0,
            ServoModel::Rx28 => 12.0,
            ServoModel::Rx64 => 15.0,
        }
    }

    /// Stall torque in N·m (the rating read as kgf·cm).
    pub fn stall_torque_newton_metres(self) -> f64 {
        self.max_torque_rating() * 0.098_066_5
    }

    /// No-load time for 60°, seconds.
    pub fn seconds_per_60_degrees(self) -> f64 {
        match self {
            ServoModel::Ax12 => 0.196,
            ServoModel::Rx28 => 0.167,
            ServoModel::Rx64 => 0.188,
        }
    }

    /// No-load speed in rad/s.
    pub fn no_load_speed_radians_per_second(self) -> f64 {
        (60.0f64).to_radians() / self.seconds_per_60_degrees()
    }

    /// No-load speed in moving-speed units (≈ 460 AX-12, 539 RX-28, 479 RX-64).
    pub fn no_load_speed_units(self) -> u16 {
        let rpm = 60.0 / (6.0 * self.seconds_per_60_degrees());
        (rpm / SPEED_UNIT_RPM).round() as u16
    }

    /// No-load speed in position steps per second.
    pub fn no_load_steps_per_second(self) -> f64 {
        speed_units_to_steps_per_second(f64::from(self.no_load_speed_units()))
    }
}

impl std::fmt::Display for ServoModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Position steps per second for a speed in moving-speed units.
pub fn speed_units_to_steps_per_second(units: f64) -> f64 {
    // units · 0.111 rpm · 360 °/rev / 60 s/min / (300/1024 °/step)
    units * SPEED_UNIT_RPM * 6.0 / (POSITION_RANGE_DEGREES / 1024.0)
}

/// Moving-speed units for a speed in position steps per second.
pub fn steps_per_second_to_speed_units(steps_per_second: f64) -> f64 {
    steps_per_second * (POSITION_RANGE_DEGREES / 1024.0) / (SPEED_UNIT_RPM * 6.0)
}

/// The joint angle of a position, radians from the centre (positive towards 1023).
pub fn position_to_radians(position: u16) -> f64 {
    (f64::from(position) - f64::from(POSITION_CENTRE)) * (POSITION_RANGE_DEGREES / 1024.0).to_radians()
}

/// The nearest position to a joint angle (radians from the centre), clamped to 0..=1023.
pub fn radians_to_position(angle: f64) -> u16 {
    let steps = angle / (POSITION_RANGE_DEGREES / 1024.0).to_radians() + f64::from(POSITION_CENTRE);
    if steps.is_nan() {
        return POSITION_CENTRE;
    }
    round_half_away(steps).clamp(0.0, f64::from(POSITION_MAX)) as u16
}

/// Below this magnitude an `f64` has a fractional part and truncates exactly through `i64`.
const EXACT_TRUNCATION: f64 = 4_503_599_627_370_496.0; // 2^52

/// `x.round()` (halves away from zero) without the library call the baseline x86-64 target
/// makes for it; equal to it for every value except that `-0.0` may come out as `0.0` (the same
/// integer). Used where positions, speeds and loads are rounded every cycle for every servo.
pub fn round_half_away(x: f64) -> f64 {
    if x.abs() < EXACT_TRUNCATION {
        let truncated = (x as i64) as f64;
        let fraction = x - truncated;
        if fraction >= 0.5 {
            truncated + 1.0
        } else if fraction <= -0.5 {
            truncated - 1.0
        } else {
            truncated
        }
    } else {
        x.round()
    }
}

/// `x.ceil()` without the library call; equal to it except that `-0.0` may come out as `0.0`.
pub fn ceil_up(x: f64) -> f64 {
    if x.abs() < EXACT_TRUNCATION {
        let truncated = (x as i64) as f64;
        if x > truncated {
            truncated + 1.0
        } else {
            truncated
        }
    } else {
        x.ceil()
    }
}

/// A signed load (−1023..=1023, positive = counter-clockwise) as the control table encodes it:
/// magnitude in bits 0–9, direction in bit 10.
pub fn encode_load(load: i32) -> u16 {
    let magnitude = load.unsigned_abs().min(u32::from(TORQUE_MAX)) as u16;
    if load < 0 {
        magnitude | LOAD_DIRECTION_BIT
    } else {
        magnitude
    }
}

/// The signed load of a present-load / present-speed register value.
pub fn decode_load(raw: u16) -> i32 {
    let magnitude = i32::from(raw & 0x3FF);
    if raw & LOAD_DIRECTION_BIT != 0 {
        -magnitude
    } else {
        magnitude
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_numbers_round_trip() {
        for model in ServoModel::ALL {
            assert_eq!(ServoModel::from_model_number(model.model_number()), Some(model));
        }
        assert_eq!(ServoModel::from_model_number(29), None);
    }

    #[test]
    fn no_load_speeds_follow_the_data_sheet() {
        // 0.167 s/60° = 59.88 rpm = 539.5 units for the RX-28.
        assert_eq!(ServoModel::Rx28.no_load_speed_units(), 539);
        assert_eq!(ServoModel::Ax12.no_load_speed_units(), 460);
        assert_eq!(ServoModel::Rx64.no_load_speed_units(), 479);
        assert!(
            ServoModel::Rx28.no_load_speed_radians_per_second() > ServoModel::Ax12.no_load_speed_radians_per_second()
        );
    }

    #[test]
    fn positions_and_loads_convert() {
        assert_eq!(radians_to_position(0.0), 512);
        assert_eq!(radians_to_position(position_to_radians(800)), 800);
        assert_eq!(radians_to_position(100.0), 1023);
        assert_eq!(decode_load(encode_load(-300)), -300);
        assert_eq!(encode_load(-1), 0x401);
        let steps = speed_units_to_steps_per_second(100.0);
        assert!((steps_per_second_to_speed_units(steps) - 100.0).abs() < 1e-9);
    }

    #[test]
    fn fast_rounding_matches_the_library() {
        let mut values = vec![0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, 0.49999999999999994, -0.49999999999999994];
        values.extend([1023.5, 1e15 + 0.5, 4_503_599_627_370_495.5, 4_503_599_627_370_497.0, 1e300, -1e300]);
        values.extend([f64::INFINITY, f64::NEG_INFINITY, f64::MIN_POSITIVE, 1.0 - f64::EPSILON / 2.0]);
        for step in -40_000..=40_000 {
            values.push(f64::from(step) * 0.0625 + 1e-13 * f64::from(step % 7));
            values.push(f64::from(step) * 0.037);
        }
        for x in values {
            assert_eq!(round_half_away(x), x.round(), "round {x}");
            assert_eq!(ceil_up(x), x.ceil(), "ceil {x}");
        }
        assert!(round_half_away(f64::NAN).is_nan() && ceil_up(f64::NAN).is_nan());
    }
}
