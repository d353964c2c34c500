//! What the floor shows at a point: the green carpet, a white line or the centre circle, or
//! nothing of the field beyond the carpet.
//!
//! The field is symmetric about both axes, so the lines are folded into the quadrant x ≥ 0,
//! y ≥ 0 once and a point is tested by its |x|, |y|: five segments and the circle instead of
//! thirteen segments per pixel.

use super::labels::SceneObject;
use crate::hw::camera::ColourClass;
use crate::sim::field::Field;

/// An axis-aligned stripe of paint in the folded quadrant.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Stripe {
    min: [f32; 2],
    max: [f32; 2],
}

/// The painted floor.
#[derive(Debug, Clone, PartialEq)]
pub struct Ground {
    stripes: Vec<Stripe>,
    circle_inner: f32,
    circle_outer: f32,
    carpet: [f32; 2],
}

impl Ground {
    pub fn new(field: &Field) -> Ground {
        let half = field.config.line_width as f32 / 2.0;
        let mut stripes: Vec<Stripe> = Vec::new();
        for (a, b) in field.lines() {
            // Folded, a segment crossing an axis runs from the axis to its farther end.
            let fold = |p: f64, q: f64| {
                let low = if p.signum() != q.signum() { 0.0 } else { p.abs().min(q.abs()) };
                (low as f32, p.abs().max(q.abs()) as f32)
            };
            let ((x0, x1), (y0, y1)) = (fold(a.x, b.x), fold(a.y, b.y));
            let stripe = Stripe { min: [x0 - half, y0 - half], max: [x1 + half, y1 + half] };
            let known = stripes.iter().any(|s| {
                (0..2).all(|i| (s.min[i] - stripe.min[i]).abs() < 1e-4 && (s.max[i] - stripe.max[i]).abs() < 1e-4)
            });
            if !known {
                stripes.push(stripe);
            }
        }
        let radius = field.centre_circle_radius() as f32;
        Ground {
            stripes,
            circle_inner: (radius - half).max(0.0).powi(2),
            circle_outer: (radius + half).powi(2),
            carpet: [
                (field.half_length() + field.config.border) as f32,
                (field.half_width() + field.config.border) as f32,
            ],
        }
    }

    /// The class and object of the floor at absolute (x, y).
    pub fn at(&self, x: f32, y: f32) -> (ColourClass, SceneObject) {
        let (x, y) = (x.abs(), y.abs());
        if x > self.carpet[0] || y > self.carpet[1] {
            return (ColourClass::Unknown, SceneObject::Background);
        }
        // Every stripe tested without branching: the floor is most of every frame.
        let on_stripe = self
            .stripes
            .iter()
            .fold(false, |on, s| on | ((x >= s.min[0]) & (x <= s.max[0]) & (y >= s.min[1]) & (y <= s.max[1])));
        let r2 = x * x + y * y;
        if on_stripe || (r2 >= self.circle_inner && r2 <= self.circle_outer) {
            (ColourClass::White, SceneObject::Line)
        } else {
            (ColourClass::Field, SceneObject::Carpet)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::config::SimConfig;

    #[test]
    fn lines_circle_and_carpet() {
        let field = Field::new(&SimConfig::defaults().unwrap().field);
        let ground = Ground::new(&field);
        assert_eq!(ground.at(1.0, 0.5).1, SceneObject::Carpet);
        assert_eq!(ground.at(0.0, 1.0).1, SceneObject::Line, "half-way line");
        assert_eq!(ground.at(-3.0, -1.0).1, SceneObject::Line, "goal line");
        assert_eq!(ground.at(0.6, 0.0).1, SceneObject::Line, "centre circle");
        assert_eq!(ground.at(2.4, -0.5).1, SceneObject::Line, "penalty area front");
        assert_eq!(ground.at(3.5, 2.5).1, SceneObject::Carpet, "border carpet");
        assert_eq!(ground.at(4.0, 0.0).1, SceneObject::Background, "beyond the carpet");
    }
}
