//! The frames `csbp bench vision` times: a field seen from varied head angles with a ball at
//! varied places, a line and a goal, painted flat through the lens model (the colours the
//! hand-made table knows).

use nalgebra::Vector3;

use crate::clock::Timestamp;
use crate::hw::camera::{CameraFrame, CameraMount, HeadJoints, Lens, PixelPoint, Yuv, YuyvImage};

const ORANGE: Yuv = Yuv { y: 153, u: 41, v: 202 };
const GREEN: Yuv = Yuv { y: 106, u: 97, v: 81 };
const WHITE: Yuv = Yuv { y: 240, u: 128, v: 128 };
const YELLOW: Yuv = Yuv { y: 194, u: 30, v: 154 };
const GREY: Yuv = Yuv { y: 128, u: 128, v: 128 };

fn colour_of(origin: Vector3<f64>, d: Vector3<f64>, ball: Vector3<f64>) -> Yuv {
    let oc = origin - ball;
    let b = oc.dot(&d);
    if b * b - (oc.norm_squared() - 0.04 * 0.04) >= 0.0 && b < 0.0 {
        return ORANGE;
    }
    // A goal 3 m ahead: a yellow wall 1.6 m wide and 0.9 m high.
    if d.x > 1e-6 {
        let t = 3.0 / d.x;
        let (y, z) = (origin.y + t * d.y, origin.z + t * d.z);
        if y.abs() < 0.8 && (0.0..0.9).contains(&z) {
            return YELLOW;
        }
    }
    if d.z >= 0.0 {
        return GREY;
    }
    let t = origin.z / -d.z;
    let (x, y) = (t * d.x, t * d.y);
    if x > 3.0 || y.abs() > 2.5 {
        GREY
    } else if (x - 1.5).abs() < 0.025 || (y - 1.0).abs() < 0.025 {
        WHITE
    } else {
        GREEN
    }
}

/// 24 frames: four head angles, six ball positions.
pub fn bench_frames(lens: &Lens, mount: &CameraMount) -> Vec<CameraFrame> {
    let origin = Vector3::new(0.0, 0.0, mount.height);
    let mut frames = Vec::new();
    for (pan, tilt) in [(0.0, 0.4), (0.6, 0.3), (-0.8, 0.5), (0.2, 0.7)] {
        let head = HeadJoints { pan, tilt };
        for (x, y) in [(0.4, 0.1), (1.0, -0.3), (2.0, 0.5), (0.8, 0.8), (3.0, -1.0), (1.5, 0.0)] {
            let ball = Vector3::new(x, y, 0.04);
            let Ok(mut image) = YuyvImage::filled(lens.width(), lens.height(), GREY) else { continue };
            for row in 0..lens.height() {
                for column in (0..lens.width()).step_by(2) {
                    let pixel = |c: u32| {
                        let ray = lens.ray(PixelPoint { x: f64::from(c) + 0.5, y: f64::from(row) + 0.5 });
                        colour_of(origin, mount.to_body(head, ray).0, ball)
                    };
                    let (left, right) = (pixel(column), pixel(column + 1));
                    image.set_pair(column, row, left.y, right.y, left.u, left.v);
                }
            }
            frames.push(CameraFrame { exposure: Timestamp::ZERO, image, head });
        }
    }
    frames
}
