//! Preparing the real-time thread: pinned to a core, SCHED_FIFO where the OS permits it, the
//! process's memory locked (no page fault in the loop). Each refusal is one warning and is
//! reported in [`ThreadSetup`], so a caller can tell what the OS granted.

/// What the thread got, as the OS reports it back after the requests.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct ThreadSetup {
    /// The core the thread is pinned to.
    pub core: Option<usize>,
    /// SCHED_FIFO is in force (read back with `sched_getscheduler`).
    pub fifo: bool,
    /// The scheduling priority in force (0 under normal scheduling).
    pub priority: i32,
    /// The OS error number that refused SCHED_FIFO, if it was refused.
    pub fifo_refused: Option<i32>,
    /// `mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT)` succeeded: every page touched stays
    /// resident (on fault, so untouched thread stacks do not become resident).
    pub memory_locked: bool,
    /// The OS error number that refused `mlockall`, if it was refused.
    pub memory_lock_refused: Option<i32>,
}

impl ThreadSetup {
    /// The policy in force, by name.
    pub fn policy(&self) -> &'static str {
        if self.fifo {
            "SCHED_FIFO"
        } else {
            "SCHED_OTHER"
        }
    }
}

/// Pins the calling thread to `core` (−1: the last core), asks for SCHED_FIFO at `priority`
/// and locks the process's memory; where any is refused, one warning and the thread goes on
/// as it is.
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
    if rc != 0 {
        let error = std::io::Error::last_os_error();
        setup.fifo_refused = error.raw_os_error();
        tracing::warn!(%error, priority, "real-time thread: SCHED_FIFO not permitted; running with normal scheduling");
    }
    // SAFETY: sched_getscheduler only reads the calling thread's policy.
    let policy = unsafe { libc::sched_getscheduler(0) };
    setup.fifo = policy == libc::SCHED_FIFO;
    let mut current = libc::sched_param { sched_priority: 0 };
    // SAFETY: sched_getparam writes one sched_param into the valid, exclusively borrowed `current`.
    if unsafe { libc::sched_getparam(0, &mut current) } == 0 {
        setup.priority = current.sched_priority;
    }
    // SAFETY: mlockall takes flags only.
    let rc = unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE | libc::MCL_ONFAULT) };
    if rc == 0 {
        setup.memory_locked = true;
    } else {
        let error = std::io::Error::last_os_error();
        setup.memory_lock_refused = error.raw_os_error();
        tracing::warn!(
            %error,
            "real-time thread: mlockall refused; memory stays pageable (a page fault can delay a cycle)"
        );
    }
    setup
}

/// The core the calling thread runs on now, if the OS says.
pub fn current_core() -> Option<usize> {
    // SAFETY: sched_getcpu takes no arguments.
    let cpu = unsafe { libc::sched_getcpu() };
    usize::try_from(cpu).ok()
}

#[cfg(test)]
mod tests {
    use crate::config::default_layers;
    use crate::hw::bus::emulated::EmulatedChain;
    use crate::hw::config::HardwareConfig;
    use crate::hw::engine::MotionEngine;
    use crate::hw::motion::{BodyLayout, MotionLibrary};
    use crate::hw::realtime::{EmulatedHardware, RealtimeBody, RealtimeOptions};
    use crate::hw::servo::profile::BodyProfile;
    use crate::vocabulary::robot::Generation;

    /// The real-time thread says what the OS granted: the core it is pinned to (and it runs
    /// there), SCHED_FIFO at the configured priority — or, where refused, the refusal. A machine
    /// that refuses SCHED_FIFO passes, but only with the refusal reported.
    #[test]
    fn the_realtime_thread_reports_its_core_and_policy_or_the_refusal() {
        let hardware: HardwareConfig =
            default_layers().and_then(|l| l.section("hardware")).unwrap_or_else(|e| panic!("{e}"));
        let profile = BodyProfile::shipped(Generation::Gen2009).unwrap_or_else(|e| panic!("{e}"));
        let library = MotionLibrary::shipped(&BodyLayout::from_profile(&profile)).unwrap_or_else(|e| panic!("{e}"));
        let engine = MotionEngine::new(&profile, &hardware, library, None).unwrap_or_else(|e| panic!("{e}"));
        let chain = EmulatedChain::for_body(&profile);
        let mut options = RealtimeOptions::from_config(&hardware);
        options.shutdown_timeout_s = 0.0;
        let body = RealtimeBody::spawn(engine, EmulatedHardware { chain }, options).unwrap_or_else(|e| panic!("{e}"));
        std::thread::sleep(std::time::Duration::from_millis(100));
        let stats = body.shutdown();
        let setup = stats.setup;
        assert!(stats.cycles > 0, "the loop ran");
        match setup.core {
            Some(core) => {
                assert_eq!(stats.observed_core, Some(core), "pinned to {core}, ran on {:?}", stats.observed_core)
            }
            None => {
                let cores = core_affinity::get_core_ids().unwrap_or_default();
                assert!(cores.is_empty(), "pinning to one of {} cores refused", cores.len());
            }
        }
        if setup.fifo {
            assert_eq!(setup.policy(), "SCHED_FIFO");
            assert_eq!(setup.priority, hardware.realtime.fifo_priority);
            assert_eq!(setup.fifo_refused, None);
        } else {
            assert_eq!(setup.policy(), "SCHED_OTHER");
            assert!(setup.fifo_refused.is_some(), "SCHED_FIFO neither granted nor reported refused: {setup:?}");
        }
        assert_eq!(setup.memory_locked, setup.memory_lock_refused.is_none(), "{setup:?}");
    }
}
