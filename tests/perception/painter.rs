//! Images painted for the vision tests: a tiny ray caster over a scene in the body frame (green
//! floor with white lines, an orange sphere, upright striped cylinders, boxes), through the same
//! lens model and eq. 4.1 mount the vision inverts. Flat colours, no shading: what the hand-made
//! colour table knows.

use csbp::hw::camera::{CameraMount, HeadJoints, Lens, LensKind, PixelPoint, Yuv, YuyvImage};
use nalgebra::Vector3;

pub fn yuv(r: f64, g: f64, b: f64) -> Yuv {
    let y = 0.299 * r + 0.587 * g + 0.114 * b;
    let u = 128.0 + 0.564 * (b - y);
    let v = 128.0 + 0.713 * (r - y);
    Yuv { y: y.round() as u8, u: u.round() as u8, v: v.round() as u8 }
}

pub fn orange() -> Yuv {
    yuv(255.0, 130.0, 0.0)
}
pub fn yellow() -> Yuv {
    yuv(230.0, 210.0, 20.0)
}
pub fn blue() -> Yuv {
    yuv(30.0, 70.0, 220.0)
}
pub fn green() -> Yuv {
    yuv(40.0, 150.0, 50.0)
}
pub fn white() -> Yuv {
    yuv(240.0, 240.0, 240.0)
}
pub fn dark() -> Yuv {
    yuv(25.0, 25.0, 30.0)
}
pub fn magenta() -> Yuv {
    yuv(220.0, 30.0, 200.0)
}
pub fn background() -> Yuv {
    yuv(128.0, 128.0, 128.0)
}

/// An upright cylinder standing on the floor, coloured in bands from the floor up.
pub struct Cylinder {
    pub x: f64,
    pub y: f64,
    pub radius: f64,
    /// (top of the band above the floor, colour), lowest first.
    pub bands: Vec<(f64, Yuv)>,
}

/// An axis-aligned box in the body frame.
pub struct Cuboid {
    pub min: Vector3<f64>,
    pub max: Vector3<f64>,
    pub colour: Yuv,
}

/// A white floor line: from, to (body frame x, y), width.
pub type FloorLine = ((f64, f64), (f64, f64), f64);

#[derive(Default)]
pub struct Scene {
    /// Ball centre (body frame, z = its radius) and radius.
    pub ball: Option<(Vector3<f64>, f64)>,
    pub cylinders: Vec<Cylinder>,
    pub boxes: Vec<Cuboid>,
    pub lines: Vec<FloorLine>,
}

pub fn fisheye(width: u32, height: u32) -> Lens {
    Lens::new(LensKind::Equidistant, width, height, 3.05).unwrap()
}

pub const MOUNT: CameraMount = CameraMount { height: 0.5 };

fn sphere_hit(origin: Vector3<f64>, d: Vector3<f64>, centre: Vector3<f64>, radius: f64) -> Option<f64> {
    let oc = origin - centre;
    let b = oc.dot(&d);
    let c = oc.norm_squared() - radius * radius;
    let disc = b * b - c;
    (disc >= 0.0).then(|| -b - disc.sqrt()).filter(|t| *t > 0.0)
}

fn cylinder_hit(origin: Vector3<f64>, d: Vector3<f64>, cyl: &Cylinder) -> Option<(f64, Yuv)> {
    let (ox, oy) = (origin.x - cyl.x, origin.y - cyl.y);
    let a = d.x * d.x + d.y * d.y;
    if a < 1e-12 {
        return None;
    }
    let b = ox * d.x + oy * d.y;
    let c = ox * ox + oy * oy - cyl.radius * cyl.radius;
    let disc = b * b - a * c;
    if disc < 0.0 {
        return None;
    }
    let t = (-b - disc.sqrt()) / a;
    if t <= 0.0 {
        return None;
    }
    let z = origin.z + t * d.z;
    cyl.bands.iter().find(|(top, _)| z >= 0.0 && z <= *top).map(|(_, colour)| (t, *colour))
}

fn box_hit(origin: Vector3<f64>, d: Vector3<f64>, cuboid: &Cuboid) -> Option<f64> {
    let (mut near, mut far) = (f64::NEG_INFINITY, f64::INFINITY);
    for axis in 0..3 {
        if d[axis].abs() < 1e-12 {
            if origin[axis] < cuboid.min[axis] || origin[axis] > cuboid.max[axis] {
                return None;
            }
            continue;
        }
        let t1 = (cuboid.min[axis] - origin[axis]) / d[axis];
        let t2 = (cuboid.max[axis] - origin[axis]) / d[axis];
        near = near.max(t1.min(t2));
        far = far.min(t1.max(t2));
    }
    (near <= far && near > 0.0).then_some(near)
}

