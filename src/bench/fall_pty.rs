//! `csbp bench fall-pty`: a scripted fall on the emulator's pty → the robot process's `Fallen`,
//! in real time, over the whole real-robot path (foot modules read over the serial line by the
//! real-time loop, the fall detector, the controlled fall, the event to the planning stack).
//!
//! Method: this process starts `csbp servo-emulator --script` with `--falls` falls (prone and
//! supine in turn, each followed 0.1 s later by `stand`, `--spacing` seconds apart, so the robot
//! has stood up before the next) and `csbp robot --serial` on its pty, and reads both processes'
//! stdout in threads that stamp each line when it arrives. One sample: from the emulator's
//! `script: … fall-…` line (printed when the body's feet go light) to the robot's next
//! `body: fallen …` line. Both are written the moment they happen (stdout is line-buffered and
//! flushed), so a sample adds a pipe delivery or two (microseconds) to the true latency.
//!
//! Baseline: the detection time the configuration asks for, `fall.unloaded_time_s` (both feet
//! light this long) + `fall.controlled_fall_s` (the controlled fall before Fallen is reported);
//! the overhead above it is the bus and the loop.

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::time::{Duration, Instant};

use anyhow::Context;

use crate::hw::config::HardwareConfig;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Falls measured.
    #[arg(long, default_value_t = 6)]
    pub falls: u32,
    /// Seconds between falls (a stand-up takes about 10 s).
    #[arg(long, default_value_t = 20.0)]
    pub spacing: f64,
    /// The robot's file.
    #[arg(long, default_value = "configs/two_wings/robot1.toml")]
    pub config: String,
    /// The robot's program: `csbp-robot` (beside this program, as a robot runs it) or `csbp`
    /// (this program's `robot` subcommand, with the whole of `csbp` mapped).
    #[arg(long, value_enum, default_value_t = Program::CsbpRobot)]
    pub program: Program,
}

/// Which program runs the robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Program {
    CsbpRobot,
    Csbp,
}

/// The robot's command: its program and the arguments before the robot's own.
fn robot_command(program: Program) -> anyhow::Result<Command> {
    let exe = std::env::current_exe().context("the path of this program")?;
    Ok(match program {
        Program::Csbp => {
            let mut command = Command::new(exe);
            command.arg("robot");
            command
        }
        Program::CsbpRobot => {
            let robot = exe.with_file_name("csbp-robot");
            anyhow::ensure!(
                robot.is_file(),
                "{} not found (build it: cargo build --release; or measure `csbp robot`: --program csbp)",
                robot.display()
            );
            Command::new(robot)
        }
    })
}

/// Which process a line came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    Emulator,
    Robot,
}

/// Each line of `reader`, stamped when it arrives, to `to`.
fn forward(reader: impl BufRead + Send + 'static, source: Source, to: Sender<(Instant, Source, String)>) {
    std::thread::spawn(move || {
        for line in reader.lines().map_while(Result::ok) {
            if to.send((Instant::now(), source, line)).is_err() {
                break;
            }
        }
    });
}

/// A UDP port the OS assigned, held (shareable, as the robot binds its ports) while the bench
/// runs: the robot's team and GameController ports, no other program can take them meanwhile.
fn held_port() -> anyhow::Result<(std::net::UdpSocket, String)> {
    use socket2::{Domain, Protocol, Socket, Type};
    let socket = Socket::new(Domain::IPV4, Type::DGRAM, Some(Protocol::UDP))?;
    socket.set_reuse_address(true)?;
    socket.set_reuse_port(true)?;
    socket.bind(&std::net::SocketAddr::from((std::net::Ipv4Addr::LOCALHOST, 0)).into())?;
    let socket: std::net::UdpSocket = socket.into();
    let port = socket.local_addr()?.port().to_string();
    Ok((socket, port))
}

/// Kills the child processes when the bench ends, however it ends.
struct Children(Vec<Child>);

