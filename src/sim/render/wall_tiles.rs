//! The shortcut for tiles that lie wholly on one goal wall or crossbar: when every ray along a
//! tile's border meets the same one-coloured box (a flat class and the walls' one shading: the
//! same colour at every point it shows) first, and every other candidate solid of the tile lies
//! beyond the farthest of those hits, the tile shows the box at every pixel and is filled
//! without its inner rays being cast.
//!
//! Why the inner rays need no casting. The rays from the optical centre that meet a convex
//! solid form a convex cone, and a tile's inner rays lie inside the cone of its border rays
//! (through a rectilinear lens a pixel row is a plane of rays; the fisheye bends the 16 pixels
//! of a tile's side by a fraction of a pixel in direction, and an inner ray lies one pixel
//! inside: a test finds every inner ray of the three cameras at least 0.66 pixels inside the
//! cone, where the rays' `f32` rounding is a few millionths of one): every inner ray meets the
//! box. An inner ray is a positive sum of border rays, so a convex sum of their hit points lies
//! on it, inside the box: it meets the box no farther than the farthest border hit, before any
//! other candidate (the culling keeps every solid a tile's rays may meet, with the least
//! distance at which each can be met). The box stands on the floor, so a ray meets it before
//! the floor. The frame's bytes are the same with and without the shortcut (a test renders
//! seeded views both ways, from inside and in front of the goals).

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

#[cfg(test)]
mod tests {
    use super::super::rays::TILE;
    use super::*;
    use crate::hw::camera::Lens;
    use crate::sim::config::SimConfig;
    use crate::vocabulary::robot::Generation;

    /// Gnomonic coordinates of `ray` about `axis` (orthonormal `u`, `v` across it): great
    /// circles become straight lines, so the cone of some rays becomes the convex hull of
    /// their points.
    fn gnomonic(ray: [f64; 3], axis: [f64; 3], u: [f64; 3], v: [f64; 3]) -> (f64, f64) {
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let along = dot(ray, axis);
        (dot(ray, u) / along, dot(ray, v) / along)
    }

    /// Convex hull (counter-clockwise) of points, by the monotone chain.
    fn hull(mut points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
        points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0);
        let mut chain: Vec<(f64, f64)> = Vec::new();
        for pass in 0..2 {
            let start = chain.len();
            let ordered: Vec<(f64, f64)> =
                if pass == 0 { points.clone() } else { points.iter().rev().copied().collect() };
            for p in ordered {
                while chain.len() >= start + 2 && cross(chain[chain.len() - 2], chain[chain.len() - 1], p) <= 0.0 {
                    chain.pop();
                }
                chain.push(p);
            }
            chain.pop();
        }
        chain
    }

    /// The claim the shortcut rests on: in every complete tile of the three cameras, every
    /// inner ray lies inside the cone of the tile's border rays, by at least half a pixel (the
    /// fisheye's bending of a tile's side stays well below the one pixel an inner ray lies in).
    #[test]
    fn every_inner_ray_of_a_tile_lies_inside_the_cone_of_its_border_rays() {
        let sim = SimConfig::defaults().unwrap();
        for (generation, width, height) in
            [(Generation::Gen2009, 320, 240), (Generation::Gen2009, 640, 480), (Generation::Gen2008, 160, 120)]
        {
            let profile = sim.render.profile(generation);
            let camera = sim.perception.camera(generation);
            let lens = Lens::new(profile.lens, width, height, camera.fov_horizontal).unwrap();
            let rays = LensRays::new(lens);
            let mut least_margin = f64::INFINITY;
            let mut checked = 0;
            for tile in rays.tiles.iter().filter(|t| t.complete && t.x1 - t.x0 == TILE && t.y1 - t.y0 == TILE) {
                let ray = |x: u32, y: u32| rays.rays[(y * width + x) as usize].unwrap().map(f64::from);
                let axis = tile.cone.axis.map(f64::from);
                let helper = if axis[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
                let cross = |a: [f64; 3], b: [f64; 3]| {
                    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
                };
                let norm = |a: [f64; 3]| {
                    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
                    a.map(|c| c / n)
                };
                let u = norm(cross(axis, helper));
                let v = cross(axis, u);
                let point = |x: u32, y: u32| gnomonic(ray(x, y), axis, u, v);
                let (x0, y0, x1, y1) = (tile.x0, tile.y0, tile.x1 - 1, tile.y1 - 1);
                let border: Vec<(f64, f64)> = (x0..=x1)
                    .flat_map(|x| [(x, y0), (x, y1)])
                    .chain((y0 + 1..y1).flat_map(|y| [(x0, y), (x1, y)]))
                    .map(|(x, y)| point(x, y))
                    .collect();
                let pixel = {
                    let (a, b) = (point(x0, y0), point(x0 + 1, y0));
                    (a.0 - b.0).hypot(a.1 - b.1)
                };
                let edges = hull(border);
                for y in y0 + 1..y1 {
                    for x in x0 + 1..x1 {
                        let p = point(x, y);
                        // The least distance inside the hull's edges, in pixels.
                        let margin = (0..edges.len())
                            .map(|k| {
                                let (a, b) = (edges[k], edges[(k + 1) % edges.len()]);
                                let length = (b.0 - a.0).hypot(b.1 - a.1);
                                ((b.0 - a.0) * (p.1 - a.1) - (b.1 - a.1) * (p.0 - a.0)) / length / pixel
                            })
                            .fold(f64::INFINITY, f64::min);
                        least_margin = least_margin.min(margin);
                        checked += 1;
                    }
                }
            }
            assert!(checked > 10_000, "{generation:?} {width}x{height}: only {checked} inner rays checked");
            assert!(
                least_margin >= 0.5,
                "{generation:?} {width}x{height}: an inner ray lies only {least_margin:.3} pixels inside its tile's border cone"
            );
        }
    }
}
