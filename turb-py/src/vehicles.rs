//! Vehicles, CETI and ADE from Python: `Vehicle` (a linear vehicle with A, B, C, D and the
//! gust matrix Bt as arrays, names and units), `vehicle(...)` (a preset at a fidelity level
//! or a model file, as `turb vehicle`), `ceti(...)` (the control histories of `turb ceti`)
//! and `ade(...)` (their atmospheric disturbance equivalents through a vehicle's gust
//! matrix, with the diagnostics `turb ade --diagnostics` writes).

use crate::arrays::{Array, Record, faer_array, matrix_array, vec_array};
use crate::errors::{IntoPyResult, parse, value_error};
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::{PyComplex, PyDict};
use turb::ade::{BtVariant, Weighting, vehicle_mapping_weighted};
use turb::ceti::{
    CETI_STREAM, CetiKind, CetiOptions, FirstOrderCeti, NoiseConvention, Uh60Condition,
};
use turb::lti::NoiseOptions;
use turb::output::RecordOptions;
use turb::vehicles::{Fidelity, LinearVehicle, Stabilization, VehicleChoice, modes};

/// A linear vehicle model `x' = A x + B delta + Bt x_t`, `y = C x + D delta`: states,
/// controls and outputs named with their units (ft, ft/s, rad, rad/s, in, ...), the gust
/// inputs `x_t = [u_t v_t w_t p_t q_t r_t]` (ft/s or m/s and rad/s), trim and provenance.
#[pyclass(module = "turb._turb", frozen)]
#[derive(Clone)]
pub struct Vehicle {
    pub(crate) inner: LinearVehicle,
}

fn names(list: &[(String, String)]) -> Vec<String> {
    list.iter().map(|(n, _)| n.clone()).collect()
}

fn units(list: &[(String, String)]) -> Vec<String> {
    list.iter().map(|(_, u)| u.clone()).collect()
}

#[pymethods]
impl Vehicle {
    /// The model's name.
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }
    /// Where the numbers come from (sources, fidelity level, assumptions).
    #[getter]
    fn provenance(&self) -> &str {
        self.inner.provenance()
    }
    /// State matrix A, `(n, n)`, 1/s.
    #[getter(A)]
    fn a<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        faer_array(py, self.inner.a())
    }
    /// Control matrix B, `(n, m)`, state-derivative unit per control unit.
    #[getter(B)]
    fn b<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        faer_array(py, self.inner.b())
    }
    /// Output matrix C, `(p, n)`.
    #[getter(C)]
    fn c<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        faer_array(py, self.inner.c())
    }
    /// Feedthrough D, `(p, m)`.
    #[getter(D)]
    fn d<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        faer_array(py, self.inner.d())
    }
    /// Gust matrix Bt, `(n, 6)`: the response of each state derivative to `u_t v_t w_t`
    /// (per ft/s or m/s) and `p_t q_t r_t` (per rad/s).
    #[getter(Bt)]
    fn bt<'py>(&self, py: Python<'py>) -> PyResult<Array<'py>> {
        faer_array(py, self.inner.bt())
    }
    /// State names, in the order of A's rows.
    #[getter]
    fn state_names(&self) -> Vec<String> {
        names(self.inner.states())
    }
    /// State units.
    #[getter]
    fn state_units(&self) -> Vec<String> {
        units(self.inner.states())
    }
    /// Control (input) names, in the order of B's columns.
    #[getter]
    fn input_names(&self) -> Vec<String> {
        names(self.inner.inputs())
    }
    /// Control units.
    #[getter]
    fn input_units(&self) -> Vec<String> {
        units(self.inner.inputs())
    }
    /// Output names, in the order of C's rows.
    #[getter]
    fn output_names(&self) -> Vec<String> {
        names(self.inner.outputs())
    }
    /// Output units.
    #[getter]
    fn output_units(&self) -> Vec<String> {
        units(self.inner.outputs())
    }
    /// Gust input units `[u_t .. r_t]`.
    #[getter]
    fn gust_units(&self) -> Vec<String> {
        self.inner.gust_units().map(String::from).to_vec()
    }
    /// The trim point (name -> value, units in the name).
    #[getter]
    fn trim(&self) -> std::collections::BTreeMap<String, f64> {
        self.inner.trim().clone()
    }
    /// `[(name, eigenvalue)]`: each mode named by the state group with the largest
    /// participation, eigenvalues in rad/s.
    fn modes<'py>(&self, py: Python<'py>) -> PyResult<Vec<(String, Bound<'py, PyComplex>)>> {
        let m = modes(&self.inner).py()?;
        Ok(m.into_iter()
            .map(|m| (m.name, PyComplex::from_doubles(py, m.eigenvalue.re, m.eigenvalue.im)))
            .collect())
    }
    /// `(closed, K)`: the loop closed by pole mirroring (each unstable eigenvalue reflected
    /// into the left half plane, `delta = -K x`) and the gain `K` `(m, n)`.
    fn stabilize_mirror<'py>(&self, py: Python<'py>) -> PyResult<(Vehicle, Array<'py>)> {
        let (closed, k) = py.detach(|| Stabilization::Mirror.apply(&self.inner)).py()?;
        let k = k.ok_or_else(|| value_error("pole mirroring gave no gain"))?;
        Ok((Vehicle { inner: closed }, faer_array(py, &k)?))
    }
    /// `(closed, K)`: the loop closed by the attitude command / attitude hold law (roll and
    /// pitch attitude loops at 3 rad/s, damping 0.7, speed, heading and vertical-speed hold,
    /// designed on the quasi-static body model: `docs/vehicles.md`) and the gain `K`
    /// `(m, n)`, `delta = -K x`, zero on every non-body state.
    fn stabilize_acah<'py>(&self, py: Python<'py>) -> PyResult<(Vehicle, Array<'py>)> {
        let (closed, k) = py.detach(|| Stabilization::AttitudeHold.apply(&self.inner)).py()?;
        let k = k.ok_or_else(|| value_error("the attitude-hold law gave no gain"))?;
        Ok((Vehicle { inner: closed }, faer_array(py, &k)?))
    }
    /// The model file text (JSON) that `turb vehicle -o model.json` writes.
    fn to_json(&self) -> String {
        self.inner.to_json()
    }
    fn __repr__(&self) -> String {
        format!(
            "Vehicle({}, {} states, inputs {:?})",
            self.inner.name(),
            self.inner.n_states(),
            self.inner.input_names()
        )
    }
}

