//! The ball: an orange blob found on the grid is looked at again at full resolution in a small
//! window around it (few pixels, so the budget holds), a circle is fitted to its edge, and its
//! position comes from two estimates fused by their expected errors: the centre's ray met with
//! the plane at ball-radius height, and the distance its apparent size gives.
//!
//! Edges against a robot (dark, cyan, magenta) or the image border are where the ball is hidden,
//! not where it ends, and do not enter the fit.

use super::blobs::Blob;
use super::circle_fit::{fit_circle, Circle};
use super::colour_table::ColourTable;
use super::config::BallParams;
use super::detections::BallDetection;
use super::geometry::FrameGeometry;
use super::runs::classify_at;
use crate::hw::camera::{ColourClass, PixelPoint, YuyvImage};
use crate::world::BodyPosition;

fn hides(class: ColourClass) -> bool {
    matches!(class, ColourClass::Dark | ColourClass::Cyan | ColourClass::Magenta)
}

/// The orange pixels of one window and the edge points of the ball.
struct Window {
    orange: u32,
    edges: Vec<(f64, f64)>,
    hidden_edges: u32,
    sum: (f64, f64),
}

fn look_closer(image: &YuyvImage, table: &ColourTable, blob: &Blob, margin: u32) -> (Window, usize) {
    let (width, height) = (image.width(), image.height());
    let x0 = u32::from(blob.min_x).saturating_sub(margin);
    let y0 = u32::from(blob.min_y).saturating_sub(margin);
    let x1 = (u32::from(blob.max_x) + margin).min(width - 1);
    let y1 = (u32::from(blob.max_y) + margin).min(height - 1);
    let (w, h) = ((x1 - x0 + 1) as usize, (y1 - y0 + 1) as usize);
    let mut classes = Vec::with_capacity(w * h);
    for y in y0..=y1 {
        for x in x0..=x1 {
            classes.push(classify_at(table, image.bytes(), width as usize, x as usize, y as usize));
        }
    }
    let mut window = Window { orange: 0, edges: Vec::new(), hidden_edges: 0, sum: (0.0, 0.0) };
    for row in 0..h {
        for column in 0..w {
            if classes[row * w + column] != ColourClass::Orange {
                continue;
            }
            let (x, y) = (f64::from(x0) + column as f64 + 0.5, f64::from(y0) + row as f64 + 0.5);
            window.orange += 1;
            window.sum.0 += x;
            window.sum.1 += y;
            for (dx, dy) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                let (nx, ny) = (column as i64 + dx, row as i64 + dy);
                let image_x = i64::from(x0) + nx;
                let image_y = i64::from(y0) + ny;
                if image_x < 0 || image_y < 0 || image_x >= i64::from(width) || image_y >= i64::from(height) {
                    window.hidden_edges += 1;
                    continue;
                }
                let neighbour = if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                    ColourClass::Unknown
                } else {
                    classes[ny as usize * w + nx as usize]
                };
                if neighbour == ColourClass::Orange {
                    continue;
                }
                if hides(neighbour) {
                    window.hidden_edges += 1;
                } else {
                    window.edges.push((x + dx as f64 * 0.5, y + dy as f64 * 0.5));
                }
            }
        }
    }
    (window, w * h)
}

/// Distance (horizontal, m) from the angular radius, and its expected error.
fn by_size(geometry: &FrameGeometry, circle: &Circle, params: &BallParams) -> Option<(f64, f64)> {
    let centre = PixelPoint { x: circle.x, y: circle.y };
    let lens_centre = geometry.lens.centre();
    let (dx, dy) = (circle.x - lens_centre.x, circle.y - lens_centre.y);
    let length = dx.hypot(dy);
    let (rx, ry) = if length > 1e-9 { (dx / length, dy / length) } else { (1.0, 0.0) };
    let mut half_angles = 0.0;
    for (ex, ey) in [(rx, ry), (-ry, rx)] {
        let a = PixelPoint { x: circle.x + ex * circle.radius, y: circle.y + ey * circle.radius };
        let b = PixelPoint { x: circle.x - ex * circle.radius, y: circle.y - ey * circle.radius };
        half_angles += geometry.angle_between(a, b) / 2.0;
    }
    let alpha = half_angles / 2.0;
    if !(alpha > 1e-6 && alpha < 1.4) {
        return None;
    }
    let range = params.radius / alpha.sin();
    let drop = geometry.mount.height - params.radius;
    let horizontal = (range * range - drop * drop).max(0.0).sqrt();
    let sigma_alpha = params.edge_sigma_px / geometry.pixels_per_radian(centre);
    let sigma = range * range / params.radius * sigma_alpha;
    Some((horizontal, sigma.max(1e-6)))
}

