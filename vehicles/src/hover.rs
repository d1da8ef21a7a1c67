//! Hover linearization from rotor physics: 9 states `u v w p q r phi theta psi` (ft/s,
//! rad/s, rad), body axes x forward, y right, z down, about a hover trim with zero velocity
//! and (to first order) level attitude.
//!
//! `x' = A x + B u + Bt x_g` with
//! - `[u v w]' = F / m + g [-theta, phi, 0]`, `[p q r]' = I^-1 M` (I with the Ixz product),
//!   `phi' = p`, `theta' = q`, `psi' = r` (hover: no Coriolis terms, trim attitudes neglected);
//! - F, M the sum over rotors of [`RotorTrim::response`] to the body motion through the air:
//!   each rotor sees the hub velocity `v + omega x r_i`, so p, q, r act through
//!   differential thrust and flapping as well as through the disc lag;
//! - `Bt = -` (the same derivatives with the aerodynamic part only) scaled by mass and inertia:
//!   forces depend on `v - v_g` and `omega - omega_g`, while gravity, the kinematic rows and
//!   the gyroscopic disc lag take no gust.
//!
//! Outputs are `u v w p q r` (C = [I 0], D = 0). The thesis's crude gust matrices (the u..r
//! columns of A with and without the kinematic rows) are `turb_ade::crude_bt`'s.

use crate::descriptor::Descriptor;
use crate::dynamics::{Actuation, FullModel, POINT_GUSTS, RotorSpec, VehicleSpec};
use crate::error::{Result, VehicleError, positive};
use crate::fidelity::{FIDELITY_MARK, Fidelity, StateKind};
use crate::model::{BODY_STATE_UNITS as STATES, LinearVehicle};
use crate::rotor::{G_FT_S2, Part, RotorInput, RotorParams};
use crate::rotor_gusts::{Hub, RotorGusts};
use crate::vehicle_file::VehicleFile;
use std::collections::BTreeMap;
use turb_lti_sim::Matrix;

/// Mass properties (weight in lb, inertias in slug ft^2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Airframe {
    /// Gross weight, lb (> 0).
    pub weight_lb: f64,
    /// Roll inertia, slug ft^2.
    pub ixx: f64,
    /// Pitch inertia, slug ft^2.
    pub iyy: f64,
    /// Yaw inertia, slug ft^2.
    pub izz: f64,
    /// Product of inertia Ixz, slug ft^2.
    pub ixz: f64,
}

impl Airframe {
    /// Mass, slug.
    pub fn mass_slug(&self) -> f64 {
        self.weight_lb / G_FT_S2
    }
    fn validate(&self) -> Result<()> {
        positive("weight_lb", self.weight_lb)?;
        positive("ixx", self.ixx)?;
        positive("iyy", self.iyy)?;
        positive("izz", self.izz)?;
        crate::error::finite("ixz", self.ixz)?;
        if self.ixz * self.ixz >= self.ixx * self.izz {
            return Err(VehicleError::InvalidParameter(turb_names::InvalidParameter::new(
                "ixz",
                "ixz^2 < ixx izz",
                self.ixz,
            )));
        }
        Ok(())
    }
    fn inverse_inertia(&self) -> [[f64; 3]; 3] {
        let det = self.ixx * self.izz - self.ixz * self.ixz;
        [
            [self.izz / det, 0.0, self.ixz / det],
            [0.0, 1.0 / self.iyy, 0.0],
            [self.ixz / det, 0.0, self.ixx / det],
        ]
    }
}

/// A hover model before linearization: rotors at trim with their control mapping, mass
/// properties, inputs, trim values, provenance and actuation data. [`HoverParts::at`] gives
/// the linear model at any [`Fidelity`].
pub struct HoverParts {
    name: String,
    airframe: Airframe,
    rotors: Vec<RotorSpec>,
    inputs: Vec<(&'static str, &'static str)>,
    trim: BTreeMap<String, f64>,
    provenance: String,
    actuation: Actuation,
}

impl HoverParts {
    /// The servo, motor and delay data of the `full` level.
    pub fn actuation(&self) -> &Actuation {
        &self.actuation
    }

