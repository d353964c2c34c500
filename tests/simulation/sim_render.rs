//! The simulated camera: objects appear where and as large as the lens model says, robots hide
//! what is behind them, the head pan moves the image as eq. 4.1 says, lighting changes pixel
//! values but not what they show, and a seed gives the same bytes.

use csbp::clock::Timestamp;
use csbp::hw::camera::{BodyVector, CameraMount, ColourClass, HeadJoints, LensKind};
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePose, AbsolutePosition};
use csbp::sim::render::{
    CameraMotion, CameraView, Lighting, RenderScene, RenderedFrame, Renderer, SceneBall, SceneObject, SceneRobot,
};
use csbp::vocabulary::robot::{Generation, TeamColour};
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

const BALL_RADIUS: f64 = 0.04;

fn config() -> SimConfig {
    SimConfig::defaults().unwrap()
}

/// The three cameras of the profiles: 2009 fisheye at 640×480 and binned 320×240, 2008 pinhole.
fn cameras() -> Vec<(&'static str, Renderer)> {
    let sim = config();
    vec![
        ("2009 640x480", Renderer::with_resolution(Generation::Gen2009, &sim, 640, 480).unwrap()),
        ("2009 320x240", Renderer::for_profile(Generation::Gen2009, &sim).unwrap()),
        ("2008 160x120", Renderer::for_profile(Generation::Gen2008, &sim).unwrap()),
    ]
}

/// A robot near the centre circle facing +x (the yellow goal) with its head as given.
fn view(head: HeadJoints) -> CameraView {
    CameraView { body: AbsolutePose::new(-1.0, 0.3, 0.0), head, ..CameraView::default() }
}

fn ball_at(body: &AbsolutePose, forward: f64, left: f64) -> SceneBall {
    SceneBall { position: body.body_to_absolute(forward, left), radius: BALL_RADIUS }
}

fn render(
    renderer: &Renderer,
    scene: &RenderScene,
    view: &CameraView,
    lighting: &Lighting,
    seed: u64,
) -> RenderedFrame {
    renderer.render(scene, view, lighting, Timestamp::ZERO, &mut ChaCha8Rng::seed_from_u64(seed)).unwrap()
}

/// Where the lens model puts the ball's centre and how wide (pixels) the ball should look.
fn expected(renderer: &Renderer, head: HeadJoints, forward: f64, left: f64) -> ((f64, f64), f64) {
    let mount = renderer.mount();
    let centre = BodyVector(Vector3::new(forward, left, BALL_RADIUS));
    let ray = mount.to_camera(head, centre);
    let pixel = renderer.lens().project(ray).unwrap();
    let distance = ray.0.norm();
    let half_angle = (BALL_RADIUS / distance).asin();
    let width = match renderer.lens().kind() {
        LensKind::Equidistant => 2.0 * renderer.lens().focal_px() * half_angle,
        LensKind::Rectilinear => 2.0 * renderer.lens().focal_px() * half_angle.tan(),
    };
    ((pixel.x, pixel.y), width)
}

