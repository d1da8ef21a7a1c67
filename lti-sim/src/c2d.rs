//! Continuous to discrete conversion: zero-order hold, first-order hold, Tustin (bilinear,
//! optionally prewarped) and exact zero-order hold with an input delay.
//!
//! | method | A_d | B_d | C_d | D_d | reference |
//! |---|---|---|---|---|---|
//! | ZOH | `e^{AT}` | `int_0^T e^{As} ds B` | `C` | `D` | block `exp([[A, B], [0, 0]] T)` |
//! | FOH (triangle hold) | `e^{AT}` | `G1 - G2 + e^{AT} G2` | `C` | `D + C G2` | `scipy.signal.cont2discrete(method='foh')` |
//! | Tustin | `(I - A T/2)^-1 (I + A T/2)` | `(I - A T/2)^-1 B T` | `C (I - A T/2)^-1` | `D + C B_d / 2` | `cont2discrete(method='bilinear')` |
//!
//! where `G1 = int_0^T e^{As} ds B` and `G2 = (1/T) int_0^T int_0^s e^{Ar} dr ds B` are
//! blocks of `exp([[A T, B T, 0], [0, 0, I], [0, 0, 0]])`. With a prewarp frequency `w0` the Tustin
//! step `T` is replaced by `2 tan(w0 T / 2) / w0`, which makes the discrete and continuous
//! responses equal at `w0`. The FOH and Tustin state differs from the continuous state by a
//! feedthrough of the input; the input-output map is what matches SciPy and MATLAB.
//!
//! Input delay (ZOH only): a delay `tau = d T + f` with `0 <= f < T` is exact, not rounded:
//! over one step the held input is `u[k-d-1]` for the first `f` seconds and `u[k-d]` after,
//! so `x[k+1] = e^{AT} x[k] + G_late u[k-d] + G_early u[k-d-1]` with
//! `G_late = int_0^{T-f} e^{As} ds B` and `G_early = e^{A(T-f)} int_0^f e^{As} ds B`
//! (the modified z-transform, as MATLAB's `c2d` with `InputDelay`). The past inputs become
//! extra states, appended after the plant states, oldest first.

use crate::error::{LtiError, Result};
use crate::expm::expm;
use crate::matrix::{Matrix, block, check_non_negative, check_positive, eye, put, solve};
use crate::state_space::StateSpace;

/// Discretization method for [`c2d`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase", deny_unknown_fields))]
pub enum Discretization {
    /// Zero-order hold on the input (exact for piecewise-constant inputs).
    Zoh,
    /// First-order (triangle) hold: exact for piecewise-linear inputs.
    Foh,
    /// Bilinear (Tustin) transform; `prewarp_rad_s` matches the response at that frequency.
    Tustin {
        /// Prewarp frequency in rad/s, `None` for the plain bilinear transform.
        prewarp_rad_s: Option<f64>,
    },
}

turb_names::names_with!(Discretization, "method", {
    Discretization::Zoh = Discretization::Zoh => "zoh",
    Discretization::Foh = Discretization::Foh => "foh",
    Discretization::Tustin { .. } = Discretization::Tustin { prewarp_rad_s: None } => "tustin" | "bilinear",
});

/// `(e^{AT}, int_0^T e^{As} ds B)`: the ZOH pair from `exp([[A, B], [0, 0]] T)`.
pub fn zoh_matrices(a: &Matrix, b: &Matrix, dt: f64) -> Result<(Matrix, Matrix)> {
    check_positive("dt", dt)?;
    let (n, m) = (a.nrows(), b.ncols());
    let mut big = Matrix::zeros(n + m, n + m);
    put(&mut big, 0, 0, &(a * faer::Scale(dt)));
    put(&mut big, 0, n, &(b * faer::Scale(dt)));
    let e = expm(&big)?;
    Ok((block(&e, 0, 0, n, n), block(&e, 0, n, n, m)))
}

/// `(e^{AT}, G1, G2)` of the first-order hold, from
/// `exp([[A T, B T, 0], [0, 0, I], [0, 0, 0]])` (see the module docs).
pub(crate) fn foh_blocks(a: &Matrix, b: &Matrix, dt: f64) -> Result<(Matrix, Matrix, Matrix)> {
    let (n, m) = (a.nrows(), b.ncols());
    let k = n + 2 * m;
    let mut big = Matrix::zeros(k, k);
    put(&mut big, 0, 0, &(a * faer::Scale(dt)));
    put(&mut big, 0, n, &(b * faer::Scale(dt)));
    put(&mut big, n, n + m, &eye(m));
    let e = expm(&big)?;
    Ok((block(&e, 0, 0, n, n), block(&e, 0, n, n, m), block(&e, 0, n + m, n, m)))
}

/// Converts a continuous system to discrete time with step `dt` seconds; channel names and
/// units are kept.
pub fn c2d(sys: &StateSpace, dt: f64, method: Discretization) -> Result<StateSpace> {
    Ok(c2d_matrices(sys, dt, method)?.with_names_of(sys))
}

