//! The camera model per generation profile: which objects a robot sees in a frame, where in the
//! image and where in its body frame, with range limits, noise growing with distance, detection
//! misses and occlusion by robots. Ground truth goes in; only [`Percepts`] come out.
//!
//! Camera geometry: the camera sits `camera_height` above the floor, turned by the head pan
//! (yaw, from the head servo's present position) and tilted down by the head tilt. The lens is
//! equidistant (a fisheye maps angle linearly to image position): image x = −(bearing − pan) /
//! (fov_h / 2), image y = (depression − tilt) / (fov_v / 2); ±1 are the image borders, and an
//! object is seen only within ±`fov_edge` of them (the vision loses what the lens squeezes at
//! its border); a goal only when both its posts' feet are in the image, as the vision finds it
//! from them. The noise grows towards the border by `image_edge_noise`, and now and then the
//! vision sees a ball that is not there (`ball_false_positive_rate`); a goal's distance comes
//! out too far by `goal_distance_bias`, as the vision's does. These parameters are fitted to the
//! robot's own vision on rendered frames by `csbp calibrate perception`.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::Serialize;

use super::config::{CameraConfig, FieldConfig};
use super::field::{AbsolutePose, AbsolutePosition, Field, Goal};
use crate::clock::Timestamp;
use crate::world::hypot::hypot;
use crate::world::percepts::{FeetSighting, GoalColour, GoalSighting, ImagePoint, PoleSighting, RobotSighting};
use crate::world::{BodyPosition, Percepts, Sighting};

/// Where the head points, read back from the head servos.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HeadAngles {
    pub pan: f64,
    /// Positive: looking down.
    pub tilt: f64,
}

/// The ground truth one frame is taken from.
pub struct Scene<'a> {
    pub field: &'a Field,
    /// The ball, when it is on the field (not being replaced).
    pub ball: Option<AbsolutePosition>,
    pub ball_radius: f64,
    /// Every other robot on the field: centre and footprint radius.
    pub robots: &'a [(AbsolutePosition, f64)],
}

/// What the viewing robot brings to a frame.
pub struct Viewer {
    pub pose: AbsolutePose,
    pub head: HeadAngles,
    /// Its own feet in its body frame (forward kinematics).
    pub feet: Option<(BodyPosition, BodyPosition)>,
}

/// The camera of one robot.
pub struct Camera {
    pub config: CameraConfig,
    /// The false balls' own random numbers: a frame's other draws stay what they were without
    /// them, so a false ball changes only the frame it appears in.
    false_balls: std::cell::RefCell<ChaCha8Rng>,
    /// The false goals', poles' and robots' random numbers, one stream per kind (in
    /// [`ObjectKind::ALL`]'s order) for the same reason.
    false_objects: std::cell::RefCell<[ChaCha8Rng; 3]>,
}

/// The false balls' stream (ChaCha stream id), apart from the frame's draws; the other kinds'
/// false sightings take the next three.
const FALSE_BALL_STREAM: u64 = 0x4661_6c73;

/// A robot that may hide objects behind it: distance and bearing from the camera, and the
/// angle half its footprint covers (`None` when the camera is inside the footprint).
struct Blocker {
    distance: f64,
    bearing: f64,
    half_width: Option<f64>,
}

/// Where the model puts an object for a viewer, before any random draw: its image point (None
/// outside the view), its distance and whether a robot hides it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjectView {
    pub image: Option<ImagePoint>,
    pub distance: f64,
    pub occluded: bool,
}

/// The objects besides the ball the model detects, each with its own fitted detection
/// probability, noise line and range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ObjectKind {
    Goal,
    Pole,
    Robot,
}

impl ObjectKind {
    pub const ALL: [ObjectKind; 3] = [ObjectKind::Goal, ObjectKind::Pole, ObjectKind::Robot];

    pub fn name(self) -> &'static str {
        match self {
            ObjectKind::Goal => "goal",
            ObjectKind::Pole => "pole",
            ObjectKind::Robot => "robot",
        }
    }
}

