//! Parameters that check themselves: each section's struct implements [`Validate`] next to the
//! code that uses it, naming its keys relative to itself; the enclosing section enters it with
//! [`Validation::section`], so the key path of a problem is built from the nesting and no key
//! string is typed twice.
//!
//! [`check_range!`](crate::check_range) and [`check_rule!`](crate::check_rule) take the key from
//! the field's own name, so a renamed field cannot leave a stale key behind.

use super::Validation;

/// A configuration section that checks its own values.
pub trait Validate {
    fn validate(&self, v: &mut Validation);
}

/// `check_range!(v, params.field, low, high)`: `low <= params.field <= high`, reported under
/// the key `field` of the current section.
#[macro_export]
macro_rules! check_range {
    ($v:expr, $owner:ident . $field:ident, $low:expr, $high:expr) => {
        $v.range(stringify!($field), $owner.$field, $low, $high)
    };
}

/// `check_rule!(v, params.field, holds, "what is expected")`: a rule reported under the key
/// `field` of the current section.
#[macro_export]
macro_rules! check_rule {
    ($v:expr, $owner:ident . $field:ident, $holds:expr, $message:expr) => {{
        let _named_field = &$owner.$field;
        $v.rule(stringify!($field), $holds, $message)
    }};
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Inner {
        speed: f64,
    }

    impl Validate for Inner {
        fn validate(&self, v: &mut Validation) {
            crate::check_range!(v, self.speed, 0.0, 1.0);
        }
    }

    #[test]
    fn keys_are_built_from_the_nesting() {
        let mut v = Validation::default();
        v.within("walk", |v| v.section("gains", &Inner { speed: 2.0 }));
        v.section("top", &Inner { speed: 0.5 });
        let limits = Inner { speed: 0.0 };
        crate::check_rule!(v, limits.speed, false, "never");
        let keys: Vec<String> = v.into_problems().into_iter().map(|p| p.key).collect();
        assert_eq!(keys, ["walk.gains.speed", "speed"]);
    }
}