    /// The linear model at `level`: the closed-form quasi-static model, or the full rotor
    /// model with the states the level drops residualized (their acceleration coupling
    /// dropped, the quasi-static convention, so that every level reduces to the same
    /// 9-state model).
    pub fn at(&self, level: Fidelity) -> Result<LinearVehicle> {
        if level == Fidelity::QuasiStatic {
            return assemble(self);
        }
        let full = self.full(level != Fidelity::Tpp)?;
        let (a, b, g, kept) = crate::dynamics::at_level(&full, level)?;
        self.vehicle(&full, level, a, b, g, &kept)
    }

    /// The 9-state model obtained from the model at `from` by residualizing every rotor,
    /// inflow, servo, motor and delay state with the mass coupling dropped
    /// (`docs/rotor-dynamics.md` section 4): it must equal `at(Fidelity::QuasiStatic)`.
    pub fn residualized(&self, from: Fidelity) -> Result<LinearVehicle> {
        let full = self.full(from != Fidelity::Tpp)?;
        let fast: Vec<bool> = full.kinds.iter().map(|&k| !from.keeps(k)).collect();
        let at = full.descriptor.residualize(&fast, false)?;
        let body: Vec<bool> = full
            .kinds
            .iter()
            .zip(&fast)
            .filter(|(_, f)| !**f)
            .map(|(&k, _)| k != StateKind::Body)
            .collect();
        let (a, b, g) = at.residualize(&body, false)?.explicit()?;
        let kept: Vec<usize> = (0..9).collect();
        self.vehicle(&full, Fidelity::QuasiStatic, a, b, g, &kept)
    }

    /// The per-rotor gust inputs of the model at `level`: each rotor's `u v w` (ft/s, body
    /// axes) at its hub, entering its own thrust, flapping and inflow equations in place of
    /// the point model's `v_g + omega_g x r_hub` (module docs of [`crate::rotor_gusts`]). The
    /// quasi-static level is the closed form of [`RotorTrim::response`] per rotor
    /// (equal to the residualized full model, tested), the others the full model's per-rotor
    /// columns with the level's states residualized, as [`HoverParts::at`] does for `Bt`.
    ///
    /// [`RotorTrim::response`]: crate::rotor::RotorTrim::response
    pub fn rotor_gusts(&self, level: Fidelity) -> Result<RotorGusts> {
        let n = self.rotors.len();
        let (states, matrix, disk) = if level == Fidelity::QuasiStatic {
            let states = STATES.iter().map(|(n, u)| (n.to_string(), u.to_string())).collect();
            let (hub, disk) = quasi_static_rotor_gusts(self)?;
            (states, hub, disk)
        } else {
            let full = self.full(level != Fidelity::Tpp)?;
            let (_, _, g, kept) = crate::dynamics::at_level(&full, level)?;
            let states =
                kept.iter().map(|&i| (full.names[i].clone(), full.units[i].clone())).collect();
            let hub = g.as_ref().subcols(POINT_GUSTS, 3 * n).to_owned();
            let disk = g.as_ref().subcols(POINT_GUSTS + 3 * n, 3 * n).to_owned();
            (states, hub, disk)
        };
        let hubs = self
            .rotors
            .iter()
            .map(|r| {
                let p = &r.trim.params;
                let w = p.spin.sign() * p.omega_rad_s;
                Hub {
                    label: r.label.clone(),
                    position_ft: p.hub_ft,
                    radius_ft: p.radius_ft,
                    blades: p.blades,
                    thrust_axis: p.axis,
                    angular_velocity_rad_s: p.axis.map(|a| w * a),
                }
            })
            .collect();
        RotorGusts::new(hubs, states, (matrix, disk), level)
    }

    /// The descriptor model `E x' = A x + B u + G x_g` at `level` (before E is factored),
    /// with state names and units: for hub-fixed and frequency-response checks of the rotor
    /// equations. `QuasiStatic` gives the full model reduced to the body states. `G` has the
    /// point-model columns `u_g .. r_g`, then each rotor's `u v w`, then each rotor's disk rates
    /// `p q r` ([`crate::rotor_gusts`]).
    pub fn descriptor(&self, level: Fidelity) -> Result<(Descriptor, Vec<String>, Vec<String>)> {
        let full = self.full(level != Fidelity::Tpp)?;
        let fast: Vec<bool> = full.kinds.iter().map(|&k| !level.keeps(k)).collect();
        let pick = |v: &[String]| -> Vec<String> {
            v.iter().zip(&fast).filter(|(_, f)| !**f).map(|(s, _)| s.clone()).collect()
        };
        Ok((full.descriptor.residualize(&fast, false)?, pick(&full.names), pick(&full.units)))
    }

