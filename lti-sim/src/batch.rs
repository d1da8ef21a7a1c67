//! Many realizations of one discrete system stepped together: `N` lanes, one state column
//! per lane.
//!
//! ## The mathematics
//! With the states of the lanes as the columns of `X` (n x N) and their inputs as the
//! columns of `U` (m x N), one step is one matrix-matrix product
//! `[X[k+1]; Y[k]] = [[A, B], [C, D]] [X[k]; U[k]]` with the packed `(n + p) x (n + m)`
//! matrix of [`crate::DiscreteStepper`].
//!
//! ## Layout and bits
//! The caller's inputs and outputs are lane-contiguous (structure of arrays): entry
//! `(i, lane)` is at `i * N + lane`. Inside, states and inputs are kept in blocks of
//! [`LANE_BLOCK`] lanes (each block holding its `(n + m) x LANE_BLOCK` values together). The kernel keeps a tile of output rows times a block
//! of lanes in registers and runs over the columns in groups of four, each lane summing
//! `acc += (m0 z0 + m1 z1) + (m2 z2 + m3 z3)` then the leftover columns one at a time:
//! exactly the association of the scalar stepper, with separate multiplies and adds. The
//! vector instructions work across lanes, never inside one lane's sum, so lane `k` equals a
//! [`crate::DiscreteStepper`] run on lane `k`'s inputs bit for bit, on every machine and for
//! any `N`. (A library GEMM would block the inner dimension and use fused multiply-adds, so
//! its sums would differ from the scalar stepper's in the last bits.)
//!
//! The lane count is padded to a multiple of [`LANE_BLOCK`] inside (the padding lanes are
//! computed and never read; a batch of one lane runs on the scalar stepper instead); the same source is compiled twice (portable and AVX2) and the AVX2 copy is chosen
//! once at construction when the CPU has it. On a CPU with separate multiply and add pipes
//! (AMD Zen: two of each) the unfused kernel can reach the machine's FMA flop rate.

use crate::error::{LtiError, Result};
use crate::matrix::check_finite_slice;
use crate::state_space::StateSpace;
use crate::stepper::{DiscreteStepper, block_entry};

/// Lanes per register block: the internal lane count is rounded up to a multiple of this.
pub const LANE_BLOCK: usize = 8;
/// Output rows per register tile.
const ROW_TILE: usize = 4;
/// Largest lane count accepted (2^24): beyond it the state block alone is gigabytes.
pub const MAX_LANES: usize = 1 << 24;

/// A discrete system stepped for `lanes` independent realizations at once.
#[derive(Debug, Clone)]
pub struct BatchStepper {
    n: usize,
    m: usize,
    p: usize,
    lanes: usize,
    /// Row-major `(n + p) x (n + m)`: rows of `[A, B]` then of `[C, D]`.
    packed: Vec<f64>,
    /// `[X; U]` in lane blocks of `(n + m) x LANE_BLOCK`.
    z: Vec<f64>,
    /// `[X_next; Y]` in lane blocks of `(n + p) x LANE_BLOCK`.
    out: Vec<f64>,
    avx2: bool,
    /// A single lane runs on the scalar stepper (the same association, so the same bits),
    /// which does not pay for a padded block of eight.
    single: Option<DiscreteStepper>,
}

