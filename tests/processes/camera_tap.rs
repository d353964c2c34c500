//! A running robot's camera on the colour calibration page (`docs/calibration.md`): a robot
//! process under `csbp world` in perception mode `rendered` with `--camera-tap`; a plain client
//! on the tap and one on the world's frame stream (as the robot); `csbp vision
//! calibration-page --attach` on the tap. One run of a few seconds shows:
//!
//! * the tap sends the frames the robot's camera delivered, byte for byte the world's frames
//!   of the same exposure (the ones its vision got), in the frame stream's format;
//! * the page shows them, and the table it saves is taken by the running robot (its stdout and
//!   its report); a corrupt table file is refused, the robot keeps running and tapping;
//! * with the robot gone the page says so and serves on; a garbled stream is an error on the
//!   page; when a tap is back at the address the page shows its frames again.

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use crate::browser::http::{request, request_bytes};
use crate::children::Processes;
use crate::ports::{one_multi_process_test_at_a_time, world_link_port, HeldPort};
use serde_json::Value;

const CSBP: &str = env!("CARGO_BIN_EXE_csbp");
const HEADER: usize = 44;

/// The lines a child prints (stdout and stderr), as they come.
fn lines_of(child: &mut Child) -> Receiver<String> {
    let (sender, lines) = std::sync::mpsc::channel();
    let out: Box<dyn Read + Send> = Box::new(child.stdout.take().unwrap());
    let err: Box<dyn Read + Send> = Box::new(child.stderr.take().unwrap());
    for stream in [out, err] {
        let sender = sender.clone();
        std::thread::spawn(move || {
            for line in BufReader::new(stream).lines().map_while(Result::ok) {
                eprintln!("  | {line}");
                if sender.send(line).is_err() {
                    return;
                }
            }
        });
    }
    lines
}

/// The first line containing `text`, within `seconds`.
fn wait_for(lines: &Receiver<String>, text: &str, seconds: u64) -> String {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match lines.recv_timeout(left) {
            Ok(line) if line.contains(text) => return line,
            Ok(_) => {}
            Err(RecvTimeoutError::Timeout | RecvTimeoutError::Disconnected) => {
                panic!("no line with {text:?} within {seconds} s")
            }
        }
    }
}

/// A frame stream client: hello (team, robot), the welcome's status, then whole frames.
struct Client(TcpStream);

impl Client {
    fn connect(address: &str, team: u8, robot: u8) -> Client {
        let mut stream = TcpStream::connect(address).unwrap();
        stream.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
        stream.write_all(&[b'C', b'S', b'B', b'F', 1, team, robot]).unwrap();
        let mut welcome = [0u8; 27];
        stream.read_exact(&mut welcome).unwrap();
        assert_eq!(&welcome[..6], b"CSBF\x01\x00", "a welcome with frames from {address}");
        Client(stream)
    }

    /// One frame record: the 44-byte header and its pixels.
    fn frame(&mut self) -> Vec<u8> {
        let mut record = vec![0u8; HEADER];
        self.0.read_exact(&mut record).unwrap();
        assert_eq!(&record[..8], b"FRAMYUYV");
        let length = u32::from_le_bytes(record[40..44].try_into().unwrap()) as usize;
        let (width, height) = (
            u32::from_le_bytes(record[8..12].try_into().unwrap()),
            u32::from_le_bytes(record[12..16].try_into().unwrap()),
        );
        assert_eq!(length, (width * height * 2) as usize, "a whole YUYV frame");
        record.resize(HEADER + length, 0);
        self.0.read_exact(&mut record[HEADER..]).unwrap();
        record
    }
}

fn exposure(record: &[u8]) -> u64 {
    u64::from_le_bytes(record[16..24].try_into().unwrap())
}

fn state(port: u16) -> Value {
    let (status, text) = request("GET", port, "/api/calibration", None).unwrap();
    assert_eq!(status, 200, "the page serves: {text}");
    serde_json::from_str(&text).unwrap()
}