/// How an object looks from the camera: bearing in the body frame, distance, depression.
struct View {
    body: (f64, f64),
    distance: f64,
    bearing: f64,
}

impl Camera {
    pub fn new(config: &CameraConfig) -> Camera {
        Self::seeded(config, 0)
    }

    /// A camera whose false balls are drawn from a stream of `seed`.
    pub fn seeded(config: &CameraConfig, seed: u64) -> Camera {
        let stream = |offset: u64| {
            let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(seed);
            rng.set_stream(FALSE_BALL_STREAM + offset);
            rng
        };
        Camera {
            config: config.clone(),
            false_balls: std::cell::RefCell::new(stream(0)),
            false_objects: std::cell::RefCell::new([stream(1), stream(2), stream(3)]),
        }
    }

    /// The period between two frames.
    pub fn frame_period_ms(&self) -> u64 {
        (1000.0 / self.config.fps).round().max(1.0) as u64
    }

    fn view(&self, viewer: &Viewer, point: AbsolutePosition) -> View {
        let body = viewer.pose.absolute_to_body(point);
        View { body, distance: hypot(body.0, body.1), bearing: body.1.atan2(body.0) }
    }

    /// Image point of a floor point at `depression` below the horizon, or None when outside.
    fn image(&self, viewer: &Viewer, bearing: f64, depression: f64) -> Option<ImagePoint> {
        let (half_h, half_v) = (self.config.fov_horizontal / 2.0, self.config.fov_vertical / 2.0);
        let x = -crate::world::geometry::normalize_angle(bearing - viewer.head.pan) / half_h;
        let y = (depression - viewer.head.tilt) / half_v;
        let edge = self.config.fov_edge;
        (x.abs() <= edge && y.abs() <= edge).then_some(ImagePoint { x, y })
    }

    /// How far from the image centre a point is, as the noise grows with it: the larger of its
    /// coordinates (0 at the centre, 1 at the lens's border).
    pub fn border_share(image: ImagePoint) -> f64 {
        image.x.abs().max(image.y.abs())
    }

    /// Image point of a vertical object from the floor up to `height`, at its visible part.
    fn image_of_upright(&self, viewer: &Viewer, view: &View, height: f64) -> Option<ImagePoint> {
        let h = self.config.camera_height;
        let bottom = (h / view.distance).atan();
        let top = -((height - h) / view.distance).atan();
        let half_v = self.config.fov_vertical / 2.0;
        let (low, high) = (viewer.head.tilt - half_v, viewer.head.tilt + half_v);
        if bottom < low || top > high {
            return None;
        }
        let centre = ((bottom.min(high) + top.max(low)) / 2.0).clamp(low, high);
        self.image(viewer, view.bearing, centre)
    }

    /// Image point of a goal: where its upright centre is, when both its posts' feet are in the
    /// image (the vision finds a goal from its two posts where they meet the field).
    fn image_of_goal(&self, viewer: &Viewer, view: &View, goal: &Goal, height: f64) -> Option<ImagePoint> {
        let foot_in_image = |post: AbsolutePosition| {
            let post = self.view(viewer, post);
            self.image(viewer, post.bearing, (self.config.camera_height / post.distance.max(1e-6)).atan()).is_some()
        };
        if !(foot_in_image(goal.left_post) && foot_in_image(goal.right_post)) {
            return None;
        }
        self.image_of_upright(viewer, view, height)
    }

    /// How every other robot looks from the viewer, as [`Camera::occluded`] needs it: computed
    /// once per frame instead of once per object seen (the same values, so the same result).
    fn blockers(&self, viewer: &Viewer, scene: &Scene) -> Vec<Blocker> {
        scene
            .robots
            .iter()
            .map(|&(centre, radius)| {
                let robot = self.view(viewer, centre);
                let half_width = (robot.distance > radius).then(|| (radius / robot.distance).asin());
                Blocker { distance: robot.distance, bearing: robot.bearing, half_width }
            })
            .collect()
    }

