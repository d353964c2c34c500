//! The light a frame is taken under: an overall brightness and a white-balance error, drawn
//! per camera and scene from `[render.lighting]`, and the shading of surfaces by their angle to
//! the light. Lighting changes pixel values, never what a pixel shows.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::config::LightingConfig;

/// One lighting condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lighting {
    /// Gain on luma (and on the chroma's distance from grey).
    pub gain: f64,
    /// White-balance error added to U and V.
    pub u_shift: f64,
    pub v_shift: f64,
}

impl Default for Lighting {
    fn default() -> Self {
        Lighting::NEUTRAL
    }
}

impl Lighting {
    /// The colours as configured.
    pub const NEUTRAL: Lighting = Lighting { gain: 1.0, u_shift: 0.0, v_shift: 0.0 };

    /// A condition within the configured ranges; three draws, always in this order.
    pub fn draw(config: &LightingConfig, rng: &mut ChaCha8Rng) -> Lighting {
        let gain = config.gain_min + (config.gain_max - config.gain_min) * rng.gen::<f64>();
        let shift = config.white_balance_shift;
        let u_shift = shift * (2.0 * rng.gen::<f64>() - 1.0);
        let v_shift = shift * (2.0 * rng.gen::<f64>() - 1.0);
        Lighting { gain, u_shift, v_shift }
    }
}

/// The shading of the scene's surfaces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shading {
    /// Towards the light (unit, absolute frame).
    light: [f32; 3],
    /// Its horizontal part, normalised.
    light_horizontal: [f32; 2],
    ambient: f32,
    side: f32,
}

impl Shading {
    pub fn new(config: &LightingConfig) -> Shading {
        // The light leans towards +x (the yellow goal) at the configured elevation.
        let (sin, cos) = (config.light_elevation as f32).sin_cos();
        Shading {
            light: [cos, 0.0, sin],
            light_horizontal: [1.0, 0.0],
            ambient: config.ambient as f32,
            side: config.side_shading as f32,
        }
    }

    /// A sphere's brightness where its outward unit normal is `normal`.
    pub fn sphere(&self, normal: [f32; 3]) -> f32 {
        let facing = normal[0] * self.light[0] + normal[1] * self.light[1] + normal[2] * self.light[2];
        self.ambient + (1.0 - self.ambient) * facing.max(0.0)
    }

    /// An upright surface's brightness with horizontal unit normal (nx, ny).
    pub fn upright(&self, nx: f32, ny: f32) -> f32 {
        let facing = nx * self.light_horizontal[0] + ny * self.light_horizontal[1];
        1.0 - self.side * 0.5 * (1.0 - facing)
    }

    /// A flat upright face whose orientation is not tracked (box walls).
    pub fn wall(&self) -> f32 {
        1.0 - self.side * 0.5
    }
}
