//! Simulation over sampled inputs: `lsim` (MATLAB) / `scipy.signal.lsim` / `dlsim`.
//!
//! Layout: time-major. `u` holds one row per sample and one column per input
//! (`u[k * m + j]` is input j at `time[k]`); outputs and states come back the same way.
//!
//! A continuous system is discretized exactly for the chosen input interpolation over the
//! (uniform) step `T = time[1] - time[0]`:
//! - ZOH: `x[k+1] = e^{AT} x[k] + G1 u[k]`, as `scipy.signal.lsim(..., interp=False)`;
//! - FOH: `x[k+1] = e^{AT} x[k] + (G1 - G2) u[k] + G2 u[k+1]` (`interp=True`, SciPy's
//!   default), exact for inputs linear between samples; computed as the FOH discrete system
//!   of [`crate::c2d()`] on the shifted state `x - G2 u`.
//!
//! A discrete system is stepped directly; `time` must then be spaced by its `dt`.

use crate::c2d::{Discretization, c2d, foh_blocks};
use crate::error::{LtiError, Result};
use crate::matrix::check_finite_slice;
use crate::state_space::StateSpace;
use crate::stepper::DiscreteStepper;
use turb_signals::Signals;

/// Input interpolation between samples for a continuous system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Hold each sample until the next (zero-order hold).
    Zoh,
    /// Linear between samples (first-order hold), SciPy's default.
    #[default]
    Foh,
}

turb_names::names!(Interpolation, "interpolation", { Zoh => "zoh", Foh => "foh" | "linear" });

/// [`lsim`] of signals, on the grid of `inputs`. A system that carries names
/// ([`StateSpace::named`]) takes its inputs by name, in its units (other channels are
/// ignored), and names its outputs; an unnamed one takes the channels of `inputs` in order
/// (their count must match) and names its outputs `y0`, `y1`, ... without units. The
/// transposes are done here.
pub fn lsim_signals(
    sys: &StateSpace,
    inputs: &Signals,
    x0: Option<&[f64]>,
    interp: Interpolation,
) -> Result<Signals> {
    let (inputs, outputs) = match sys.names() {
        Some(n) => {
            for (name, unit) in &n.inputs {
                inputs.require_unit(name, unit)?;
            }
            let names: Vec<&str> = n.inputs.iter().map(|(n, _)| n.as_str()).collect();
            (inputs.select(&names)?, n.outputs.clone())
        }
        None => {
            let outputs = (0..sys.n_outputs()).map(|j| (format!("y{j}"), String::new())).collect();
            (inputs.clone(), outputs)
        }
    };
    let m = inputs.n_channels();
    if m != sys.n_inputs() {
        return Err(LtiError::Dimension {
            name: "inputs",
            expected: format!("{} input signals", sys.n_inputs()),
            got: format!("{m} ({})", inputs.names().join(", ")),
        });
    }
    let mut u = vec![0.0; inputs.len() * m];
    for (k, row) in u.chunks_exact_mut(m.max(1)).enumerate().take(inputs.len()) {
        inputs.frame(k, row);
    }
    let r = lsim(sys, &u, &inputs.time_s(), x0, interp)?;
    let frames: Vec<&[f64]> = r.outputs.chunks_exact(r.n_outputs.max(1)).collect();
    let (names, units) = outputs.into_iter().unzip();
    Ok(Signals::from_frames(inputs.dt_s(), names, units, &frames)?)
}

/// The result of [`lsim`]: time, outputs and states, time-major.
#[derive(Debug, Clone, PartialEq)]
pub struct LsimResult {
    /// Sample times in seconds (a copy of the input time vector).
    pub time: Vec<f64>,
    /// Outputs, `time.len() x n_outputs`, row-major (one row per sample).
    pub outputs: Vec<f64>,
    /// States, `time.len() x n_states`, row-major.
    pub states: Vec<f64>,
    /// Number of outputs (columns of `outputs`).
    pub n_outputs: usize,
    /// Number of states (columns of `states`).
    pub n_states: usize,
}