impl Drop for Children {
    fn drop(&mut self) {
        for child in &mut self.0 {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

pub fn script(falls: u32, spacing: f64) -> String {
    (0..falls)
        .map(|i| {
            let at = 3.0 + f64::from(i) * spacing;
            let pose = if i % 2 == 0 { "prone" } else { "supine" };
            format!("fall-{pose}@{at},stand@{}", at + 0.1)
        })
        .collect::<Vec<_>>()
        .join(",")
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.falls > 0 && args.spacing >= 5.0, "--falls ≥ 1 and --spacing ≥ 5 s");
    let hardware: HardwareConfig = crate::config::default_layers()?.section("hardware")?;
    let exe = std::env::current_exe().context("the path of this program")?;
    let mut robot_command = robot_command(args.program)?;
    let mut children = Children(Vec::new());
    let (sender, lines) = channel();

    let mut emulator = Command::new(&exe)
        .args(["servo-emulator", "--script", &script(args.falls, args.spacing)])
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .context("cannot start csbp servo-emulator")?;
    let Some(stdout) = emulator.stdout.take() else { anyhow::bail!("no stdout of the emulator") };
    let mut reader = BufReader::new(stdout);
    let mut path = String::new();
    reader.read_line(&mut path).context("reading the emulator's pty path")?;
    let path = path.trim().to_string();
    forward(reader, Source::Emulator, sender.clone());
    children.0.push(emulator);

    let ports = [held_port()?, held_port()?, held_port()?];
    let mut robot = robot_command
        .args(["--config", &args.config, "--serial", &path, "--group-interface", "127.0.0.1"])
        .args(["--team-port", &ports[0].1, "--gc-port", &ports[1].1, "--gc-return-port", &ports[2].1])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .context("cannot start csbp robot")?;
    let Some(stdout) = robot.stdout.take() else { anyhow::bail!("no stdout of the robot") };
    forward(BufReader::new(stdout), Source::Robot, sender);
    children.0.push(robot);

    let samples = collect(&lines, args.falls, args.spacing)?;
    // Read while the robot still runs: after the falls it has done everything a match asks of
    // its memory (the stand-ups, the walk, the bus).
    let robot_peak_kb = children.0.last().and_then(|robot| peak_memory_kb_of(robot.id()));
    drop(children);
    report(samples, &hardware, args.falls);
    let program = match args.program {
        Program::CsbpRobot => "csbp-robot",
        Program::Csbp => "csbp robot",
    };
    println!(
        "robot process ({program}) peak memory (VmHWM): {} kB (baseline: the same line of a base revision, \
         or of --program csbp; 8 MiB when this was first measured)",
        robot_peak_kb.map_or("?".to_string(), |kb| kb.to_string())
    );
    Ok(())
}

/// Peak resident memory (kB) of the process `pid`, from /proc/<pid>/status.
fn peak_memory_kb_of(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Pairs each scripted fall with the robot's next `fallen` line (seconds).
fn collect(lines: &Receiver<(Instant, Source, String)>, falls: u32, spacing: f64) -> anyhow::Result<Vec<f64>> {
    let deadline = Instant::now() + Duration::from_secs_f64(10.0 + f64::from(falls) * spacing);
    let mut samples = Vec::new();
    let mut fell_at: Option<Instant> = None;
    while samples.len() < falls as usize {
        let left = deadline.saturating_duration_since(Instant::now());
        anyhow::ensure!(!left.is_zero(), "only {} of {falls} falls were detected in time", samples.len());
        let Ok((at, source, line)) = lines.recv_timeout(left.min(Duration::from_secs(1))) else { continue };
        match source {
            Source::Emulator if line.starts_with("script:") && line.contains("fall-") => fell_at = Some(at),
            Source::Robot if line.starts_with("body: fallen") => {
                if let Some(start) = fell_at.take() {
                    samples.push((at - start).as_secs_f64());
                }
            }
            _ => {}
        }
    }
    Ok(samples)
}

fn report(mut samples: Vec<f64>, hardware: &HardwareConfig, falls: u32) {
    let each: Vec<String> = samples.iter().map(|s| format!("{:.0}", s * 1000.0)).collect();
    println!("each fall, in script order (ms): {}", each.join(", "));
    samples.sort_by(f64::total_cmp);
    let at = |p: f64| {
        let index = ((samples.len() as f64 - 1.0) * p).round() as usize;
        samples.get(index).copied().unwrap_or(f64::NAN) * 1000.0
    };
    let baseline = (hardware.fall.unloaded_time_s + hardware.fall.controlled_fall_s) * 1000.0;
    println!(
        "fall on the pty → robot's Fallen ({falls} falls): p50 {:.1} ms, p99 {:.1} ms, max {:.1} ms",
        at(0.5),
        at(0.99),
        at(1.0)
    );
    println!(
        "baseline: the configured detection time (unloaded {:.0} ms + controlled fall {:.0} ms) = {baseline:.0} ms; \
         overhead p50 {:.1} ms, p99 {:.1} ms",
        hardware.fall.unloaded_time_s * 1000.0,
        hardware.fall.controlled_fall_s * 1000.0,
        at(0.5) - baseline,
        at(0.99) - baseline
    );
}
