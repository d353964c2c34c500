//! `csbp-robot`: the program a robot runs, `csbp robot` on its own (`csbp::cli::robot`).

use clap::Parser;

fn main() -> std::process::ExitCode {
    csbp::cli::tracing_setup::init();
    csbp::cli::exit_code("csbp-robot", csbp::cli::robot::run_program(csbp::cli::robot::RobotProgram::parse()))
}
