//! The sine and cosine of particle headings, remembered for the last heading asked. After a
//! resampling the set holds runs of copies of one pose side by side, so the next heading asked
//! is often the one before, bit for bit; its sine and cosine are then the ones already taken
//! (the same function of the same bits), and the library call is skipped.
//!
//! [`ParticleTrig`] remembers them per particle as well: one frame's updates ask for the
//! same heading of a particle several times (the goal, line and crossing weights, the
//! estimate, and the next frame's motion update, which starts from it), and the particle's
//! heading changes only in the motion update and the resets.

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

/// The sine and cosine of every particle's heading, by the particle's index in the set, with
/// the bits of the heading they belong to: an entry is used only for a heading with those bits,
/// so a stale entry (a particle moved, resampled or replaced) costs one library call, never a
/// wrong value.
#[derive(Debug, Clone, Default)]
pub struct ParticleTrig {
    /// (heading bits, sine, cosine); a fresh entry is the true one of +0.0.
    entries: Vec<(u64, f64, f64)>,
    last: HeadingTrig,
}

impl ParticleTrig {
    /// Entries for a set of `count` particles (kept when the count stays: no allocation).
    pub fn fit(&mut self, count: usize) {
        if self.entries.len() != count {
            self.entries.resize(count, (0.0f64.to_bits(), 0.0, 1.0));
        }
    }

    /// `heading.sin_cos()` for particle `index`, from memory when its entry has these bits
    /// (or the last heading asked had them: the runs of copies after a resampling).
    pub fn sin_cos(&mut self, index: usize, heading: f64) -> (f64, f64) {
        let bits = heading.to_bits();
        match self.entries.get_mut(index) {
            Some(entry) => {
                if entry.0 != bits {
                    let (sin, cos) = self.last.sin_cos(heading);
                    *entry = (bits, sin, cos);
                }
                (entry.1, entry.2)
            }
            None => self.last.sin_cos(heading),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn particle_entries_give_the_library_bits_for_changed_and_unchanged_headings() {
        let mut trig = ParticleTrig::default();
        trig.fit(3);
        let runs: [[f64; 3]; 4] = [[0.0, 0.5, -2.0], [0.0, 0.5, -2.0], [0.1, 0.5, -0.0], [0.1, 3.0, 3.0]];
        for headings in runs {
            for (index, heading) in headings.into_iter().enumerate() {
                let expected = heading.sin_cos();
                let (sin, cos) = trig.sin_cos(index, heading);
                assert_eq!((sin.to_bits(), cos.to_bits()), (expected.0.to_bits(), expected.1.to_bits()));
            }
        }
        // Beyond the entries: computed all the same.
        assert_eq!(trig.sin_cos(7, 1.0), 1.0f64.sin_cos());
    }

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
