//! What the world records of itself: ground-truth samples in the log, and the invariants of a
//! match.

use super::*;

impl World {
    pub(super) fn log_truth(&self, now_ms: u64) {
        let period = ((self.config.invariants.truth_log_period_s * 1000.0).round() as u64).max(1);
        if now_ms % period >= self.dt_ms {
            return;
        }
        let cm = |v: f64| (v * 100.0).round() as i32;
        let robots = self
            .robots
            .iter()
            .map(|r| {
                (cm(r.body.pose.position.x), cm(r.body.pose.position.y), (r.body.pose.heading * 1000.0).round() as i32)
            })
            .collect();
        let ball = (cm(self.ball.position.x), cm(self.ball.position.y));
        self.log.record_match(Timestamp::from_millis(now_ms), 0, 0, MatchEvent::GroundTruth { ball, robots });
    }

    pub(super) fn check_invariants(&mut self, at: Timestamp) {
        // The ball must be on the field whenever the referee is not replacing it (SET and
        // PLAYING): whether the world still rolls it or took it out of play without a referee
        // decision.
        let outside = self.field.exit(self.ball.position, self.config.ball.radius).is_some();
        if outside && !self.referee.replacing_ball() {
            self.invariants.violated(BALL_OUTSIDE_FIELD, at, 0, 0, &self.log);
        }
        let oversize = self.network.borrow().stats().oversize;
        while self.reported_oversize < oversize {
            self.reported_oversize += 1;
            self.invariants.violated(PACKET_TOO_LONG, at, 0, 0, &self.log);
        }
        let playing = self.referee.state.phase == crate::world::GamePhase::Playing;
        self.invariants.check_ball(at, playing, self.ball.position, &self.log);
        for index in 0..self.robots.len() {
            let r = &self.robots[index];
            let key = (r.identity.team_number, r.identity.number);
            let behavior =
                if playing && r.powered && !r.removed { self.behaviors.borrow().get(&key).copied() } else { None };
            let (position, ball) = (r.body.pose.position, self.ball.position);
            self.invariants.check_progress(at, key.0, key.1, behavior, position, ball, &self.log);
        }
    }
}
