//! Linear systems with SciPy's names and layouts: `c2d` (`scipy.signal.cont2discrete` for
//! `zoh`, `foh` and `bilinear` / `tustin`) and `lsim` (`scipy.signal.lsim` on a uniform
//! grid, `interp=True` = first-order hold). Arrays are 2-D here; the Python layer shapes
//! array-likes and squeezes as SciPy does. Simulated without the GIL.

use crate::arrays::{Array, faer_array, matrix_array, to_faer};
use crate::errors::{IntoPyResult, parse, value_error};
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use turb::lti::{Discretization, Interpolation, StateSpace, c2d as discretize, lsim as simulate};

/// `(Ad, Bd, Cd, Dd, dt)`, as `scipy.signal.cont2discrete` returns it.
type Discrete<'py> = (Array<'py>, Array<'py>, Array<'py>, Array<'py>, f64);

/// The continuous system `x' = A x + B u`, `y = C x + D u` from four 2-D arrays.
fn system(
    a: PyReadonlyArray2<'_, f64>,
    b: PyReadonlyArray2<'_, f64>,
    c: PyReadonlyArray2<'_, f64>,
    d: PyReadonlyArray2<'_, f64>,
) -> PyResult<StateSpace> {
    StateSpace::new(to_faer("A", a)?, to_faer("B", b)?, to_faer("C", c)?, to_faer("D", d)?).py()
}

/// `(Ad, Bd, Cd, Dd, dt)`: the discretization of `(A, B, C, D)` at step `dt` (s) by `method`
/// (`zoh`, `foh`, `bilinear` / `tustin`; `alpha` is SciPy's `gbt` and not offered), equal to
/// `scipy.signal.cont2discrete`.
#[pyfunction]
#[pyo3(signature = (a, b, c, d, dt, method="zoh"))]
pub fn c2d<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
    c: PyReadonlyArray2<'py, f64>,
    d: PyReadonlyArray2<'py, f64>,
    dt: f64,
    method: &str,
) -> PyResult<Discrete<'py>> {
    let method: Discretization = parse(method)?;
    let sys = system(a, b, c, d)?;
    let order = sys.n_states() + sys.n_inputs() + sys.n_outputs();
    let bytes = turb::lti::matrix::dense_work_bytes(order);
    let detail = format!("sixteen {order} x {order} matrices of the dense algorithms");
    crate::limits::limits().check(&format!("c2d of order {order}"), bytes, &detail).py()?;
    let s = py.detach(|| discretize(&sys, dt, method)).py()?;
    Ok((
        faer_array(py, s.a())?,
        faer_array(py, s.b())?,
        faer_array(py, s.c())?,
        faer_array(py, s.d())?,
        dt,
    ))
}

/// `(yout, xout)`: the response of `(A, B, C, D)` to the inputs `u` (`(len(t), m)`,
/// C-ordered) at the uniformly spaced times `t` (s) from the state `x0` (zeros if `None`),
/// with the input held (`interp="zoh"`) or linear between samples (`"foh"`, SciPy's
/// `interp=True`). `yout` is `(len(t), p)`, `xout` `(len(t), n)`, both without a copy.
#[pyfunction]
#[pyo3(signature = (a, b, c, d, u, t, x0=None, interp="foh"))]
#[allow(clippy::too_many_arguments)]
pub fn lsim<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
    c: PyReadonlyArray2<'py, f64>,
    d: PyReadonlyArray2<'py, f64>,
    u: PyReadonlyArray2<'py, f64>,
    t: PyReadonlyArray1<'py, f64>,
    x0: Option<PyReadonlyArray1<'py, f64>>,
    interp: &str,
) -> PyResult<(Array<'py>, Array<'py>)> {
    let interp: Interpolation = parse(interp)?;
    let sys = system(a, b, c, d)?;
    let (u, t) = (u.as_slice()?, t.as_slice()?);
    let x0 = x0.as_ref().map(|x| x.as_slice()).transpose()?;
    if let Some(x) = x0
        && x.len() != sys.n_states()
    {
        return Err(value_error(format!(
            "X0 has {} entries for {} states",
            x.len(),
            sys.n_states()
        )));
    }
    let (n, p, rows) = (sys.n_states(), sys.n_outputs(), t.len());
    crate::limits::limits()
        .check(
            "the simulation",
            rows as f64 * (n + p) as f64 * 8.0,
            &format!("{rows} samples x ({n} states + {p} outputs)"),
        )
        .py()?;
    let r = py.detach(|| simulate(&sys, u, t, x0, interp)).py()?;
    Ok((matrix_array(py, rows, p, r.outputs)?, matrix_array(py, rows, n, r.states)?))
}