impl LsimResult {
    /// Output `j` at sample `k`.
    pub fn output(&self, k: usize, j: usize) -> f64 {
        self.outputs[k * self.n_outputs + j]
    }
    /// State `i` at sample `k`.
    pub fn state(&self, k: usize, i: usize) -> f64 {
        self.states[k * self.n_states + i]
    }
    /// The whole time history of output `j`.
    pub fn output_column(&self, j: usize) -> Vec<f64> {
        self.outputs.iter().skip(j).step_by(self.n_outputs.max(1)).copied().collect()
    }
}

/// Checks that `time` is finite, has at least one sample and is uniformly spaced; returns
/// the step (0 for a single sample). "Uniform" is `numpy.allclose(diff(time), dt)` as in
/// `scipy.signal.lsim`: `|step - dt| <= 1e-8 + 1e-5 dt`.
pub fn uniform_step(time: &[f64]) -> Result<f64> {
    check_finite_slice("time", time)?;
    if time.is_empty() {
        return Err(LtiError::Dimension {
            name: "time",
            expected: "at least one sample".into(),
            got: "0".into(),
        });
    }
    if time.len() == 1 {
        return Ok(0.0);
    }
    let dt = time[1] - time[0];
    if dt <= 0.0 || dt.is_nan() {
        return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
            "time step",
            "> 0 (time increasing)",
            dt,
        )));
    }
    for w in time.windows(2) {
        let step = w[1] - w[0];
        if (step - dt).abs() > 1e-8 + 1e-5 * dt {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "time step (samples must be uniformly spaced)",
                "equal to the first step",
                step,
            )));
        }
    }
    Ok(dt)
}

/// The discrete recursion behind [`lsim`], advanced one sample at a time with no allocation
/// per sample, so a long record can be streamed to a file: the same numbers as [`lsim`],
/// bit for bit (which is built on it).
#[derive(Debug, Clone)]
pub struct LsimStepper {
    stepper: DiscreteStepper,
    /// FOH: `x = x_shift + G2 u` (`None` for ZOH and for a discrete system).
    g2: Option<crate::Matrix>,
    n: usize,
}

impl LsimStepper {
    /// Prepares the simulation of `sys` on a uniform grid of step `dt` (s, as
    /// [`uniform_step`] returns it: 0 for a single sample) from `x0` (zero if `None`), whose
    /// first input sample is `u0`.
    pub fn new(
        sys: &StateSpace,
        dt: f64,
        x0: Option<&[f64]>,
        u0: &[f64],
        interp: Interpolation,
    ) -> Result<Self> {
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "time step",
                "finite and >= 0 (0 for a single sample)",
                dt,
            )));
        }
        let (n, m) = (sys.n_states(), sys.n_inputs());
        if u0.len() != m {
            return Err(LtiError::Dimension {
                name: "u",
                expected: format!("{m} inputs per sample"),
                got: u0.len().to_string(),
            });
        }
        check_finite_slice("u", u0)?;
        let x0: Vec<f64> = match x0 {
            Some(x) => {
                if x.len() != n {
                    return Err(LtiError::Dimension {
                        name: "x0",
                        expected: format!("{n} states"),
                        got: x.len().to_string(),
                    });
                }
                check_finite_slice("x0", x)?;
                x.to_vec()
            }
            None => vec![0.0; n],
        };
        // The discrete system, and for FOH the feedthrough G2 with x = x_shift + G2 u.
        let (dsys, g2) = match sys.dt() {
            Some(sys_dt) => {
                if dt > 0.0 && (dt - sys_dt).abs() > 1e-8 + 1e-5 * sys_dt {
                    return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                        "time step of a discrete system",
                        "equal to the system's dt",
                        dt,
                    )));
                }
                (sys.clone(), None)
            }
            None => {
                // A single sample needs no step: any positive dt gives the same y[0].
                let step = if dt > 0.0 { dt } else { 1.0 };
                match interp {
                    Interpolation::Zoh => (c2d(sys, step, Discretization::Zoh)?, None),
                    Interpolation::Foh => {
                        let (_, _, g2) = foh_blocks(sys.a(), sys.b(), step)?;
                        (c2d(sys, step, Discretization::Foh)?, Some(g2))
                    }
                }
            }
        };
        let mut stepper = DiscreteStepper::new(&dsys)?;
        let mut shifted = x0;
        if let Some(g2) = &g2 {
            for (i, x) in shifted.iter_mut().enumerate() {
                *x -= (0..m).map(|j| g2[(i, j)] * u0[j]).sum::<f64>();
            }
        }
        stepper.set_state(&shifted)?;
        Ok(Self { stepper, g2, n })
    }

    /// Writes the state at the current sample, whose input is `u`, into `x`.
    pub fn state(&self, u: &[f64], x: &mut [f64]) {
        x.copy_from_slice(self.stepper.state());
        if let Some(g2) = &self.g2 {
            for (i, xi) in x.iter_mut().enumerate().take(self.n) {
                *xi += u.iter().enumerate().map(|(j, uj)| g2[(i, j)] * uj).sum::<f64>();
            }
        }
    }

    /// Writes the output at the current sample, whose input is `u`, into `y`, and advances
    /// one sample. Lengths as [`DiscreteStepper::step`].
    #[inline]
    pub fn step(&mut self, u: &[f64], y: &mut [f64]) {
        self.stepper.step(u, y);
    }
}

