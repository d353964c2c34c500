//! `[render]` (`configs/sim/render.toml`): the simulated camera's parameters, validated on load.

use serde::{Deserialize, Serialize};

use crate::config::Validation;
use crate::hw::camera::{ColourClass, LensKind, Yuv};
use crate::vocabulary::robot::Generation;

/// `[render.genXXXX]`: one camera profile's image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImageProfile {
    pub lens: LensKind,
    pub width: u32,
    pub height: u32,
    pub exposure_s: f64,
}

/// `[render.scene]`: the shapes of what the camera sees beyond the field's geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneShapes {
    pub robot_height: f64,
    pub marker_bottom: f64,
    pub marker_top: f64,
    pub goal_wall_thickness: f64,
    pub pole_bands: u32,
}

/// `[render.colours]`: each colour class's [Y, U, V] under neutral light.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Colours {
    pub field: [u8; 3],
    pub white: [u8; 3],
    pub orange: [u8; 3],
    pub yellow: [u8; 3],
    pub blue: [u8; 3],
    pub dark: [u8; 3],
    pub cyan: [u8; 3],
    pub magenta: [u8; 3],
    pub background: [u8; 3],
}

impl Colours {
    /// The colour a surface of this class has under neutral light.
    pub fn of(&self, class: ColourClass) -> Yuv {
        let [y, u, v] = match class {
            ColourClass::Unknown => self.background,
            ColourClass::Field => self.field,
            ColourClass::White => self.white,
            ColourClass::Orange => self.orange,
            ColourClass::Yellow => self.yellow,
            ColourClass::Blue => self.blue,
            ColourClass::Dark => self.dark,
            ColourClass::Cyan => self.cyan,
            ColourClass::Magenta => self.magenta,
        };
        Yuv { y, u, v }
    }
}

/// `[render.lighting]`: the range lighting and white balance vary in, and the shading.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LightingConfig {
    pub gain_min: f64,
    pub gain_max: f64,
    pub white_balance_shift: f64,
    pub light_elevation: f64,
    pub ambient: f64,
    pub side_shading: f64,
}

/// `[render.noise]`: the sensor and the blur sampling.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseConfig {
    pub luma: f64,
    pub chroma: f64,
    pub max_blur_taps: u32,
}

/// `[render]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderConfig {
    /// Threads a match renders its frames on (the match's own and `threads − 1` helpers,
    /// `super::frame_pipeline`), and that one frame rendered alone splits its rows among; the
    /// same bytes for any count. 1 renders on the calling thread alone.
    pub threads: u32,
    pub gen2009: ImageProfile,
    pub gen2008: ImageProfile,
    pub scene: SceneShapes,
    pub colours: Colours,
    pub lighting: LightingConfig,
    pub noise: NoiseConfig,
}

impl RenderConfig {
    pub fn profile(&self, generation: Generation) -> &ImageProfile {
        match generation {
            Generation::Gen2009 | Generation::Gen2010 => &self.gen2009,
            Generation::Gen2008 => &self.gen2008,
        }
    }

    /// Checks every key; problems are named by their path below `[render]`.
    pub fn validate(&self, v: &mut Validation) {
        v.range("threads", self.threads, 1, 64);
        for (name, profile) in [("gen2009", &self.gen2009), ("gen2008", &self.gen2008)] {
            v.range(&format!("{name}.width"), profile.width, 16, 4096);
            v.rule(&format!("{name}.width"), profile.width % 2 == 0, "an even width (YUYV stores pixel pairs)");
            v.range(&format!("{name}.height"), profile.height, 16, 4096);
            v.range(&format!("{name}.exposure_s"), profile.exposure_s, 0.0, 0.2);
        }
        let scene = &self.scene;
        v.range("scene.robot_height", scene.robot_height, 0.1, 2.0);
        v.range("scene.marker_bottom", scene.marker_bottom, 0.0, scene.robot_height);
        v.range("scene.marker_top", scene.marker_top, scene.marker_bottom, scene.robot_height);
        v.range("scene.goal_wall_thickness", scene.goal_wall_thickness, 0.005, 0.3);
        v.range("scene.pole_bands", scene.pole_bands, 1, 15);
        let lighting = &self.lighting;
        v.range("lighting.gain_min", lighting.gain_min, 0.1, 3.0);
        v.range("lighting.gain_max", lighting.gain_max, lighting.gain_min, 3.0);
        v.range("lighting.white_balance_shift", lighting.white_balance_shift, 0.0, 64.0);
        v.range("lighting.light_elevation", lighting.light_elevation, 0.0, std::f64::consts::FRAC_PI_2);
        v.range("lighting.ambient", lighting.ambient, 0.0, 1.0);
        v.range("lighting.side_shading", lighting.side_shading, 0.0, 1.0);
        v.range("noise.luma", self.noise.luma, 0.0, 50.0);
        v.range("noise.chroma", self.noise.chroma, 0.0, 50.0);
        v.range("noise.max_blur_taps", self.noise.max_blur_taps, 1, 256);
    }
}