/// The ground-plane estimate's expected distance error.
fn ground_sigma(geometry: &FrameGeometry, centre: PixelPoint, distance: f64, params: &BallParams) -> f64 {
    let drop = (geometry.mount.height - params.radius).max(1e-3);
    let sigma_angle = params.centre_sigma_px / geometry.pixels_per_radian(centre);
    ((distance * distance + drop * drop) / drop * sigma_angle).max(1e-6)
}

/// The ball candidate of one orange blob, with the pixels it classified.
pub fn detect_ball(
    image: &YuyvImage,
    table: &ColourTable,
    geometry: &FrameGeometry,
    blob: &Blob,
    params: &BallParams,
) -> (Option<BallDetection>, usize) {
    let (window, classified) = look_closer(image, table, blob, params.window_margin);
    if window.orange < params.min_pixels {
        return (None, classified);
    }
    let count = f64::from(window.orange);
    let area_radius = (count / std::f64::consts::PI).sqrt();
    let fitted = (window.edges.len() >= 6).then(|| fit_circle(&window.edges)).flatten().filter(|c| {
        let (cx, cy) = (window.sum.0 / count, window.sum.1 / count);
        c.radius < 3.0 * area_radius + 2.0 && (c.x - cx).hypot(c.y - cy) < c.radius + 2.0
    });
    let circle = fitted.unwrap_or(Circle {
        x: window.sum.0 / count,
        y: window.sum.1 / count,
        radius: area_radius.max(0.5),
        rms_error: area_radius,
    });
    let centre = PixelPoint { x: circle.x, y: circle.y };
    let by_ground = geometry.ground(centre, params.radius);
    // The size is trusted when the edge is mostly visible: a hidden ball's circle is still fitted
    // from its visible arc, but a few pixels' ball says little about its size.
    let visible_edge = window.edges.len() as f64 / (window.edges.len() as f64 + f64::from(window.hidden_edges));
    let size = if fitted.is_some() { by_size(geometry, &circle, params) } else { None };
    let (distance, direction) = match (by_ground, size) {
        (Some(ground), Some((size_distance, size_sigma))) => {
            let ground_distance = ground.x.hypot(ground.y);
            let sigma_g = ground_sigma(geometry, centre, ground_distance, params);
            let (wg, ws) = (1.0 / (sigma_g * sigma_g), visible_edge / (size_sigma * size_sigma));
            ((ground_distance * wg + size_distance * ws) / (wg + ws), ground.y.atan2(ground.x))
        }
        (Some(ground), None) => (ground.x.hypot(ground.y), ground.y.atan2(ground.x)),
        (None, Some((size_distance, _))) => {
            let ray = geometry.body_ray(centre);
            (size_distance, ray.y.atan2(ray.x))
        }
        (None, None) => return (None, classified),
    };
    let body = BodyPosition { x: distance * direction.cos(), y: distance * direction.sin() };
    let fill = (count / (std::f64::consts::PI * circle.radius * circle.radius)).min(1.0);
    let fit_quality =
        if fitted.is_some() { (1.0 - circle.rms_error / circle.radius.max(0.5)).clamp(0.0, 1.0) } else { 0.5 };
    let size_quality = (count / 12.0).min(1.0);
    let confidence = (0.4 * fill.max(visible_edge) + 0.4 * fit_quality + 0.2 * size_quality).clamp(0.0, 1.0);
    let detection = BallDetection {
        centre,
        radius_px: circle.radius,
        by_ground,
        distance_by_size: size.map(|(d, _)| d),
        body,
        confidence,
    };
    (Some(detection), classified)
}
