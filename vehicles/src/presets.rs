//! Vehicle presets with their provenance (`docs/vehicles.md`, presets).

use crate::dynamics::Actuation;
use crate::error::Result;
use crate::error::VehicleError;
use crate::fidelity::Fidelity;
use crate::hover::HoverParts;
use crate::hover::{Airframe, Gearing, Helicopter, Multirotor, RotorControl, quad_mixer};
use crate::model::LinearVehicle;
use crate::rotor::{ApparentMass, Inflow, RHO_SEA_LEVEL_SLUG_FT3, RotorParams, RotorTerms, Spin};
use crate::vehicle_file::VehicleFile;

const IN_PER_FT: f64 = 12.0;

/// Assumed first-order servo time constant of the helicopter and the collective quadrotor,
/// s (bandwidth 25 rad/s).
pub const SERVO_TIME_CONSTANT_S: f64 = 0.04;
const SERVO_PROVENANCE: &str = "first-order servos of 0.04 s per control channel, assumed: no public \
UH-60A primary-servo value was found; 0.04 s lies inside the 0.036-0.090 s equivalent delays identified \
for the OH-58D in hover (Ham, Gardner and Tischler), which lump servo, linkage and rotor lags.";

/// UH-60A parameters (NASA TM 85890, Hilbert 1984, as transcribed publicly; the sheet's
/// values). Stations/waterlines in inches: CG STA 360.4 WL 247.2, main hub STA 341.2
/// WL 315.0, tail hub STA 732.0 WL 324.7 (STA aft-positive, WL up-positive).
pub fn uh60_params() -> Helicopter {
    let cg = (360.4, 247.2);
    let pos = |sta: f64, wl: f64| [(cg.0 - sta) / IN_PER_FT, 0.0, -(wl - cg.1) / IN_PER_FT];
    let shaft = 3f64.to_radians();
    let e: f64 = 0.04659; // hinge offset e/R: lambda_beta^2 = 1 + (3/2) e / (1 - e) (uniform blade)
    let main = RotorParams {
        radius_ft: 26.83,
        omega_rad_s: 27.0,
        blades: 4,
        chord_ft: 1.73,
        solidity: 0.0821,
        lift_slope_per_rad: 5.73,
        twist_rad: (-18f64).to_radians(),
        lock_number: 8.1936,
        flap_frequency_ratio: (1.0 + 1.5 * e / (1.0 - e)).sqrt(),
        cd0: 0.01,
        hub_ft: pos(341.2, 315.0),
        axis: [shaft.sin(), 0.0, -shaft.cos()],
        spin: Spin::Ccw,
        pitch_flap_coupling: 0.0,
        // uniform (momentum) inflow: the quasi-steady Pitt-Peters harmonics cut every cyclic
        // term's Lock number to gamma* and raise L_p from -3.56 to -5.38 1/s, 60 % beyond
        // TM 85890's -3.35 (docs/vehicles.md, "Presets against published data")
        inflow: Inflow::Uniform,
        terms: RotorTerms::default(),
    };
    let tail = RotorParams {
        radius_ft: 5.5,
        omega_rad_s: 124.62,
        blades: 4,
        chord_ft: 0.1875 * std::f64::consts::PI * 5.5 / 4.0,
        solidity: 0.1875,
        lift_slope_per_rad: 5.73,
        twist_rad: (-18f64).to_radians(),
        lock_number: 3.3783,
        flap_frequency_ratio: 1.0,
        cd0: 0.01,
        hub_ft: pos(732.0, 324.7),
        axis: [0.0, 1.0, 0.0],
        spin: Spin::Ccw,
        // delta_3 = 35 deg (GenHel, NASA CR-166309, as transcribed in J-GenHel)
        pitch_flap_coupling: 35f64.to_radians().tan(),
        inflow: Inflow::Uniform,
        terms: RotorTerms::default(),
    };
    Helicopter {
        name: "uh60".into(),
        airframe: Airframe { weight_lb: 16400.0, ixx: 5629.0, iyy: 40000.0, izz: 37200.0, ixz: 1670.0 },
        main,
        tail,
        gearing: Gearing { lat: 0.02792, lon: 0.04939, ped: -0.07734, col: 0.02792 },
        rho_slug_ft3: RHO_SEA_LEVEL_SLUG_FT3,
        provenance: "UH-60A hover, sea level: rotor, mass and gearing data of NASA TM 85890 (Hilbert 1984) \
as transcribed in docs/vehicles.md; lambda_beta from e/R = 0.04659; tail delta_3 35 deg (GenHel, NASA \
CR-166309, via J-GenHel); assumed: main and tail lift slope 5.73/rad, Cd0 0.01, tail-rotor chord from its \
solidity, tail flap ratio 1, CCW main rotor; rotor model of turb-vehicles (docs/rotor-dynamics.md: \
flapping in multi-blade coordinates, uniform main- and tail-rotor inflow; no fuselage \
or tail surfaces)."
            .into(),
        actuation: Actuation {
            servo_time_constant_s: Some(SERVO_TIME_CONSTANT_S),
            provenance: SERVO_PROVENANCE.into(),
            ..Actuation::default()
        },
    }
}

