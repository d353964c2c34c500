//! A circle through edge points: the algebraic least-squares fit (minimising Σ(x² + y² + Dx + Ey
//! + F)²), solved in coordinates relative to the points' mean for a well-conditioned system.

use nalgebra::{Matrix3, Vector3};

/// A fitted circle and the root-mean-square distance of the points from it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Circle {
    pub x: f64,
    pub y: f64,
    pub radius: f64,
    pub rms_error: f64,
}

/// The circle through `points`; None for fewer than three points or points on a line.
pub fn fit_circle(points: &[(f64, f64)]) -> Option<Circle> {
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as f64;
    let (mean_x, mean_y) = points.iter().fold((0.0, 0.0), |(sx, sy), (x, y)| (sx + x, sy + y));
    let (mean_x, mean_y) = (mean_x / n, mean_y / n);
    let mut a = Matrix3::zeros();
    let mut b = Vector3::zeros();
    for &(x, y) in points {
        let (x, y) = (x - mean_x, y - mean_y);
        let z = x * x + y * y;
        let row = Vector3::new(x, y, 1.0);
        a += row * row.transpose();
        b -= row * z;
    }
    let solution = a.lu().solve(&b)?;
    let (cx, cy) = (-solution.x / 2.0, -solution.y / 2.0);
    let squared = cx * cx + cy * cy - solution.z;
    if !(squared > 0.0 && squared.is_finite()) {
        return None;
    }
    let radius = squared.sqrt();
    let rms_error =
        (points.iter().map(|&(x, y)| ((x - mean_x - cx).hypot(y - mean_y - cy) - radius).powi(2)).sum::<f64>() / n)
            .sqrt();
    Some(Circle { x: cx + mean_x, y: cy + mean_y, radius, rms_error })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_on_an_arc_give_their_circle() {
        let points: Vec<(f64, f64)> =
            (0..10).map(|i| f64::from(i) * 0.3).map(|a: f64| (100.0 + 7.0 * a.cos(), 50.0 + 7.0 * a.sin())).collect();
        let circle = fit_circle(&points).unwrap();
        assert!((circle.x - 100.0).abs() < 1e-6 && (circle.y - 50.0).abs() < 1e-6);
        assert!((circle.radius - 7.0).abs() < 1e-6 && circle.rms_error < 1e-6);
        assert_eq!(fit_circle(&[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)]), None);
    }
}