fn c2d_matrices(sys: &StateSpace, dt: f64, method: Discretization) -> Result<StateSpace> {
    check_positive("dt", dt)?;
    if sys.is_discrete() {
        return Err(LtiError::WrongDomain { operation: "c2d", needed: "continuous" });
    }
    let (a, b, c, d) = (sys.a(), sys.b(), sys.c(), sys.d());
    let n = sys.n_states();
    match method {
        Discretization::Zoh => {
            let (ad, bd) = zoh_matrices(a, b, dt)?;
            StateSpace::new_discrete(ad, bd, c.clone(), d.clone(), dt)
        }
        Discretization::Foh => {
            let (phi, g1, g2) = foh_blocks(a, b, dt)?;
            let bd = &(&g1 - &g2) + &(&phi * &g2);
            let dd = d + &(c * &g2);
            StateSpace::new_discrete(phi, bd, c.clone(), dd, dt)
        }
        Discretization::Tustin { prewarp_rad_s } => {
            let t = match prewarp_rad_s {
                None => dt,
                Some(w0) => {
                    check_positive("prewarp_rad_s", w0)?;
                    if w0 * dt >= std::f64::consts::PI {
                        return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                            "prewarp_rad_s",
                            "below the Nyquist frequency pi / dt",
                            w0,
                        )));
                    }
                    2.0 * (w0 * dt / 2.0).tan() / w0
                }
            };
            let ima = &eye(n) - &(a * faer::Scale(t / 2.0));
            let ipa = &eye(n) + &(a * faer::Scale(t / 2.0));
            let ad = solve(&ima, &ipa, "I - A T / 2 (Tustin)")?;
            let bd = solve(&ima, &(b * faer::Scale(t)), "I - A T / 2 (Tustin)")?;
            let ct = solve(&ima.transpose().to_owned(), &c.transpose().to_owned(), "I - A T / 2")?;
            let cd = ct.transpose().to_owned();
            let dd = d + &(&(c * &bd) * faer::Scale(0.5));
            StateSpace::new_discrete(ad, bd, cd, dd, dt)
        }
    }
}

/// ZOH discretization of `sys` with every input delayed by `delay_s` seconds (>= 0), exact
/// for delays that are not a multiple of `dt` (see the module docs).
///
/// The result has `n + m * q` states, with `q = ceil(delay_s / dt)` stored past inputs
/// (oldest first after the plant states). A delay that is a multiple of `dt` to within
/// `1e-9 dt` is treated as whole steps.
pub fn c2d_with_input_delay(sys: &StateSpace, dt: f64, delay_s: f64) -> Result<StateSpace> {
    check_positive("dt", dt)?;
    check_non_negative("delay_s", delay_s)?;
    if sys.is_discrete() {
        return Err(LtiError::WrongDomain {
            operation: "c2d_with_input_delay",
            needed: "continuous",
        });
    }
    let (a, b, c, d) = (sys.a(), sys.b(), sys.c(), sys.d());
    let (n, m, p) = (sys.n_states(), sys.n_inputs(), sys.n_outputs());
    let ratio = delay_s / dt;
    let mut whole = ratio.floor();
    let mut frac = (ratio - whole) * dt;
    if frac < 1e-9 * dt {
        frac = 0.0;
    } else if dt - frac < 1e-9 * dt {
        frac = 0.0;
        whole += 1.0;
    }
    let d_steps = whole as usize;
    let (phi, g_full) = zoh_matrices(a, b, dt)?;
    // (G_late, G_early) and the number q of stored past inputs.
    let (g_late, g_early, q) = if frac == 0.0 {
        (g_full, Matrix::zeros(n, m), d_steps)
    } else {
        let (phi_late, g_late) = zoh_matrices(a, b, dt - frac)?;
        let (_, g_f) = zoh_matrices(a, b, frac)?;
        (g_late, &phi_late * &g_f, d_steps + 1)
    };
    if q == 0 {
        return StateSpace::new_discrete(phi, g_late, c.clone(), d.clone(), dt);
    }
    // Stored inputs, slot 1..=q holding u[k-q] .. u[k-1] (oldest first); u[k-j] sits in
    // slot q - j + 1. The late input u[k-d] is the current input when d = 0; the early
    // input u[k-d-1] (only when f > 0, then q = d + 1) and the input held at the output
    // time kT - tau are both slot 1.
    let nn = n + m * q;
    let slot_col = |s: usize| n + (s - 1) * m;
    let mut ad = Matrix::zeros(nn, nn);
    put(&mut ad, 0, 0, &phi);
    let mut bd = Matrix::zeros(nn, m);
    if d_steps == 0 {
        put(&mut bd, 0, 0, &g_late);
    } else {
        put(&mut ad, 0, slot_col(q - d_steps + 1), &g_late);
    }
    if frac > 0.0 {
        put(&mut ad, 0, slot_col(1), &g_early);
    }
    for s in 1..q {
        put(&mut ad, slot_col(s), slot_col(s + 1), &eye(m));
    }
    put(&mut bd, slot_col(q), 0, &eye(m));
    let mut cd = Matrix::zeros(p, nn);
    put(&mut cd, 0, 0, c);
    put(&mut cd, 0, slot_col(1), d);
    let dd = Matrix::zeros(p, m);
    StateSpace::new_discrete(ad, bd, cd, dd, dt)
}

/// The options of a discretization as every front end gives them (`turb c2d` flattens
/// them): the step, the method, and Tustin's prewarp frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct C2dOptions {
    /// Sample time in seconds
    #[cfg_attr(feature = "clap", arg(long))]
    pub dt: f64,
    /// Discretization method: zero-order hold, first-order (triangle) hold, or the bilinear
    /// transform (see --prewarp)
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "zoh"))]
    pub method: Discretization,
    /// Tustin prewarp frequency in rad/s
    #[cfg_attr(feature = "clap", arg(long))]
    pub prewarp: Option<f64>,
}

impl C2dOptions {
    /// The method with its prewarp frequency; a prewarp frequency is refused with any method
    /// but Tustin. (The step and the frequency are checked by [`c2d`].)
    pub fn discretization(&self) -> Result<Discretization> {
        match self.method {
            Discretization::Tustin { .. } => {
                Ok(Discretization::Tustin { prewarp_rad_s: self.prewarp })
            }
            _ if self.prewarp.is_some() => {
                Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                    "prewarp",
                    "given with method tustin only",
                    self.prewarp.unwrap_or_default(),
                )))
            }
            other => Ok(other),
        }
    }
}
