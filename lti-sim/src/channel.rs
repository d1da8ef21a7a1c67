//! The per-channel discrete recursion every state-space method reduces to:
//! `y[k] = C x[k] + H eta[k]`, `x[k+1] = A_d x[k] + G eta[k]`, `eta ~ N(0, I)`,
//! with at most [`MAX_STATES`] states, two outputs and `MAX_STATES` noise inputs, in fixed
//! arrays so the per-sample step allocates nothing.
//!
//! The gust generators' state-space methods (`turb-filters`) and the CETI histories
//! (`turb-ceti`) both step one of these per noise channel, each fed by its own seeded stream
//! ([`crate::NoiseSource::channel`]).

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
    /// The Cholesky factor of the stationary covariance, once a carry has computed it.
    chol: Option<Factor>,
}

/// A lower-triangular factor of order <= [`MAX_STATES`].
type Factor = [[f64; MAX_STATES]; MAX_STATES];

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
            chol: None,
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
    /// many [`DiscreteChannel::step`] calls: it is the batch kernel of [`ChannelBatch`] with
    /// one lane (orders and noise dimensions unrolled at compile time, the AVX2 compilation
    /// where the CPU has it), whose operations per lane are the step's, in its order.
    pub fn run_block(&mut self, eta: &[f64], out: &mut [[f64; 6]], outputs: &[usize]) {
        let mut x = self.x;
        let lanes = Lanes { ch: self, x: &mut x, lanes: 1 };
        run_block(lanes, eta, out.as_flattened_mut(), 6, outputs, crate::batch::detect_avx2());
        self.x = x;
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
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "discrete pole magnitude (the step makes the recursion unstable)",
                "< 1",
                l.norm(),
            )));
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

    /// Takes over the state of `old` (the same channel at other parameters) in normalized
    /// form: `x = L_new L_old^-1 x_old`, with `L` the Cholesky factors of the two stationary
    /// covariances (`P = L L'`). A state distributed as `old`'s stationary law is then
    /// distributed as this channel's, so a change of parameters causes no variance jump; a
    /// pure intensity change (`P_new = k^2 P_old`) scales the state, and so the output, by
    /// `k` at once. Cholesky factors are continuous in `P`: a small change of parameters
    /// moves the state a little. Errors: different orders, or a covariance that is not
    /// positive definite.
    pub fn carry_state_from(&mut self, old: &DiscreteChannel) -> Result<()> {
        if old.n != self.n {
            return Err(LtiError::Dimension {
                name: "carried channel state",
                expected: format!("{} states", self.n),
                got: format!("{} states", old.n),
            });
        }
        let l_old = match old.chol {
            Some(l) => l,
            None => old.stationary_cholesky()?,
        };
        let l_new = self.stationary_cholesky()?;
        self.chol = Some(l_new);
        let n = self.n;
        // z = L_old^-1 x_old (forward substitution), x = L_new z
        let mut z = [0.0; MAX_STATES];
        for i in 0..n {
            let mut acc = old.x[i];
            for j in 0..i {
                acc -= l_old[i][j] * z[j];
            }
            z[i] = acc / l_old[i][i];
        }
        for (i, (xi, row)) in self.x.iter_mut().zip(&l_new).enumerate().take(n) {
            *xi = row.iter().zip(&z).take(i + 1).map(|(l, z)| l * z).sum();
        }
        Ok(())
    }
}

impl DiscreteChannel {
    /// The Cholesky factor of the stationary covariance `P = A_d P A_d' + G G'`, solved in
    /// fixed arrays: the `n (n + 1) / 2` unknowns `P_ij, i <= j` of the symmetric
    /// Kronecker system `P_ij - sum_kl a_ik a_jl P_kl = (G G')_ij` by Gaussian elimination
    /// with partial pivoting (at most 10 x 10), then Cholesky. No allocation: a carry runs
    /// every step of a changing flight state. An unstable or singular recursion shows as a
    /// singular system or a covariance that is not positive definite, both errors.
    // The symmetric packing and the Kronecker entries are index arithmetic on two indices.
    #[allow(clippy::needless_range_loop)]
    fn stationary_cholesky(&self) -> Result<Factor> {
        let n = self.n;
        let mut index = [[0usize; MAX_STATES]; MAX_STATES];
        let mut m = 0;
        for i in 0..n {
            for j in i..n {
                (index[i][j], index[j][i]) = (m, m);
                m += 1;
            }
        }
        const M: usize = MAX_STATES * (MAX_STATES + 1) / 2;
        let mut sys = [[0.0; M + 1]; M];
        for i in 0..n {
            for j in i..n {
                let row = &mut sys[index[i][j]];
                row[index[i][j]] += 1.0;
                for k in 0..n {
                    for l in 0..n {
                        row[index[k][l]] -= self.ad[i][k] * self.ad[j][l];
                    }
                }
                row[M] = (0..self.q).map(|e| self.g[i][e] * self.g[j][e]).sum();
            }
        }
        let p_vec = solve_small(&mut sys, m)?;
        let mut p = [[0.0; MAX_STATES]; MAX_STATES];
        for i in 0..n {
            for j in 0..n {
                p[i][j] = p_vec[index[i][j]];
            }
        }
        cholesky(&p, n)
    }
}

