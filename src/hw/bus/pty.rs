//! A pseudo-terminal for the servo emulator: the emulator holds the master side, a client
//! (csbp's serial bus, the ROBOTIS SDK) opens the slave path like a serial port.
//!
//! The slave is set raw (no echo, no line discipline: the servo side must not echo) and is
//! kept open by the emulator, so a client may open and close it repeatedly without the master
//! seeing a hang-up.

use std::ffi::CStr;
use std::fs::File;
use std::io::{self, Read, Write};
use std::os::fd::{AsRawFd, FromRawFd};
use std::time::Duration;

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
        let mut master_fd: libc::c_int = -1;
        let mut slave_fd: libc::c_int = -1;
        // SAFETY: openpty writes two fds; null name, termios and winsize are allowed.
        let result = unsafe {
            libc::openpty(&mut master_fd, &mut slave_fd, std::ptr::null_mut(), std::ptr::null(), std::ptr::null())
        };
        if result != 0 {
            return Err(io::Error::last_os_error());
        }
        // SAFETY: both fds were just returned by openpty and are owned by nobody else.
        let (master, slave) = unsafe { (File::from_raw_fd(master_fd), File::from_raw_fd(slave_fd)) };
        set_raw(slave.as_raw_fd())?;
        set_raw(master.as_raw_fd())?;
        let mut name = [0 as libc::c_char; 128];
        // SAFETY: the buffer is valid for its length; ttyname_r NUL-terminates on success.
        let result = unsafe { libc::ttyname_r(slave.as_raw_fd(), name.as_mut_ptr(), name.len()) };
        if result != 0 {
            return Err(io::Error::from_raw_os_error(result));
        }
        // SAFETY: NUL-terminated by ttyname_r.
        let path = unsafe { CStr::from_ptr(name.as_ptr()) }.to_string_lossy().into_owned();
        Ok(Pty { master, _slave: slave, path })
    }

    /// The slave path a client opens (`/dev/pts/N`).
    pub fn path(&self) -> &str {
        &self.path
    }

    /// Waits up to `timeout` for bytes from the client; `Ok(0)` when none came.
    pub fn read_timeout(&mut self, buffer: &mut [u8], timeout: Duration) -> io::Result<usize> {
        let mut poll = libc::pollfd { fd: self.master.as_raw_fd(), events: libc::POLLIN, revents: 0 };
        let millis = libc::c_int::try_from(timeout.as_millis()).unwrap_or(libc::c_int::MAX);
        // SAFETY: one valid pollfd.
        let ready = unsafe { libc::poll(&mut poll, 1, millis) };
        if ready < 0 {
            let error = io::Error::last_os_error();
            return if error.kind() == io::ErrorKind::Interrupted { Ok(0) } else { Err(error) };
        }
        if ready == 0 || poll.revents & libc::POLLIN == 0 {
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

fn set_raw(fd: libc::c_int) -> io::Result<()> {
    // SAFETY: termios is plain data; tcgetattr fills it for a valid fd.
    let mut termios: libc::termios = unsafe { std::mem::zeroed() };
    if unsafe { libc::tcgetattr(fd, &mut termios) } != 0 {
        return Err(io::Error::last_os_error());
    }
    // SAFETY: cfmakeraw only edits the struct.
    unsafe { libc::cfmakeraw(&mut termios) };
    termios.c_cflag |= libc::CLOCAL | libc::CREAD;
    if unsafe { libc::tcsetattr(fd, libc::TCSANOW, &termios) } != 0 {
        return Err(io::Error::last_os_error());
    }
    Ok(())
}
