use clap::Parser;

fn main() -> std::process::ExitCode {
    csbp::cli::tracing_setup::init();
    match csbp::cli::run(csbp::cli::Cli::parse()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("csbp: {error:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
