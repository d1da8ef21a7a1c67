//! The per-channel discrete recursion every state-space method reduces to:
//! `y[k] = C x[k] + H eta[k]`, `x[k+1] = A_d x[k] + G eta[k]`, `eta ~ N(0, I)`,
//! with at most [`MAX_STATES`] states, two outputs and `MAX_STATES` noise inputs, in fixed
//! arrays so the per-sample step allocates nothing.
//!
//! The gust generators' state-space methods (`turb-filters`) and the CETI histories
//! (`turb-ceti`) both step one of these per noise channel, each fed by its own seeded stream
//! ([`crate::noise::channel_rng`]).

use crate::error::{LtiError, Result};
use crate::{Matrix, covariance_factor, solve_discrete_lyapunov};

/// Largest channel order: von Karman v (3 states) plus the r filter (1).
pub const MAX_STATES: usize = 4;

/// One noise channel's discrete system.
#[derive(Debug, Clone, PartialEq)]
pub struct DiscreteChannel {
    n: usize,
    q: usize,
    o: usize,
    ad: [[f64; MAX_STATES]; MAX_STATES],
    g: [[f64; MAX_STATES]; MAX_STATES],
    c: [[f64; MAX_STATES]; 2],
    h: [[f64; MAX_STATES]; 2],
    x: [f64; MAX_STATES],
}

impl DiscreteChannel {
    /// From matrices: `ad` n x n, `g` n x q, `c` o x n, `h` o x q (o <= 2, n, q <= 4).
    pub fn new(ad: &Matrix, g: &Matrix, c: &Matrix, h: &Matrix) -> Result<Self> {
        let (n, q, o) = (ad.nrows(), g.ncols(), c.nrows());
        if n > MAX_STATES
            || q > MAX_STATES
            || o > 2
            || g.nrows() != n
            || c.ncols() != n
            || h.nrows() != o
            || h.ncols() != q
        {
            return Err(LtiError::Dimension {
                name: "noise channel",
                expected: format!(
                    "at most {MAX_STATES} states and noises, 2 outputs, consistent shapes"
                ),
                got: format!(
                    "{n} states, {q} noises, {o} outputs (g {}x{}, c {}x{}, h {}x{})",
                    g.nrows(),
                    g.ncols(),
                    c.nrows(),
                    c.ncols(),
                    h.nrows(),
                    h.ncols()
                ),
            });
        }
        let mut ch = Self {
            n,
            q,
            o,
            ad: [[0.0; MAX_STATES]; MAX_STATES],
            g: [[0.0; MAX_STATES]; MAX_STATES],
            c: [[0.0; MAX_STATES]; 2],
            h: [[0.0; MAX_STATES]; 2],
            x: [0.0; MAX_STATES],
        };
        for i in 0..n {
            for j in 0..n {
                ch.ad[i][j] = ad[(i, j)];
            }
            for j in 0..q {
                ch.g[i][j] = g[(i, j)];
            }
        }
        for i in 0..o {
            for j in 0..n {
                ch.c[i][j] = c[(i, j)];
            }
            for j in 0..q {
                ch.h[i][j] = h[(i, j)];
            }
        }
        Ok(ch)
    }

    /// Number of standard normals one step consumes.
    pub fn noise_dim(&self) -> usize {
        self.q
    }
    /// Number of states.
    pub fn n_states(&self) -> usize {
        self.n
    }
    /// Current state.
    pub fn state(&self) -> &[f64] {
        &self.x[..self.n]
    }
    /// Sets the state (length n).
    pub fn set_state(&mut self, x: &[f64]) {
        self.x[..self.n].copy_from_slice(&x[..self.n]);
    }

    /// One step with standard normals `eta` (length >= q); writes the o outputs to `y`.
    ///
    /// Dispatches once on the order to a copy with the state loops unrolled at compile
    /// time: the order is 1-4, and runtime-length loops that short cost more than the
    /// arithmetic.
    #[inline(always)]
    pub fn step(&mut self, eta: &[f64; MAX_STATES], y: &mut [f64; 2]) {
        match self.n {
            1 => self.step_n::<1>(eta, y),
            2 => self.step_n::<2>(eta, y),
            3 => self.step_n::<3>(eta, y),
            _ => self.step_n::<4>(eta, y),
        }
    }

