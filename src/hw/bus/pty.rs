//! A pseudo-terminal for the servo emulator: the emulator holds the master side, a client
//! (csbp's serial bus, the ROBOTIS SDK) opens the slave path like a serial port.
//!
//! The slave is set raw (no echo, no line discipline: the servo side must not echo) and is
//! kept open by the emulator, so a client may open and close it repeatedly without the master
//! seeing a hang-up.

use std::fs::File;
use std::io::{self, Read, Write};
use std::os::fd::AsFd;
use std::time::Duration;

use nix::errno::Errno;
use nix::poll::{poll, PollFd, PollFlags, PollTimeout};
use nix::pty::openpty;
use nix::sys::termios::{cfmakeraw, tcgetattr, tcsetattr, ControlFlags, SetArg};
use nix::unistd::ttyname;

/// An open pty pair.
pub struct Pty {
    master: File,
    /// Held open so the line stays up between clients.
    _slave: File,
    path: String,
}

impl Pty {
    /// Opens a new pty pair with a raw slave.
    pub fn open() -> io::Result<Pty> {
        let pair = openpty(None, None)?;
        let (master, slave) = (File::from(pair.master), File::from(pair.slave));
        set_raw(&slave)?;
        set_raw(&master)?;
        let path = ttyname(slave.as_fd())?.to_string_lossy().into_owned();
        Ok(Pty { master, _slave: slave, path })
    }

    /// The slave path a client opens (`/dev/pts/N`).
    pub fn path(&self) -> &str {
        &self.path
    }

    /// Waits up to `timeout` for bytes from the client; `Ok(0)` when none came.
    pub fn read_timeout(&mut self, buffer: &mut [u8], timeout: Duration) -> io::Result<usize> {
        let millis = u16::try_from(timeout.as_millis()).unwrap_or(u16::MAX);
        let mut fds = [PollFd::new(self.master.as_fd(), PollFlags::POLLIN)];
        match poll(&mut fds, PollTimeout::from(millis)) {
            Err(Errno::EINTR) | Ok(0) => return Ok(0),
            Err(error) => return Err(error.into()),
            Ok(_) => {}
        }
        if !fds.iter().any(|fd| fd.revents().is_some_and(|events| events.contains(PollFlags::POLLIN))) {
            return Ok(0);
        }
        self.master.read(buffer)
    }

    /// Sends bytes to the client.
    pub fn write_all(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.master.write_all(bytes)?;
        self.master.flush()
    }
}

/// No echo, no line discipline, the modem lines ignored.
fn set_raw(fd: &File) -> io::Result<()> {
    let mut termios = tcgetattr(fd.as_fd())?;
    cfmakeraw(&mut termios);
    termios.control_flags |= ControlFlags::CLOCAL | ControlFlags::CREAD;
    tcsetattr(fd.as_fd(), SetArg::TCSANOW, &termios)?;
    Ok(())
}
