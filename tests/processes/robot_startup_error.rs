//! A robot process whose start-up fails after its first actors have started (here: the
//! GameController port is taken) stops with that one clear error: no actix "no reactor
//! running" panic after it, and a failing exit code.

use std::io::{BufRead, BufReader};
use std::net::UdpSocket;
use std::path::Path;
use std::process::{Command, Stdio};

#[test]
fn a_taken_game_controller_port_stops_the_robot_with_one_clear_error_and_no_panic() {
    // An emulated servo chain on a pty: the robot's body starts for real.
    let mut emulator = Command::new(env!("CARGO_BIN_EXE_csbp"))
        .args(["servo-emulator", "--profile", "2009"])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("start the servo emulator");
    let mut pty = String::new();
    BufReader::new(emulator.stdout.take().expect("emulator stdout")).read_line(&mut pty).expect("pty path");
    // A port the OS gave this test and that it keeps: the robot cannot bind it.
    let taken = UdpSocket::bind("0.0.0.0:0").expect("bind a port");
    let port = taken.local_addr().expect("its address").port();
    let folder = std::env::temp_dir().join(format!("csbp-startup-error-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(&folder).expect("temp folder");
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/two_wings");
    std::fs::copy(shipped.join("team.toml"), folder.join("team.toml")).expect("team file");
    let robot = std::fs::read_to_string(shipped.join("robot1.toml")).expect("robot file");
    std::fs::write(folder.join("robot1.toml"), format!("{robot}\n[network.gamecontroller]\nport = {port}\n"))
        .expect("robot file");

    let output = Command::new(env!("CARGO_BIN_EXE_csbp"))
        .args(["robot", "--config"])
        .arg(folder.join("robot1.toml"))
        .args(["--serial", pty.trim()])
        .stdin(Stdio::null())
        .output()
        .expect("run the robot");
    let _ = emulator.kill();
    let _ = emulator.wait();
    drop(taken);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success(), "the start-up failed: {stderr}");
    assert!(stderr.contains(&format!("cannot open the GameController socket on port {port}")), "{stderr}");
    assert!(!stderr.contains("panicked"), "no panic after the error: {stderr}");
}
