//! The colour classes of a colour-coded field (spec §1): what the renderer labels each pixel
//! with and what the vision's colour table classifies each pixel as.

use serde::{Deserialize, Serialize};

/// One colour class. The discriminants are the values stored in colour-table files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[repr(u8)]
pub enum ColourClass {
    /// No class: not a colour of the field's objects.
    #[default]
    Unknown = 0,
    /// The green carpet.
    Field = 1,
    /// The white lines (and the goal posts' white parts on fields that have them).
    White = 2,
    /// The orange ball.
    Orange = 3,
    /// The yellow goal, and the yellow parts of the poles.
    Yellow = 4,
    /// The blue goal, and the blue parts of the poles.
    Blue = 5,
    /// The robots' dark bodies.
    Dark = 6,
    /// Team markers.
    Cyan = 7,
    Magenta = 8,
}

impl ColourClass {
    pub const ALL: [ColourClass; 9] = [
        ColourClass::Unknown,
        ColourClass::Field,
        ColourClass::White,
        ColourClass::Orange,
        ColourClass::Yellow,
        ColourClass::Blue,
        ColourClass::Dark,
        ColourClass::Cyan,
        ColourClass::Magenta,
    ];

    /// The class stored as `value` in a table file, if there is one.
    pub fn from_u8(value: u8) -> Option<ColourClass> {
        ColourClass::ALL.get(usize::from(value)).copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stored_values_round_trip() {
        for class in ColourClass::ALL {
            assert_eq!(ColourClass::from_u8(class as u8), Some(class));
        }
        assert_eq!(ColourClass::from_u8(9), None);
    }
}
