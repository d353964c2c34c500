//! The renderer's shortcuts: tiles that show only sky or only plain carpet are filled without
//! casting their rays, and solids behind the floor for all of a tile's rays are not tested. They
//! must change no byte and no label — the renderer casting every ray against every solid gives
//! the same frames — and the tile shortcut must actually take a good share of a frame's tiles.

use csbp::clock::Timestamp;
use csbp::hw::camera::HeadJoints;
use csbp::sim::config::SimConfig;
use csbp::sim::render::{BodyLean, CameraView, Renderer};
use csbp::vocabulary::robot::Generation;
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
    for (generation, width, height) in
        [(Generation::Gen2009, 320, 240), (Generation::Gen2009, 640, 480), (Generation::Gen2008, 160, 120)]
    {
        let shortcut = Renderer::with_resolution(generation, &sim, width, height).unwrap();
        let every_ray = shortcut.clone().casting_every_ray();
        let (mut uniform, mut tiles) = (0, 0);
        for (index, (scene, view, lighting)) in views.iter().enumerate() {
            let shot = |renderer: &Renderer| {
                let mut noise = ChaCha8Rng::seed_from_u64(index as u64);
                renderer.render(scene, view, lighting, Timestamp::ZERO, &mut noise).unwrap()
            };
            assert!(
                shot(&shortcut) == shot(&every_ray),
                "{generation:?} {width}x{height} view {index}: the shortcut changed the frame or its labels"
            );
            let (filled, of) = shortcut.uniform_tile_count(scene, view).unwrap();
            (uniform, tiles) = (uniform + filled, tiles + of);
        }
        let share = uniform as f64 / tiles as f64;
        assert!(share > 0.25, "{generation:?} {width}x{height}: only {:.0} % of tiles filled", share * 100.0);
    }
}
