//! What a cycle reports: every servo's goal and state, the events, the walk's state.

use super::*;

/// One servo in the cycle report.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct ServoReport {
    pub id: u8,
    /// Goal position sent this cycle.
    pub goal: u16,
    /// Present position / speed / load as last read.
    pub present: ServoState,
    /// The servo's fault in this cycle's read (None: answered cleanly).
    pub fault: Option<ServoFaultKind>,
}

/// The events of one cycle (fixed capacity, no allocation).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventList {
    items: [Option<BodyEvent>; MAX_EVENTS],
    len: usize,
    /// Events beyond the capacity (lost).
    pub overflow: u32,
}

impl EventList {
    pub(super) fn push(&mut self, event: BodyEvent) {
        match self.items.get_mut(self.len) {
            Some(slot) => {
                *slot = Some(event);
                self.len += 1;
            }
            None => self.overflow += 1,
        }
    }

    pub(super) fn clear(&mut self) {
        *self = EventList::default();
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    pub fn iter(&self) -> impl Iterator<Item = BodyEvent> + '_ {
        self.items.iter().take(self.len).filter_map(|e| *e)
    }
}

/// What the sensors said in one cycle, as the engine used it.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct SensorState {
    /// The feet's pressure (from the foot modules, or the ankle servos without them).
    pub feet: Option<FeetPressure>,
    /// The tilt (IMU), if the body has one and it answers.
    pub tilt: Option<Tilt>,
    /// Each foot (left, right) carries weight: the walk's foot contacts.
    pub contact: [bool; 2],
    /// Some sensor device has a fault now (the engine runs degraded).
    pub fault: bool,
    /// The foot modules answer (false: the feet come from the ankle servos).
    pub foot_modules: bool,
}

/// What one cycle did: the events, the intended odometry and the servos' state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleReport {
    /// Cycles since the engine was made (1 for the first).
    pub cycle: u64,
    pub mode: EngineMode,
    pub events: EventList,
    /// Body displacement the walk intended in this cycle (body frame).
    pub odometry: Odometry,
    /// The intended displacement integrated since the engine started (a reader that polls
    /// the reports now and then takes the difference of two readings and loses no cycle).
    pub travelled: crate::world::odometry::Odometry,
    /// The filtered walk speed.
    pub walk_speed: WalkSpeed,
    pub phase: Option<GaitPhase>,
    /// Head target (pan, tilt) in radians.
    pub head: (f64, f64),
    /// Head (pan, tilt) in radians where the head servos are: their present positions as last
    /// read (what a camera frame is stamped with; the target leads it while the head turns).
    pub head_present: (f64, f64),
    /// Servos in profile order; `servo_count` are valid.
    pub servos: [ServoReport; MAX_SERVOS],
    pub servo_count: usize,
    /// The SYNC_WRITE of this cycle failed (the reads still ran).
    pub write_error: Option<BusError>,
    /// The sensors of this cycle.
    pub sensors: SensorState,
}

impl CycleReport {
    pub(super) fn empty() -> Self {
        CycleReport {
            cycle: 0,
            mode: EngineMode::Ready,
            events: EventList::default(),
            odometry: Odometry::default(),
            travelled: crate::world::odometry::Odometry::default(),
            walk_speed: WalkSpeed::ZERO,
            phase: None,
            head: (0.0, 0.0),
            head_present: (0.0, 0.0),
            servos: [ServoReport::default(); MAX_SERVOS],
            servo_count: 0,
            write_error: None,
            sensors: SensorState::default(),
        }
    }

    pub fn servos(&self) -> &[ServoReport] {
        self.servos.get(..self.servo_count).unwrap_or(&[])
    }

    /// The robot is down (falling in a controlled way, or lying): what it tells its world
    /// model and its teammates.
    pub fn fallen(&self) -> bool {
        matches!(self.mode, EngineMode::Falling(_) | EngineMode::Lying(_))
    }
}