/// Solves the `m x m` system held in `sys` (the right-hand side in the last column) by
/// Gaussian elimination with partial pivoting; a zero or non-finite pivot is an error.
// Row `r` is updated from row `col` of the same array: indices, not two borrows.
#[allow(clippy::needless_range_loop)]
fn solve_small<const C: usize>(sys: &mut [[f64; C]], m: usize) -> Result<[f64; C]> {
    let rhs = C - 1;
    for col in 0..m {
        let pivot = (col..m)
            .max_by(|&a, &b| sys[a][col].abs().total_cmp(&sys[b][col].abs()))
            .expect("a non-empty range");
        let value = sys[pivot][col];
        if !(value.is_finite() && value != 0.0) {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "stationary covariance system pivot (the recursion is not stable)",
                "finite and not zero",
                value,
            )));
        }
        sys.swap(col, pivot);
        for r in col + 1..m {
            let f = sys[r][col] / sys[col][col];
            if f != 0.0 {
                for c in col..m {
                    sys[r][c] -= f * sys[col][c];
                }
                sys[r][rhs] -= f * sys[col][rhs];
            }
        }
    }
    let mut x = [0.0; C];
    for r in (0..m).rev() {
        let acc = (r + 1..m).fold(sys[r][rhs], |acc, c| acc - sys[r][c] * x[c]);
        x[r] = acc / sys[r][r];
    }
    Ok(x)
}

/// The lower Cholesky factor of the symmetric positive definite `p` of order `n <= 4`.
fn cholesky(p: &Factor, n: usize) -> Result<Factor> {
    let mut l = [[0.0; MAX_STATES]; MAX_STATES];
    for i in 0..n {
        for j in 0..=i {
            let acc = p[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>();
            if i == j {
                if !(acc > 0.0 && acc.is_finite()) {
                    return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                        "stationary covariance pivot (Cholesky)",
                        "> 0 (a positive definite covariance)",
                        acc,
                    )));
                }
                l[i][i] = acc.sqrt();
            } else {
                l[i][j] = acc / l[j][j];
            }
        }
    }
    Ok(l)
}

/// Many realizations of one [`DiscreteChannel`] stepped together, lanes contiguous
/// (structure of arrays): state `i` of lane `l` at `i * lanes + l`.
///
/// Each lane performs the operations of [`DiscreteChannel::step`] in the same order
/// (`y_i = sum_j c_ij x_j + sum_j h_ij eta_j`, accumulated from zero in index order; then the
/// state likewise), with vector instructions across lanes that never reorder one lane's sum: lane `l` equals a scalar channel fed the
/// same normals, bit for bit. Lanes go through a block of steps eight at a time with their
/// states in registers; the block loop is compiled twice (portable and AVX2, chosen once at
/// construction when the CPU has AVX2), with the same bits.
#[derive(Debug, Clone)]
pub struct ChannelBatch {
    ch: DiscreteChannel,
    lanes: usize,
    x: Vec<f64>,
    /// Run the AVX2 compilation of the block loop (chosen once, when the CPU has it).
    avx2: bool,
}