/// The vehicle `spec`: a preset (`uh60`, `nasa-quad`, `nasa-quad-rpm`, `iris-plus`,
/// `iris-plus-longitudinal`) at `fidelity` (`quasi-static`, `tpp`, `flapping`,
/// `flapping-inflow`, `full`; presets only), or a `.json` / `.toml` model file.
#[pyfunction]
#[pyo3(signature = (spec, fidelity=None))]
pub fn vehicle(py: Python<'_>, spec: &str, fidelity: Option<&str>) -> PyResult<Vehicle> {
    let fidelity = fidelity.map(parse::<Fidelity>).transpose()?;
    let spec = spec.to_string();
    let choice = VehicleChoice::parse(&spec, fidelity).py()?;
    let inner = py.detach(|| choice.load()).py()?;
    Ok(Vehicle { inner })
}

/// `(time, controls, names)`: a CETI control history as `turb ceti` writes it: the UH-60
/// model (`lat lon ped col`, in; needs `sigma` and `u0` in ft/s, `length` in ft, the
/// `alternative` transcription if asked) or the Iris+ model (`lon`), step `dt` s,
/// `n = round(duration / dt) + 1` samples, noise `seed` of the stream `common_noise`
/// (default `ceti`, that of `turb ceti`) and convention `noise` (`unit-intensity` or
/// `unit-variance-samples`).
#[pyfunction]
#[pyo3(signature = (model="uh60", *, dt, duration, sigma=None, u0=None, length=26.83,
    alternative=false, seed=0, noise="unit-intensity", common_noise=None))]
#[allow(clippy::too_many_arguments)]
pub fn ceti<'py>(
    py: Python<'py>,
    model: &str,
    dt: f64,
    duration: f64,
    sigma: Option<f64>,
    u0: Option<f64>,
    length: f64,
    alternative: bool,
    seed: u64,
    noise: &str,
    common_noise: Option<&str>,
) -> PyResult<Record<'py>> {
    let model: CetiKind = parse(model)?;
    let options = CetiOptions {
        condition: Uh60Condition { sigma, u0, length },
        alternative,
        record: RecordOptions::new(dt, duration),
        noise: NoiseOptions { seed, common_noise: common_noise.map(String::from) },
        convention: parse::<NoiseConvention>(noise)?,
    };
    if sigma.is_some() != u0.is_some() {
        return Err(value_error("give both sigma and u0 (ft/s)"));
    }
    let ceti = options.check(model, CETI_STREAM).py()?;
    let names: Vec<String> = ceti.channels().iter().map(|(n, _)| n.to_string()).collect();
    let m = names.len();
    let n = crate::limits::record_samples(duration, dt, 8.0 * (m + 1) as f64)?;
    let mut stream = ceti.stream(0).py()?;
    let mut values = vec![0.0; n * m];
    py.detach(|| values.chunks_exact_mut(m).for_each(|row| stream.step(row)));
    let time = (0..n).map(|k| k as f64 * dt).collect();
    Ok((vec_array(py, time), matrix_array(py, n, m, values)?, names))
}

