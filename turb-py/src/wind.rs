//! The wind environment from Python: `WindConfig` (turbulence following the flight state,
//! mean wind and shear, 1-cosine gusts), its whole-path `record` and the streaming
//! `WindEnvironment` for a simulator loop. The numbers are those of `turb wind` with the
//! same options: the same library calls in the same order.

use crate::arrays::{frames_array, vec_array};
use crate::errors::{IntoPyResult, parse};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use turb::filters::{Method, RateSigns};
use turb::lti::NoiseOptions;
use turb::spectra::{Exceedance, IntensityOptions, LengthUnit, Model, Severity, Specification};
use turb::wind::{
    AngleUnit, Axis, DiscreteGust, FlightPhase, FlightState, ShearLaw, Trajectory, ValidWindConfig,
    WindOptions, WindSample,
};

/// Bytes a record holds per step: the library's sample (about 200 B) and the arrays.
const RECORD_BYTES_PER_STEP: f64 = 200.0 + 17.0 * 8.0;

/// The wind environment's configuration: turbulence of `model` whose intensities and scale
/// lengths follow each step's height (`w20` or `severity`; `exceedance` above 2000 ft),
/// `span` (rotor diameter), step `dt` (s), a state-space `method`, `seed` (of the stream
/// `common_noise`, default `wind`, that of `turb wind`), the mean wind
/// (`mean_wind` at 20 ft, default the W20; from `wind_from_deg`, clockwise from north) with
/// its profile (`shear`: `none`, `log` with `flight_phase` `c` or `other`, `power` with
/// `shear_exponent`), the hover `airspeed_floor`, and 1-cosine `discrete_gusts` as
/// `(axis, amplitude, length, start_s)` tuples in body axes. Lengths and speeds in `units`
/// (`"ft"` or `"m"`), everywhere, inputs and outputs.
#[pyclass(module = "turb._turb", frozen)]
pub struct WindConfig {
    inner: ValidWindConfig,
    units: LengthUnit,
}

#[pymethods]
impl WindConfig {
    #[new]
    #[pyo3(signature = (model, *, span, dt, spec="mil-f-8785c", w20=None, severity=None,
        exceedance=None, method="zoh", seed=0, signs="+q-r", wind_from_deg=0.0,
        mean_wind=None, shear="none", flight_phase="c", shear_exponent=1.0 / 7.0,
        airspeed_floor=None, discrete_gusts=Vec::new(), units="ft", common_noise=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        model: &str,
        span: f64,
        dt: f64,
        spec: &str,
        w20: Option<f64>,
        severity: Option<&str>,
        exceedance: Option<&str>,
        method: &str,
        seed: u64,
        signs: &str,
        wind_from_deg: f64,
        mean_wind: Option<f64>,
        shear: &str,
        flight_phase: &str,
        shear_exponent: f64,
        airspeed_floor: Option<f64>,
        discrete_gusts: Vec<(String, f64, f64, f64)>,
        units: &str,
        common_noise: Option<&str>,
    ) -> PyResult<Self> {
        let units: LengthUnit = parse(units)?;
        let intensity = IntensityOptions {
            spec: parse::<Specification>(spec)?,
            w20,
            severity: severity.map(parse::<Severity>).transpose()?,
            exceedance: exceedance.map(parse::<Exceedance>).transpose()?,
            span,
            units,
        };
        let options = WindOptions {
            mean_wind,
            wind_direction: wind_from_deg,
            shear: parse::<ShearLaw>(shear)?,
            flight_phase: parse::<FlightPhase>(flight_phase)?,
            shear_exponent,
            discrete_gust: discrete_gusts
                .iter()
                .map(|(axis, amplitude, length, start)| {
                    Ok(DiscreteGust {
                        axis: parse::<Axis>(axis)?,
                        amplitude: *amplitude,
                        length: *length,
                        start_s: *start,
                    })
                })
                .collect::<PyResult<_>>()?,
            airspeed_floor,
            method: parse::<Method>(method)?,
            noise: NoiseOptions { seed, common_noise: common_noise.map(String::from) },
            signs: parse::<RateSigns>(signs)?,
            ..WindOptions::new(parse::<Model>(model)?, intensity)
        };
        let cfg = options.config(dt, turb::wind::WIND_STREAM).py()?;
        Ok(Self { inner: cfg.check().py()?, units })
    }

    /// The wind along a path: one step per entry of the equal-length arrays `height`
    /// (above ground), `airspeed` (true, relative to the air mass), `phi`, `theta`, `psi`
    /// (3-2-1 attitude in `angles`, `"rad"` or `"deg"`), for `realization`. A dict of arrays:
    /// `time` (s), `body` and `ned` (n, 3) wind (the air's velocity over the ground), `rates`
    /// (n, 3) `p q r` (rad/s, body), `sigma` and `length` (n, 3) the turbulence parameters
    /// used, `airspeed_used`, `mean_wind` (n,) and `floored` (n,) bool.
    #[pyo3(signature = (height, airspeed, phi, theta, psi, *, realization=0, angles="rad"))]
    #[allow(clippy::too_many_arguments)]
    fn record<'py>(
        &self,
        py: Python<'py>,
        height: PyReadonlyArray1<'py, f64>,
        airspeed: PyReadonlyArray1<'py, f64>,
        phi: PyReadonlyArray1<'py, f64>,
        theta: PyReadonlyArray1<'py, f64>,
        psi: PyReadonlyArray1<'py, f64>,
        realization: u64,
        angles: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        let n = height.len()?;
        crate::limits::limits()
            .check(
                &format!("wind record of {n} steps"),
                n as f64 * RECORD_BYTES_PER_STEP,
                &format!("{n} steps x {RECORD_BYTES_PER_STEP} B"),
            )
            .py()?;
        let dt = self.inner.config().dt_s;
        let time: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let cols = [height, airspeed, phi, theta, psi].map(|a| a.as_array().to_vec());
        let columns = [&time[..], &cols[0], &cols[1], &cols[2], &cols[3], &cols[4]];
        let path =
            Trajectory::from_columns(columns, self.units, parse::<AngleUnit>(angles)?).py()?;
        let inner = &self.inner;
        let samples = py.detach(|| inner.record(realization, path.states())).py()?;
        let d = self.samples_dict(py, &samples)?;
        d.set_item("time", vec_array(py, time))?;
        Ok(d)
    }

    /// A streaming environment for `realization`, started in the stationary law of the
    /// first flight state (`height`, `airspeed`, attitude in rad).
    #[pyo3(signature = (height, airspeed, phi=0.0, theta=0.0, psi=0.0, *, realization=0))]
    fn environment(
        &self,
        height: f64,
        airspeed: f64,
        phi: f64,
        theta: f64,
        psi: f64,
        realization: u64,
    ) -> PyResult<WindEnvironment> {
        let first = flight_state(self.units, [height, airspeed, phi, theta, psi]);
        let env = self.inner.environment(realization, &first).py()?;
        Ok(WindEnvironment { inner: env, units: self.units })
    }

    /// The step, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.config().dt_s
    }

    /// `"ft"` or `"m"`.
    #[getter]
    fn units(&self) -> &'static str {
        self.units.symbol()
    }

    /// The mean wind at 20 ft (6.1 m) the profile uses (length unit / s).
    #[getter]
    fn mean_wind_20ft(&self) -> f64 {
        self.units.from_feet(self.inner.mean_wind_20ft_ft_s())
    }
}

