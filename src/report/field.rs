//! The field drawn to scale in a chart whose coordinates are the absolute frame (metres).

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::viewer::hello::FieldGeometry;

pub type FieldChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The chart's x and y ranges: field plus border.
pub fn extent(field: &FieldGeometry) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let (x, y) = (field.length / 2.0 + field.border, field.width / 2.0 + field.border);
    (-x..x, -y..y)
}

/// Pixel size that keeps metres square for a chart `width` wide (plus label margins).
pub fn height_for(field: &FieldGeometry, width: u32) -> u32 {
    let (x, y) = extent(field);
    ((f64::from(width) - 60.0) * (y.end - y.start) / (x.end - x.start) + 90.0) as u32
}

pub fn draw_lines<DB: DrawingBackend>(
    chart: &mut FieldChart<'_, DB>,
    field: &FieldGeometry,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (hl, hw) = (field.length / 2.0, field.width / 2.0);
    let line = WHITE.stroke_width(2);
    let green = RGBColor(46, 125, 50);
    let (x, y) = extent(field);
    chart.draw_series(std::iter::once(Rectangle::new([(x.start, y.start), (x.end, y.end)], green.filled())))?;
    chart.draw_series(std::iter::once(Rectangle::new([(-hl, -hw), (hl, hw)], line)))?;
    chart.draw_series(std::iter::once(PathElement::new(vec![(0.0, -hw), (0.0, hw)], line)))?;
    let r = field.centre_circle_diameter / 2.0;
    let circle: Vec<(f64, f64)> =
        (0..=72).map(|i| f64::from(i) * std::f64::consts::TAU / 72.0).map(|a| (r * a.cos(), r * a.sin())).collect();
    chart.draw_series(std::iter::once(PathElement::new(circle, line)))?;
    for sign in [1.0, -1.0] {
        let inner = sign * (hl - field.penalty_area_depth);
        let w = field.penalty_area_width / 2.0;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(sign * hl, w), (inner, w), (inner, -w), (sign * hl, -w)],
            line,
        )))?;
        let colour = if sign > 0.0 { RGBColor(253, 216, 53) } else { RGBColor(30, 136, 229) };
        let back = sign * (hl + field.goal_depth);
        chart.draw_series(std::iter::once(Rectangle::new(
            [(sign * hl, field.goal_width / 2.0), (back, -field.goal_width / 2.0)],
            colour.filled(),
        )))?;
    }
    Ok(())
}
