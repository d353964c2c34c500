//! Interop with a real client: the official ROBOTIS Python SDK (`dynamixel-sdk`,
//! `PacketHandler(1.0)`) talks to `csbp servo-emulator` over its pty — ping an RX-28 and read
//! its model number, WRITE goal position and moving speed, a GroupSyncWrite to several servos,
//! present positions read back at the goal, error bits reported (tests/interop/sdk_interop.py).
//!
//! Needs `dynamixel-sdk` and `pyserial`: `scripts/install-interop.sh` installs them.

use crate::emulator_process;

use std::process::Command;

fn sdk_importable() -> Result<(), String> {
    let output = Command::new("python3")
        .args(["-c", "import dynamixel_sdk, serial"])
        .output()
        .map_err(|e| format!("cannot run python3: {e}"))?;
    if output.status.success() {
        Ok(())
    } else {
        Err(String::from_utf8_lossy(&output.stderr).into_owned())
    }
}

#[test]
fn the_robotis_python_sdk_drives_the_emulator() {
    if let Err(why) = sdk_importable() {
        panic!("the ROBOTIS Python SDK is not importable ({}): run scripts/install-interop.sh first", why.trim());
    }
    let emulator = emulator_process::EmulatorProcess::start("2009");
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/interop/sdk_interop.py");
    let output = Command::new("python3")
        .args([script, &emulator.path])
        .output()
        .unwrap_or_else(|e| panic!("cannot run {script}: {e}"));
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "sdk_interop.py failed ({:?}):\n{stdout}\n{stderr}", output.status);
    assert!(stdout.contains("sdk interop: all checks passed"), "{stdout}");
    let status = emulator.stop();
    assert!(status.success(), "emulator exit: {status:?}");
}