fn segment_distance(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let length = dx * dx + dy * dy;
    let t = if length > 0.0 { (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / length).clamp(0.0, 1.0) } else { 0.0 };
    (p.0 - a.0 - t * dx).hypot(p.1 - a.1 - t * dy)
}

impl Scene {
    fn colour_of(&self, d: Vector3<f64>) -> Yuv {
        let origin = Vector3::new(0.0, 0.0, MOUNT.height);
        let mut best = (f64::INFINITY, background());
        if let Some((centre, radius)) = self.ball {
            if let Some(t) = sphere_hit(origin, d, centre, radius) {
                best = (t, orange());
            }
        }
        for cylinder in &self.cylinders {
            if let Some((t, colour)) = cylinder_hit(origin, d, cylinder) {
                if t < best.0 {
                    best = (t, colour);
                }
            }
        }
        for cuboid in &self.boxes {
            if let Some(t) = box_hit(origin, d, cuboid) {
                if t < best.0 {
                    best = (t, cuboid.colour);
                }
            }
        }
        if d.z < 0.0 {
            let t = origin.z / -d.z;
            if t < best.0 {
                let p = (t * d.x, t * d.y);
                let on_line = self.lines.iter().any(|&(a, b, width)| segment_distance(p, a, b) <= width / 2.0);
                best = (t, if on_line { white() } else { green() });
            }
        }
        best.1
    }

    /// The image of this scene from the camera with the head at `head`.
    pub fn paint(&self, lens: &Lens, head: HeadJoints) -> YuyvImage {
        let mut image = YuyvImage::filled(lens.width(), lens.height(), background()).unwrap();
        for y in 0..lens.height() {
            for x in (0..lens.width()).step_by(2) {
                let colour = |x: u32| {
                    let ray = lens.ray(PixelPoint { x: f64::from(x) + 0.5, y: f64::from(y) + 0.5 });
                    self.colour_of(MOUNT.to_body(head, ray).0)
                };
                let (left, right) = (colour(x), colour(x + 1));
                let u = ((u16::from(left.u) + u16::from(right.u)) / 2) as u8;
                let v = ((u16::from(left.v) + u16::from(right.v)) / 2) as u8;
                image.set_pair(x, y, left.y, right.y, u, v);
            }
        }
        image
    }
}

/// A ball on the floor at (x, y) in the body frame.
pub fn ball_at(x: f64, y: f64) -> Option<(Vector3<f64>, f64)> {
    Some((Vector3::new(x, y, 0.04), 0.04))
}

/// A goal of `colour` with its mouth centre at (x, y), facing the robot (mouth towards −x).
pub fn goal_at(scene: &mut Scene, x: f64, y: f64, colour: Yuv) {
    let half = 0.8;
    for side in [-1.0, 1.0] {
        scene.cylinders.push(Cylinder { x, y: y + side * half, radius: 0.05, bands: vec![(0.9, colour)] });
    }
    scene.boxes.push(Cuboid {
        min: Vector3::new(x - 0.05, y - half, 0.85),
        max: Vector3::new(x + 0.05, y + half, 0.95),
        colour,
    });
    scene.boxes.push(Cuboid {
        min: Vector3::new(x + 0.5, y - half, 0.0),
        max: Vector3::new(x + 0.55, y + half, 0.9),
        colour,
    });
}

/// A pole at (x, y): `outer` below and above, `inner` in the middle third.
pub fn pole_at(scene: &mut Scene, x: f64, y: f64, outer: Yuv, inner: Yuv) {
    scene.cylinders.push(Cylinder { x, y, radius: 0.1, bands: vec![(0.3, outer), (0.6, inner), (0.9, outer)] });
}

/// A robot at (x, y): a dark body with a magenta marker band.
pub fn robot_at(scene: &mut Scene, x: f64, y: f64) {
    scene.cylinders.push(Cylinder {
        x,
        y,
        radius: 0.11,
        bands: vec![(0.25, dark()), (0.32, magenta()), (0.55, dark())],
    });
}
