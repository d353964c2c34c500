//! `hypot` without the library call, the same bits as the platform's: the filter takes the
//! distance of every landmark from every particle (hundreds of thousands a second in a match),
//! the simulator the distances between robots, obstacles and cameras every tick, and the call
//! with its range checks costs more than its arithmetic. For inputs in the common
//! range this is the correction step of glibc's `hypot` (Borges, "An improved algorithm for
//! hypot(a, b)", the variant without fused multiply-add), written out so that it inlines;
//! everything else (tiny, huge, far apart, not finite) goes to [`f64::hypot`]. The test
//! compares the two bit for bit, so a platform whose `hypot` rounds differently fails it.

/// Beyond these the library scales its inputs or returns the larger one; the bounds here are
/// inside its own, with room (its limits: 2^511, 2^-459, and a ratio of 2^-54).
pub(crate) const LARGEST: f64 = 1.0e150;
pub(crate) const SMALLEST: f64 = 1.0e-130;
pub(crate) const RATIO: f64 = 1.0 / 1_099_511_627_776.0; // 2^-40

/// `x.hypot(y)`, bit for bit.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    let (h, in_range) = corrected(x, y);
    if in_range {
        h
    } else {
        x.hypot(y)
    }
}

/// The corrected square root of `x² + y²` without a branch (both corrections computed, one
/// kept), and whether the inputs lie in the range where it is the library's bits; outside it
/// the first value means nothing. What [`hypot`] and the filter's four-particle blocks share:
/// with no branch, four of them fill one vector register.
#[inline(always)]
pub fn corrected(x: f64, y: f64) -> (f64, bool) {
    let (x, y) = (x.abs(), y.abs());
    let (ax, ay) = if x < y { (y, x) } else { (x, y) };
    // Comparisons with NaN fail: a NaN is out of range.
    let in_range = (ax <= LARGEST) & (ay >= SMALLEST) & (ay > ax * RATIO);
    let h = (ax * ax + ay * ay).sqrt();
    let near = h <= 2.0 * ay;
    let delta_y = h - ay;
    let delta_x = h - ax;
    let t1 = if near { ax * (2.0 * delta_y - ax) } else { 2.0 * delta_x * (ax - 2.0 * ay) };
    let t2 = if near { (delta_y - 2.0 * (ax - ay)) * delta_y } else { (4.0 * delta_x - ay) * ay + delta_x * delta_x };
    (h - (t1 + t2) / (2.0 * h), in_range)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn check(x: f64, y: f64) {
        let (ours, library) = (hypot(x, y), x.hypot(y));
        assert!(ours.to_bits() == library.to_bits() || (ours.is_nan() && library.is_nan()), "hypot({x:e}, {y:e})");
    }

    #[test]
    fn the_same_bits_as_the_library_over_the_filter_range_and_at_the_edges() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for _ in 0..2_000_000 {
            check(rng.gen_range(-12.0..12.0), rng.gen_range(-12.0..12.0));
        }
        for _ in 0..200_000 {
            // Ratios over the whole range, both branches of the correction.
            let x = rng.gen_range(-1.0..1.0) * 10f64.powi(rng.gen_range(-140..160));
            let y = rng.gen_range(-1.0..1.0) * 10f64.powi(rng.gen_range(-140..160));
            check(x, y);
            check(x, x * rng.gen_range(0.4..0.6));
        }
        for special in [0.0, -0.0, 1e-320, f64::MIN_POSITIVE, 1e300, f64::MAX, f64::INFINITY, f64::NAN] {
            for other in [0.0, 3.0, -4.0, 1e-200, 1e200, f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                check(special, other);
                check(other, special);
            }
        }
    }
}
