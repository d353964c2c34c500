//! `csbp bench …`: each benchmark lives in `src/bench/`.

use clap::Subcommand;

use crate::bench;

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub which: Which,
}

#[derive(Debug, Subcommand)]
pub enum Which {
    /// Real-time loop lateness (pinned SCHED_FIFO thread vs a tokio interval), 100/200 Hz, idle/load.
    Rt(bench::rt::Args),
    /// Servo bus: encode/decode µs of a 21-servo cycle, wire time at 1 Mbps, highest loop rate.
    Servo(bench::servo::Args),
    /// Switch, status and id hops of the actor runtime, and the idle 6-robot hierarchy speed.
    Core(bench::core::Args),
    /// A full 20-minute 3v3 match on the full stack: virtual seconds per wall second, peak memory.
    Match(bench::match_speed::Args),
    /// Six walking bodies with perception and network, no planning: virtual s per wall s.
    SimWorld(bench::sim_world::Args),
    /// Team packet: encode/authenticate/verify/decode µs, size, loopback multicast latency between two processes.
    Net(bench::net::Args),
    /// Fall → first stand-up servo command, real time: event path vs polling chain, p50/p99/max.
    Reaction(bench::reaction::Args),
    /// Colour vision: ms per 320×240 and 640×480 frame on one core, p50/p99, budgets 1 and 4 ms.
    Vision(bench::vision::Args),
    /// Simulated camera: ms per rendered frame p50/p99, 2009 fisheye 320x240 and 640x480, 2008 160x120.
    Render(bench::render::Args),
    /// A scripted fall on the servo emulator's pty → the robot process's Fallen, real time, p50/p99.
    FallPty(bench::fall_pty::Args),
    /// Self-localisation: µs per update (odometry + one frame of percepts) p50/p99 by particle count.
    Localisation(bench::localisation::Args),
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args.which {
        Which::Rt(a) => bench::rt::run(a),
        Which::Servo(a) => bench::servo::run(a),
        Which::Core(a) => bench::core::run(a),
        Which::Match(a) => bench::match_speed::run(a),
        Which::SimWorld(a) => bench::sim_world::run(a),
        Which::Net(a) => bench::net::run(a),
        Which::Reaction(a) => bench::reaction::run(a),
        Which::Vision(a) => bench::vision::run(a),
        Which::Render(a) => bench::render::run(a),
        Which::FallPty(a) => bench::fall_pty::run(a),
        Which::Localisation(a) => bench::localisation::run(a),
    }
}
