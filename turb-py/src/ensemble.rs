//! Batched Monte Carlo from Python: `GustConfig.batch` (a `GustBatch`: many realizations
//! stepped together, each lane the numbers of `GustConfig.generator` of its realization)
//! and `GustConfig.ensemble` (turb-ensemble's statistics across realizations, optionally of
//! a vehicle's gust response, with standard errors). Computed without the GIL.

use crate::arrays::{matrix_array, vec_array};
use crate::errors::{IntoPyResult, value_error};
use crate::signal::WelchOptions;
use numpy::{PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use turb::ensemble::{EnsembleConfig, EnsembleStatistics};
use turb::filters::ValidGustConfig;
use turb::lti::{Discretization, c2d};
use turb::vehicles::LinearVehicle;

/// Many gust realizations stepped together: `step()` gives a `(6, lanes)` array (rows
/// `u v w p q r`, column `k` realization `first + k`), `fill(n)` an `(n, 6, lanes)` array.
/// Lane `k` equals `GustConfig.generator(first + k)` bit for bit.
#[pyclass(module = "turb._turb")]
pub struct GustBatch {
    inner: turb::filters::GustBatch,
}

/// A batch of `lanes` realizations from `first` (state-space methods only).
pub fn batch(cfg: &ValidGustConfig, lanes: usize, first: u64) -> PyResult<GustBatch> {
    check_bytes(&format!("batch({lanes})"), lanes as f64 * 8.0 * (4096.0 + 64.0))?;
    Ok(GustBatch { inner: cfg.batch(first, lanes).py()? })
}

fn check_bytes(what: &str, bytes: f64) -> PyResult<()> {
    crate::limits::limits().check(what, bytes, &format!("{bytes:.0} B")).py()
}

#[pymethods]
impl GustBatch {
    /// Number of lanes (realizations).
    #[getter]
    fn lanes(&self) -> usize {
        self.inner.lanes()
    }

    /// The next step of every lane: a `(6, lanes)` array.
    ///
    /// The array is numpy's own (`PyArray::zeros`, numpy's allocator) and filled in place:
    /// no Rust buffer handed over, no container object.
    fn step<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let out = numpy::PyArray2::<f64>::zeros(py, [6, self.inner.lanes()], false);
        // SAFETY: the array is new, C-contiguous and referenced nowhere else yet, so no other
        // view of its buffer exists while it is written (numpy's borrow tracking, a global
        // table, would only cost time here).
        let flat = unsafe { out.as_slice_mut() }.expect("a new array is contiguous");
        self.inner.step_batch(flat);
        Ok(out)
    }

    /// The next `n` steps of every lane: an `(n, 6, lanes)` array, new, or `out` (a
    /// writable C-contiguous float64 array of that shape) filled in place and returned, for
    /// a loop that reuses one buffer.
    ///
    /// A new array is numpy's (`numpy.zeros`): numpy's allocator asks the kernel for huge
    /// pages for a large array (`madvise(MADV_HUGEPAGE)`), so its first touch costs one page
    /// fault per 2 MiB instead of per 4 KiB, which made a Rust `Vec` handed to numpy half as
    /// fast as a reused buffer (measured: 26-31 against 60-68 M realization-steps/s).
    #[pyo3(signature = (n, out=None))]
    fn fill<'py>(
        &mut self,
        py: Python<'py>,
        n: usize,
        out: Option<Bound<'py, numpy::PyArray3<f64>>>,
    ) -> PyResult<Bound<'py, numpy::PyArray3<f64>>> {
        let lanes = self.inner.lanes();
        let out = match out {
            Some(out) => {
                let shape = out.shape().to_vec();
                if shape != [n, 6, lanes] {
                    return Err(value_error(format!(
                        "out: shape {shape:?}, expected [{n}, 6, {lanes}] (n, components, lanes)"
                    )));
                }
                if !out.is_c_contiguous() {
                    return Err(value_error("out: not C-contiguous".to_string()));
                }
                out
            }
            None => {
                let count = n
                    .checked_mul(6 * lanes)
                    .ok_or_else(|| value_error(format!("fill({n}): too many samples")))?;
                check_bytes(&format!("fill({n}) of {lanes} lanes"), count as f64 * 8.0)?;
                numpy::PyArray3::<f64>::zeros(py, [n, 6, lanes], false)
            }
        };
        {
            let mut rw = out.try_readwrite().map_err(|e| value_error(format!("out: {e}")))?;
            let flat =
                rw.as_slice_mut().map_err(|_| value_error("out: not C-contiguous".to_string()))?;
            let inner = &mut self.inner;
            py.detach(|| inner.fill_batch(flat)).py()?;
        }
        Ok(out)
    }
}