/// `(gusts, diagnostics)`: the ADE of the control history `controls` (`(n, m)`, the
/// vehicle's controls in its units): `x_t = (W Bt)^+ W B delta` per sample, with Bt the
/// variant `bt` (`columns`, `columns-no-kinematics`, `columns-no-phi-theta`, `physics`)
/// and the row weighting `weighting` (`none`, `row-norm`); `gusts` is `(n, 6)`
/// (`u v w` in the vehicle's speed unit, `p q r` rad/s) and `diagnostics` the dict of
/// `turb ade --diagnostics` (singular values, condition, residual, mapping).
#[pyfunction]
#[pyo3(signature = (controls, vehicle, *, bt="columns", weighting="none"))]
pub fn ade<'py>(
    py: Python<'py>,
    controls: PyReadonlyArray2<'py, f64>,
    vehicle: &Vehicle,
    bt: &str,
    weighting: &str,
) -> PyResult<(Array<'py>, Bound<'py, PyDict>)> {
    let variant: BtVariant = parse(bt)?;
    let weighting: Weighting = parse(weighting)?;
    let v = &vehicle.inner;
    let (n, m) = controls.as_array().dim();
    if m != v.n_inputs() {
        return Err(value_error(format!(
            "controls has {m} columns for the {} controls of {} ({})",
            v.n_inputs(),
            v.name(),
            v.input_names().join(", ")
        )));
    }
    let deltas = controls.as_slice()?;
    if let Some(x) = deltas.iter().find(|x| !x.is_finite()) {
        return Err(value_error(format!("controls: a value is not finite ({x})")));
    }
    let map = vehicle_mapping_weighted(v, variant, weighting, None).py()?;
    let mut gusts = vec![0.0; n * 6];
    py.detach(|| -> Result<(), turb::ade::AdeError> {
        for (row, delta) in gusts.chunks_exact_mut(6).zip(deltas.chunks_exact(m)) {
            row.copy_from_slice(&map.map_one(delta)?);
        }
        Ok(())
    })
    .py()?;
    let record = turb::ade::records::AdeRecord::new(&map, v, variant);
    let text = serde_json::to_string(&record).map_err(|e| value_error(e.to_string()))?;
    let dict = py.import("json")?.call_method1("loads", (text,))?.cast_into::<PyDict>()?;
    Ok((matrix_array(py, n, 6, gusts)?, dict))
}

/// `(gusts, diagnostics)`: the Iris ADE (`turb ade --ceti iris-plus`, a scenario's
/// `iris-ade` source) of the Iris+ CETI history `lon` (rad/s, as `turb.ceti("iris-plus")`
/// gives it) at step `dt` s: the history through the actuator lag, mapped to `u_t` and
/// `q_t` of the 4-state Iris+ longitudinal model; `gusts` is `(n, 6)` (`u v w` ft/s, `p q r`
/// rad/s) and `diagnostics` the gains, lag and mapping diagnostics.
#[pyfunction]
pub fn iris_ade<'py>(
    py: Python<'py>,
    lon: numpy::PyReadonlyArray1<'py, f64>,
    dt: f64,
) -> PyResult<(Array<'py>, Bound<'py, PyDict>)> {
    let lon = lon.as_slice()?;
    if let Some(x) = lon.iter().find(|x| !x.is_finite()) {
        return Err(value_error(format!("lon: a value is not finite ({x})")));
    }
    if !(dt.is_finite() && dt > 0.0) {
        return Err(value_error(format!("dt must be finite and > 0, got {dt}")));
    }
    let iris = turb::vehicles::Preset::IrisPlusLongitudinal.build().py()?;
    let ade = turb::ade::hybrid::IrisAde::new(&iris).py()?;
    let ceti = FirstOrderCeti::iris_plus_derived();
    let g = py.detach(|| ade.map_record(lon, dt, &ceti)).py()?;
    let n = lon.len();
    let mut rows = vec![0.0; n * 6];
    for (c, name) in turb::vehicles::GUST_SIGNALS.iter().enumerate() {
        for (k, v) in g.channel(name).py()?.iter().enumerate() {
            rows[k * 6 + c] = *v;
        }
    }
    let record = turb::ade::records::IrisAdeRecord::new(&ade);
    let text = serde_json::to_string(&record).map_err(|e| value_error(e.to_string()))?;
    let dict = py.import("json")?.call_method1("loads", (text,))?.cast_into::<PyDict>()?;
    Ok((matrix_array(py, n, 6, rows)?, dict))
}
