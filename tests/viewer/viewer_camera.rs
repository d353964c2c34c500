//! A robot's camera in the viewer: click a robot and the page shows the frame its own camera
//! delivered with what its own vision found there — in a live match (perception mode
//! `rendered`; in mode `model` the page is told there is no image) and in the replay of a log
//! recorded with `--log-frames` (off by default), with the localisation belief logged beside it.

use crate::browser;

use std::cell::RefCell;
use std::path::Path;
use std::time::Duration;

use browser::http::{request, request_bytes};
use csbp::assembly::robot_config::{load_team, TeamConfig};
use csbp::assembly::robot_vision::load_vision;
use csbp::assembly::sight::SightSlot;
use csbp::log::{EventKind, MatchEvent};
use csbp::replay::{logged_frame, player, Timeline};
use csbp::sim::config::SimConfig;
use csbp::sim::perception_mode::PerceptionMode;
use csbp::sim::render::Renderer;
use csbp::sim::run::Flow;
use csbp::simulated_match::frame_log::FrameLogging;
use csbp::simulated_match::live::show_cameras;
use csbp::simulated_match::play::{play, play_logging_frames, play_seen, MatchSetup, Observer, Watched};
use csbp::viewer::hello::{FieldGeometry, Hello, Mode};
use csbp::viewer::picture::{decode_png, rgb_of};
use csbp::viewer::{serve, ViewerHandle};
use csbp::vision::Detections;
use csbp::vocabulary::robot::RobotIdentity;
use serde_json::Value;

/// A shipped team with only the robots `numbers`.
fn team(name: &str, numbers: &[u8]) -> TeamConfig {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs").join(name).join("team.toml");
    let mut team = load_team(&file).unwrap();
    team.robots.retain(|r| numbers.contains(&r.robot.number));
    team.section.robots.retain(|n| numbers.contains(n));
    for robot in &mut team.robots {
        robot.team.robots = team.section.robots.clone();
    }
    team
}

/// One robot a side, `seconds` of match in perception mode `mode`.
fn setup(mode: PerceptionMode, seconds: f64) -> MatchSetup {
    let mut sim = SimConfig::defaults().unwrap();
    sim.perception.mode = mode;
    MatchSetup {
        home: team("naive", &[1]),
        away: team("wing_supporter", &[1]),
        sim,
        seed: 3,
        faults: Vec::new(),
        limit: Some(Duration::from_secs_f64(seconds)),
        log_file: None,
        keep_events: true,
        vision_file: None,
    }
}

/// Plays `setup` with a viewer whose camera board the live viewer's code filled; hands back the
/// viewer, each robot's identity and sight.
fn watched_match(setup: &MatchSetup) -> (ViewerHandle, Vec<(RobotIdentity, Option<SightSlot>)>) {
    let kept = RefCell::new(None);
    play_seen(
        setup,
        Box::new(|watched: &Watched<'_>| -> anyhow::Result<Observer> {
            let viewer = serve(0, Hello::new(Mode::Live, FieldGeometry::from_defaults()?, Vec::new()))?;
            show_cameras(&viewer, watched);
            let robots = watched.world.robots.iter().map(|r| r.identity).zip(watched.sights.iter().cloned()).collect();
            *kept.borrow_mut() = Some((viewer, robots));
            Ok(Box::new(|_: &mut csbp::sim::world::World| Flow::Continue))
        }),
        None,
    )
    .unwrap();
    kept.into_inner().unwrap()
}

/// The page's detections are these (JSON numbers are decimal: equal to a few ulps).
fn assert_same_detections(page: &Value, detections: &Detections) {
    let page: Detections = serde_json::from_value(page.clone()).unwrap();
    let near = |a: f64, b: f64| (a - b).abs() < 1e-9;
    assert_eq!(page.ball.is_some(), detections.ball.is_some());
    if let (Some(a), Some(b)) = (page.ball, detections.ball) {
        assert!(near(a.centre.x, b.centre.x) && near(a.centre.y, b.centre.y) && near(a.radius_px, b.radius_px));
    }
    let counts = |d: &Detections| {
        (d.posts.len(), d.goals.len(), d.poles.len(), d.robots.len(), d.field_border.len(), d.line_points.len())
    };
    assert_eq!(counts(&page), counts(detections));
    for (a, b) in page
        .line_points
        .iter()
        .chain(&page.field_border)
        .zip(detections.line_points.iter().chain(&detections.field_border))
    {
        assert!(near(a.image.x, b.image.x) && near(a.image.y, b.image.y));
    }
    for (a, b) in page.robots.iter().zip(&detections.robots) {
        assert!(near(a.foot.x, b.foot.x) && near(a.height_px, b.height_px) && a.marker == b.marker);
    }
}