    #[inline(always)]
    fn step_n<const N: usize>(&mut self, eta: &[f64; MAX_STATES], y: &mut [f64; 2]) {
        let q = self.q;
        for (i, yi) in y.iter_mut().enumerate().take(self.o) {
            let mut acc = 0.0;
            for j in 0..N {
                acc += self.c[i][j] * self.x[j];
            }
            for (hij, ej) in self.h[i].iter().zip(eta).take(q) {
                acc += hij * ej;
            }
            *yi = acc;
        }
        let mut xn = [0.0; MAX_STATES];
        for (i, xi) in xn.iter_mut().enumerate().take(N) {
            let mut acc = 0.0;
            for j in 0..N {
                acc += self.ad[i][j] * self.x[j];
            }
            for (gij, ej) in self.g[i].iter().zip(eta).take(q) {
                acc += gij * ej;
            }
            *xi = acc;
        }
        self.x = xn;
    }

    /// Runs `eta.len() / q` steps with the standard normals `eta` (step-major, q per step),
    /// writing output `k` of step `s` to `out[s][outputs[k]]`. The same numbers as that
    /// many [`DiscreteChannel::step`] calls.
    pub fn run_block(&mut self, eta: &[f64], out: &mut [[f64; 6]], outputs: &[usize]) {
        match self.n {
            1 => self.run_block_n::<1>(eta, out, outputs),
            2 => self.run_block_n::<2>(eta, out, outputs),
            3 => self.run_block_n::<3>(eta, out, outputs),
            _ => self.run_block_n::<4>(eta, out, outputs),
        }
    }

    fn run_block_n<const N: usize>(
        &mut self,
        eta: &[f64],
        out: &mut [[f64; 6]],
        outputs: &[usize],
    ) {
        let q = self.q;
        let mut e = [0.0; MAX_STATES];
        let mut y = [0.0; 2];
        for (es, o) in eta.chunks_exact(q).zip(out.iter_mut()) {
            e[..q].copy_from_slice(es);
            self.step_n::<N>(&e, &mut y);
            for (k, &i) in outputs.iter().enumerate() {
                o[i] = y[k];
            }
        }
    }

    fn mats(&self) -> (Matrix, Matrix, Matrix, Matrix) {
        let ad = Matrix::from_fn(self.n, self.n, |i, j| self.ad[i][j]);
        let g = Matrix::from_fn(self.n, self.q, |i, j| self.g[i][j]);
        let c = Matrix::from_fn(self.o, self.n, |i, j| self.c[i][j]);
        let h = Matrix::from_fn(self.o, self.q, |i, j| self.h[i][j]);
        (ad, g, c, h)
    }

    /// Stationary state covariance `P = A_d P A_d' + G G'` (an error if `A_d` is unstable).
    pub fn stationary_covariance(&self) -> Result<Matrix> {
        let (ad, g, _, _) = self.mats();
        let eig = crate::state_space::eigenvalues(&ad)?;
        if let Some(l) = eig.iter().find(|l| l.norm() >= 1.0) {
            return Err(LtiError::InvalidParameter {
                name: "discrete pole magnitude (the step makes the recursion unstable)",
                requirement: "< 1",
                value: l.norm(),
            });
        }
        solve_discrete_lyapunov(&ad, &(&g * g.transpose()))
    }

    /// Predicted output variances `diag(C P C' + H H')` of the stationary sequence.
    pub fn predicted_variance(&self) -> Result<Vec<f64>> {
        let p = self.stationary_covariance()?;
        let (_, _, c, h) = self.mats();
        let v = &(&(&c * &p) * c.transpose()) + &(&h * h.transpose());
        Ok((0..self.o).map(|i| v[(i, i)]).collect())
    }

    /// A factor of the stationary covariance, to start the state in the stationary law.
    pub fn stationary_factor(&self) -> Result<Matrix> {
        covariance_factor(&self.stationary_covariance()?)
    }
}
