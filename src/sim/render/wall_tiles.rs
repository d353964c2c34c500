//! The shortcut for tiles that lie wholly on one goal wall or crossbar: when every ray along a
//! tile's border meets the same one-coloured box (a flat class and the walls' one shading: the
//! same colour at every point it shows) first, and every other candidate solid of the tile lies
//! beyond the farthest of those hits, the tile shows the box at every pixel and is filled
//! without its inner rays being cast.
//!
//! Why the inner rays need no casting. The rays from the optical centre that meet a convex
//! solid form a convex cone, and a tile's inner rays lie inside the cone of its border rays
//! (through a rectilinear lens a pixel row is a plane of rays; the fisheye bends the 16 pixels
//! of a tile's side by a small fraction of a pixel in direction, and an inner ray lies at least
//! one pixel inside): every inner ray meets the box. An inner ray is a positive sum of border
//! rays, so a convex sum of their hit points lies on it, inside the box: it meets the box no
//! farther than the farthest border hit, before any other candidate (the culling keeps every
//! solid a tile's rays may meet, with the least distance at which each can be met). The box
//! stands on the floor, so a ray meets it before the floor. The frame's bytes are the same with
//! and without the shortcut (a test renders seeded views both ways, from inside and in front of
//! the goals).

use super::cast::{nearest, turn, Depths};
use super::rays::{LensRays, Tile};
use super::shapes::Shape;
use super::solids::{Solid, Surface};

/// The box a tile lies wholly on (its index in `solids`), with the distance and field direction
/// of the tile's first ray (what its colour is computed from), or None when the tile's rays must
/// be cast. `reached`: the tile's candidates (a bit each in the test order of `solids`);
/// `r` turns camera-frame rays into the field; the optical centre is `height` above the floor.
pub fn covering_wall(
    rays: &LensRays,
    solids: &[Solid],
    depths: &Depths,
    r: &[[f32; 3]; 3],
    height: f32,
    tile: &Tile,
    reached: u128,
) -> Option<(usize, f32, [f32; 3])> {
    if !tile.complete || reached == 0 || tile.x1 - tile.x0 < 3 || tile.y1 - tile.y0 < 3 {
        return None;
    }
    let width = rays.lens.width();
    let meets = |x: u32, y: u32| -> Option<(usize, f32, [f32; 3])> {
        let ray = (*rays.rays.get((y * width + x) as usize)?)?;
        let d = turn(r, ray);
        nearest(solids, depths, reached, d, height).map(|(index, t)| (index, t, d))
    };
    let (x0, y0, x1, y1) = (tile.x0, tile.y0, tile.x1 - 1, tile.y1 - 1);
    // The corners first: most tiles that are not wholly on one box fail there.
    let (index, t, d) = meets(x0, y0)?;
    let solid = solids.get(index)?;
    if !matches!((solid.shape, solid.surface), (Shape::Cuboid { .. }, Surface::Flat(_))) {
        return None;
    }
    let mut farthest = t;
    let mut on_box = |x: u32, y: u32| -> Option<()> {
        let (hit, t, _) = meets(x, y)?;
        farthest = farthest.max(t);
        (hit == index).then_some(())
    };
    for (x, y) in [(x1, y0), (x0, y1), (x1, y1)] {
        on_box(x, y)?;
    }
    for x in x0 + 1..x1 {
        on_box(x, y0)?;
        on_box(x, y1)?;
    }
    for y in y0 + 1..y1 {
        on_box(x0, y)?;
        on_box(x1, y)?;
    }
    // Every other candidate lies beyond the farthest border hit, so beyond every inner one.
    let mut others = reached & !(1u128 << index);
    while others != 0 {
        let other = others.trailing_zeros() as usize;
        others &= others - 1;
        if !depths.nears.get(other).is_some_and(|&near| near > farthest) {
            return None;
        }
    }
    Some((index, t, d))
}