fn json(port: u16, path: &str) -> (u16, Value) {
    let (status, body) = request("GET", port, path, None).unwrap();
    (status, serde_json::from_str(&body).unwrap_or_else(|e| panic!("{path}: {e}: {body}")))
}

#[test]
fn a_clicked_robot_shows_its_own_camera_frame_and_what_its_vision_found() {
    let match_setup = setup(PerceptionMode::Rendered, 1.5);
    let (viewer, robots) = watched_match(&match_setup);
    let (identity, sight) = robots[0].clone();
    let seen = sight.expect("a rendered robot has a sight").latest().expect("frames in 1.5 s");
    // The robot's own vision on that very frame found exactly these detections.
    let renderer = Renderer::for_profile(identity.generation, &match_setup.sim).unwrap();
    let vision = load_vision(identity, *renderer.lens(), renderer.mount(), None).unwrap();
    assert_eq!(vision.detect(&seen.frame).unwrap(), seen.detections);
    assert!(!seen.detections.field_border.is_empty() || !seen.detections.line_points.is_empty(), "it sees the field");

    let path = format!("/api/camera/{}/{}", identity.team_number, identity.number);
    let (status, answer) = json(viewer.port, &path);
    assert_eq!(status, 200);
    assert_eq!(answer["available"], true, "{answer}");
    assert_eq!(answer["source"], "live");
    assert_eq!((answer["width"].as_u64(), answer["height"].as_u64()), (Some(320), Some(240)));
    assert_eq!(answer["time_ms"].as_u64(), Some(seen.frame.exposure.as_millis()));
    assert_same_detections(&answer["detections"], &seen.detections);

    let (status, png) = request_bytes("GET", viewer.port, &format!("{path}/image.png"), None).unwrap();
    assert_eq!(status, 200);
    let image = decode_png(&png).unwrap();
    assert_eq!((image.width, image.height), (320, 240));
    for (x, y) in [(0, 0), (161, 37), (319, 239), (80, 200)] {
        let at = (y * 320 + x) as usize * 3;
        assert_eq!(&image.pixels[at..at + 3], &rgb_of(seen.frame.image.pixel(x, y).unwrap()), "pixel ({x}, {y})");
    }

    let (status, bad) = json(viewer.port, "/api/camera/eleven/1");
    assert_eq!(status, 400);
    assert!(bad["error"].as_str().unwrap().contains("team \"eleven\""), "{bad}");
    let (_, nobody) = json(viewer.port, "/api/camera/99/1");
    assert_eq!(nobody["available"], false);
    viewer.stop();
}

#[test]
fn in_model_mode_the_page_is_told_there_is_no_image() {
    let (viewer, robots) = watched_match(&setup(PerceptionMode::Model, 0.3));
    let (identity, sight) = robots[0].clone();
    assert!(sight.is_none(), "a robot on model percepts sees no pixels");
    let (status, answer) = json(viewer.port, &format!("/api/camera/{}/{}", identity.team_number, identity.number));
    assert_eq!(status, 200);
    assert_eq!(answer["available"], false);
    assert!(answer["reason"].as_str().unwrap().contains("perception mode model"), "{answer}");
    viewer.stop();
}

