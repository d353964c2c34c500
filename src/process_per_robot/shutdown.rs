//! SIGINT and SIGTERM: both ask the process to stop cleanly (the walk stops, the log is
//! flushed, the report is written) and exit with code 0.

use tokio::signal::unix::{signal, SignalKind};

/// Which signal asked the process to stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopSignal {
    Interrupt,
    Terminate,
}

impl std::fmt::Display for StopSignal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            StopSignal::Interrupt => "SIGINT",
            StopSignal::Terminate => "SIGTERM",
        })
    }
}

/// Listens for SIGINT and SIGTERM from now on (install it before the work starts, so a
/// signal that arrives early is not lost).
pub struct ShutdownSignals {
    interrupt: tokio::signal::unix::Signal,
    terminate: tokio::signal::unix::Signal,
}

impl ShutdownSignals {
    /// Must be called inside a tokio runtime.
    pub fn install() -> std::io::Result<ShutdownSignals> {
        Ok(ShutdownSignals { interrupt: signal(SignalKind::interrupt())?, terminate: signal(SignalKind::terminate())? })
    }

    /// Waits for the first of the two.
    pub async fn wait(&mut self) -> StopSignal {
        tokio::select! {
            _ = self.interrupt.recv() => StopSignal::Interrupt,
            _ = self.terminate.recv() => StopSignal::Terminate,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sigterm_is_caught_not_fatal() {
        let runtime = tokio::runtime::Builder::new_current_thread().enable_all().build().unwrap();
        let caught = runtime.block_on(async {
            let mut signals = ShutdownSignals::install().unwrap();
            // SAFETY: raise sends a signal to this process; the handler installed above takes it.
            unsafe { libc::raise(libc::SIGTERM) };
            tokio::time::timeout(std::time::Duration::from_secs(5), signals.wait()).await
        });
        assert_eq!(caught, Ok(StopSignal::Terminate));
    }
}
