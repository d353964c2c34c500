//! Which solids each tile's rays may meet, and in which order a ray tests them. A solid is
//! bounded by one sphere and, when it looks large from the camera, finer by pieces: spheres
//! around the cells of its box (cell edges of [`PIECE_EDGE`], at most eight cells per axis). A
//! tile keeps a solid when its cone reaches the sphere and (with the shortcuts) one of the
//! pieces in front of the floor; a solid holding the camera is dropped. A camera standing in a goal
//! is inside the bounding spheres of its walls and crossbar, and without the pieces every one
//! of its rays would test them all. The pieces cover the solid, so no ray that meets it is
//! dropped; the rays then compute every hit exactly on the shape.

use std::ops::Range;

use nalgebra::{Rotation3, Vector3};

use super::rays::{Cone, Tile};
use super::shapes::Shape;
use super::solids::Solid;

/// The longest edge (m) of a piece's cell (a solid thinner than this is not cut across).
pub const PIECE_EDGE: f32 = 0.1;

/// A solid whose bounding sphere covers less than this angle (rad) from the camera is not cut
/// into pieces: it spans a few tiles at most, and seeing its pieces would cost more than the
/// rays they spare.
const PIECES_FROM_ANGLE: f32 = 0.15;

/// At most this many cells along one axis of a solid's box.
const MAX_CELLS_PER_AXIS: u32 = 8;

/// A sphere seen from the optical centre: unit direction (camera frame), the angle its radius
/// covers (π when the camera is inside it), that angle's cosine and sine, and the distance of
/// its near side (0 when inside; with slack for the pixels' `f32` arithmetic).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphereBound {
    pub direction: [f32; 3],
    pub angle: f32,
    pub cos: f32,
    pub sin: f32,
    pub near: f32,
}

impl SphereBound {
    /// The sphere at `centre` (relative to the optical centre, absolute axes) of `radius`, seen
    /// through `inverse` (absolute → camera frame).
    pub fn seen(inverse: &Rotation3<f64>, centre: [f32; 3], radius: f32) -> SphereBound {
        let c = inverse * Vector3::new(f64::from(centre[0]), f64::from(centre[1]), f64::from(centre[2]));
        let distance = c.norm();
        if distance <= f64::from(radius) + 1e-6 {
            return SphereBound {
                direction: [1.0, 0.0, 0.0],
                angle: std::f32::consts::PI,
                cos: -1.0,
                sin: 0.0,
                near: 0.0,
            };
        }
        let direction = c / distance;
        let angle = (f64::from(radius) / distance).asin() + 1e-4;
        let (sin, cos) = angle.sin_cos();
        // No point of the sphere is nearer than its near side.
        let near = (distance - f64::from(radius)) * (1.0 - 1e-4) - 1e-3;
        SphereBound {
            direction: [direction.x as f32, direction.y as f32, direction.z as f32],
            angle: angle as f32,
            cos: cos as f32,
            sin: sin as f32,
            near: near as f32,
        }
    }

    /// Whether some ray of `cone` may pass through the sphere: the angle between the axes is
    /// at most the two half angles together, compared by cosines (cos(a + b) = cos a cos b −
    /// sin a sin b, falling while a + b < π).
    fn reached_by(&self, cone: &Cone) -> bool {
        let d = self.direction;
        let along = cone.axis[0] * d[0] + cone.axis[1] * d[1] + cone.axis[2] * d[2];
        cone.half_angle + self.angle >= std::f32::consts::PI
            || along >= cone.cos_half * self.cos - cone.sin_half * self.sin
    }
}

/// Spheres covering `shape`: one around each cell of its box (centre, radius).
pub fn pieces(shape: &Shape, out: &mut Vec<([f32; 3], f32)>) {
    let (min, max) = match *shape {
        Shape::Sphere { centre, radius } => {
            out.push((centre, radius));
            return;
        }
        Shape::Cylinder { x, y, radius, bottom, top } => {
            ([x - radius, y - radius, bottom], [x + radius, y + radius, top])
        }
        Shape::Cuboid { min, max } => (min, max),
    };
    let cells: [u32; 3] = std::array::from_fn(|axis| {
        let extent = (max[axis] - min[axis]).max(0.0);
        ((extent / PIECE_EDGE).ceil() as u32).clamp(1, MAX_CELLS_PER_AXIS)
    });
    let size: [f32; 3] = std::array::from_fn(|axis| (max[axis] - min[axis]).max(0.0) / cells[axis] as f32);
    let radius = (size[0] * size[0] + size[1] * size[1] + size[2] * size[2]).sqrt() / 2.0;
    for i in 0..cells[0] {
        for j in 0..cells[1] {
            for k in 0..cells[2] {
                let centre = [
                    min[0] + (i as f32 + 0.5) * size[0],
                    min[1] + (j as f32 + 0.5) * size[1],
                    min[2] + (k as f32 + 0.5) * size[2],
                ];
                // A little slack: the cells' centres and sizes are rounded in `f32`.
                out.push((centre, radius * (1.0 + 1e-4) + 1e-5));
            }
        }
    }
}

