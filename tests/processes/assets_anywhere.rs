//! A `csbp` binary copied into an empty folder (as onto a robot) still finds its motions, team
//! files, body profiles and defaults — it plays a match, shows a motion and checks a body on a
//! serial line there: they are built into it (`src/assets.rs`); an asset directory
//! (`--assets DIR` / `CSBP_ASSETS`) overrides them file by file. The same holds for
//! `csbp-robot`, the robot's own program, copied alone.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Mutex;

/// One test at a time: a binary being copied while another test starts a process would be
/// "text file busy" for that moment (the child inherits the open file until it execs).
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

/// An empty folder holding only a copy of the built `csbp`.
fn lonely_binary(name: &str) -> (PathBuf, PathBuf) {
    lonely_copy(name, env!("CARGO_BIN_EXE_csbp"), "csbp")
}

/// An empty folder holding only a copy of the built program `built`, named `file_name`.
fn lonely_copy(name: &str, built: &str, file_name: &str) -> (PathBuf, PathBuf) {
    let folder = std::env::temp_dir().join(format!("csbp-anywhere-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(&folder).expect("temp folder");
    let binary = folder.join(file_name);
    std::fs::copy(built, &binary).expect("copy the binary");
    (folder, binary)
}

fn run(binary: &Path, folder: &Path, args: &[&str]) -> Output {
    let mut command = Command::new(binary);
    command.args(args).current_dir(folder).env_remove("CSBP_ASSETS");
    output_of(&mut command)
}

/// Runs a freshly copied binary. Another test of this binary may fork at the moment the copy's
/// file is still open for writing; its child holds that descriptor until it execs, and the
/// kernel refuses to run the copy meanwhile ("text file busy"). That lasts microseconds: try
/// again.
fn output_of(command: &mut Command) -> Output {
    for _ in 0..100 {
        match command.output() {
            Err(e) if e.raw_os_error() == Some(libc::ETXTBSY) => {
                std::thread::sleep(std::time::Duration::from_millis(10))
            }
            result => return result.expect("run the copied binary"),
        }
    }
    panic!("the copied binary stayed busy for a second")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn a_copied_binary_plays_a_match_shows_motions_and_loads_robot_configs_from_an_empty_folder() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let (folder, binary) = lonely_binary("plain");
    let sim = run(&binary, &folder, &["sim", "--duration", "20", "--json"]);
    assert!(sim.status.success(), "sim failed: {}", text(&sim.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&sim.stdout).expect("sim --json prints JSON");
    assert!(summary.get("log_hash").and_then(|h| h.as_str()).is_some_and(|h| h.len() == 64), "{summary}");

    let show = run(&binary, &folder, &["motion", "show", "configs/motions/2009/kick_left.toml"]);
    assert!(show.status.success(), "motion show failed: {}", text(&show.stderr));
    assert!(text(&show.stdout).contains("profile 2009"), "{}", text(&show.stdout));

    // The robot configuration loads and validates (every layer built in); without a body link
    // the command stops right after with the message about the link, not about a file.
    let robot = run(&binary, &folder, &["robot", "--config", "configs/two_wings/robot2.toml"]);
    let said = text(&robot.stderr);
    assert!(!robot.status.success());
    assert!(said.contains("--world") && said.contains("--serial"), "{said}");
    // The self-check on a body (the servo emulator's pty) finds the body profile built in too.
    let emulator = crate::emulator_process::EmulatorProcess::start("2009");
    let check = run(
        &binary,
        &folder,
        &["robot", "--config", "configs/two_wings/robot1.toml", "--serial", &emulator.path, "--check"],
    );
    let table = text(&check.stdout);
    assert!(check.status.success(), "robot --check failed: {table}\n{}", text(&check.stderr));
    assert!(table.contains("23 of 23 devices answered") && table.contains("the robot may start"), "{table}");
    drop(emulator);
    let help = run(&binary, &folder, &["robot", "--help"]);
    assert!(help.status.success(), "{}", text(&help.stderr));

    // A file that exists nowhere is named, with where it was looked for.
    let missing = run(&binary, &folder, &["robot", "--config", "configs/nobody/robot1.toml", "--serial", "/dev/null"]);
    let said = text(&missing.stderr);
    assert!(said.contains("configs/nobody/team.toml") && said.contains("built into csbp"), "{said}");
    let _ = std::fs::remove_dir_all(&folder);
}

#[test]
fn the_asset_directory_overrides_a_built_in_motion_file_by_file() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let (folder, binary) = lonely_binary("override");
    let assets = folder.join("robot_assets");
    std::fs::create_dir_all(assets.join("motions/2009")).expect("asset folder");
    let shipped = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/motions/2009/idle.toml"))
        .expect("shipped idle motion");
    let tuned = shipped.replacen("description = \"", "description = \"tuned on robot 2: ", 1);
    assert_ne!(tuned, shipped, "the shipped motion has a description");
    std::fs::write(assets.join("motions/2009/idle.toml"), tuned).expect("tuned motion");
    let file = "configs/motions/2009/idle.toml";

    let built_in = run(&binary, &folder, &["motion", "show", file]);
    assert!(!text(&built_in.stdout).contains("tuned on robot 2"), "{}", text(&built_in.stdout));
    let flag = run(&binary, &folder, &["--assets", "robot_assets", "motion", "show", file]);
    assert!(text(&flag.stdout).contains("tuned on robot 2"), "{} {}", text(&flag.stdout), text(&flag.stderr));
    let variable = output_of(
        Command::new(&binary).args(["motion", "show", file]).current_dir(&folder).env("CSBP_ASSETS", &assets),
    );
    assert!(text(&variable.stdout).contains("tuned on robot 2"), "{}", text(&variable.stderr));

    // A not-a-folder asset directory is an error naming it.
    let wrong = run(&binary, &folder, &["--assets", "nowhere", "motion", "show", file]);
    assert!(!wrong.status.success() && text(&wrong.stderr).contains("--assets nowhere"), "{}", text(&wrong.stderr));
    let _ = std::fs::remove_dir_all(&folder);
}

#[test]
fn the_robot_program_alone_in_an_empty_folder_loads_its_configs_and_checks_a_body() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    let (folder, binary) = lonely_copy("robot-program", env!("CARGO_BIN_EXE_csbp-robot"), "csbp-robot");
    // Every layer built in; without a body link it stops with the message about the link.
    let robot = run(&binary, &folder, &["--config", "configs/two_wings/robot2.toml"]);
    let said = text(&robot.stderr);
    assert!(!robot.status.success());
    assert!(said.starts_with("csbp-robot: ") && said.contains("--world") && said.contains("--serial"), "{said}");
    let emulator = crate::emulator_process::EmulatorProcess::start("2009");
    let check =
        run(&binary, &folder, &["--config", "configs/two_wings/robot1.toml", "--serial", &emulator.path, "--check"]);
    let table = text(&check.stdout);
    assert!(check.status.success(), "csbp-robot --check failed: {table}\n{}", text(&check.stderr));
    assert!(table.contains("23 of 23 devices answered") && table.contains("the robot may start"), "{table}");
    drop(emulator);
    // Its asset directory flag is checked as `csbp`'s is.
    let wrong = run(&binary, &folder, &["--assets", "nowhere", "--config", "configs/two_wings/robot1.toml"]);
    assert!(!wrong.status.success() && text(&wrong.stderr).contains("--assets nowhere"), "{}", text(&wrong.stderr));
    let _ = std::fs::remove_dir_all(&folder);
}
