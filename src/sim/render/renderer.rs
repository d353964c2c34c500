//! One robot's camera frame from ground truth: every pixel's precomputed lens ray is turned
//! into the field by the body heading, head pan and head tilt (seed eq. 4.1), meets the floor
//! or the nearest solid analytically, and is coloured by what it meets under the frame's
//! lighting; then the camera's motion during the exposure blurs the image and the sensor adds
//! noise. The label image records what each pixel truly shows, sharp, at the exposure's middle.

use std::cell::RefCell;
use std::sync::Arc;

use nalgebra::{Rotation3, Vector3};
use rand_chacha::ChaCha8Rng;

use super::cast::{tile_fill, Caster, Depths, Frame, TileFill, TileRow};
use super::config::RenderConfig;
use super::culling::Culling;
use super::frame_buffers::FrameBuffers;
use super::ground::Ground;
use super::labels::{LabelImage, SceneObject};
use super::lighting::{Lighting, Shading};
use super::rays::{LensRays, TILE};
use super::scene::{BodyLean, CameraView, RenderScene};
use super::sensor::{Planes, Sensor};
use super::solids::{fixed_solids, moving_solids, Solid};
use super::{bands, blur, RenderError};
use crate::clock::Timestamp;
use crate::hw::camera::{CameraFrame, CameraMount, ColourClass, HeadJoints, Lens, LensError, Yuv, YuyvImage};
use crate::sim::config::SimConfig;
use crate::sim::field::Field;
use crate::vocabulary::robot::Generation;

/// The lowest the optical centre gets (m): a lying robot's head holds the camera this high.
const LYING_HEAD_HEIGHT: f64 = 0.06;

/// How many solids one frame may hold (fixed ones, the ball and robots): one bit each per tile.
pub const MAX_SOLIDS: usize = 128;

/// A rendered frame and its truth.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderedFrame {
    pub frame: CameraFrame,
    pub labels: LabelImage,
}

/// The simulated camera of one profile and resolution.
#[derive(Debug, Clone)]
pub struct Renderer {
    /// Shared by the renderer's copies (a match's render helpers): they never change.
    rays: Arc<LensRays>,
    mount: CameraMount,
    ground: Ground,
    fixed: Vec<Solid>,
    config: RenderConfig,
    exposure_s: f64,
    shading: Shading,
    buffers: RefCell<FrameBuffers>,
    /// The shortcuts that change no byte: fill the tiles that show one thing without casting
    /// their rays (see [`super::uniform_tiles`] and [`super::wall_tiles`]); drop a tile's candidate solids that lie behind
    /// the floor for all of its rays or whose covering pieces its cone misses, and solids that
    /// hold the camera; test a ray's candidates nearest first, stopping beyond its nearest hit
    /// (see [`super::culling`]).
    shortcuts: bool,
}

/// Of a frame's tiles, how many the shortcuts fill without casting their rays.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TileShortcuts {
    /// Tiles of sky or plain carpet (see [`super::uniform_tiles`]).
    pub plain: usize,
    /// Tiles wholly on one goal wall or crossbar (see [`super::wall_tiles`]).
    pub wall: usize,
    pub tiles: usize,
}

impl Renderer {
    /// A renderer for `lens` on a camera at `mount` with the profile's exposure time.
    pub fn new(lens: Lens, mount: CameraMount, field: &Field, config: &RenderConfig, exposure_s: f64) -> Renderer {
        Renderer {
            rays: Arc::new(LensRays::new(lens)),
            mount,
            ground: Ground::new(field),
            fixed: fixed_solids(field, &config.scene),
            config: config.clone(),
            exposure_s,
            shading: Shading::new(&config.lighting),
            buffers: RefCell::new(FrameBuffers::new(lens.width(), lens.height())),
            shortcuts: true,
        }
    }

    /// The same renderer casting every ray of every tile against every solid its cone reaches:
    /// no shortcut (to check the shortcuts against, and to measure what they save).
    pub fn casting_every_ray(mut self) -> Renderer {
        self.shortcuts = false;
        self
    }

    /// The same renderer splitting each frame's rows among `threads` threads (1: the frame is
    /// rendered on the calling thread alone). The bytes are the same for any count.
    pub fn on_threads(mut self, threads: u32) -> Renderer {
        self.config.threads = threads.max(1);
        self
    }

