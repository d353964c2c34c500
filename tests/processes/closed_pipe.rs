//! `csbp motion show FILE | head -1`: a reader that closes the pipe early has what it wanted;
//! the command ends quietly and successfully instead of panicking on the broken pipe.

use std::process::{Command, Stdio};

#[test]
fn motion_show_into_a_closed_pipe_ends_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_csbp"))
        .args(["motion", "show", "configs/motions/2009/idle.toml"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start csbp motion show");
    // Close the reading end before the command writes (it first loads the body and the motion).
    drop(child.stdout.take());
    let output = child.wait_with_output().expect("csbp motion show ends");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "exit {:?}: {stderr}", output.status);
    assert!(!stderr.contains("panicked"), "{stderr}");
}
