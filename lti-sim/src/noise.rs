//! Covariance-exact discretization of a linear system driven by continuous white noise.
//!
//! For `x' = A x + G w` with `w` white of intensity `W` (autocorrelation `W delta(tau)`),
//! the exactly sampled process obeys `x[k+1] = A_d x[k] + e[k]` with
//! `A_d = e^{AT}` and `e[k] ~ N(0, Q_d)`,
//! `Q_d = int_0^T e^{As} G W G' e^{A's} ds`.
//! Van Loan (1978, "Computing integrals involving the matrix exponential", IEEE TAC 23(3))
//! gets both from one exponential: with `M = [[-A, G W G'], [0, A']] T`,
//! `exp(M) = [[., F12], [0, F22]]`, `A_d = F22'` and `Q_d = A_d F12`.
//!
//! The sampled sequence then has the continuous process's covariance at every lag `k T`,
//! whatever the step: no `T / tau` bias as with ZOH-held or Tustin-filtered noise.

use crate::error::{LtiError, Result};
use crate::expm::expm;
use crate::matrix::{Matrix, block, check_finite, check_positive, check_shape, put};
use faer::{Mat, Side};

/// `(A_d, Q_d)` for `x' = A x + G w`, `w` of intensity `w_intensity` (m x m, symmetric),
/// sampled at `dt` seconds (Van Loan). `Q_d` is symmetrized before it is returned.
pub fn discretize_noise(
    a: &Matrix,
    g: &Matrix,
    w_intensity: &Matrix,
    dt: f64,
) -> Result<(Matrix, Matrix)> {
    check_positive("dt", dt)?;
    let n = a.nrows();
    check_shape("a", a, n, n)?;
    let m = g.ncols();
    check_shape("g", g, n, m)?;
    check_shape("w_intensity", w_intensity, m, m)?;
    for (name, x) in [("a", a), ("g", g), ("w_intensity", w_intensity)] {
        check_finite(name, x)?;
    }
    let q = &(g * w_intensity) * g.transpose();
    let mut big = Matrix::zeros(2 * n, 2 * n);
    put(&mut big, 0, 0, &(a * faer::Scale(-dt)));
    put(&mut big, 0, n, &(&q * faer::Scale(dt)));
    put(&mut big, n, n, &(a.transpose().to_owned() * faer::Scale(dt)));
    let e = expm(&big)?;
    let ad = block(&e, n, n, n, n).transpose().to_owned();
    let qd = &ad * block(&e, 0, n, n, n);
    let qd = Mat::from_fn(n, n, |i, j| 0.5 * (qd[(i, j)] + qd[(j, i)]));
    Ok((ad, qd))
}

/// A factor `L` with `L L' = Q` of a symmetric positive semi-definite matrix, for drawing
/// `e = L eta`, `eta ~ N(0, I)`.
///
/// Uses the symmetric eigendecomposition (`L = U sqrt(max(lambda, 0))`), which, unlike
/// Cholesky, accepts the singular covariances of noise that drives several states through
/// one channel. Eigenvalues below `-1e-10 max|lambda|` mean `Q` is not PSD: an error.
pub fn covariance_factor(q: &Matrix) -> Result<Matrix> {
    let n = q.nrows();
    check_shape("q", q, n, n)?;
    check_finite("q", q)?;
    if n == 0 {
        return Ok(Matrix::zeros(0, 0));
    }
    let evd = q
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| LtiError::NoConvergence("symmetric eigendecomposition"))?;
    let (u, s) = (evd.U(), evd.S());
    let big = (0..n).map(|i| s[i].abs()).fold(0.0, f64::max);
    let mut l = Matrix::zeros(n, n);
    for j in 0..n {
        let lam = s[j];
        if lam < -1e-10 * big {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "q (covariance) eigenvalue",
                "positive semi-definite",
                lam,
            )));
        }
        let r = lam.max(0.0).sqrt();
        for i in 0..n {
            l[(i, j)] = u[(i, j)] * r;
        }
    }
    Ok(l)
}