    /// The camera of a generation profile at its configured resolution: lens kind and size from
    /// `[render.genXXXX]`, opening angle and height from `[perception.genXXXX]`.
    pub fn for_profile(generation: Generation, sim: &SimConfig) -> Result<Renderer, LensError> {
        let profile = sim.render.profile(generation);
        Self::with_resolution(generation, sim, profile.width, profile.height)
    }

    /// The same at another resolution (the opening angle stays).
    pub fn with_resolution(
        generation: Generation,
        sim: &SimConfig,
        width: u32,
        height: u32,
    ) -> Result<Renderer, LensError> {
        let profile = sim.render.profile(generation);
        let camera = sim.perception.camera(generation);
        let lens = Lens::new(profile.lens, width, height, camera.fov_horizontal)?;
        let mount = CameraMount { height: camera.camera_height };
        Ok(Self::new(lens, mount, &Field::new(&sim.field), &sim.render, profile.exposure_s))
    }

    pub fn lens(&self) -> &Lens {
        &self.rays.lens
    }

    pub fn mount(&self) -> CameraMount {
        self.mount
    }

    pub fn config(&self) -> &RenderConfig {
        &self.config
    }

    /// Camera frame → absolute frame at the optical centre: upright, the body heading adds to
    /// the pan; a leaning body turns the head's frame by its pitch and roll first.
    fn rotation(&self, view: &CameraView, dt: f64) -> Rotation3<f64> {
        let motion = view.motion;
        if view.lean == BodyLean::default() {
            return CameraMount::rotation(HeadJoints {
                pan: view.body.heading + view.head.pan + (motion.pan_rate + motion.turn_rate) * dt,
                tilt: view.head.tilt + motion.tilt_rate * dt,
            });
        }
        let head =
            HeadJoints { pan: view.head.pan + motion.pan_rate * dt, tilt: view.head.tilt + motion.tilt_rate * dt };
        Self::body_rotation(view, dt) * CameraMount::rotation(head)
    }

