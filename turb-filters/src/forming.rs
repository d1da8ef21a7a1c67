//! Forming filters `H` with `|H(j omega)|^2 = Phi_t(omega)` (turbulence.md section 3), as
//! lti-sim transfer functions, grouped by the white-noise channel that drives them.
//!
//! Four independent noise channels drive the six components: `U -> [u]`, `V -> [v, r]`,
//! `W -> [w, q]`, `P -> [p]` (q is correlated with w and r with v because they share the
//! noise). Each channel is a continuous single-input system whose outputs are listed above.
//! The filters deliver the target variance when driven by continuous white noise of
//! intensity pi (autocorrelation `pi delta(tau)`); sampled at step T that is samples of
//! variance `pi / T`.
//!
//! Dryden (exact spectral factors, 8785C lengths):
//! `H_u = s_u sqrt(2 L_u / (pi V)) / (1 + (L_u/V) s)`,
//! `H_v = s_v sqrt(L_v / (pi V)) (1 + sqrt(3) (L_v/V) s) / (1 + (L_v/V) s)^2` (w likewise),
//! `H_p = s_w sqrt(0.8 / V) (pi / (4 b))^(1/6) / (L_w^(1/3) (1 + (4 b / (pi V)) s))`,
//! `H_q = +-(s / V) / (1 + (4 b / (pi V)) s) H_w`, `H_r = -+(s / V) / (1 + (3 b / (pi V)) s) H_v`.
//!
//! von Karman: the rational approximations of MIL-HDBK-1797 (written here with 8785C
//! lengths): `H_u = s_u sqrt(2 L_u / (pi V)) (1 + 0.25 t s) / (1 + 1.357 t s + 0.1987 t^2 s^2)`
//! with `t = L_u / V`, and `H_v = s_v sqrt(L_v / (pi V)) (1 + 2.7478 t s + 0.3398 t^2 s^2) /
//! (1 + 2.9958 t s + 1.9754 t^2 s^2 + 0.1539 t^3 s^3)` with `t = L_v / V` (w likewise).
//! They fit the exact spectrum within about 0.2 dB for `L omega / V <= 10` but carry only
//! 96-97 % of `sigma^2` and roll off as `omega^-2` instead of `omega^-5/3`: use the spectral
//! methods (`sinusoids`, `fft`) when the exact irrational spectrum matters.
//!
//! Filters for MIL-HDBK-1797 parameters are built from the same parameters converted to
//! 8785C lengths ([`TurbulenceParams::to_spec`]): the physical filter is the same.

use crate::error::{Result, positive};
use std::f64::consts::PI;
use turb_lti_sim::{StateSpace, TransferFunction};
use turb_spectra::{Model, Specification, TurbulenceParams};

/// Sign pair of the rate filters: MIL-F-8785C writes `H_q = +-..`, `H_r = -+..`.
///
/// The default is `+q -r`, the upper signs of the specification and MATLAB's default
/// ("Continuous Dryden (+q -r)"); JSBSim uses `+q +r`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RateSigns {
    /// `H_q = +(s/V)..`, `H_r = -(s/V)..` (default).
    #[default]
    PlusQMinusR,
    /// `H_q = +..`, `H_r = +..` (JSBSim).
    PlusQPlusR,
    /// `H_q = -..`, `H_r = +..`.
    MinusQPlusR,
}

impl RateSigns {
    /// `(sign_q, sign_r)` as +-1.
    pub fn signs(self) -> (f64, f64) {
        match self {
            RateSigns::PlusQMinusR => (1.0, -1.0),
            RateSigns::PlusQPlusR => (1.0, 1.0),
            RateSigns::MinusQPlusR => (-1.0, 1.0),
        }
    }
}

turb_names::names!(RateSigns, "signs", {
    PlusQMinusR => "+q-r", PlusQPlusR => "+q+r", MinusQPlusR => "-q+r",
});

/// The four noise channels, in generator order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoiseChannel {
    /// Drives u.
    U,
    /// Drives v and r.
    V,
    /// Drives w and q.
    W,
    /// Drives p.
    P,
}

impl NoiseChannel {
    /// All four in order.
    pub const ALL: [NoiseChannel; 4] =
        [NoiseChannel::U, NoiseChannel::V, NoiseChannel::W, NoiseChannel::P];
    /// Output component indices (in `u v w p q r` order) of this channel's outputs.
    pub fn outputs(self) -> &'static [usize] {
        match self {
            NoiseChannel::U => &[0],
            NoiseChannel::V => &[1, 5],
            NoiseChannel::W => &[2, 4],
            NoiseChannel::P => &[3],
        }
    }
}

/// Rate-filter time constants `(4 b / (pi V), 3 b / (pi V))` in s for q and r.
pub fn rate_time_constants(span: f64, airspeed: f64) -> (f64, f64) {
    (4.0 * span / (PI * airspeed), 3.0 * span / (PI * airspeed))
}

/// The rate filter `sign (s / V) / (1 + tau s)` as a transfer function.
pub fn rate_filter(sign: f64, airspeed: f64, tau: f64) -> Result<TransferFunction> {
    Ok(TransferFunction::new(&[sign / airspeed, 0.0], &[tau, 1.0])?)
}