/// One frame's culling: per solid its bounding sphere and pieces seen from the camera, the
/// order rays test the solids in, and per tile a bit per solid (in that order) its rays may
/// meet. Kept from frame to frame for its memory only.
#[derive(Debug, Clone, Default)]
pub struct Culling {
    /// Per solid in the scene's order.
    bounds: Vec<SphereBound>,
    piece_ranges: Vec<Range<usize>>,
    pieces: Vec<SphereBound>,
    spheres: Vec<([f32; 3], f32)>,
    /// The scene index of each solid in test order: nearest first with the shortcuts (and
    /// without those holding the camera), else the scene's order.
    pub ranks: Vec<u8>,
    /// Per solid in test order, the least distance at which a ray can meet it (−∞ without the
    /// shortcuts: every candidate is tested).
    pub nears: Vec<f32>,
    /// Per tile, a bit per solid in test order.
    pub candidates: Vec<u128>,
}

impl Culling {
    /// The culling of `solids` (relative to the optical centre, in the scene's order, at most
    /// 128) seen through `rotation` (camera → absolute), the camera `height` above the floor.
    /// `shortcuts`: the pieces, the floor and the nearest-first order; without them every
    /// solid whose bounding sphere a tile's cone reaches is its candidate.
    pub fn prepare(
        &mut self,
        solids: &[Solid],
        rotation: &Rotation3<f64>,
        tiles: &[Tile],
        height: f32,
        shortcuts: bool,
    ) {
        let inverse = rotation.inverse();
        let Culling { bounds, piece_ranges, pieces, spheres, ranks, nears, candidates } = self;
        bounds.clear();
        piece_ranges.clear();
        pieces.clear();
        for solid in solids {
            let (centre, radius) = solid.shape.bounds();
            let mut bound = SphereBound::seen(&inverse, centre, radius);
            let first = pieces.len();
            if shortcuts && bound.angle > PIECES_FROM_ANGLE {
                spheres.clear();
                self::pieces(&solid.shape, spheres);
                pieces.extend(spheres.iter().map(|&(centre, radius)| SphereBound::seen(&inverse, centre, radius)));
                // The pieces hold every point of the solid: none is nearer than the nearest
                // piece (nor than the bounding sphere).
                let nearest_piece =
                    pieces.get(first..).unwrap_or(&[]).iter().map(|piece| piece.near).fold(f32::INFINITY, f32::min);
                bound.near = bound.near.max(nearest_piece);
            }
            piece_ranges.push(first..pieces.len());
            bounds.push(bound);
        }
        // A solid holding the camera shows it nothing: no ray tests it.
        ranks.clear();
        ranks.extend(
            solids
                .iter()
                .enumerate()
                .filter(|(_, solid)| !(shortcuts && solid.shape.holds_origin()))
                .filter_map(|(index, _)| u8::try_from(index).ok()),
        );
        let near_of = |rank: u8| bounds.get(usize::from(rank)).map_or(0.0, |b| b.near);
        if shortcuts {
            ranks.sort_by(|&a, &b| near_of(a).total_cmp(&near_of(b)).then(a.cmp(&b)));
        }
        nears.clear();
        nears.extend(ranks.iter().map(|&rank| if shortcuts { near_of(rank) } else { f32::NEG_INFINITY }));
        let m = rotation.matrix();
        let upward = [m[(2, 0)] as f32, m[(2, 1)] as f32, m[(2, 2)] as f32];
        candidates.clear();
        candidates.extend(tiles.iter().map(|tile| {
            let cone = &tile.cone;
            let reach = if shortcuts { floor_reach(upward, cone, height) } else { f32::INFINITY };
            let mut reached: u128 = 0;
            for (bit, &rank) in ranks.iter().enumerate() {
                let rank = usize::from(rank);
                let Some(bound) = bounds.get(rank) else {
                    continue;
                };
                // Behind the floor for every ray of the tile (the floor hides it), or beside
                // the tile's rays.
                if bound.near > reach || !bound.reached_by(cone) {
                    continue;
                }
                let solid_pieces = piece_ranges.get(rank).and_then(|range| pieces.get(range.clone())).unwrap_or(&[]);
                if solid_pieces.len() > 1
                    && !solid_pieces.iter().any(|piece| piece.near <= reach && piece.reached_by(cone))
                {
                    continue;
                }
                reached |= 1 << bit;
            }
            reached
        }));
    }
}

/// How far along its rays a tile's cone can see before the floor, `height` below the optical
/// centre: every ray of the tile meets the floor within this distance (with slack for the
/// pixels' `f32` arithmetic), or infinity when some ray may run level or upward. `upward` is
/// the camera-frame direction of the field's +z (the rotation's third row).
fn floor_reach(upward: [f32; 3], cone: &Cone, height: f32) -> f32 {
    let sin_elevation =
        (upward[0] * cone.axis[0] + upward[1] * cone.axis[1] + upward[2] * cone.axis[2]).clamp(-1.0, 1.0);
    let elevation = sin_elevation.asin();
    // The cone's highest ray, with a margin: it must point below the horizon.
    let highest = elevation + cone.half_angle;
    if highest > -1e-3 {
        return f32::INFINITY;
    }
    height / -highest.sin() * (1.0 + 1e-3) + 1e-3
}
