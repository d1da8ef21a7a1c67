//! Turbulence from Python: `Turbulence` (the description: model, MIL-F-8785C / MIL-HDBK-1797
//! intensities and lengths, airspeed, span, ft or m), `GustConfig` (a checked realization:
//! step, method, seed) and the streaming `GustGenerator`. The numbers are those of
//! `turb gust` with the same options: the same library calls in the same order.

use crate::arrays::{Array, Record, Vector, frames_array, vec_array};
use crate::errors::{IntoPyResult, parse, parse_opt, value_error};
use crate::limits::record_samples;
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use turb::filters::{
    GUST_STREAM, Method, RateSigns, RealizationOptions, SINUSOID_BYTES_PER_TERM, ValidGustConfig,
};
use turb::lti::NoiseOptions;
use turb::names::Params;
use turb::spectra::{
    Component, Exceedance, IntensityOptions, LengthUnit, Model, Severity, Specification, Spectra,
    TurbulenceOptions, TurbulenceParams, ValidTurbulence,
};

/// Bytes held per sample by a whole record: the library's record
/// ([`turb::filters::record_bytes_per_sample`]) and the arrays returned (time and six
/// components, 56 B).
fn record_bytes_per_sample(method: Method) -> f64 {
    turb::filters::record_bytes_per_sample(method) + 56.0
}

/// A turbulence description: the spectrum model with its intensities and scale lengths
/// (low altitude from `altitude` and `w20` or `severity`, the exceedance table above 2000
/// ft, the transition between, or `sigma` and `length` given), the true airspeed and the
/// span (rotor diameter), in ft (`units="ft"`: ft, ft/s) or metres (`units="m"`: m, m/s).
#[pyclass(module = "turb._turb", frozen)]
#[derive(Clone)]
pub struct Turbulence {
    model: Model,
    params: TurbulenceParams,
    airspeed: f64,
}

impl Turbulence {
    /// The checked turbulence (model, parameters, airspeed) this description holds.
    pub fn valid(&self) -> ValidTurbulence {
        ValidTurbulence { model: self.model, params: self.params, airspeed: self.airspeed }
    }
}

#[pymethods]
impl Turbulence {
    #[new]
    #[pyo3(signature = (model, *, airspeed, span, spec="mil-f-8785c", altitude=None, w20=None,
        severity=None, exceedance=None, sigma=None, length=None, units="ft"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        model: &str,
        airspeed: f64,
        span: f64,
        spec: &str,
        altitude: Option<f64>,
        w20: Option<f64>,
        severity: Option<&str>,
        exceedance: Option<&str>,
        sigma: Option<f64>,
        length: Option<f64>,
        units: &str,
    ) -> PyResult<Self> {
        let options = TurbulenceOptions {
            model: parse::<Model>(model)?,
            intensity: IntensityOptions {
                spec: parse::<Specification>(spec)?,
                w20,
                severity: parse_opt::<Severity>(severity)?,
                exceedance: parse_opt::<Exceedance>(exceedance)?,
                span,
                units: parse::<LengthUnit>(units)?,
            },
            altitude,
            sigma,
            length,
            airspeed,
        };
        let t = options.check().py()?;
        Ok(Self { model: t.model, params: t.params, airspeed: t.airspeed })
    }

    /// Intensities `[sigma_u, sigma_v, sigma_w]` (length unit per s).
    #[getter]
    fn sigma(&self) -> [f64; 3] {
        self.params.sigma()
    }

    /// Scale lengths `[L_u, L_v, L_w]` (length unit).
    #[getter]
    fn length(&self) -> [f64; 3] {
        self.params.length()
    }

    /// Span (rotor diameter) for the rotational gusts (length unit).
    #[getter]
    fn span(&self) -> f64 {
        self.params.span()
    }

    /// True airspeed (length unit per s).
    #[getter]
    fn airspeed(&self) -> f64 {
        self.airspeed
    }

    /// `"ft"` or `"m"`.
    #[getter]
    fn units(&self) -> &'static str {
        self.params.units().symbol()
    }

    /// The one-sided temporal PSD `Phi(omega)` of `component` (`u v w p q r`) at the
    /// frequencies `omega_rad_s` (rad/s, > 0): (length unit / s)^2 or (rad/s)^2 per rad/s,
    /// `integral_0^inf Phi d omega = sigma^2` (MIL-F-8785C; `Phi(omega) = Phi_spatial(omega /
    /// V) / V`; the one-sided PSD per Hz of `welch` is `2 pi Phi(2 pi f)`).
    fn spectrum<'py>(
        &self,
        py: Python<'py>,
        component: &str,
        omega_rad_s: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Vector<'py>> {
        let c: Component = parse(component)?;
        let s = Spectra::new(self.model, self.params);
        let omega = omega_rad_s.as_array();
        let psd = omega
            .iter()
            .map(|&w| {
                if w.is_finite() && w > 0.0 {
                    s.temporal(c, w, self.airspeed).py()
                } else {
                    Err(value_error(format!("omega_rad_s must be finite and > 0, got {w}")))
                }
            })
            .collect::<PyResult<Vec<f64>>>()?;
        Ok(vec_array(py, psd))
    }

    /// A checked realization of this turbulence: step `dt` (s), `method` (`zoh`, `tustin`,
    /// `recursive`, `exact`, `sinusoids`, `fft`), noise `seed` of the stream `common_noise`
    /// (default `gust`, that of `turb gust`; another command's tag or a scenario source's
    /// `sources.NAME` for a paired comparison), rate-filter `signs` (`+q-r`, `+q+r`, `-q+r`)
    /// and `terms` per channel for `sinusoids`.
    #[pyo3(signature = (*, dt, method="zoh", seed=0, signs="+q-r", terms=2048, common_noise=None))]
    fn config(
        &self,
        dt: f64,
        method: &str,
        seed: u64,
        signs: &str,
        terms: usize,
        common_noise: Option<&str>,
    ) -> PyResult<GustConfig> {
        let options = RealizationOptions {
            method: parse::<Method>(method)?,
            noise: NoiseOptions { seed, common_noise: common_noise.map(String::from) },
            signs: parse::<RateSigns>(signs)?,
            terms,
        };
        let bank = options.setup_bytes();
        crate::limits::limits()
            .check(
                &format!("terms {terms}"),
                bank,
                &format!("{SINUSOID_BYTES_PER_TERM} B per term"),
            )
            .py()?;
        let turbulence =
            ValidTurbulence { model: self.model, params: self.params, airspeed: self.airspeed };
        let cfg = options.config(&turbulence, dt, GUST_STREAM).py()?;
        Ok(GustConfig { cfg })
    }

    fn __repr__(&self) -> String {
        format!(
            "Turbulence({}, sigma={:?}, length={:?}, airspeed={}, units={})",
            self.model,
            self.params.sigma(),
            self.params.length(),
            self.airspeed,
            self.params.units().symbol()
        )
    }
}

