//! Studies from Python: `run_scenario(path, out)` runs a scenario file as `turb run` does
//! (same checks, same safe output folder: checked and locked before any work, replaced whole
//! only when the study succeeded, never a folder turb did not write) and returns the summary
//! as a dict (the content of `summary.json`). Run without the GIL.

use crate::errors::{IntoPyResult, value_error};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// Runs the scenario file `path` (TOML) into the output folder `out` and returns its summary
/// (`summary.json` as a dict). `quick` caps every duration at that many seconds, one
/// realization per study point (a quick look). Raises `ValueError` for a bad scenario and
/// `OSError` for a folder that cannot be written or is refused.
#[pyfunction]
#[pyo3(signature = (path, out, quick=None))]
pub fn run_scenario<'py>(
    py: Python<'py>,
    path: PathBuf,
    out: PathBuf,
    quick: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    if let Some(q) = quick
        && !(q.is_finite() && q > 0.0)
    {
        return Err(value_error(format!("quick must be finite and > 0, got {q}")));
    }
    let file = path.to_string_lossy().into_owned();
    let results = crate::interrupt::interruptible(py, |stop| -> Result<_, turb::Error> {
        let plan = turb::study::plan_file(&file, quick, &crate::limits::limits())?;
        let stop = turb::study::Stop(stop);
        Ok(turb::study::run_to_folder_until(&plan, &path, &out, &mut |_| {}, stop)?)
    })?
    .py()?;
    let text = results.summary.to_json();
    Ok(py.import("json")?.call_method1("loads", (text,))?.cast_into::<PyDict>()?)
}
