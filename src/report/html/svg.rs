//! Hand-built SVG for the HTML report: escaping, colours, the field to scale.

use crate::viewer::hello::FieldGeometry;

/// Text for HTML and SVG content and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The colour of a team (first red, second blue, others green), CSS hex.
pub fn team_colour(team_index: usize) -> &'static str {
    ["#c62828", "#1565c0", "#2e7d32"][team_index.min(2)]
}

/// Colours of the time buckets along a trajectory, early to late.
pub const TIME_COLOURS: [&str; 5] = ["#0d0887", "#6a00a8", "#b12a90", "#e16462", "#f48c06"];

/// Match time as minutes:seconds.
pub fn clock(ms: u64) -> String {
    let seconds = ms / 1000;
    format!("{}:{:02}", seconds / 60, seconds % 60)
}

/// The field plus its border, drawn `width` pixels wide; metres map to pixels, y up.
#[derive(Debug, Clone, Copy)]
pub struct FieldView {
    pub field: FieldGeometry,
    pub scale: f64,
    pub width: f64,
    pub height: f64,
}

impl FieldView {
    pub fn new(field: &FieldGeometry, width: f64) -> FieldView {
        let scale = width / (field.length + 2.0 * field.border);
        FieldView { field: *field, scale, width, height: scale * (field.width + 2.0 * field.border) }
    }

    /// Pixel coordinates of an absolute position.
    pub fn px(&self, x: f64, y: f64) -> (f64, f64) {
        let (hx, hy) = (self.field.length / 2.0 + self.field.border, self.field.width / 2.0 + self.field.border);
        ((x + hx) * self.scale, (hy - y) * self.scale)
    }

    /// The field's green, lines and goals (blue goal at −x, yellow at +x).
    pub fn background(&self) -> String {
        let f = &self.field;
        let (hl, hw) = (f.length / 2.0, f.width / 2.0);
        let mut svg =
            format!(r##"<rect x="0" y="0" width="{:.1}" height="{:.1}" fill="#e3efdf"/>"##, self.width, self.height);
        let line = r##"fill="none" stroke="#9cbf95" stroke-width="1.5""##;
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64, style: &str| {
            let (a, b) = (self.px(x0.min(x1), y0.max(y1)), self.px(x0.max(x1), y0.min(y1)));
            format!(
                r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" {style}/>"#,
                a.0,
                a.1,
                b.0 - a.0,
                b.1 - a.1
            )
        };
        svg.push_str(&rect(-hl, -hw, hl, hw, line));
        let (top, bottom) = (self.px(0.0, hw), self.px(0.0, -hw));
        svg.push_str(&format!(
            r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" {line}/>"#,
            top.0, top.1, bottom.0, bottom.1
        ));
        let centre = self.px(0.0, 0.0);
        svg.push_str(&format!(
            r#"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" {line}/>"#,
            centre.0,
            centre.1,
            f.centre_circle_diameter / 2.0 * self.scale
        ));
        for sign in [-1.0, 1.0] {
            let inner = sign * (hl - f.penalty_area_depth);
            svg.push_str(&rect(sign * hl, -f.penalty_area_width / 2.0, inner, f.penalty_area_width / 2.0, line));
            let colour = if sign > 0.0 { "#f9d71c" } else { "#42a5f5" };
            let goal = format!(r##"fill="{colour}" stroke="#555" stroke-width="0.5""##);
            svg.push_str(&rect(sign * hl, -f.goal_width / 2.0, sign * (hl + f.goal_depth), f.goal_width / 2.0, &goal));
        }
        svg
    }
}

/// A mark drawn at a pixel position: `shape` one of the report's mark shapes.
pub fn mark(shape: MarkShape, x: f64, y: f64, colour: &str, title: &str) -> String {
    let title = format!("<title>{}</title>", escape(title));
    match shape {
        MarkShape::Dot => format!(r#"<circle cx="{x:.1}" cy="{y:.1}" r="4" fill="{colour}">{title}</circle>"#),
        MarkShape::Square => format!(
            r#"<rect x="{:.1}" y="{:.1}" width="8" height="8" fill="{colour}">{title}</rect>"#,
            x - 4.0,
            y - 4.0
        ),
        MarkShape::Cross => format!(
            r#"<path d="M{:.1},{:.1}l9,9m0,-9l-9,9" stroke="{colour}" stroke-width="2.5" fill="none">{title}</path>"#,
            x - 4.5,
            y - 4.5
        ),
        MarkShape::Ring => format!(
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="5.5" fill="white" stroke="{colour}" stroke-width="2.5">{title}</circle>"#
        ),
        MarkShape::Diamond => format!(
            r#"<path d="M{x:.1},{:.1}l6,6l-6,6l-6,-6z" fill="white" stroke="{colour}" stroke-width="2">{title}</path>"#,
            y - 6.0
        ),
        MarkShape::Triangle => format!(r#"<path d="M{x:.1},{:.1}l6,10h-12z" fill="{colour}">{title}</path>"#, y - 6.0),
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkShape {
    Dot,
    Square,
    Cross,
    Ring,
    Diamond,
    Triangle,
}