/// [`uh60_params`] with Pitt-Peters dynamic inflow on the main rotor (uniform, harmonics
/// `lambda1s, lambda1c`) instead of uniform momentum inflow: the rotor-dynamics variant,
/// whose quasi-steady lift deficiency raises L_p to -5.38 1/s against TM 85890's -3.35
/// (`docs/vehicles.md`).
pub fn uh60_pitt_peters_params() -> Helicopter {
    let mut h = uh60_params();
    h.main.inflow = Inflow::PittPeters;
    h.provenance = h.provenance.replace(
        "uniform main- and tail-rotor inflow",
        "Pitt-Peters main-rotor and uniform tail-rotor inflow",
    );
    h.name = "uh60-pitt-peters".into();
    h
}

/// The UH-60A hover model: 9 body states, the four mixer inputs in inches, and a hover that
/// needs stabilizing (the thesis closes the loop).
///
/// ```
/// let v = turb_vehicles::presets::uh60()?;
/// assert_eq!(v.state_names(), ["u", "v", "w", "p", "q", "r", "phi", "theta", "psi"]);
/// assert_eq!(v.input_names(), ["lat", "lon", "ped", "col"]);
/// assert_eq!(v.gust_units(), ["ft/s", "ft/s", "ft/s", "rad/s", "rad/s", "rad/s"]);
/// assert_eq!(v.derivative("theta", "q")?, 1.0);                   // theta' = q
/// // the two hover oscillations (one entry per complex pair) are unstable; mirroring moves
/// // exactly those to the left (the heading integrator stays at 0)
/// let unstable = |v| turb_vehicles::modes(v).map(|m| m.iter().filter(|m| m.eigenvalue.re > 1e-9).count());
/// assert_eq!(unstable(&v)?, 2);
/// let (closed, _k) = turb_vehicles::Stabilization::Mirror.apply(&v)?;
/// assert_eq!(unstable(&closed)?, 0);
/// # Ok::<(), turb_vehicles::VehicleError>(())
/// ```
pub fn uh60() -> Result<LinearVehicle> {
    uh60_params().linearize()
}

fn quad_rotors(radius: f64, rpm: f64, front_hub_z_ft: f64) -> Vec<RotorParams> {
    let arm = 1.35 * radius;
    let rear_rise = 0.35 * radius;
    let blades = 3;
    let solidity = 0.065;
    let base = RotorParams {
        radius_ft: radius,
        omega_rad_s: rpm * std::f64::consts::PI / 30.0,
        blades,
        chord_ft: solidity * std::f64::consts::PI * radius / blades as f64,
        solidity,
        lift_slope_per_rad: 5.73,
        twist_rad: (-12f64).to_radians(),
        lock_number: 3.66,
        flap_frequency_ratio: 1.030,
        cd0: 0.01,
        hub_ft: [0.0; 3],
        axis: [0.0, 0.0, -1.0],
        spin: Spin::Ccw,
        pitch_flap_coupling: 0.0,
        inflow: Inflow::Uniform,
        terms: RotorTerms::default(),
    };
    square_x(&base, arm, front_hub_z_ft, rear_rise)
}