    /// Is the line of sight to `view` blocked by a robot nearer than it?
    fn occluded(view: &View, blockers: &[Blocker], skip: Option<usize>) -> bool {
        blockers.iter().enumerate().any(|(index, robot)| {
            if Some(index) == skip || robot.distance >= view.distance {
                return false;
            }
            let Some(half_width) = robot.half_width else { return false };
            crate::world::geometry::normalize_angle(view.bearing - robot.bearing).abs() < half_width
        })
    }

    /// The standard deviation (m, per axis) of a `kind` measured at `distance` and at image point
    /// `image`: its own line, grown beyond half its range by `edge_noise` and to the border.
    pub fn noise_sigma(&self, kind: ObjectKind, distance: f64, image: Option<ImagePoint>) -> f64 {
        let model = self.config.object(kind);
        let mut sigma = model.noise_base + model.noise_per_metre * distance;
        if distance > model.max_range / 2.0 {
            sigma *= 1.0 + self.config.edge_noise * (2.0 * distance / model.max_range - 1.0);
        }
        sigma * self.border_growth(image)
    }

    /// The ball's standard deviation (m, per axis): its own fitted line, growing to the border.
    pub fn ball_noise_sigma(&self, distance: f64, image: Option<ImagePoint>) -> f64 {
        (self.config.ball_noise_base + self.config.ball_noise_per_metre * distance) * self.border_growth(image)
    }

    fn border_growth(&self, image: Option<ImagePoint>) -> f64 {
        let border = image.map_or(0.0, Self::border_share);
        1.0 + self.config.image_edge_noise * border * border
    }

    /// Noisy body-frame position of a seen object (two draws, always): along its direction
    /// too far by the kind's distance bias, then the noise.
    fn measure(&self, kind: ObjectKind, view: &View, image: Option<ImagePoint>, rng: &mut ChaCha8Rng) -> BodyPosition {
        let sigma = self.noise_sigma(kind, view.distance, image);
        let scale = 1.0 + self.config.object(kind).distance_bias;
        let nx: f64 = rng.sample(StandardNormal);
        let ny: f64 = rng.sample(StandardNormal);
        BodyPosition::new(view.body.0 * scale + sigma * nx, view.body.1 * scale + sigma * ny)
    }

    /// Where the model places the ball for the viewer, before the dice.
    pub fn ball_view(&self, viewer: &Viewer, scene: &Scene, ball: AbsolutePosition) -> ObjectView {
        let view = self.view(viewer, ball);
        let depression = ((self.config.camera_height - scene.ball_radius) / view.distance.max(1e-6)).atan();
        ObjectView {
            image: self.image(viewer, view.bearing, depression),
            distance: view.distance,
            occluded: Self::occluded(&view, &self.blockers(viewer, scene), None),
        }
    }

    /// Where the model places a goal for the viewer, before the dice.
    pub fn goal_view(&self, viewer: &Viewer, scene: &Scene, goal: &Goal) -> ObjectView {
        let view = self.view(viewer, goal.centre);
        let image = self.image_of_goal(viewer, &view, goal, scene.field.config.goal_height);
        ObjectView {
            image,
            distance: view.distance,
            occluded: Self::occluded(&view, &self.blockers(viewer, scene), None),
        }
    }

    /// Where the model places a pole for the viewer, before the dice.
    pub fn pole_view(&self, viewer: &Viewer, scene: &Scene, pole: AbsolutePosition) -> ObjectView {
        let view = self.view(viewer, pole);
        let image = self.image_of_upright(viewer, &view, scene.field.config.pole_height);
        ObjectView {
            image,
            distance: view.distance,
            occluded: Self::occluded(&view, &self.blockers(viewer, scene), None),
        }
    }

