//! One process per robot: `csbp world` plus six `csbp robot` processes, two teams (the 6 + 1
//! processes of a match), on loopback multicast for about 35 s of real time. Every robot must
//! hear exactly its teammates (and drop the other team's packets on the shared group), each team
//! must have had exactly one striker for longer than several in PLAYING as each of its robots
//! sees it, every robot must send the GameController its ALIVE return message, and every process
//! must exit 0 on SIGTERM (the away team's robots: on SIGINT).
//!
//! Behaviour, not throughput: seven real-time processes share the machine's cores with
//! whatever else runs, so no count is required to reach a real-time rate (packets, bus requests,
//! body cycles and return messages must only be there). Ports: see `ports`.
//!
//! Two teams, not one: a team alone on the field has an absent opponent that gets every
//! kick-off after a goal, and for the kick-off rule's 10 s (and longer) nobody may go to the
//! ball — in that wait every robot that raced for the ball stays striker. That made the one-team
//! variant show two strikers most of the time, with the three robots' views in agreement.
//!
//! Slow by nature (real time); a single test.

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::net::UdpSocket;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::ports::{one_multi_process_test_at_a_time, world_link_port, HeldPort};

const CSBP: &str = env!("CARGO_BIN_EXE_csbp");
const PLAY_FOR: Duration = Duration::from_secs(35);

/// Kills the processes still running when the test fails half-way.
struct Processes(Vec<(String, Child)>);

