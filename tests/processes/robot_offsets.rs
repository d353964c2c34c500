//! R-MOT-2 and R-MOT-6 on the real-robot path: `csbp robot --serial` on `csbp servo-emulator`'s
//! pty. The robot's first motion is the idle motion; with an offset file named in its
//! configuration (`[hardware] offsets`) the goal positions it writes are the same robot's
//! without offsets plus each servo's offset; a missing offset file or an unknown servo in it
//! stops the start with an error naming the file, the servo and the key.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::emulator_process::EmulatorProcess;
use crate::ports::HeldPort;

const DEADLINE: Duration = Duration::from_secs(60);

fn repository() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The emulator is a process on a pty, not a servo on a 1 Mbps line: on a loaded machine it
/// can be descheduled for longer than a real servo's 3 ms answer window, and the start's
/// self-check then finds leg servos "missing" (seen once in a CI run with two tournaments
/// beside it). The tests here are about offsets and the first motion, so the robot waits longer.
const EMULATOR_BUS: &str = "[hardware.servo_bus]\nresponse_timeout_us = 50000";

/// A team folder in a temporary directory: two_wings' team file and a robot 1 whose own file
/// adds `extra` (TOML) and the emulator's answer window.
fn team_with(name: &str, extra: &str) -> PathBuf {
    let folder = scratch(name);
    std::fs::copy(repository().join("configs/two_wings/team.toml"), folder.join("team.toml")).unwrap();
    let robot = std::fs::read_to_string(repository().join("configs/two_wings/robot1.toml")).unwrap();
    std::fs::write(folder.join("robot1.toml"), format!("{robot}\n{extra}\n{EMULATOR_BUS}\n")).unwrap();
    folder
}

/// An empty folder of this test process.
fn scratch(name: &str) -> PathBuf {
    let folder = std::env::temp_dir().join(format!("csbp-offsets-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(&folder).unwrap();
    folder
}

fn robot_command(config: &Path, serial: &str, ports: &[HeldPort; 3]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_csbp"));
    command
        .current_dir(repository())
        .args(["robot", "--config"])
        .arg(config)
        .args(["--serial", serial])
        .args(["--group-interface", "127.0.0.1", "--team-port", &ports[0].port.to_string()])
        .args(["--gc-port", &ports[1].port.to_string(), "--gc-return-port", &ports[2].port.to_string()])
        .stdin(Stdio::null());
    command
}

/// Runs the robot on a fresh emulator until it has finished its first motion; returns the
/// motions it played (in order) and the servos' last goal positions by id.
fn first_motion_and_goals(config: &Path) -> (Vec<String>, BTreeMap<u8, i32>) {
    let mut emulator = EmulatorProcess::start_with(&["--profile", "2009", "--print-goals"]);
    let ports = [HeldPort::bind(), HeldPort::bind(), HeldPort::bind()];
    let mut child = robot_command(config, &emulator.path, &ports).stdout(Stdio::piped()).spawn().unwrap();
    let stdout = child.stdout.take().unwrap();
    let (sender, lines) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        use std::io::BufRead;
        for line in std::io::BufReader::new(stdout).lines().map_while(Result::ok) {
            if sender.send(line).is_err() {
                break;
            }
        }
    });
    let deadline = Instant::now() + DEADLINE;
    let mut played = Vec::new();
    let mut finished = false;
    while !finished && Instant::now() < deadline {
        if let Ok(line) = lines.recv_timeout(Duration::from_millis(50)) {
            if let Some(motion) = line.strip_prefix("body: playing ") {
                played.push(motion.trim().to_string());
            }
            finished = line.starts_with("body: finished");
        }
    }
    // The goals stay where the first motion left them while the robot stands in INITIAL.
    std::thread::sleep(Duration::from_millis(300));
    let _ = child.kill();
    let _ = child.wait();
    assert!(finished, "the robot finished no motion; played {played:?}");
    let emulator_lines = std::mem::replace(&mut emulator.lines, std::sync::mpsc::channel().1);
    emulator.stop();
    let goals = emulator_lines
        .iter()
        .map(|(_, line)| line)
        .find_map(|line| line.strip_prefix("goals: ").map(str::to_string))
        .unwrap_or_else(|| panic!("the emulator printed no goals"));
    let goals = goals
        .split_whitespace()
        .filter_map(|pair| pair.split_once('='))
        .map(|(id, position)| (id.parse().unwrap(), position.parse().unwrap()))
        .collect();
    (played, goals)
}