    /// The full descriptor model (second-order or tip-path-plane cyclic flapping).
    fn full(&self, second_order: bool) -> Result<FullModel> {
        self.airframe.validate()?;
        crate::dynamics::assemble_full(&VehicleSpec {
            mass_slug: self.airframe.mass_slug(),
            inverse_inertia: self.airframe.inverse_inertia(),
            rotors: &self.rotors,
            inputs: &self.inputs,
            actuation: &self.actuation,
            second_order,
        })
    }

    fn vehicle(
        &self,
        full: &FullModel,
        level: Fidelity,
        a: Matrix,
        b: Matrix,
        g: Matrix,
        kept: &[usize],
    ) -> Result<LinearVehicle> {
        let n = kept.len();
        let rows = |m: &Matrix| turb_lti_sim::matrix::to_rows(m);
        let mut provenance = format!("{} {FIDELITY_MARK}{level} ({n} states", self.provenance);
        for r in &self.rotors {
            provenance.push_str(&format!(
                "; {}: {}",
                r.label,
                crate::dynamics::inflow_text(&r.trim)
            ));
        }
        provenance.push(')');
        if level == Fidelity::Full && !self.actuation.provenance.is_empty() {
            provenance.push_str(&format!(" Actuation: {}", self.actuation.provenance));
        }
        let m = self.inputs.len();
        let file = VehicleFile {
            name: self.name.clone(),
            a: rows(&a),
            b: rows(&b),
            c: (0..6).map(|i| (0..n).map(|j| f64::from(i == j)).collect()).collect(),
            d: vec![vec![0.0; m]; 6],
            bt: rows(&g.as_ref().subcols(0, POINT_GUSTS).to_owned()),
            state_names: kept.iter().map(|&i| full.names[i].clone()).collect(),
            state_units: kept.iter().map(|&i| full.units[i].clone()).collect(),
            input_names: self.inputs.iter().map(|s| s.0.to_string()).collect(),
            input_units: self.inputs.iter().map(|s| s.1.to_string()).collect(),
            output_names: STATES[..6].iter().map(|s| s.0.to_string()).collect(),
            output_units: STATES[..6].iter().map(|s| s.1.to_string()).collect(),
            trim: self.trim.clone(),
            provenance,
        };
        Ok(LinearVehicle::try_from(file)?.with_fidelity(level))
    }
}

/// Assembles the closed-form quasi-static hover model from rotors and mass properties.
fn assemble(parts: &HoverParts) -> Result<LinearVehicle> {
    let (name, airframe, rotors, inputs) =
        (&parts.name, &parts.airframe, &parts.rotors, &parts.inputs);
    airframe.validate()?;
    let n_in = inputs.len();
    let to_accel = |col: [f64; 6]| body_accelerations(airframe, col);
    // 6 x k derivative blocks of force/moment
    let derivs = |part: Part| -> [[f64; 6]; 6] {
        let mut d = [[0.0; 6]; 6];
        for j in 0..6 {
            let mut v = [0.0; 3];
            let mut w = [0.0; 3];
            if j < 3 {
                v[j] = 1.0
            } else {
                w[j - 3] = 1.0
            }
            for r in rotors {
                let fm = r.trim.response(v, w, RotorInput::default(), part);
                for i in 0..3 {
                    d[i][j] += fm.force[i];
                    d[i + 3][j] += fm.moment[i];
                }
            }
        }
        d
    };
    let d_all = derivs(Part::All);
    let d_aero = derivs(Part::Aerodynamic);
    let mut a = vec![vec![0.0; 9]; 9];
    let mut bt = vec![vec![0.0; 6]; 9];
    for j in 0..6 {
        let col_all = to_accel([0, 1, 2, 3, 4, 5].map(|i| d_all[i][j]));
        let col_aero = to_accel([0, 1, 2, 3, 4, 5].map(|i| d_aero[i][j]));
        for i in 0..6 {
            a[i][j] = col_all[i];
            bt[i][j] = -col_aero[i];
        }
    }
    a[0][7] = -G_FT_S2;
    a[1][6] = G_FT_S2;
    a[6][3] = 1.0;
    a[7][4] = 1.0;
    a[8][5] = 1.0;
    let mut b = vec![vec![0.0; n_in]; 9];
    for k in 0..n_in {
        let mut col = [0.0; 6];
        for r in rotors {
            let fm = r.trim.response([0.0; 3], [0.0; 3], r.per_input[k], Part::All);
            for i in 0..3 {
                col[i] += fm.force[i];
                col[i + 3] += fm.moment[i];
            }
        }
        for (row, acc) in b.iter_mut().zip(to_accel(col)) {
            row[k] = acc;
        }
    }
    let c: Vec<Vec<f64>> = (0..6).map(|i| (0..9).map(|j| f64::from(i == j)).collect()).collect();
    let file = VehicleFile {
        name: name.clone(),
        a,
        b,
        c,
        d: vec![vec![0.0; n_in]; 6],
        bt,
        state_names: STATES.iter().map(|s| s.0.to_string()).collect(),
        state_units: STATES.iter().map(|s| s.1.to_string()).collect(),
        input_names: inputs.iter().map(|s| s.0.to_string()).collect(),
        input_units: inputs.iter().map(|s| s.1.to_string()).collect(),
        output_names: STATES[..6].iter().map(|s| s.0.to_string()).collect(),
        output_units: STATES[..6].iter().map(|s| s.1.to_string()).collect(),
        trim: parts.trim.clone(),
        provenance: format!(
            "{} {FIDELITY_MARK}{} (9 states).",
            parts.provenance,
            Fidelity::QuasiStatic
        ),
    };
    Ok(LinearVehicle::try_from(file)?.with_fidelity(Fidelity::QuasiStatic))
}

