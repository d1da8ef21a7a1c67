//! The correlated field from Python: `turb.field(points, ...)` returns `(time, values)`,
//! `values` an `(n, points, 3)` array of u v w per point: the numbers of `turb field` with
//! the same options (the same library calls).

use crate::arrays::{Vector, vec_array};
use crate::errors::{IntoPyResult, parse};
use crate::gusts::Turbulence;
use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray3};
use pyo3::prelude::*;
use turb::field::{CoherenceModel, FIELD_STREAM, FieldSettings, Point, Points, ValidField};
use turb::lti::NoiseOptions;

/// `(time, values)` of the field of `turbulence` at `points` (`(name, x, y, z)`, body axes,
/// the description's length unit): `time` in s (`k dt`), `values[k, a, i]` component `i`
/// (u v w, length unit / s) at point `a`, realization `realization` of the seed's streams
/// (stream `common_noise`, default `"field"`, that of `turb field`). `coherence`:
/// `isotropic` (exact), `iec` or `davenport` (with `decay`); `block`: the synthesis block,
/// s (default 32 correlation times).
#[pyfunction]
#[pyo3(signature = (turbulence, points, *, dt, duration, seed=0, coherence="isotropic",
    decay=7.0, block=None, realization=0, common_noise=None))]
#[allow(clippy::too_many_arguments)]
pub fn field<'py>(
    py: Python<'py>,
    turbulence: &Turbulence,
    points: Vec<(String, f64, f64, f64)>,
    dt: f64,
    duration: f64,
    seed: u64,
    coherence: &str,
    decay: f64,
    block: Option<f64>,
    realization: u64,
    common_noise: Option<String>,
) -> PyResult<(Vector<'py>, Bound<'py, PyArray3<f64>>)> {
    let settings = FieldSettings { coherence: parse::<CoherenceModel>(coherence)?, decay, block };
    let points = points.into_iter().map(|(n, x, y, z)| Point::new(n, [x, y, z])).collect();
    let p = Points::new(points).py()?;
    let count = p.len();
    let n = turb::output::limits::sample_count(duration, dt, "duration", "dt").py()?;
    let noise = NoiseOptions { seed, common_noise }.source(FIELD_STREAM);
    let f = ValidField::new(turbulence.valid(), p, (dt, n), noise, &settings).py()?;
    let limits = crate::limits::limits();
    let what = format!("{count} points at block {} samples", f.block());
    limits.check(&what, f.stream_bytes(), "two synthesis blocks and the factors").py()?;
    let per = 3.0 * count as f64 * 8.0 + 8.0;
    let detail = format!("{n} samples x {per} B");
    limits.check(&format!("duration {duration} s at dt {dt} s"), n as f64 * per, &detail).py()?;
    let rec = py.detach(|| f.record(realization)).py()?;
    let time = (0..n).map(|k| k as f64 * dt).collect();
    let values = Array3::from_shape_vec((n, count, 3), rec.values)
        .map_err(|e| crate::errors::value_error(e.to_string()))?;
    Ok((vec_array(py, time), values.into_pyarray(py)))
}
