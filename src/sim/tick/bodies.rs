//! The robots' bodies: one engine cycle each over its emulated bus, then what the body does
//! physically (falls, stand-ups, pick-ups).

use super::*;
use crate::world::odometry::OdometryStep;

impl World {
    pub(super) fn start_fall(&mut self, index: usize, cause: FallCause) {
        let physics = &self.config.physics;
        let robot = &mut self.robots[index];
        if robot.body.fall(physics, &mut robot.rng) {
            robot.down_since_ms.get_or_insert(self.ticks * self.dt_ms);
            match cause {
                FallCause::Push => robot.metrics.falls_pushed += 1,
                FallCause::Collision => robot.metrics.falls_collision += 1,
                FallCause::UnstableWalk => robot.metrics.falls_unstable += 1,
                FallCause::PowerOff => {}
            }
        }
    }

    pub(super) fn cycle_bodies(&mut self, now_ms: u64, dt: f64) {
        let mut physical = Vec::new();
        for index in 0..self.robots.len() {
            physical.clear();
            let unstable = {
                let robot = &mut self.robots[index];
                robot.body.cycle(dt, &self.config.physics, &mut robot.rng, &mut physical);
                let p = &self.config.physics;
                // The walk's speeds over about a step, as for the body velocity: the gait moves
                // the support foot by whole steps, and one cycle at a step boundary may carry
                // up to two cycles' share of a step, which is no faster walking.
                if dt > 0.0 {
                    let intended = robot.body.state.intended;
                    let alpha = (dt / p.velocity_smoothing_s).min(1.0);
                    let (sideways, rotation) = robot.walk_rates;
                    robot.walk_rates = (
                        sideways + alpha * (intended.left / dt - sideways),
                        rotation + alpha * (intended.turn / dt - rotation),
                    );
                }
                let (sideways, rotation) = robot.walk_rates;
                let draw = robot.rng.gen::<f64>();
                robot.body.standing()
                    && dt > 0.0
                    && rotation.abs() > p.unstable_rotation
                    && sideways.abs() > p.unstable_sideways
                    && draw < p.unstable_fall_rate * dt
            };
            if unstable {
                self.start_fall(index, FallCause::UnstableWalk);
            }
            for change in physical.iter().copied() {
                self.physical(index, change, now_ms);
            }
            let robot = &mut self.robots[index];
            let intended = robot.body.state.intended;
            robot.odometry = robot.odometry.step(OdometryStep {
                forward: intended.forward,
                left: intended.left,
                turn: intended.turn,
            });
            if robot.powered {
                if let Some(attachment) = robot.attachment.as_mut() {
                    for event in robot.body.events.iter().copied() {
                        attachment.body_event(event);
                    }
                    // What the robot's own engine concluded from its sensors (a robot whose
                    // engine runs in its own process makes these there).
                    if let Some(sensed) = robot.body.state.sensed {
                        attachment.body_sensors(BodySensors {
                            head_pan: robot.body.state.head_pan,
                            head_tilt: robot.body.state.head_tilt,
                            foot_pressure: sensed.foot_pressure,
                            fallen: sensed.fallen,
                            sensor_fault: sensed.sensor_fault,
                            odometry: robot.odometry,
                        });
                    }
                }
            }
        }
    }

    pub(super) fn physical(&mut self, index: usize, change: Physical, now_ms: u64) {
        match change {
            Physical::Landed(pose) => {
                self.robots[index].metrics.falls += 1;
                self.log_robot(index, MatchEvent::Fall(pose));
            }
            Physical::StoodUp => {
                let robot = &mut self.robots[index];
                robot.metrics.standups += 1;
                if let Some(since) = robot.down_since_ms.take() {
                    let down = now_ms.saturating_sub(since) as f64 / 1000.0;
                    robot.metrics.down_seconds += down;
                    robot.metrics.down_max_seconds = robot.metrics.down_max_seconds.max(down);
                }
                self.log_robot(index, MatchEvent::StoodUp);
            }
            Physical::WrongStandUp { pose, motion } => {
                self.robots[index].metrics.wrong_standups += 1;
                self.log_robot(index, MatchEvent::Hazard(format!("{motion:?} played lying {pose:?}")));
                let (team, number) = (self.robots[index].identity.team_number, self.robots[index].identity.number);
                self.invariants.violated(WRONG_STAND_UP, Timestamp::from_millis(now_ms), team, number, &self.log);
            }
            Physical::StandUpFailed => {
                self.robots[index].metrics.failed_standups += 1;
                self.log_robot(index, MatchEvent::StandUpFailed);
            }
            // Rolling from the side onto front or back is not a new fall.
            Physical::RolledOver(_) => {}
        }
    }
}
