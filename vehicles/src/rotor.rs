//! One rotor in hover: momentum and blade-element quantities and the quasi-static
//! derivatives, which are the exact residualization of the rotor equations of
//! [`crate::dynamics`] (`docs/rotor-dynamics.md` section 5; Padfield, Helicopter Flight
//! Dynamics, ch. 3-4; Johnson; Pitt and Peters).
//!
//! With trim thrust T, `F0 = rho pi R^2 (Omega R)^2`, `C_T = T / F0`, hover inflow
//! `lambda_h = sqrt(C_T / 2)` and blade-element collective `theta_.75 = 6 C_T / (sigma a) +
//! 1.5 lambda_h`:
//! - thrust from coning plus uniform momentum inflow residualized ([`RotorTrim::response`]):
//!   with no pitch-flap coupling `dC_T/dtheta_0 = (8/3) a sigma lambda_h / (16 lambda_h + a
//!   sigma)`, `dC_T/dmu_climb = -2 a sigma lambda_h / (16 lambda_h + a sigma)`,
//!   `dT/dOmega = 2 T / Omega`; `delta_3` lowers them (the `kappa`, `c_eps` factors);
//! - torque `dC_Q = 1.5 lambda_h dC_T - C_T mu_z / 2 - lambda_h C_T w + 2 C_Q0 w`
//!   (`w = dOmega/Omega`), so `dQ/dT = 1.5 lambda_h R`, `dQ/dOmega = 2 Q / Omega` and a climb
//!   at fixed thrust needs `T / (2 Omega)` more torque per ft/s;
//! - cyclic flapping `beta1c = (S f_c - f_s)/(1 + S^2)`, `beta1s = (f_c + S f_s)/(1 + S^2)`
//!   with the stiffness number S, the in-plane speed terms `K_mu mu` and `(4/3) beta0 mu`,
//!   the rate terms `pbar_a, qbar_a` (aerodynamic, take gusts) and the flap lag
//!   `(16/gamma*) pbar, qbar` (gyroscopic, no gust), where `gamma* = gamma` with uniform
//!   inflow and `gamma / (1 + sigma a / (8 V_m))` with quasi-steady Pitt-Peters harmonics;
//! - hub forces `(T beta1c, -T beta1s, -dT)` and moments `(N_b/2) I_beta Omega^2 (nu^2 - 1)`
//!   per unit tilt, `I_beta = rho a c R^4 / gamma`, plus `r_hub x F`.
//!
//! [`RotorTerms`] switches the stiffness coupling and the coning-speed term off
//! ([`RotorTerms::classic`], with uniform inflow, is the earlier project model).
//! Neglected: in-plane (H) forces and profile-drag changes, yaw rate changing the rotor speed
//! relative to the air, induced-velocity interference between rotors and with the fuselage,
//! fuselage and tail aerodynamics, trim attitudes (all small in hover).
//! Signs, for a rotor spinning counter-clockwise seen from above under a nose-up rate q:
//! the shaft tilts back faster than the disc follows, so the disc lags forward relative to the
//! shaft (gyroscopic, `16 q / (gamma Omega)`); the front of the disc moves up through the air,
//! which lowers the blade lift there, and the flapping response, 90 degrees later in the
//! rotation, puts the disc low on the left: a left tilt of `q / Omega` (aerodynamic). A
//! clockwise rotor tilts right; the cross terms cancel for counter-rotating pairs.

use crate::error::{Result, VehicleError, positive};
use std::f64::consts::PI;

/// Air density at sea level, ISA, slug/ft^3.
pub const RHO_SEA_LEVEL_SLUG_FT3: f64 = 0.002377;
/// Standard gravity, ft/s^2.
pub const G_FT_S2: f64 = 32.174;

/// Rotation sense about the thrust axis, seen from the side the thrust points to (from
/// above for a lifting rotor).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Spin {
    /// Counter-clockwise (angular velocity along the thrust axis).
    Ccw,
    /// Clockwise.
    Cw,
}

impl Spin {
    /// +1 for CCW, -1 for CW.
    pub fn sign(self) -> f64 {
        match self {
            Spin::Ccw => 1.0,
            Spin::Cw => -1.0,
        }
    }
}

/// The inflow model of a rotor (`docs/rotor-dynamics.md` section 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Inflow {
    /// Uniform momentum inflow (one state at the dynamic fidelity levels).
    #[default]
    Uniform,
    /// Pitt-Peters three-state inflow (uniform plus first harmonics); quasi-steady, its
    /// harmonics lower the effective Lock number of every cyclic term to
    /// `gamma* = gamma / (1 + sigma a / (8 V_m))` (Peters 2009, eq. 3).
    PittPeters,
}