impl BatchStepper {
    /// A batch of `lanes` copies of the discrete system `sys`, every state zero.
    ///
    /// Errors: a continuous system (discretize first), `lanes` 0 or above [`MAX_LANES`],
    /// or buffer sizes that overflow.
    pub fn new(sys: &StateSpace, lanes: usize) -> Result<Self> {
        if !sys.is_discrete() {
            return Err(LtiError::WrongDomain { operation: "BatchStepper", needed: "discrete" });
        }
        if lanes == 0 || lanes > MAX_LANES {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "lanes",
                "between 1 and 2^24",
                lanes as f64,
            )));
        }
        let (n, m, p) = (sys.n_states(), sys.n_inputs(), sys.n_outputs());
        let padded_lanes = lanes.div_ceil(LANE_BLOCK) * LANE_BLOCK;
        let size = |rows: usize| {
            rows.checked_mul(padded_lanes).ok_or(LtiError::InvalidParameter(
                turb_names::InvalidParameter::new(
                    "lanes (buffer size overflows)",
                    "a product with the system order that fits in memory",
                    lanes as f64,
                ),
            ))
        };
        let (z_len, out_len) = (size(n + m)?, size(n + p)?);
        let mut packed = vec![0.0; (n + p) * (n + m)];
        for i in 0..n + p {
            for j in 0..n + m {
                packed[i * (n + m) + j] = block_entry(sys, i, j);
            }
        }
        Ok(Self {
            n,
            m,
            p,
            lanes,
            packed,
            z: vec![0.0; z_len],
            out: vec![0.0; out_len],
            avx2: detect_avx2(),
            single: if lanes == 1 { Some(DiscreteStepper::new(sys)?) } else { None },
        })
    }

    /// Number of lanes (realizations).
    pub fn lanes(&self) -> usize {
        self.lanes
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

    /// Index of row `i` of lane `lane` in a block layout of `rows` rows.
    #[inline(always)]
    fn at(rows: usize, i: usize, lane: usize) -> usize {
        (lane / LANE_BLOCK) * rows * LANE_BLOCK + i * LANE_BLOCK + lane % LANE_BLOCK
    }

    /// State `i` of lane `lane`.
    pub fn state(&self, lane: usize, i: usize) -> f64 {
        if let Some(s) = &self.single {
            return s.state()[i];
        }
        self.z[Self::at(self.n + self.m, i, lane)]
    }

    /// Sets the state of lane `lane` (length n, finite).
    pub fn set_lane_state(&mut self, lane: usize, x: &[f64]) -> Result<()> {
        if lane >= self.lanes || x.len() != self.n {
            return Err(LtiError::Dimension {
                name: "lane state",
                expected: format!("lane < {} and {} states", self.lanes, self.n),
                got: format!("lane {lane}, {} states", x.len()),
            });
        }
        check_finite_slice("x0", x)?;
        if let Some(s) = &mut self.single {
            return s.set_state(x);
        }
        for (i, &v) in x.iter().enumerate() {
            self.z[Self::at(self.n + self.m, i, lane)] = v;
        }
        Ok(())
    }

    /// One step of every lane: `u` holds the inputs (`m x lanes`, entry `(j, lane)` at
    /// `j * lanes + lane`); `y` receives `Y = C X + D U` in the same layout (`p x lanes`);
    /// the states advance to `A X + B U`. No allocation.
    ///
    /// # Panics
    /// If `u.len() != m * lanes` or `y.len() != p * lanes` (a programming error in a loop).
    pub fn step(&mut self, u: &[f64], y: &mut [f64]) {
        let (n, m, p, lanes) = (self.n, self.m, self.p, self.lanes);
        assert!(u.len() == m * lanes && y.len() == p * lanes, "step: input or output length");
        if let Some(s) = &mut self.single {
            return s.step(u, y);
        }
        let (kz, ko) = ((n + m) * LANE_BLOCK, (n + p) * LANE_BLOCK);
        for (b, zb) in self.z.chunks_exact_mut(kz).enumerate() {
            let l0 = b * LANE_BLOCK;
            let width = LANE_BLOCK.min(lanes - l0);
            for j in 0..m {
                zb[(n + j) * LANE_BLOCK..(n + j) * LANE_BLOCK + width]
                    .copy_from_slice(&u[j * lanes + l0..j * lanes + l0 + width]);
            }
        }
        self.multiply();
        for (b, (zb, ob)) in self.z.chunks_exact_mut(kz).zip(self.out.chunks_exact(ko)).enumerate()
        {
            let l0 = b * LANE_BLOCK;
            let width = LANE_BLOCK.min(lanes - l0);
            zb[..n * LANE_BLOCK].copy_from_slice(&ob[..n * LANE_BLOCK]);
            for i in 0..p {
                y[i * lanes + l0..i * lanes + l0 + width]
                    .copy_from_slice(&ob[(n + i) * LANE_BLOCK..(n + i) * LANE_BLOCK + width]);
            }
        }
    }

    fn multiply(&mut self) {
        let k = self.n + self.m;
        if self.avx2 {
            #[cfg(target_arch = "x86_64")]
            // SAFETY: `avx2` is true only when the CPU reports AVX2 (`detect_avx2`).
            unsafe {
                multiply_avx2(&self.packed, k, &self.z, &mut self.out)
            };
        } else {
            multiply(&self.packed, k, &self.z, &mut self.out);
        }
    }
}

