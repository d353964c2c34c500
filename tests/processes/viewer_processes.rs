//! The live viewer on the one-process-per-robot match: `csbp world --viewer` serves ground
//! truth plus what it hears of the robots' team packets, with the controls of a real-time world
//! (kill, revive, push; no pause); `csbp robot --viewer` serves that robot's own view, whose
//! strategy switch reaches its strategy level. Both pages are fetched and their WebSocket
//! frames decoded. Ports: see `ports`.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};

use crate::children::Processes;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use csbp::viewer::encoding::{FrameDecoder, WireFrame};
use csbp::viewer::frame::ViewOf;

use crate::browser::http::request;
use crate::browser::websocket::Socket;
use crate::ports::{one_multi_process_test_at_a_time, world_link_port, HeldPort};

const CSBP: &str = env!("CARGO_BIN_EXE_csbp");
/// configs/wing_supporter/team.toml
const TEAM: u8 = 12;

/// What a process printed before its viewer's address.
struct Started {
    viewer_port: u16,
    /// The world link's port, when the process is `csbp world` (its first line).
    link_port: Option<u16>,
}

/// Starts `csbp <args>` and waits for its `viewer: <url>` line.
fn spawn(processes: &mut Processes, args: &[String]) -> Started {
    let mut child =
        Command::new(CSBP).args(args).stdout(Stdio::piped()).spawn().unwrap_or_else(|e| panic!("csbp {args:?}: {e}"));
    let stdout = child.stdout.take().unwrap_or_else(|| panic!("no stdout"));
    processes.0.push(child);
    let (lines_tx, lines_rx) = mpsc::channel();
    // Keep reading, so the process never blocks on a full pipe.
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            let _ = lines_tx.send(line);
        }
    });
    let mut link_port = None;
    loop {
        let line = lines_rx.recv_timeout(Duration::from_secs(20)).unwrap_or_else(|e| panic!("csbp {args:?}: {e}"));
        link_port = link_port.or(world_link_port(&line));
        if let Some(url) = line.strip_prefix("viewer: http://127.0.0.1:") {
            let viewer_port = url.trim_end_matches('/').parse().unwrap_or_else(|e| panic!("{line}: {e}"));
            return Started { viewer_port, link_port };
        }
    }
}

/// The hello and a decoder that has read the name table.
fn open(port: u16) -> (Socket, serde_json::Value, FrameDecoder) {
    let mut socket = Socket::connect(port).unwrap_or_else(|e| panic!("{e}"));
    let (opcode, hello) = socket.read().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(opcode, 1, "the hello is text");
    let hello: serde_json::Value = serde_json::from_slice(&hello).unwrap_or_default();
    let mut decoder = FrameDecoder::new();
    let (_, names) = socket.read().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(decoder.decode(&names).ok(), Some(None), "the name table comes first");
    (socket, hello, decoder)
}

/// Reads frames until `done` holds (or panics after `within`).
fn until(
    socket: &mut Socket,
    decoder: &mut FrameDecoder,
    within: Duration,
    what: &str,
    done: impl Fn(&WireFrame) -> bool,
) -> WireFrame {
    let deadline = Instant::now() + within;
    let mut last = None;
    while Instant::now() < deadline {
        let (opcode, bytes) = socket.read().unwrap_or_else(|e| panic!("{what}: {e}"));
        if opcode != 2 {
            continue;
        }
        let frame = decoder.decode(&bytes).unwrap_or_else(|e| panic!("{what}: {e}"));
        if let Some(frame) = frame {
            if done(&frame) {
                return frame;
            }
            last = Some(frame);
        }
    }
    panic!("{what}: not within {within:?}; last frame {last:?}")
}

