//! One robot's camera frame from ground truth: every pixel's precomputed lens ray is turned
//! into the field by the body heading, head pan and head tilt (seed eq. 4.1), meets the floor
//! or the nearest solid analytically, and is coloured by what it meets under the frame's
//! lighting; then the camera's motion during the exposure blurs the image and the sensor adds
//! noise. The label image records what each pixel truly shows, sharp, at the exposure's middle.

use nalgebra::{Rotation3, Vector3};
use rand_chacha::ChaCha8Rng;

use super::config::RenderConfig;
use super::ground::Ground;
use super::labels::{LabelImage, SceneObject};
use super::lighting::{Lighting, Shading};
use super::rays::LensRays;
use super::scene::{CameraView, RenderScene};
use super::sensor::{Planes, Sensor};
use super::shapes::Shape;
use super::solids::{fixed_solids, moving_solids, Solid};
use super::{blur, RenderError};
use crate::clock::Timestamp;
use crate::hw::camera::{CameraFrame, CameraMount, ColourClass, HeadJoints, Lens, LensError, Yuv};
use crate::sim::config::SimConfig;
use crate::sim::field::Field;
use crate::vocabulary::robot::Generation;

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
    rays: LensRays,
    mount: CameraMount,
    ground: Ground,
    fixed: Vec<Solid>,
    config: RenderConfig,
    exposure_s: f64,
    shading: Shading,
}

/// What a ray met.
#[derive(Debug, Clone, Copy)]
enum Hit {
    Nothing,
    Floor(f32),
    Solid(usize, f32),
}

impl Renderer {
    /// A renderer for `lens` on a camera at `mount` with the profile's exposure time.
    pub fn new(lens: Lens, mount: CameraMount, field: &Field, config: &RenderConfig, exposure_s: f64) -> Renderer {
        Renderer {
            rays: LensRays::new(lens),
            mount,
            ground: Ground::new(field),
            fixed: fixed_solids(field, &config.scene),
            config: config.clone(),
            exposure_s,
            shading: Shading::new(&config.lighting),
        }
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

    /// Camera frame → absolute frame at the optical centre: the body heading adds to the pan.
    fn rotation(&self, view: &CameraView, dt: f64) -> Rotation3<f64> {
        let motion = view.motion;
        CameraMount::rotation(HeadJoints {
            pan: view.body.heading + view.head.pan + (motion.pan_rate + motion.turn_rate) * dt,
            tilt: view.head.tilt + motion.tilt_rate * dt,
        })
    }

    /// Renders one frame exposed around `exposure`. The sensor noise is drawn from `rng`, a
    /// fixed number of draws per frame of this size.
    pub fn render(
        &self,
        scene: &RenderScene,
        view: &CameraView,
        lighting: &Lighting,
        exposure: Timestamp,
        rng: &mut ChaCha8Rng,
    ) -> Result<RenderedFrame, RenderError> {
        let mut solids = self.fixed.clone();
        moving_solids(scene, &self.config.scene, &mut solids);
        if solids.len() > MAX_SOLIDS {
            return Err(RenderError::TooManyObjects { solids: solids.len(), limit: MAX_SOLIDS });
        }
        let height = self.mount.height as f32;
        let origin = [view.body.position.x as f32, view.body.position.y as f32, height];
        let relative: Vec<Solid> = solids.iter().map(|s| Solid { shape: s.shape.translated(origin), ..*s }).collect();
        let rotation = self.rotation(view, 0.0);
        let m = rotation.matrix();
        let r: [[f32; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)] as f32));
        let bounds: Vec<([f32; 3], f32)> = relative.iter().map(|s| self.camera_bounds(&rotation, &s.shape)).collect();