/// A checked gust realization (`Turbulence.config`): records, streams, variances.
#[pyclass(module = "turb._turb", frozen)]
#[derive(Clone)]
pub struct GustConfig {
    cfg: ValidGustConfig,
}

impl GustConfig {
    /// The number of samples of a `duration` s record, checked against the memory cap.
    fn record_samples(&self, duration: f64) -> PyResult<usize> {
        let c = self.cfg.config();
        record_samples(duration, c.dt, record_bytes_per_sample(c.method))
    }

    /// Realization `realization` of `n` samples, computed without the GIL.
    fn samples(&self, py: Python<'_>, n: usize, realization: u64) -> PyResult<Vec<[f64; 6]>> {
        py.detach(|| self.cfg.generate(n, realization).map(|g| g.samples)).py()
    }
}

#[pymethods]
impl GustConfig {
    /// Step, s.
    #[getter]
    fn dt(&self) -> f64 {
        self.cfg.config().dt
    }

    /// `(time, gusts, names)`: `time` in s (`k dt`), `gusts` an `(n, 6)` float64 array of
    /// `u v w` (length unit / s) and `p q r` (rad/s), realization `realization` of the
    /// seed's streams, `n = round(duration / dt) + 1`. Equal to `turb gust` with the same
    /// options, bit for bit.
    #[pyo3(signature = (duration, realization=0))]
    fn record<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        realization: u64,
    ) -> PyResult<Record<'py>> {
        let n = self.record_samples(duration)?;
        let samples = self.samples(py, n, realization)?;
        let dt = self.cfg.config().dt;
        let time = (0..n).map(|k| k as f64 * dt).collect();
        let names = ["u", "v", "w", "p", "q", "r"].map(String::from).to_vec();
        Ok((vec_array(py, time), frames_array(py, samples)?, names))
    }

    /// A batch of `lanes` realizations `first_realization ..` stepped together (zoh,
    /// tustin, recursive, exact); lane `k` has the numbers of `generator(first + k)`.
    #[pyo3(signature = (lanes, first_realization=0))]
    fn batch(&self, lanes: usize, first_realization: u64) -> PyResult<crate::ensemble::GustBatch> {
        crate::ensemble::batch(&self.cfg, lanes, first_realization)
    }

    /// Statistics of `realizations` records of `n_steps` steps (realizations
    /// `first_realization ..`), of the gusts or of `vehicle`'s outputs driven by them
    /// (ZOH-discretized, at rest at the start; `discard_steps` leaves a warm-up out): a dict
    /// of per-channel `mean`, `rms` and their standard errors across realizations, the
    /// per-realization values and, with `welch` options, the mean Welch PSD and its
    /// standard error. Identical for any `lanes` and `threads`.
    #[pyo3(signature = (n_steps, realizations, *, vehicle=None, first_realization=0,
        discard_steps=0, lanes=64, welch=None, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn ensemble<'py>(
        &self,
        py: Python<'py>,
        n_steps: usize,
        realizations: usize,
        vehicle: Option<PyRef<'py, crate::vehicles::Vehicle>>,
        first_realization: u64,
        discard_steps: usize,
        lanes: usize,
        welch: Option<crate::signal::WelchOptions>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let options = crate::ensemble::EnsembleOptions {
            vehicle: vehicle.as_ref().map(|v| &v.inner),
            first_realization,
            discard_steps,
            lanes,
            welch,
            threads,
        };
        crate::ensemble::ensemble(py, &self.cfg, n_steps, realizations, options)
    }

    /// A streaming generator of realization `realization` (the same numbers as `record`).
    #[pyo3(signature = (realization=0))]
    fn generator(&self, realization: u64) -> PyResult<GustGenerator> {
        Ok(GustGenerator { inner: self.cfg.generator(realization).py()? })
    }

    /// The predicted variance of `u v w p q r` of this method: of the stationary
    /// discrete recursion (state-space methods), of the line powers (sinusoids), or of an
    /// `n_steps` record (fft, which needs it).
    #[pyo3(signature = (n_steps=None))]
    fn predicted_variance<'py>(
        &self,
        py: Python<'py>,
        n_steps: Option<usize>,
    ) -> PyResult<Vector<'py>> {
        let n = n_steps.unwrap_or(0);
        // fft synthesizes the record: six components and two half-length complex spectra
        crate::limits::limits()
            .check(&format!("n_steps {n}"), n as f64 * 72.0, &format!("{n} samples x 72 B"))
            .py()?;
        let v = py.detach(|| self.cfg.predicted_variance(n)).py()?;
        Ok(vec_array(py, v.to_vec()))
    }

    /// Statistics of realization `realization` of a `duration` s record, computed without
    /// holding the record in Python: per channel `mean`, `std` (population) and `rms`, with
    /// `names`, `units` and the sample count `n`. A pure function of (config, realization):
    /// the unit of work of an ensemble sweep on any executor.
    #[pyo3(signature = (duration, realization=0))]
    fn statistics<'py>(
        &self,
        py: Python<'py>,
        duration: f64,
        realization: u64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let n = self.record_samples(duration)?;
        let samples = self.samples(py, n, realization)?;
        let (mean, std, rms) = moments(&samples);
        let d = PyDict::new(py);
        d.set_item("names", ["u", "v", "w", "p", "q", "r"])?;
        let speed = format!("{}/s", self.cfg.config().params.units().symbol());
        d.set_item("units", [speed.as_str(), &speed, &speed, "rad/s", "rad/s", "rad/s"])?;
        d.set_item("n", n)?;
        d.set_item("mean", mean)?;
        d.set_item("std", std)?;
        d.set_item("rms", rms)?;
        Ok(d)
    }
}