#[test]
fn logged_frames_replay_with_their_detections_and_the_belief() {
    let seconds = 3.0;
    let logging = FrameLogging { period_ms: 500, subsample: 2 };
    let outcome = play_logging_frames(&setup(PerceptionMode::Rendered, seconds), Some(logging)).unwrap();
    let events = outcome.events.unwrap();
    let frames: Vec<_> = events.iter().filter(|e| logged_frame::of_event(e).is_some()).collect();
    // Two robots, two frames a second each.
    assert!((10..=14).contains(&frames.len()), "{} frames logged in {seconds} s", frames.len());
    let bytes: usize = frames.iter().filter_map(|e| logged_frame::of_event(e)).map(<[u8]>::len).sum();
    let images: usize = frames
        .iter()
        .filter_map(|e| logged_frame::decode(logged_frame::of_event(e)?).ok())
        .map(|record| record.png.len())
        .sum();
    eprintln!(
        "logged frames: {} of {} bytes each on average ({} of them the image), {:.2} MB per robot and minute of match",
        frames.len(),
        bytes / frames.len(),
        images / frames.len(),
        bytes as f64 / 2.0 / seconds * 60.0 / 1e6
    );

    let timeline = Timeline::new(events.clone());
    let viewer = serve(0, Hello::new(Mode::Replay, FieldGeometry::from_defaults().unwrap(), Vec::new())).unwrap();
    let last = frames.last().unwrap();
    let at = last.time_ms + 100;
    player::show_frames(&timeline, viewer.cameras(), at);
    let record = logged_frame::decode(logged_frame::of_event(last).unwrap()).unwrap();
    let (_, answer) = json(viewer.port, &format!("/api/camera/{}/{}", last.team, last.robot));
    assert_eq!(answer["available"], true, "{answer}");
    assert_eq!(answer["source"], "log");
    assert_eq!((answer["width"].as_u64(), answer["height"].as_u64()), (Some(320), Some(240)));
    assert_same_detections(&answer["detections"], &record.detections);
    let (_, png) =
        request_bytes("GET", viewer.port, &format!("/api/camera/{}/{}/image.png", last.team, last.robot), None)
            .unwrap();
    let image = decode_png(&png).unwrap();
    assert_eq!((image.width, image.height), (160, 120), "half the resolution in the log");

    // The belief logged with the frame is drawn in the replay's frame.
    let frame = timeline.frame_at(at, None).unwrap();
    let robot = frame.robot(last.team, last.robot).unwrap();
    assert_eq!(robot.pose_belief, record.belief);
    assert!(robot.pose_belief.is_some(), "the 2009 robot localises itself");
    // Long after the last frame nothing stale is shown.
    player::show_frames(&timeline, viewer.cameras(), at + 60_000);
    let (_, later) = json(viewer.port, &format!("/api/camera/{}/{}", last.team, last.robot));
    assert_eq!(later["available"], false);
    viewer.stop();
}

#[test]
fn without_log_frames_the_log_carries_no_frame() {
    let outcome = play(&setup(PerceptionMode::Rendered, 0.5)).unwrap();
    let events = outcome.events.unwrap();
    assert!(!events.iter().any(|e| matches!(e.kind, EventKind::Match(MatchEvent::CameraFrame(_)))));
}

#[test]
fn csbp_sim_viewer_shows_the_cameras_and_the_localisation_of_a_rendered_match() {
    use std::io::{BufRead, BufReader};
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_csbp"))
        .args(["sim", "--viewer", "--port", "0", "--perception", "rendered"])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let stdout = child.stdout.take().unwrap();
    let port = BufReader::new(stdout)
        .lines()
        .map_while(Result::ok)
        .find_map(|line| {
            line.strip_prefix("viewer: ")?.trim().trim_end_matches('/').rsplit(':').next()?.parse::<u16>().ok()
        })
        .expect("csbp prints the viewer's address");
    let (mut camera, mut frame) = (Value::Null, Value::Null);
    for _ in 0..300 {
        camera = json(port, "/api/camera/11/1").1;
        let (status, body) = request("GET", port, "/api/frame", None).unwrap();
        if status == 200 {
            frame = serde_json::from_str(&body).unwrap();
        }
        let localised = frame["robots"].as_array().is_some_and(|r| r.iter().any(|r| !r["pose_belief"].is_null()));
        if camera["available"] == true && localised {
            break;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let _ = child.kill();
    let _ = child.wait();
    assert_eq!(camera["available"], true, "{camera}");
    assert_eq!((camera["width"].as_u64(), camera["height"].as_u64()), (Some(320), Some(240)));
    assert!(camera["detections"]["field_border"].is_array());
    let robots = frame["robots"].as_array().unwrap();
    let belief = robots.iter().find(|r| !r["pose_belief"].is_null()).expect("a robot's belief is in the frame");
    assert!(belief["pose_belief"]["major"].as_f64().is_some() && belief["pose_belief"]["certainty"].is_string());
}