impl ChannelBatch {
    /// `lanes` copies of `ch`, every state zero (set them with
    /// [`ChannelBatch::set_lane_state`]). `lanes` must be at least 1, and the channel must
    /// have a noise input (a block's length is counted in normals).
    pub fn new(ch: &DiscreteChannel, lanes: usize) -> Result<Self> {
        if ch.q == 0 {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "noise inputs of a batched channel",
                ">= 1",
                0.0,
            )));
        }
        if lanes == 0 {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "lanes", ">= 1", 0.0,
            )));
        }
        // MAX_STATES rows whatever the order: the unrolled step reads N <= MAX_STATES rows
        let len = MAX_STATES.checked_mul(lanes).ok_or(LtiError::InvalidParameter(
            turb_names::InvalidParameter::new(
                "lanes (buffer size overflows)",
                "a product with the channel order that fits in memory",
                lanes as f64,
            ),
        ))?;
        Ok(Self { ch: ch.clone(), lanes, x: vec![0.0; len], avx2: crate::batch::detect_avx2() })
    }

    /// Number of lanes.
    pub fn lanes(&self) -> usize {
        self.lanes
    }
    /// Number of standard normals one step of one lane consumes.
    pub fn noise_dim(&self) -> usize {
        self.ch.q
    }
    /// Number of outputs per lane.
    pub fn n_outputs(&self) -> usize {
        self.ch.o
    }
    /// State `i` of lane `lane`.
    pub fn state(&self, lane: usize, i: usize) -> f64 {
        self.x[i * self.lanes + lane]
    }
    /// Sets the state of lane `lane` (the first n entries of `x` are used).
    pub fn set_lane_state(&mut self, lane: usize, x: &[f64]) {
        for (i, &v) in x.iter().take(self.ch.n).enumerate() {
            self.x[i * self.lanes + lane] = v;
        }
    }

    /// Runs `eta.len() / (q lanes)` steps of every lane. `eta` holds the standard normals
    /// step by step (`eta[(s q + j) lanes + l]` is normal `j` of step `s` of lane `l`);
    /// output `k` of step `s` goes to `out[(s width + outputs[k]) lanes + l]`, so that
    /// several channels can fill one `steps x width x lanes` block.
    ///
    /// # Panics
    /// If `out` is shorter than the steps need or an output row is `>= width`.
    pub fn run_block(&mut self, eta: &[f64], out: &mut [f64], width: usize, outputs: &[usize]) {
        let lanes = Lanes { ch: &self.ch, x: &mut self.x, lanes: self.lanes };
        run_block(lanes, eta, out, width, outputs, self.avx2);
    }
}

/// A channel's matrices and the states of `lanes` copies of it (state `i` of lane `l` at
/// `x[i lanes + l]`): what the block kernel works on, for a batch or (one lane) a scalar
/// channel.
struct Lanes<'a> {
    ch: &'a DiscreteChannel,
    x: &'a mut [f64],
    lanes: usize,
}

/// The block kernel: the AVX2 compilation when `avx2` (the caller has checked the CPU),
/// else the portable one; the same bits either way.
fn run_block(l: Lanes, eta: &[f64], out: &mut [f64], width: usize, outputs: &[usize], avx2: bool) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        // SAFETY: `avx2` is true only when the CPU reports AVX2 (`detect_avx2`).
        return unsafe { run_block_avx2(l, eta, out, width, outputs) };
    }
    let _ = avx2;
    run_block_any(l, eta, out, width, outputs)
}

/// [`run_block_any`] compiled for AVX2: four lanes per instruction, the same separate
/// multiplies and adds in the same order, so the same bits.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn run_block_avx2(l: Lanes, eta: &[f64], out: &mut [f64], width: usize, outputs: &[usize]) {
    run_block_any(l, eta, out, width, outputs)
}

/// The block loop in the instruction set of its caller.
#[inline(always)]
fn run_block_any(l: Lanes, eta: &[f64], out: &mut [f64], width: usize, outputs: &[usize]) {
    match l.ch.q {
        1 => run_block_q::<1>(l, eta, out, width, outputs),
        2 => run_block_q::<2>(l, eta, out, width, outputs),
        3 => run_block_q::<3>(l, eta, out, width, outputs),
        _ => run_block_q::<4>(l, eta, out, width, outputs),
    }
}

/// Dispatches on the order once per block: loops of compile-time length 1-4 unroll.
#[inline(always)]
fn run_block_q<const Q: usize>(
    l: Lanes,
    eta: &[f64],
    out: &mut [f64],
    width: usize,
    outputs: &[usize],
) {
    match l.ch.n {
        1 => run_block_n::<1, Q>(l, eta, out, width, outputs),
        2 => run_block_n::<2, Q>(l, eta, out, width, outputs),
        3 => run_block_n::<3, Q>(l, eta, out, width, outputs),
        _ => run_block_n::<4, Q>(l, eta, out, width, outputs),
    }
}

#[inline(always)]
fn run_block_n<const N: usize, const Q: usize>(
    mut l: Lanes,
    eta: &[f64],
    out: &mut [f64],
    width: usize,
    outputs: &[usize],
) {
    assert!(outputs.iter().take(l.ch.o).all(|&o| o < width), "output row outside the block");
    let full = l.lanes / LANES_PER_PASS * LANES_PER_PASS;
    for l0 in (0..full).step_by(LANES_PER_PASS) {
        run_lanes::<N, Q, LANES_PER_PASS>(&mut l, l0, eta, out, (width, outputs));
    }
    for l0 in full..l.lanes {
        run_lanes::<N, Q, 1>(&mut l, l0, eta, out, (width, outputs));
    }
}

