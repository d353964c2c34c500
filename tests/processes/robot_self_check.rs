//! `csbp robot --check` against `csbp servo-emulator` on a pty: the self-check pings every
//! device of the body profile, prints the table (id, name, model, firmware, voltage,
//! temperature, status) and exits zero only when the robot may start; a silent leg servo or
//! foot sensor makes it fail naming the id, any other silent device is a warning.

use std::process::{Command, Output, Stdio};

use crate::emulator_process::EmulatorProcess;

/// `csbp robot --check` for the 2009 robot 1 of two_wings on the emulator's line.
fn check(emulator: &EmulatorProcess) -> Output {
    Command::new(env!("CARGO_BIN_EXE_csbp"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["robot", "--config", "configs/two_wings/robot1.toml", "--serial", &emulator.path, "--check"])
        .stdin(Stdio::null())
        .output()
        .expect("run csbp robot --check")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// The table's row of `id`.
fn row(table: &str, id: u8) -> String {
    table
        .lines()
        .find(|line| line.split_whitespace().next() == Some(&id.to_string()))
        .unwrap_or_else(|| panic!("no row of id {id} in\n{table}"))
        .to_string()
}

#[test]
fn a_complete_body_passes_the_check_with_a_row_per_device() {
    let emulator = EmulatorProcess::start("2009");
    let output = check(&emulator);
    let table = text(&output.stdout);
    assert!(output.status.success(), "{table}\n{}", text(&output.stderr));
    let profile = csbp::hw::servo::BodyProfile::shipped(csbp::vocabulary::robot::Generation::Gen2009).unwrap();
    for spec in &profile.servo {
        let line = row(&table, spec.id);
        assert!(line.contains(&spec.name) && line.contains(spec.model.name()), "{line}");
        assert!(line.contains(" V ") && line.contains("°C") && line.trim_end().ends_with("ok"), "{line}");
    }
    for (id, name) in [(111, "right_foot_pressure"), (112, "left_foot_pressure")] {
        let line = row(&table, id);
        assert!(line.contains(name) && line.contains("foot") && line.trim_end().ends_with("ok"), "{line}");
    }
    assert!(table.contains("23 of 23 devices answered") && table.contains("the robot may start"), "{table}");
}

#[test]
fn a_silent_foot_sensor_fails_the_check_naming_it() {
    let emulator = EmulatorProcess::start_with(&["--profile", "2009", "--without", "112"]);
    let output = check(&emulator);
    let (table, error) = (text(&output.stdout), text(&output.stderr));
    assert!(!output.status.success(), "{table}");
    assert!(row(&table, 112).contains("FAILED: no answer"), "{table}");
    assert!(error.contains("id 112 (left_foot_pressure, left foot pressure module)"), "{error}");
}

#[test]
fn a_silent_leg_servo_fails_the_check_naming_it() {
    let emulator = EmulatorProcess::start_with(&["--profile", "2009", "--without", "11"]);
    let output = check(&emulator);
    let (table, error) = (text(&output.stdout), text(&output.stderr));
    assert!(!output.status.success(), "{table}");
    assert!(row(&table, 11).contains("FAILED: no answer"), "{table}");
    assert!(error.contains("id 11 (left_upper_knee, RX-64 servo of the left leg)"), "{error}");
}

#[test]
fn a_silent_arm_servo_is_a_warning_and_the_check_passes() {
    let emulator = EmulatorProcess::start_with(&["--profile", "2009", "--without", "5"]);
    let output = check(&emulator);
    let table = text(&output.stdout);
    assert!(output.status.success(), "{table}\n{}", text(&output.stderr));
    assert!(row(&table, 5).contains("warning: no answer"), "{table}");
    assert!(table.contains("1 warning(s): the robot may start"), "{table}");
}

#[test]
fn the_emulator_refuses_a_malformed_script_or_an_unknown_device_naming_the_part() {
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_csbp")).arg("servo-emulator").args(args).output().expect("run the emulator")
    };
    let script = run(&["--script", "fall-prone@5,jump@6"]);
    assert!(!script.status.success());
    assert!(text(&script.stderr).contains("part 2 (\"jump@6\"): unknown event \"jump\""), "{}", text(&script.stderr));
    let order = run(&["--script", "fall-supine@5,stand@4"]);
    assert!(!order.status.success());
    assert!(text(&order.stderr).contains("part 2 (\"stand@4\")"), "{}", text(&order.stderr));
    let unknown = run(&["--without", "99"]);
    assert!(!unknown.status.success());
    assert!(text(&unknown.stderr).contains("--without 99: no device with id 99"), "{}", text(&unknown.stderr));
}