/// The error of a simulation of `sys` whose output or state first left the floating-point
/// range at `time_s`: names the poles that explain it.
pub fn diverged(sys: &StateSpace, time_s: f64) -> LtiError {
    let poles = match sys.poles() {
        Ok(p) => p,
        Err(e) => return e,
    };
    let why = if sys.is_discrete() {
        let r = poles.iter().map(|z| z.norm()).fold(0.0, f64::max);
        if r > 1.0 {
            format!("the model is unstable (largest pole magnitude |z| = {r:.6})")
        } else {
            format!("the inputs are too large for the model (largest pole magnitude |z| = {r:.6})")
        }
    } else {
        let re = poles.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        if re > 0.0 {
            format!("the model is unstable (max Re lambda = {re:.6} 1/s)")
        } else {
            format!("the inputs are too large for the model (max Re lambda = {re:.6} 1/s)")
        }
    };
    LtiError::Diverged { time_s, why }
}

/// Simulates `sys` over the input samples `u` (time-major, `time.len() x m`) from the
/// initial state `x0` (zero if `None`). See the module docs for the discretization.
///
/// A run whose outputs or states overflow is an error ([`LtiError::Diverged`]) naming the
/// time and the largest real part of the poles, never a result holding `inf` or `NaN`.
pub fn lsim(
    sys: &StateSpace,
    u: &[f64],
    time: &[f64],
    x0: Option<&[f64]>,
    interp: Interpolation,
) -> Result<LsimResult> {
    let (n, m, p) = (sys.n_states(), sys.n_inputs(), sys.n_outputs());
    let steps = time.len();
    if u.len() != steps * m {
        return Err(LtiError::Dimension {
            name: "u",
            expected: format!("{steps} samples x {m} inputs = {} values", steps * m),
            got: u.len().to_string(),
        });
    }
    let dt = uniform_step(time)?;
    check_finite_slice("u", u)?;
    let mut sim = LsimStepper::new(sys, dt, x0, &u[..m], interp)?;
    let mut outputs = vec![0.0; steps * p];
    let mut states = vec![0.0; steps * n];
    for k in 0..steps {
        let uk = &u[k * m..(k + 1) * m];
        sim.state(uk, &mut states[k * n..(k + 1) * n]);
        sim.step(uk, &mut outputs[k * p..(k + 1) * p]);
    }
    let first = |v: &[f64], w: usize| v.iter().position(|x| !x.is_finite()).map(|i| i / w.max(1));
    if let Some(k) = [first(&outputs, p), first(&states, n)].into_iter().flatten().min() {
        return Err(diverged(sys, time[k]));
    }
    Ok(LsimResult { time: time.to_vec(), outputs, states, n_outputs: p, n_states: n })
}