    /// Where the model places the scene's robot `index` for the viewer, before the dice.
    pub fn robot_view(&self, viewer: &Viewer, scene: &Scene, index: usize) -> Option<ObjectView> {
        let &(centre, _) = scene.robots.get(index)?;
        let view = self.view(viewer, centre);
        let depression = (self.config.camera_height / view.distance.max(1e-6)).atan();
        Some(ObjectView {
            image: self.image(viewer, view.bearing, depression),
            distance: view.distance,
            occluded: Self::occluded(&view, &self.blockers(viewer, scene), Some(index)),
        })
    }

    /// A ball the vision sees where there is none, with `ball_false_positive_rate` per frame:
    /// somewhere in view within the ball's range. Three draws of the camera's own, always.
    fn false_ball(&self, viewer: &Viewer) -> Option<Sighting> {
        let Ok(mut rng) = self.false_balls.try_borrow_mut() else { return None };
        let view =
            self.false_view(viewer, &mut rng, self.config.ball_false_positive_rate, self.config.ball_max_range)?;
        let depression = (self.config.camera_height / view.distance).atan();
        let image = self.image(viewer, view.bearing, depression)?;
        Some(Sighting { image, body: BodyPosition::new(view.body.0, view.body.1) })
    }

    /// Where a false sighting with `rate` per frame lies, out to `range`: three draws of `rng`,
    /// always (whether it is there, its distance from the nearest the vision sees, its bearing
    /// within the horizontal view).
    fn false_view(&self, viewer: &Viewer, rng: &mut ChaCha8Rng, rate: f64, range: f64) -> Option<View> {
        let (chance, along, across): (f64, f64, f64) = (rng.gen(), rng.gen(), rng.gen());
        if chance >= rate {
            return None;
        }
        let near = self.config.false_near();
        let distance = near + (range - near).max(0.0) * along;
        let half = self.config.fov_horizontal / 2.0 * self.config.fov_edge;
        let bearing = viewer.head.pan + half * (2.0 * across - 1.0);
        Some(View { body: (distance * bearing.cos(), distance * bearing.sin()), distance, bearing })
    }

    /// A goal, pole or robot the vision sees where there is none, with the kind's false-positive
    /// rate per frame, in view out to its false range; a goal or pole of either colour. Four
    /// draws of the kind's own stream, always.
    fn false_object(&self, kind: ObjectKind, viewer: &Viewer, field: &FieldConfig) -> Option<(Sighting, GoalColour)> {
        let Ok(mut streams) = self.false_objects.try_borrow_mut() else { return None };
        let rng = streams.get_mut(kind as usize)?;
        let model = self.config.object(kind);
        let view = self.false_view(viewer, rng, model.false_positive_rate, model.false_range);
        let colour = if rng.gen::<bool>() { GoalColour::Yellow } else { GoalColour::Blue };
        let view = view?;
        let image = match kind {
            ObjectKind::Goal => self.image_of_upright(viewer, &view, field.goal_height),
            ObjectKind::Pole => self.image_of_upright(viewer, &view, field.pole_height),
            ObjectKind::Robot => self.image(viewer, view.bearing, (self.config.camera_height / view.distance).atan()),
        }?;
        Some((Sighting { image, body: BodyPosition::new(view.body.0, view.body.1) }, colour))
    }

    fn detected(&self, kind: ObjectKind, rng: &mut ChaCha8Rng) -> bool {
        rng.gen::<f64>() < self.config.object(kind).detection_probability
    }

    fn in_range(&self, view: &View, max_range: f64) -> bool {
        view.distance >= self.config.min_range && view.distance <= max_range
    }