/// The options of `GustConfig.ensemble`.
pub struct EnsembleOptions<'a> {
    /// A vehicle driven by the gusts (ZOH-discretized at the gusts' dt).
    pub vehicle: Option<&'a LinearVehicle>,
    /// First realization number.
    pub first_realization: u64,
    /// Leading steps left out of every statistic.
    pub discard_steps: usize,
    /// Lanes per batch.
    pub lanes: usize,
    /// Welch options (SciPy's), for the PSDs.
    pub welch: Option<WelchOptions>,
    /// Thread count.
    pub threads: Option<usize>,
}

/// Runs the ensemble and returns its statistics as a dict of arrays.
pub fn ensemble<'py>(
    py: Python<'py>,
    cfg: &ValidGustConfig,
    n_steps: usize,
    realizations: usize,
    o: EnsembleOptions<'_>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut e = EnsembleConfig::new(cfg.clone(), n_steps, realizations)
        .first_realization(o.first_realization)
        .discard_steps(o.discard_steps)
        .lanes(o.lanes);
    if let Some(v) = o.vehicle {
        let sys = v.gust_system().py()?;
        e = e.system(c2d(&sys, cfg.config().dt, Discretization::Zoh).py()?);
    }
    if let Some(w) = &o.welch {
        e = e.welch(w.params()?);
    }
    if let Some(t) = o.threads {
        e = e.threads(t);
    }
    let valid = e.check().py()?;
    check_bytes(&format!("ensemble of {realizations} realizations"), valid.memory_bytes() as f64)?;
    let stats = crate::interrupt::interruptible(py, |stop| valid.run_until(stop))?.py()?;
    statistics_dict(py, &stats)
}

/// `names`, `units`, per-channel `mean`, `mean_standard_error`, `rms`,
/// `rms_standard_error`, `(R, p)` `realization_means` and `realization_mean_squares`, and
/// with Welch options `frequency_hz`, `(p, bins)` `psd` and `psd_standard_error`.
fn statistics_dict<'py>(py: Python<'py>, s: &EnsembleStatistics) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let ch = &s.channels;
    let col = |f: &dyn Fn(&turb::ensemble::ChannelStatistics) -> f64| {
        ch.iter().map(f).collect::<Vec<f64>>()
    };
    d.set_item("names", ch.iter().map(|c| c.name.clone()).collect::<Vec<_>>())?;
    d.set_item("units", ch.iter().map(|c| c.unit.clone()).collect::<Vec<_>>())?;
    d.set_item("realizations", s.realizations)?;
    d.set_item("steps_used", s.steps_used)?;
    d.set_item("dt", s.dt_s)?;
    d.set_item("mean", vec_array(py, col(&|c| c.mean.value)))?;
    d.set_item("mean_standard_error", vec_array(py, col(&|c| c.mean.standard_error)))?;
    d.set_item("rms", vec_array(py, col(&|c| c.rms.value)))?;
    d.set_item("rms_standard_error", vec_array(py, col(&|c| c.rms.standard_error)))?;
    let per_realization = |f: &dyn Fn(&turb::ensemble::ChannelStatistics) -> &Vec<f64>| {
        let flat = (0..s.realizations).flat_map(|r| ch.iter().map(move |c| f(c)[r])).collect();
        matrix_array(py, s.realizations, ch.len(), flat)
    };
    d.set_item("realization_means", per_realization(&|c| &c.realization_means)?)?;
    d.set_item("realization_mean_squares", per_realization(&|c| &c.realization_mean_squares)?)?;
    if let Some(first) = ch.first().and_then(|c| c.psd.as_ref()) {
        let bins = first.mean.len();
        let psd = |f: &dyn Fn(&turb::ensemble::PsdStatistics) -> &Vec<f64>| {
            let flat = ch
                .iter()
                .flat_map(|c| c.psd.as_ref().map_or(&[][..], |p| &f(p)[..]).to_vec())
                .collect();
            matrix_array(py, ch.len(), bins, flat)
        };
        d.set_item("frequency_hz", vec_array(py, first.frequency_hz.clone()))?;
        d.set_item("psd", psd(&|p| &p.mean)?)?;
        d.set_item("psd_standard_error", psd(&|p| &p.standard_error)?)?;
        d.set_item("n_segments", first.n_segments)?;
    }
    Ok(d)
}
