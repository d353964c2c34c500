//! Preparing the real-time thread: pinned to a core, SCHED_FIFO where the OS permits it.

/// What the thread got.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct ThreadSetup {
    /// The core the thread is pinned to.
    pub core: Option<usize>,
    /// SCHED_FIFO is in force.
    pub fifo: bool,
}

/// Pins the calling thread to `core` (−1: the last core) and asks for SCHED_FIFO at
/// `priority`; where either is refused, one warning and the thread goes on as it is.
pub fn prepare_current_thread(core: i32, priority: i32) -> ThreadSetup {
    let mut setup = ThreadSetup::default();
    let cores = core_affinity::get_core_ids().unwrap_or_default();
    let chosen = if core < 0 { cores.last().copied() } else { cores.iter().copied().find(|c| c.id == core as usize) };
    match chosen {
        Some(id) if core_affinity::set_for_current(id) => setup.core = Some(id.id),
        _ => tracing::warn!(core, "real-time thread: cannot pin to the core; running unpinned"),
    }
    let param = libc::sched_param { sched_priority: priority };
    // SAFETY: sched_setscheduler reads one valid sched_param; pid 0 is the calling thread.
    let rc = unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) };
    if rc == 0 {
        setup.fifo = true;
    } else {
        let error = std::io::Error::last_os_error();
        tracing::warn!(%error, priority, "real-time thread: SCHED_FIFO not permitted; running with normal scheduling");
    }
    setup
}
