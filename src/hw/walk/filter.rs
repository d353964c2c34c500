//! The central walk filter (R-MOT-4, seed §4.1.2): every behavior's {f, s, r} + inertia passes
//! through here before it reaches the gait.
//!
//! 1. the (f, s) vector is limited to the experimentally found maximum length;
//! 2. the inertia enters multiplicatively: the filtered command keeps `inertia` of its previous
//!    value per `inertia_period_s` and takes the rest from the new request;
//! 3. f, s and r are each normalised to their allowed range (forward and backward may differ:
//!    the 2008 robot walks forwards much faster than sideways or backwards). Sideways speed is
//!    limited while rotating, the known instability of R-MOT-4: the guard
//!    [`GaitParameters::sideways_limit`] caps |s| on a line falling with |r|, so the allowed
//!    (r, s) set is convex and keeps clear of the unstable corner (fast rotation and fast
//!    sideways together) however the behaviors combine their requests; the rotation is kept.

use super::config::GaitParameters;
use crate::vocabulary::body::WalkRequest;
use crate::world::hypot::hypot;

/// A walk speed after the filter: m/s forwards and left, rad/s counter-clockwise.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WalkSpeed {
    pub forward: f64,
    pub sideways: f64,
    pub rotation: f64,
}

impl WalkSpeed {
    pub const ZERO: WalkSpeed = WalkSpeed { forward: 0.0, sideways: 0.0, rotation: 0.0 };
}

/// The filter's state: the last filtered speed.
#[derive(Debug, Clone, Default)]
pub struct WalkFilter {
    filtered: WalkSpeed,
}

impl WalkFilter {
    pub fn new() -> Self {
        WalkFilter::default()
    }

    pub fn current(&self) -> WalkSpeed {
        self.filtered
    }

    /// Forgets the previous command (the walk stopped or a static motion took over).
    pub fn reset(&mut self) {
        self.filtered = WalkSpeed::ZERO;
    }

    /// One filter step of `dt` seconds towards `request`.
    pub fn step(&mut self, request: &WalkRequest, gait: &GaitParameters, inertia_period_s: f64, dt: f64) -> WalkSpeed {
        let limited = limit_vector(request, gait.max_speed_vector);
        let inertia = if request.inertia.is_finite() { request.inertia.clamp(0.0, 0.999) } else { 0.0 };
        let keep = if dt > 0.0 { inertia.powf(dt / inertia_period_s) } else { 1.0 };
        let blend = |old: f64, new: f64| keep * old + (1.0 - keep) * new;
        let smoothed = WalkSpeed {
            forward: blend(self.filtered.forward, limited.forward),
            sideways: blend(self.filtered.sideways, limited.sideways),
            rotation: blend(self.filtered.rotation, limited.rotation),
        };
        self.filtered = normalise(smoothed, gait);
        self.filtered
    }
}

/// Step 1: |(f, s)| ≤ `max_length`, direction kept. Non-finite components count as 0.
fn limit_vector(request: &WalkRequest, max_length: f64) -> WalkSpeed {
    let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
    let (forward, sideways, rotation) = (finite(request.forward), finite(request.sideways), finite(request.rotation));
    let length = hypot(forward, sideways);
    let scale = if length > max_length && length > 0.0 { max_length / length } else { 1.0 };
    WalkSpeed { forward: forward * scale, sideways: sideways * scale, rotation }
}

/// Step 3: each component into its allowed range.
fn normalise(speed: WalkSpeed, gait: &GaitParameters) -> WalkSpeed {
    let rotation = speed.rotation.clamp(-gait.max_rotation, gait.max_rotation);
    let sideways_limit = gait.sideways_limit(rotation);
    WalkSpeed {
        forward: speed.forward.clamp(-gait.max_backward, gait.max_forward),
        sideways: speed.sideways.clamp(-sideways_limit, sideways_limit),
        rotation,
    }
}
