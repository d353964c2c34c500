use clap::Parser;

fn main() -> std::process::ExitCode {
    csbp::cli::tracing_setup::init();
    csbp::cli::exit_code("csbp", csbp::cli::run(csbp::cli::Cli::parse()))
}
