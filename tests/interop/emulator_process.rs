//! Starts `csbp servo-emulator` as a child process and reads the pty path it prints; stops it
//! with SIGTERM. Its later lines (a scripted body's `script: …` / `body: …`) arrive on
//! [`EmulatorProcess::lines`], each with the instant it was read. Shared by the pty tests
//! (included with `#[path]`).

// Each test binary that includes this uses a part of it.
#![allow(dead_code)]

use std::io::{BufRead, BufReader};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc::{channel, Receiver};
use std::time::{Duration, Instant};

pub struct EmulatorProcess {
    child: Child,
    pub path: String,
    /// The emulator's stdout after the path, line by line, stamped when read.
    pub lines: Receiver<(Instant, String)>,
}

impl EmulatorProcess {
    /// Starts the emulator with a body profile ("2009" / "2008") on a pty of its own.
    pub fn start(profile: &str) -> EmulatorProcess {
        Self::start_with(&["--profile", profile])
    }

    /// Starts `csbp servo-emulator ARGS…`; it prints the line it serves on.
    pub fn start_with(args: &[&str]) -> EmulatorProcess {
        let mut child = Command::new(env!("CARGO_BIN_EXE_csbp"))
            .arg("servo-emulator")
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start csbp servo-emulator: {e}"));
        let Some(stdout) = child.stdout.take() else { panic!("no stdout of the emulator") };
        let mut line = String::new();
        let mut reader = BufReader::new(stdout);
        let read = reader.read_line(&mut line);
        let path = line.trim().to_string();
        if read.is_err() || !path.starts_with("/dev/") {
            let _ = child.kill();
            panic!("the emulator printed {line:?} ({read:?}) instead of the path of its line");
        }
        let (sender, lines) = channel();
        std::thread::spawn(move || {
            for line in reader.lines().map_while(Result::ok) {
                if sender.send((Instant::now(), line)).is_err() {
                    break;
                }
            }
        });
        EmulatorProcess { child, path, lines }
    }

    /// SIGTERM, then waits (at most 5 s) for the exit.
    pub fn stop(mut self) -> ExitStatus {
        let pid = self.child.id() as libc::pid_t;
        // SAFETY: signalling our own child.
        unsafe { libc::kill(pid, libc::SIGTERM) };
        let deadline = Instant::now() + Duration::from_secs(5);
        loop {
            if let Ok(Some(status)) = self.child.try_wait() {
                return status;
            }
            if Instant::now() > deadline {
                let _ = self.child.kill();
                panic!("the emulator did not stop on SIGTERM");
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}

impl Drop for EmulatorProcess {
    fn drop(&mut self) {
        if let Ok(None) = self.child.try_wait() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}
