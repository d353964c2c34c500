//! The engine's bus I/O: the sensor devices' reads, torque, and the read of every servo's
//! present state with its faults.

use super::*;

/// The fault a failed read stands for.
pub(super) fn fault_kind(error: &BusError) -> Option<ServoFaultKind> {
    error.fault_report().map(|r| r.kind).or(Some(ServoFaultKind::NoAnswer))
}

impl MotionEngine {
    /// This cycle's sensor reads. Without working foot modules (the 2008 body, or a module
    /// silent) the feet come from the ankle pitch servos' load as last read (seed §4.1.3).
    pub(super) fn sense(&mut self, bus: &mut dyn ServoBus, dt: f64) -> BodyInputs {
        let events = &mut self.report.events;
        let mut inputs = self.sensors.read(bus, dt, |report| events.push(BodyEvent::SensorFault(report)));
        if inputs.feet.is_none() {
            let load = |leg: &LegServos| self.present.get(leg.ankle_pitch).map_or(0, |s| s.load);
            inputs.feet = Some(crate::hw::sensors::driver::feet_from_ankle_loads(
                [load(&self.legs[0]), load(&self.legs[1])],
                self.config.fall.ankle_load_standing,
                self.config.fall.foot_loaded_n,
                f64::from(TORQUE_MAX),
            ));
        }
        self.inputs = inputs;
        inputs
    }

    /// Torque limits that changed since they were last sent: one SYNC_WRITE.
    pub(super) fn send_torque(&mut self, bus: &mut dyn ServoBus) {
        if self.torque == self.torque_sent {
            return;
        }
        let mut entries = [0u8; MAX_SERVOS * 3];
        let mut count = 0;
        for ((&id, &torque), slot) in self.layout.ids.iter().zip(&self.torque).zip(entries.chunks_exact_mut(3)) {
            let [low, high] = torque.min(TORQUE_MAX).to_le_bytes();
            slot.copy_from_slice(&[id, low, high]);
            count += 1;
        }
        let data = entries.get(..count * 3).unwrap_or(&[]);
        if bus.sync_write_raw(address::TORQUE_LIMIT, 2, data).is_ok() {
            self.torque_sent.copy_from_slice(&self.torque);
        }
    }

    /// Reads every servo; a new fault becomes one `ServoFault` event.
    pub(super) fn read_all(&mut self, bus: &mut dyn ServoBus) {
        let mut results = [Err(BusError::NoAnswer { id: 0 }); MAX_SERVOS];
        bus.read_states(self.layout.ids.get(..MAX_SERVOS).unwrap_or(&self.layout.ids), &mut results);
        for index in 0..self.layout.len() {
            let Some(&id) = self.layout.ids.get(index) else { continue };
            let Some(&result) = results.get(index) else { continue };
            let fault = match result {
                Ok(state) => {
                    if let Some(slot) = self.present.get_mut(index) {
                        *slot = state;
                    }
                    if let Some(slot) = self.present_positions.get_mut(index) {
                        *slot = state.position;
                    }
                    None
                }
                Err(error) => fault_kind(&error),
            };
            let before = self.faults.get(index).copied().flatten();
            if fault.is_some() && fault != before {
                if let Some(kind) = fault {
                    self.report.events.push(BodyEvent::ServoFault(ServoFaultReport { servo_id: id, kind }));
                }
            }
            if let Some(slot) = self.faults.get_mut(index) {
                *slot = fault;
            }
        }
    }
}
