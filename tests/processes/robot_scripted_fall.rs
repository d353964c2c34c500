//! The whole real-robot path on a pty: `csbp servo-emulator --script …` plays a body that falls
//! and lies on its front, then on its back; `csbp robot --serial` (its team network and
//! GameController link up on loopback) must sense each fall through the foot modules on the
//! bus, tell prone from supine by the arm test (the floor blocks a prone robot's shoulders),
//! play the matching stand-up motion, and be confirmed standing by its feet. The assertions are
//! on what the two processes print, in order; the deadline only ends a hung test. The fall on
//! the back is played by `csbp-robot`, the program a robot runs, the other by `csbp robot`.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::{Duration, Instant};

use crate::emulator_process::EmulatorProcess;
use crate::ports::HeldPort;

/// Ends a hung test (a stand-up attempt takes about 10 s of real time).
const DEADLINE: Duration = Duration::from_secs(120);

/// A robot process on the emulator's line, its stdout read line by line.
struct RobotProcess {
    child: Child,
    lines: Receiver<(Instant, String)>,
    _ports: [HeldPort; 3],
}

impl RobotProcess {
    /// `csbp robot` on the emulator's line.
    fn start(emulator: &EmulatorProcess) -> RobotProcess {
        let mut command = Command::new(env!("CARGO_BIN_EXE_csbp"));
        command.arg("robot");
        RobotProcess::start_as(command, emulator)
    }

    /// The robot's own program, `csbp-robot`, on the emulator's line.
    fn start_program(emulator: &EmulatorProcess) -> RobotProcess {
        RobotProcess::start_as(Command::new(env!("CARGO_BIN_EXE_csbp-robot")), emulator)
    }

    fn start_as(mut command: Command, emulator: &EmulatorProcess) -> RobotProcess {
        let ports = [HeldPort::bind(), HeldPort::bind(), HeldPort::bind()];
        let mut child = command
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(["--config", "configs/two_wings/robot1.toml", "--serial", &emulator.path])
            .args(["--group-interface", "127.0.0.1", "--team-port", &ports[0].port.to_string()])
            .args(["--gc-port", &ports[1].port.to_string(), "--gc-return-port", &ports[2].port.to_string()])
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("start csbp robot");
        let stdout = child.stdout.take().expect("the robot's stdout");
        let (sender, lines) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if sender.send((Instant::now(), line)).is_err() {
                    break;
                }
            }
        });
        RobotProcess { child, lines, _ports: ports }
    }
}

impl Drop for RobotProcess {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Both processes' lines, merged in the order they were read.
struct Console {
    seen: Vec<String>,
}

impl Console {
    /// Waits for a line of `source` containing `text`; every line read is kept for the message.
    fn expect(&mut self, source: &Receiver<(Instant, String)>, other: &Receiver<(Instant, String)>, text: &str) {
        let deadline = Instant::now() + DEADLINE;
        while Instant::now() < deadline {
            while let Ok((_, line)) = other.try_recv() {
                self.seen.push(line);
            }
            if let Ok((_, line)) = source.recv_timeout(Duration::from_millis(50)) {
                let found = line.contains(text);
                self.seen.push(line);
                if found {
                    return;
                }
            }
        }
        panic!("no line with {text:?}; seen:\n{}", self.seen.join("\n"));
    }
}

#[test]
fn a_robot_on_a_scripted_body_senses_its_falls_and_stands_up_with_the_matching_motion() {
    // A prone fall the body may stand up from at once, then, once standing, a fall on its back.
    let emulator = EmulatorProcess::start_with(&["--profile", "2009", "--script", "fall-prone@3,stand@3.1"]);
    let robot = RobotProcess::start(&emulator);
    let mut console = Console { seen: Vec::new() };
    let (body, me) = (&emulator.lines, &robot.lines);

    console.expect(me, body, "self-check");
    console.expect(body, me, "script:");
    console.expect(me, body, "body: fallen Prone");
    console.expect(me, body, "body: arm test: left blocked, right blocked");
    console.expect(me, body, "body: playing stand_up_from_prone");
    console.expect(body, me, "stood up (stand_up_from_prone)");
    console.expect(me, body, "body: standing");
    assert!(!console.seen.iter().any(|line| line.contains("stand_up_from_supine")), "{:?}", console.seen);
}

#[test]
fn a_robot_on_its_back_tests_its_arms_free_and_stands_up_from_supine() {
    let emulator = EmulatorProcess::start_with(&["--profile", "2009", "--script", "fall-supine@3,stand@3.1"]);
    let robot = RobotProcess::start_program(&emulator);
    let mut console = Console { seen: Vec::new() };
    let (body, me) = (&emulator.lines, &robot.lines);

    console.expect(body, me, "script:");
    console.expect(me, body, "body: fallen");
    console.expect(me, body, "body: arm test: left reached, right reached");
    console.expect(me, body, "body: playing stand_up_from_supine");
    console.expect(body, me, "stood up (stand_up_from_supine)");
    console.expect(me, body, "body: standing");
    assert!(!console.seen.iter().any(|line| line.contains("stand_up_from_prone")), "{:?}", console.seen);
}
