//! The hand-made colour table: rules on hue, saturation and brightness, for a camera that has
//! not been calibrated yet. A calibrated table (`csbp vision calibrate`) replaces it.

use super::colour_table::ColourTable;
use crate::hw::camera::{ColourClass, Yuv};

/// Hue (degrees, 0..360), saturation (0..1) and value (0..1) of a YUV colour (BT.601, full range).
pub fn hue_saturation_value(colour: Yuv) -> (f64, f64, f64) {
    let y = f64::from(colour.y);
    let u = f64::from(colour.u) - 128.0;
    let v = f64::from(colour.v) - 128.0;
    let r = (y + 1.402 * v).clamp(0.0, 255.0) / 255.0;
    let g = (y - 0.344 * u - 0.714 * v).clamp(0.0, 255.0) / 255.0;
    let b = (y + 1.772 * u).clamp(0.0, 255.0) / 255.0;
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    let delta = max - min;
    let saturation = if max > 0.0 { delta / max } else { 0.0 };
    let hue = if delta <= 1e-9 {
        0.0
    } else if max == r {
        60.0 * ((g - b) / delta).rem_euclid(6.0)
    } else if max == g {
        60.0 * ((b - r) / delta + 2.0)
    } else {
        60.0 * ((r - g) / delta + 4.0)
    };
    (hue, saturation, max)
}

/// The class the rules give one colour.
pub fn classify_by_rules(colour: Yuv) -> ColourClass {
    let (hue, saturation, value) = hue_saturation_value(colour);
    if saturation < 0.25 {
        return if value > 0.7 {
            ColourClass::White
        } else if value < 0.22 {
            ColourClass::Dark
        } else {
            ColourClass::Unknown
        };
    }
    if value < 0.18 {
        return ColourClass::Dark;
    }
    if saturation < 0.35 {
        return ColourClass::Unknown;
    }
    match hue {
        h if h < 10.0 => ColourClass::Unknown,
        h if h < 40.0 => ColourClass::Orange,
        h if h < 70.0 => ColourClass::Yellow,
        h if h < 80.0 => ColourClass::Unknown,
        h if h < 165.0 => ColourClass::Field,
        h if h < 200.0 => ColourClass::Cyan,
        h if h < 255.0 => ColourClass::Blue,
        h if h < 280.0 => ColourClass::Unknown,
        h if h < 340.0 => ColourClass::Magenta,
        _ => ColourClass::Unknown,
    }
}

/// The table of these rules, 6 bits per channel.
pub fn hand_made_table() -> ColourTable {
    let mut table = ColourTable::standard(ColourClass::Unknown);
    for index in 0..table.cells().len() {
        let class = classify_by_rules(table.cell_centre(index));
        table.set(index, class);
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The YUV of an RGB colour (BT.601, full range).
    fn yuv(r: f64, g: f64, b: f64) -> Yuv {
        let y = 0.299 * r + 0.587 * g + 0.114 * b;
        let u = 128.0 + 0.564 * (b - y);
        let v = 128.0 + 0.713 * (r - y);
        Yuv { y: y.round() as u8, u: u.round() as u8, v: v.round() as u8 }
    }

    #[test]
    fn the_field_colours_get_their_classes() {
        let table = hand_made_table();
        for (rgb, class) in [
            ((255.0, 130.0, 0.0), ColourClass::Orange),
            ((230.0, 210.0, 20.0), ColourClass::Yellow),
            ((30.0, 70.0, 220.0), ColourClass::Blue),
            ((40.0, 150.0, 50.0), ColourClass::Field),
            ((240.0, 240.0, 240.0), ColourClass::White),
            ((25.0, 25.0, 30.0), ColourClass::Dark),
            ((20.0, 200.0, 220.0), ColourClass::Cyan),
            ((220.0, 30.0, 200.0), ColourClass::Magenta),
        ] {
            assert_eq!(table.classify_yuv(yuv(rgb.0, rgb.1, rgb.2)), class, "{rgb:?}");
        }
    }
}