fn terminate(child: &mut Child) -> std::process::ExitStatus {
    // SAFETY: kill sends SIGTERM to our own child process.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) };
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        if let Ok(Some(status)) = child.try_wait() {
            return status;
        }
        assert!(Instant::now() < deadline, "no exit within 20 s of SIGTERM");
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn world_and_robot_processes_serve_their_views() {
    let _machine = one_multi_process_test_at_a_time();
    let dir = std::env::temp_dir().join(format!("csbp-viewer-processes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let sim = dir.join("sim.toml");
    std::fs::write(&sim, "[referee]\ninitial_s = 0.5\nready_s = 3.0\nset_s = 0.5\n").unwrap_or_else(|e| panic!("{e}"));
    // One robot of three comes: the world starts without the others after half a second.
    let process = dir.join("process.toml");
    std::fs::write(&process, "[process]\nwait_for_robots_s = 0.5\n").unwrap_or_else(|e| panic!("{e}"));
    // Held until the end of the test, after every process is gone. Nobody answers on the
    // return port; holding it keeps the robot's return messages from reaching another program.
    let (team_port, gc, gc_return) = (HeldPort::bind(), HeldPort::bind(), HeldPort::bind());
    let (team_port, gc, gc_return) = (team_port.port, gc.port, gc_return.port);
    let s = |x: &dyn std::fmt::Display| x.to_string();
    let mut processes = Processes(Vec::new());

    let world_args: Vec<String> = vec![
        s(&"world"),
        s(&"--home"),
        s(&"configs/wing_supporter/team.toml"),
        s(&"--config"),
        s(&sim.display()),
        s(&"--process-config"),
        s(&process.display()),
        s(&"--port"),
        s(&0),
        s(&"--gc-port"),
        s(&gc),
        s(&"--viewer"),
        s(&"--viewer-port"),
        s(&0),
        s(&"--team-port"),
        s(&team_port),
        s(&"--group-interface"),
        s(&"127.0.0.1"),
    ];
    let world = spawn(&mut processes, &world_args);
    let (world_port, link) = (world.viewer_port, world.link_port);
    let link = link.unwrap_or_else(|| panic!("the world printed no link address before its viewer's"));
    let robot_args: Vec<String> = vec![
        s(&"robot"),
        s(&"--config"),
        s(&"configs/wing_supporter/robot1.toml"),
        s(&"--world"),
        format!("127.0.0.1:{link}"),
        s(&"--group-interface"),
        s(&"127.0.0.1"),
        s(&"--team-port"),
        s(&team_port),
        s(&"--gc-port"),
        s(&gc),
        s(&"--gc-return-port"),
        s(&gc_return),
        s(&"--viewer"),
        s(&"--viewer-port"),
        s(&0),
    ];
    let robot_port = spawn(&mut processes, &robot_args).viewer_port;

    // The same page from both.
    for port in [world_port, robot_port] {
        let (status, page) = request("GET", port, "/", None).unwrap_or_else(|e| panic!("{e}"));
        assert!(status == 200 && page.contains("<canvas id=\"field\""), "{status}");
        let (status, script) = request("GET", port, "/viewer.js", None).unwrap_or_else(|e| panic!("{e}"));
        assert!(status == 200 && script.contains("version !== 3"));
    }

    // The world: ground truth in real time, the robot's ids as heard from its team packets.
    let (mut world, hello, mut world_decoder) = open(world_port);
    assert_eq!(hello["mode"], "world");
    let controls = &hello["controls"];
    assert_eq!((&controls["speed"], &controls["strategy"]), (&serde_json::json!(false), &serde_json::json!(false)));
    assert_eq!((&controls["kill_revive"], &controls["push"]), (&serde_json::json!(true), &serde_json::json!(true)));
    let frame = until(&mut world, &mut world_decoder, Duration::from_secs(15), "world hears robot 1", |f| {
        f.time_ms > 0 && f.robots.iter().any(|r| r.id == 1 && r.strategy.is_some())
    });
    assert_eq!(frame.view, None, "ground truth");
    assert_eq!(frame.robots.len(), 3, "the configured team, on the field or not");
    let half_length = hello["field"]["length"].as_f64().unwrap_or(0.0) / 2.0 + 1.0;
    let half_width = hello["field"]["width"].as_f64().unwrap_or(0.0) / 2.0 + 1.0;
    for robot in &frame.robots {
        assert_eq!(robot.team, TEAM);
        assert!(robot.x.abs() < half_length && robot.y.abs() < half_width, "{robot:?}");
        assert!(robot.camera.fov > 0.5, "the camera's field of view is sent: {robot:?}");
    }
    assert!(frame.robots.iter().any(|r| r.x != 0.0 || r.y != 0.0), "robots stand at their start poses");
    let later = until(&mut world, &mut world_decoder, Duration::from_secs(5), "the world clock runs", |f| {
        f.time_ms >= frame.time_ms + 300
    });
    assert!(later.time_ms > frame.time_ms);
    world
        .send_text(r#"{"PushRobot":{"team":12,"robot":2,"direction":1.57,"speed":1.5}}"#)
        .unwrap_or_else(|e| panic!("{e}"));

    // The robot: its own view, and the operator's strategy switch.
    let (mut robot, hello, mut decoder) = open(robot_port);
    assert_eq!(hello["mode"], "robot");
    assert_eq!(
        (&hello["controls"]["strategy"], &hello["controls"]["push"]),
        (&serde_json::json!(true), &serde_json::json!(false))
    );
    let own = until(&mut robot, &mut decoder, Duration::from_secs(10), "robot's strategy runs", |f| {
        f.robots.first().is_some_and(|r| r.strategy.as_deref() == Some("StrikerWingSupporter"))
    });
    assert_eq!(own.view, Some(ViewOf { team: TEAM, robot: 1 }));
    assert_eq!((own.robots[0].team, own.robots[0].id), (TEAM, 1), "itself first");
    assert_eq!(own.teams.len(), 1);
    // Its belief of its pose, turned into the absolute frame, is where the world has it.
    let believed = until(&mut robot, &mut decoder, Duration::from_secs(10), "robot localised", |f| {
        f.robots.first().is_some_and(|r| r.x != 0.0 || r.y != 0.0)
    });
    let truth = until(&mut world, &mut world_decoder, Duration::from_secs(5), "world frame", |_| true);
    let (me, true_me) = (&believed.robots[0], truth.robots.iter().find(|r| r.id == 1));
    let true_me = true_me.unwrap_or_else(|| panic!("no robot 1 in {truth:?}"));
    let off = (me.x - true_me.x).hypot(me.y - true_me.y);
    assert!(off < 0.6, "believed {me:?} vs true {true_me:?}: {off:.2} m apart");
    robot.send_text(r#"{"SwitchStrategy":{"team":12,"strategy":"Static"}}"#).unwrap_or_else(|e| panic!("{e}"));
    let switched =
        until(&mut robot, &mut decoder, Duration::from_secs(10), "the switch reaches the strategy level", |f| {
            f.robots.first().is_some_and(|r| r.strategy.as_deref() == Some("Static"))
        });
    assert_eq!(switched.teams[0].strategy.as_deref(), Some("Static"));

    // The world took the push (the fault is the world's; whether it falls is its draw).
    let (_, stats) = request("GET", world_port, "/api/stats", None).unwrap_or_else(|e| panic!("{e}"));
    let stats: serde_json::Value = serde_json::from_str(&stats).unwrap_or_default();
    assert_eq!(stats["commands_received"], 1, "{stats}");

    let mut children = std::mem::take(&mut processes.0);
    for child in children.iter_mut().rev() {
        let status = terminate(child);
        assert!(status.success(), "exit {status} after SIGTERM");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
