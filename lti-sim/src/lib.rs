//! # turb-lti-sim: linear time-invariant systems
//!
//! State space and transfer functions, the matrix exponential, discretization, simulation,
//! Lyapunov equations and the pole-mirroring state feedback, with the definitions and
//! defaults of SciPy / python-control and MATLAB so that results agree to round-off.
//!
//! ## The mathematics
//! - Continuous: `x' = A x + B u`, `y = C x + D u`; discrete: `x[k+1] = A x[k] + B u[k]`,
//!   `y[k] = C x[k] + D u[k]` with sample time `dt` in seconds. Frequencies in rad/s.
//! - [`expm()`]: Higham (2005) scaling and squaring with Pade approximants.
//! - [`c2d()`]: ZOH (`exp([[A, B], [0, 0]] T)`), FOH (triangle hold), Tustin (with optional
//!   prewarp); [`c2d_with_input_delay`]: exact ZOH with a fractional input delay.
//! - [`discretize_noise`]: Van Loan's covariance-exact discretization of white-noise-driven
//!   systems; [`covariance_factor`] to draw from the result.
//! - [`lsim()`]: time-major simulation over sampled inputs (ZOH or FOH interpolation);
//!   [`DiscreteStepper`]: the same numbers one sample at a time, with no allocation;
//!   [`BatchStepper`]: many realizations at once, one matrix-matrix product per step, each
//!   lane bit-identical to a [`DiscreteStepper`].
//! - [`solve_continuous_lyapunov`]: `A X + X A' = Q`; [`solve_discrete_lyapunov`]:
//!   `A X A' - X + Q = 0`, both Bartels-Stewart on the real Schur form ([`real_schur`],
//!   `O(n^3)`); [`mirror_feedback`]: the
//!   minimum-energy feedback mirroring right-half-plane poles.
//! - [`DiscreteChannel`]: a small noise-driven recursion `x[k+1] = A_d x[k] + G eta[k]`,
//!   `y = C x + H eta` in fixed arrays, stepped by the gust generators and CETI histories;
//!   [`NoiseSource`]: the seeded, independent PCG stream of each (seed, source, realization,
//!   channel), `docs/noise-streams.md`.
//!
//! ## When to use what
//! A forming filter or vehicle model is built once (continuous), discretized once with
//! [`c2d()`] or [`discretize_noise`], then stepped many times with [`DiscreteStepper`] (or
//! [`lsim()`] for a whole record). Transfer functions are for small SISO blocks given as
//! polynomials; convert them with [`TransferFunction::to_state_space`] before simulating.
//!
//! ## What it is not for
//! Large sparse models, nonlinear simulation or variable-step integration: this crate is
//! about exact discretization of small and medium dense LTI systems (up to ~100 states).
//!
//! ```
//! use turb_lti_sim::{TransferFunction, Discretization, c2d, lsim, Interpolation};
//! // G(s) = 1 / (s + 1), unit step, ZOH at 0.1 s: y[k] = 1 - exp(-k T) exactly.
//! let sys = TransferFunction::new(&[1.0], &[1.0, 1.0]).unwrap().to_state_space().unwrap();
//! let t: Vec<f64> = (0..50).map(|k| k as f64 * 0.1).collect();
//! let u = vec![1.0; t.len()];
//! let r = lsim(&sys, &u, &t, None, Interpolation::Zoh).unwrap();
//! assert!((r.output(30, 0) - (1.0 - (-3.0f64).exp())).abs() < 1e-13);
//! let _d = c2d(&sys, 0.1, Discretization::Tustin { prewarp_rad_s: None }).unwrap();
//! ```

#![warn(missing_docs)]

pub mod batch;
pub mod c2d;
pub mod channel;
pub mod error;
pub mod expm;
pub mod lsim;
pub mod lyapunov;
pub mod matrix;
pub mod mirror;
pub mod model_file;
pub mod noise;
pub mod schur;
pub mod state_space;
pub mod stepper;
pub mod streams;
pub mod transfer_function;

pub use batch::BatchStepper;
pub use c2d::{C2dOptions, Discretization, c2d, c2d_with_input_delay, zoh_matrices};
pub use channel::{ChannelBatch, DiscreteChannel};
pub use error::{LtiError, Result};
pub use expm::expm;
pub use faer::c64;
pub use lsim::{Interpolation, LsimResult, LsimStepper, diverged, lsim, lsim_signals};
pub use lyapunov::{solve_continuous_lyapunov, solve_discrete_lyapunov};
pub use matrix::Matrix;
pub use mirror::{MirrorFeedback, mirror_feedback};
pub use model_file::ModelFile;
pub use noise::{covariance_factor, discretize_noise};
pub use schur::{RealSchur, real_schur};
pub use state_space::{StateSpace, SystemNames};
pub use stepper::DiscreteStepper;
pub use streams::{NoiseOptions, NoiseSource};
pub use transfer_function::TransferFunction;
pub use turb_signals::{SignalError, Signals};

/// Deterministic test data for the unit tests of the kernels.
#[cfg(test)]
pub(crate) mod test_data {
    /// Uniform numbers in [-1, 1) from a 64-bit LCG (Knuth's MMIX constants) seeded with
    /// `seed`: the same sequence on every machine, no dependency.
    pub(crate) fn uniforms(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
    }
}
