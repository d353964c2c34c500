//! The report's one font, shipped in the binary: DejaVu Sans (Bitstream Vera licence, see
//! `fonts/LICENSE-DejaVu.txt`), registered with plotters' ab_glyph text renderer as
//! "sans-serif", so drawing text needs no system font library.

use std::sync::OnceLock;

use plotters::style::FontStyle;

static DEJAVU_SANS: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");
static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();

/// Registers the font once per process; later calls return the first result.
pub fn ensure_registered() -> anyhow::Result<()> {
    let result = REGISTERED.get_or_init(|| {
        for style in [FontStyle::Normal, FontStyle::Bold] {
            plotters::style::register_font("sans-serif", style, DEJAVU_SANS)
                .map_err(|_| "the shipped DejaVu Sans font does not load".to_string())?;
        }
        Ok(())
    });
    result.clone().map_err(|e| anyhow::anyhow!(e))
}
