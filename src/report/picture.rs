//! One picture, written twice: PNG (bitmap) and SVG, from the same drawing code.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::viewer::picture::RgbImage;

pub type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

pub trait Picture {
    /// Pixels (PNG) or user units (SVG).
    fn size(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Writes `dir/stem.png` and `dir/stem.svg`; returns their paths.
pub fn write_both(dir: &Path, stem: &str, picture: &impl Picture) -> anyhow::Result<Vec<PathBuf>> {
    super::font::ensure_registered()?;
    let png = dir.join(format!("{stem}.png"));
    // Drawn into pixels, encoded by the PNG writer the viewer's camera frames use (plotters'
    // own file encoder would bring in a whole image library for this one call).
    let (width, height) = picture.size();
    let mut pixels = vec![0; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (width, height)).into_drawing_area();
        picture.draw(&root).map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
        root.present().map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    }
    let encoded = crate::viewer::picture::png(&RgbImage { width, height, pixels })
        .map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    std::fs::write(&png, encoded).map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    let svg = dir.join(format!("{stem}.svg"));
    {
        let root = SVGBackend::new(&svg, picture.size()).into_drawing_area();
        picture.draw(&root).map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
        root.present().map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
    }
    Ok(vec![png, svg])
}

/// Team colours of the report (first team red, second blue), in `shade` steps per robot.
pub fn team_colour(team_index: usize, shade: usize) -> RGBColor {
    let base: [(u8, u8, u8); 3] = match team_index {
        0 => [(211, 47, 47), (244, 143, 177), (136, 14, 79)],
        1 => [(25, 118, 210), (100, 181, 246), (13, 71, 161)],
        _ => [(56, 142, 60), (129, 199, 132), (27, 94, 32)],
    };
    let (r, g, b) = base[shade % 3];
    RGBColor(r, g, b)
}