/// Whether this CPU runs AVX2 (always false off x86_64).
pub(crate) fn detect_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `out = M z` for row-major `M` (`rows x k`) and `z` in lane blocks (block `b` holds
/// `k x LANE_BLOCK` values at `b * k * LANE_BLOCK`, row `j` at `j * LANE_BLOCK`), tile by tile.
/// Blocks keep one tile's operands contiguous, so large lane counts do not make the rows
/// of `z` collide in the same cache sets (as a power-of-two lane stride would).
#[inline(always)]
fn multiply(packed: &[f64], k: usize, z: &[f64], out: &mut [f64]) {
    let rows = packed.len().checked_div(k).unwrap_or(0);
    let zb = z.chunks_exact(k * LANE_BLOCK);
    for (zb, ob) in zb.zip(out.chunks_exact_mut(rows * LANE_BLOCK)) {
        let mut i = 0;
        while i + ROW_TILE <= rows {
            tile::<ROW_TILE>(packed, k, zb, ob, i);
            i += ROW_TILE;
        }
        for i in i..rows {
            tile::<1>(packed, k, zb, ob, i);
        }
    }
}

/// Rows `i0..i0 + R` of one lane block of `out`, accumulated in registers in the scalar
/// stepper's association.
#[inline(always)]
fn tile<const R: usize>(packed: &[f64], k: usize, z: &[f64], out: &mut [f64], i0: usize) {
    let mut acc = [[0.0f64; LANE_BLOCK]; R];
    let lanes = |j: usize| -> &[f64; LANE_BLOCK] {
        z[j * LANE_BLOCK..(j + 1) * LANE_BLOCK].try_into().expect("lane block")
    };
    let full = k / 4 * 4;
    for j in (0..full).step_by(4) {
        let (z0, z1, z2, z3) = (lanes(j), lanes(j + 1), lanes(j + 2), lanes(j + 3));
        for (r, a) in acc.iter_mut().enumerate() {
            let row = &packed[(i0 + r) * k + j..(i0 + r) * k + j + 4];
            let (m0, m1, m2, m3) = (row[0], row[1], row[2], row[3]);
            for l in 0..LANE_BLOCK {
                a[l] += (m0 * z0[l] + m1 * z1[l]) + (m2 * z2[l] + m3 * z3[l]);
            }
        }
    }
    for j in full..k {
        let zj = lanes(j);
        for (r, a) in acc.iter_mut().enumerate() {
            let mj = packed[(i0 + r) * k + j];
            for l in 0..LANE_BLOCK {
                a[l] += mj * zj[l];
            }
        }
    }
    for (r, a) in acc.iter().enumerate() {
        out[(i0 + r) * LANE_BLOCK..(i0 + r + 1) * LANE_BLOCK].copy_from_slice(a);
    }
}

/// [`multiply`] compiled for AVX2 (four lanes per instruction).
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn multiply_avx2(packed: &[f64], k: usize, z: &[f64], out: &mut [f64]) {
    multiply(packed, k, z, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both compilations give the same bits, and each equals a plain per-lane sum in the
    /// scalar stepper's association.
    #[test]
    fn kernels_equal_the_scalar_association() {
        let mut next = crate::test_data::uniforms(99);
        for (rows, k, stride) in [(1, 1, 8), (5, 7, 16), (47, 47, 24), (44, 45, 8), (3, 4, 8)] {
            let packed: Vec<f64> = (0..rows * k).map(|_| next()).collect();
            let z: Vec<f64> = (0..k * stride).map(|_| next() * 1e3).collect();
            let mut portable = vec![0.0; rows * stride];
            multiply(&packed, k, &z, &mut portable);
            #[cfg(target_arch = "x86_64")]
            if detect_avx2() {
                let mut v = vec![0.0; rows * stride];
                unsafe { multiply_avx2(&packed, k, &z, &mut v) };
                assert!(v.iter().zip(&portable).all(|(a, b)| a.to_bits() == b.to_bits()));
            }
            for i in 0..rows {
                for l in 0..stride {
                    let at = |rows: usize, i: usize| BatchStepper::at(rows, i, l);
                    let c = |j: usize| packed[i * k + j] * z[at(k, j)];
                    let mut acc = 0.0;
                    let mut j = 0;
                    while j + 4 <= k {
                        acc += (c(j) + c(j + 1)) + (c(j + 2) + c(j + 3));
                        j += 4;
                    }
                    while j < k {
                        acc += c(j);
                        j += 1;
                    }
                    assert_eq!(acc.to_bits(), portable[at(rows, i)].to_bits(), "{rows} {k}");
                }
            }
        }
    }
}
