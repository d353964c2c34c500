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

impl Ground {
    /// What the floor shows everywhere in the disk of `radius` around absolute (x, y), when it
    /// shows one thing there: beyond the carpet, or plain carpet with no paint and no carpet
    /// edge in the disk. None when the disk may hold more than one (the pixels then decide).
    pub fn uniform_in_disk(&self, x: f32, y: f32, radius: f32) -> Option<(ColourClass, SceneObject)> {
        // Folding is 1-Lipschitz per axis: every folded point of the disk lies within `radius`
        // of the folded centre, so the folded quadrant's paint can be tested alone.
        let (x, y) = (x.abs(), y.abs());
        if x - radius > self.carpet[0] || y - radius > self.carpet[1] {
            return Some((ColourClass::Unknown, SceneObject::Background));
        }
        if x + radius >= self.carpet[0] || y + radius >= self.carpet[1] {
            return None;
        }
        let reaches_stripe = self.stripes.iter().any(|s| {
            let dx = (s.min[0] - x).max(x - s.max[0]).max(0.0);
            let dy = (s.min[1] - y).max(y - s.max[1]).max(0.0);
            dx * dx + dy * dy <= radius * radius
        });
        let centre = x.hypot(y);
        let reaches_circle = centre + radius >= self.circle_inner.sqrt() && centre - radius <= self.circle_outer.sqrt();
        (!reaches_stripe && !reaches_circle).then_some((ColourClass::Field, SceneObject::Carpet))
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

    #[test]
    fn a_disk_is_uniform_only_away_from_paint_and_the_carpet_edge() {
        let field = Field::new(&SimConfig::defaults().unwrap().field);
        let ground = Ground::new(&field);
        let carpet = Some((ColourClass::Field, SceneObject::Carpet));
        assert_eq!(ground.uniform_in_disk(1.0, 0.5, 0.1), carpet);
        assert_eq!(ground.uniform_in_disk(-1.0, -0.5, 0.1), carpet, "folded");
        assert_eq!(ground.uniform_in_disk(0.1, 1.0, 0.1), None, "touches the half-way line");
        assert_eq!(ground.uniform_in_disk(0.9, 0.0, 0.35), None, "touches the centre circle");
        assert_eq!(ground.uniform_in_disk(1.5, 0.5, 0.4), carpet, "between circle and penalty area");
        assert_eq!(ground.uniform_in_disk(3.6, 0.0, 0.2), None, "straddles the carpet edge");
        assert_eq!(ground.uniform_in_disk(4.5, 0.0, 0.2), Some((ColourClass::Unknown, SceneObject::Background)));
        // Every point of a uniform disk agrees with the pointwise test.
        for (cx, cy, r) in [(1.0f32, 0.5f32, 0.1f32), (1.5, 0.5, 0.4), (4.5, 0.0, 0.2), (-2.0, 1.2, 0.2)] {
            if let Some(class) = ground.uniform_in_disk(cx, cy, r) {
                for k in 0..64 {
                    let angle = k as f32 * 0.098;
                    let (px, py) = (cx + r * 0.999 * angle.cos(), cy + r * 0.999 * angle.sin());
                    assert_eq!(ground.at(px, py), class, "({px}, {py}) in the disk around ({cx}, {cy})");
                }
            }
        }
    }
}
