//! Streaming simulation of a discrete system, one sample at a time.
//!
//! The stepper packs `[[A, B], [C, D]]` into one column-major `(n + p) x (n + m)` array and
//! computes `[x[k+1]; y[k]] = M [x[k]; u[k]]` as column updates (axpy, four columns per
//! pass). Axpy loops vectorize without reassociating floating-point sums, so the result is
//! the same on every machine and equal, bit for bit, to [`crate::lsim()`] (which calls this
//! stepper).
//! No allocation happens per step: a real-time loop can call [`DiscreteStepper::step`]
//! directly. For a 1-6 state forming filter this plain loop beats a general matrix library;
//! for larger models it is still within a small factor of peak for one right-hand side.

use crate::error::{LtiError, Result};
use crate::matrix::check_finite_slice;
use crate::state_space::StateSpace;

/// A discrete system ready to be stepped: holds the packed matrices and the state.
#[derive(Debug, Clone)]
pub struct DiscreteStepper {
    n: usize,
    m: usize,
    p: usize,
    /// Column-major `(n + p) x (n + m)`: columns of `[A; C]` then of `[B; D]`.
    packed: Vec<f64>,
    /// `[x; u]`.
    z: Vec<f64>,
    /// `[x_next; y]`.
    out: Vec<f64>,
}

impl DiscreteStepper {
    /// A stepper for a discrete system, state zero. A continuous system is an error
    /// (discretize it with [`crate::c2d()`] first).
    pub fn new(sys: &StateSpace) -> Result<Self> {
        if !sys.is_discrete() {
            return Err(LtiError::WrongDomain { operation: "DiscreteStepper", needed: "discrete" });
        }
        let (n, m, p) = (sys.n_states(), sys.n_inputs(), sys.n_outputs());
        let rows = n + p;
        let mut packed = vec![0.0; rows * (n + m)];
        for j in 0..n + m {
            for i in 0..rows {
                packed[j * rows + i] = match (i < n, j < n) {
                    (true, true) => sys.a()[(i, j)],
                    (true, false) => sys.b()[(i, j - n)],
                    (false, true) => sys.c()[(i - n, j)],
                    (false, false) => sys.d()[(i - n, j - n)],
                };
            }
        }
        Ok(Self { n, m, p, packed, z: vec![0.0; n + m], out: vec![0.0; rows] })
    }

    /// Number of states.
    pub fn n_states(&self) -> usize {
        self.n
    }
    /// Number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.m
    }
    /// Number of outputs.
    pub fn n_outputs(&self) -> usize {
        self.p
    }

    /// Current state `x[k]`.
    pub fn state(&self) -> &[f64] {
        &self.z[..self.n]
    }

    /// Sets the state; wrong length or non-finite entries are errors.
    pub fn set_state(&mut self, x: &[f64]) -> Result<()> {
        if x.len() != self.n {
            return Err(LtiError::Dimension {
                name: "x0",
                expected: format!("{} states", self.n),
                got: x.len().to_string(),
            });
        }
        check_finite_slice("x0", x)?;
        self.z[..self.n].copy_from_slice(x);
        Ok(())
    }

    /// Resets the state to zero.
    pub fn reset(&mut self) {
        self.z.fill(0.0);
    }

    /// One step: writes `y[k] = C x[k] + D u[k]` into `y` and advances to
    /// `x[k+1] = A x[k] + B u[k]`.
    ///
    /// # Panics
    /// If `u.len() != n_inputs()` or `y.len() != n_outputs()` (a programming error in a
    /// real-time loop, checked once per call by slice indexing; no allocation).
    #[inline]
    pub fn step(&mut self, u: &[f64], y: &mut [f64]) {
        let (n, m) = (self.n, self.m);
        assert!(u.len() == m && y.len() == self.p, "step: input or output length mismatch");
        self.z[n..].copy_from_slice(u);
        let rows = self.out.len();
        if rows == 0 {
            return; // no state and no output: nothing to compute
        }
        self.out.fill(0.0);
        // Four columns per pass: a quarter of the loads and stores of `out`, same
        // vectorized axpy shape. The summation order is fixed, so results are reproducible.
        let mut cols = self.packed.chunks_exact(4 * rows);
        let mut zs = self.z.chunks_exact(4);
        for (c4, z4) in (&mut cols).zip(&mut zs) {
            let (c0, rest) = c4.split_at(rows);
            let (c1, rest) = rest.split_at(rows);
            let (c2, c3) = rest.split_at(rows);
            let (z0, z1, z2, z3) = (z4[0], z4[1], z4[2], z4[3]);
            for i in 0..rows {
                self.out[i] += (c0[i] * z0 + c1[i] * z1) + (c2[i] * z2 + c3[i] * z3);
            }
        }
        for (col, &zj) in cols.remainder().chunks_exact(rows).zip(zs.remainder()) {
            for (o, &c) in self.out.iter_mut().zip(col) {
                *o += c * zj;
            }
        }
        self.z[..n].copy_from_slice(&self.out[..n]);
        y.copy_from_slice(&self.out[n..]);
    }
}
