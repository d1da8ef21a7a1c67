//! Rust vectors handed to numpy without a copy: numpy takes ownership of the buffer.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;

/// A 1-D float64 array owning `v`.
pub fn vec_array(py: Python<'_>, v: Vec<f64>) -> Bound<'_, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// An `(n, N)` C-ordered float64 array owning `frames` (no copy: `Vec<[f64; N]>` is already
/// that layout).
pub fn frames_array<const N: usize>(
    py: Python<'_>,
    frames: Vec<[f64; N]>,
) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let n = frames.len();
    let flat = frames.into_flattened();
    let a = Array2::from_shape_vec((n, N), flat)
        .map_err(|e| crate::errors::value_error(e.to_string()))?;
    Ok(a.into_pyarray(py))
}

/// An `(rows, cols)` C-ordered float64 array owning `flat` (row-major).
pub fn matrix_array(
    py: Python<'_>,
    rows: usize,
    cols: usize,
    flat: Vec<f64>,
) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let a = Array2::from_shape_vec((rows, cols), flat)
        .map_err(|e| crate::errors::value_error(e.to_string()))?;
    Ok(a.into_pyarray(py))
}

/// A faer matrix as a C-ordered float64 array (copied: faer stores columns).
pub fn faer_array<'py>(
    py: Python<'py>,
    m: &turb::lti::Matrix,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat = (0..m.nrows()).flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)])).collect();
    matrix_array(py, m.nrows(), m.ncols(), flat)
}

/// A 2-D array (any strides) as a faer matrix; errors name the argument.
pub fn to_faer(name: &str, a: numpy::PyReadonlyArray2<'_, f64>) -> PyResult<turb::lti::Matrix> {
    let v = a.as_array();
    let (r, c) = v.dim();
    if let Some(((i, j), x)) = v.indexed_iter().find(|(_, x)| !x.is_finite()) {
        return Err(crate::errors::value_error(format!(
            "{name}: entry ({i}, {j}) is not finite ({x})"
        )));
    }
    Ok(turb::lti::Matrix::from_fn(r, c, |i, j| v[(i, j)]))
}

/// A 1-D float64 numpy array.
pub type Vector<'py> = Bound<'py, PyArray1<f64>>;
/// A 2-D float64 numpy array.
pub type Array<'py> = Bound<'py, PyArray2<f64>>;
/// A record: `(time, values, channel names)`.
pub type Record<'py> = (Vector<'py>, Array<'py>, Vec<String>);
