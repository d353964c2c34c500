//! `csbp world`: the simulator in real time as a server for `csbp robot` processes (their
//! bodies' servos and sensors over the loopback world link, GameController packets to a
//! loopback multicast group).

use std::path::PathBuf;

use crate::assembly::robot_config::load_team;
use crate::process_per_robot::config::ProcessConfig;
use crate::process_per_robot::world_server::{self, WorldOptions};
use crate::sim::config::SimConfig;
use crate::simulated_match::setup::{self, resolve};
use crate::viewer::world_source::TeamListen;

#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// Simulation parameters merged over configs/sim/*.toml (e.g. a short READY and SET).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Home team file (team.toml; its robot<N>.toml files beside it).
    #[arg(long, default_value = setup::DEFAULT_HOME)]
    pub home: PathBuf,
    /// Away team file; without it the home team plays alone.
    #[arg(long)]
    pub away: Option<PathBuf>,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// UDP port of the world link on 127.0.0.1.
    #[arg(long, default_value_t = 10040)]
    pub port: u16,
    /// UDP port the GameController packets are sent to (on `process.gamecontroller_group`).
    #[arg(long, default_value_t = 3838)]
    pub gc_port: u16,
    /// A file merged over configs/defaults/process.toml.
    #[arg(long)]
    pub process_config: Option<PathBuf>,
    /// Write the event log here.
    #[arg(long)]
    pub log: Option<PathBuf>,
    /// Write the JSON summary here on exit (it is printed on stdout too).
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// A fault scheduled in the world, as for `csbp sim` (repeatable), e.g. `blind:blue:1@3-5`
    /// or `push:blue:1@4`.
    #[arg(long = "fault")]
    pub faults: Vec<String>,
    /// Watch the match in the live viewer (a web page on 127.0.0.1; prints `viewer: <url>`):
    /// ground truth and what the robots announce in their team packets; kill, revive and push.
    #[arg(long)]
    pub viewer: bool,
    /// The viewer's port on 127.0.0.1 (0: any free port). Only with `--viewer`.
    #[arg(long, default_value_t = 8700, requires = "viewer")]
    pub viewer_port: u16,
    /// Where the viewer hears the team packets: the robots' `--team-port` (default: the team's
    /// `network.port`). Only with `--viewer`: the world itself never listens to team packets (the
    /// robots exchange them directly); only its viewer does, to show what the robots announce.
    #[arg(long, requires = "viewer")]
    pub team_port: Option<u16>,
    /// The robots' `--group-interface` (default: the team's `network.interface`). Only with
    /// `--viewer`, for the same reason as `--team-port`.
    #[arg(long, requires = "viewer")]
    pub group_interface: Option<std::net::Ipv4Addr>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let process = ProcessConfig::load(args.process_config.as_deref().map(resolve).as_deref())?;
    let sim = match &args.config {
        Some(file) => SimConfig::load(&[&resolve(file)])?,
        None => SimConfig::defaults()?,
    };
    let (home, away) = match &args.away {
        Some(away) => {
            let (home, away) = setup::teams(&args.home, away)?;
            (home, Some(away))
        }
        None => (load_team(&resolve(&args.home))?, None),
    };
    let faults = args
        .faults
        .iter()
        .map(|spec| crate::sim::faults::FaultSpec::parse(spec).map_err(|e| anyhow::anyhow!("--fault {spec}: {e}")))
        .collect::<anyhow::Result<Vec<_>>>()?;
    world_server::run(WorldOptions {
        faults,
        sim,
        home,
        away,
        seed: args.seed,
        port: args.port,
        gamecontroller_port: args.gc_port,
        process,
        log: args.log,
        report: args.report,
        viewer: args
            .viewer
            .then_some((args.viewer_port, TeamListen { port: args.team_port, interface: args.group_interface })),
    })
}