/// The page's state once `done` holds, within `seconds`.
fn state_when(port: u16, seconds: u64, what: &str, done: impl Fn(&Value) -> bool) -> Value {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    loop {
        let state = state(port);
        if done(&state) {
            return state;
        }
        assert!(Instant::now() < deadline, "{what} within {seconds} s: {state}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn post(port: u16, path: &str, body: &str) -> Value {
    let (status, text) = request("POST", port, path, Some(body)).unwrap();
    assert_eq!(status, 200, "{path}: {text}");
    serde_json::from_str(&text).unwrap()
}

fn terminate(child: &mut Child) {
    // SAFETY: kill sends a signal to our own child process.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) };
    let deadline = Instant::now() + Duration::from_secs(20);
    while child.try_wait().unwrap().is_none() {
        assert!(Instant::now() < deadline, "the robot did not exit within 20 s of SIGTERM");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// The match's files in `dir`: the wing_supporter team with its robot 1 alone, a rendered world
/// with a short referee, a process config that polls the table often; and the robot's colour
/// table where the robot (started in `dir`) finds it.
fn setup(dir: &Path) {
    std::fs::create_dir_all(dir.join("configs/vision/2009")).unwrap();
    let team = std::fs::read_to_string("configs/wing_supporter/team.toml").unwrap();
    std::fs::write(dir.join("team.toml"), team.replace("robots = [1, 2, 3]", "robots = [1]")).unwrap();
    std::fs::copy("configs/wing_supporter/robot1.toml", dir.join("robot1.toml")).unwrap();
    let sim = "[perception]\nmode = \"rendered\"\n[referee]\ninitial_s = 0.5\nready_s = 2.0\nset_s = 0.5\n";
    std::fs::write(dir.join("sim.toml"), sim).unwrap();
    std::fs::write(
        dir.join("process.toml"),
        "[process]\ncolour_table_poll_ms = 50.0\nframe_stall_timeout_ms = 400.0\n",
    )
    .unwrap();
    std::fs::copy("configs/vision/2009/robot1.ctab", dir.join("configs/vision/2009/robot1.ctab")).unwrap();
}

#[test]
fn a_running_robot_s_camera_is_calibrated_on_the_page_and_takes_the_saved_table() {
    let _machine = one_multi_process_test_at_a_time();
    let dir = std::env::temp_dir().join(format!("csbp-camera-tap-{}", std::process::id()));
    setup(&dir);
    let table = dir.join("configs/vision/2009/robot1.ctab");
    let (team_port, gc_port, return_port) = (HeldPort::bind(), HeldPort::bind(), HeldPort::bind());

    let mut world = Command::new(CSBP)
        .args(["world", "--home"])
        .arg(dir.join("team.toml"))
        .arg("--config")
        .arg(dir.join("sim.toml"))
        .arg("--process-config")
        .arg(dir.join("process.toml"))
        .args(["--port", "0", "--gc-port", &gc_port.port.to_string()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let world_lines = lines_of(&mut world);
    let mut processes = Processes(vec![world]);
    let first = wait_for(&world_lines, "world listening on", 20);
    let link_port = world_link_port(&first).unwrap();

    let mut robot = Command::new(CSBP)
        .current_dir(&dir)
        .args(["robot", "--config"])
        .arg(dir.join("robot1.toml"))
        .args(["--world", &format!("127.0.0.1:{link_port}"), "--group-interface", "127.0.0.1"])
        .args(["--team-port", &team_port.port.to_string(), "--gc-port", &gc_port.port.to_string()])
        .args(["--gc-return-port", &return_port.port.to_string(), "--camera-tap", "127.0.0.1:0"])
        .arg("--process-config")
        .arg(dir.join("process.toml"))
        .arg("--report")
        .arg(dir.join("robot.json"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let robot_lines = lines_of(&mut robot);
    processes.0.push(robot);
    let tap_line = wait_for(&robot_lines, "camera tap on tcp://", 20);
    let tap = tap_line.rsplit("tcp://").next().unwrap().trim().to_string();

    // The tap's frames are the world's frames of the same exposure, byte for byte.
    let mut from_world = Client::connect(&format!("127.0.0.1:{link_port}"), 12, 1);
    let world_reader = std::thread::spawn(move || {
        let mut frames = BTreeMap::new();
        for _ in 0..40 {
            let record = from_world.frame();
            frames.insert(exposure(&record), record);
        }
        frames
    });
    let mut from_tap = Client::connect(&tap, 0, 0);
    let tapped: Vec<Vec<u8>> = (0..8).map(|_| from_tap.frame()).collect();
    let world_frames = world_reader.join().unwrap();
    let common: Vec<&Vec<u8>> = tapped.iter().filter(|r| world_frames.contains_key(&exposure(r))).collect();
    assert!(common.len() >= 3, "tapped frames the world also sent this client: {} of {}", common.len(), tapped.len());
    for record in common {
        assert!(world_frames[&exposure(record)] == *record, "frame at {} µs differs", exposure(record));
    }

    // The page on the tap: live frames; an edit saved is the robot's table without a restart.
    let mut page = Command::new(CSBP)
        .args(["vision", "calibration-page", "--attach", &tap, "--port", "0", "--table"])
        .arg(&table)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let page_lines = lines_of(&mut page);
    processes.0.push(page);
    let url = wait_for(&page_lines, "viewer: http://127.0.0.1:", 20);
    let port: u16 = url.rsplit("127.0.0.1:").next().unwrap().split('/').next().unwrap().parse().unwrap();
    let shown = state_when(port, 10, "frames on the page", |s| s["frame"].as_u64() > Some(2));
    assert!(shown["source"].as_str().unwrap().contains(&tap), "{shown}");
    assert_eq!((shown["width"].as_u64(), shown["height"].as_u64()), (Some(320), Some(240)), "{shown}");
    let (status, png) = request_bytes("GET", port, "/api/calibration/classified.png", None).unwrap();
    assert!(status == 200 && png.starts_with(b"\x89PNG"), "the classified image: {status}");
    let frozen = post(port, "/api/calibration/freeze", r#"{"frozen": true}"#);
    let frame = frozen["frame"].as_u64().unwrap();
    let edit = format!(r#"{{"frame": {frame}, "x0": 0, "y0": 0, "x1": 319, "y1": 239, "class": "orange"}}"#);
    let assigned = post(port, "/api/calibration/assign", &edit);
    assert!(assigned["cells_changed"].as_u64() > Some(0), "{assigned}");
    post(port, "/api/calibration/save", "");
    wait_for(&robot_lines, "robot1.ctab reloaded", 10);

    // A corrupt table file is refused; the robot keeps running and tapping. It arrives whole
    // (written beside, renamed over, as the page saves): written in place, the robot may read it
    // truncated first and refuse it twice.
    let partial = table.with_extension("ctab.partial");
    std::fs::write(&partial, b"CSBPCTAB but not a table").unwrap();
    std::fs::rename(&partial, &table).unwrap();
    let refused = wait_for(&robot_lines, "colour table alarm", 10);
    assert!(refused.contains("robot1.ctab") && refused.contains("keeping the table in use"), "{refused}");
    from_tap.frame();
    assert!(processes.0[1].try_wait().unwrap().is_none(), "the robot runs on");
    drop(from_tap);

    terminate(&mut processes.0[1]);
    let report: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("robot.json")).unwrap()).unwrap();
    let camera = &report["camera"];
    assert_eq!((camera["table_reloads"].as_u64(), camera["tables_refused"].as_u64()), (Some(1), Some(1)), "{report}");
    assert!(report["camera_tap"]["connections"].as_u64() >= Some(2), "this client and the page: {report}");

    // The robot gone: the page says so and serves on.
    post(port, "/api/calibration/freeze", r#"{"frozen": false}"#);
    let gone = state_when(port, 10, "the page names the gone robot", |s| s["source_error"].is_string());
    assert!(gone["source_error"].as_str().unwrap().contains(&tap), "{gone}");
    // A garbled stream at the address: an error on the page; then a good tap: frames again.
    let listener = TcpListener::bind(&tap).unwrap();
    let before = gone["frame"].as_u64().unwrap();
    let serve = |garbled: bool| {
        let (mut stream, _) = listener.accept().unwrap();
        let mut hello = [0u8; 7];
        stream.read_exact(&mut hello).unwrap();
        let mut welcome = [0u8; 27];
        welcome[..5].copy_from_slice(b"CSBF\x01");
        welcome[7..15].copy_from_slice(&3.1f64.to_le_bytes());
        welcome[15..23].copy_from_slice(&0.4f64.to_le_bytes());
        welcome[23..27].copy_from_slice(&83u32.to_le_bytes());
        stream.write_all(&welcome).unwrap();
        if garbled {
            stream.write_all(&[b'x'; HEADER]).unwrap();
        } else {
            let mut record = b"FRAMYUYV".to_vec();
            for word in [4u32, 2] {
                record.extend_from_slice(&word.to_le_bytes());
            }
            record.extend_from_slice(&[0u8; 24]);
            record.extend_from_slice(&16u32.to_le_bytes());
            record.extend_from_slice(&[128u8; 16]);
            stream.write_all(&record).unwrap();
        }
        stream
    };
    let _garbled = serve(true);
    let garbled = state_when(port, 10, "the garbled stream named", |s| {
        s["source_error"].as_str().is_some_and(|e| e.contains("FRAM"))
    });
    assert_eq!(garbled["frame"].as_u64(), Some(before), "no frame from garbage: {garbled}");
    let _good = serve(false);
    let back = state_when(port, 10, "frames again", |s| s["frame"].as_u64() > Some(before));
    assert_eq!((back["width"].as_u64(), back["source_error"].is_null()), (Some(4), true), "{back}");
    drop(processes);
    std::fs::remove_dir_all(&dir).unwrap();
}
