//! Camera images as the page shows them: a YUYV frame turned into RGB (BT.601), the same frame
//! with every pixel painted in the colour of its class (the colour table applied), and both as
//! PNG, which every browser decodes and which the `png` crate writes without a copy of the
//! frame on disk.

use crate::hw::camera::{ColourClass, Yuv, YuyvImage};
use crate::vision::ColourTable;

/// An RGB image, 3 bytes per pixel, row by row.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RgbImage {
    pub width: u32,
    pub height: u32,
    pub pixels: Vec<u8>,
}

/// One pixel's RGB (BT.601, the full range such cameras deliver).
pub fn rgb_of(colour: Yuv) -> [u8; 3] {
    let y = f32::from(colour.y);
    let u = f32::from(colour.u) - 128.0;
    let v = f32::from(colour.v) - 128.0;
    let channel = |value: f32| value.round().clamp(0.0, 255.0) as u8;
    [channel(y + 1.402 * v), channel(y - 0.344_136 * u - 0.714_136 * v), channel(y + 1.772 * u)]
}

/// The colour the page paints a class in.
pub fn class_colour(class: ColourClass) -> [u8; 3] {
    // match table: colour class → a colour a person recognises it by.
    match class {
        ColourClass::Unknown => [128, 128, 128],
        ColourClass::Field => [30, 140, 50],
        ColourClass::White => [255, 255, 255],
        ColourClass::Orange => [255, 140, 0],
        ColourClass::Yellow => [250, 225, 30],
        ColourClass::Blue => [30, 90, 230],
        ColourClass::Dark => [25, 25, 25],
        ColourClass::Cyan => [0, 220, 230],
        ColourClass::Magenta => [230, 0, 200],
    }
}

/// The image in RGB, every `step`-th pixel of every `step`-th row (1: all of them).
pub fn camera_rgb(image: &YuyvImage, step: u32) -> RgbImage {
    sample(image, step, rgb_of)
}

/// The image in RGB at 1/`step` of its size, each pixel the mean of a `step`×`step` block: less
/// noise than picking one pixel of the block, and smaller as PNG.
pub fn camera_rgb_averaged(image: &YuyvImage, step: u32) -> RgbImage {
    let step = step.max(1);
    let (width, height) = (image.width() / step, image.height() / step);
    let mut pixels = Vec::with_capacity(width as usize * height as usize * 3);
    for row in 0..height {
        for column in 0..width {
            let mut sum = [0u32; 3];
            for dy in 0..step {
                for dx in 0..step {
                    let colour = image.pixel(column * step + dx, row * step + dy).unwrap_or_default();
                    for (total, channel) in sum.iter_mut().zip(rgb_of(colour)) {
                        *total += u32::from(channel);
                    }
                }
            }
            let count = step * step;
            pixels.extend(sum.map(|total| ((total + count / 2) / count) as u8));
        }
    }
    RgbImage { width, height, pixels }
}

/// The image with the colour table applied: each pixel in its class's colour.
pub fn classified_rgb(image: &YuyvImage, table: &ColourTable, step: u32) -> RgbImage {
    sample(image, step, |colour| class_colour(table.classify_yuv(colour)))
}

fn sample(image: &YuyvImage, step: u32, paint: impl Fn(Yuv) -> [u8; 3]) -> RgbImage {
    let step = step.max(1);
    let (width, height) = (image.width().div_ceil(step), image.height().div_ceil(step));
    let mut pixels = Vec::with_capacity(width as usize * height as usize * 3);
    for row in (0..image.height()).step_by(step as usize) {
        for column in (0..image.width()).step_by(step as usize) {
            pixels.extend(paint(image.pixel(column, row).unwrap_or_default()));
        }
    }
    RgbImage { width, height, pixels }
}

/// The PNG of an RGB image.
pub fn png(image: &RgbImage) -> Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, image.width, image.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Best);
        encoder.set_filter(png::FilterType::Paeth);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(&image.pixels)?;
        writer.finish()?;
    }
    Ok(out)
}

/// The RGB image in a PNG (8-bit RGB only: what [`png`] writes).
pub fn decode_png(bytes: &[u8]) -> Result<RgbImage, String> {
    let decoder = png::Decoder::new(bytes);
    let mut reader = decoder.read_info().map_err(|e| format!("not a PNG: {e}"))?;
    let mut pixels = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut pixels).map_err(|e| format!("PNG image data: {e}"))?;
    if info.color_type != png::ColorType::Rgb || info.bit_depth != png::BitDepth::Eight {
        return Err(format!("a {:?} {:?} PNG, expected 8-bit RGB", info.color_type, info.bit_depth));
    }
    pixels.truncate(info.buffer_size());
    Ok(RgbImage { width: info.width, height: info.height, pixels })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grey_stays_grey_and_orange_is_orange() {
        assert_eq!(rgb_of(Yuv { y: 100, u: 128, v: 128 }), [100, 100, 100]);
        let [r, g, b] = rgb_of(Yuv { y: 150, u: 70, v: 200 });
        assert!(r > 230 && g < r && b < 60, "{r} {g} {b}");
    }

    #[test]
    fn a_subsampled_picture_survives_png() {
        let mut image = YuyvImage::filled(8, 6, Yuv { y: 60, u: 128, v: 128 }).unwrap();
        image.set_pixel(4, 2, Yuv { y: 200, u: 128, v: 128 });
        let half = camera_rgb(&image, 2);
        assert_eq!((half.width, half.height), (4, 3));
        assert_eq!(&half.pixels[(4 + 2) * 3..(4 + 2) * 3 + 3], &[200, 200, 200]);
        let back = decode_png(&png(&half).unwrap()).unwrap();
        assert_eq!(back, half);
        let classified = classified_rgb(&image, &ColourTable::standard(ColourClass::Field), 1);
        assert!(classified.pixels.chunks(3).all(|p| p == class_colour(ColourClass::Field)));
    }
}