/// Servo ids by name in the 2009 body profile.
fn ids_by_name() -> BTreeMap<String, u8> {
    let profile = csbp::hw::servo::BodyProfile::shipped(csbp::vocabulary::robot::Generation::Gen2009).unwrap();
    profile.servo.iter().map(|spec| (spec.name.clone(), spec.id)).collect()
}

#[test]
fn the_first_motion_is_idle_and_the_offsets_are_added_to_every_goal_position() {
    let offsets_file = repository().join("configs/offsets/example_2009.toml");
    let plain = team_with("plain", "");
    let calibrated =
        team_with("calibrated", &format!("[hardware]\noffsets = {:?}", offsets_file.display().to_string()));
    let (played, without) = first_motion_and_goals(&plain.join("robot1.toml"));
    assert_eq!(played.first().map(String::as_str), Some("idle"), "R-MOT-6: the idle motion first: {played:?}");
    let (played, with) = first_motion_and_goals(&calibrated.join("robot1.toml"));
    assert_eq!(played.first().map(String::as_str), Some("idle"), "{played:?}");

    // The shipped example's offsets, degrees by servo name.
    let text = std::fs::read_to_string(&offsets_file).unwrap();
    let table: toml::Table = text.parse().unwrap();
    let degrees: BTreeMap<String, f64> = table["offsets_deg"]
        .as_table()
        .unwrap()
        .iter()
        .map(|(name, value)| (name.clone(), value.as_float().unwrap()))
        .collect();
    let ids = ids_by_name();
    // AX-12 / RX-28 / RX-64: 300° over 1024 position units.
    let units_per_degree = 1024.0 / 300.0;
    let mut compared = 0;
    for (name, &id) in &ids {
        // The head follows what the robot looks at, not only its posture.
        if name.starts_with("head_") {
            continue;
        }
        let difference = f64::from(with[&id] - without[&id]);
        let expected = degrees.get(name).copied().unwrap_or(0.0) * units_per_degree;
        assert!(
            (difference.abs() - expected.abs()).abs() <= 1.0,
            "{name} (id {id}): goal {} with offsets, {} without: expected a difference of {expected:.1} units",
            with[&id],
            without[&id]
        );
        compared += usize::from(expected != 0.0);
    }
    assert!(compared >= 6, "the example's offsets were compared ({compared} servos)");
}

fn start_error(name: &str, extra: &str) -> String {
    let team = team_with(name, extra);
    let ports = [HeldPort::bind(), HeldPort::bind(), HeldPort::bind()];
    let output = robot_command(&team.join("robot1.toml"), "/dev/null", &ports).output().unwrap();
    assert!(!output.status.success());
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn a_missing_offset_file_or_an_unknown_servo_stops_the_start_naming_file_servo_and_key() {
    let error = start_error("missing", "[hardware]\noffsets = \"configs/offsets/no_such_robot.toml\"");
    assert!(error.contains("hardware.offsets"), "{error}");
    assert!(error.contains("no_such_robot.toml"), "{error}");
    assert!(error.contains("robot1.toml"), "the robot file that names it: {error}");

    let bad = scratch("bad").join("bad_offsets.toml");
    std::fs::write(&bad, "robot = \"blue 9\"\n[offsets_deg]\nleft_tail = 2.0\n").unwrap();
    let error = start_error("unknown", &format!("[hardware]\noffsets = {:?}", bad.display().to_string()));
    assert!(error.contains("hardware.offsets"), "{error}");
    assert!(error.contains("bad_offsets.toml") && error.contains("left_tail"), "{error}");
}
