//! The memory cap of the Python module: half of the machine's memory unless
//! `turb.set_max_memory(size)` sets it (the command line's `--max-memory`). Every array the
//! module allocates for a record is estimated against it first, so a huge request raises
//! `ValueError` instead of aborting the interpreter.

use crate::errors::{IntoPyResult, value_error};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use turb::output::limits::Limits;

/// The cap set by `set_max_memory`, bytes; 0 for the default.
static MAX_MEMORY_BYTES: AtomicU64 = AtomicU64::new(0);

/// The cap now in force, naming `turb.set_max_memory()` as its setting.
pub fn limits() -> Limits {
    let limits = match MAX_MEMORY_BYTES.load(Ordering::Relaxed) {
        0 => Limits::default(),
        bytes => Limits::with_cap(bytes),
    };
    limits.named("turb.set_max_memory()")
}

/// Sets the memory cap: a size such as `"512MB"`, `"4GiB"` or `"2e9"` (bytes), or `None`
/// for the default (half of the machine's memory). Returns the cap now in force, bytes.
#[pyfunction]
#[pyo3(signature = (size=None))]
pub fn set_max_memory(size: Option<&str>) -> PyResult<u64> {
    let bytes = match size {
        None => 0,
        Some(s) => {
            Limits::new(Some(s))
                .map_err(|_| {
                    value_error(format!(
                        "max memory '{s}': expected a size such as 512MB, 4GiB or 2e9 (bytes), at least 1 byte"
                    ))
                })?
                .max_memory_bytes
        }
    };
    MAX_MEMORY_BYTES.store(bytes, Ordering::Relaxed);
    Ok(limits().max_memory_bytes)
}

/// The number of samples of a record of `duration` s at `dt` s (`round(duration / dt) + 1`),
/// and the memory check of holding it at `bytes_per_sample` bytes a sample.
pub fn record_samples(duration: f64, dt: f64, bytes_per_sample: f64) -> PyResult<usize> {
    let n = turb::output::limits::sample_count(duration, dt, "duration", "dt").py()?;
    limits()
        .check(
            &format!("duration {duration} s at dt {dt} s"),
            n as f64 * bytes_per_sample,
            &format!("{n} samples x {bytes_per_sample} B"),
        )
        .py()?;
    Ok(n)
}
