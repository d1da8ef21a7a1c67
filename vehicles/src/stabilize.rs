//! Stabilization by the minimum-energy pole-mirroring feedback (thesis 2.1; lti-sim's
//! [`turb_lti_sim::mirror_feedback`]) and a modal report: eigenvalues with mode names where
//! the eigenvector makes them clear.

use crate::error::Result;
use crate::fidelity::StateKind;
use crate::model::LinearVehicle;
use turb_lti_sim::{Matrix, c64, mirror_feedback};

/// Whether a vehicle's loop is closed before it flies a study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Stabilization {
    /// The minimum-energy feedback mirroring the right-half-plane poles ([`stabilize_mirror`]),
    /// as the thesis closes the loop.
    #[default]
    Mirror,
    /// The open loop as it is.
    None,
    /// Attitude command / attitude hold with speed, heading and vertical-speed hold
    /// ([`crate::control_law::attitude_hold`], default design): a hover control law.
    AttitudeHold,
}

turb_names::names!(Stabilization, "stabilization", {
    Mirror => "mirror",
    None => "none",
    AttitudeHold => "acah",
});

impl Stabilization {
    /// The vehicle flown: `v` closed by pole mirroring or the attitude-hold law (with its
    /// gain `K`, `u = -K x`), or `v`.
    pub fn apply(self, v: &LinearVehicle) -> Result<(LinearVehicle, Option<Matrix>)> {
        match self {
            Stabilization::Mirror => {
                let (k, closed) = stabilize_mirror(v)?;
                Ok((closed, Some(k)))
            }
            Stabilization::None => Ok((v.clone(), None)),
            Stabilization::AttitudeHold => {
                let options = crate::control_law::AttitudeHoldOptions::default();
                let (k, closed) = crate::control_law::attitude_hold(v, &options)?;
                Ok((closed, Some(k)))
            }
        }
    }
}

/// One eigenvalue and its mode name.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Eigenvalue, rad/s.
    pub eigenvalue: c64,
    /// Name: `heave subsidence`, `yaw subsidence`, `hover pitch oscillation`, ...
    pub name: String,
}

/// Names each eigenvalue by the state group with the largest participation factors
/// `|l_ik r_ik|` (left times right eigenvector entries: dimensionless, so the units of the
/// states do not bias it). Body groups: `w` heave, `r`/`psi` yaw, `u q theta` pitch,
/// `v p phi` roll; rotor groups by [`StateKind`] summed over the rotors: coning, cyclic
/// flapping (`regressing flap` below the rotor speed of the rotor that dominates it,
/// `advancing flap` above; the speed is read from the trim entry `<rotor>.omega_rad_s`),
/// differential coning, inflow, servo, motor, delay; any other state (such as `delta_lag`)
/// is an actuator. Complex pairs are oscillations, real roots subsidences (stable),
/// divergences (unstable) or integrators (|lambda| < 1e-9); rotor and actuator modes are
/// named by their group alone (`inflow`, `servo`, `coning`, ...).
pub fn modes(vehicle: &LinearVehicle) -> Result<Vec<Mode>> {
    let n = vehicle.n_states();
    let evd = faer::linalg::solvers::Eigen::new_from_real(vehicle.a().as_ref())
        .map_err(|_| turb_lti_sim::LtiError::NoConvergence("eigendecomposition"))?;
    let (u, s) = (evd.U(), evd.S());
    let left = {
        use faer::linalg::solvers::Solve;
        let eye = faer::Mat::<c64>::identity(n, n);
        u.to_owned().partial_piv_lu().solve(&eye)
    };
    let groups: Vec<Group> = vehicle.state_names().into_iter().map(group_of).collect();
    let mut out = Vec::new();
    for k in 0..n {
        let lam = s[k];
        if lam.im < -1e-12 {
            continue; // one per conjugate pair
        }
        let weights: Vec<f64> = (0..n).map(|i| (left[(k, i)] * u[(i, k)]).norm()).collect();
        let name = mode_name(vehicle, &groups, &weights, lam);
        out.push(Mode { eigenvalue: lam, name });
    }
    Ok(out)
}

/// The participation group of a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Group {
    Heave,
    Yaw,
    Pitch,
    Roll,
    Rotor(StateKind),
    Actuator,
}

fn group_of(name: &str) -> Group {
    match name {
        "w" => Group::Heave,
        "r" | "psi" => Group::Yaw,
        "u" | "q" | "theta" => Group::Pitch,
        "v" | "p" | "phi" => Group::Roll,
        _ => match StateKind::of(name) {
            StateKind::Body => Group::Actuator,
            kind => Group::Rotor(kind),
        },
    }
}

fn mode_name(vehicle: &LinearVehicle, groups: &[Group], weights: &[f64], lam: c64) -> String {
    let mut best = (Group::Actuator, -1.0);
    for g in groups {
        let w: f64 = groups.iter().zip(weights).filter(|(x, _)| *x == g).map(|(_, w)| w).sum();
        if w > best.1 {
            best = (*g, w);
        }
    }
    let kind = if lam.norm() < 1e-9 {
        "integrator"
    } else if lam.im > 1e-12 {
        "oscillation"
    } else if lam.re < 0.0 {
        "subsidence"
    } else {
        "divergence"
    };
    let body = |g: &str| format!("{g} {kind}");
    match best.0 {
        Group::Heave => body("heave"),
        Group::Yaw if kind == "integrator" => "heading integrator".into(),
        Group::Yaw => body("yaw"),
        Group::Pitch => body("hover pitch"),
        Group::Roll => body("hover roll"),
        Group::Actuator if kind == "subsidence" => "actuator lag".into(),
        Group::Actuator => body("actuator"),
        Group::Rotor(StateKind::Cyclic) => {
            // the rotor whose cyclic states carry most of the mode, and its speed
            let rotor = dominant_prefix(vehicle, groups, weights);
            let omega = vehicle.trim().get(&format!("{rotor}.omega_rad_s")).copied();
            match omega {
                Some(om) if lam.im > om => "advancing flap".into(),
                _ => "regressing flap".into(),
            }
        }
        Group::Rotor(k) => match k {
            StateKind::Coning => "coning",
            StateKind::Differential => "differential coning",
            StateKind::Inflow => "inflow",
            StateKind::Servo => "servo",
            StateKind::Motor => "motor",
            StateKind::Delay => "delay",
            StateKind::Cyclic | StateKind::Body => unreachable!("handled above"),
        }
        .into(),
    }
}

/// The state-name prefix (`main`, `tail`, `rotor3`) with the largest cyclic participation.
fn dominant_prefix<'a>(vehicle: &'a LinearVehicle, groups: &[Group], weights: &[f64]) -> &'a str {
    let mut best = ("", -1.0);
    let names = vehicle.state_names();
    for (i, &name) in names.iter().enumerate() {
        if groups[i] != Group::Rotor(StateKind::Cyclic) {
            continue;
        }
        let prefix = name.split('.').next().unwrap_or("");
        let w: f64 = names
            .iter()
            .zip(weights)
            .filter(|(s, _)| s.starts_with(prefix) && s[prefix.len()..].starts_with(".beta1"))
            .map(|(_, w)| w)
            .sum();
        if w > best.1 {
            best = (prefix, w);
        }
    }
    best.0
}

/// The mirroring gain K (u = -K x) and the closed-loop vehicle.
pub fn stabilize_mirror(vehicle: &LinearVehicle) -> Result<(Matrix, LinearVehicle)> {
    let fb = mirror_feedback(vehicle.a(), vehicle.b(), None)?;
    let closed = vehicle.with_feedback(&fb.k)?;
    Ok((fb.k, closed))
}
