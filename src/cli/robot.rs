//! `csbp robot`: one robot's whole stack in this process (four levels, team communication
//! over UDP multicast, the GameController link, the motion engine on the real-time thread),
//! its body simulated by `csbp world` (`--world`) or on a real servo bus (`--serial`).
//!
//! The same command is the whole of `csbp-robot` ([`RobotProgram`]), the program a robot runs:
//! it links only what a robot needs (no simulator world, tournaments, reports or benches), so
//! fewer pages of code are mapped into the robot's memory.

use std::net::{Ipv4Addr, SocketAddr};
use std::path::{Path, PathBuf};

use crate::assembly::robot_config::from_layers;
use crate::config::default_layers;
use crate::process_per_robot::config::ProcessConfig;
use crate::process_per_robot::robot::{self, BodyLink, RobotOptions};
use crate::simulated_match::setup::resolve;

#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The robot's file, e.g. configs/two_wings/robot1.toml (its team.toml beside it).
    #[arg(long)]
    pub config: PathBuf,
    /// The `csbp world` simulating the body, e.g. 127.0.0.1:10040.
    #[arg(long, conflicts_with = "serial")]
    pub world: Option<SocketAddr>,
    /// The serial device of a real servo bus, e.g. /dev/ttyUSB0. At every start a self-check
    /// pings every servo and sensor device of the body profile and prints a table (id, name,
    /// model, firmware, voltage, temperature, status); a missing leg servo or foot sensor stops
    /// the start, anything else missing is a warning the robot starts with.
    #[arg(long)]
    pub serial: Option<String>,
    /// The camera: a V4L2 device such as /dev/video0 (with the `[camera]` settings), or a
    /// recorded frame file (docs/camera-frames.md). The robot's vision makes its percepts from
    /// them. Under `--world` in perception mode `rendered` the world's frame stream is the camera
    /// without this option.
    #[arg(long)]
    pub camera: Option<String>,
    /// Publish the frames the camera delivers (the very frames the robot's vision gets) on this
    /// TCP address for the colour calibration page, e.g. 127.0.0.1:10050 (port 0: any free
    /// port; the robot prints `camera tap on tcp://…`). The frame stream's format
    /// (docs/frame-stream.md); a slow or gone client loses frames, never the robot. See
    /// docs/calibration.md: `csbp vision calibration-page --attach ADDRESS`.
    #[arg(long, value_name = "ADDRESS")]
    pub camera_tap: Option<SocketAddr>,
    /// Run only the self-check of the body on --serial and exit: 0 when the robot may start,
    /// non-zero otherwise (a leg servo or a foot sensor does not answer).
    #[arg(long, requires = "serial")]
    pub check: bool,
    /// Interface for team packets and GameController packets (overrides `network.interface`);
    /// 127.0.0.1 keeps everything on this host (TTL 0).
    #[arg(long)]
    pub group_interface: Option<Ipv4Addr>,
    /// UDP port of the team packets (overrides `network.port`).
    #[arg(long)]
    pub team_port: Option<u16>,
    /// UDP port the GameController packets arrive on (overrides `network.gamecontroller.port`).
    #[arg(long)]
    pub gc_port: Option<u16>,
    /// UDP port of the return messages (overrides `network.gamecontroller.return_port`).
    #[arg(long)]
    pub gc_return_port: Option<u16>,
    /// Multicast group of the GameController packets (overrides
    /// `network.gamecontroller.listen_group`; with --world: `process.gamecontroller_group`).
    #[arg(long)]
    pub gc_group: Option<Ipv4Addr>,
    /// A file merged over configs/defaults/process.toml.
    #[arg(long)]
    pub process_config: Option<PathBuf>,
    /// Write the event log here.
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// Write a JSON summary here on exit (teammates heard, seconds per role and striker count).
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Watch this robot's own view in the live viewer (a web page on 127.0.0.1; prints
    /// `viewer: <url>`): its beliefs, its teammates as heard, its ids and alarms; strategy switch.
    #[arg(long)]
    pub viewer: bool,
    /// The viewer's port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = 8701, requires = "viewer")]
    pub viewer_port: u16,
}

/// `csbp-robot`: the robot's own program, `csbp robot` without the rest of `csbp`.
#[derive(Debug, clap::Parser)]
#[command(name = "csbp-robot", version, long_about = None)]
#[command(
    about = "One robot's whole stack (csbp robot): body on a serial bus (--serial) or simulated by `csbp world` (--world)"
)]
pub struct RobotProgram {
    #[command(flatten)]
    pub assets: super::AssetDirectory,
    #[command(flatten)]
    pub args: Args,
}

/// Runs `csbp-robot`.
pub fn run_program(program: RobotProgram) -> anyhow::Result<()> {
    program.assets.apply()?;
    run(program.args)
}

/// The `[network]` overrides the flags ask for, as a TOML layer.
fn overrides(args: &Args, process: &ProcessConfig) -> String {
    let mut network = String::new();
    if let Some(interface) = args.group_interface {
        network += &format!("interface = \"{interface}\"\n");
        if interface.is_loopback() {
            network += "ttl = 0\n";
        }
    }
    if let Some(port) = args.team_port {
        network += &format!("port = {port}\n");
    }
    let mut gc = String::new();
    if let Some(port) = args.gc_port {
        gc += &format!("port = {port}\n");
    }
    if let Some(port) = args.gc_return_port {
        gc += &format!("return_port = {port}\n");
    }
    match (args.gc_group, args.world.is_some()) {
        (Some(group), _) => gc += &format!("listen_group = \"{group}\"\n"),
        (None, true) => gc += &format!("listen_group = \"{}\"\n", process.gamecontroller_group),
        (None, false) => {}
    }
    format!("[network]\n{network}\n[network.gamecontroller]\n{gc}")
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let process = ProcessConfig::load(args.process_config.as_deref().map(resolve).as_deref())?;
    let robot_file = resolve(&args.config);
    let team_file = robot_file.parent().unwrap_or(Path::new(".")).join("team.toml");
    let mut layers = default_layers()?;
    layers.add_file(&team_file)?;
    layers.add_file(&robot_file)?;
    layers.add_text(Path::new("<command line>"), &overrides(&args, &process))?;
    let config = from_layers(&layers)?;
    if let (true, Some(path)) = (args.check, &args.serial) {
        return robot::check_only(&config, path);
    }
    let body = match (args.world, &args.serial) {
        (Some(world), _) => BodyLink::World(world),
        (None, Some(path)) => BodyLink::Serial(path.clone()),
        (None, None) => {
            anyhow::bail!("give --world ADDRESS (a body simulated by `csbp world`) or --serial PATH (a real servo bus)")
        }
    };
    let viewer = args.viewer.then_some(args.viewer_port);
    // The team's keeper, as the in-process match knows it: from the robot files beside team.toml
    // (a robot without its teammates' files learns it from their packets).
    let keeper = crate::assembly::robot_config::load_team(&team_file)
        .ok()
        .and_then(|team| team.robots.iter().find(|r| r.robot.goal_keeper).map(|r| r.robot.number));
    robot::run(RobotOptions {
        config,
        keeper,
        body,
        process,
        log: args.log,
        report: args.report,
        viewer,
        camera: args.camera,
        camera_tap: args.camera_tap,
    })
}