#[test]
fn a_ball_straight_ahead_appears_at_the_lens_models_pixel_and_size() {
    for (name, renderer) in cameras() {
        // Look down enough that a ball 1 m ahead is well inside even the 80° lens.
        let head = HeadJoints { pan: 0.0, tilt: 0.35 };
        let view = view(head);
        for distance in [0.6, 1.0, 2.0] {
            let scene = RenderScene { ball: Some(ball_at(&view.body, distance, 0.0)), robots: vec![] };
            let rendered = render(&renderer, &scene, &view, &Lighting::NEUTRAL, 1);
            let ((x, y), width) = expected(&renderer, head, distance, 0.0);
            let ball =
                rendered.labels.extent(SceneObject::Ball).unwrap_or_else(|| panic!("{name}: no ball at {distance} m"));
            let seen_width = f64::from(ball.max.0 - ball.min.0 + 1);
            assert!(
                (ball.centroid.0 - x).abs() < 1.0 && (ball.centroid.1 - y).abs() < 1.0,
                "{name} at {distance} m: ball centroid {:?}, lens model says ({x:.1}, {y:.1})",
                ball.centroid
            );
            assert!(
                (seen_width - width).abs() <= 1.0 + 0.1 * width,
                "{name} at {distance} m: ball {seen_width} px wide, lens model says {width:.1}"
            );
            assert_eq!(rendered.labels.class(x as u32, y as u32), Some(ColourClass::Orange), "{name}");
            // Straight ahead: the middle column of the image.
            assert!((x - f64::from(renderer.lens().width()) / 2.0).abs() < 0.5, "{name}");
            // The image shows it orange-ish: V well above grey, U below.
            let pixel = rendered.frame.image.pixel(x as u32, y as u32).unwrap();
            assert!(pixel.v > 160 && pixel.u < 100, "{name}: {pixel:?}");
        }
    }
}

#[test]
fn a_robot_between_camera_and_ball_hides_it() {
    for (name, renderer) in cameras() {
        let head = HeadJoints { pan: 0.0, tilt: 0.35 };
        let view = view(head);
        let ball = Some(ball_at(&view.body, 1.5, 0.0));
        let clear = RenderScene { ball, robots: vec![] };
        assert!(render(&renderer, &clear, &view, &Lighting::NEUTRAL, 1).labels.count(SceneObject::Ball) > 0, "{name}");
        let blocker =
            SceneRobot { position: view.body.body_to_absolute(0.7, 0.0), radius: 0.11, team: TeamColour::Red };
        let hidden = RenderScene { ball, robots: vec![blocker] };
        let rendered = render(&renderer, &hidden, &view, &Lighting::NEUTRAL, 1);
        assert_eq!(rendered.labels.count(SceneObject::Ball), 0, "{name}: the ball shows through the robot");
        let robot = rendered.labels.extent(SceneObject::Robot(0)).unwrap();
        let classes = rendered.labels.classes();
        assert!(classes.contains(&ColourClass::Dark) && classes.contains(&ColourClass::Magenta), "{name}");
        assert!(robot.pixels > 100, "{name}: {robot:?}");
        // Behind the camera a robot hides nothing in front.
        let behind = SceneRobot { position: view.body.body_to_absolute(-0.7, 0.0), ..blocker };
        let scene = RenderScene { ball, robots: vec![behind] };
        assert!(render(&renderer, &scene, &view, &Lighting::NEUTRAL, 1).labels.count(SceneObject::Ball) > 0, "{name}");
    }
}

fn busy_scene(view: &CameraView) -> RenderScene {
    RenderScene {
        ball: Some(ball_at(&view.body, 1.2, 0.2)),
        robots: vec![
            SceneRobot { position: AbsolutePosition::new(1.0, -0.8), radius: 0.11, team: TeamColour::Blue },
            SceneRobot { position: AbsolutePosition::new(2.0, 0.9), radius: 0.11, team: TeamColour::Red },
        ],
    }
}

#[test]
fn the_same_seed_gives_the_same_bytes_and_another_seed_other_noise() {
    for (name, renderer) in cameras() {
        let mut view = view(HeadJoints { pan: 0.3, tilt: 0.3 });
        view.motion = CameraMotion { pan_rate: 2.0, tilt_rate: 0.0, turn_rate: 0.5 };
        let scene = busy_scene(&view);
        let lighting = Lighting { gain: 0.9, u_shift: 4.0, v_shift: -3.0 };
        let first = render(&renderer, &scene, &view, &lighting, 7);
        let again = render(&renderer, &scene, &view, &lighting, 7);
        assert_eq!(first.frame.image.bytes(), again.frame.image.bytes(), "{name}");
        assert_eq!(first.labels, again.labels, "{name}");
        let other = render(&renderer, &scene, &view, &lighting, 8);
        assert_ne!(first.frame.image.bytes(), other.frame.image.bytes(), "{name}: noise ignores the seed");
        assert_eq!(first.labels, other.labels, "{name}");
    }
}

