//! The colour calibration page of a real robot's camera: the page's edits give the clicked
//! pixels' colours a class, the saved `*.ctab` table classifies them so, the classified image
//! shows it, and bad requests are refused with what was wrong.

use crate::browser;

use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};

use browser::http::{request, request_bytes};
use csbp::clock::Timestamp;
use csbp::hw::camera::{CameraFrame, ColourClass, HeadJoints, Yuv, YuyvImage};
use csbp::viewer::calibration::Calibration;
use csbp::viewer::hello::{FieldGeometry, Hello, Mode};
use csbp::viewer::picture::{class_colour, decode_png};
use csbp::viewer::serve;
use csbp::vision::{table_file, ColourTable};
use serde_json::Value;

const GREEN: Yuv = Yuv { y: 110, u: 90, v: 80 };
const ORANGE: Yuv = Yuv { y: 150, u: 70, v: 200 };

/// Green carpet with an orange patch at columns 40..=49, rows 20..=29.
fn frame() -> CameraFrame {
    let mut image = YuyvImage::filled(64, 48, GREEN).unwrap();
    for y in 20..30 {
        for x in 40..50 {
            image.set_pixel(x, y, ORANGE);
        }
    }
    CameraFrame { exposure: Timestamp::ZERO, image, head: HeadJoints::default() }
}

fn post(port: u16, path: &str, body: &str) -> (u16, Value) {
    let (status, text) = request("POST", port, path, Some(body)).unwrap();
    (status, serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}: {text}")))
}

fn error_of(answer: &Value) -> String {
    answer["error"].as_str().unwrap_or_default().to_string()
}

#[test]
fn a_dragged_rectangle_is_saved_as_the_class_of_its_colours() {
    let dir = std::env::temp_dir().join(format!("csbp-calibration-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("robot1.ctab");
    let viewer = serve(0, Hello::new(Mode::Live, FieldGeometry::from_defaults().unwrap(), Vec::new())).unwrap();
    let (status, none) = request("GET", viewer.port, "/api/calibration", None).unwrap();
    assert_eq!(status, 404, "no calibration started: {none}");

    viewer.calibration().start(Calibration::new("test frames", ColourTable::standard(ColourClass::Unknown), &file));
    viewer.calibration().with(|c| c.offer(frame()));
    let (_, state) = request("GET", viewer.port, "/api/calibration", None).unwrap();
    let state: Value = serde_json::from_str(&state).unwrap();
    assert_eq!(
        (state["frame"].as_u64(), state["width"].as_u64(), state["height"].as_u64()),
        (Some(1), Some(64), Some(48))
    );
    let (status, png) = request_bytes("GET", viewer.port, "/api/calibration/image.png", None).unwrap();
    assert_eq!(status, 200);
    assert_eq!(decode_png(&png).unwrap().width, 64);

    // The page drags from (49, 29) to (40, 20) with class orange.
    let edit = r#"{"frame": 1, "x0": 49, "y0": 29, "x1": 40, "y1": 20, "class": "orange"}"#;
    let (status, done) = post(viewer.port, "/api/calibration/assign", edit);
    assert_eq!(status, 200, "{done}");
    assert_eq!(done["pixels"], 100);
    assert_eq!(done["cells_changed"], 1);
    let (_, png) = request_bytes("GET", viewer.port, "/api/calibration/classified.png", None).unwrap();
    let classified = decode_png(&png).unwrap();
    let at = |x: usize, y: usize| &classified.pixels[(y * 64 + x) * 3..(y * 64 + x) * 3 + 3];
    assert_eq!(at(45, 25), class_colour(ColourClass::Orange));
    assert_eq!(at(5, 5), class_colour(ColourClass::Unknown));

    let (status, saved) = post(viewer.port, "/api/calibration/save", "{}");
    assert_eq!(status, 200, "{saved}");
    let table = table_file::load(&file).unwrap();
    assert_eq!(table.classify_yuv(ORANGE), ColourClass::Orange);
    assert_eq!(table.classify_yuv(GREEN), ColourClass::Unknown);

    // Bad requests: what was wrong, and nothing changes.
    let refusals = [
        (r#"{"frame": 1, "x0": 0, "y0": 0, "x1": 0, "y1": 0, "class": "purple"}"#, 400, "\"purple\""),
        (r#"{"frame": 1, "x0": 0, "y0": 0, "x1": 64, "y1": 0, "class": "field"}"#, 400, "64×48"),
        (r#"{"frame": 7, "x0": 0, "y0": 0, "x1": 1, "y1": 1, "class": "field"}"#, 409, "frame 7"),
        (r#"{"frame": 1, "x0": -3, "y0": 0, "x1": 1, "y1": 1, "class": "field"}"#, 400, "x0"),
        (r#"{"frame": 1, "x0": 0, "y0": 0, "x1": 1, "y1": 1, "class": "field", "file": "/etc/x"}"#, 400, "file"),
        ("not json", 400, "assign"),
    ];
    for (body, status, says) in refusals {
        let (got, answer) = post(viewer.port, "/api/calibration/assign", body);
        assert_eq!(got, status, "{body}: {answer}");
        assert!(error_of(&answer).contains(says), "{body}: {answer}");
    }
    let (status, answer) = post(viewer.port, "/api/calibration/freeze", r#"{"frozen": "yes"}"#);
    assert_eq!(status, 400, "{answer}");
    assert_eq!(viewer.calibration().with(|c| c.table.classify_yuv(GREEN)), Some(ColourClass::Unknown));
    viewer.stop();
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn csbp_serves_the_calibration_page_for_the_simulated_camera() {
    let dir = std::env::temp_dir().join(format!("csbp-calibration-page-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let table = dir.join("new.ctab");
    let mut child = Command::new(env!("CARGO_BIN_EXE_csbp"))
        .args(["vision", "calibration-page", "--rendered", "--port", "0", "--seconds", "20", "--table"])
        .arg(&table)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let stdout = child.stdout.take().unwrap();
    let port = BufReader::new(stdout)
        .lines()
        .map_while(Result::ok)
        .find_map(|line| {
            let url = line.strip_prefix("viewer: ")?.trim().trim_end_matches("calibrate").trim_end_matches('/');
            url.rsplit(':').next()?.parse::<u16>().ok()
        })
        .expect("csbp prints the page's address");
    let mut state = Value::Null;
    for _ in 0..100 {
        let (_, text) = request("GET", port, "/api/calibration", None).unwrap();
        state = serde_json::from_str(&text).unwrap();
        if state["frame"].as_u64().unwrap_or(0) > 0 {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    assert_eq!((state["width"].as_u64(), state["height"].as_u64()), (Some(320), Some(240)), "{state}");
    assert_eq!(state["source"], "the simulated camera");
    let (status, page) = request("GET", port, "/calibrate", None).unwrap();
    assert_eq!(status, 200);
    assert!(page.contains("calibrate.js") && page.contains("id=\"classified\""));
    let (status, _) = request("GET", port, "/calibrate.js", None).unwrap();
    assert_eq!(status, 200);
    let (status, saved) = post(port, "/api/calibration/save", "{}");
    assert_eq!(status, 200, "{saved}");
    assert!(table_file::load(&table).is_ok(), "the hand-made start table was saved");
    let _ = child.kill();
    let _ = child.wait();
    let _ = std::fs::remove_dir_all(&dir);
}
