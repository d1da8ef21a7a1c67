//! The state-space realization methods (zoh, tustin, exact, recursive) as per-channel
//! discrete recursions ([`DiscreteChannel`]).
//!
//! | method | recursion | delivered variance of a first-order filter (time constant tau) |
//! |---|---|---|
//! | `zoh` | ZOH of the filter, noise samples of variance pi/T held (MATLAB's continuous blocks) | `sigma^2 (2 tau / T) tanh(T / (2 tau))` |
//! | `tustin` | bilinear transform (JSBSim ttTustin), same noise | about `sigma^2 (1 - T / (2 tau))` |
//! | `exact` | Van Loan: `A_d = e^{AT}`, `e ~ N(0, Q_d)` | `sigma^2` exactly, any T |
//! | `recursive` | MIL-HDBK-1797 first order (JSBSim ttMilspec, MATLAB Discrete Dryden) | `sigma^2 / (1 - V T / (2 L))` |
//!
//! The table's formulas are what [`DiscreteChannel::predicted_variance`] computes in
//! general (discrete Lyapunov equation of the recursion), for every component.
//!
//! `recursive` applies to Dryden only: `x(k+1) = (1 - V T / L) x(k) + sqrt(2 V T / L) sigma
//! eta(k)` for u (8785C `L_u`) and for v and w with the MIL-HDBK-1797 lengths (`L_v / 2`,
//! `L_w / 2` of 8785C) — a first-order approximation of the second-order Dryden v and w
//! spectra (their `1 + 3 (L O)^2` numerator is not reproduced); p is the Euler step of its
//! first-order filter, and q, r follow MATLAB's recursion
//! `q(k+1) = (1 - T / tau_q) q(k) +- (pi / (4 b)) (w(k+1) - w(k))` (r with `3 b`). Each
//! first-order recursion is unstable for `T / tau >= 2` (`V T / L >= 2`): such steps are
//! errors naming the ratio.

use crate::error::{FilterError, Result, positive};
use crate::forming::{NoiseChannel, RateSigns, channel_systems, rate_time_constants, roll_filter};
use std::f64::consts::PI;
use turb_lti_sim::DiscreteChannel;
use turb_lti_sim::{
    Discretization, Matrix, StateSpace, c2d, covariance_factor, discretize_noise, zoh_matrices,
};
use turb_spectra::{Model, Specification, TurbulenceParams};

/// The state-space realization methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateSpaceMethod {
    /// Zero-order hold with held noise samples.
    Zoh,
    /// Bilinear transform.
    Tustin,
    /// Covariance-exact (Van Loan).
    Exact,
    /// MIL-HDBK-1797 first-order recursions (Dryden only).
    Recursive,
}

fn discretize_one(sys: &StateSpace, dt: f64, method: StateSpaceMethod) -> Result<DiscreteChannel> {
    let s = (PI / dt).sqrt();
    match method {
        StateSpaceMethod::Zoh => {
            let (ad, bd) = zoh_matrices(sys.a(), sys.b(), dt)?;
            Ok(DiscreteChannel::new(
                &ad,
                &(&bd * faer::Scale(s)),
                sys.c(),
                &(sys.d() * faer::Scale(s)),
            )?)
        }
        StateSpaceMethod::Tustin => {
            let d = c2d(sys, dt, Discretization::Tustin { prewarp_rad_s: None })?;
            Ok(DiscreteChannel::new(
                d.a(),
                &(d.b() * faer::Scale(s)),
                d.c(),
                &(d.d() * faer::Scale(s)),
            )?)
        }
        StateSpaceMethod::Exact => {
            let w = Matrix::from_fn(1, 1, |_, _| PI);
            let (ad, qd) = discretize_noise(sys.a(), sys.b(), &w, dt)?;
            let l = covariance_factor(&qd)?;
            let n = sys.n_states();
            Ok(DiscreteChannel::new(&ad, &l, sys.c(), &Matrix::zeros(sys.n_outputs(), n))?)
        }
        StateSpaceMethod::Recursive => unreachable!("handled by recursive_channels"),
    }
}