/// The apparent mass of the uniform inflow row, `M11`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum ApparentMass {
    /// `128 / (75 pi)` = 0.5432 (Pitt and Peters 1981, Table 4).
    #[default]
    PittPeters,
    /// `8 / (3 pi)` = 0.8488, the impermeable-disc value of Carpenter and Fridovich
    /// (NACA TN 3044, 1953).
    ImpermeableDisc,
    /// A value given, dimensionless (finite and > 0: a sensitivity study sweeps it between
    /// the two above; [`crate::presets::Variation::InflowApparentMass`] checks it).
    Value(f64),
}

impl ApparentMass {
    /// `M11`, dimensionless.
    pub fn m11(self) -> f64 {
        match self {
            ApparentMass::PittPeters => 128.0 / (75.0 * PI),
            ApparentMass::ImpermeableDisc => 8.0 / (3.0 * PI),
            ApparentMass::Value(m) => m,
        }
    }
}

/// Apparent mass of the Pitt-Peters moment rows, `M22 = 16 / (45 pi)` (Pitt and Peters
/// 1981, Table 4; Peters 2009, eq. 9).
pub const M22: f64 = 16.0 / (45.0 * PI);

/// Which terms of the flap and inflow equations the model keeps (`docs/rotor-dynamics.md`
/// section 4). The defaults keep all of them; [`RotorTerms::classic`] is the earlier
/// project model (no stiffness coupling, no coning-speed term, no cyclic-inflow lift
/// deficiency), kept so that its hand calculations stay testable.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct RotorTerms {
    /// Keep the flap stiffness number `S = 8 (nu_e^2 - 1) / gamma` in the cyclic equations
    /// (off: `nu_e = 1` there, as for a central hinge, while the hub moment still uses
    /// `nu^2 - 1`).
    pub stiffness_coupling: bool,
    /// Keep the trim-coning times in-plane-speed term `(4/3) beta0 mu` of the cyclic forcing.
    pub coning_speed: bool,
    /// Apparent mass of the uniform inflow row.
    pub apparent_mass: ApparentMass,
    /// Mass-flow parameter of the Pitt-Peters moment rows as a multiple of the hover inflow,
    /// `V_m / lambda_h`: 2 (Pitt and Peters practice, default) or 1 (Johnson).
    pub moment_mass_flow_ratio: f64,
}

impl Default for RotorTerms {
    fn default() -> Self {
        RotorTerms {
            stiffness_coupling: true,
            coning_speed: true,
            apparent_mass: ApparentMass::PittPeters,
            moment_mass_flow_ratio: 2.0,
        }
    }
}

impl RotorTerms {
    /// The earlier quasi-static model: `S = 0`, no `(4/3) beta0 mu` term (use with
    /// [`Inflow::Uniform`] for no lift deficiency either).
    pub fn classic() -> Self {
        RotorTerms { stiffness_coupling: false, coning_speed: false, ..RotorTerms::default() }
    }
}

/// The physical parameters of one rotor (feet, seconds, radians).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct RotorParams {
    /// Radius R, ft.
    pub radius_ft: f64,
    /// Rotor speed Omega, rad/s.
    pub omega_rad_s: f64,
    /// Number of blades.
    pub blades: u32,
    /// Blade chord c, ft.
    pub chord_ft: f64,
    /// Solidity sigma = N_b c / (pi R) (0 < sigma <= 1).
    pub solidity: f64,
    /// Blade lift-curve slope a, 1/rad.
    pub lift_slope_per_rad: f64,
    /// Linear twist, rad (negative: washout).
    pub twist_rad: f64,
    /// Lock number gamma = rho a c R^4 / I_beta.
    pub lock_number: f64,
    /// Flap frequency ratio lambda_beta, /rev (>= 1; 1 for a central hinge).
    pub flap_frequency_ratio: f64,
    /// Profile drag coefficient C_d0.
    pub cd0: f64,
    /// Hub position from the CG, body axes (x forward, y right, z down), ft.
    pub hub_ft: [f64; 3],
    /// Thrust direction at trim, body axes, unit vector.
    pub axis: [f64; 3],
    /// Rotation sense.
    pub spin: Spin,
    /// Pitch-flap coupling `K_P = tan delta_3` (flap up, pitch down), dimensionless.
    #[cfg_attr(feature = "serde", serde(default))]
    pub pitch_flap_coupling: f64,
    /// Inflow model.
    #[cfg_attr(feature = "serde", serde(default))]
    pub inflow: Inflow,
    /// Which terms of the flap and inflow equations to keep.
    #[cfg_attr(feature = "serde", serde(default))]
    pub terms: RotorTerms,
}

