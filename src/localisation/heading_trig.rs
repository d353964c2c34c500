//! The sine and cosine of particle headings, remembered for the last heading asked. After a
//! resampling the set holds runs of copies of one pose side by side, so the next heading asked
//! is often the one before, bit for bit; its sine and cosine are then the ones already taken
//! (the same function of the same bits), and the library call is skipped.

/// The last heading's sine and cosine.
#[derive(Debug, Clone, Copy, Default)]
pub struct HeadingTrig {
    last: Option<(u64, f64, f64)>,
}

impl HeadingTrig {
    /// `heading.sin_cos()`, from memory when `heading` has the bits of the last one.
    pub fn sin_cos(&mut self, heading: f64) -> (f64, f64) {
        let bits = heading.to_bits();
        if let Some((last, sin, cos)) = self.last {
            if last == bits {
                return (sin, cos);
            }
        }
        let (sin, cos) = heading.sin_cos();
        self.last = Some((bits, sin, cos));
        (sin, cos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeated_and_new_headings_give_the_library_bits() {
        let mut trig = HeadingTrig::default();
        for heading in [0.3, 0.3, -0.0, 0.0, 0.0, 3.1, -3.1, -3.1, 0.3] {
            let (sin, cos) = trig.sin_cos(heading);
            let (expected_sin, expected_cos) = heading.sin_cos();
            assert_eq!((sin.to_bits(), cos.to_bits()), (expected_sin.to_bits(), expected_cos.to_bits()), "{heading}");
        }
    }
}
