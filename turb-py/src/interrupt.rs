//! Long work that Ctrl-C stops: the work runs on a scoped thread without the GIL while the
//! calling thread (Python's main thread, where signal handlers run) looks for a pending
//! signal every [`POLL`] with `Python::check_signals`. On one, the work is asked to stop (its
//! `stop` function turns true; the toolkit's long loops ask it between blocks), the thread is
//! joined, and the signal's exception (`KeyboardInterrupt` for Ctrl-C) is raised.

use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// How often the calling thread looks for a signal.
pub const POLL: Duration = Duration::from_millis(20);

/// Runs `work(stop)` off the GIL, raising the pending signal's exception if one arrives
/// first; a panic in the work is resumed here (PyO3 turns it into `PanicException`).
pub fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&(dyn Fn() -> bool + Sync)) -> T + Send,
) -> PyResult<T> {
    let flag = AtomicBool::new(false);
    let stop = || flag.load(Ordering::Relaxed);
    std::thread::scope(|scope| {
        let handle = scope.spawn(|| work(&stop));
        while !handle.is_finished() {
            py.detach(|| std::thread::sleep(POLL));
            if let Err(signal) = py.check_signals() {
                flag.store(true, Ordering::Relaxed);
                let _ = py.detach(|| handle.join());
                return Err(signal);
            }
        }
        match handle.join() {
            Ok(v) => Ok(v),
            Err(panic) => std::panic::resume_unwind(panic),
        }
    })
}