/// Lanes `l0..l0 + W` through every step of the block, their states in registers.
#[inline(always)]
fn run_lanes<const N: usize, const Q: usize, const W: usize>(
    l: &mut Lanes,
    l0: usize,
    eta: &[f64],
    out: &mut [f64],
    (width, outputs): (usize, &[usize]),
) {
    let (q, lanes, ch) = (Q, l.lanes, l.ch);
    let load = |v: &[f64], row: usize| -> [f64; W] {
        v[row * lanes + l0..row * lanes + l0 + W].try_into().expect("lane pass")
    };
    let mut x = [[0.0; W]; N];
    for (j, xj) in x.iter_mut().enumerate() {
        *xj = load(l.x, j);
    }
    for (s, es) in eta.chunks_exact(q * lanes).enumerate() {
        let mut e = [[0.0; W]; Q];
        for (j, ej) in e.iter_mut().enumerate() {
            *ej = load(es, j);
        }
        for (k, &o) in outputs.iter().enumerate().take(ch.o) {
            let y = combine::<N, Q, W>(&ch.c[k], &x, &ch.h[k], &e);
            let at = (s * width + o) * lanes + l0;
            out[at..at + W].copy_from_slice(&y);
        }
        let mut next = [[0.0; W]; N];
        for (i, xi) in next.iter_mut().enumerate() {
            *xi = combine::<N, Q, W>(&ch.ad[i], &x, &ch.g[i], &e);
        }
        x = next;
    }
    for (j, xj) in x.iter().enumerate() {
        l.x[j * lanes + l0..j * lanes + l0 + W].copy_from_slice(xj);
    }
}

/// Lanes processed together by [`ChannelBatch`] (two AVX2 registers per row).
const LANES_PER_PASS: usize = 8;

/// `sum_j a_j x_j + sum_j b_j e_j` per lane, accumulated from zero in index order (the
/// scalar step's order), separate multiplies and adds.
#[inline(always)]
fn combine<const N: usize, const Q: usize, const W: usize>(
    a: &[f64; MAX_STATES],
    x: &[[f64; W]; N],
    b: &[f64; MAX_STATES],
    e: &[[f64; W]; Q],
) -> [f64; W] {
    let mut acc = [0.0; W];
    for j in 0..N {
        for l in 0..W {
            acc[l] += a[j] * x[j][l];
        }
    }
    for j in 0..Q {
        for l in 0..W {
            acc[l] += b[j] * e[j][l];
        }
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;

    /// For every order (n, q) and one or two outputs, lane by lane, the portable and the
    /// AVX2 compilation of the batch equal the scalar channel fed the same normals, bit
    /// for bit (11 lanes: one pass of eight and three single lanes).
    #[test]
    fn both_compilations_equal_the_scalar_channel() {
        let mut next = crate::test_data::uniforms(7);
        let (lanes, steps) = (11usize, 37usize);
        for (n, q, o) in [(1, 1, 1), (2, 1, 2), (3, 2, 1), (4, 4, 2), (2, 3, 2)] {
            let m = |r: usize, c: usize, s: f64, next: &mut dyn FnMut() -> f64| {
                Matrix::from_fn(r, c, |_, _| s * next())
            };
            let (ad, g) = (m(n, n, 0.4, &mut next), m(n, q, 1.0, &mut next));
            let (c, h) = (m(o, n, 1.0, &mut next), m(o, q, 1.0, &mut next));
            let ch = DiscreteChannel::new(&ad, &g, &c, &h).unwrap();
            let eta: Vec<f64> = (0..steps * q * lanes).map(|_| next()).collect();
            let x0: Vec<Vec<f64>> = (0..lanes).map(|_| (0..n).map(|_| next()).collect()).collect();
            let (width, outputs) = (3, [2usize, 0]);
            let run = |avx2: bool| {
                let mut b = ChannelBatch::new(&ch, lanes).unwrap();
                b.avx2 = avx2;
                for (l, x) in x0.iter().enumerate() {
                    b.set_lane_state(l, x);
                }
                let mut out = vec![0.0; steps * width * lanes];
                b.run_block(&eta, &mut out, width, &outputs);
                out
            };
            let portable = run(false);
            if crate::batch::detect_avx2() {
                let vector = run(true);
                assert!(vector.iter().zip(&portable).all(|(a, b)| a.to_bits() == b.to_bits()));
            }
            for (l, x) in x0.iter().enumerate() {
                let mut scalar = ch.clone();
                scalar.x[..n].copy_from_slice(x);
                for s in 0..steps {
                    let mut e = [0.0; MAX_STATES];
                    for (j, ej) in e.iter_mut().enumerate().take(q) {
                        *ej = eta[(s * q + j) * lanes + l];
                    }
                    let mut y = [0.0; 2];
                    scalar.step(&e, &mut y);
                    for (k, &row) in outputs.iter().enumerate().take(o) {
                        let got = portable[(s * width + row) * lanes + l];
                        assert_eq!(got.to_bits(), y[k].to_bits(), "n {n} q {q} lane {l} step {s}");
                    }
                }
            }
        }
    }
}