/// The flight state of `[height, airspeed, phi, theta, psi]` (length unit, rad) in ft.
fn flight_state(units: LengthUnit, [h, v, phi, theta, psi]: [f64; 5]) -> FlightState {
    let ft = units.to_feet(1.0);
    FlightState {
        height_ft: h * ft,
        airspeed_ft_s: v * ft,
        phi_rad: phi,
        theta_rad: theta,
        psi_rad: psi,
    }
}

impl WindConfig {
    fn samples_dict<'py>(
        &self,
        py: Python<'py>,
        samples: &[WindSample],
    ) -> PyResult<Bound<'py, PyDict>> {
        let f = self.units.from_feet(1.0);
        let scaled = |x: [f64; 3]| x.map(|v| v * f);
        let d = PyDict::new(py);
        let frames = |g: &dyn Fn(&WindSample) -> [f64; 3]| samples.iter().map(g).collect();
        d.set_item("body", frames_array(py, frames(&|s| scaled(s.body_ft_s)))?)?;
        d.set_item("ned", frames_array(py, frames(&|s| scaled(s.ned_ft_s)))?)?;
        d.set_item("rates", frames_array(py, frames(&|s| s.rates_rad_s))?)?;
        d.set_item("sigma", frames_array(py, frames(&|s| scaled(s.sigma_ft_s)))?)?;
        d.set_item("length", frames_array(py, frames(&|s| scaled(s.length_ft)))?)?;
        let column = |g: &dyn Fn(&WindSample) -> f64| samples.iter().map(g).collect::<Vec<_>>();
        d.set_item("airspeed_used", vec_array(py, column(&|s| s.airspeed_used_ft_s * f)))?;
        d.set_item("mean_wind", vec_array(py, column(&|s| s.mean_wind_ft_s * f)))?;
        let floored: Vec<bool> = samples.iter().map(|s| s.floored).collect();
        d.set_item("floored", PyArray1::from_vec(py, floored))?;
        Ok(d)
    }
}

/// The wind environment stepped by a simulator: `step(height, airspeed, phi, theta, psi)`
/// (attitude in rad) gives this step's wind and advances. The same numbers as
/// `WindConfig.record` of its realization along the same states.
#[pyclass(module = "turb._turb")]
pub struct WindEnvironment {
    inner: turb::wind::WindEnvironment,
    units: LengthUnit,
}

#[pymethods]
impl WindEnvironment {
    /// The wind at this step for the flight state, then one step on: a dict with `body`,
    /// `ned` (3,) wind (length unit / s), `rates` (3,) `p q r` (rad/s), `sigma`, `length` (3,),
    /// `airspeed_used`, `mean_wind` and `floored`.
    #[pyo3(signature = (height, airspeed, phi=0.0, theta=0.0, psi=0.0))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        height: f64,
        airspeed: f64,
        phi: f64,
        theta: f64,
        psi: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let s = flight_state(self.units, [height, airspeed, phi, theta, psi]);
        let w = self.inner.step(&s).py()?;
        let f = self.units.from_feet(1.0);
        let scaled = |x: [f64; 3]| vec_array(py, x.map(|v| v * f).to_vec());
        let d = PyDict::new(py);
        d.set_item("body", scaled(w.body_ft_s))?;
        d.set_item("ned", scaled(w.ned_ft_s))?;
        d.set_item("rates", vec_array(py, w.rates_rad_s.to_vec()))?;
        d.set_item("sigma", scaled(w.sigma_ft_s))?;
        d.set_item("length", scaled(w.length_ft))?;
        d.set_item("airspeed_used", w.airspeed_used_ft_s * f)?;
        d.set_item("mean_wind", w.mean_wind_ft_s * f)?;
        d.set_item("floored", w.floored)?;
        Ok(d)
    }

    /// Steps taken so far.
    #[getter]
    fn steps(&self) -> usize {
        self.inner.steps()
    }
}