#[test]
fn lighting_changes_pixel_values_but_not_labels() {
    let sim = config();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let dim = Lighting::draw(&sim.render.lighting, &mut rng);
    let bright = Lighting { gain: dim.gain + 0.3, u_shift: -dim.u_shift, v_shift: dim.v_shift + 5.0 };
    for (name, renderer) in cameras() {
        let view = view(HeadJoints { pan: -0.2, tilt: 0.3 });
        let scene = busy_scene(&view);
        let a = render(&renderer, &scene, &view, &dim, 5);
        let b = render(&renderer, &scene, &view, &bright, 5);
        assert_eq!(a.labels, b.labels, "{name}");
        let bytes = a.frame.image.bytes().len();
        let differing = a.frame.image.bytes().iter().zip(b.frame.image.bytes()).filter(|(x, y)| x != y).count();
        assert!(differing > bytes / 2, "{name}: only {differing} of {bytes} bytes differ");
        let luma = |r: &RenderedFrame| r.frame.image.bytes().iter().step_by(2).map(|&y| f64::from(y)).sum::<f64>();
        assert!(luma(&b) > luma(&a) * 1.1, "{name}: the brighter light is not brighter");
    }
}

#[test]
fn panning_the_head_moves_a_fixed_object_as_eq_4_1_says() {
    for (name, renderer) in cameras() {
        let still = view(HeadJoints::default());
        let pole_ball = ball_at(&still.body, 1.0, 0.15);
        let scene = RenderScene { ball: Some(pole_ball), robots: vec![] };
        let mut seen = Vec::new();
        for pan in [-0.3, 0.0, 0.3] {
            let head = HeadJoints { pan, tilt: 0.35 };
            let rendered = render(&renderer, &scene, &view(head), &Lighting::NEUTRAL, 1);
            let ball = rendered.labels.extent(SceneObject::Ball).unwrap_or_else(|| panic!("{name}: pan {pan}"));
            // Eq. 4.1: the body-frame point turned into the camera by tilt and pan, then the lens.
            let ((x, y), _) = expected(&renderer, head, 1.0, 0.15);
            assert!(
                (ball.centroid.0 - x).abs() < 1.0 && (ball.centroid.1 - y).abs() < 1.0,
                "{name} pan {pan}: at {:?}, eq. 4.1 says ({x:.1}, {y:.1})",
                ball.centroid
            );
            seen.push(ball.centroid.0);
        }
        // Panning left moves the scene to the right in the image.
        assert!(seen[0] < seen[1] && seen[1] < seen[2], "{name}: {seen:?}");
    }
    // The mount's own rotation agrees: panned by the ball's bearing, the ball is on the axis.
    let mount = CameraMount { height: 0.5 };
    let bearing = 0.15f64.atan2(1.0);
    let ray = mount.to_camera(HeadJoints { pan: bearing, tilt: 0.0 }, BodyVector(Vector3::new(1.0, 0.15, 0.5)));
    assert!(ray.0.y.abs() < 1e-9 && ray.0.z.abs() < 1e-9);
}

#[test]
fn turning_during_the_exposure_blurs_the_image_but_not_the_labels() {
    let sim = config();
    let renderer = Renderer::for_profile(Generation::Gen2009, &sim).unwrap();
    let still = view(HeadJoints { pan: 0.0, tilt: 0.35 });
    let scene = busy_scene(&still);
    let sharp = render(&renderer, &scene, &still, &Lighting::NEUTRAL, 2);
    let moving = CameraView { motion: CameraMotion { pan_rate: 4.0, tilt_rate: 0.0, turn_rate: 0.0 }, ..still };
    let blurred = render(&renderer, &scene, &moving, &Lighting::NEUTRAL, 2);
    assert_eq!(sharp.labels, blurred.labels);
    // Along the ball's row, the orange spreads sideways: more pixels are partly orange.
    let ball = sharp.labels.extent(SceneObject::Ball).unwrap();
    let row = (ball.min.1 + ball.max.1) / 2;
    let near = ball.min.0.saturating_sub(30)..ball.max.0 + 30;
    let orange = |r: &RenderedFrame| near.clone().filter(|&x| r.frame.image.pixel(x, row).unwrap().v > 105).count();
    assert!(orange(&blurred) > orange(&sharp) + 2, "sharp {} blurred {}", orange(&sharp), orange(&blurred));
}