/// Four copies of `base` on a square X layout (`x = y = +-arm`), front-right and rear-left
/// CCW, front-left and rear-right CW (seen from above); rear hubs `rear_rise` higher.
fn square_x(base: &RotorParams, arm: f64, front_hub_z_ft: f64, rear_rise: f64) -> Vec<RotorParams> {
    [(arm, arm, Spin::Ccw), (arm, -arm, Spin::Cw), (-arm, -arm, Spin::Ccw), (-arm, arm, Spin::Cw)]
        .into_iter()
        .map(|(x, y, spin)| {
            let z = if x > 0.0 { front_hub_z_ft } else { front_hub_z_ft - rear_rise };
            RotorParams { hub_ft: [x, y, z], spin, ..base.clone() }
        })
        .collect()
}

/// NASA 1-passenger electric quadrotor (Johnson, Silva, Solis 2018; resized by Malpica and
/// Withrow-Maser 2020), collective-controlled: 4 x 3 blades, R 6.5 ft, 662 rpm.
pub fn nasa_quad_params(control: RotorControl) -> Multirotor {
    let (radius, rpm, label) = match control {
        RotorControl::Collective => (6.5, 662.0, "collective-controlled (R 6.5 ft, 662 rpm)"),
        RotorControl::Rpm => (6.4, 671.0, "RPM-controlled (R 6.4 ft, 671 rpm)"),
    };
    let rotors = quad_rotors(radius, rpm, -1.5);
    Multirotor {
        name: match control {
            RotorControl::Collective => "nasa-quad".into(),
            RotorControl::Rpm => "nasa-quad-rpm".into(),
        },
        airframe: Airframe { weight_lb: 1287.0, ixx: 735.8, iyy: 803.2, izz: 971.9, ixz: 0.0 },
        mixer: quad_mixer(&rotors),
        rotors,
        control,
        rho_slug_ft3: RHO_SEA_LEVEL_SLUG_FT3,
        provenance: format!(
            "NASA 1-passenger quadrotor, {label}, sea level: values of Johnson, Silva, Solis (2018) \
as resized by Malpica and Withrow-Maser (2020), Table 1, as reported in docs/vehicles.md \
(3 blades, solidity 0.065, twist -12 deg, flap 1.030/rev, Lock 3.66, 1287 lb, Ixx 735.8 Iyy 803.2 \
Izz 971.9 slug ft^2, hubs at +-1.35 R, rear rotors 0.35 R higher; FR and RL CCW). Assumed: lift \
slope 5.73/rad, Cd0 0.01, front hubs 1.5 ft above the CG, no rotor-rotor interference."
        ),
        actuation: match control {
            RotorControl::Collective => Actuation {
                servo_time_constant_s: Some(SERVO_TIME_CONSTANT_S),
                provenance: SERVO_PROVENANCE.into(),
                ..Actuation::default()
            },
            RotorControl::Rpm => Actuation {
                motor_time_constant_s: Some(0.15),
                provenance: "rotor-speed loop of 0.15 s per rotor, assumed (no published value): the \
blades alone (J = N_b I_beta = 8.16 slug ft^2) and the aerodynamic torque (dQ/dOmega = 2 Q / Omega) give \
2.1 s, so the bandwidth is the motor controller's."
                    .into(),
                ..Actuation::default()
            },
        },
    }
}

/// The collective-controlled NASA quadrotor hover model.
pub fn nasa_quad() -> Result<LinearVehicle> {
    nasa_quad_params(RotorControl::Collective).linearize()
}

/// The RPM-controlled NASA quadrotor hover model.
pub fn nasa_quad_rpm() -> Result<LinearVehicle> {
    nasa_quad_params(RotorControl::Rpm).linearize()
}

/// The preset vehicles: hover models from rotor physics (`docs/vehicles.md`), each with its
/// provenance. Their names are written once, here ([`Preset::NAMES`]): the command line, the
/// scenario schema and Python take these.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Preset {
    /// The UH-60 class single-main-rotor helicopter with tail rotor.
    Uh60,
    /// The NASA quadrotor, collective-pitch control.
    NasaQuad,
    /// The NASA quadrotor, RPM control.
    NasaQuadRpm,
    /// An Iris+ class small quadrotor, RPM control.
    IrisPlus,
    /// The thesis's 4-state longitudinal Iris+ model from `iris-plus` (M_q = 0, lag 20 1/s,
    /// delay 0.02 s: assumed values, the identified ones are not available).
    IrisPlusLongitudinal,
}