/// A rotor at its trim thrust, with every derived quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorTrim {
    /// The parameters.
    pub params: RotorParams,
    /// Trim thrust T, lb.
    pub thrust_lb: f64,
    /// Thrust coefficient.
    pub ct: f64,
    /// Inflow ratio lambda_0.
    pub lambda0: f64,
    /// Collective at 0.75 R, rad.
    pub theta75_rad: f64,
    /// Trim torque Q, ft lb.
    pub torque_ft_lb: f64,
    /// dT / d(climb velocity along the axis), lb per ft/s (negative).
    pub dt_dclimb: f64,
    /// dT / dtheta_0, lb/rad.
    pub dt_dtheta: f64,
    /// dT / dOmega at fixed pitch, lb per rad/s.
    pub dt_domega: f64,
    /// dQ / dOmega at fixed pitch, ft lb per rad/s.
    pub dq_domega: f64,
    /// dQ / dT at constant speed, ft.
    pub dq_dt: f64,
    /// Disc tilt per in-plane hub velocity, rad per ft/s.
    pub tilt_per_velocity: f64,
    /// Hub moment per unit disc tilt, ft lb/rad.
    pub hub_stiffness: f64,
    /// Hub frame: rows are the hub axes `x_h`, `y_h`, `z_h = -n` in body axes; for a CW
    /// rotor `y_h` is mirrored (see [`RotorTrim::hub`]).
    pub frame: [[f64; 3]; 3],
    /// Thrust normalization `rho pi R^2 (Omega R)^2`, lb.
    pub f0_lb: f64,
    /// Flap inertia `I_beta = rho a c R^4 / gamma`, slug ft^2.
    pub i_beta: f64,
    /// `nu_e^2 = nu^2 + (gamma / 8) K_P` (effective flap frequency squared, /rev^2).
    pub nu_e2: f64,
    /// Trim coning `beta0 = (gamma/8)(theta_0 + 0.8 theta_tw - (4/3) lambda_h) / nu_e^2`,
    /// rad (blade weight neglected).
    pub beta0_trim: f64,
    /// `K_mu = (8/3) theta_.75 - 2 lambda_h`, the cyclic flap forcing per unit in-plane
    /// advance ratio.
    pub k_mu: f64,
    /// Lock number of the cyclic terms: `gamma` with uniform inflow, `gamma*` with
    /// quasi-steady Pitt-Peters harmonics.
    pub lock_cyclic: f64,
}

impl RotorParams {
    /// Checks the physical ranges; errors name `<label>.<field>`.
    pub fn validate(&self, label: &str) -> Result<()> {
        let f = |n: &str| format!("{label}.{n}");
        positive(f("radius_ft"), self.radius_ft)?;
        positive(f("omega_rad_s"), self.omega_rad_s)?;
        positive(f("chord_ft"), self.chord_ft)?;
        positive(f("lift_slope_per_rad"), self.lift_slope_per_rad)?;
        positive(f("lock_number"), self.lock_number)?;
        if self.blades == 0 {
            return Err(VehicleError::InvalidParameter(turb_names::InvalidParameter::new(
                f("blades"),
                ">= 1",
                0.0,
            )));
        }
        if !(self.solidity.is_finite() && self.solidity > 0.0 && self.solidity <= 1.0) {
            return Err(VehicleError::InvalidParameter(turb_names::InvalidParameter::new(
                f("solidity"),
                "in (0, 1]",
                self.solidity,
            )));
        }
        if !(self.flap_frequency_ratio.is_finite() && self.flap_frequency_ratio >= 1.0) {
            return Err(VehicleError::InvalidParameter(turb_names::InvalidParameter::new(
                f("flap_frequency_ratio"),
                ">= 1",
                self.flap_frequency_ratio,
            )));
        }
        if !(self.cd0.is_finite() && self.cd0 >= 0.0) {
            return Err(VehicleError::InvalidParameter(turb_names::InvalidParameter::new(
                f("cd0"),
                "finite and >= 0",
                self.cd0,
            )));
        }
        crate::error::finite(f("pitch_flap_coupling"), self.pitch_flap_coupling)?;
        positive(f("terms.moment_mass_flow_ratio"), self.terms.moment_mass_flow_ratio)?;
        for v in self.hub_ft.iter().chain(&self.axis).chain([&self.twist_rad]) {
            crate::error::finite(f("hub_ft/axis/twist_rad"), *v)?;
        }
        let norm = self.axis.iter().map(|v| v * v).sum::<f64>().sqrt();
        if (norm - 1.0).abs() > 1e-9 {
            return Err(VehicleError::InvalidParameter(turb_names::InvalidParameter::new(
                f("axis (norm)"),
                "a unit vector",
                norm,
            )));
        }
        Ok(())
    }