impl Drop for Processes {
    fn drop(&mut self) {
        for (_, child) in &mut self.0 {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

fn terminate_and_wait(name: &str, child: &mut Child, signal: libc::c_int) -> std::process::ExitStatus {
    // SAFETY: kill sends a signal to our own child process.
    unsafe { libc::kill(child.id() as libc::pid_t, signal) };
    let deadline = Instant::now() + Duration::from_secs(20);
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return status;
        }
        assert!(Instant::now() < deadline, "{name} did not exit within 20 s of signal {signal}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Counts the GameController return messages (HL version 2, 8 bytes) arriving on `socket`
/// until `stop`, by (team, player, message).
fn count_returns(socket: UdpSocket, stop: Arc<AtomicBool>) -> BTreeMap<(u8, u8, u8), u64> {
    socket.set_read_timeout(Some(Duration::from_millis(200))).unwrap();
    let mut counts = BTreeMap::new();
    let mut buffer = [0u8; 64];
    while !stop.load(Ordering::Relaxed) {
        if let Ok((8, _)) = socket.recv_from(&mut buffer) {
            if buffer[..5] == *b"RGrt\x02" {
                *counts.entry((buffer[5], buffer[6], buffer[7])).or_insert(0) += 1;
            }
        }
    }
    counts
}

fn read_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}\n{text}", path.display()))
}

#[test]
fn a_team_of_robot_processes_plays_in_the_world_over_loopback() {
    let _machine = one_multi_process_test_at_a_time();
    let dir: PathBuf = std::env::temp_dir().join(format!("csbp-process-match-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let sim = dir.join("sim.toml");
    // Short READY and SET, so PLAYING starts quickly; a robot that walks off the field is back
    // after 2 s (the default 30 s penalty would take a third of the team out of most of a run
    // this short).
    let referee = "[referee]\ninitial_s = 0.5\nready_s = 3.0\nset_s = 0.5\nrobot_out_penalty_s = 2.0\n";
    std::fs::write(&sim, referee).unwrap();
    // Held until the end of the test, after every process is gone.
    let (team_port, gc_port) = (HeldPort::bind(), HeldPort::bind());
    let (team_port, gc_port) = (team_port.port, gc_port.port);
    // The GameController's return channel: the robots answer the address the packets came
    // from (the world, on 127.0.0.1) on this port.
    let returns = UdpSocket::bind("127.0.0.1:0").unwrap();
    let return_port = returns.local_addr().unwrap().port();
    let stop_returns = Arc::new(AtomicBool::new(false));
    let return_counter = {
        let stop = stop_returns.clone();
        std::thread::spawn(move || count_returns(returns, stop))
    };
    let teams = [("wing_supporter", 12u8), ("two_wings", 11u8)];

    let mut world = Command::new(CSBP)
        .args(["world", "--home", "configs/wing_supporter/team.toml", "--away", "configs/two_wings/team.toml"])
        .arg("--config")
        .arg(&sim)
        .args(["--port", "0", "--gc-port", &gc_port.to_string(), "--report"])
        .arg(dir.join("world.json"))
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let stdout = world.stdout.take().unwrap();
    let mut processes = Processes(vec![("world".into(), world)]);
    let mut lines = BufReader::new(stdout).lines();
    let first = lines.next().expect("the world prints a line").unwrap();
    let link_port = world_link_port(&first).unwrap_or_else(|| panic!("no world link address in {first:?}"));
    // Keep reading the world's stdout so it never blocks on a full pipe.
    let summary = std::thread::spawn(move || lines.map_while(Result::ok).collect::<Vec<_>>());

    for (team, _) in teams {
        for number in 1..=3 {
            let child = Command::new(CSBP)
                .args(["robot", "--config", &format!("configs/{team}/robot{number}.toml")])
                .args(["--world", &format!("127.0.0.1:{link_port}"), "--group-interface", "127.0.0.1"])
                .args(["--team-port", &team_port.to_string(), "--gc-port", &gc_port.to_string()])
                .args(["--gc-return-port", &return_port.to_string(), "--report"])
                .arg(dir.join(format!("{team}-robot{number}.json")))
                .spawn()
                .unwrap();
            processes.0.push((format!("{team} robot {number}"), child));
        }
    }

    let started = Instant::now();
    while started.elapsed() < PLAY_FOR {
        for (name, child) in &mut processes.0 {
            assert!(child.try_wait().unwrap().is_none(), "{name} ended before SIGTERM");
        }
        std::thread::sleep(Duration::from_millis(250));
    }
    // Robots first (their walks stop over the link), then the world.
    let mut children = std::mem::take(&mut processes.0);
    for (name, child) in children.iter_mut().rev() {
        let signal = if name.starts_with("two_wings") { libc::SIGINT } else { libc::SIGTERM };
        let status = terminate_and_wait(name, child, signal);
        assert!(status.success(), "{name} exited with {status} after signal {signal}");
    }
    drop(processes);
    let world_lines = summary.join().unwrap();
    stop_returns.store(true, Ordering::Relaxed);
    let returns = return_counter.join().unwrap();
    eprintln!("return messages (team, player, kind) → count: {returns:?}");

    let world = read_json(&dir.join("world.json"));
    eprintln!("world: {world}");
    assert!(world_lines.iter().any(|l| l.starts_with('{')), "the world prints its summary: {world_lines:?}");
    assert!(world["sim_seconds"].as_f64().unwrap() > 0.0, "the world ticked: {world}");
    for robot in world["robots"].as_array().unwrap() {
        assert_eq!(robot["connected"], true, "every robot connected: {world}");
        assert!(robot["bus_requests"].as_u64().unwrap() > 0, "every body was driven over the link: {world}");
    }
    for (team, team_number) in teams {
        for number in 1..=3u64 {
            let name = format!("{team} robot {number}");
            let report = read_json(&dir.join(format!("{team}-robot{number}.json")));
            eprintln!("{name}: {report}");
            let heard: Vec<u64> =
                report["teammates_heard"].as_array().unwrap().iter().filter_map(|v| v.as_u64()).collect();
            let others: Vec<u64> = (1..=3).filter(|&n| n != number).collect();
            assert_eq!(heard, others, "{name} heard its teammates: {report}");
            let packets = &report["team_packets"];
            let accepted = packets["accepted"].as_u64().unwrap();
            // The other team's packets on the same group are dropped and counted, none is taken
            // for forged.
            assert!(accepted > 0, "{name} heard its teammates' packets: {packets}");
            assert!(packets["other_team"].as_u64().unwrap() > 0, "{name} dropped the other team's: {packets}");
            assert_eq!(packets["forged"].as_u64(), Some(0), "{name}: {packets}");
            let playing = report["playing_seconds"].as_f64().unwrap();
            assert!(playing > 0.0, "{name} played: {report}");
            // The team (its own role and its teammates' announced ones, as this robot sees
            // them) had exactly one striker for longer than two or more together. Time without
            // a striker is not compared: a robot its strategy benched (R-EXT-2) is no striker,
            // and how long that lasts depends on how the real-time processes keep up.
            let counts = report["striker_count_seconds"].as_object().unwrap();
            let one_striker = counts.get("1").and_then(|s| s.as_f64()).unwrap_or(0.0);
            let several: f64 = counts
                .iter()
                .filter(|(count, _)| count.parse::<u8>().is_ok_and(|count| count >= 2))
                .filter_map(|(_, seconds)| seconds.as_f64())
                .sum();
            eprintln!("{name}: exactly one striker {one_striker:.1} s of {playing:.1} s, {accepted} packets heard");
            assert!(one_striker > several, "{name}: one striker {one_striker:.1} s, several {several:.1} s: {report}");
            assert!(report["body_cycles"].as_u64().unwrap() > 0, "the real-time thread ran: {report}");
            // ALIVE (message 2) to the controller, counted by the robot and heard here.
            let alive = returns.get(&(team_number, number as u8, 2)).copied().unwrap_or(0);
            let sent = report["game_controller"]["returns_sent"].as_u64().unwrap();
            assert!(alive >= 1 && sent >= alive, "{name}: ALIVE heard {alive}, sent {sent}: {report}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
