//! What a test wants the body's sensors to feel, written into the emulated chain's devices the
//! engine reads over the bus: the foot modules' cells from the feet (toes on cells 1 and 2,
//! heel on 3 and 4), the IMU from the tilt (at rest: gravity only), and for a body without
//! foot modules the ankle pitch servos' load (the foot-servo test).

use csbp::hw::bus::emulated::EmulatedChain;
use csbp::hw::engine::MotionEngine;
use csbp::hw::sensors::foot_pressure::{LEFT_FOOT_ID, RIGHT_FOOT_ID};
use csbp::hw::sensors::imu::{GRAVITY, IMU_ID};
use csbp::hw::sensors::{BodyVector, FootReading, ImuReading};
use csbp::hw::walk::{BodyInputs, FootPressure};

fn cells(foot: FootPressure) -> FootReading {
    let mn = |newtons: f64| (newtons.max(0.0) * 500.0).round() as u16;
    let (front, back) = (mn(foot.front), mn(foot.back));
    FootReading { cells_mn: [front, front, back, back], centre: (front + back > 0).then_some((127, 127)) }
}

pub fn feel(engine: &MotionEngine, chain: &mut EmulatedChain, inputs: &BodyInputs) {
    let feet = inputs.feet.unwrap_or_default();
    let _ = chain.set_foot_reading(LEFT_FOOT_ID, cells(feet.left));
    let _ = chain.set_foot_reading(RIGHT_FOOT_ID, cells(feet.right));
    if chain.sensor(LEFT_FOOT_ID).is_none() {
        // The engine reads 2 N (foot_loaded_n) at a load share of 0.05 (ankle_load_standing).
        for (name, foot) in [("left_ankle_pitch", feet.left), ("right_ankle_pitch", feet.right)] {
            let layout = engine.layout();
            let Some(id) = layout.index_of(name).and_then(|i| layout.ids.get(i).copied()) else { continue };
            let sign = if foot.front >= foot.back { 1.0 } else { -1.0 };
            let _ = chain.set_external_load(id, -sign * (foot.total() / 40.0).min(1.0));
        }
        // The servos' present load shows an external load after a step of their physics.
        chain.step(std::time::Duration::from_millis(1));
    }
    let tilt = inputs.tilt.unwrap_or_default();
    let force = BodyVector {
        x: -GRAVITY * tilt.pitch.sin() * tilt.roll.cos(),
        y: -GRAVITY * tilt.roll.sin(),
        z: GRAVITY * tilt.pitch.cos() * tilt.roll.cos(),
    };
    let _ = chain.set_imu_reading(IMU_ID, ImuReading::from_physical(BodyVector::default(), force, 120));
}