/// Discrete channels `[U, V, W, P]` for a method.
pub fn discrete_channels(
    model: Model,
    params: &TurbulenceParams,
    airspeed: f64,
    dt: f64,
    signs: RateSigns,
    method: StateSpaceMethod,
) -> Result<[DiscreteChannel; 4]> {
    positive("dt", dt)?;
    positive("airspeed", airspeed)?;
    if method == StateSpaceMethod::Recursive {
        return recursive_channels(model, params, airspeed, dt, signs);
    }
    let sys = channel_systems(model, params, airspeed, signs)?;
    Ok([
        discretize_one(&sys[0], dt, method)?,
        discretize_one(&sys[1], dt, method)?,
        discretize_one(&sys[2], dt, method)?,
        discretize_one(&sys[3], dt, method)?,
    ])
}

fn ratio_check(name: &'static str, ratio: f64) -> Result<()> {
    if ratio >= 2.0 {
        return Err(FilterError::InvalidParameter(turb_names::InvalidParameter::new(
            name,
            "< 2 for a stable recursion",
            ratio,
        )));
    }
    Ok(())
}

fn recursive_channels(
    model: Model,
    params: &TurbulenceParams,
    v: f64,
    dt: f64,
    signs: RateSigns,
) -> Result<[DiscreteChannel; 4]> {
    if model != Model::Dryden {
        return Err(FilterError::NotApplicable(
            "the recursive (MIL-HDBK-1797) method realizes Dryden turbulence only; use zoh, tustin, exact, sinusoids or fft for von Karman".into(),
        ));
    }
    let p = params.to_spec(Specification::MilF8785C);
    let [su, sv, sw] = p.sigma();
    let (lu, lv, lw) = (p.length()[0], p.length()[1] / 2.0, p.length()[2] / 2.0);
    let b = p.span();
    let (tau_q, tau_r) = rate_time_constants(b, v);
    let tau_p = tau_q;
    ratio_check("airspeed * dt / length_u (recursive)", v * dt / lu)?;
    ratio_check("airspeed * dt / length_v (recursive, MIL-HDBK-1797 length)", v * dt / lv)?;
    ratio_check("airspeed * dt / length_w (recursive, MIL-HDBK-1797 length)", v * dt / lw)?;
    ratio_check("dt / (4 b / (pi V)) (recursive p and q)", dt / tau_p)?;
    ratio_check("dt / (3 b / (pi V)) (recursive r)", dt / tau_r)?;
    let (sq, sr) = signs.signs();
    let first = |a: f64, g: f64| -> Result<DiscreteChannel> {
        let m = |x: f64| Matrix::from_fn(1, 1, |_, _| x);
        Ok(DiscreteChannel::new(&m(a), &m(g), &m(1.0), &m(0.0))?)
    };
    // [velocity, rate] pair: rate(k+1) = a_r rate + c (vel(k+1) - vel(k))
    let pair = |a: f64, g: f64, a_r: f64, c: f64| -> Result<DiscreteChannel> {
        let ad = Matrix::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) => a,
            (1, 0) => c * (a - 1.0),
            (1, 1) => a_r,
            _ => 0.0,
        });
        let gm = Matrix::from_fn(2, 1, |i, _| if i == 0 { g } else { c * g });
        Ok(DiscreteChannel::new(&ad, &gm, &Matrix::identity(2, 2), &Matrix::zeros(2, 1))?)
    };
    let rec = |l: f64, s: f64| (1.0 - v * dt / l, s * (2.0 * v * dt / l).sqrt());
    let (au, gu) = rec(lu, su);
    let (av, gv) = rec(lv, sv);
    let (aw, gw) = rec(lw, sw);
    // p: Euler step of x' = -x / tau_p + (K / tau_p) w, w of intensity pi; the monic
    // transfer function K / (1 + tau_p s) = (K / tau_p) / (s + 1 / tau_p) stores K / tau_p.
    let k_over_tau = roll_filter(params, v)?.num()[0];
    let (ap, gp) = (1.0 - dt / tau_p, k_over_tau * (PI * dt).sqrt());
    Ok([
        first(au, gu)?,
        pair(av, gv, 1.0 - dt / tau_r, sr * PI / (3.0 * b))?,
        pair(aw, gw, 1.0 - dt / tau_q, sq * PI / (4.0 * b))?,
        first(ap, gp)?,
    ])
}

/// Output indices `u v w p q r` of each channel, re-exported for the generator.
pub fn channel_outputs() -> [&'static [usize]; 4] {
    NoiseChannel::ALL.map(|c| c.outputs())
}
