//! The runtime of a simulated match: one actix system on a current-thread tokio runtime whose
//! clock is paused, so time is virtual and jumps ahead whenever every actor is idle.

/// A fresh actix system on a paused tokio clock.
// A current-thread runtime only fails to build when the OS refuses basic resources (no input from
// outside the process is involved): there is nothing to recover, so the failure is a panic.
#[allow(clippy::expect_used)]
pub fn paused_system() -> actix_rt::SystemRunner {
    actix_rt::System::with_tokio_rt(|| {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .start_paused(true)
            .build()
            .expect("the OS provides a current-thread tokio runtime")
    })
}

/// A fresh actix system on the real clock (robot processes, wall-clock benchmarks).
#[allow(clippy::expect_used)]
pub fn real_time_system() -> actix_rt::SystemRunner {
    actix_rt::System::with_tokio_rt(|| {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .expect("the OS provides a current-thread tokio runtime")
    })
}
