//! The exponents of one landmark for a block of four particles in AVX2 registers: the lane by
//! lane arithmetic of [`super::measurement_blocks`] written with the processor's vector
//! instructions, which the compiler does not find on its own for it (the `hypot` correction
//! selects between two branches). Every instruction is an IEEE operation on each lane (add,
//! subtract, multiply, divide, square root, compare, select), in the order of
//! [`super::measurement_update::gauss_exponent`], without fused multiply-add: the same bits.

use std::arch::x86_64::*;

use super::config::MeasurementParams;
use super::map::MapPoint;
use super::measurement_blocks::{Frames, LANES};
use super::measurement_update::gauss_exponent;
use super::observation::Observation;
use crate::world::hypot::{LARGEST, RATIO, SMALLEST};

/// [`super::measurement_blocks`]'s exponents of `landmark` for the block's four lanes; a lane
/// outside the inlined `hypot`'s range is computed again on its own with the library's.
#[target_feature(enable = "avx2")]
pub(super) fn block_exponents(
    frame: &Frames,
    landmark: MapPoint,
    seen: &Observation,
    params: &MeasurementParams,
) -> [f64; LANES] {
    let load = |lanes: &[f64; LANES]| _mm256_set_pd(lanes[3], lanes[2], lanes[1], lanes[0]);
    let (x, y, sin, cos) = (load(&frame.x), load(&frame.y), load(&frame.sin), load(&frame.cos));
    let splat = _mm256_set1_pd;
    let (two, four) = (splat(2.0), splat(4.0));
    // The landmark in each lane's body frame; -sin flips the sign bit, as negation does.
    let (dx, dy) = (_mm256_sub_pd(splat(landmark.x), x), _mm256_sub_pd(splat(landmark.y), y));
    let minus_sin = _mm256_xor_pd(sin, splat(-0.0));
    let forward = _mm256_add_pd(_mm256_mul_pd(cos, dx), _mm256_mul_pd(sin, dy));
    let left = _mm256_add_pd(_mm256_mul_pd(minus_sin, dx), _mm256_mul_pd(cos, dy));
    // `hypot::corrected`: the larger and the smaller magnitude, the range, both corrections.
    let (magnitude_x, magnitude_y) = (_mm256_andnot_pd(splat(-0.0), forward), _mm256_andnot_pd(splat(-0.0), left));
    let x_smaller = _mm256_cmp_pd::<_CMP_LT_OQ>(magnitude_x, magnitude_y);
    let ax = _mm256_blendv_pd(magnitude_x, magnitude_y, x_smaller);
    let ay = _mm256_blendv_pd(magnitude_y, magnitude_x, x_smaller);
    let in_range = _mm256_and_pd(
        _mm256_and_pd(
            _mm256_cmp_pd::<_CMP_LE_OQ>(ax, splat(LARGEST)),
            _mm256_cmp_pd::<_CMP_GE_OQ>(ay, splat(SMALLEST)),
        ),
        _mm256_cmp_pd::<_CMP_GT_OQ>(ay, _mm256_mul_pd(ax, splat(RATIO))),
    );
    let h = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(ax, ax), _mm256_mul_pd(ay, ay)));
    let near = _mm256_cmp_pd::<_CMP_LE_OQ>(h, _mm256_mul_pd(two, ay));
    let (delta_y, delta_x) = (_mm256_sub_pd(h, ay), _mm256_sub_pd(h, ax));
    let t1_near = _mm256_mul_pd(ax, _mm256_sub_pd(_mm256_mul_pd(two, delta_y), ax));
    let t1_far = _mm256_mul_pd(_mm256_mul_pd(two, delta_x), _mm256_sub_pd(ax, _mm256_mul_pd(two, ay)));
    let t2_near = _mm256_mul_pd(_mm256_sub_pd(delta_y, _mm256_mul_pd(two, _mm256_sub_pd(ax, ay))), delta_y);
    let t2_far = _mm256_add_pd(
        _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(four, delta_x), ay), ay),
        _mm256_mul_pd(delta_x, delta_x),
    );
    let (t1, t2) = (_mm256_blendv_pd(t1_far, t1_near, near), _mm256_blendv_pd(t2_far, t2_near, near));
    let distance = _mm256_sub_pd(h, _mm256_div_pd(_mm256_add_pd(t1, t2), _mm256_mul_pd(two, h)));
    // The Gaussian's exponent with a spread growing with the distance.
    let sigma = _mm256_add_pd(splat(params.noise_base), _mm256_mul_pd(splat(params.noise_per_metre), distance));
    let along = _mm256_sub_pd(forward, splat(seen.forward));
    let across = _mm256_sub_pd(left, splat(seen.left));
    let squared = _mm256_add_pd(_mm256_mul_pd(along, along), _mm256_mul_pd(across, across));
    let exponent = _mm256_div_pd(_mm256_mul_pd(splat(-0.5), squared), _mm256_mul_pd(sigma, sigma));
    let mut exponents = [0.0; LANES];
    // SAFETY: `exponents` holds four f64, what an unaligned store writes.
    unsafe { _mm256_storeu_pd(exponents.as_mut_ptr(), exponent) };
    let usable = _mm256_movemask_pd(in_range);
    if usable != 0b1111 {
        let (mut forwards, mut lefts) = ([0.0; LANES], [0.0; LANES]);
        // SAFETY: as above.
        unsafe {
            _mm256_storeu_pd(forwards.as_mut_ptr(), forward);
            _mm256_storeu_pd(lefts.as_mut_ptr(), left);
        }
        for lane in 0..LANES {
            if usable & (1 << lane) == 0 {
                exponents[lane] = gauss_exponent((forwards[lane], lefts[lane]), seen, params);
            }
        }
    }
    exponents
}
