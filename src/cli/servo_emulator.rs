//! `csbp servo-emulator`: serves an emulated servo chain of a body profile on a serial line —
//! a pseudo-terminal it creates (its path printed on stdout, one line) or a given device —
//! until SIGINT / SIGTERM. The chain advances by wall-clock time (a tool, not a simulation).
//! `--without` silences devices (to test a robot's self-check), `--script` drives a scripted
//! body ([`crate::sim::scripted_body`]; docs/servo-emulator.md): what happens to it is printed
//! on stdout after the path, one line each (`script: …`, `body: …`); `--print-goals` prints the
//! servos' last goal positions when it stops.

use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use anyhow::Context;

use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::emulated_servo::FaultMode;
use crate::hw::bus::pty::Pty;
use crate::hw::config::HardwareConfig;
use crate::hw::motion::{BodyLayout, MotionLibrary};
use crate::hw::servo::BodyProfile;
use crate::process_per_robot::shutdown::ShutdownSignals;
use crate::sim::scripted_body::script::BodyScript;
use crate::sim::scripted_body::{Happening, ScriptedBody};
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Body profile: 2009 (21 servos, two foot pressure modules), 2010 (the 2009 body with an IMU)
    /// or 2008 (18 servos).
    #[arg(long, default_value_t = 2009, value_parser = parse_generation_year)]
    pub profile: u16,
    /// A body profile file instead of the shipped one.
    #[arg(long)]
    pub body: Option<PathBuf>,
    /// Serve on this serial device instead of a new pseudo-terminal.
    #[arg(long)]
    pub device: Option<String>,
    /// Baud rate on a device (default: `hardware.baud_rate`).
    #[arg(long)]
    pub baud: Option<u32>,
    /// Devices that do not answer (cable off), e.g. `--without 7,112`: any id of the body's
    /// servos or sensor devices.
    #[arg(long, value_delimiter = ',')]
    pub without: Vec<u8>,
    /// A scripted body: events at seconds after the robot's first bytes on the line, e.g.
    /// `fall-prone@5,stand@12`. Events: fall-prone, fall-supine, fall-side (the feet unloaded,
    /// the body tilted a quarter turn; the floor holds both arms when prone, the lower right one
    /// on the side, and a body on its side rolls onto its back after 1.5 s); stand (from then on
    /// the body stands up when the robot plays the stand-up motion matching its pose — from
    /// prone for prone, from supine otherwise — and stays down after any other); push (0.3 s
    /// leaning 0.3 rad forwards on the toes, no fall). A fall needs a standing body, stand a
    /// lying one; times never decrease.
    #[arg(long, value_parser = parse_script)]
    pub script: Option<BodyScript>,
    /// On stopping, print every servo's last goal position on stdout (`goals: ID=POSITION …`),
    /// what the robot last wrote (e.g. to check its offsets).
    #[arg(long)]
    pub print_goals: bool,
}

fn parse_script(text: &str) -> Result<BodyScript, String> {
    BodyScript::parse(text).map_err(|e| e.to_string())
}

fn parse_generation_year(text: &str) -> Result<u16, String> {
    let year: u16 = text.parse().map_err(|_| format!("{text:?} is not a year (2008, 2009 or 2010)"))?;
    Generation::try_from(year)?;
    Ok(year)
}

static STOP: AtomicBool = AtomicBool::new(false);

/// SIGINT / SIGTERM set [`STOP`]: the same [`ShutdownSignals`] as the robot and world processes
/// (one signal mechanism in the whole program), on a small runtime thread beside the serving
/// loop, which stays synchronous.
fn install_signal_handlers() -> anyhow::Result<()> {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .context("cannot start the signal thread's runtime")?;
    let mut signals =
        runtime.block_on(async { ShutdownSignals::install() }).context("cannot install the SIGINT/SIGTERM handlers")?;
    std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            runtime.block_on(signals.wait());
            STOP.store(true, Ordering::SeqCst);
        })
        .context("cannot start the signal thread")?;
    Ok(())
}

/// A line the emulator serves on.
enum Line {
    Pty(Pty),
    Device(Box<dyn serialport::SerialPort>),
}

impl Line {
    fn read_timeout(&mut self, buffer: &mut [u8], timeout: Duration) -> std::io::Result<usize> {
        match self {
            Line::Pty(pty) => pty.read_timeout(buffer, timeout),
            Line::Device(port) => {
                port.set_timeout(timeout).map_err(std::io::Error::from)?;
                match port.read(buffer) {
                    Err(e) if matches!(e.kind(), std::io::ErrorKind::TimedOut | std::io::ErrorKind::Interrupted) => {
                        Ok(0)
                    }
                    other => other,
                }
            }
        }
    }

