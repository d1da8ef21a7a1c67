//! Many gust realizations stepped together: [`GustBatch`].
//!
//! A batch of `N` lanes holds realizations `first .. first + N` of one validated
//! configuration (a state-space method: zoh, tustin, recursive or exact). Each lane starts
//! from the draw the scalar generator makes ([`crate::ValidGustConfig::generator`]) and
//! consumes its own four noise streams in the same order, and the recursions run as
//! [`turb_lti_sim::ChannelBatch`] (each lane's operations in the scalar order, vectorized
//! across lanes). So lane `k` gives exactly, bit for bit, the numbers of realization
//! `first + k` of the scalar generator, whatever `N` and however the steps are split into
//! calls.
//!
//! Output layout (structure of arrays): a step is `6 x N` values, component-major in the
//! order `u v w p q r`, lanes contiguous: component `c` of lane `l` at `c * N + l`. A block
//! of steps is that, step after step. Velocities are in the length unit of the parameters
//! per second, rates in rad/s.
//!
//! Speed: the normal draws dominate (one ziggurat sample per noise input per step, four
//! per Dryden step); two lanes' streams are drawn side by side so that two independent
//! PCG multiply chains are in flight, and the filters run eight lanes at a time with their
//! states in registers (AVX2 when the CPU has it). On this project's 2-core AMD EPYC (AVX2)
//! a profile of `fill_batch` at 64 lanes gives about 56 % of the time to the normals (their
//! rate alone, 180-220 M/s as the shared machine varies, caps a Dryden batch at 45-55 M
//! realization-steps/s) and 38 % to the filter pass, most of it the stores of the `6 x N`
//! output rows.

use crate::error::{FilterError, Result, filled};
use crate::forming::NoiseChannel;
use crate::generator::{Method, ValidGustConfig};
use rand::RngExt;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use turb_lti_sim::ChannelBatch;
use turb_lti_sim::channel::MAX_STATES;

/// Outputs per lane and step: `u v w p q r`.
pub const COMPONENTS: usize = 6;
/// Largest lane count of one batch (2^20).
pub const MAX_LANES: usize = 1 << 20;
/// Lane-steps per internal block of normals (the block's normals stay in cache).
const BLOCK_LANE_STEPS: usize = 16384;

/// `N` gust realizations stepped together; see the [module docs](self).
#[derive(Debug, Clone)]
pub struct GustBatch {
    first: u64,
    lanes: usize,
    channels: Vec<ChannelBatch>,
    /// `rngs[c][l]`: noise stream of channel `c`, lane `l`.
    rngs: [Vec<Pcg64>; 4],
    /// Normals of one block, `steps x q x lanes`.
    eta: Vec<f64>,
    block_steps: usize,
}

impl ValidGustConfig {
    /// A batch of `lanes` realizations, `first .. first + lanes`, for a state-space method.
    ///
    /// Errors: the sinusoid and fft methods (not state-space recursions), `lanes` 0 or above
    /// [`MAX_LANES`], realization numbers past `u64::MAX`, or memory that cannot be had.
    pub fn batch(&self, first: u64, lanes: usize) -> Result<GustBatch> {
        if lanes == 0 || lanes > MAX_LANES {
            return Err(FilterError::InvalidParameter(turb_names::InvalidParameter::new(
                "lanes",
                "between 1 and 2^20",
                lanes as f64,
            )));
        }
        if first.checked_add(lanes as u64 - 1).is_none() {
            return Err(FilterError::InvalidParameter(turb_names::InvalidParameter::new(
                "first realization",
                "such that first + lanes - 1 fits in 64 bits",
                first as f64,
            )));
        }
        let not_applicable = || {
            FilterError::NotApplicable(format!(
                "a gust batch needs a state-space method (zoh, tustin, recursive, exact), not {}",
                self.config().method
            ))
        };
        if matches!(self.config().method, Method::Sinusoids(_) | Method::Fft) {
            return Err(not_applicable());
        }
        let mut rngs: [Vec<Pcg64>; 4] = Default::default();
        let mut channels: Vec<ChannelBatch> = Vec::with_capacity(4);
        for l in 0..lanes {
            let (ch, lane_rngs) =
                self.generator(first + l as u64)?.into_channels().ok_or_else(not_applicable)?;
            if channels.is_empty() {
                for c in ch.iter() {
                    channels.push(ChannelBatch::new(c, lanes)?);
                }
            }
            for ((b, c), (r, rng)) in
                channels.iter_mut().zip(ch.iter()).zip(rngs.iter_mut().zip(lane_rngs))
            {
                b.set_lane_state(l, c.state());
                r.push(rng);
            }
        }
        let block_steps = (BLOCK_LANE_STEPS / lanes).max(1);
        let eta = filled(block_steps * MAX_STATES * lanes, 0.0, "gust batch normals (lanes)")?;
        Ok(GustBatch { first, lanes, channels, rngs, eta, block_steps })
    }
}