/// The body accelerations `(F / m, I^-1 M)` of a force and moment `col = (F, M)` (lb, ft lb).
fn body_accelerations(airframe: &Airframe, col: [f64; 6]) -> [f64; 6] {
    let (m, ii) = (airframe.mass_slug(), airframe.inverse_inertia());
    let mut out = [0.0; 6];
    for i in 0..3 {
        out[i] = col[i] / m;
        out[i + 3] = (0..3).map(|k| ii[i][k] * col[k + 3]).sum();
    }
    out
}

/// The closed-form quasi-static per-rotor gust matrices, hub and disk rates (9 x 3N each):
/// column `3 i + j` is minus the body accelerations of rotor i's aerodynamic response to a
/// unit hub velocity along body axis j, and of the disk minus those to a unit rate about
/// body axis j with the hub's velocity through the air
/// unchanged ([`RotorTrim::response`](crate::rotor::RotorTrim::response) with `v = -e_j x
/// r_hub`); the kinematic rows take none.
fn quasi_static_rotor_gusts(parts: &HoverParts) -> Result<(Matrix, Matrix)> {
    parts.airframe.validate()?;
    let n = parts.rotors.len();
    let (mut hub, mut disk) = (Matrix::zeros(9, 3 * n), Matrix::zeros(9, 3 * n));
    let minus_accelerations = |r: &RotorSpec, v: [f64; 3], w: [f64; 3]| {
        let fm = r.trim.response(v, w, RotorInput::default(), Part::Aerodynamic);
        let (f, mo) = (fm.force, fm.moment);
        body_accelerations(&parts.airframe, [f[0], f[1], f[2], mo[0], mo[1], mo[2]]).map(|a| -a)
    };
    for (i, r) in parts.rotors.iter().enumerate() {
        for j in 0..3 {
            let mut e = [0.0; 3];
            e[j] = 1.0;
            for (k, a) in minus_accelerations(r, e, [0.0; 3]).into_iter().enumerate() {
                hub[(k, 3 * i + j)] = a;
            }
            let h = r.trim.params.hub_ft;
            let minus_e_cross_r =
                [e[2] * h[1] - e[1] * h[2], e[0] * h[2] - e[2] * h[0], e[1] * h[0] - e[0] * h[1]];
            for (k, a) in minus_accelerations(r, minus_e_cross_r, e).into_iter().enumerate() {
                disk[(k, 3 * i + j)] = a;
            }
        }
    }
    Ok((hub, disk))
}

/// How multirotor rotors are controlled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum RotorControl {
    /// Collective pitch per rotor (inputs in rad), fixed speed.
    Collective,
    /// Rotor speed per rotor (inputs in rad/s), fixed pitch.
    Rpm,
}

impl RotorControl {
    /// One unit of the rotor command: 1 rad of collective or 1 rad/s of speed.
    pub fn unit_input(self) -> RotorInput {
        match self {
            RotorControl::Collective => RotorInput { theta0_rad: 1.0, ..RotorInput::default() },
            RotorControl::Rpm => RotorInput { omega_rad_s: 1.0, ..RotorInput::default() },
        }
    }
}