    fn write_all(&mut self, bytes: &[u8]) -> std::io::Result<()> {
        match self {
            Line::Pty(pty) => pty.write_all(bytes),
            Line::Device(port) => {
                port.write_all(bytes)?;
                port.flush()
            }
        }
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let generation = Generation::try_from(args.profile).map_err(anyhow::Error::msg)?;
    let profile = match &args.body {
        Some(path) => BodyProfile::load(path)?,
        None => BodyProfile::shipped(generation)?,
    };
    let mut chain = EmulatedChain::from_profile(&profile);
    let hardware: HardwareConfig = crate::config::default_layers()?.section("hardware")?;
    for &id in &args.without {
        chain.set_failed(id, Some(FaultMode::NoAnswer)).map_err(|_| {
            anyhow::anyhow!("--without {id}: no device with id {id} in the body profile {}", args.profile)
        })?;
    }
    // Without a script the body stands: its feet carry it, it leans nowhere.
    let layout = BodyLayout::from_profile(&profile);
    let motions = MotionLibrary::shipped(&layout).map_err(|e| anyhow::anyhow!("motions of the body: {e}"))?;
    let mut body = ScriptedBody::new(args.script.unwrap_or_default(), layout, &motions, &hardware.motion)
        .map_err(|e| anyhow::anyhow!("the scripted body: {e}"))?;
    body.feel(&mut chain);
    let baud = args.baud.unwrap_or(hardware.baud_rate);
    let mut line = match &args.device {
        Some(path) => {
            let port = serialport::new(path, baud)
                .timeout(Duration::from_millis(10))
                .open()
                .with_context(|| format!("cannot open serial device {path} at {baud} bps"))?;
            println!("{path}");
            Line::Device(port)
        }
        None => {
            let pty = Pty::open().context("cannot create a pseudo-terminal")?;
            println!("{}", pty.path());
            Line::Pty(pty)
        }
    };
    std::io::stdout().flush()?;
    install_signal_handlers()?;
    tracing::info!(servos = profile.servo.len(), generation = args.profile, "servo emulator serving");
    serve(&mut chain, &mut body, &mut line)?;
    if args.print_goals {
        let goals: Vec<String> =
            chain.servos().map(|servo| format!("{}={}", servo.id(), servo.goal_position())).collect();
        say(format_args!("goals: {}", goals.join(" ")));
    }
    Ok(())
}

/// A line on stdout; a reader that has gone away (a test that read only the path) is no error.
fn say(text: std::fmt::Arguments<'_>) {
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "{text}");
    let _ = out.flush();
}

fn tell(happening: Happening, seconds: f64) {
    match happening {
        Happening::Scripted(event) => say(format_args!("script: {seconds:.3} s {}", event.kind.name())),
        Happening::Rolled(pose) => say(format_args!("body: {seconds:.3} s rolled over, lying {pose:?}")),
        Happening::StoodUp(motion) => say(format_args!("body: {seconds:.3} s stood up ({})", motion.file_name())),
        Happening::StayedDown(motion) => {
            say(format_args!("body: {seconds:.3} s {} played, the body stays down", motion.file_name()))
        }
    }
}

fn serve(chain: &mut EmulatedChain, body: &mut ScriptedBody, line: &mut Line) -> anyhow::Result<()> {
    let mut buffer = [0u8; 512];
    let mut replies = Vec::with_capacity(4096);
    let mut happenings = Vec::new();
    let mut last = Instant::now();
    // The script's clock starts with the robot's first bytes.
    let mut script_start: Option<Instant> = None;
    while !STOP.load(Ordering::SeqCst) {
        let count = line.read_timeout(&mut buffer, Duration::from_millis(5)).context("reading the serial line")?;
        let now = Instant::now();
        chain.step(now - last);
        last = now;
        if count > 0 && script_start.is_none() {
            script_start = Some(now);
        }
        if count > 0 {
            replies.clear();
            chain.handle(buffer.get(..count).unwrap_or(&[]), &mut replies);
            if !replies.is_empty() {
                line.write_all(&replies).context("writing the serial line")?;
            }
        }
        // After the answer: the robot waits for that, the body can wait a moment.
        if let Some(start) = script_start {
            let seconds = (now - start).as_secs_f64();
            body.step(seconds, chain, &mut happenings);
            for happening in happenings.drain(..) {
                tell(happening, seconds);
            }
        }
    }
    tracing::info!("servo emulator stopped");
    Ok(())
}
