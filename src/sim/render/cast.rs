//! The ray casting of one frame, a row of tiles at a time: every pixel's lens ray turned into
//! the field by the camera's rotation meets the floor or the nearest candidate solid and is
//! coloured by what it meets; the label image gets the truth. Rows of tiles are independent, so
//! a frame may be cast on several threads (see [`super::bands`]).

use super::config::Colours;
use super::ground::Ground;
use super::labels::SceneObject;
use super::lighting::{Lighting, Shading};
use super::rays::{LensRays, Tile};
use super::shapes::Shape;
use super::solids::Solid;
use super::uniform_tiles::uniform_class;
use super::wall_tiles::covering_wall;
use crate::hw::camera::{ColourClass, Yuv};

/// What every pixel of one frame shares: the camera's rotation (camera → absolute frame) and
/// position, the unshaded colour of each class, the light.
pub struct Frame<'a> {
    pub r: [[f32; 3]; 3],
    pub origin: [f32; 3],
    pub plain: [[f32; 3]; 9],
    pub lighting: &'a Lighting,
}

/// Everything a thread needs to cast rays of one frame (shared, read only).
pub struct Caster<'a> {
    pub rays: &'a LensRays,
    pub ground: &'a Ground,
    pub shading: &'a Shading,
    pub colours: &'a Colours,
    pub frame: Frame<'a>,
    /// The frame's solids relative to the optical centre, in the order rays test them.
    pub solids: &'a [Solid],
    pub depths: Depths<'a>,
    /// Tiles that show one thing are filled without casting their rays (the same bytes; off
    /// only to check that).
    pub uniform_tiles: bool,
}

/// Per solid of [`Caster::solids`]: its place in the scene's order (the lower wins when two
/// solids meet a ray at the same distance, as when tested in that order) and the least
/// distance at which a ray can meet it. Sorted by that distance, a ray stops at the first solid
/// beyond the nearest hit so far (the floor's, at first); −∞ everywhere tests every candidate.
pub struct Depths<'a> {
    pub ranks: &'a [u8],
    pub nears: &'a [f32],
}

/// One row of tiles: its tiles with their candidate solids (a bit each), and the image rows it
/// covers from `first_row` on, in the planes and (when labelled) the label image.
pub struct TileRow<'a> {
    pub tiles: &'a [Tile],
    pub candidates: &'a [u128],
    pub first_row: u32,
    pub y: &'a mut [f32],
    pub u: &'a mut [f32],
    pub v: &'a mut [f32],
    /// Empty when the frame has no label image.
    pub classes: &'a mut [ColourClass],
    pub objects: &'a mut [SceneObject],
}

impl Caster<'_> {
    /// Every pixel's ray of `row`: its colour into the planes and, with `LABELS`, its truth into
    /// the labels.
    pub fn cast<const LABELS: bool>(&self, row: TileRow<'_>) {
        let width = self.rays.lens.width();
        let frame = &self.frame;
        let (r, origin, height) = (frame.r, frame.origin, frame.origin[2]);
        let floor = |d: [f32; 3]| -> (ColourClass, SceneObject) {
            if d[2] < -1e-6 {
                let t = height / -d[2];
                self.ground.at(origin[0] + t * d[0], origin[1] + t * d[1])
            } else {
                (ColourClass::Unknown, SceneObject::Background)
            }
        };
        let TileRow { tiles, candidates, first_row, y: plane_y, u: plane_u, v: plane_v, classes, objects } = row;
        for (tile, &reached) in tiles.iter().zip(candidates) {
            let uniform = self
                .uniform_tiles
                .then(|| tile_fill(self.rays, self.ground, self.solids, &self.depths, &r, origin, tile, reached))
                .flatten()
                .map(|fill| match fill {
                    TileFill::Plain(class, object) => (class, object, frame.plain[class as usize]),
                    TileFill::Wall { index, t, d } => self.shade(index, t, d),
                });
            if let Some((class, object, colour)) = uniform {
                for y in tile.y0.max(first_row)..tile.y1 {
                    let local = ((y - first_row) * width) as usize;
                    let span = local + tile.x0 as usize..local + tile.x1 as usize;
                    for (plane, value) in
                        [(&mut *plane_y, colour[0]), (&mut *plane_u, colour[1]), (&mut *plane_v, colour[2])]
                    {
                        if let Some(pixels) = plane.get_mut(span.clone()) {
                            pixels.fill(value);
                        }
                    }
                    if LABELS {
                        if let (Some(c), Some(o)) = (classes.get_mut(span.clone()), objects.get_mut(span)) {
                            c.fill(class);
                            o.fill(object);
                        }
                    }
                }
                continue;
            }
            for y in tile.y0.max(first_row)..tile.y1 {
                let (x0, x1) = (tile.x0 as usize, tile.x1 as usize);
                let row = (y * width) as usize;
                let local = ((y - first_row) * width) as usize;
                let span = local + x0..local + x1;
                let (Some(rays), Some(py), Some(pu), Some(pv)) = (
                    self.rays.rays.get(row + x0..row + x1),
                    plane_y.get_mut(span.clone()),
                    plane_u.get_mut(span.clone()),
                    plane_v.get_mut(span.clone()),
                ) else {
                    continue;
                };
                for (k, ray) in rays.iter().enumerate() {
                    let (class, object, colour) = match ray {
                        // Outside the lens's image circle: black, and nothing of the scene.
                        None => (ColourClass::Unknown, SceneObject::Background, [16.0, 128.0, 128.0]),
                        Some(ray) => {
                            let d = turn(&r, *ray);
                            let hit = if reached == 0 {
                                None
                            } else {
                                nearest(self.solids, &self.depths, reached, d, height)
                            };
                            match hit {
                                Some((index, t)) => self.shade(index, t, d),
                                None => {
                                    let (class, object) = floor(d);
                                    (class, object, frame.plain[class as usize])
                                }
                            }
                        }
                    };
                    if let (Some(y), Some(u), Some(v)) = (py.get_mut(k), pu.get_mut(k), pv.get_mut(k)) {
                        (*y, *u, *v) = (colour[0], colour[1], colour[2]);
                    }
                    if LABELS {
                        if let (Some(c), Some(o)) = (classes.get_mut(span.start + k), objects.get_mut(span.start + k)) {
                            (*c, *o) = (class, object);
                        }
                    }
                }
            }
        }
    }

    /// The class, object and colour of solid `index` where a ray meets it, `t` along `d`.
    fn shade(&self, index: usize, t: f32, d: [f32; 3]) -> (ColourClass, SceneObject, [f32; 3]) {
        let (origin, lighting) = (self.frame.origin, self.frame.lighting);
        let Some(solid) = self.solids.get(index) else {
            return (ColourClass::Unknown, SceneObject::Background, [0.0, 128.0, 128.0]);
        };
        let point = [t * d[0], t * d[1], t * d[2]];
        let shade = match solid.shape {
            Shape::Sphere { centre, radius } => self.shading.sphere([
                (point[0] - centre[0]) / radius,
                (point[1] - centre[1]) / radius,
                (point[2] - centre[2]) / radius,
            ]),
            Shape::Cylinder { x, y, radius, top, .. } if point[2] < top - 1e-4 => {
                self.shading.upright((point[0] - x) / radius, (point[1] - y) / radius)
            }
            Shape::Cylinder { .. } => 1.0,
            Shape::Cuboid { .. } => self.shading.wall(),
        };
        let (class, object) = (solid.class_at(point[2] + origin[2]), solid.object);
        let base: Yuv = self.colours.of(class);
        let scale = shade * lighting.gain as f32;
        let colour = [
            f32::from(base.y) * scale,
            128.0 + (f32::from(base.u) - 128.0) * scale + lighting.u_shift as f32,
            128.0 + (f32::from(base.v) - 128.0) * scale + lighting.v_shift as f32,
        ];
        (class, object, colour)
    }
}

