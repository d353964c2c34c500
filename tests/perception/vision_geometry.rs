//! Seed eq. 4.1 from pixels: a ball straight ahead of the body, seen with the head panned to
//! either side, is found at the same body position; the head's pan moves it in the image only.

use csbp::clock::Timestamp;
use csbp::hw::camera::{CameraFrame, HeadJoints};
use csbp::vision::hand_made::hand_made_table;
use csbp::vision::{Vision, VisionConfig};

use crate::painter::{self, Scene, MOUNT};

pub fn vision(width: u32, height: u32) -> Vision {
    Vision::new(VisionConfig::shipped().unwrap(), hand_made_table(), painter::fisheye(width, height), MOUNT)
}

#[test]
fn a_ball_straight_ahead_is_at_the_same_body_position_with_the_head_panned_60_degrees_either_way() {
    let vision = vision(640, 480);
    let scene = Scene { ball: painter::ball_at(1.0, 0.0), ..Scene::default() };
    let mut found = Vec::new();
    for pan in [-60f64.to_radians(), 0.0, 60f64.to_radians()] {
        let head = HeadJoints { pan, tilt: 0.35 };
        let frame = CameraFrame { exposure: Timestamp::ZERO, image: scene.paint(&vision.lens, head), head };
        let (percepts, detections) = vision.see(&frame).unwrap();
        let ball = percepts.ball.unwrap_or_else(|| panic!("pan {pan}: no ball in {detections:?}"));
        // Panned left, the ball straight ahead is right of the image centre, and the other way.
        assert!(pan == 0.0 || ball.image.x.signum() == pan.signum(), "pan {pan}: image {:?}", ball.image);
        let error = (ball.body.x - 1.0).hypot(ball.body.y);
        assert!(error < 0.04, "pan {pan}: body {:?}, {error:.3} m off", ball.body);
        found.push(ball.body);
    }
    for pair in found.windows(2) {
        assert!((pair[0].x - pair[1].x).hypot(pair[0].y - pair[1].y) < 0.04, "{found:?}");
    }
    // Without the rotation by the pan the panned frames would put the ball 60° to the side.
    assert!(found.iter().all(|p| p.y.atan2(p.x).abs() < 0.03), "{found:?}");
}