    /// Disc area pi R^2, ft^2.
    pub fn area_ft2(&self) -> f64 {
        PI * self.radius_ft * self.radius_ft
    }

    /// The rotor at trim thrust `thrust_lb` (> 0) in air of density `rho` (slug/ft^3).
    pub fn trim(&self, thrust_lb: f64, rho: f64, label: &str) -> Result<RotorTrim> {
        self.validate(label)?;
        positive(format!("{label} trim thrust (lb)"), thrust_lb)?;
        positive("rho_slug_ft3", rho)?;
        let (r, om) = (self.radius_ft, self.omega_rad_s);
        let tip = om * r;
        let f0 = rho * self.area_ft2() * tip * tip;
        let ct = thrust_lb / f0;
        let lambda0 = (ct / 2.0).sqrt();
        let (a, s) = (self.lift_slope_per_rad, self.solidity);
        let theta75 = 6.0 * ct / (s * a) + 1.5 * lambda0;
        let cq = ct * lambda0 + s * self.cd0 / 8.0;
        let torque = f0 * r * cq;
        let i_beta = rho * a * self.chord_ft * r.powi(4) / self.lock_number;
        let nu2 = self.flap_frequency_ratio.powi(2);
        let d = self.lock_number / 8.0;
        let nu_e2 = nu2 + d * self.pitch_flap_coupling;
        let root = theta75 - 0.75 * self.twist_rad;
        let beta0_trim = d * (root + 0.8 * self.twist_rad - 4.0 * lambda0 / 3.0) / nu_e2;
        let lock_cyclic = match self.inflow {
            Inflow::Uniform => self.lock_number,
            Inflow::PittPeters => {
                let vm = self.terms.moment_mass_flow_ratio * lambda0;
                self.lock_number / (1.0 + s * a / (8.0 * vm))
            }
        };
        let heave = Heave::new(self, ct, lambda0, nu_e2);
        let dct_domega_hat = heave.dct(0.0, 0.0, 1.0);
        let dcq_domega_hat = 1.5 * lambda0 * dct_domega_hat - lambda0 * ct + s * self.cd0 / 4.0;
        Ok(RotorTrim {
            params: self.clone(),
            thrust_lb,
            ct,
            lambda0,
            theta75_rad: theta75,
            torque_ft_lb: torque,
            dt_dclimb: -f0 * heave.dct(0.0, 1.0, 0.0) / tip,
            dt_dtheta: f0 * heave.dct(1.0, 0.0, 0.0),
            dt_domega: f0 * dct_domega_hat / om,
            dq_domega: f0 * r * dcq_domega_hat / om,
            dq_dt: 1.5 * lambda0 * r,
            tilt_per_velocity: ((8.0 / 3.0) * theta75 - 2.0 * lambda0) / tip,
            hub_stiffness: self.blades as f64 / 2.0 * i_beta * om * om * (nu2 - 1.0),
            frame: hub_frame(self.axis, self.spin),
            f0_lb: f0,
            i_beta,
            nu_e2,
            beta0_trim,
            k_mu: (8.0 / 3.0) * theta75 - 2.0 * lambda0,
            lock_cyclic,
        })
    }
}