#[test]
fn a_running_worlds_robots_are_rendered_from_their_pose_and_head() {
    use csbp::clock::Clock;
    use csbp::sim::headless::Headless;
    use csbp::sim::render::WorldCameras;
    let mut headless = Headless::walking(config(), 4, Generation::Gen2009, Clock::start()).unwrap();
    headless.run_for(1.0);
    let world = &headless.world;
    let mut cameras = WorldCameras::new(world).unwrap();
    let first = cameras.render(world, 0).unwrap().unwrap();
    let robot = &world.robots[0];
    assert_eq!(first.frame.head.pan, robot.body.state.head_pan);
    assert_eq!(first.frame.head.tilt, robot.body.state.head_tilt);
    assert!(first.labels.count(SceneObject::Carpet) > 1000);
    // The other robots are in the scene (each robot sees all but itself).
    let scene = csbp::sim::render::world_cameras::scene_for(world, 0);
    assert_eq!(scene.robots.len(), world.robots.len() - 1);
    // A second camera set from the same world draws the same noise: same bytes.
    let again = WorldCameras::new(world).unwrap().render(world, 0).unwrap().unwrap();
    assert_eq!(first.frame.image.bytes(), again.frame.image.bytes());
    assert!(cameras.render(world, world.robots.len()).is_none());
}

#[test]
fn a_falling_or_lying_robots_camera_looks_where_its_leaning_head_points() {
    use csbp::clock::Clock;
    use csbp::sim::body::Posture;
    use csbp::sim::headless::Headless;
    use csbp::sim::render::WorldCameras;
    use csbp::vocabulary::body::LyingPose;
    let mut headless = Headless::walking(config(), 4, Generation::Gen2009, Clock::start()).unwrap();
    headless.run_for(1.0);
    let upright = headless.world.robots[0].body.posture;
    let mut share = |posture: Option<Posture>, object: SceneObject| {
        let world = &mut headless.world;
        world.robots[0].body.posture = posture.unwrap_or(upright);
        let labels = WorldCameras::new(world).unwrap().render(world, 0).unwrap().unwrap().labels;
        let floor = labels.count(SceneObject::Carpet) + labels.count(SceneObject::Line);
        let seen = floor + labels.count(SceneObject::Background);
        let part = if object == SceneObject::Carpet { floor } else { labels.count(object) };
        part as f64 / seen.max(1) as f64
    };
    let lying = |pose| Some(Posture::Lying { pose, since: 1.0, stand_up: None });
    let upright_floor = share(None, SceneObject::Carpet);
    assert!(upright_floor > 0.3 && upright_floor < 0.95, "upright: {upright_floor:.2} of the image is floor");
    // On its back the camera looks up: mostly what is above the field.
    let supine = share(lying(LyingPose::Supine), SceneObject::Background);
    assert!(supine > 0.8, "supine: only {supine:.2} of the image is above the field");
    // On its front it looks into the carpet right before it.
    let prone = share(lying(LyingPose::Prone), SceneObject::Carpet);
    assert!(prone > 0.9, "prone: only {prone:.2} of the image is floor");
    // Half way through a fall forward the view has tipped towards the floor.
    let falling = share(Some(Posture::Falling { pose: LyingPose::Prone, remaining: 0.05 }), SceneObject::Carpet);
    assert!(falling > upright_floor, "falling forward: floor {falling:.2}, upright {upright_floor:.2}");
}
