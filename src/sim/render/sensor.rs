//! The image sensor: the scene's light as three planes (Y, U, V per pixel), sensor noise, and
//! the YUYV bytes the camera delivers (each pair of pixels shares its mean U and V).

use rand::RngCore;
use rand_chacha::ChaCha8Rng;

use super::config::NoiseConfig;

/// Luma and chroma per pixel, row by row, before noise and quantisation.
#[derive(Debug, Clone, PartialEq)]
pub struct Planes {
    pub width: u32,
    pub height: u32,
    pub y: Vec<f32>,
    pub u: Vec<f32>,
    pub v: Vec<f32>,
}

impl Planes {
    /// Black everywhere (what a pixel outside the lens's image circle reads).
    pub fn new(width: u32, height: u32) -> Planes {
        let pixels = width as usize * height as usize;
        Planes { width, height, y: vec![16.0; pixels], u: vec![128.0; pixels], v: vec![128.0; pixels] }
    }

    pub fn set(&mut self, index: usize, colour: [f32; 3]) {
        if let (Some(y), Some(u), Some(v)) = (self.y.get_mut(index), self.u.get_mut(index), self.v.get_mut(index)) {
            (*y, *u, *v) = (colour[0], colour[1], colour[2]);
        }
    }
}

/// Standard deviation of the sum of two uniform bytes minus 255: the noise shape drawn below.
const TRIANGLE_SIGMA: f32 = 104.5;

/// The sensor's noise levels.
pub struct Sensor {
    luma: f32,
    chroma: f32,
}

/// To the nearest byte (adding a half and truncating: no call into libm per pixel).
fn quantise(value: f32) -> u8 {
    (value.clamp(0.0, 255.0) + 0.5) as u8
}

/// Zero-mean noise of standard deviation `sigma` from 16 random bits (two bytes summed: a
/// triangular shape, cheap enough for every pixel).
fn noise(bits: u64, sigma: f32) -> f32 {
    let (low, high) = ((bits & 0xff) as f32, ((bits >> 8) & 0xff) as f32);
    (low + high - 255.0) * (sigma / TRIANGLE_SIGMA)
}

impl Sensor {
    pub fn new(config: &NoiseConfig) -> Sensor {
        Sensor { luma: config.luma as f32, chroma: config.chroma as f32 }
    }

    /// The random bits of a frame of `pixels` pixels, drawn in pixel order on the calling
    /// thread: one 64-bit draw per pixel pair (Y0, Y1, U, V), so a frame of a given size
    /// always takes the same number of draws.
    pub fn draw(pixels: usize, rng: &mut ChaCha8Rng, bits: &mut Vec<u64>) {
        bits.clear();
        bits.extend((0..Self::draws(pixels)).map(|_| rng.next_u64()));
    }

    /// How many 64-bit draws [`Sensor::draw`] takes for a frame of `pixels` pixels.
    pub fn draws(pixels: usize) -> usize {
        pixels / 2
    }

    /// `rng` as [`Sensor::draw`] leaves it for a frame of `pixels` pixels, without drawing
    /// (a 64-bit draw takes two of the stream's 32-bit words).
    pub fn skip(pixels: usize, rng: &mut ChaCha8Rng) {
        rng.set_word_pos(rng.get_word_pos() + 2 * Self::draws(pixels) as u128);
    }

    /// The YUYV bytes of whole pixel pairs of the planes `y`, `u`, `v` with the noise of
    /// `bits` (one per pair, from [`Sensor::draw`]) into `out` (four bytes per pair).
    pub fn pack(&self, (y, u, v): (&[f32], &[f32], &[f32]), bits: &[u64], out: &mut [u8]) {
        // Whole pairs of each plane side by side: no bounds check per pixel.
        let (ys, us, vs) = (y.chunks_exact(2), u.chunks_exact(2), v.chunks_exact(2));
        for ((((out, y), u), v), &bits) in out.chunks_exact_mut(4).zip(ys).zip(us).zip(vs).zip(bits) {
            let y0 = y[0] + noise(bits, self.luma);
            let y1 = y[1] + noise(bits >> 16, self.luma);
            let u = (u[0] + u[1]) / 2.0 + noise(bits >> 32, self.chroma);
            let v = (v[0] + v[1]) / 2.0 + noise(bits >> 48, self.chroma);
            out.copy_from_slice(&[quantise(y0), quantise(u), quantise(y1), quantise(v)]);
        }
    }
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;

    #[test]
    fn skipping_a_frame_leaves_the_generator_where_drawing_it_does() {
        for (pixels, warm_up) in [(320 * 240, 0), (160 * 120, 3), (6, 1)] {
            let mut drawn = ChaCha8Rng::seed_from_u64(7);
            for _ in 0..warm_up {
                drawn.next_u32();
            }
            let mut skipped = drawn.clone();
            Sensor::draw(pixels, &mut drawn, &mut Vec::new());
            Sensor::skip(pixels, &mut skipped);
            assert_eq!(drawn.next_u64(), skipped.next_u64(), "{pixels} pixels after {warm_up} words");
        }
    }
}