/// An N-rotor multirotor: rotors, mass properties and the mixer from the four axis inputs
/// (collective, longitudinal, lateral, directional) to each rotor's pitch or speed.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Multirotor {
    /// Name of the model.
    pub name: String,
    /// Mass properties.
    pub airframe: Airframe,
    /// Rotors (equal trim thrust share).
    pub rotors: Vec<RotorParams>,
    /// Pitch or speed control.
    pub control: RotorControl,
    /// Mixer: per rotor, its command per unit of `[collective, longitudinal, lateral,
    /// directional]`. Signs: longitudinal positive nose down, lateral positive right wing
    /// down, directional positive nose right.
    pub mixer: Vec<[f64; 4]>,
    /// Air density, slug/ft^3.
    pub rho_slug_ft3: f64,
    /// Provenance text.
    pub provenance: String,
    /// Servo, motor and delay data (used at [`Fidelity::Full`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub actuation: Actuation,
}

/// The mixer of a quadrotor from its rotor positions and spins (unit commands).
pub fn quad_mixer(rotors: &[RotorParams]) -> Vec<[f64; 4]> {
    rotors
        .iter()
        .map(|r| {
            let (x, y) = (r.hub_ft[0], r.hub_ft[1]);
            [1.0, -x.signum(), -y.signum(), r.spin.sign()]
        })
        .collect()
}

impl Multirotor {
    /// The quasi-static hover model. Inputs `col, lon, lat, ped` in rad (collective) or
    /// rad/s (RPM).
    pub fn linearize(&self) -> Result<LinearVehicle> {
        self.linearize_at(Fidelity::QuasiStatic)
    }

    /// The hover model at `level`.
    pub fn linearize_at(&self, level: Fidelity) -> Result<LinearVehicle> {
        self.parts()?.at(level)
    }

    /// The rotors at trim and the rest of the model data.
    pub fn parts(&self) -> Result<HoverParts> {
        positive("rho_slug_ft3", self.rho_slug_ft3)?;
        if self.rotors.is_empty() {
            return Err(VehicleError::Field { field: "rotors", problem: "no rotors".into() });
        }
        if self.mixer.len() != self.rotors.len() {
            return Err(VehicleError::Field {
                field: "mixer",
                problem: format!("{} rows for {} rotors", self.mixer.len(), self.rotors.len()),
            });
        }
        let share = self.airframe.weight_lb / self.rotors.len() as f64;
        let mut rotors = Vec::new();
        for (i, (p, mix)) in self.rotors.iter().zip(&self.mixer).enumerate() {
            let t = p.trim(share, self.rho_slug_ft3, &format!("rotors[{i}]"))?;
            let unit = self.control.unit_input();
            let per_input = mix.iter().map(|&k| unit.scaled(k)).collect();
            let rpm = self.control == RotorControl::Rpm;
            rotors.push(RotorSpec { label: format!("rotor{}", i + 1), trim: t, per_input, rpm });
        }
        let unit = match self.control {
            RotorControl::Collective => "rad",
            RotorControl::Rpm => "rad/s",
        };
        let mut trim = BTreeMap::new();
        trim.insert("airspeed_ft_s".into(), 0.0);
        for r in &rotors {
            trim.insert(format!("{}.omega_rad_s", r.label), r.trim.params.omega_rad_s);
        }
        trim.insert("thrust_per_rotor_lb".into(), share);
        trim.insert("collective_075_rad".into(), rotors[0].trim.theta75_rad);
        trim.insert("inflow_ratio".into(), rotors[0].trim.lambda0);
        Ok(HoverParts {
            name: self.name.clone(),
            airframe: self.airframe,
            rotors,
            inputs: vec![("col", unit), ("lon", unit), ("lat", unit), ("ped", unit)],
            trim,
            provenance: self.provenance.clone(),
            actuation: self.actuation.clone(),
        })
    }
}

