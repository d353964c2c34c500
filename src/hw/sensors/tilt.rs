//! The body's tilt from the IMU: the gyro's pitch and roll rates integrated, pulled towards the
//! accelerometer's gravity direction with the time constant `tilt_filter_s` (a complementary
//! filter: the gyro follows a fall at once, the accelerometer removes the gyro's drift).

use super::imu::ImuReading;
use crate::hw::walk::Tilt;
use crate::world::hypot::hypot;

/// The tilt the accelerometer says (valid at rest): pitch positive leaning forwards, roll
/// positive leaning to the left (the frame of [`Tilt`]).
pub fn tilt_of_gravity(reading: &ImuReading) -> Option<Tilt> {
    let a = reading.acceleration();
    if hypot(hypot(a.x, a.y), a.z) < 1e-6 {
        return None;
    }
    Some(Tilt { pitch: (-a.x).atan2(hypot(a.z, a.y)), roll: (-a.y).atan2(a.z) })
}

/// The filter's state.
#[derive(Debug, Clone, Copy, Default)]
pub struct TiltEstimator {
    tilt: Option<Tilt>,
}

impl TiltEstimator {
    /// One reading `dt` seconds after the last; the estimate.
    pub fn update(&mut self, reading: &ImuReading, dt: f64, time_constant: f64) -> Tilt {
        let gravity = tilt_of_gravity(reading);
        let rate = reading.angular_rate();
        let Some(previous) = self.tilt else {
            let start = gravity.unwrap_or_default();
            self.tilt = Some(start);
            return start;
        };
        // A positive Y rate pitches forwards; a positive X rate rolls to the right.
        let predicted = Tilt { pitch: previous.pitch + rate.y * dt, roll: previous.roll - rate.x * dt };
        let weight = if time_constant > 0.0 { (dt / (dt + time_constant)).clamp(0.0, 1.0) } else { 1.0 };
        let tilt = match gravity {
            Some(g) => Tilt {
                pitch: predicted.pitch + weight * (g.pitch - predicted.pitch),
                roll: predicted.roll + weight * (g.roll - predicted.roll),
            },
            None => predicted,
        };
        let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
        let tilt = Tilt { pitch: finite(tilt.pitch), roll: finite(tilt.roll) };
        self.tilt = Some(tilt);
        tilt
    }

    /// Forget the estimate (the IMU stopped answering).
    pub fn reset(&mut self) {
        self.tilt = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::sensors::imu::{BodyVector, GRAVITY};

    #[test]
    fn gravity_gives_the_lean_and_the_gyro_follows_a_fall() {
        let pitch: f64 = 0.4;
        let leaning = ImuReading::from_physical(
            BodyVector::default(),
            BodyVector { x: -GRAVITY * pitch.sin(), y: 0.0, z: GRAVITY * pitch.cos() },
            120,
        );
        let tilt = tilt_of_gravity(&leaning).unwrap_or_default();
        assert!((tilt.pitch - pitch).abs() < 0.02 && tilt.roll.abs() < 0.02, "{tilt:?}");
        // Falling forwards at 3 rad/s with the accelerometer still saying upright.
        let mut estimator = TiltEstimator::default();
        let upright = BodyVector { x: 0.0, y: 0.0, z: GRAVITY };
        estimator.update(&ImuReading::from_physical(BodyVector::default(), upright, 120), 0.01, 1.0);
        let falling = ImuReading::from_physical(BodyVector { x: 0.0, y: 3.0, z: 0.0 }, upright, 120);
        let mut tilt = Tilt::default();
        for _ in 0..20 {
            tilt = estimator.update(&falling, 0.01, 1.0);
        }
        assert!(tilt.pitch > 0.5, "{tilt:?}");
    }
}