/// The quasi-steady thrust of coning plus uniform momentum inflow (`docs/rotor-dynamics.md`
/// sections 2.2 and 4): with the effective inflow perturbation
/// `eps = lambda0 - mu_z - lambda_h dOmega/Omega`, steady momentum
/// `4 lambda_h lambda0 - 2 lambda_h mu_z = dC_T`, coning
/// `beta0 = (gamma/8)(dtheta0 - (4/3) eps) / nu_e^2` and blade-element thrust
/// `dC_T = 2 C_T dOmega/Omega + (sigma a / 6)(dtheta0 - K_P beta0) - (sigma a / 4) eps`,
/// solved for dC_T:
/// `dC_T = [2 C_T w + (sigma a / 6) kappa dtheta0 + c_eps (mu_z / 2 + lambda_h w)] / (1 + c_eps / (4 lambda_h))`
/// with `w = dOmega/Omega`, `kappa = 1 - K_P (gamma/8) / nu_e^2` and
/// `c_eps = (sigma a / 4)(1 - (8/9) K_P (gamma/8) / nu_e^2)`. With `K_P = 0` this is
/// `dC_T/dtheta0 = (8/3) a sigma lambda_h / (16 lambda_h + a sigma)`,
/// `dC_T/dmu_z = 2 a sigma lambda_h / (16 lambda_h + a sigma)` and `dT/dOmega = 2 T / Omega`.
struct Heave {
    ct: f64,
    lambda_h: f64,
    sigma_a: f64,
    kappa: f64,
    c_eps: f64,
}

impl Heave {
    fn new(p: &RotorParams, ct: f64, lambda_h: f64, nu_e2: f64) -> Self {
        let coupling = p.pitch_flap_coupling * p.lock_number / 8.0 / nu_e2;
        let sigma_a = p.solidity * p.lift_slope_per_rad;
        Heave {
            ct,
            lambda_h,
            sigma_a,
            kappa: 1.0 - coupling,
            c_eps: sigma_a / 4.0 * (1.0 - 8.0 / 9.0 * coupling),
        }
    }
    /// dC_T for a collective `dtheta0` (rad), axial inflow `mu_z` (down through the disc,
    /// over the tip speed) and speed ratio `w = dOmega / Omega`.
    fn dct(&self, dtheta0: f64, mu_z: f64, w: f64) -> f64 {
        let num = 2.0 * self.ct * w
            + self.sigma_a / 6.0 * self.kappa * dtheta0
            + self.c_eps * (mu_z / 2.0 + self.lambda_h * w);
        num / (1.0 + self.c_eps / (4.0 * self.lambda_h))
    }
}

/// The hub frame of a rotor (rows `x_h`, `y_h`, `z_h` in body axes): `z_h = -n`, `x_h` the
/// body x axis made normal to n (body z if x is along n), `y_h = z_h x x_h`; for a CW rotor
/// `y_h` is negated (the mirrored frame in which it turns CCW).
pub fn hub_frame(axis: [f64; 3], spin: Spin) -> [[f64; 3]; 3] {
    let z = scale(-1.0, axis);
    let normal = |e: [f64; 3]| add(e, scale(-dot(e, z), z));
    let mut x = normal([1.0, 0.0, 0.0]);
    if dot(x, x) < 1e-12 {
        x = normal([0.0, 0.0, 1.0]);
    }
    let x = scale(1.0 / dot(x, x).sqrt(), x);
    let y = scale(spin.sign(), cross(z, x));
    [x, y, z]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(k: f64, a: [f64; 3]) -> [f64; 3] {
    [k * a[0], k * a[1], k * a[2]]
}

/// What a perturbation does to a rotor: body-axis force (lb) and moment about the CG
/// (ft lb).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceMoment {
    /// Force, lb.
    pub force: [f64; 3],
    /// Moment about the CG, ft lb.
    pub moment: [f64; 3],
}

/// Which parts of the response to include.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// Aerodynamic and gyroscopic terms (the A matrix).
    All,
    /// Aerodynamic terms only: the response to air-relative velocity (the gust matrix).
    Aerodynamic,
}

/// The blade-pitch and speed commands of one rotor (perturbations from trim).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotorInput {
    /// Collective (root) pitch, rad.
    pub theta0_rad: f64,
    /// Lateral cyclic pitch (the `cos psi` coefficient in the hub frame), rad.
    pub theta1c_rad: f64,
    /// Longitudinal cyclic pitch (the `sin psi` coefficient), rad.
    pub theta1s_rad: f64,
    /// Rotor speed, rad/s.
    pub omega_rad_s: f64,
}

impl RotorInput {
    /// `k` times this input.
    pub fn scaled(self, k: f64) -> Self {
        RotorInput {
            theta0_rad: k * self.theta0_rad,
            theta1c_rad: k * self.theta1c_rad,
            theta1s_rad: k * self.theta1s_rad,
            omega_rad_s: k * self.omega_rad_s,
        }
    }
}