    /// One frame. Random numbers are drawn in a fixed order (deterministic per seed).
    pub fn frame(&self, at: Timestamp, viewer: &Viewer, scene: &Scene, rng: &mut ChaCha8Rng) -> Percepts {
        let mut percepts = Percepts { frame_time: at, ..Percepts::default() };
        let h = self.config.camera_height;
        let field_config: &FieldConfig = &scene.field.config;
        let blockers = self.blockers(viewer, scene);

        if let Some(ball) = scene.ball {
            let view = self.view(viewer, ball);
            let depression = ((h - scene.ball_radius) / view.distance.max(1e-6)).atan();
            let image = self.image(viewer, view.bearing, depression);
            let chance = self.config.ball_detection_probability * self.config.ball_detection_share(view.distance);
            let hit = rng.gen::<f64>() < chance;
            let sigma = self.ball_noise_sigma(view.distance, image);
            let (nx, ny): (f64, f64) = (rng.sample(StandardNormal), rng.sample(StandardNormal));
            let measured = BodyPosition::new(view.body.0 + sigma * nx, view.body.1 + sigma * ny);
            if hit && self.in_range(&view, self.config.ball_max_range) && !Self::occluded(&view, &blockers, None) {
                if let Some(image) = image {
                    percepts.ball = Some(Sighting { image, body: measured });
                }
            }
        }
        let false_ball = self.false_ball(viewer);
        if percepts.ball.is_none() {
            percepts.ball = false_ball;
        }

        for goal in &scene.field.goals {
            let view = self.view(viewer, goal.centre);
            let image = self.image_of_goal(viewer, &view, goal, field_config.goal_height);
            let hit = self.detected(ObjectKind::Goal, rng);
            let measured = self.measure(ObjectKind::Goal, &view, image, rng);
            if hit && self.in_range(&view, self.config.goal_max_range) && !Self::occluded(&view, &blockers, None) {
                if let Some(image) = image {
                    percepts
                        .goals
                        .push(GoalSighting { colour: goal.colour, sighting: Sighting { image, body: measured } });
                }
            }
        }
        if let Some((sighting, colour)) = self.false_object(ObjectKind::Goal, viewer, field_config) {
            percepts.goals.push(GoalSighting { colour, sighting });
        }

        for &(colour, pole) in &scene.field.poles {
            let view = self.view(viewer, pole);
            let image = self.image_of_upright(viewer, &view, field_config.pole_height);
            let hit = self.detected(ObjectKind::Pole, rng);
            let measured = self.measure(ObjectKind::Pole, &view, image, rng);
            if hit && self.in_range(&view, self.config.pole_max_range) && !Self::occluded(&view, &blockers, None) {
                if let Some(image) = image {
                    percepts.poles.push(PoleSighting { colour, sighting: Sighting { image, body: measured } });
                }
            }
        }
        if let Some((sighting, colour)) = self.false_object(ObjectKind::Pole, viewer, field_config) {
            percepts.poles.push(PoleSighting { colour, sighting });
        }

        for (index, &(centre, _)) in scene.robots.iter().enumerate() {
            let view = self.view(viewer, centre);
            let depression = (h / view.distance.max(1e-6)).atan();
            let image = self.image(viewer, view.bearing, depression);
            let hit = self.detected(ObjectKind::Robot, rng);
            let measured = self.measure(ObjectKind::Robot, &view, image, rng);
            if hit
                && self.in_range(&view, self.config.robot_max_range)
                && !Self::occluded(&view, &blockers, Some(index))
            {
                if let Some(image) = image {
                    percepts.robots.push(RobotSighting { sighting: Sighting { image, body: measured } });
                }
            }
        }
        if let Some((sighting, _)) = self.false_object(ObjectKind::Robot, viewer, field_config) {
            percepts.robots.push(RobotSighting { sighting });
        }

        if let Some((left, right)) = viewer.feet {
            let nl: f64 = rng.sample(StandardNormal);
            let nr: f64 = rng.sample(StandardNormal);
            let looking_down = viewer.head.tilt >= self.config.feet_min_tilt && viewer.head.pan.abs() < 0.5;
            if looking_down && self.config.fov_horizontal > 0.0 {
                let s = self.config.feet_noise;
                percepts.feet = Some(FeetSighting {
                    left: BodyPosition::new(left.x + s * nl, left.y),
                    right: BodyPosition::new(right.x + s * nr, right.y),
                });
            }
        }
        percepts
    }
}
