//! Lens models: where a ray through the camera centre lands in the image, and back.
//!
//! Camera frame: x along the optical axis (forwards), y to the left, z up. Pixel coordinates:
//! x to the right (columns), y downwards (rows), the top-left pixel covering [0, 1) × [0, 1);
//! the optical axis meets the image at its centre (width / 2, height / 2).
//!
//! * **equidistant** (the 2009 fisheye, ~180°): the distance from the image centre grows
//!   linearly with the angle θ between the ray and the optical axis, r = f·θ;
//! * **rectilinear** (the 2008 80° lens, a pinhole): r = f·tan θ.
//!
//! The focal length f (pixels) follows from the horizontal opening angle and the image width;
//! pixels are square.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::mount::CameraRay;

/// The projection a lens follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LensKind {
    Equidistant,
    Rectilinear,
}

/// A point in the image, in pixels (fractional).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PixelPoint {
    pub x: f64,
    pub y: f64,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LensError {
    #[error("image size {width}×{height} is not a camera image")]
    BadSize { width: u32, height: u32 },
    #[error("horizontal opening angle {fov} rad is impossible for a {kind:?} lens (0 < fov < {limit})")]
    BadFieldOfView { kind: LensKind, fov: f64, limit: f64 },
}

/// A lens on an image of a given size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lens {
    kind: LensKind,
    width: u32,
    height: u32,
    focal_px: f64,
    /// Rays further than this from the optical axis do not reach the sensor (radians).
    max_angle: f64,
}

/// Rays closer to the axis than this are on it (radians of sin).
const ON_AXIS: f64 = 1e-12;

impl Lens {
    /// A lens whose image `width` pixels wide spans `horizontal_fov` radians.
    pub fn new(kind: LensKind, width: u32, height: u32, horizontal_fov: f64) -> Result<Lens, LensError> {
        if width == 0 || height == 0 || width > 8192 || height > 8192 {
            return Err(LensError::BadSize { width, height });
        }
        let limit = match kind {
            LensKind::Equidistant => 2.0 * std::f64::consts::PI,
            LensKind::Rectilinear => std::f64::consts::PI,
        };
        if !(horizontal_fov > 0.0 && horizontal_fov < limit) {
            return Err(LensError::BadFieldOfView { kind, fov: horizontal_fov, limit });
        }
        let half_width = f64::from(width) / 2.0;
        let half_diagonal = f64::from(width).hypot(f64::from(height)) / 2.0;
        let (focal_px, max_angle) = match kind {
            LensKind::Equidistant => {
                let f = half_width / (horizontal_fov / 2.0);
                (f, (half_diagonal / f).min(std::f64::consts::PI * 0.98))
            }
            LensKind::Rectilinear => {
                let f = half_width / (horizontal_fov / 2.0).tan();
                (f, (half_diagonal / f).atan())
            }
        };
        Ok(Lens { kind, width, height, focal_px, max_angle })
    }

