//! Faults injected on schedule (kill, revive, push, blind, loss, partition, servo faults).

use super::*;
use crate::sim::faults::SensorFault;

impl World {
    pub(super) fn apply_faults(&mut self, now_ms: u64) {
        while let Some(fault) = self.faults.get(self.next_fault).cloned() {
            if (fault.at_s * 1000.0).round() as u64 > now_ms {
                break;
            }
            self.next_fault += 1;
            self.log.record_match(Timestamp::from_millis(now_ms), 0, 0, MatchEvent::Fault(fault.text.clone()));
            let find = |world: &World, r: crate::sim::faults::RobotRef| world.find(r.team, r.number);
            match fault.kind {
                FaultKind::Kill(r) => {
                    if let Some(i) = find(self, r) {
                        self.power(i, false);
                    }
                }
                FaultKind::Revive(r) => {
                    if let Some(i) = find(self, r) {
                        self.power(i, true);
                    }
                }
                FaultKind::Push(r) => {
                    if let Some(i) = find(self, r) {
                        let p = self.rng.gen::<f64>();
                        if p < self.config.physics.push_fall_probability {
                            self.start_fall(i, FallCause::Push);
                        }
                    }
                }
                // The same draw as an undirected push; the direction decides how it falls.
                FaultKind::PushToward { robot, direction, speed } => {
                    if let Some(i) = find(self, robot) {
                        let p = self.rng.gen::<f64>();
                        if p < self.config.physics.push_fall_probability {
                            self.start_fall(i, FallCause::Push);
                            self.robots[i].body.pushed_towards(direction, speed);
                        }
                    }
                }
                FaultKind::Blind { robot, until_s } => {
                    if let Some(i) = find(self, robot) {
                        self.robots[i].blind_until = Some(until_s.map_or(u64::MAX, |t| (t * 1000.0).round() as u64));
                    }
                }
                FaultKind::Loss(p) => self.network.borrow_mut().set_loss(p),
                FaultKind::Partition { team, left, right, until_s } => {
                    let team = team.and_then(|t| (0..2).find(|&i| self.is_team(i, t)).map(|i| self.teams[i].number));
                    let until = Timestamp::from_millis((until_s * 1000.0).round() as u64);
                    self.network.borrow_mut().add_partition(Partition { team, left, right, until });
                }
                FaultKind::Servo { robot, servo_id } => {
                    if let Some(i) = find(self, robot) {
                        self.robots[i].body.hardware.fail_servo(servo_id);
                    }
                }
                FaultKind::Sensor { robot, device_id, fault } => {
                    if let Some(i) = find(self, robot) {
                        let body = &mut self.robots[i].body;
                        match fault {
                            SensorFault::Silent => body.hardware.fail_servo(device_id),
                            SensorFault::Damaged => body.hardware.corrupt_device(device_id),
                            SensorFault::StuckCell(cell) => {
                                if let Some(model) = body.sensors.as_mut() {
                                    model.stick(device_id, cell);
                                }
                            }
                        }
                    }
                }
            }
        }
    }

    pub(super) fn power(&mut self, index: usize, on: bool) {
        let robot = &mut self.robots[index];
        if robot.powered == on {
            return;
        }
        robot.powered = on;
        robot.body.power(on);
        self.network.borrow_mut().set_powered(robot.endpoint, on);
        if !on {
            robot.metrics.falls += 1;
            robot.down_since_ms.get_or_insert(self.ticks * self.dt_ms);
            self.log_robot(index, MatchEvent::Fall(crate::vocabulary::body::LyingPose::Prone));
        }
    }
}
