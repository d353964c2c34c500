//! `csbp motion …`: the "motion program" of the thesis (seed §3.2.1): show, play, record and
//! edit static motion files.
//!
//! * `show FILE` — the motion, checked against its body profile, step by step;
//! * `play FILE [--device PATH | --emulated]` — plays it (on a real bus or the in-process
//!   emulated chain) and reports how close every step came to its targets at its end;
//! * `record OUT --device PATH` — torque off; move the robot by hand, press Enter to take each
//!   step (type a number first to give that step's duration), `q` to finish;
//! * `edit FILE --step N --servo NAME --position P` — changes one value, keeps the file's layout.

use std::fmt::Write as _;
use std::io::BufRead;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;
use clap::Subcommand;

use crate::config::default_layers;
use crate::hw::bus::emulated::EmulatedChain;
use crate::hw::bus::serial::SerialBus;
use crate::hw::bus::{GoalCommand, ServoBus};
use crate::hw::config::HardwareConfig;
use crate::hw::dynamixel::BROADCAST_ID;
use crate::hw::motion::file::RawStep;
use crate::hw::motion::{edit, BodyLayout, Motion, MotionFile, MotionPlayer, Offsets, PlayerProgress};
use crate::hw::servo::control_table::address;
use crate::hw::servo::profile::BodyProfile;
use crate::vocabulary::robot::Generation;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub action: Action,
}

#[derive(Debug, Subcommand)]
pub enum Action {
    /// Show a motion file, checked against its body profile.
    Show { file: PathBuf },
    /// Play a motion on a real servo bus or on the emulated chain.
    Play {
        file: PathBuf,
        /// Serial device of the servo bus.
        #[arg(long, conflicts_with = "emulated")]
        device: Option<String>,
        /// Play on the in-process emulated servo chain.
        #[arg(long)]
        emulated: bool,
        /// Body profile (2008 or 2009); default: the file's.
        #[arg(long)]
        profile: Option<u16>,
        /// Per-robot offset file.
        #[arg(long)]
        offsets: Option<PathBuf>,
    },
    /// Record a motion: torque off, one step per Enter.
    Record {
        out: PathBuf,
        #[arg(long)]
        device: String,
        #[arg(long, default_value_t = 2009)]
        profile: u16,
        /// Duration of a step when none is typed, seconds.
        #[arg(long, default_value_t = 1.0)]
        step_duration: f64,
        #[arg(long)]
        offsets: Option<PathBuf>,
    },
    /// Set one servo's position in one step, writing the file back.
    Edit {
        file: PathBuf,
        /// Step number, from 1.
        #[arg(long)]
        step: usize,
        #[arg(long)]
        servo: String,
        /// Degrees (anatomical, before offsets).
        #[arg(long, allow_hyphen_values = true)]
        position: f64,
    },
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args.action {
        Action::Show { file } => show(&file),
        Action::Play { file, device, emulated, profile, offsets } => {
            play(&file, device.as_deref(), emulated, profile, offsets.as_deref())
        }
        Action::Record { out, device, profile, step_duration, offsets } => {
            record(&out, &device, profile, step_duration, offsets.as_deref())
        }
        Action::Edit { file, step, servo, position } => {
            let (layout, _) = body_of_file(&file, None)?;
            let motion = edit::set_position(&file, &layout, step, &servo, position)?;
            println!("{}: step {step}: {servo} = {position:.2}° ({} steps)", file.display(), motion.steps.len());
            Ok(())
        }
    }
}

fn hardware() -> anyhow::Result<HardwareConfig> {
    Ok(default_layers()?.section("hardware")?)
}

fn body(profile: u16) -> anyhow::Result<(BodyLayout, BodyProfile)> {
    let generation = Generation::try_from(profile).map_err(anyhow::Error::msg)?;
    let body = BodyProfile::shipped(generation)?;
    Ok((BodyLayout::from_profile(&body), body))
}

/// The body a motion file is for (its `profile` key, unless overridden).
fn body_of_file(file: &Path, profile: Option<u16>) -> anyhow::Result<(BodyLayout, BodyProfile)> {
    let year = match profile {
        Some(year) => year,
        None => MotionFile::load(file)?.profile,
    };
    body(year)
}

fn offsets_for(path: Option<&Path>, layout: &BodyLayout) -> anyhow::Result<Offsets> {
    Ok(match path {
        Some(path) => Offsets::load(path, layout)?,
        None => Offsets::zero(layout),
    })
}

