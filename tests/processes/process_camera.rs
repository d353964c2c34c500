//! One robot process under `csbp world` in perception mode `rendered`: the world renders the
//! robot's camera and streams the frames (`docs/frame-stream.md`); the robot's own vision makes
//! its percepts from the pixels. One short run (about 16 s of real time, shared by the tests of
//! this file: the processes run in real time, and one run shows all three behaviours) with two
//! faults scheduled in the world:
//!
//! * its camera blind from 3 s to 5 s of the world's time: the stream stalls, the robot raises
//!   its camera alarm and plays on, and picks the frames up again;
//! * a push at 6 s: the robot's engine feels the fall through the foot sensors it reads over
//!   the world link, and its Motion level begins the stand-up.
//!
//! The assertions are on the two processes' reports (the world's counts per robot, the robot's
//! camera, fall and stand-up counts), not on rates.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

use crate::children::Processes;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use crate::ports::{one_multi_process_test_at_a_time, world_link_port, HeldPort};

const CSBP: &str = env!("CARGO_BIN_EXE_csbp");
// The push at 6 s, the fall, the robot lying still and StandUp starting take up to ~6 s under
// load (12 s was once too short: the fall felt, the stand-up not yet begun); 16 s leaves margin.
const PLAY_FOR: Duration = Duration::from_secs(16);

fn terminate(child: &mut Child) -> std::process::ExitStatus {
    // SAFETY: kill sends a signal to our own child process.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) };
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        assert!(Instant::now() < deadline, "a process did not exit within 20 s of SIGTERM");
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn read_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}\n{text}", path.display()))
}

/// What the run left: the world's summary and the robot's report.
struct Outcome {
    world: serde_json::Value,
    robot: serde_json::Value,
}

fn run() -> Outcome {
    let _machine = one_multi_process_test_at_a_time();
    let dir: PathBuf = std::env::temp_dir().join(format!("csbp-process-camera-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The wing_supporter team with its robot 1 alone (the world waits for every robot it has).
    let team = std::fs::read_to_string("configs/wing_supporter/team.toml").unwrap();
    std::fs::write(dir.join("team.toml"), team.replace("robots = [1, 2, 3]", "robots = [1]")).unwrap();
    std::fs::copy("configs/wing_supporter/robot1.toml", dir.join("robot1.toml")).unwrap();
    let sim = dir.join("sim.toml");
    let settings = "[perception]\nmode = \"rendered\"\n\
        [referee]\ninitial_s = 0.5\nready_s = 2.0\nset_s = 0.5\n\
        [physics]\nlanding_prone = 1.0\nlanding_supine = 0.0\nlanding_side = 0.0\nstand_up_success_probability = 1.0\n";
    std::fs::write(&sim, settings).unwrap();
    let process = dir.join("process.toml");
    std::fs::write(&process, "[process]\nframe_stall_timeout_ms = 400.0\n").unwrap();
    let (team_port, gc_port, return_port) = (HeldPort::bind(), HeldPort::bind(), HeldPort::bind());

    let mut world = Command::new(CSBP)
        .args(["world", "--home"])
        .arg(dir.join("team.toml"))
        .arg("--config")
        .arg(&sim)
        .arg("--process-config")
        .arg(&process)
        .args(["--port", "0", "--gc-port", &gc_port.port.to_string()])
        .args(["--fault", "blind:red:1@3-5", "--fault", "push:red:1@6"])
        .arg("--report")
        .arg(dir.join("world.json"))
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let stdout = world.stdout.take().unwrap();
    let mut processes = Processes(vec![world]);
    let mut lines = BufReader::new(stdout).lines();
    let first = lines.next().expect("the world prints a line").unwrap();
    assert!(first.contains("camera frames on tcp://"), "the world serves frames: {first}");
    let link_port = world_link_port(&first).unwrap_or_else(|| panic!("no world link address in {first:?}"));
    let _drain = std::thread::spawn(move || lines.map_while(Result::ok).count());

    let robot = Command::new(CSBP)
        .args(["robot", "--config"])
        .arg(dir.join("robot1.toml"))
        .args(["--world", &format!("127.0.0.1:{link_port}"), "--group-interface", "127.0.0.1"])
        .args(["--team-port", &team_port.port.to_string(), "--gc-port", &gc_port.port.to_string()])
        .args(["--gc-return-port", &return_port.port.to_string()])
        .arg("--process-config")
        .arg(&process)
        .arg("--report")
        .arg(dir.join("robot.json"))
        .spawn()
        .unwrap();
    processes.0.push(robot);
    let started = Instant::now();
    while started.elapsed() < PLAY_FOR {
        for child in &mut processes.0 {
            assert!(child.try_wait().unwrap().is_none(), "a process ended before SIGTERM");
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    let mut children = std::mem::take(&mut processes.0);
    for child in children.iter_mut().rev() {
        let status = terminate(child);
        assert!(status.success(), "exit {status} after SIGTERM");
    }
    let outcome = Outcome { world: read_json(&dir.join("world.json")), robot: read_json(&dir.join("robot.json")) };
    eprintln!("world: {}\nrobot: {}", outcome.world, outcome.robot);
    std::fs::remove_dir_all(&dir).unwrap();
    outcome
}

fn outcome() -> &'static Outcome {
    static OUTCOME: OnceLock<Outcome> = OnceLock::new();
    OUTCOME.get_or_init(run)
}

#[test]
fn a_robot_process_in_rendered_mode_sees_the_ball_from_the_pixels_it_is_sent() {
    let Outcome { world, robot } = outcome();
    let frames = &world["robots"][0]["frames"];
    assert!(frames["sent"].as_u64().unwrap() > 10, "the world streamed frames: {world}");
    let camera = &robot["camera"];
    assert!(camera["frames"].as_u64().unwrap() > 10, "the robot received frames: {robot}");
    // Every percept came from its own vision on those frames.
    assert!(camera["percepts"].as_u64().unwrap() > 10, "its vision made percepts: {robot}");
    assert!(camera["ball_sightings"].as_u64().unwrap() > 0, "its vision saw the ball: {robot}");
}

#[test]
fn a_robot_process_whose_frames_stop_raises_the_camera_alarm_and_picks_the_frames_up_again() {
    let Outcome { robot, .. } = outcome();
    let camera = &robot["camera"];
    assert!(camera["alarms"].as_u64().unwrap() >= 1, "the blind camera raised the alarm: {robot}");
    assert!(camera["resumed"].as_u64().unwrap() >= 1, "the frames came back: {robot}");
    assert!(camera["errors"].as_u64().unwrap() >= 1, "the stall was an error: {robot}");
}

#[test]
fn a_robot_process_pushed_in_the_world_feels_its_fall_and_begins_the_stand_up() {
    let Outcome { robot, .. } = outcome();
    assert!(robot["falls_detected"].as_u64().unwrap() >= 1, "the fall was felt through the link: {robot}");
    assert!(robot["stand_ups_started"].as_u64().unwrap() >= 1, "the stand-up began: {robot}");
}
