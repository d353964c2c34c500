//! Line crossings: where two painted lines meet at a right angle. Both the vision (segments
//! fitted to the line points it found) and the localisation map (the painted segments) name a
//! crossing by the same rule, so the two agree on what an L, a T and an X are:
//!
//! | the crossing lies on segment A | on segment B | kind |
//! |---|---|---|
//! | near an end | near an end | [`CrossingKind::Corner`] (L) |
//! | inside | near an end (or the other way) | [`CrossingKind::Junction`] (T) |
//! | inside | inside | [`CrossingKind::Cross`] (X) |
//! | beyond an end by more than `max_gap` | any | no crossing |
//!
//! A camera sees part of a line: a line leaving the image looks as if it ended there. So a seen
//! kind is a lower bound: a seen L may be any crossing, a seen T a T or an X, a seen X only an X
//! ([`CrossingKind::could_be`]).

use serde::{Deserialize, Serialize};

/// What two meeting lines look like.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum CrossingKind {
    /// Both lines end there (L): a field corner, a penalty area's front corner.
    Corner,
    /// One line ends on the other (T): the half-way line on a touch line, a penalty area's side
    /// on the goal line.
    Junction,
    /// Both go on (X): the half-way line through the centre circle.
    Cross,
}

impl CrossingKind {
    /// Whether a crossing seen as `self` may be the map's `actual` one (partial views hide
    /// line ends, never add them).
    pub fn could_be(self, actual: CrossingKind) -> bool {
        self <= actual
    }
}

/// How near an end the crossing must be to be "at the end", and the angle the lines may
/// differ from a right one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossingRule {
    /// Within this (m) of a segment's end (inside it or beyond it) is "near the end".
    pub end_margin: f64,
    /// The crossing may lie this far (m) beyond a segment's end.
    pub max_gap: f64,
    /// The lines' angle may differ this much (rad) from a right angle.
    pub max_angle_error: f64,
}

/// A segment from `a` to `b` in any planar frame (x, y).
pub type PlanarSegment = [(f64, f64); 2];

/// Where the lines through `first` and `second` cross and the crossing's kind, if they meet at
/// about a right angle near both segments.
pub fn crossing(
    first: PlanarSegment,
    second: PlanarSegment,
    rule: &CrossingRule,
) -> Option<((f64, f64), CrossingKind)> {
    let direction = |s: PlanarSegment| {
        let (dx, dy) = (s[1].0 - s[0].0, s[1].1 - s[0].1);
        let length = dx.hypot(dy);
        (length > 0.0).then(|| ((dx / length, dy / length), length))
    };
    let ((d1, l1), (d2, l2)) = (direction(first)?, direction(second)?);
    let sine = d1.0 * d2.1 - d1.1 * d2.0;
    if sine.abs() < rule.max_angle_error.cos() {
        return None;
    }
    // first.a + t1 d1 = second.a + t2 d2, solved for t1 and t2 (Cramer's rule).
    let (ex, ey) = (second[0].0 - first[0].0, second[0].1 - first[0].1);
    let t1 = (ex * d2.1 - ey * d2.0) / sine;
    let t2 = (ex * d1.1 - ey * d1.0) / sine;
    let place = |t: f64, length: f64| -> Option<bool> {
        if t < -rule.max_gap || t > length + rule.max_gap {
            None
        } else {
            Some(t > rule.end_margin && t < length - rule.end_margin)
        }
    };
    let kind = match (place(t1, l1)?, place(t2, l2)?) {
        (false, false) => CrossingKind::Corner,
        (true, true) => CrossingKind::Cross,
        _ => CrossingKind::Junction,
    };
    Some(((first[0].0 + t1 * d1.0, first[0].1 + t1 * d1.1), kind))
}

#[cfg(test)]
mod tests {
    use super::*;

    const RULE: CrossingRule = CrossingRule { end_margin: 0.1, max_gap: 0.15, max_angle_error: 0.2 };

    #[test]
    fn an_l_a_t_and_an_x_are_told_apart_and_placed() {
        let across = [(-1.0, 0.0), (1.0, 0.0)];
        let (at, kind) = crossing([(0.0, 0.0), (1.0, 0.0)], [(0.0, 0.05), (0.0, 1.0)], &RULE).unwrap();
        assert_eq!(kind, CrossingKind::Corner);
        assert!(at.0.abs() < 1e-12 && at.1.abs() < 1e-12, "{at:?}");
        let (at, kind) = crossing(across, [(0.3, 0.0), (0.3, 1.0)], &RULE).unwrap();
        assert_eq!(kind, CrossingKind::Junction);
        assert!((at.0 - 0.3).abs() < 1e-12 && at.1.abs() < 1e-12, "{at:?}");
        let (_, kind) = crossing(across, [(0.3, -1.0), (0.3, 1.0)], &RULE).unwrap();
        assert_eq!(kind, CrossingKind::Cross);
    }

    #[test]
    fn lines_that_do_not_meet_or_are_not_square_make_no_crossing() {
        let across = [(-1.0, 0.0), (1.0, 0.0)];
        assert_eq!(crossing(across, [(0.0, 0.3), (0.0, 1.0)], &RULE), None, "0.3 m short of the line");
        assert_eq!(crossing(across, [(1.3, -1.0), (1.3, 1.0)], &RULE), None, "beyond the line's end");
        assert_eq!(crossing(across, [(0.0, -1.0), (0.6, 1.0)], &RULE), None, "73 degrees");
        assert_eq!(crossing(across, [(-1.0, 0.5), (1.0, 0.5)], &RULE), None, "parallel");
        assert!(crossing(across, [(0.0, -1.0), (0.3, 1.0)], &RULE).is_some(), "81 degrees");
    }

    #[test]
    fn a_seen_kind_is_a_lower_bound_of_the_map_kind() {
        use CrossingKind::*;
        assert!(Corner.could_be(Cross) && Corner.could_be(Junction) && Corner.could_be(Corner));
        assert!(Junction.could_be(Cross) && !Junction.could_be(Corner));
        assert!(Cross.could_be(Cross) && !Cross.could_be(Junction));
    }
}