turb_names::names!(Preset, "preset", {
    Uh60 => "uh60",
    NasaQuad => "nasa-quad",
    NasaQuadRpm => "nasa-quad-rpm",
    IrisPlus => "iris-plus",
    IrisPlusLongitudinal => "iris-plus-longitudinal",
});

impl Preset {
    /// The quasi-static hover model.
    pub fn build(self) -> Result<LinearVehicle> {
        match self {
            Preset::Uh60 => uh60(),
            Preset::NasaQuad => nasa_quad(),
            Preset::NasaQuadRpm => nasa_quad_rpm(),
            Preset::IrisPlus => iris_plus(),
            Preset::IrisPlusLongitudinal => {
                iris_plus().and_then(|h| iris_longitudinal(&h, Some(0.0), 20.0, 0.02))
            }
        }
    }

    /// The rotor model every fidelity level is derived from; `None` for
    /// `iris-plus-longitudinal`, which has none.
    pub fn parts(self) -> Option<Result<HoverParts>> {
        Some(match self {
            Preset::Uh60 => uh60_params().parts(),
            Preset::NasaQuad => nasa_quad_params(RotorControl::Collective).parts(),
            Preset::NasaQuadRpm => nasa_quad_params(RotorControl::Rpm).parts(),
            Preset::IrisPlus => iris_plus_params().parts(),
            Preset::IrisPlusLongitudinal => return None,
        })
    }

    /// The model at a fidelity level; `iris-plus-longitudinal` exists at `quasi-static` only.
    pub fn at(self, level: Fidelity) -> Result<LinearVehicle> {
        if level == Fidelity::QuasiStatic {
            return self.build();
        }
        match self.parts() {
            Some(parts) => parts.and_then(|p| p.at(level)),
            None => Err(VehicleError::Field {
                field: "fidelity",
                problem: format!(
                    "{self} is the thesis's 4-state model: quasi-static only, not {level}"
                ),
            }),
        }
    }
}

/// A preset by name ([`Preset`]'s names), quasi-static; `None` for another name.
pub fn preset(name: &str) -> Option<Result<LinearVehicle>> {
    name.parse::<Preset>().ok().map(Preset::build)
}

/// The rotor model of a physical preset by name ([`Preset::parts`]).
pub fn preset_parts(name: &str) -> Option<Result<HoverParts>> {
    name.parse::<Preset>().ok().and_then(Preset::parts)
}

/// One physical parameter of a preset changed, for sensitivity studies
/// ([`Preset::parts_varied`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Variation {
    /// The first-order servo time constant of every control channel, s (finite, > 0).
    ServoTimeConstant(f64),
    /// Every rotor's Lock number times this factor (finite, > 0).
    LockNumberScale(f64),
    /// Every rotor's uniform-inflow apparent mass `M11` (finite, > 0; Pitt-Peters
    /// `128 / (75 pi)` = 0.5432, the impermeable disc `8 / (3 pi)` = 0.8488): it scales the
    /// inflow time constant at the levels with dynamic inflow.
    InflowApparentMass(f64),
}

impl Variation {
    fn apply_rotor(self, r: &mut RotorParams) {
        match self {
            Variation::LockNumberScale(k) => r.lock_number *= k,
            Variation::InflowApparentMass(m) => r.terms.apparent_mass = ApparentMass::Value(m),
            Variation::ServoTimeConstant(_) => {}
        }
    }

    fn apply_actuation(self, a: &mut Actuation) {
        if let Variation::ServoTimeConstant(tau) = self {
            a.servo_time_constant_s = Some(tau);
        }
    }

    fn check(self) -> Result<Self> {
        let (name, v) = match self {
            Variation::ServoTimeConstant(v) => ("servo_time_constant_s", v),
            Variation::LockNumberScale(v) => ("lock_number_scale", v),
            Variation::InflowApparentMass(v) => ("inflow_apparent_mass", v),
        };
        turb_names::positive(name, v).map_err(VehicleError::InvalidParameter)?;
        Ok(self)
    }
}