        let lens = self.lens();
        let (width, height_px) = (lens.width(), lens.height());
        let mut planes = Planes::new(width, height_px);
        let mut labels = LabelImage::new(width, height_px);
        for tile in &self.rays.tiles {
            let mut candidates: u128 = 0;
            for (index, &(direction, angle)) in bounds.iter().enumerate() {
                let cos = (tile.cone.axis[0] * direction[0]
                    + tile.cone.axis[1] * direction[1]
                    + tile.cone.axis[2] * direction[2])
                    .clamp(-1.0, 1.0);
                if cos.acos() <= tile.cone.half_angle + angle {
                    candidates |= 1 << index;
                }
            }
            for y in tile.y0..tile.y1 {
                for x in tile.x0..tile.x1 {
                    let index = (y * width + x) as usize;
                    let Some(Some(ray)) = self.rays.rays.get(index) else { continue };
                    let d = [
                        r[0][0] * ray[0] + r[0][1] * ray[1] + r[0][2] * ray[2],
                        r[1][0] * ray[0] + r[1][1] * ray[1] + r[1][2] * ray[2],
                        r[2][0] * ray[0] + r[2][1] * ray[1] + r[2][2] * ray[2],
                    ];
                    let hit = nearest(&relative, candidates, d, height);
                    let (class, object, colour) = self.shade(hit, &relative, d, origin, lighting);
                    planes.set(index, colour);
                    labels.set(index, class, object);
                }
            }
        }
        let smear = blur::image_motion(lens, |dt| self.rotation(view, dt), self.exposure_s);
        let planes = blur::apply(planes, smear, self.config.noise.max_blur_taps);
        let image = Sensor::new(&self.config.noise).expose(&planes, rng)?;
        Ok(RenderedFrame { frame: CameraFrame { exposure, image, head: view.head }, labels })
    }

    /// A solid's bounding sphere seen from the camera: unit direction (camera frame) and the
    /// angle its radius covers (π when the camera is inside it).
    fn camera_bounds(&self, rotation: &Rotation3<f64>, shape: &Shape) -> ([f32; 3], f32) {
        let (centre, radius) = shape.bounds();
        let c = rotation.inverse() * Vector3::new(f64::from(centre[0]), f64::from(centre[1]), f64::from(centre[2]));
        let distance = c.norm();
        if distance <= f64::from(radius) + 1e-6 {
            return ([1.0, 0.0, 0.0], std::f32::consts::PI);
        }
        let direction = c / distance;
        let angle = (f64::from(radius) / distance).asin() as f32 + 1e-4;
        ([direction.x as f32, direction.y as f32, direction.z as f32], angle)
    }

    /// The class, object and colour a ray shows.
    fn shade(
        &self,
        hit: Hit,
        solids: &[Solid],
        d: [f32; 3],
        origin: [f32; 3],
        lighting: &Lighting,
    ) -> (ColourClass, SceneObject, [f32; 3]) {
        let colours = &self.config.colours;
        let (class, object, shade) = match hit {
            Hit::Nothing => (ColourClass::Unknown, SceneObject::Background, 1.0),
            Hit::Floor(t) => {
                let (class, object) = self.ground.at(origin[0] + t * d[0], origin[1] + t * d[1]);
                (class, object, 1.0)
            }
            Hit::Solid(index, t) => {
                let Some(solid) = solids.get(index) else {
                    return (ColourClass::Unknown, SceneObject::Background, [0.0, 128.0, 128.0]);
                };
                let point = [t * d[0], t * d[1], t * d[2]];
                let shade = match solid.shape {
                    Shape::Sphere { centre, radius } => self.shading.sphere([
                        (point[0] - centre[0]) / radius,
                        (point[1] - centre[1]) / radius,
                        (point[2] - centre[2]) / radius,
                    ]),
                    Shape::Cylinder { x, y, radius, top, .. } if point[2] < top - 1e-4 => {
                        self.shading.upright((point[0] - x) / radius, (point[1] - y) / radius)
                    }
                    Shape::Cylinder { .. } => 1.0,
                    Shape::Cuboid { .. } => self.shading.wall(),
                };
                (solid.class_at(point[2] + origin[2]), solid.object, shade)
            }
        };
        let base: Yuv = colours.of(class);
        let scale = shade * lighting.gain as f32;
        let colour = [
            f32::from(base.y) * scale,
            128.0 + (f32::from(base.u) - 128.0) * scale + lighting.u_shift as f32,
            128.0 + (f32::from(base.v) - 128.0) * scale + lighting.v_shift as f32,
        ];
        (class, object, colour)
    }
}

/// The nearest of the floor and the candidate solids along `d` (camera `height` above the floor).
fn nearest(solids: &[Solid], mut candidates: u128, d: [f32; 3], height: f32) -> Hit {
    let mut best = if d[2] < -1e-6 { Hit::Floor(height / -d[2]) } else { Hit::Nothing };
    let mut best_t = match best {
        Hit::Floor(t) => t,
        _ => f32::INFINITY,
    };
    while candidates != 0 {
        let index = candidates.trailing_zeros() as usize;
        candidates &= candidates - 1;
        if let Some(t) = solids.get(index).and_then(|s| s.shape.hit(d)) {
            if t < best_t {
                best_t = t;
                best = Hit::Solid(index, t);
            }
        }
    }
    best
}