impl RotorTrim {
    /// Maps a body-axis vector into the hub frame.
    pub fn hub(&self, v: [f64; 3]) -> [f64; 3] {
        self.frame.map(|row| dot(row, v))
    }
    /// Maps a hub-frame vector back to body axes.
    pub fn body(&self, h: [f64; 3]) -> [f64; 3] {
        let f = &self.frame;
        [0, 1, 2].map(|j| f[0][j] * h[0] + f[1][j] * h[1] + f[2][j] * h[2])
    }
    /// The stiffness number of the cyclic equations, `S = 8 (nu^2 - 1) / gamma_c + K_P`
    /// with `gamma_c` the cyclic Lock number (0 when the term is switched off).
    pub fn stiffness_number(&self) -> f64 {
        let p = &self.params;
        if !p.terms.stiffness_coupling {
            return 0.0;
        }
        8.0 * (p.flap_frequency_ratio.powi(2) - 1.0) / self.lock_cyclic + p.pitch_flap_coupling
    }

    /// Quasi-static cyclic flapping `(beta1c, beta1s)` (rad) for hub-frame advance ratios
    /// `mu`, nondimensional rates `(pbar_a, qbar_a)` seen by the aerodynamics and `(pbar,
    /// qbar)` by the gyroscopic terms, and cyclic pitch: `docs/rotor-dynamics.md` section 4,
    /// `beta1c = (S f_c - f_s)/(1 + S^2)`, `beta1s = (f_c + S f_s)/(1 + S^2)`.
    pub fn cyclic_flapping(
        &self,
        mu: [f64; 3],
        air_rates: [f64; 2],
        inertial_rates: [f64; 2],
        input: RotorInput,
    ) -> (f64, f64) {
        let cs = if self.params.terms.coning_speed { 4.0 / 3.0 * self.beta0_trim } else { 0.0 };
        let lag = 16.0 / self.lock_cyclic;
        let fc = input.theta1c_rad + air_rates[1] + self.k_mu * mu[1] - cs * mu[0]
            + lag * inertial_rates[0];
        let fs = input.theta1s_rad + air_rates[0] + self.k_mu * mu[0] + cs * mu[1]
            - lag * inertial_rates[1];
        let s = self.stiffness_number();
        ((s * fc - fs) / (1.0 + s * s), (fc + s * fs) / (1.0 + s * s))
    }

    /// Force and moment on the body (the exact quasi-static residualization of the flap and
    /// inflow equations, `docs/rotor-dynamics.md` sections 1.3 and 4) for a body velocity
    /// `v` (ft/s) and angular rate `w` (rad/s) relative to the air and the rotor commands.
    /// In the hub frame: `F_h = (T beta1c, -T beta1s, -dT)`, `M_h = (-K beta1s, -K beta1c,
    /// dQ)` with K the hub stiffness, `dQ = F0 R (1.5 lambda_h dC_T - C_T mu_z / 2 -
    /// lambda_h C_T w + 2 C_Q0 w)`; then back to body axes (moments with the mirror sign of
    /// a CW rotor) and `r_hub x F` added.
    pub fn response(&self, v: [f64; 3], w: [f64; 3], input: RotorInput, part: Part) -> ForceMoment {
        let p = &self.params;
        let (om, r) = (p.omega_rad_s, p.radius_ft);
        let s = p.spin.sign();
        let mu = scale(1.0 / (om * r), self.hub(add(v, cross(w, p.hub_ft))));
        let wh = scale(s / om, self.hub(w));
        let inertial = if part == Part::All { [wh[0], wh[1]] } else { [0.0; 2] };
        let (b1c, b1s) = self.cyclic_flapping(mu, [wh[0], wh[1]], inertial, input);
        let heave = Heave::new(p, self.ct, self.lambda0, self.nu_e2);
        let w_hat = input.omega_rad_s / om;
        let dct = heave.dct(input.theta0_rad, mu[2], w_hat);
        let (ct, lh) = (self.ct, self.lambda0);
        let cq0 = p.solidity * p.cd0 / 8.0;
        let dcq = 1.5 * lh * dct - ct * mu[2] / 2.0 - lh * ct * w_hat + 2.0 * cq0 * w_hat;
        let t = self.thrust_lb;
        let k = self.hub_stiffness;
        let force = self.body([t * b1c, -t * b1s, -self.f0_lb * dct]);
        let moment = scale(s, self.body([-k * b1s, -k * b1c, self.f0_lb * r * dcq]));
        ForceMoment { force, moment: add(cross(p.hub_ft, force), moment) }
    }
}
