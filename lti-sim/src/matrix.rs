//! Small helpers between row-major nested `Vec`s (the file format) and faer matrices,
//! plus input validation shared by every constructor.

use crate::error::{LtiError, Result};
use faer::Mat;

/// Dense real matrix used throughout the crate (faer, column-major).
pub type Matrix = Mat<f64>;

/// Builds a matrix from row-major rows; every row must have `ncols` entries.
///
/// `ncols` is needed so that matrices with zero rows keep their column count.
pub fn from_rows(name: &'static str, rows: &[Vec<f64>], ncols: usize) -> Result<Matrix> {
    for (i, row) in rows.iter().enumerate() {
        if row.len() != ncols {
            return Err(LtiError::Dimension {
                name,
                expected: format!("{ncols} columns in every row"),
                got: format!("{} columns in row {i}", row.len()),
            });
        }
    }
    let m = Mat::from_fn(rows.len(), ncols, |i, j| rows[i][j]);
    check_finite(name, &m)?;
    Ok(m)
}

/// Row-major copy of a matrix, the inverse of [`from_rows`].
pub fn to_rows(m: &Matrix) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect()).collect()
}

/// Rejects NaN and infinite entries, naming the first one.
pub fn check_finite(name: &'static str, m: &Matrix) -> Result<()> {
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            let v = m[(i, j)];
            if !v.is_finite() {
                return Err(LtiError::NonFinite { name, row: i, col: j, value: v });
            }
        }
    }
    Ok(())
}

/// Rejects a NaN or infinite entry of a slice, naming its index.
pub fn check_finite_slice(name: &'static str, v: &[f64]) -> Result<()> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(LtiError::NonFinite { name, row: i, col: 0, value: v[i] }),
        None => Ok(()),
    }
}

/// Checks that `m` is `rows x cols`.
pub fn check_shape(name: &'static str, m: &Matrix, rows: usize, cols: usize) -> Result<()> {
    if m.nrows() != rows || m.ncols() != cols {
        return Err(LtiError::Dimension {
            name,
            expected: format!("{rows} x {cols}"),
            got: format!("{} x {}", m.nrows(), m.ncols()),
        });
    }
    Ok(())
}

/// Checks that a time step (or any strictly positive scalar) is finite and > 0, and a
/// normal number (at least `f64::MIN_POSITIVE`, 2.2e-308): a subnormal step has lost its
/// precision, and `dt / 2` of a Tustin map would round it again.
pub fn check_positive(name: &'static str, value: f64) -> Result<()> {
    if !(value.is_finite() && value >= f64::MIN_POSITIVE) {
        return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
            name,
            "finite and > 0 (a normal number, >= 2.2e-308)",
            value,
        )));
    }
    Ok(())
}

/// An upper estimate of the bytes the dense algorithms of this crate hold for matrices of
/// order `n` (expm by scaling and squaring with its Pade terms, the real Schur form, the
/// Bartels-Stewart Lyapunov solve, c2d's augmented block and pole mirroring): sixteen
/// `n x n` f64 matrices. Judge it against a memory cap before building a large model.
pub fn dense_work_bytes(n: usize) -> f64 {
    16.0 * 8.0 * (n as f64) * (n as f64)
}

/// Checks that a scalar is finite and >= 0.
pub fn check_non_negative(name: &'static str, value: f64) -> Result<()> {
    turb_names::non_negative(name, value)?;
    Ok(())
}

/// The 1-norm (maximum absolute column sum), the norm Higham's expm works with.
pub fn norm_1(m: &Matrix) -> f64 {
    (0..m.ncols()).map(|j| (0..m.nrows()).map(|i| m[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// Solves `a x = b` by LU with partial pivoting; `what` names `a` in the error.
///
/// Singularity is judged by the reciprocal condition estimate `min |u_ii| / max |u_ii|`
/// against `n * eps`; a singular `a` is an error rather than a matrix of infinities.
pub fn solve(a: &Matrix, b: &Matrix, what: &'static str) -> Result<Matrix> {
    use faer::linalg::solvers::Solve;
    let n = a.nrows();
    if n == 0 {
        return Ok(b.clone());
    }
    let lu = a.partial_piv_lu();
    let u = lu.U();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..n {
        let d = u[(i, i)].abs();
        lo = lo.min(d);
        hi = hi.max(d);
    }
    if hi <= 0.0 || hi.is_nan() || lo <= hi * (n as f64) * f64::EPSILON {
        return Err(LtiError::Singular { what });
    }
    let x = lu.solve(b);
    check_finite_or_singular(&x, what)?;
    Ok(x)
}

fn check_finite_or_singular(m: &Matrix, what: &'static str) -> Result<()> {
    if m.col_iter().any(|c| c.iter().any(|v| !v.is_finite())) {
        return Err(LtiError::Singular { what });
    }
    Ok(())
}

/// Identity matrix of size n.
pub fn eye(n: usize) -> Matrix {
    Mat::identity(n, n)
}

/// Copies `src` into `dst` at offset (r0, c0).
pub fn put(dst: &mut Matrix, r0: usize, c0: usize, src: &Matrix) {
    for j in 0..src.ncols() {
        for i in 0..src.nrows() {
            dst[(r0 + i, c0 + j)] = src[(i, j)];
        }
    }
}

/// The block `rows x cols` of `m` starting at (r0, c0), as an owned matrix.
pub fn block(m: &Matrix, r0: usize, c0: usize, rows: usize, cols: usize) -> Matrix {
    Mat::from_fn(rows, cols, |i, j| m[(r0 + i, c0 + j)])
}

/// Largest absolute entry of `a - b` divided by max(1, largest absolute entry of `b`).
pub fn rel_diff(a: &Matrix, b: &Matrix) -> f64 {
    let mut num = 0.0f64;
    let mut den = 1.0f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            num = num.max((a[(i, j)] - b[(i, j)]).abs());
            den = den.max(b[(i, j)].abs());
        }
    }
    num / den
}