fn show(file: &Path) -> anyhow::Result<()> {
    let (layout, _) = body_of_file(file, None)?;
    let motion = Motion::load(file, &layout)?;
    let mut out = String::new();
    let _ = writeln!(out, "{} — {} (profile {})", file.display(), motion.description, layout.profile);
    let _ = writeln!(out, "{} steps, {} servos, {:.2} s", motion.steps.len(), motion.servos.len(), motion.duration_s());
    let _ = write!(out, "{:<24}", "servo \\ step");
    for number in 1..=motion.steps.len() {
        let _ = write!(out, "{number:>8}");
    }
    let _ = writeln!(out);
    let _ = write!(out, "{:<24}", "duration_s");
    for step in &motion.steps {
        let _ = write!(out, "{:>8.2}", step.duration_s);
    }
    let _ = writeln!(out);
    for (column, &servo) in motion.servos.iter().enumerate() {
        let _ = write!(out, "{:<24}", layout.name(servo));
        for step in &motion.steps {
            let _ = write!(out, "{:>8.1}", step.positions.get(column).copied().unwrap_or(f64::NAN).to_degrees() + 0.0);
        }
        let _ = writeln!(out);
    }
    // A step faster than the servo can move ends late.
    for (number, pair) in motion.steps.windows(2).enumerate() {
        let [before, after] = pair else { continue };
        for (column, &servo) in motion.servos.iter().enumerate() {
            let from = before.positions.get(column).copied().unwrap_or(0.0);
            let to = after.positions.get(column).copied().unwrap_or(0.0);
            let needed = (to - from).abs() / after.duration_s;
            let model = layout.models.get(servo).copied();
            if let Some(model) = model.filter(|m| needed > m.no_load_speed_radians_per_second()) {
                let _ = writeln!(
                    out,
                    "warning: step {}: {} needs {:.1} rad/s, an {model} reaches {:.1} rad/s: the step ends late",
                    number + 2,
                    layout.name(servo),
                    needed,
                    model.no_load_speed_radians_per_second()
                );
            }
        }
    }
    print_to_stdout(&out)
}

/// Writes `text` to standard output; a reader that closed the pipe early (`| head`) has what it
/// wanted, which is not an error.
fn print_to_stdout(text: &str) -> anyhow::Result<()> {
    use std::io::Write as _;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}

/// The bus a command drives: a serial port or the emulated chain (stepped in real time).
enum Bus {
    Serial(Box<SerialBus>),
    Emulated(Box<EmulatedChain>),
}

impl Bus {
    fn open(
        device: Option<&str>,
        emulated: bool,
        body: &BodyProfile,
        hardware: &HardwareConfig,
    ) -> anyhow::Result<Bus> {
        match (device, emulated) {
            (Some(path), _) => {
                let mut bus = SerialBus::open(path, hardware.baud_rate, &hardware.servo_bus)?;
                let ids: Vec<u8> = body.ids().collect();
                bus.apply_settings(&ids).with_context(|| format!("servo bus on {path}"))?;
                Ok(Bus::Serial(Box::new(bus)))
            }
            (None, true) => Ok(Bus::Emulated(Box::new(EmulatedChain::new(&body.chain())))),
            (None, false) => anyhow::bail!("give --device PATH or --emulated"),
        }
    }

    fn bus(&mut self) -> &mut dyn ServoBus {
        match self {
            Bus::Serial(bus) => bus.as_mut(),
            Bus::Emulated(chain) => chain.as_mut(),
        }
    }

    fn advance(&mut self, dt: Duration) {
        if let Bus::Emulated(chain) = self {
            chain.step(dt);
        }
    }
}

fn read_positions(bus: &mut dyn ServoBus, layout: &BodyLayout, present: &mut [u16]) -> Vec<String> {
    let mut problems = Vec::new();
    for (slot, (&id, name)) in present.iter_mut().zip(layout.ids.iter().zip(&layout.names)) {
        match bus.read_state(id) {
            Ok(state) => *slot = state.position,
            Err(error) => problems.push(format!("{name} (id {id}): {error}")),
        }
    }
    problems
}