impl Preset {
    /// The preset's hover parts with one parameter changed; `None` for a preset without
    /// parts ([`Preset::parts`]).
    pub fn parts_varied(self, variation: Variation) -> Option<Result<HoverParts>> {
        let v = match variation.check() {
            Ok(v) => v,
            Err(e) => return Some(Err(e)),
        };
        let helicopter = |mut h: Helicopter| {
            v.apply_rotor(&mut h.main);
            v.apply_rotor(&mut h.tail);
            v.apply_actuation(&mut h.actuation);
            h.parts()
        };
        let multirotor = |mut m: Multirotor| {
            m.rotors.iter_mut().for_each(|r| v.apply_rotor(r));
            v.apply_actuation(&mut m.actuation);
            m.parts()
        };
        Some(match self {
            Preset::Uh60 => helicopter(uh60_params()),
            Preset::NasaQuad => multirotor(nasa_quad_params(RotorControl::Collective)),
            Preset::NasaQuadRpm => multirotor(nasa_quad_params(RotorControl::Rpm)),
            Preset::IrisPlus => multirotor(iris_plus_params()),
            Preset::IrisPlusLongitudinal => return None,
        })
    }
}

/// A preset by name at a fidelity level ([`Preset::at`]); `None` for another name.
pub fn preset_at(name: &str, level: Fidelity) -> Option<Result<LinearVehicle>> {
    name.parse::<Preset>().ok().map(|p| p.at(level))
}

/// An Iris+ class small quadrotor, RPM-controlled. Retail specifications: about 1.28 kg,
/// 0.55 m motor-to-motor diagonal, 10 in two-blade propellers. Everything else is assumed
/// (see the provenance text): the propellers are treated as rotors with the quasi-static
/// flapping of [`crate::rotor`], which for stiff plastic propellers overstates the disc
/// tilt (an upper bound on X_u and M_u).
pub fn iris_plus_params() -> Multirotor {
    let kg_to_lb = 2.204_622_621_8;
    let m_to_ft = 1.0 / 0.3048;
    let arm = 0.55 / 2.0 * m_to_ft / std::f64::consts::SQRT_2; // x = y for a square X frame
    let radius = 5.0 / 12.0;
    let base = RotorParams {
        radius_ft: radius,
        omega_rad_s: 541.0,
        blades: 2,
        chord_ft: 0.07,
        solidity: 2.0 * 0.07 / (std::f64::consts::PI * radius),
        lift_slope_per_rad: 5.0,
        twist_rad: (-20f64).to_radians(),
        lock_number: 0.8,
        flap_frequency_ratio: 1.0,
        cd0: 0.015,
        hub_ft: [0.0; 3],
        axis: [0.0, 0.0, -1.0],
        spin: Spin::Ccw,
        pitch_flap_coupling: 0.0,
        inflow: Inflow::Uniform,
        terms: RotorTerms::default(),
    };
    let rotors: Vec<RotorParams> = [
        (arm, arm, Spin::Ccw),
        (arm, -arm, Spin::Cw),
        (-arm, -arm, Spin::Ccw),
        (-arm, arm, Spin::Cw),
    ]
    .into_iter()
    .map(|(x, y, spin)| RotorParams { hub_ft: [x, y, -0.1], spin, ..base.clone() })
    .collect();
    Multirotor {
        name: "iris-plus".into(),
        airframe: Airframe { weight_lb: 1.28 * kg_to_lb, ixx: 0.0092, iyy: 0.0092, izz: 0.0165, ixz: 0.0 },
        mixer: quad_mixer(&rotors),
        rotors,
        control: RotorControl::Rpm,
        rho_slug_ft3: RHO_SEA_LEVEL_SLUG_FT3,
        provenance: "Iris+ class quadrotor, sea level. Retail: 1.28 kg, 0.55 m motor diagonal (square X \
assumed), 10 in 2-blade propellers, RPM control. Assumed: hover speed 541 rad/s (C_T/sigma ~ 0.1), chord \
0.07 ft, twist -20 deg, lift slope 5.0/rad, Cd0 0.015, Lock number 0.8, flap ratio 1 (quasi-static rotor \
flapping, an upper bound for stiff propellers), hubs 0.1 ft above the CG, inertias Ixx = Iyy = 0.0092, \
Izz = 0.0165 slug ft^2 (point masses at the motors plus a central body). Not the identified model of \
Juhasz et al., whose values are not available to this project."
            .into(),
        actuation: Actuation {
            motor_time_constant_s: Some(0.02),
            input_delay_s: Some(0.02),
            pade_order: Some(2),
            provenance: "motor lag 0.02 s, between the 0.0125 s (up) and 0.025 s (down) of the PX4 \
Gazebo Iris model (a simulation default, not a measurement); input delay 0.02 s (the project's \
iris-plus-longitudinal assumption) as a second-order Pade approximation."
                .into(),
            servo_time_constant_s: None,
            servo_damping_ratio: None,
        },
    }
}

