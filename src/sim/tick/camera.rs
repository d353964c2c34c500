//! Camera frames: at each robot's camera rate, its percepts (perception mode `model`) or its
//! rendered frame (mode `rendered`; the analytic percepts are then not computed at all), either
//! delivered `perception.delivery_cycles` body cycles after the exposure.

use super::*;
use crate::sim::attachment::CameraImage;

impl World {
    pub(super) fn camera_frames(&mut self, now_ms: u64) {
        if self.cameras.is_some() {
            self.rendered_frames(now_ms);
            return;
        }
        let radius = self.config.physics.robot_radius;
        let positions: Vec<Option<AbsolutePosition>> =
            self.robots.iter().map(|r| (!r.removed).then_some(r.body.pose.position)).collect();
        for index in 0..self.robots.len() {
            if self.robots[index].next_frame_ms > now_ms {
                continue;
            }
            let period = self.robots[index].camera.frame_period_ms();
            let others: Vec<(AbsolutePosition, f64)> = positions
                .iter()
                .enumerate()
                .filter_map(|(i, p)| p.filter(|_| i != index).map(|p| (p, radius)))
                .collect();
            let end = self.end_of(self.robots[index].team);
            let ball = self.ball_in_play.then_some(self.ball.position);
            let robot = &mut self.robots[index];
            robot.next_frame_ms += period;
            if !robot.powered {
                continue;
            }
            let at = Timestamp::from_millis(now_ms);
            let blind = robot.blind_until.is_some_and(|until| now_ms < until);
            let percepts = if blind || robot.removed || robot.body.down() {
                // A blind camera, a robot off the field, or one lying on the floor: no detections.
                Percepts { frame_time: at, ..Percepts::default() }
            } else {
                let state = robot.body.state;
                let viewer = Viewer {
                    pose: robot.body.pose,
                    head: HeadAngles { pan: state.head_pan, tilt: state.head_tilt },
                    feet: Some((
                        BodyPosition::new(state.left_foot.x, state.left_foot.y),
                        BodyPosition::new(state.right_foot.x, state.right_foot.y),
                    )),
                };
                let scene = Scene { field: &self.field, ball, ball_radius: self.config.ball.radius, robots: &others };
                let mut percepts = robot.camera.frame(at, &viewer, &scene, &mut robot.rng);
                if let Some(localisation) = robot.localisation.as_mut() {
                    percepts.localisation = Some(localisation.estimate(robot.body.pose, end, &mut robot.rng));
                }
                percepts
            };
            let due = self.ticks + u64::from(self.config.perception.delivery_cycles);
            self.percepts_on_the_way.push_back((due, index, percepts));
        }
        // The percepts due now, exposed `perception.delivery_cycles` ago: the camera's readout
        // and transfer take as long as for a rendered frame.
        while let Some(&(due, index, _)) = self.percepts_on_the_way.front() {
            if due > self.ticks {
                break;
            }
            let Some((_, _, percepts)) = self.percepts_on_the_way.pop_front() else { break };
            let Some(robot) = self.robots.get_mut(index).filter(|robot| robot.powered) else { continue };
            robot.metrics.frames += 1;
            if let Some(attachment) = robot.attachment.as_mut() {
                attachment.camera_frame(percepts);
            }
        }
    }
}

impl World {
    /// Mode `rendered`: each due robot's camera exposes a frame, also while it falls or lies
    /// (the camera then looks where the leaning head points); the frame is rendered on the
    /// render threads while the match goes on and reaches the robot `perception.delivery_cycles`
    /// body cycles later (the camera's readout and transfer). A blind camera, a robot off the
    /// field and one powered off expose no frame; the robot keeps what it saw last, as with a
    /// camera that stops delivering.
    fn rendered_frames(&mut self, now_ms: u64) {
        let Some(mut cameras) = self.cameras.take() else { return };
        let due = cameras.begin_cycle();
        for index in 0..self.robots.len() {
            let robot = &mut self.robots[index];
            if robot.next_frame_ms > now_ms {
                continue;
            }
            robot.next_frame_ms += robot.camera.frame_period_ms();
            let blind = robot.blind_until.is_some_and(|until| now_ms < until);
            if !robot.powered || blind || robot.removed || robot.attachment.is_none() {
                continue;
            }
            let end = self.end_of(self.robots[index].team);
            let robot = &mut self.robots[index];
            let pose = robot.body.pose;
            let pose_oracle = robot.localisation.as_mut().map(|l| l.estimate(pose, end, &mut robot.rng));
            cameras.expose(self, index, pose_oracle);
        }
        // The frames due now, once this cycle's shots are queued: the render threads (and this
        // one, while it waits) take those on while the robots read these.
        for exposed in cameras.developed_before(due) {
            let frame = match exposed.frame {
                Ok(frame) => frame,
                Err(error) => {
                    tracing::warn!(%error, robot = exposed.robot, "camera frame not rendered");
                    continue;
                }
            };
            let Some(robot) = self.robots.get_mut(exposed.robot).filter(|robot| robot.powered) else { continue };
            robot.metrics.frames += 1;
            if let Some(attachment) = robot.attachment.as_mut() {
                attachment.camera_image(CameraImage { frame, pose_oracle: exposed.pose_oracle });
            }
        }
        self.cameras = Some(cameras);
    }
}
