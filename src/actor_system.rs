//! The runtime of a simulated match: one actix system on a current-thread tokio runtime whose
//! clock is paused, so time is virtual and jumps ahead whenever every actor is idle.

/// A fresh actix system on a paused tokio clock.
pub fn paused_system() -> actix_rt::SystemRunner {
    actix_rt::System::with_tokio_rt(|| {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .start_paused(true)
            .build()
            // A current-thread runtime only fails to build when the OS refuses basic resources.
            .expect("the OS provides a current-thread tokio runtime")
    })
}

/// A fresh actix system on the real clock (for wall-clock benchmarks).
pub fn real_time_system() -> actix_rt::SystemRunner {
    actix_rt::System::with_tokio_rt(|| {
        tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .expect("the OS provides a current-thread tokio runtime")
    })
}