/// The forming filter of u, v or w (`axis` 0, 1, 2) as a transfer function.
pub fn velocity_filter(
    model: Model,
    params: &TurbulenceParams,
    axis: usize,
    airspeed: f64,
) -> Result<TransferFunction> {
    let v = positive("airspeed", airspeed)?;
    let p = params.to_spec(Specification::MilF8785C);
    let (s, l) = (p.sigma()[axis], p.length()[axis]);
    let t = l / v;
    let tf = match (model, axis) {
        (Model::Dryden, 0) => TransferFunction::new(&[s * (2.0 * l / (PI * v)).sqrt()], &[t, 1.0])?,
        (Model::Dryden, _) => {
            let k = s * (l / (PI * v)).sqrt();
            TransferFunction::new(&[k * 3f64.sqrt() * t, k], &[t * t, 2.0 * t, 1.0])?
        }
        (Model::VonKarman, 0) => {
            let k = s * (2.0 * l / (PI * v)).sqrt();
            TransferFunction::new(&[k * 0.25 * t, k], &[0.1987 * t * t, 1.357 * t, 1.0])?
        }
        (Model::VonKarman, _) => {
            let k = s * (l / (PI * v)).sqrt();
            TransferFunction::new(
                &[k * 0.3398 * t * t, k * 2.7478 * t, k],
                &[0.1539 * t * t * t, 1.9754 * t * t, 2.9958 * t, 1.0],
            )?
        }
    };
    Ok(tf)
}

/// The roll-rate forming filter `H_p` (both models).
pub fn roll_filter(params: &TurbulenceParams, airspeed: f64) -> Result<TransferFunction> {
    let v = positive("airspeed", airspeed)?;
    let p = params.to_spec(Specification::MilF8785C);
    let (sw, lw, b) = (p.sigma()[2], p.length()[2], p.span());
    let k = sw * (0.8 / v).sqrt() * (PI / (4.0 * b)).powf(1.0 / 6.0) / lw.powf(1.0 / 3.0);
    let (tau_p, _) = rate_time_constants(b, v);
    Ok(TransferFunction::new(&[k], &[tau_p, 1.0])?)
}

/// The continuous single-input system of one noise channel (see the module docs): outputs
/// `[u]`, `[v, r]`, `[w, q]` or `[p]`.
pub fn channel_system(
    model: Model,
    params: &TurbulenceParams,
    channel: NoiseChannel,
    airspeed: f64,
    signs: RateSigns,
) -> Result<StateSpace> {
    let (sq, sr) = signs.signs();
    let (tau_q, tau_r) = rate_time_constants(params.span(), positive("airspeed", airspeed)?);
    match channel {
        NoiseChannel::U => Ok(velocity_filter(model, params, 0, airspeed)?.to_state_space()?),
        NoiseChannel::P => Ok(roll_filter(params, airspeed)?.to_state_space()?),
        NoiseChannel::V => {
            let base = velocity_filter(model, params, 1, airspeed)?.to_state_space()?;
            append_filtered_output(&base, &rate_filter(sr, airspeed, tau_r)?.to_state_space()?)
        }
        NoiseChannel::W => {
            let base = velocity_filter(model, params, 2, airspeed)?.to_state_space()?;
            append_filtered_output(&base, &rate_filter(sq, airspeed, tau_q)?.to_state_space()?)
        }
    }
}

/// `[y; f(y)]`: keeps the (single) output of `base` and adds the output of `filter` driven
/// by it, sharing `base`'s states (so q and w come from the same noise and states).
pub fn append_filtered_output(base: &StateSpace, filter: &StateSpace) -> Result<StateSpace> {
    let chained = base.series(filter)?;
    let (n1, n2) = (base.n_states(), filter.n_states());
    let n = n1 + n2;
    let m = base.n_inputs();
    let c = turb_lti_sim::Matrix::from_fn(2, n, |i, j| match i {
        0 => {
            if j < n1 {
                base.c()[(0, j)]
            } else {
                0.0
            }
        }
        _ => chained.c()[(0, j)],
    });
    let d = turb_lti_sim::Matrix::from_fn(2, m, |i, j| {
        if i == 0 { base.d()[(0, j)] } else { chained.d()[(0, j)] }
    });
    Ok(StateSpace::new(chained.a().clone(), chained.b().clone(), c, d)?)
}

/// All four channel systems for one model, parameter set, airspeed and sign pair.
pub fn channel_systems(
    model: Model,
    params: &TurbulenceParams,
    airspeed: f64,
    signs: RateSigns,
) -> Result<[StateSpace; 4]> {
    Ok([
        channel_system(model, params, NoiseChannel::U, airspeed, signs)?,
        channel_system(model, params, NoiseChannel::V, airspeed, signs)?,
        channel_system(model, params, NoiseChannel::W, airspeed, signs)?,
        channel_system(model, params, NoiseChannel::P, airspeed, signs)?,
    ])
}

/// Steady-state variance of each output of a continuous channel driven by white noise of
/// intensity pi: `diag(C P C')` with `A P + P A' + pi B B' = 0` (D must be zero).
pub fn continuous_output_variance(sys: &StateSpace) -> Result<Vec<f64>> {
    let q = &(sys.b() * faer::Scale(-PI)) * sys.b().transpose();
    let p = turb_lti_sim::solve_continuous_lyapunov(sys.a(), &q)?;
    let cpc = &(sys.c() * &p) * sys.c().transpose();
    Ok((0..sys.n_outputs()).map(|i| cpc[(i, i)]).collect())
}