    /// Body frame → absolute frame: the heading about the vertical, then the lean.
    fn body_rotation(view: &CameraView, dt: f64) -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Vector3::z_axis(), view.body.heading + view.motion.turn_rate * dt)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), view.lean.pitch)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), view.lean.roll)
    }

    /// The optical centre (absolute, z above the floor): the profile's height above the feet
    /// along the body's axis, and never lower than a lying head holds it.
    fn optical_centre(&self, view: &CameraView) -> [f32; 3] {
        let (x, y) = (view.body.position.x, view.body.position.y);
        if view.lean == BodyLean::default() {
            return [x as f32, y as f32, self.mount.height as f32];
        }
        let centre = Self::body_rotation(view, 0.0) * Vector3::new(0.0, 0.0, self.mount.height);
        [(x + centre.x) as f32, (y + centre.y) as f32, centre.z.max(LYING_HEAD_HEIGHT) as f32]
    }

    /// Renders one frame exposed around `exposure` with the truth behind every pixel. The
    /// sensor noise is drawn from `rng`, a fixed number of draws per frame of this size.
    pub fn render(
        &self,
        scene: &RenderScene,
        view: &CameraView,
        lighting: &Lighting,
        exposure: Timestamp,
        rng: &mut ChaCha8Rng,
    ) -> Result<RenderedFrame, RenderError> {
        let lens = self.lens();
        let mut labels = LabelImage::new(lens.width(), lens.height());
        let frame = self.render_frame_into(scene, view, lighting, exposure, rng, Some(&mut labels))?;
        Ok(RenderedFrame { frame, labels })
    }

    /// The camera frame alone, as a robot receives it (the same bytes as [`Renderer::render`]'s
    /// from the same random numbers, without the label image's cost).
    pub fn render_frame(
        &self,
        scene: &RenderScene,
        view: &CameraView,
        lighting: &Lighting,
        exposure: Timestamp,
        rng: &mut ChaCha8Rng,
    ) -> Result<CameraFrame, RenderError> {
        self.render_frame_into(scene, view, lighting, exposure, rng, None)
    }

    fn render_frame_into(
        &self,
        scene: &RenderScene,
        view: &CameraView,
        lighting: &Lighting,
        exposure: Timestamp,
        rng: &mut ChaCha8Rng,
        labels: Option<&mut LabelImage>,
    ) -> Result<CameraFrame, RenderError> {
        self.with_buffers(|buffers| self.render_in(buffers, scene, view, lighting, exposure, rng, labels))
    }

    /// Runs `work` in the renderer's frame buffers. A renderer used from inside its own frame
    /// (it cannot be: nothing here calls out) would find them taken; it then works in fresh
    /// ones rather than fail.
    fn with_buffers<T>(&self, work: impl FnOnce(&mut FrameBuffers) -> T) -> T {
        match self.buffers.try_borrow_mut() {
            Ok(mut buffers) => work(&mut buffers),
            Err(_) => work(&mut FrameBuffers::new(self.lens().width(), self.lens().height())),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn render_in(
        &self,
        buffers: &mut FrameBuffers,
        scene: &RenderScene,
        view: &CameraView,
        lighting: &Lighting,
        exposure: Timestamp,
        rng: &mut ChaCha8Rng,
        labels: Option<&mut LabelImage>,
    ) -> Result<CameraFrame, RenderError> {
        let rotation = self.rotation(view, 0.0);
        self.prepare(scene, view, &rotation, buffers)?;
        let frame = Frame {
            r: single_precision(&rotation),
            origin: self.optical_centre(view),
            plain: self.plain_colours(lighting),
            lighting,
        };
        let threads = self.config.threads.max(1) as usize;
        let FrameBuffers { planes, blurred, relative, culling, noise_bits, .. } = buffers;
        let Culling { ranks, nears, candidates, .. } = culling;
        let caster = Caster {
            rays: &self.rays,
            ground: &self.ground,
            shading: &self.shading,
            colours: &self.config.colours,
            frame,
            solids: relative,
            depths: Depths { ranks, nears },
            uniform_tiles: self.shortcuts,
        };
        let (width, height) = (self.lens().width() as usize, self.lens().height() as usize);
        // A band is a row of tiles: TILE rows of pixels.
        let band = TILE as usize * width;
        let tiles_per_row = width.div_ceil(TILE as usize).max(1);
        let (classes, objects): (&mut [ColourClass], &mut [SceneObject]) = match labels {
            Some(labels) => labels.parts_mut(),
            None => (&mut [], &mut []),
        };
        let labelled = !classes.is_empty();
        let mut label_bands = classes.chunks_mut(band).zip(objects.chunks_mut(band));
        let rows: Vec<TileRow> = self
            .rays
            .tiles
            .chunks(tiles_per_row)
            .zip(candidates.chunks(tiles_per_row))
            .zip(planes.y.chunks_mut(band).zip(planes.u.chunks_mut(band)).zip(planes.v.chunks_mut(band)))
            .enumerate()
            .map(|(index, ((tiles, candidates), ((y, u), v)))| {
                let (classes, objects) =
                    if labelled { label_bands.next().unwrap_or_default() } else { Default::default() };
                TileRow { tiles, candidates, first_row: (index * TILE as usize) as u32, y, u, v, classes, objects }
            })
            .collect();
        if labelled {
            bands::run(bands::deal(rows, threads), |row| caster.cast::<true>(row));
        } else {
            bands::run(bands::deal(rows, threads), |row| caster.cast::<false>(row));
        }
        // The motion blur and the sensor, band by band: the noise drawn first, in pixel order.
        let smear = blur::image_motion(self.lens(), |dt| self.rotation(view, dt), self.exposure_s);
        let offsets = blur::taps(smear, self.config.noise.max_blur_taps);
        let pixels = width * height;
        Sensor::draw(pixels, rng, noise_bits);
        let mut bytes = vec![0u8; pixels / 2 * 4];
        for plane in [&mut blurred.y, &mut blurred.u, &mut blurred.v] {
            plane.resize(pixels, 0.0);
        }
        let sharp: &Planes = planes;
        let sensor = Sensor::new(&self.config.noise);
        let exposures = blurred
            .y
            .chunks_mut(band)
            .zip(blurred.u.chunks_mut(band))
            .zip(blurred.v.chunks_mut(band))
            .zip(noise_bits.chunks(band / 2).zip(bytes.chunks_mut(band * 2)))
            .enumerate();
        bands::run(bands::deal(exposures, threads), |(index, (((y, u), v), (bits, out)))| {
            let first = index * band;
            let rows = first..(first + band).min(pixels);
            match &offsets {
                Some(offsets) => {
                    let first_row = index * TILE as usize;
                    blur::blur_rows(&sharp.y, y, first_row, (width, height), offsets);
                    blur::blur_rows(&sharp.u, u, first_row, (width, height), offsets);
                    blur::blur_rows(&sharp.v, v, first_row, (width, height), offsets);
                    sensor.pack((&*y, &*u, &*v), bits, out);
                }
                None => {
                    if let (Some(y), Some(u), Some(v)) =
                        (sharp.y.get(rows.clone()), sharp.u.get(rows.clone()), sharp.v.get(rows))
                    {
                        sensor.pack((y, u, v), bits, out);
                    }
                }
            }
        });
        let image = YuyvImage::from_bytes(self.lens().width(), self.lens().height(), bytes)?;
        Ok(CameraFrame { exposure, image, head: view.head })
    }

    /// How many of the frame's tiles the shortcuts fill without casting their rays (what they
    /// save on this view; the frame is not rendered).
    pub fn tile_shortcuts(&self, scene: &RenderScene, view: &CameraView) -> Result<TileShortcuts, RenderError> {
        self.with_buffers(|buffers| self.count_tile_shortcuts(buffers, scene, view))
    }

    fn count_tile_shortcuts(
        &self,
        buffers: &mut FrameBuffers,
        scene: &RenderScene,
        view: &CameraView,
    ) -> Result<TileShortcuts, RenderError> {
        let rotation = self.rotation(view, 0.0);
        self.prepare(scene, view, &rotation, buffers)?;
        let r = single_precision(&rotation);
        let origin = self.optical_centre(view);
        let FrameBuffers { relative, culling, .. } = buffers;
        let depths = Depths { ranks: &culling.ranks, nears: &culling.nears };
        let mut count = TileShortcuts { tiles: self.rays.tiles.len(), ..TileShortcuts::default() };
        for (tile, &reached) in self.rays.tiles.iter().zip(&culling.candidates) {
            match tile_fill(&self.rays, &self.ground, relative, &depths, &r, origin, tile, reached) {
                Some(TileFill::Plain(..)) => count.plain += 1,
                Some(TileFill::Wall { .. }) => count.wall += 1,
                None => {}
            }
        }
        Ok(count)
    }

    /// The frame's solids relative to the optical centre in the order rays test them, and per
    /// tile of rays the solids they may meet (see [`Culling`]).
    fn prepare(
        &self,
        scene: &RenderScene,
        view: &CameraView,
        rotation: &Rotation3<f64>,
        buffers: &mut FrameBuffers,
    ) -> Result<(), RenderError> {
        let FrameBuffers { solids, relative, culling, .. } = buffers;
        solids.clear();
        solids.extend_from_slice(&self.fixed);
        moving_solids(scene, &self.config.scene, solids);
        if solids.len() > MAX_SOLIDS {
            return Err(RenderError::TooManyObjects { solids: solids.len(), limit: MAX_SOLIDS });
        }
        let origin = self.optical_centre(view);
        for solid in solids.iter_mut() {
            solid.shape = solid.shape.translated(origin);
        }
        culling.prepare(solids, rotation, &self.rays.tiles, origin[2], self.shortcuts);
        relative.clear();
        relative.extend(culling.ranks.iter().filter_map(|&rank| solids.get(usize::from(rank)).copied()));
        Ok(())
    }

    /// Each colour class's colour under `lighting` on an unshaded surface (the floor, the
    /// background, flat tops): computed once per frame, the same arithmetic as [`Self::shade`].
    fn plain_colours(&self, lighting: &Lighting) -> [[f32; 3]; 9] {
        let scale = 1.0 * lighting.gain as f32;
        ColourClass::ALL.map(|class| {
            let base: Yuv = self.config.colours.of(class);
            [
                f32::from(base.y) * scale,
                128.0 + (f32::from(base.u) - 128.0) * scale + lighting.u_shift as f32,
                128.0 + (f32::from(base.v) - 128.0) * scale + lighting.v_shift as f32,
            ]
        })
    }
}

/// The rotation's matrix in `f32`, as the pixels use it.
fn single_precision(rotation: &Rotation3<f64>) -> [[f32; 3]; 3] {
    let m = rotation.matrix();
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)] as f32))
}
