//! The lens's rays, computed once per resolution: the camera-frame direction through every
//! pixel centre, and per tile of pixels the cone that holds all of its rays, so that a frame
//! tests each object against a few hundred tiles instead of every pixel.

use crate::hw::camera::{Lens, PixelPoint};

/// Pixels per tile side.
pub const TILE: u32 = 16;

/// A cone from the optical centre: unit axis and half opening angle (camera frame), with the
/// angle's cosine and sine (a frame tests every solid against every tile: no trigonometry then).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cone {
    pub axis: [f32; 3],
    pub half_angle: f32,
    pub cos_half: f32,
    pub sin_half: f32,
}

/// A rectangle of pixels and the cone of its rays.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tile {
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
    pub cone: Cone,
    /// Every pixel of the tile lies inside the lens's image circle (has a ray).
    pub complete: bool,
}

/// Every pixel's ray through one lens.
#[derive(Debug, Clone)]
pub struct LensRays {
    pub lens: Lens,
    /// Unit camera-frame directions row by row; None where the lens images nothing.
    pub rays: Vec<Option<[f32; 3]>>,
    pub tiles: Vec<Tile>,
}

fn angle_between(a: [f32; 3], b: [f32; 3]) -> f32 {
    (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]).clamp(-1.0, 1.0).acos()
}

impl LensRays {
    pub fn new(lens: Lens) -> LensRays {
        let (width, height) = (lens.width(), lens.height());
        let mut rays = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            for x in 0..width {
                let pixel = PixelPoint { x: f64::from(x) + 0.5, y: f64::from(y) + 0.5 };
                let ray = lens.ray(pixel);
                // Beyond the lens's widest angle the ray would not come back to this pixel.
                let imaged = lens
                    .project(ray)
                    .is_some_and(|back| (back.x - pixel.x).abs() < 1e-3 && (back.y - pixel.y).abs() < 1e-3);
                let ray = ray.0;
                rays.push(imaged.then(|| [ray.x as f32, ray.y as f32, ray.z as f32]));
            }
        }
        let mut tiles = Vec::new();
        for y0 in (0..height).step_by(TILE as usize) {
            for x0 in (0..width).step_by(TILE as usize) {
                let (x1, y1) = ((x0 + TILE).min(width), (y0 + TILE).min(height));
                let members: Vec<[f32; 3]> = (y0..y1)
                    .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                    .filter_map(|(x, y)| rays[(y * width + x) as usize])
                    .collect();
                let sum = members.iter().fold([0.0f32; 3], |s, r| [s[0] + r[0], s[1] + r[1], s[2] + r[2]]);
                let norm = (sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]).sqrt();
                let axis = if norm > 1e-6 { [sum[0] / norm, sum[1] / norm, sum[2] / norm] } else { [1.0, 0.0, 0.0] };
                let half_angle = members.iter().map(|&r| angle_between(axis, r)).fold(0.0f32, f32::max) + 1e-4;
                // A tile whose rays spread over a hemisphere: every object is a candidate.
                let half_angle = if norm > 1e-6 { half_angle } else { std::f32::consts::PI };
                let (sin_half, cos_half) = half_angle.sin_cos();
                let complete = members.len() == ((x1 - x0) * (y1 - y0)) as usize;
                tiles.push(Tile { x0, y0, x1, y1, cone: Cone { axis, half_angle, cos_half, sin_half }, complete });
            }
        }
        LensRays { lens, rays, tiles }
    }
}
