//! The correlated field from Python: `turb.field(points, ...)` returns `(time, values)`,
//! `values` an `(n, points, 3)` array of u v w per point: the numbers of `turb field` with
//! the same options (the same library calls). `turb.modal_field(...)` returns `(time,
//! names, values)` of the modal field at blade stations or points, as `turb field` with a
//! rotor, modes or sweeping writes it.

use crate::arrays::{Vector, vec_array};
use crate::errors::{IntoPyResult, parse};
use crate::gusts::Turbulence;
use numpy::ndarray::Array3;
use numpy::{IntoPyArray, PyArray3};
use pyo3::prelude::*;
use turb::field::{
    CoherenceModel, FIELD_STREAM, FieldSettings, MODAL_STREAM, ModalSettings, Point, Points, Rotor,
    ValidField, ValidModalField, modal_stations,
};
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

/// `(time, names, values)` of the modal field of `turbulence` (`turb field` with a rotor,
/// a sweeping velocity or modes: the same library calls): at the blade stations of a rotor
/// (`rotor = (radius, blades, rpm, stations)`, disk in the body x-y plane) at each of
/// `points` (one at the origin without points), or at the points themselves; `modes`
/// Fourier modes per field, sweeping velocity `sweep_velocity` (length unit / s, 0: frozen).
/// `names[a]` is station `a`'s (`NAME_b{k}_s{j}`, `b{k}_s{j}` or the point's), `values[k, a,
/// i]` its component `i` in its frame (radial, along the motion, normal for a blade
/// station; u v w for a point), realization `realization` of the seed's stream
/// `common_noise` (default `"field-modes"`).
#[pyfunction]
#[pyo3(signature = (turbulence, *, dt, duration, points=None, rotor=None, modes=256,
    sweep_velocity=0.0, seed=0, realization=0, common_noise=None))]
#[allow(clippy::too_many_arguments)]
pub fn modal_field<'py>(
    py: Python<'py>,
    turbulence: &Turbulence,
    dt: f64,
    duration: f64,
    points: Option<Vec<(String, f64, f64, f64)>>,
    rotor: Option<(f64, usize, f64, Vec<f64>)>,
    modes: usize,
    sweep_velocity: f64,
    seed: u64,
    realization: u64,
    common_noise: Option<String>,
) -> PyResult<(Vector<'py>, Vec<String>, Bound<'py, PyArray3<f64>>)> {
    let points =
        points.map(|ps| ps.into_iter().map(|(n, x, y, z)| Point::new(n, [x, y, z])).collect());
    let rotor = rotor.map(|(radius, blades, rpm, stations)| Rotor {
        name: None,
        hub: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
        radius,
        blades,
        rpm,
        stations,
    });
    let stations = modal_stations(points, rotor.as_ref()).py()?;
    let n = turb::output::limits::sample_count(duration, dt, "duration", "dt").py()?;
    let noise = NoiseOptions { seed, common_noise }.source(MODAL_STREAM);
    let settings = ModalSettings { modes, sweep: sweep_velocity };
    let f = ValidModalField::new(turbulence.valid(), stations, (dt, n), noise, settings).py()?;
    let limits = crate::limits::limits();
    let what = format!("{} stations of {modes} modes", f.stations().len());
    limits.check(&what, f.stream_bytes(), "the modes").py()?;
    let per = f.channels() as f64 * 8.0 + 8.0;
    let detail = format!("{n} samples x {per} B");
    limits.check(&format!("duration {duration} s at dt {dt} s"), n as f64 * per, &detail).py()?;
    let rec = py.detach(|| f.record(realization)).py()?;
    let names = f.stations().iter().map(|s| s.name.clone()).collect();
    let time = (0..n).map(|k| k as f64 * dt).collect();
    let values = Array3::from_shape_vec((n, f.stations().len(), 3), rec)
        .map_err(|e| crate::errors::value_error(e.to_string()))?;
    Ok((vec_array(py, time), names, values.into_pyarray(py)))
}