/// The Iris+ class hover model.
pub fn iris_plus() -> Result<LinearVehicle> {
    iris_plus_params().linearize()
}

/// The thesis's 4-state Iris longitudinal model (eq. 21) derived from a 9-state hover model:
/// states `u, q, theta, delta_lag` with `u' = X_u u - g theta`,
/// `q' = M_u u + M_q q + M_delta delta_lag`, `theta' = q`,
/// `delta_lag' = -lag delta_lag + lag delta_lon(t - tau)`.
///
/// `X_u`, `M_u`, `M_q` and `M_delta` (per unit of the `lon` input) are read from `hover`;
/// `mq` overrides `M_q` (the thesis uses `M_q = 0`, as identified). The actuator lag (1/s)
/// and the pure delay `tau` (s) are parameters; the delay is recorded in `trim` as
/// `input_delay_s` (apply it with `turb_lti_sim::c2d_with_input_delay`). Bt takes
/// `[u_g, q_g]` as `[[-X_u, 0], [-M_u, -M_q], [0, 0], [0, 0]]` (thesis eq. 22); the other
/// gust columns are zero.
pub fn iris_longitudinal(
    hover: &LinearVehicle,
    mq: Option<f64>,
    lag_per_s: f64,
    delay_s: f64,
) -> Result<LinearVehicle> {
    crate::error::positive("lag_per_s", lag_per_s)?;
    if !(delay_s.is_finite() && delay_s >= 0.0) {
        return Err(crate::error::VehicleError::InvalidParameter(
            turb_names::InvalidParameter::new("delay_s", "finite and >= 0", delay_s),
        ));
    }
    let ilon = hover.input_index("lon")?;
    let lon_unit = hover.inputs()[ilon].1.clone();
    let xu = hover.derivative("u", "u")?;
    let g = -hover.derivative("u", "theta")?;
    let mu = hover.derivative("q", "u")?;
    let hover_mq = hover.derivative("q", "q")?;
    let mq = mq.unwrap_or(hover_mq);
    let md = hover.control_derivative("q", "lon")?;
    let a = vec![
        vec![xu, 0.0, -g, 0.0],
        vec![mu, mq, 0.0, md],
        vec![0.0, 1.0, 0.0, 0.0],
        vec![0.0, 0.0, 0.0, -lag_per_s],
    ];
    let mut bt = vec![vec![0.0; 6]; 4];
    bt[0][0] = -xu;
    bt[1][0] = -mu;
    bt[1][4] = -mq;
    let mut trim = hover.trim().clone();
    trim.insert("input_delay_s".into(), delay_s);
    trim.insert("actuator_lag_per_s".into(), lag_per_s);
    let file = VehicleFile {
        name: format!("{}-longitudinal", hover.name()),
        a,
        b: vec![vec![0.0], vec![0.0], vec![0.0], vec![lag_per_s]],
        c: vec![vec![1.0, 0.0, 0.0, 0.0], vec![0.0, 1.0, 0.0, 0.0], vec![0.0, 0.0, 1.0, 0.0]],
        d: vec![vec![0.0]; 3],
        bt,
        state_names: ["u", "q", "theta", "delta_lag"].map(String::from).to_vec(),
        state_units: ["ft/s", "rad/s", "rad", lon_unit.as_str()].map(String::from).to_vec(),
        input_names: vec!["lon".into()],
        input_units: vec![lon_unit.clone()],
        output_names: ["u", "q", "theta"].map(String::from).to_vec(),
        output_units: ["ft/s", "rad/s", "rad"].map(String::from).to_vec(),
        trim,
        provenance: format!(
            "4-state longitudinal model (thesis eq. 21) from {}: X_u, M_u, M_delta of the hover model, \
M_q {}, actuator lag {lag_per_s} 1/s and delay {delay_s} s as given. {}",
            hover.name(),
            if mq == hover_mq { "of the hover model".to_string() } else { format!("set to {mq}") },
            hover.provenance()
        ),
    };
    file.try_into()
}
