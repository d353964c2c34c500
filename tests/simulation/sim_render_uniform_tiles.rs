//! The renderer's shortcuts: tiles that show only sky or only plain carpet are filled without
//! casting their rays, solids behind the floor for all of a tile's rays or beside all of the
//! pieces that cover them are not tested, a ray tests the solids nearest first and stops beyond
//! its nearest hit, and a solid holding the camera is dropped. They must change no byte and no
//! label — the renderer casting every ray against every solid in the scene's order gives the
//! same frames, also from inside a goal, against a post and beside a robot — and the tile
//! shortcut must actually take a good share of a frame's tiles.

use csbp::clock::Timestamp;
use csbp::hw::camera::HeadJoints;
use csbp::sim::config::SimConfig;
use csbp::sim::field::{AbsolutePose, AbsolutePosition, Field};
use csbp::sim::render::{BodyLean, CameraView, Lighting, RenderScene, Renderer, SceneRobot};
use csbp::vocabulary::robot::{Generation, TeamColour};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::common::render_views::scenes;

#[test]
fn the_shortcut_changes_no_pixel_and_fills_a_good_share_of_the_tiles() {
    let sim = SimConfig::defaults().unwrap();
    let mut views = scenes(&sim, 16);
    // Steep views too: straight down at the feet, and level at the horizon.
    let extra: Vec<_> = views
        .iter()
        .take(4)
        .enumerate()
        .map(|(k, (scene, view, lighting))| {
            let tilt = [1.5, 1.2, 0.0, -0.3][k];
            (scene.clone(), CameraView { head: HeadJoints { tilt, ..view.head }, ..*view }, *lighting)
        })
        .collect();
    views.extend(extra);
    // Leaning and lying bodies: the camera low over the floor, looking into it or up.
    let lying: Vec<_> = views
        .iter()
        .take(3)
        .enumerate()
        .map(|(k, (scene, view, lighting))| {
            let lean = [
                BodyLean { pitch: 1.5, roll: 0.0 },
                BodyLean { pitch: -1.5, roll: 0.0 },
                BodyLean { pitch: 0.4, roll: 1.5 },
            ][k];
            (scene.clone(), CameraView { lean, ..*view }, *lighting)
        })
        .collect();
    views.extend(lying);
    views.extend(close_ups(&sim, &views[0]));
    for (generation, width, height) in
        [(Generation::Gen2009, 320, 240), (Generation::Gen2009, 640, 480), (Generation::Gen2008, 160, 120)]
    {
        let shortcut = Renderer::with_resolution(generation, &sim, width, height).unwrap();
        let every_ray = shortcut.clone().casting_every_ray();
        let (mut uniform, mut walls, mut tiles) = (0, 0, 0);
        for (index, (scene, view, lighting)) in views.iter().enumerate() {
            let shot = |renderer: &Renderer| {
                let mut noise = ChaCha8Rng::seed_from_u64(index as u64);
                renderer.render(scene, view, lighting, Timestamp::ZERO, &mut noise).unwrap()
            };
            assert!(
                shot(&shortcut) == shot(&every_ray),
                "{generation:?} {width}x{height} view {index}: the shortcut changed the frame or its labels"
            );
            let shortcuts = shortcut.tile_shortcuts(scene, view).unwrap();
            (uniform, walls, tiles) = (uniform + shortcuts.plain, walls + shortcuts.wall, tiles + shortcuts.tiles);
        }
        let share = uniform as f64 / tiles as f64;
        assert!(share > 0.25, "{generation:?} {width}x{height}: only {:.0} % of tiles filled", share * 100.0);
        // The views in and before the goals have tiles wholly on a wall, filled without rays.
        assert!(walls >= 10, "{generation:?} {width}x{height}: only {walls} tiles filled as wholly on a wall");
    }
}

/// Views from where the bounding spheres of the goal's walls and crossbar hold the camera: in
/// the goal mouth and deep in the goal looking out and in, a hair beside a post and inside
/// one, at a side wall, and a robot's width from another robot (looking at it and past it).
fn close_ups(
    sim: &SimConfig,
    (scene, view, lighting): &(RenderScene, CameraView, Lighting),
) -> Vec<(RenderScene, CameraView, Lighting)> {
    let field = Field::new(&sim.field);
    let goal = &field.goals[0];
    let inward = if goal.back_x > goal.centre.x { -1.0 } else { 1.0 };
    let (x, post) = (goal.centre.x, goal.left_post);
    let radius = sim.field.post_radius;
    let spots = [
        (AbsolutePosition::new(x, 0.0), 0.0, 0.3),
        (AbsolutePosition::new(x, 0.0), std::f64::consts::PI, 0.5),
        (AbsolutePosition::new((x + goal.back_x) / 2.0, 0.1), 0.0, 0.0),
        (AbsolutePosition::new((x + goal.back_x) / 2.0, 0.1), std::f64::consts::PI, 0.6),
        (AbsolutePosition::new(post.x + 0.003, post.y + radius + 0.003), 0.0, 0.2),
        (AbsolutePosition::new(post.x, post.y + radius / 2.0), 1.0, 0.4),
        (AbsolutePosition::new((x + goal.back_x) / 2.0, post.y - 0.01), -1.5, 0.3),
    ];
    let mut views: Vec<_> = spots
        .iter()
        .map(|&(position, heading, tilt)| {
            let body =
                AbsolutePose { position, heading: heading + if inward < 0.0 { 0.0 } else { std::f64::consts::PI } };
            (scene.clone(), CameraView { body, head: HeadJoints { pan: 0.0, tilt }, ..*view }, *lighting)
        })
        .collect();
    let beside = AbsolutePosition::new(0.5, 0.5);
    let robot = SceneRobot {
        position: AbsolutePosition::new(0.5 + 2.0 * sim.physics.robot_radius + 0.01, 0.5),
        radius: sim.physics.robot_radius,
        team: TeamColour::Red,
    };
    let crowded = RenderScene { robots: vec![robot], ..scene.clone() };
    for (heading, tilt) in [(0.0, 0.2), (0.8, 0.6), (std::f64::consts::PI, 0.0)] {
        let body = AbsolutePose { position: beside, heading };
        views.push((crowded.clone(), CameraView { body, head: HeadJoints { pan: 0.0, tilt }, ..*view }, *lighting));
    }
    views
}