fn play(
    file: &Path,
    device: Option<&str>,
    emulated: bool,
    profile: Option<u16>,
    offsets: Option<&Path>,
) -> anyhow::Result<()> {
    let hardware = hardware()?;
    let (layout, body) = body_of_file(file, profile)?;
    let motion = Motion::load(file, &layout)?;
    let offsets = offsets_for(offsets, &layout)?;
    let mut bus = Bus::open(device, emulated, &body, &hardware)?;
    let mut present = vec![512u16; layout.len()];
    for problem in read_positions(bus.bus(), &layout, &mut present) {
        eprintln!("warning: {problem}");
    }
    let mut goals: Vec<GoalCommand> =
        layout.ids.iter().zip(&present).map(|(&id, &position)| GoalCommand { id, position, speed: 1 }).collect();
    bus.bus().write(BROADCAST_ID, address::TORQUE_ENABLE, &[1])?;
    let period = Duration::from_secs_f64(1.0 / f64::from(hardware.loop_rate_hz.max(1)));
    let mut player = MotionPlayer::new();
    player.start(0);
    let mut current = None;
    let mut next = Instant::now();
    println!("playing {} ({} steps, {:.2} s)", file.display(), motion.steps.len(), motion.duration_s());
    loop {
        let progress = player.cycle(period.as_secs_f64(), &motion, &layout, &offsets, &present, &mut goals);
        let ended = match progress {
            PlayerProgress::StepStarted { step } => current.replace(step),
            PlayerProgress::Finished => current.take(),
            _ => None,
        };
        if let Some(step) = ended {
            report_step(&motion, step, &layout, &offsets, &present);
        }
        if matches!(progress, PlayerProgress::Finished | PlayerProgress::Idle) {
            break;
        }
        if let Err(error) = bus.bus().sync_write_goals(&goals) {
            eprintln!("warning: goals not sent: {error}");
        }
        next += period;
        std::thread::sleep(next.saturating_duration_since(Instant::now()));
        bus.advance(period);
        for problem in read_positions(bus.bus(), &layout, &mut present) {
            eprintln!("warning: {problem}");
        }
    }
    Ok(())
}

/// How close the servos came to the step's targets at its end.
fn report_step(motion: &Motion, step: usize, layout: &BodyLayout, offsets: &Offsets, present: &[u16]) {
    let Some(targets) = motion.steps.get(step) else { return };
    let mut worst = (0.0f64, "");
    for (&servo, &angle) in motion.servos.iter().zip(&targets.positions) {
        let at = layout.angle_of(servo, present.get(servo).copied().unwrap_or(512), offsets.of(servo));
        let error = (at - angle).abs().to_degrees();
        if error > worst.0 {
            worst = (error, layout.name(servo));
        }
    }
    println!("step {:>2} ({:.2} s): largest miss {:.1}° ({})", step + 1, targets.duration_s, worst.0, worst.1);
}

fn record(out: &Path, device: &str, profile: u16, step_duration: f64, offsets: Option<&Path>) -> anyhow::Result<()> {
    anyhow::ensure!(step_duration > 0.0 && step_duration.is_finite(), "--step-duration must be positive");
    let hardware = hardware()?;
    let (layout, body) = body(profile)?;
    let offsets = offsets_for(offsets, &layout)?;
    let mut bus = Bus::open(Some(device), false, &body, &hardware)?;
    bus.bus().write(BROADCAST_ID, address::TORQUE_ENABLE, &[0])?;
    println!("torque off: move the robot, Enter takes a step (type seconds first to set its duration), q ends");
    let mut file = MotionFile {
        path: out.to_path_buf(),
        description: format!("Recorded with csbp motion record on {device}"),
        profile,
        steps: Vec::new(),
    };
    let mut present = vec![512u16; layout.len()];
    for line in std::io::stdin().lock().lines() {
        let line = line?;
        let line = line.trim();
        if line == "q" {
            break;
        }
        let duration = if line.is_empty() {
            step_duration
        } else {
            match line.parse::<f64>() {
                Ok(d) if d > 0.0 && d.is_finite() => d,
                _ => {
                    eprintln!("`{line}`: expected a duration in seconds, Enter or q");
                    continue;
                }
            }
        };
        let problems = read_positions(bus.bus(), &layout, &mut present);
        if !problems.is_empty() {
            eprintln!("step not taken, servos did not answer: {}", problems.join("; "));
            continue;
        }
        let positions_deg = layout
            .names
            .iter()
            .enumerate()
            .map(|(servo, name)| {
                let angle = layout.angle_of(servo, present.get(servo).copied().unwrap_or(512), offsets.of(servo));
                (name.clone(), toml::Value::Float((angle.to_degrees() * 100.0).round() / 100.0))
            })
            .collect();
        file.steps.push(RawStep { duration_s: Some(toml::Value::Float(duration)), positions_deg });
        println!("step {} taken ({duration:.2} s)", file.steps.len());
    }
    anyhow::ensure!(!file.steps.is_empty(), "no step recorded; nothing written");
    Motion::check(&file, &layout)?;
    file.save(out)?;
    println!("{}: {} steps written", out.display(), file.steps.len());
    Ok(())
}
