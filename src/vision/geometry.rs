//! Pixel → body frame: a pixel's ray through the lens model, turned by the head tilt and pan
//! (seed eq. 4.1, [`CameraMount::to_body`]) and met with a horizontal plane: the floor for
//! objects standing on it, the plane at ball-radius height for the ball's centre.

use nalgebra::Vector3;

use crate::hw::camera::{CameraMount, HeadJoints, Lens, PixelPoint};
use crate::world::percepts::ImagePoint;
use crate::world::BodyPosition;

/// The camera geometry of one frame.
#[derive(Debug, Clone, Copy)]
pub struct FrameGeometry {
    pub lens: Lens,
    pub mount: CameraMount,
    pub head: HeadJoints,
}

impl FrameGeometry {
    /// The body-frame direction of the ray through a pixel position.
    pub fn body_ray(&self, pixel: PixelPoint) -> Vector3<f64> {
        self.mount.to_body(self.head, self.lens.ray(pixel)).0
    }

    /// How far above the horizon (radians) the ray through a pixel points.
    pub fn elevation(&self, pixel: PixelPoint) -> f64 {
        let ray = self.body_ray(pixel);
        ray.z.atan2(ray.x.hypot(ray.y))
    }

    /// Where the ray through a pixel meets the plane `plane_height` above the floor.
    pub fn ground(&self, pixel: PixelPoint, plane_height: f64) -> Option<BodyPosition> {
        self.mount.ground_point(self.head, self.lens.ray(pixel), plane_height)
    }

    /// The angle between the rays through two pixels.
    pub fn angle_between(&self, a: PixelPoint, b: PixelPoint) -> f64 {
        let (a, b) = (self.lens.ray(a).0, self.lens.ray(b).0);
        a.dot(&b).clamp(-1.0, 1.0).acos()
    }

    /// Image scale at a pixel (pixels per radian, the mean of the radial and tangential scales).
    pub fn pixels_per_radian(&self, pixel: PixelPoint) -> f64 {
        let step = 1.0;
        let right = PixelPoint { x: pixel.x + step, y: pixel.y };
        let down = PixelPoint { x: pixel.x, y: pixel.y + step };
        let angle = (self.angle_between(pixel, right) + self.angle_between(pixel, down)) / 2.0;
        if angle > 1e-12 {
            step / angle
        } else {
            self.lens.focal_px()
        }
    }

    /// A pixel position normalised as percepts carry it: (0, 0) at the centre, ±1 at the borders.
    pub fn normalised(&self, pixel: PixelPoint) -> ImagePoint {
        let (half_width, half_height) = (f64::from(self.lens.width()) / 2.0, f64::from(self.lens.height()) / 2.0);
        ImagePoint { x: (pixel.x - half_width) / half_width, y: (pixel.y - half_height) / half_height }
    }

    /// `point` moved `extra` metres further away from the body origin (from an object's front
    /// surface to its centre).
    pub fn beyond(point: BodyPosition, extra: f64) -> BodyPosition {
        let distance = point.x.hypot(point.y);
        if distance < 1e-9 {
            return point;
        }
        let scale = (distance + extra) / distance;
        BodyPosition { x: point.x * scale, y: point.y * scale }
    }

    /// The first row (from the top) at column `x` whose ray points at most `elevation` above the
    /// horizon; the height of the image when none does. Rays fall monotonically down a column
    /// in the part of the image a head can see the field with, so a bisection finds it.
    pub fn first_row_below(&self, x: f64, elevation: f64) -> u32 {
        let height = self.lens.height();
        let at = |row: u32| self.elevation(PixelPoint { x, y: f64::from(row) + 0.5 });
        if at(0) <= elevation {
            return 0;
        }
        if at(height - 1) > elevation {
            return height;
        }
        let (mut above, mut below) = (0u32, height - 1);
        while below - above > 1 {
            let middle = (above + below) / 2;
            if at(middle) <= elevation {
                below = middle;
            } else {
                above = middle;
            }
        }
        below
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::hw::camera::LensKind;

    #[test]
    fn the_image_centre_looks_along_the_tilted_axis() {
        let lens = Lens::new(LensKind::Equidistant, 320, 240, 3.05).unwrap();
        let geometry =
            FrameGeometry { lens, mount: CameraMount { height: 0.5 }, head: HeadJoints { pan: 0.0, tilt: 0.4 } };
        let centre = lens.centre();
        assert!((geometry.elevation(centre) + 0.4).abs() < 1e-9);
        let ground = geometry.ground(centre, 0.0).unwrap();
        assert!((ground.x - 0.5 / 0.4f64.tan()).abs() < 1e-9 && ground.y.abs() < 1e-9);
        let horizon = geometry.first_row_below(160.0, 0.0);
        assert!((f64::from(horizon) - (120.0 - 0.4 * lens.focal_px())).abs() < 1.5, "{horizon}");
        assert!((geometry.pixels_per_radian(centre) - lens.focal_px()).abs() / lens.focal_px() < 0.01);
    }
}