impl GustBatch {
    /// Number of lanes.
    pub fn lanes(&self) -> usize {
        self.lanes
    }
    /// The realization number of lane 0 (lane `l` is realization `first + l`).
    pub fn first_realization(&self) -> u64 {
        self.first
    }

    /// The next step of every lane into `out` (`6 x lanes`, see the module docs).
    ///
    /// # Panics
    /// If `out.len() != 6 * lanes` (a programming error in a loop; no allocation).
    pub fn step_batch(&mut self, out: &mut [f64]) {
        assert_eq!(out.len(), COMPONENTS * self.lanes, "step_batch: output length");
        self.run(out, 1);
    }

    /// Fills `out` with consecutive steps of every lane (`steps x 6 x lanes`): the same
    /// numbers as repeated [`GustBatch::step_batch`]. An `out` whose length is not a
    /// multiple of `6 * lanes` is an error.
    pub fn fill_batch(&mut self, out: &mut [f64]) -> Result<()> {
        let per_step = COMPONENTS * self.lanes;
        if !out.len().is_multiple_of(per_step) {
            return Err(FilterError::InvalidParameter(turb_names::InvalidParameter::new(
                "out length (a multiple of 6 x lanes)",
                "a multiple of 6 * lanes",
                out.len() as f64,
            )));
        }
        for block in out.chunks_mut(self.block_steps * per_step) {
            let steps = block.len() / per_step;
            self.run(block, steps);
        }
        Ok(())
    }

    /// `steps <= block_steps` steps into `out` (`steps x 6 x lanes`).
    fn run(&mut self, out: &mut [f64], steps: usize) {
        let lanes = self.lanes;
        for ((b, rngs), nc) in self.channels.iter_mut().zip(&mut self.rngs).zip(NoiseChannel::ALL) {
            let q = b.noise_dim();
            let eta = &mut self.eta[..steps * q * lanes];
            draw_normals(rngs, eta);
            b.run_block(eta, out, COMPONENTS, nc.outputs());
        }
    }
}

/// Fills `eta` (rows of `rngs.len()` lanes) with standard normals, lane `l`'s from
/// `rngs[l]` in row order. Two streams at a time, copied into locals: their states stay
/// in registers and the two multiply chains overlap (measured: 219 M normals/s against
/// 171 M/s for one stream and 113 M/s for eight streams left in memory).
fn draw_normals(rngs: &mut [Pcg64], eta: &mut [f64]) {
    let lanes = rngs.len();
    let mut pairs = rngs.chunks_exact_mut(2);
    for (p, pair) in (&mut pairs).enumerate() {
        let (mut a, mut b) = (pair[0].clone(), pair[1].clone());
        for row in eta.chunks_exact_mut(lanes) {
            row[2 * p] = a.sample(StandardNormal);
            row[2 * p + 1] = b.sample(StandardNormal);
        }
        (pair[0], pair[1]) = (a, b);
    }
    if let [last] = pairs.into_remainder() {
        for row in eta.chunks_exact_mut(lanes) {
            row[lanes - 1] = last.sample(StandardNormal);
        }
    }
}
