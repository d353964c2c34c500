//! How much virtual time to run for the wall-clock time that passed, under the page's speed
//! control (real speed, ×N, paused, single steps). Pure arithmetic: the caller measures the
//! real time (on its real-time thread) and advances the simulation's clock by the answer.

use std::time::Duration;

use super::command::{SimSpeed, ViewerCommand};

#[derive(Debug, Clone, PartialEq)]
pub struct Pacer {
    pub speed: SimSpeed,
    /// Virtual time one single step advances.
    pub step_ms: u64,
    pending_steps: u64,
    /// Virtual microseconds owed but not yet handed out (below one millisecond).
    carry_us: f64,
}

impl Pacer {
    pub fn new(speed: SimSpeed, step_ms: u64) -> Pacer {
        Pacer { speed, step_ms: step_ms.max(1), pending_steps: 0, carry_us: 0.0 }
    }

    /// Takes the speed commands (SetSpeed, Step); true if the command was one of them.
    pub fn apply(&mut self, command: &ViewerCommand) -> bool {
        match command {
            ViewerCommand::SetSpeed(speed) => {
                self.speed = *speed;
                self.carry_us = 0.0;
                true
            }
            ViewerCommand::Step => {
                // A step only makes sense while paused; at speed it is already running.
                if self.speed == SimSpeed::Paused {
                    self.pending_steps += 1;
                }
                true
            }
            _ => false,
        }
    }

    /// Virtual milliseconds to run now, `real` after the previous call.
    pub fn advance(&mut self, real: Duration) -> u64 {
        let steps = std::mem::take(&mut self.pending_steps) * self.step_ms;
        let owed = self.carry_us + real.as_secs_f64() * 1e6 * self.speed.factor();
        let whole_ms = (owed / 1e3).floor();
        self.carry_us = owed - whole_ms * 1e3;
        steps + whole_ms as u64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_scale_virtual_time_and_steps_only_run_while_paused() {
        let mut pacer = Pacer::new(SimSpeed::RealTime, 33);
        assert_eq!(pacer.advance(Duration::from_micros(33_400)), 33);
        assert_eq!(pacer.advance(Duration::from_micros(33_600)), 34, "fractions carry over");
        pacer.apply(&ViewerCommand::SetSpeed(SimSpeed::Faster(4)));
        assert_eq!(pacer.advance(Duration::from_millis(100)), 400);
        pacer.apply(&ViewerCommand::SetSpeed(SimSpeed::Paused));
        assert_eq!(pacer.advance(Duration::from_secs(5)), 0);
        assert!(pacer.apply(&ViewerCommand::Step));
        pacer.apply(&ViewerCommand::Step);
        assert_eq!(pacer.advance(Duration::from_millis(10)), 66);
        assert_eq!(pacer.advance(Duration::from_millis(10)), 0);
        assert!(!pacer.apply(&ViewerCommand::Seek { time_ms: 0 }));
    }
}