    pub fn kind(&self) -> LensKind {
        self.kind
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// The focal length in pixels.
    pub fn focal_px(&self) -> f64 {
        self.focal_px
    }

    /// The widest angle from the optical axis the lens images (radians).
    pub fn max_angle(&self) -> f64 {
        self.max_angle
    }

    /// Where the optical axis meets the image.
    pub fn centre(&self) -> PixelPoint {
        PixelPoint { x: f64::from(self.width) / 2.0, y: f64::from(self.height) / 2.0 }
    }

    /// The same lens on an image scaled to `width` × `height` (binning keeps the opening angle).
    pub fn scaled(&self, width: u32, height: u32) -> Result<Lens, LensError> {
        let fov = match self.kind {
            LensKind::Equidistant => f64::from(self.width) / self.focal_px,
            LensKind::Rectilinear => 2.0 * (f64::from(self.width) / 2.0 / self.focal_px).atan(),
        };
        Lens::new(self.kind, width, height, fov)
    }

    /// Distance from the image centre (pixels) of a ray at angle `theta` from the axis.
    fn radius_of(&self, theta: f64) -> f64 {
        match self.kind {
            LensKind::Equidistant => self.focal_px * theta,
            LensKind::Rectilinear => self.focal_px * theta.tan(),
        }
    }

    fn angle_of(&self, radius: f64) -> f64 {
        match self.kind {
            LensKind::Equidistant => radius / self.focal_px,
            LensKind::Rectilinear => (radius / self.focal_px).atan(),
        }
    }

    /// Where a ray lands (possibly outside the image), or None when the lens cannot image it.
    pub fn project(&self, ray: CameraRay) -> Option<PixelPoint> {
        let v = ray.0;
        let sideways = v.y.hypot(v.z);
        let theta = sideways.atan2(v.x);
        if !theta.is_finite() || theta > self.max_angle || (v.x == 0.0 && sideways == 0.0) {
            return None;
        }
        let centre = self.centre();
        if sideways <= ON_AXIS * v.norm() {
            return Some(centre);
        }
        let r = self.radius_of(theta);
        Some(PixelPoint { x: centre.x - r * v.y / sideways, y: centre.y - r * v.z / sideways })
    }

    /// The unit ray through a pixel position.
    pub fn ray(&self, pixel: PixelPoint) -> CameraRay {
        let centre = self.centre();
        let (dx, dy) = (pixel.x - centre.x, pixel.y - centre.y);
        let r = dx.hypot(dy);
        if r <= f64::EPSILON {
            return CameraRay(Vector3::x());
        }
        let theta = self.angle_of(r);
        let (sin, cos) = theta.sin_cos();
        CameraRay(Vector3::new(cos, -dx / r * sin, -dy / r * sin))
    }

    /// The pixel lies inside the image.
    pub fn contains(&self, pixel: PixelPoint) -> bool {
        pixel.x >= 0.0 && pixel.y >= 0.0 && pixel.x < f64::from(self.width) && pixel.y < f64::from(self.height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trip(lens: &Lens, ray: Vector3<f64>) {
        let pixel = lens.project(CameraRay(ray)).unwrap();
        let back = lens.ray(pixel).0;
        assert!((back - ray.normalize()).norm() < 1e-9, "{ray:?} -> {pixel:?} -> {back:?}");
    }

    #[test]
    fn rays_round_trip_through_both_lenses() {
        let fisheye = Lens::new(LensKind::Equidistant, 640, 480, 3.05).unwrap();
        let pinhole = Lens::new(LensKind::Rectilinear, 160, 120, 1.4).unwrap();
        for ray in [Vector3::new(1.0, 0.3, -0.2), Vector3::new(1.0, -0.1, 0.4)] {
            round_trip(&fisheye, ray);
            round_trip(&pinhole, ray);
        }
        // 79° off the axis: inside the fisheye's view, outside the 80° pinhole's.
        round_trip(&fisheye, Vector3::new(0.2, 1.0, 0.1));
        assert_eq!(pinhole.project(CameraRay(Vector3::new(0.2, 1.0, 0.1))), None);
        // Sideways (90° off the axis) only the fisheye sees.
        round_trip(&fisheye, Vector3::new(0.0, 1.0, 0.0));
        assert_eq!(pinhole.project(CameraRay(Vector3::new(0.0, 1.0, 0.0))), None);
    }

    #[test]
    fn left_and_up_are_left_and_up_in_the_image() {
        let lens = Lens::new(LensKind::Equidistant, 320, 240, 3.05).unwrap();
        let p = lens.project(CameraRay(Vector3::new(1.0, 0.2, 0.1))).unwrap();
        assert!(p.x < 160.0 && p.y < 120.0);
        // Equidistant: the horizontal border is half the opening angle off the axis.
        let border = lens.project(CameraRay(Vector3::new((1.525f64).cos(), -(1.525f64).sin(), 0.0))).unwrap();
        assert!((border.x - 320.0).abs() < 1e-9);
        // Binning keeps the opening angle.
        let binned = Lens::new(LensKind::Equidistant, 640, 480, 3.05).unwrap().scaled(320, 240).unwrap();
        assert!((binned.focal_px() - lens.focal_px()).abs() < 1e-9);
    }
}
