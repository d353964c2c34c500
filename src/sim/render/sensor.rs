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

/// 2²³: adding it to a float in 0..2²³ rounds it to a whole number (its unit in the last place
/// is 1), whose value then sits in the low bits of the sum's mantissa.
const WHOLE: f32 = 8_388_608.0;

/// To the nearest byte: clamped, plus a half, truncated — without a float-to-integer cast, whose
/// saturation keeps the loop below from compiling to vector code. The sum with [`WHOLE`] rounds
/// to the nearest whole number, one less when that lies above (truncation of a positive
/// number), and the byte is read off the mantissa. NaN reads 0, as the cast would give it;
/// every `f32` gives the byte of `(value.clamp(0.0, 255.0) + 0.5) as u8` (checked in a test
/// for every float from 0.25 to 258 and a sample of all others).
// `max` then `min`, not `clamp`: clamp keeps NaN, whose bits would read as a byte.
#[allow(clippy::manual_clamp)]
fn quantise(value: f32) -> u8 {
    let x = value.max(0.0).min(255.0) + 0.5;
    let nearest = (x + WHOLE) - WHOLE;
    let whole = if nearest > x { nearest - 1.0 } else { nearest };
    (whole + WHOLE).to_bits() as u8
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
    pub fn pack<'a>(&self, (y, u, v): (&'a [f32], &'a [f32], &'a [f32]), bits: &[u64], out: &mut [u8]) {
        // Blocks of pairs side by side (no bounds check per pixel, vector code), then the rest.
        let blocks = out
            .chunks_exact_mut(4 * BLOCK)
            .zip(y.chunks_exact(2 * BLOCK))
            .zip(u.chunks_exact(2 * BLOCK))
            .zip(v.chunks_exact(2 * BLOCK))
            .zip(bits.chunks_exact(BLOCK));
        let whole_blocks = blocks.len();
        for ((((out, y), u), v), bits) in blocks {
            let mut values = [0.0f32; 4 * BLOCK];
            for ((values, pair), &bits) in values.chunks_exact_mut(4).zip(0..BLOCK).zip(bits) {
                let pixels = [2 * pair, 2 * pair + 1];
                values.copy_from_slice(&self.pair(
                    pixels.map(|k| y[k]),
                    pixels.map(|k| u[k]),
                    pixels.map(|k| v[k]),
                    bits,
                ));
            }
            for (out, &value) in out.iter_mut().zip(&values) {
                *out = quantise(value);
            }
        }
        let (done, pixels_done) = (4 * BLOCK * whole_blocks, 2 * BLOCK * whole_blocks);
        let rest = |plane: &'a [f32]| -> &'a [f32] { plane.get(pixels_done..).unwrap_or(&[]) };
        let (ys, us, vs) = (rest(y).chunks_exact(2), rest(u).chunks_exact(2), rest(v).chunks_exact(2));
        let out = out.get_mut(done..).unwrap_or(&mut []);
        let bits = bits.get(BLOCK * whole_blocks..).unwrap_or(&[]);
        for ((((out, y), u), v), &bits) in out.chunks_exact_mut(4).zip(ys).zip(us).zip(vs).zip(bits) {
            let values = self.pair([y[0], y[1]], [u[0], u[1]], [v[0], v[1]], bits);
            out.copy_from_slice(&values.map(quantise));
        }
    }

    /// One pixel pair's Y0, U, Y1, V with noise, before quantisation.
    #[inline(always)]
    fn pair(&self, y: [f32; 2], u: [f32; 2], v: [f32; 2], bits: u64) -> [f32; 4] {
        [
            y[0] + noise(bits, self.luma),
            (u[0] + u[1]) / 2.0 + noise(bits >> 32, self.chroma),
            y[1] + noise(bits >> 16, self.luma),
            (v[0] + v[1]) / 2.0 + noise(bits >> 48, self.chroma),
        ]
    }
}

/// Pixel pairs packed at a time.
const BLOCK: usize = 8;

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;

    #[test]
    fn quantising_gives_every_float_the_byte_of_the_saturating_cast() {
        // Every float from 0.25 to 258 (where rounding decides), every 4099th of all the others,
        // and the special ones.
        let dense = 0.25f32.to_bits()..=258.0f32.to_bits();
        let sparse = (0..=u32::MAX).step_by(4099);
        let special = [f32::NAN, -f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 0.0, 255.5, 254.5, 0.5];
        let mismatches = dense
            .chain(sparse)
            .map(f32::from_bits)
            .chain(special)
            .filter(|&value| quantise(value) != (value.clamp(0.0, 255.0) + 0.5) as u8)
            .take(3)
            .collect::<Vec<_>>();
        assert!(mismatches.is_empty(), "{mismatches:?}");
    }

    #[test]
    fn packing_in_blocks_gives_the_bytes_pair_by_pair() {
        let sensor = Sensor { luma: 3.0, chroma: 2.0 };
        // 8 whole blocks and 5 pairs more; values beyond the byte range on both sides.
        let pixels = 2 * (8 * BLOCK + 5);
        let plane = |seed: f32| (0..pixels).map(|k| (k as f32 * seed).sin() * 160.0 + 128.0).collect::<Vec<_>>();
        let (y, u, v) = (plane(0.37), plane(0.71), plane(1.13));
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut bits = Vec::new();
        Sensor::draw(pixels, &mut rng, &mut bits);
        let mut packed = vec![0u8; pixels * 2];
        sensor.pack((&y, &u, &v), &bits, &mut packed);
        for (pair, &bits) in bits.iter().enumerate() {
            let (a, b) = (2 * pair, 2 * pair + 1);
            let expected = [
                (y[a] + noise(bits, 3.0)).clamp(0.0, 255.0),
                ((u[a] + u[b]) / 2.0 + noise(bits >> 32, 2.0)).clamp(0.0, 255.0),
                (y[b] + noise(bits >> 16, 3.0)).clamp(0.0, 255.0),
                ((v[a] + v[b]) / 2.0 + noise(bits >> 48, 2.0)).clamp(0.0, 255.0),
            ]
            .map(|value| (value + 0.5) as u8);
            assert_eq!(packed[4 * pair..4 * pair + 4], expected, "pair {pair}");
        }
    }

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
