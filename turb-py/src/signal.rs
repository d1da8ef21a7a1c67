//! Spectral analysis with SciPy's definitions and defaults (`scipy.signal.welch`, `csd`,
//! `coherence`; see turb-analysis): one-dimensional records here, the Python layer handles
//! `axis` and array-likes. Computed without the GIL.

use crate::arrays::{Vector, vec_array};
use crate::errors::{IntoPyResult, parse, value_error};
use numpy::{Complex64, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use turb::analysis::{Average, Detrend, Scaling, ValidWelch, WelchParams, Window};

/// The Welch options as SciPy spells them; `detrend` is a name or `False`.
#[derive(FromPyObject)]
pub struct WelchOptions {
    fs: f64,
    window: String,
    nperseg: Option<usize>,
    noverlap: Option<usize>,
    nfft: Option<usize>,
    detrend: DetrendArg,
    return_onesided: bool,
    scaling: String,
    average: String,
}

/// `detrend=`: a name, or `False` for none.
#[derive(FromPyObject)]
pub enum DetrendArg {
    /// `False` (or `True`, refused).
    Flag(bool),
    /// `"constant"`, `"linear"`.
    Name(String),
}

impl WelchOptions {
    /// The Welch parameters these options give (SciPy's defaults and spellings).
    pub fn params(&self) -> PyResult<WelchParams> {
        if !(self.fs.is_finite() && self.fs > 0.0) {
            return Err(value_error(format!("fs must be finite and > 0, got {}", self.fs)));
        }
        let detrend = match &self.detrend {
            DetrendArg::Flag(false) => Detrend::None,
            DetrendArg::Flag(true) => {
                return Err(value_error("detrend must be 'constant', 'linear' or False"));
            }
            DetrendArg::Name(s) => parse::<Detrend>(s)?,
        };
        let mut p = WelchParams::new(self.fs)
            .window(parse::<Window>(&self.window)?)
            .nperseg(self.nperseg.unwrap_or(256))
            .detrend(detrend)
            .scaling(parse::<Scaling>(&self.scaling)?)
            .average(parse::<Average>(&self.average)?)
            .onesided(self.return_onesided);
        if let Some(o) = self.noverlap {
            p = p.noverlap(o);
        }
        if let Some(f) = self.nfft {
            p = p.nfft(f);
        }
        Ok(p)
    }
}

/// The checked Welch estimate of `p` for records of `n` samples: its buffers judged against
/// the memory cap first (an `nfft` of 2^30 is refused, not allocated).
fn checked(p: &WelchParams, n: usize) -> PyResult<ValidWelch> {
    let sizes = p.sizes(n).py()?;
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
    let what = format!("the Welch estimate at nfft {} (nperseg {})", sizes.nfft, sizes.nperseg);
    crate::limits::limits()
        .check(&what, sizes.memory_bytes(threads), &format!("FFT buffers of {threads} threads"))
        .py()?;
    p.check(n).py()
}

/// `(f, Pxx)`: Welch's PSD of `x` (SciPy `welch`), frequencies in Hz.
#[pyfunction]
pub fn welch<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    options: WelchOptions,
) -> PyResult<(Vector<'py>, Vector<'py>)> {
    let p = options.params()?;
    let x = x.as_slice()?;
    let v = checked(&p, x.len())?;
    let s = py.detach(|| v.psd(x)).py()?;
    Ok((vec_array(py, s.frequency_hz), vec_array(py, s.values)))
}

/// `(f, Pxy)`: the cross spectral density of `x` and `y` (SciPy `csd`, `conj(X) Y`).
#[pyfunction]
pub fn csd<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    options: WelchOptions,
) -> PyResult<(Vector<'py>, Bound<'py, PyArray1<Complex64>>)> {
    let p = options.params()?;
    let (x, y) = (x.as_slice()?, y.as_slice()?);
    let v = checked(&p, x.len())?;
    let s = py.detach(|| v.csd(x, y)).py()?;
    let values: Vec<Complex64> = s.values.iter().map(|c| Complex64::new(c.re, c.im)).collect();
    Ok((vec_array(py, s.frequency_hz), PyArray1::from_vec(py, values)))
}

/// `(f, Cxy)`: the magnitude-squared coherence `|Pxy|^2 / (Pxx Pyy)` (SciPy `coherence`).
#[pyfunction]
pub fn coherence<'py>(
    py: Python<'py>,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
    options: WelchOptions,
) -> PyResult<(Vector<'py>, Vector<'py>)> {
    let p = options.params()?;
    let (x, y) = (x.as_slice()?, y.as_slice()?);
    let v = checked(&p, x.len())?;
    let s = py.detach(|| v.coherence(x, y)).py()?;
    Ok((vec_array(py, s.frequency_hz), vec_array(py, s.values)))
}

/// `(f, Pxy)` of complex records, two-sided in `fftfreq` order (SciPy's result for complex
/// input): `kind` is `psd` (of `x`; `y` ignored), `csd` or `coherence`.
#[pyfunction]
pub fn welch_complex<'py>(
    py: Python<'py>,
    kind: &str,
    x: PyReadonlyArray1<'py, Complex64>,
    y: PyReadonlyArray1<'py, Complex64>,
    options: WelchOptions,
) -> PyResult<(Vector<'py>, Bound<'py, PyArray1<Complex64>>)> {
    if !matches!(kind, "psd" | "csd" | "coherence") {
        return Err(value_error(format!("kind must be psd, csd or coherence, got {kind}")));
    }
    let p = options.params()?.onesided(false);
    let (x, y) = (x.as_slice()?, y.as_slice()?);
    let v = checked(&p, x.len())?;
    let as_complex = |f: Vec<f64>| f.into_iter().map(|r| Complex64::new(r, 0.0)).collect();
    let (f, values): (Vec<f64>, Vec<Complex64>) = py
        .detach(|| -> turb::analysis::Result<_> {
            Ok(match kind {
                "psd" => {
                    let s = v.psd_complex(x)?;
                    (s.frequency_hz, as_complex(s.values))
                }
                "coherence" => {
                    let s = v.coherence_complex(x, y)?;
                    (s.frequency_hz, as_complex(s.values))
                }
                _ => {
                    let s = v.csd_complex(x, y)?;
                    (s.frequency_hz, s.values)
                }
            })
        })
        .py()?;
    Ok((vec_array(py, f), PyArray1::from_vec(py, values)))
}
