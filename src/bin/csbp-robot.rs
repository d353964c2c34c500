//! `csbp-robot`: the program a robot runs, `csbp robot` on its own (`csbp::cli::robot`).

use clap::Parser;

fn main() -> std::process::ExitCode {
    csbp::cli::tracing_setup::init();
    match csbp::cli::robot::run_program(csbp::cli::robot::RobotProgram::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("csbp-robot: {error:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