/// How a tile is filled without casting its rays: one class of the floor or sky everywhere
/// (see [`super::uniform_tiles`]), or wholly one goal wall or crossbar, shaded from the tile's
/// first ray, solid `index` met `t` along its field direction `d` (see [`super::wall_tiles`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TileFill {
    Plain(ColourClass, SceneObject),
    Wall { index: usize, t: f32, d: [f32; 3] },
}

/// The shortcut that fills `tile` (its candidates `reached`), if one does: plain floor or sky
/// when no solid is a candidate, else a covering wall. The one decision the caster and
/// [`super::Renderer::tile_shortcuts`] share. `r` turns camera-frame rays into the field; the
/// optical centre is at `origin`.
#[allow(clippy::too_many_arguments)]
pub fn tile_fill(
    rays: &LensRays,
    ground: &Ground,
    solids: &[Solid],
    depths: &Depths,
    r: &[[f32; 3]; 3],
    origin: [f32; 3],
    tile: &Tile,
    reached: u128,
) -> Option<TileFill> {
    let plain = (reached == 0 && tile.complete).then(|| uniform_class(ground, r, origin, &tile.cone)).flatten();
    match plain {
        Some((class, object)) => Some(TileFill::Plain(class, object)),
        None => covering_wall(rays, solids, depths, r, origin[2], tile, reached).map(|(index, t, d)| TileFill::Wall {
            index,
            t,
            d,
        }),
    }
}

/// `ray` (camera frame) turned into the field by `r`.
pub fn turn(r: &[[f32; 3]; 3], ray: [f32; 3]) -> [f32; 3] {
    [
        r[0][0] * ray[0] + r[0][1] * ray[1] + r[0][2] * ray[2],
        r[1][0] * ray[0] + r[1][1] * ray[1] + r[1][2] * ray[2],
        r[2][0] * ray[0] + r[2][1] * ray[1] + r[2][2] * ray[2],
    ]
}

/// The candidate solid met along `d` before the floor (camera `height` above it), and where;
/// None when the ray meets the floor first or nothing. Of two at the same distance the floor
/// wins, then the solid earlier in the scene's order.
pub fn nearest(
    solids: &[Solid],
    depths: &Depths,
    mut candidates: u128,
    d: [f32; 3],
    height: f32,
) -> Option<(usize, f32)> {
    let mut best = None;
    let mut best_t = if d[2] < -1e-6 { height / -d[2] } else { f32::INFINITY };
    // The floor's rank is below every solid's.
    let mut best_rank = 0u32;
    while candidates != 0 {
        let index = candidates.trailing_zeros() as usize;
        candidates &= candidates - 1;
        // Every later candidate lies beyond this one's near side: none can come nearer.
        if depths.nears.get(index).is_some_and(|&near| near > best_t) {
            break;
        }
        let Some(t) = solids.get(index).and_then(|s| s.shape.hit(d)) else {
            continue;
        };
        let rank = depths.ranks.get(index).map_or(u32::MAX, |&rank| u32::from(rank) + 1);
        if t < best_t || (t == best_t && rank < best_rank) {
            (best, best_t, best_rank) = (Some((index, t)), t, rank);
        }
    }
    best
}