impl MotionEngine {
    pub(super) fn finish_report(&mut self) {
        self.report.cycle = self.cycles;
        self.report.mode = self.mode;
        let step = self.report.odometry;
        self.report.travelled = self.report.travelled.step(crate::world::odometry::OdometryStep {
            forward: step.forward,
            left: step.left,
            turn: step.turn,
        });
        self.report.walk_speed = self.filter.current();
        self.report.phase = self.gait.phase();
        self.report.head = (self.head.pan, self.head.tilt);
        // A head servo that did not answer this cycle has no present position to trust (it may
        // never have answered): its target stands in.
        let present = |servo: Option<usize>| {
            servo.and_then(|servo| {
                if self.faults.get(servo).copied().flatten().is_some() {
                    return None;
                }
                let position = self.present.get(servo)?.position;
                Some(self.layout.angle_of(servo, position, self.offsets.of(servo)))
            })
        };
        self.report.head_present = (
            present(self.head_servos.0).unwrap_or(self.head.pan),
            present(self.head_servos.1).unwrap_or(self.head.tilt),
        );
        let loaded = self.config.fall.foot_loaded_n;
        self.report.sensors = SensorState {
            feet: self.inputs.feet,
            tilt: self.inputs.tilt,
            contact: self.inputs.feet.map_or([false; 2], |f| [f.left.total() >= loaded, f.right.total() >= loaded]),
            fault: self.sensors.faulty(),
            foot_modules: self.sensors.has_feet() && self.inputs.feet.is_some() && self.sensors.feet_answering(),
        };
        for (index, slot) in self.report.servos.iter_mut().enumerate().take(self.layout.len()) {
            slot.goal = self.goals.get(index).map(|g| g.position).unwrap_or(0);
            slot.present = self.present.get(index).copied().unwrap_or_default();
            slot.fault = self.faults.get(index).copied().flatten();
        }
    }
}

#[cfg(test)]
mod tests {
    use std::time::Duration;

    use crate::hw::bus::emulated::EmulatedChain;
    use crate::hw::config::HardwareConfig;
    use crate::hw::engine::MotionEngine;
    use crate::hw::motion::{BodyLayout, MotionLibrary};
    use crate::hw::servo::profile::BodyProfile;
    use crate::vocabulary::body::BodyCommand;
    use crate::vocabulary::robot::Generation;

    #[test]
    fn the_head_is_reported_where_its_servos_are_while_it_turns_towards_its_target() {
        let profile = BodyProfile::shipped(Generation::Gen2009).unwrap();
        let config: HardwareConfig = crate::config::default_layers().unwrap().section("hardware").unwrap();
        let layout = BodyLayout::from_profile(&profile);
        let motions = MotionLibrary::shipped(&layout).unwrap();
        let mut engine = MotionEngine::new(&profile, &config, motions, None).unwrap();
        let mut chain = EmulatedChain::for_body(&profile);
        engine.command(BodyCommand::Head { pan: 0.8, tilt: 0.3 });
        for _ in 0..5 {
            engine.cycle(0.01, &mut chain);
            chain.step(Duration::from_millis(10));
        }
        let report = *engine.last_report();
        let pan = layout.index_of("head_pan").unwrap();
        let id = layout.ids[pan];
        let measured = layout.angle_of(pan, report.servos()[pan].present.position, 0.0);
        assert!((report.head_present.0 - measured).abs() < 1e-9, "{:?} vs {measured}", report.head_present);
        assert!(
            report.head.0 - report.head_present.0 > 0.2,
            "still turning: {:?} {:?}",
            report.head,
            report.head_present
        );
        // Read this cycle, from the servo that is there.
        let now = layout.angle_of(pan, chain.servo(id).unwrap().present_position(), 0.0);
        assert!((now - measured).abs() < 0.1, "{now} vs {measured}");
    }
}