/// Per-channel mean, population standard deviation and RMS, summed in sample order (the
/// same numbers on every machine and executor).
fn moments(samples: &[[f64; 6]]) -> ([f64; 6], [f64; 6], [f64; 6]) {
    let n = samples.len().max(1) as f64;
    let (mut sum, mut sq) = ([0.0; 6], [0.0; 6]);
    for s in samples {
        for c in 0..6 {
            sum[c] += s[c];
            sq[c] += s[c] * s[c];
        }
    }
    let mean = sum.map(|x| x / n);
    let mut dev = [0.0; 6];
    for s in samples {
        for c in 0..6 {
            dev[c] += (s[c] - mean[c]) * (s[c] - mean[c]);
        }
    }
    (mean, dev.map(|x| (x / n).sqrt()), sq.map(|x| (x / n).sqrt()))
}

/// A gust stream, one sample (`step`) or a block (`fill`) at a time: `u v w` (length unit
/// / s), `p q r` (rad/s). The same numbers as `GustConfig.record` of its realization.
#[pyclass(module = "turb._turb")]
pub struct GustGenerator {
    inner: turb::filters::GustGenerator,
}

#[pymethods]
impl GustGenerator {
    /// The next sample `[u, v, w, p, q, r]`.
    fn step<'py>(&mut self, py: Python<'py>) -> Vector<'py> {
        vec_array(py, self.inner.step().to_vec())
    }

    /// The next `n` samples as an `(n, 6)` array (written in place, no copy).
    fn fill<'py>(&mut self, py: Python<'py>, n: usize) -> PyResult<Array<'py>> {
        crate::limits::limits()
            .check(&format!("fill({n})"), n as f64 * 48.0, &format!("{n} samples x 48 B"))
            .py()?;
        let mut block = vec![[0.0; 6]; n];
        let inner = &mut self.inner;
        py.detach(|| inner.fill(&mut block));
        frames_array(py, block)
    }
}