/// Stick gearings of a single-main-rotor helicopter, blade pitch in rad per inch of stick
/// or pedal. For the cyclic they are read as the disc tilt per inch of a rotor without
/// flap stiffness coupling (`S = 0`): forward stick gives `theta1s = -lon`, right stick
/// `theta1c = -lat` (the disc then tilts forward / right by that angle; with `S > 0` it also
/// tilts sideways, `docs/rotor-dynamics.md` section 4 item 5).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Gearing {
    /// Lateral cyclic, rad/in (disc tilt right per inch right stick).
    pub lat: f64,
    /// Longitudinal cyclic, rad/in (disc tilt forward per inch forward stick).
    pub lon: f64,
    /// Tail-rotor collective, rad/in of pedal.
    pub ped: f64,
    /// Main-rotor collective, rad/in.
    pub col: f64,
}

/// A single-main-rotor helicopter with a tail rotor.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Helicopter {
    /// Name of the model.
    pub name: String,
    /// Mass properties.
    pub airframe: Airframe,
    /// Main rotor (thrust carries the weight).
    pub main: RotorParams,
    /// Tail rotor (thrust balances the main-rotor torque).
    pub tail: RotorParams,
    /// Stick gearings.
    pub gearing: Gearing,
    /// Air density, slug/ft^3.
    pub rho_slug_ft3: f64,
    /// Provenance text.
    pub provenance: String,
    /// Servo and delay data (used at [`Fidelity::Full`]).
    #[cfg_attr(feature = "serde", serde(default))]
    pub actuation: Actuation,
}

impl Gearing {
    /// Per input `lat, lon, ped, col` (one inch each), the main- and tail-rotor commands.
    pub fn rotor_inputs(&self) -> (Vec<RotorInput>, Vec<RotorInput>) {
        let none = RotorInput::default();
        let main = vec![
            RotorInput { theta1c_rad: -self.lat, ..none },
            RotorInput { theta1s_rad: -self.lon, ..none },
            none,
            RotorInput { theta0_rad: self.col, ..none },
        ];
        let tail = vec![none, none, RotorInput { theta0_rad: self.ped, ..none }, none];
        (main, tail)
    }
}

impl Helicopter {
    /// The quasi-static hover model. Inputs `lat, lon, ped, col` in inches (the CETI
    /// channel order).
    pub fn linearize(&self) -> Result<LinearVehicle> {
        self.linearize_at(Fidelity::QuasiStatic)
    }

    /// The hover model at `level`.
    pub fn linearize_at(&self, level: Fidelity) -> Result<LinearVehicle> {
        self.parts()?.at(level)
    }

    /// The rotors at trim and the rest of the model data.
    pub fn parts(&self) -> Result<HoverParts> {
        positive("rho_slug_ft3", self.rho_slug_ft3)?;
        let mr = self.main.trim(self.airframe.weight_lb, self.rho_slug_ft3, "main")?;
        // tail thrust T_tr |x_t| balances the main-rotor torque (moment arm in the x-y plane)
        let arm = (self.tail.hub_ft[0].powi(2) + self.tail.hub_ft[1].powi(2)).sqrt();
        positive("tail.hub_ft (distance from the CG)", arm)?;
        let tr = self.tail.trim(mr.torque_ft_lb / arm, self.rho_slug_ft3, "tail")?;
        let (main_inputs, tail_inputs) = self.gearing.rotor_inputs();
        let mut trim = BTreeMap::new();
        trim.insert("airspeed_ft_s".into(), 0.0);
        trim.insert("main_thrust_lb".into(), mr.thrust_lb);
        trim.insert("main_collective_075_rad".into(), mr.theta75_rad);
        trim.insert("main_torque_ft_lb".into(), mr.torque_ft_lb);
        trim.insert("tail_thrust_lb".into(), tr.thrust_lb);
        trim.insert("tail_collective_075_rad".into(), tr.theta75_rad);
        trim.insert("inflow_ratio".into(), mr.lambda0);
        trim.insert("main.omega_rad_s".into(), self.main.omega_rad_s);
        trim.insert("tail.omega_rad_s".into(), self.tail.omega_rad_s);
        let rotors = vec![
            RotorSpec { label: "main".into(), trim: mr, per_input: main_inputs, rpm: false },
            RotorSpec { label: "tail".into(), trim: tr, per_input: tail_inputs, rpm: false },
        ];
        Ok(HoverParts {
            name: self.name.clone(),
            airframe: self.airframe,
            rotors,
            inputs: vec![("lat", "in"), ("lon", "in"), ("ped", "in"), ("col", "in")],
            trim,
            provenance: self.provenance.clone(),
            actuation: self.actuation.clone(),
        })
    }
}
