//! The analytic shapes a scene is made of, and where a ray from the optical centre first meets
//! one. Coordinates are metres relative to the optical centre along the absolute frame's axes
//! (x towards the yellow goal, y left of it, z up), in `f32`: a frame casts ~10⁵ rays.

/// One solid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    Sphere {
        centre: [f32; 3],
        radius: f32,
    },
    /// An upright cylinder standing on the floor (or floating: `bottom` > floor), closed on top.
    Cylinder {
        x: f32,
        y: f32,
        radius: f32,
        bottom: f32,
        top: f32,
    },
    /// An axis-aligned box.
    Cuboid {
        min: [f32; 3],
        max: [f32; 3],
    },
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl Shape {
    /// The smallest distance t > 0 along the unit direction `d` at which the ray enters the
    /// shape; None when it misses (or starts inside it).
    #[inline]
    pub fn hit(&self, d: [f32; 3]) -> Option<f32> {
        match *self {
            Shape::Sphere { centre, radius } => {
                let b = dot(d, centre);
                let c = dot(centre, centre) - radius * radius;
                let disc = b * b - c;
                if disc < 0.0 || c < 0.0 {
                    return None;
                }
                let t = b - disc.sqrt();
                (t > 0.0).then_some(t)
            }
            Shape::Cylinder { x, y, radius, bottom, top } => {
                let a = d[0] * d[0] + d[1] * d[1];
                let c = x * x + y * y - radius * radius;
                if c < 0.0 {
                    return None;
                }
                if a > 1e-12 {
                    let b = d[0] * x + d[1] * y;
                    let disc = b * b - a * c;
                    if disc < 0.0 {
                        return None;
                    }
                    let t = (b - disc.sqrt()) / a;
                    if t > 0.0 {
                        let z = t * d[2];
                        if z >= bottom && z <= top {
                            return Some(t);
                        }
                    }
                }
                // The top face, seen from above.
                if top < 0.0 && d[2] < 0.0 {
                    let t = top / d[2];
                    let (px, py) = (t * d[0] - x, t * d[1] - y);
                    return (px * px + py * py <= radius * radius).then_some(t);
                }
                None
            }
            Shape::Cuboid { min, max } => {
                let (mut near, mut far) = (0.0f32, f32::INFINITY);
                for axis in 0..3 {
                    if d[axis].abs() < 1e-12 {
                        if min[axis] > 0.0 || max[axis] < 0.0 {
                            return None;
                        }
                        continue;
                    }
                    let inverse = 1.0 / d[axis];
                    let (mut t0, mut t1) = (min[axis] * inverse, max[axis] * inverse);
                    if t0 > t1 {
                        std::mem::swap(&mut t0, &mut t1);
                    }
                    near = near.max(t0);
                    far = far.min(t1);
                    if near > far {
                        return None;
                    }
                }
                (near > 0.0).then_some(near)
            }
        }
    }

    /// Whether the origin lies inside the shape where [`Shape::hit`] meets nothing in any
    /// direction (a ray starting inside a solid sees nothing of it): the same tests as there.
    pub fn holds_origin(&self) -> bool {
        match *self {
            Shape::Sphere { centre, radius } => dot(centre, centre) - radius * radius < 0.0,
            Shape::Cylinder { x, y, radius, .. } => x * x + y * y - radius * radius < 0.0,
            Shape::Cuboid { min, max } => (0..3).all(|axis| min[axis] < 0.0 && max[axis] > 0.0),
        }
    }

    /// The same shape with `origin` as the new origin.
    pub fn translated(&self, origin: [f32; 3]) -> Shape {
        let [ox, oy, oz] = origin;
        match *self {
            Shape::Sphere { centre, radius } => {
                Shape::Sphere { centre: [centre[0] - ox, centre[1] - oy, centre[2] - oz], radius }
            }
            Shape::Cylinder { x, y, radius, bottom, top } => {
                Shape::Cylinder { x: x - ox, y: y - oy, radius, bottom: bottom - oz, top: top - oz }
            }
            Shape::Cuboid { min, max } => Shape::Cuboid {
                min: [min[0] - ox, min[1] - oy, min[2] - oz],
                max: [max[0] - ox, max[1] - oy, max[2] - oz],
            },
        }
    }

    /// A sphere holding the shape: centre and radius.
    pub fn bounds(&self) -> ([f32; 3], f32) {
        match *self {
            Shape::Sphere { centre, radius } => (centre, radius),
            Shape::Cylinder { x, y, radius, bottom, top } => {
                let half = (top - bottom) / 2.0;
                ([x, y, bottom + half], (radius * radius + half * half).sqrt())
            }
            Shape::Cuboid { min, max } => {
                let centre = [(min[0] + max[0]) / 2.0, (min[1] + max[1]) / 2.0, (min[2] + max[2]) / 2.0];
                let half = [max[0] - centre[0], max[1] - centre[1], max[2] - centre[2]];
                (centre, dot(half, half).sqrt())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rays_meet_the_near_side() {
        let ahead = [1.0, 0.0, 0.0];
        let sphere = Shape::Sphere { centre: [2.0, 0.0, 0.0], radius: 0.5 };
        assert!((sphere.hit(ahead).unwrap() - 1.5).abs() < 1e-6);
        assert_eq!(sphere.hit([-1.0, 0.0, 0.0]), None);
        let cylinder = Shape::Cylinder { x: 3.0, y: 0.0, radius: 1.0, bottom: -1.0, top: 1.0 };
        assert!((cylinder.hit(ahead).unwrap() - 2.0).abs() < 1e-6);
        let down = [0.6f32, 0.0, -0.8];
        // Looking down onto the top face at z = -0.8 (t = 1, x = 0.6): the cylinder at x 0.6.
        let low = Shape::Cylinder { x: 0.6, y: 0.0, radius: 0.1, bottom: -2.0, top: -0.8 };
        assert!((low.hit(down).unwrap() - 1.0).abs() < 1e-5);
        let cuboid = Shape::Cuboid { min: [2.0, -1.0, -1.0], max: [3.0, 1.0, 1.0] };
        assert!((cuboid.hit(ahead).unwrap() - 2.0).abs() < 1e-6);
        assert_eq!(cuboid.hit([0.0, 1.0, 0.0]), None);
    }

    #[test]
    fn a_shape_holding_the_origin_is_met_by_no_ray() {
        let shapes = [
            Shape::Sphere { centre: [0.1, 0.0, 0.0], radius: 0.5 },
            // Inside the cylinder's circle, below its top and above it.
            Shape::Cylinder { x: 0.05, y: 0.0, radius: 0.1, bottom: -0.5, top: 0.2 },
            Shape::Cylinder { x: 0.05, y: 0.0, radius: 0.1, bottom: -0.5, top: -0.2 },
            Shape::Cuboid { min: [-0.1, -0.2, -0.3], max: [0.1, 0.2, 0.01] },
        ];
        let directions = (0..200).map(|k| {
            let (a, b) = (k as f32 * 0.731, k as f32 * 0.377 - 1.5);
            [a.cos() * b.cos(), a.sin() * b.cos(), b.sin()]
        });
        for shape in shapes {
            assert!(shape.holds_origin(), "{shape:?}");
            for d in directions.clone() {
                assert_eq!(shape.hit(d), None, "{shape:?} along {d:?}");
            }
        }
        let outside = Shape::Cuboid { min: [0.2, -0.2, -0.3], max: [0.4, 0.2, 0.3] };
        assert!(!outside.holds_origin());
        assert!(outside.hit([1.0, 0.0, 0.0]).is_some());
    }
}
