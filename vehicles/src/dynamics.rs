//! Higher-order hover models: blade flapping in multi-blade coordinates, dynamic inflow,
//! servos, motors and input delays, at a selectable [`Fidelity`]
//! (`docs/rotor-dynamics.md`).
//!
//! The full model is assembled as a descriptor system ([`crate::descriptor`]) from one
//! equation per state, in nondimensional rotor quantities of each rotor's hub frame
//! (`z_h = -n`; mirrored for a CW rotor so that every rotor turns CCW in its frame):
//! - flapping, second order (`beta0, beta1c, beta1s, betad` and their rates, rad and rad/s;
//!   `betad` for an even blade count): `beta** + C beta* + K beta = F` with
//!   `C = [[d,0,0,0],[0,d,2,0],[0,-2,d,0],[0,0,0,d]]`,
//!   `K = [[nu_e^2,0,0,0],[0,nu_e^2-1,d,0],[0,-d,nu_e^2-1,0],[0,0,0,nu_e^2]]`, `d = gamma/8`,
//!   `()* = d/dpsi = (1/Omega) d/dt`, and
//!   `F0 = d [theta0 - (4/3) eps] + (M_b / (I_b Omega^2)) wdot_hub`,
//!   `F1c = d [theta1c - lambda1c + qbar_a + K_mu mu_y - (4/3) beta0t mu_x] + 2 pbar + qbar*`,
//!   `F1s = d [theta1s - lambda1s + pbar_a + K_mu mu_x + (4/3) beta0t mu_y] - 2 qbar + pbar*`,
//!   with `eps = lambda0 - mu_z - lambda_h dOmega/Omega` the inflow perturbation seen by the
//!   blades and `M_b / I_b = 3 / (2 R)` (uniform blade: an assumption);
//! - or the first-order tip-path-plane form of the cyclic modes ([`Fidelity::Tpp`]):
//!   `tau beta1c' = -beta1c + S beta1s - F1s/d`, `tau beta1s' = -beta1s - S beta1c + F1c/d`,
//!   `tau = 16 / (gamma Omega)`, `S = (nu_e^2 - 1)/d`, F without its `pbar*, qbar*` parts;
//! - inflow: Pitt-Peters for [`Inflow::PittPeters`] rotors,
//!   `(M11/Omega) lambda0' = dC_T - 4 lambda_h lambda0 + 2 lambda_h mu_z`,
//!   `(M22/Omega) lambda1s' = C_1s - (V_m/2) lambda1s` (and `1c`), with
//!   `C_1s = (sigma a/16)[theta1s - K_P beta1s - lambda1s + pbar_a + K_mu mu_x +
//!   (4/3) beta0t mu_y - beta1s* + beta1c]` and
//!   `C_1c = (sigma a/16)[theta1c - K_P beta1c - lambda1c + qbar_a + K_mu mu_y -
//!   (4/3) beta0t mu_x - beta1c* - beta1s]`; the first row alone for uniform inflow;
//! - thrust and torque: `dC_T = 2 C_T w + (sigma a/6)(theta0 - K_P beta0) - (sigma a/4) eps -
//!   (sigma a/6) beta0*`, `dC_Q = lambda_h dC_T + C_T (lambda0 - mu_z) - lambda_h C_T w +
//!   2 C_Q0 w` with `w = dOmega/Omega`; hub loads `F_h = (T beta1c, -T beta1s, -F0 dC_T)`,
//!   `M_h = (-K_b' beta1s, -K_b' beta1c, F0 R dC_Q)`, `K_b' = (N_b/2) I_b Omega^2 (nu^2 - 1)`;
//! - servos `delta' = (delta_cmd - delta) / tau_s` (or second order `w^2 / (s^2 + 2 zeta w s + w^2)`,
//!   `w = 1 / tau_s`, with `servo_damping_ratio`) per control channel ahead of the mixer,
//!   motors `Omega' = (Omega_cmd - Omega) / tau_m` per RPM-controlled rotor, and a Pade
//!   approximation of an input delay (first order `(1 - s tau/2)/(1 + s tau/2)`, second order
//!   `(1 - s tau/2 + s^2 tau^2/12)/(1 + s tau/2 + s^2 tau^2/12)`).
//!
//! Gusts enter only through the air-relative hub velocities `mu` and rates `pbar_a, qbar_a`;
//! the gyroscopic `2 pbar, 2 qbar`, the accelerations `pbar*, qbar*, wdot_hub` and gravity
//! take none. Two-bladed rotors (the Iris+ propellers) keep the quasi-static flapping of
//! [`crate::rotor`] at every level (their non-rotating equations are periodic) and get a
//! uniform inflow state.
//!
//! The levels are the full model with groups of states residualized (singular perturbation
//! with their acceleration coupling dropped, [`crate::descriptor::Descriptor::residualize`]);
//! `quasi-static` is [`crate::rotor`]'s closed form, which equals the residualization of
//! every level (tested).

use crate::descriptor::{
    Descriptor, Form, Shape, Vec3, apply, apply_transpose, const_cross, cross_const,
};
use crate::error::{Result, VehicleError, positive};
use crate::fidelity::{Fidelity, StateKind};
use crate::rotor::{ApparentMass, G_FT_S2, Inflow, M22, RotorInput, RotorTrim};

/// Servo, motor and delay data with provenance (all optional: absent means ideal).
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields, default))]
pub struct Actuation {
    /// Servo time constant per control channel, s: first order `1/(tau s + 1)`, or with
    /// [`Actuation::servo_damping_ratio`] second order with natural frequency `1/tau`.
    pub servo_time_constant_s: Option<f64>,
    /// Damping ratio of a second-order servo `w^2 / (s^2 + 2 zeta w s + w^2)`, `w = 1/tau`
    /// (absent: first order).
    pub servo_damping_ratio: Option<f64>,
    /// First-order rotor-speed (motor and speed loop) time constant, s (RPM control only).
    pub motor_time_constant_s: Option<f64>,
    /// Pure input delay, s, realized as a Pade approximation.
    pub input_delay_s: Option<f64>,
    /// Pade order, 1 or 2 (default 2 when a delay is given).
    pub pade_order: Option<u8>,
    /// Where the numbers come from.
    pub provenance: String,
}

impl Actuation {
    fn validate(&self) -> Result<()> {
        for (name, v) in [
            ("actuation.servo_time_constant_s", self.servo_time_constant_s),
            ("actuation.motor_time_constant_s", self.motor_time_constant_s),
            ("actuation.input_delay_s", self.input_delay_s),
        ] {
            if let Some(v) = v {
                positive(name, v)?;
            }
        }
        if let Some(z) = self.servo_damping_ratio {
            positive("actuation.servo_damping_ratio", z)?;
        }
        if let Some(o) = self.pade_order
            && !(1..=2).contains(&o)
        {
            return Err(VehicleError::InvalidParameter(turb_names::InvalidParameter::new(
                "actuation.pade_order",
                "1 or 2",
                f64::from(o),
            )));
        }
        Ok(())
    }
}

/// A rotor of the model: its trim, label (state-name prefix), the control mapping and, for
/// RPM control, whether it has a motor state.
pub(crate) struct RotorSpec {
    pub label: String,
    pub trim: RotorTrim,
    /// Per control channel, the rotor commands per unit channel signal.
    pub per_input: Vec<RotorInput>,
    pub rpm: bool,
}

/// State indices of one rotor.
struct RotorStates {
    flap: Option<Flap>,
    lambda0: usize,
    lambda1: Option<(usize, usize)>,
    motor: Option<usize>,
}

struct Flap {
    coning: (usize, usize),
    differential: Option<(usize, usize)>,
    /// `(beta1c, beta1s)` and, second order only, their rates.
    cyclic: (usize, usize),
    cyclic_rates: Option<(usize, usize)>,
}

/// The list of states with names and units.
#[derive(Default)]
struct Layout {
    names: Vec<String>,
    units: Vec<String>,
    kinds: Vec<StateKind>,
}

impl Layout {
    fn add(&mut self, kind: StateKind, name: String, unit: &str) -> usize {
        self.names.push(name);
        self.units.push(unit.into());
        self.kinds.push(kind);
        self.names.len() - 1
    }
    fn pair(&mut self, kind: StateKind, prefix: &str, mode: &str) -> (usize, usize) {
        (
            self.add(kind, format!("{prefix}.{mode}"), "rad"),
            self.add(kind, format!("{prefix}.{mode}_dot"), "rad/s"),
        )
    }
}

/// The assembled full model of a vehicle.
pub(crate) struct FullModel {
    pub descriptor: Descriptor,
    pub names: Vec<String>,
    pub units: Vec<String>,
    /// What each state describes, as the layout recorded it.
    pub kinds: Vec<StateKind>,
}

/// Inputs to [`assemble_full`].
pub(crate) struct VehicleSpec<'a> {
    pub mass_slug: f64,
    pub inverse_inertia: [[f64; 3]; 3],
    pub rotors: &'a [RotorSpec],
    pub inputs: &'a [(&'a str, &'a str)],
    pub actuation: &'a Actuation,
    /// Second-order cyclic flapping (false: tip-path-plane form).
    pub second_order: bool,
}

/// Builds the full descriptor model (every state of every level).
pub(crate) fn assemble_full(spec: &VehicleSpec) -> Result<FullModel> {
    spec.actuation.validate()?;
    let mut lay = Layout::default();
    for (name, unit) in crate::model::BODY_STATE_UNITS {
        lay.add(StateKind::Body, name.into(), unit);
    }
    let rotor_states: Vec<RotorStates> =
        spec.rotors.iter().map(|r| rotor_layout(&mut lay, r, spec)).collect::<Result<_>>()?;
    let channels = channel_layout(&mut lay, spec);
    let shape = Shape {
        states: lay.names.len(),
        controls: spec.inputs.len(),
        gusts: POINT_GUSTS + 6 * spec.rotors.len(),
    };
    let mut rows: Vec<Option<(f64, Form)>> = vec![None; shape.states];
    let signals = channel_rows(&mut rows, &channels, spec, shape);
    let ctx = Ctx { shape, rotors: spec.rotors.len() };
    let mut force: Vec3 = [0, 1, 2].map(|_| ctx.zero());
    let mut moment: Vec3 = [0, 1, 2].map(|_| ctx.zero());
    for (i, (r, st)) in spec.rotors.iter().zip(&rotor_states).enumerate() {
        let cmd = rotor_command(&ctx, r, &signals, st, &mut rows, spec);
        let (f, mo) = rotor_rows(&ctx, (i, r), st, &cmd, &mut rows);
        for i in 0..3 {
            force[i] = force[i].clone().plus(1.0, &f[i]);
            moment[i] = moment[i].clone().plus(1.0, &mo[i]);
        }
    }
    body_rows(&ctx, &mut rows, &force, &moment, spec);
    let rows: Vec<(f64, Form)> =
        rows.into_iter().map(|r| r.expect("one equation per state")).collect();
    Ok(FullModel {
        descriptor: Descriptor::from_rows(shape, &rows),
        names: lay.names,
        units: lay.units,
        kinds: lay.kinds,
    })
}

fn rotor_layout(lay: &mut Layout, r: &RotorSpec, spec: &VehicleSpec) -> Result<RotorStates> {
    let p = &r.trim.params;
    let pre = &r.label;
    let flap = if p.blades >= 3 {
        let coning = lay.pair(StateKind::Coning, pre, "beta0");
        let (cyclic, cyclic_rates) = if spec.second_order {
            let c = lay.pair(StateKind::Cyclic, pre, "beta1c");
            let s = lay.pair(StateKind::Cyclic, pre, "beta1s");
            ((c.0, s.0), Some((c.1, s.1)))
        } else {
            (
                (
                    lay.add(StateKind::Cyclic, format!("{pre}.beta1c"), "rad"),
                    lay.add(StateKind::Cyclic, format!("{pre}.beta1s"), "rad"),
                ),
                None,
            )
        };
        let differential =
            p.blades.is_multiple_of(2).then(|| lay.pair(StateKind::Differential, pre, "betad"));
        Some(Flap { coning, differential, cyclic, cyclic_rates })
    } else {
        if p.inflow == Inflow::PittPeters {
            return Err(VehicleError::Field {
                field: "inflow",
                problem: format!("{pre}: Pitt-Peters inflow needs 3 or more blades (flap states)"),
            });
        }
        None
    };
    let lambda0 = lay.add(StateKind::Inflow, format!("{pre}.lambda0"), "-");
    let lambda1 = (p.inflow == Inflow::PittPeters).then(|| {
        (
            lay.add(StateKind::Inflow, format!("{pre}.lambda1s"), "-"),
            lay.add(StateKind::Inflow, format!("{pre}.lambda1c"), "-"),
        )
    });
    let motor = (r.rpm && spec.actuation.motor_time_constant_s.is_some())
        .then(|| lay.add(StateKind::Motor, format!("{pre}.omega"), "rad/s"));
    Ok(RotorStates { flap, lambda0, lambda1, motor })
}

/// Per control channel: delay states (0, 1 or 2) and the servo state (with its rate for a
/// second-order servo).
struct Channel {
    delay: Vec<usize>,
    servo: Option<(usize, Option<usize>)>,
}

fn channel_layout(lay: &mut Layout, spec: &VehicleSpec) -> Vec<Channel> {
    let a = spec.actuation;
    let order = if a.input_delay_s.is_some() { a.pade_order.unwrap_or(2) } else { 0 };
    spec.inputs
        .iter()
        .map(|(name, unit)| {
            let delay = (1..=order)
                .map(|k| lay.add(StateKind::Delay, format!("delay.{name}.x{k}"), unit))
                .collect();
            let servo = a.servo_time_constant_s.map(|_| {
                let position = lay.add(StateKind::Servo, format!("servo.{name}"), unit);
                let rate = a.servo_damping_ratio.map(|_| {
                    lay.add(StateKind::Servo, format!("servo.{name}_rate"), &format!("{unit}/s"))
                });
                (position, rate)
            });
            Channel { delay, servo }
        })
        .collect()
}

/// Writes the delay and servo equations; returns each channel's signal after them.
fn channel_rows(
    rows: &mut [Option<(f64, Form)>],
    channels: &[Channel],
    spec: &VehicleSpec,
    shape: Shape,
) -> Vec<Form> {
    let a = spec.actuation;
    channels
        .iter()
        .enumerate()
        .map(|(k, ch)| {
            let mut sig = Form::input(shape, k, 1.0);
            if let (Some(tau), false) = (a.input_delay_s, ch.delay.is_empty()) {
                sig = pade(rows, &ch.delay, tau, sig, shape);
            }
            if let (Some(tau), Some((i, rate))) = (a.servo_time_constant_s, ch.servo) {
                let x = Form::state(shape, i, 1.0);
                match (rate, a.servo_damping_ratio) {
                    (Some(r), Some(zeta)) => {
                        // delta'' = w^2 (delta_cmd - delta) - 2 zeta w delta', w = 1/tau
                        let w = 1.0 / tau;
                        let v = Form::state(shape, r, 1.0);
                        rows[i] = Some((1.0, v.clone()));
                        let acc = sig.plus(-1.0, &x).times(w * w).plus(-2.0 * zeta * w, &v);
                        rows[r] = Some((1.0, acc));
                    }
                    _ => rows[i] = Some((tau, sig.plus(-1.0, &x))),
                }
                sig = x;
            }
            sig
        })
        .collect()
}

/// Pade equations for states `x`, input form `u`; returns the output form.
fn pade(rows: &mut [Option<(f64, Form)>], x: &[usize], tau: f64, u: Form, shape: Shape) -> Form {
    let st = |i: usize, k: f64| Form::state(shape, x[i], k);
    if x.len() == 1 {
        // x' = (2/tau)(u - x), y = 2 x - u
        rows[x[0]] = Some((tau / 2.0, u.clone().plus(-1.0, &st(0, 1.0))));
        st(0, 2.0).plus(-1.0, &u)
    } else {
        // x1' = x2, x2' = -(12/tau^2) x1 - (6/tau) x2 + u, y = u - (12/tau) x2
        rows[x[0]] = Some((1.0, st(1, 1.0)));
        rows[x[1]] = Some((
            1.0,
            u.clone().plus(-12.0 / (tau * tau), &st(0, 1.0)).plus(-6.0 / tau, &st(1, 1.0)),
        ));
        u.plus(-12.0 / tau, &st(1, 1.0))
    }
}

/// The rotor's command forms: collective and cyclic pitch (rad) and `w = dOmega / Omega`.
struct Command {
    theta0: Form,
    theta1c: Form,
    theta1s: Form,
    w: Form,
}

fn rotor_command(
    ctx: &Ctx,
    r: &RotorSpec,
    signals: &[Form],
    st: &RotorStates,
    rows: &mut [Option<(f64, Form)>],
    spec: &VehicleSpec,
) -> Command {
    let sum = |f: &dyn Fn(&RotorInput) -> f64| {
        let terms: Vec<(f64, &Form)> =
            r.per_input.iter().zip(signals).map(|(ri, s)| (f(ri), s)).collect();
        Form::combination(ctx.shape, &terms)
    };
    let om = r.trim.params.omega_rad_s;
    let speed = sum(&|ri| ri.omega_rad_s);
    let w = match (st.motor, spec.actuation.motor_time_constant_s) {
        (Some(i), Some(tau)) => {
            rows[i] = Some((tau, speed.plus(-1.0, &ctx.x(i, 1.0))));
            ctx.x(i, 1.0 / om)
        }
        _ => speed.times(1.0 / om),
    };
    Command {
        theta0: sum(&|ri| ri.theta0_rad),
        theta1c: sum(&|ri| ri.theta1c_rad),
        theta1s: sum(&|ri| ri.theta1s_rad),
        w,
    }
}

/// The point-model gust inputs `u_g v_g w_g p_g q_g r_g`: the first columns of the full
/// model's gust matrix, before each rotor's own `u v w` (`3N`) and then each rotor's disk
/// rates `p q r` (`3N`).
pub(crate) const POINT_GUSTS: usize = 6;

/// Form constructors for a model of one shape.
struct Ctx {
    shape: Shape,
    /// Rotors `N`: the disk-rate columns follow the `3N` hub columns.
    rotors: usize,
}

impl Ctx {
    fn x(&self, i: usize, k: f64) -> Form {
        Form::state(self.shape, i, k)
    }
    fn xd(&self, i: usize, k: f64) -> Form {
        Form::rate(self.shape, i, k)
    }
    fn zero(&self) -> Form {
        Form::zero(self.shape)
    }
    fn sum(&self, terms: &[(f64, &Form)]) -> Form {
        Form::combination(self.shape, terms)
    }
    /// Body velocity or rate relative to the air of the point model: `x_j - x_g,j`
    /// (j = 0..6).
    fn air(&self, j: usize) -> Form {
        self.x(j, 1.0).plus(-1.0, &Form::gust(self.shape, j, 1.0))
    }
    /// Rotor `rotor`'s own gust component `j` (0..3, body axes) at its hub.
    fn rotor_gust(&self, rotor: usize, j: usize) -> Form {
        Form::gust(self.shape, POINT_GUSTS + 3 * rotor + j, 1.0)
    }
    /// Rotor `rotor`'s disk rate `j` (0 `p`, 1 `q`, 2 `r`, body axes, rad/s): the air's
    /// rotation over that disk alone (`crate::rotor_gusts`).
    fn disk_rate(&self, rotor: usize, j: usize) -> Form {
        Form::gust(self.shape, POINT_GUSTS + 3 * (self.rotors + rotor) + j, 1.0)
    }
}

/// Hub-frame kinematics of one rotor, as forms.
struct HubMotion {
    /// `(mu_x, mu_y, mu_z)`, air-relative.
    mu: Vec3,
    /// `(pbar_a, qbar_a)`: air-relative rates over Omega.
    air: [Form; 2],
    /// `(pbar, qbar)`: inertial rates over Omega.
    inertial: [Form; 2],
    /// `(pbar*, qbar*)`: angular accelerations over Omega^2.
    accel: [Form; 2],
    /// Hub acceleration along z_h, ft/s^2.
    wdot_hub: Form,
}

/// The hub kinematics of rotor `index`: its hub moves through the air at
/// `v - v_g + (omega - omega_g) x r_hub - v_i`, with `(v_g, omega_g)` the point-model gust and
/// `v_i` the rotor's own gust at its hub (per-rotor inputs); the air-relative rates of its
/// blades are `omega - omega_g - omega_i`, `omega_i = (p_i, q_i, r_i)` its disk rates.
fn hub_motion(ctx: &Ctx, (index, t): (usize, &RotorTrim)) -> HubMotion {
    let p = &t.params;
    let (om, r) = (p.omega_rad_s, p.hub_ft);
    let s = p.spin.sign();
    let v_air: Vec3 = [0, 1, 2].map(|j| ctx.air(j).plus(-1.0, &ctx.rotor_gust(index, j)));
    let w_air: Vec3 = [0, 1, 2].map(|j| ctx.air(3 + j));
    let w_disk: Vec3 = [0, 1, 2].map(|j| w_air[j].clone().plus(-1.0, &ctx.disk_rate(index, j)));
    let w_in: Vec3 = [0, 1, 2].map(|j| ctx.x(3 + j, 1.0));
    let vdot: Vec3 = [0, 1, 2].map(|j| ctx.xd(j, 1.0));
    let wdot: Vec3 = [0, 1, 2].map(|j| ctx.xd(3 + j, 1.0));
    let hub_v: Vec3 = {
        let wr = cross_const(&w_air, r);
        [0, 1, 2].map(|i| v_air[i].clone().plus(1.0, &wr[i]))
    };
    let mu = apply(&t.frame, &hub_v).map(|f| f.times(1.0 / (om * p.radius_ft)));
    let wa = apply(&t.frame, &w_disk).map(|f| f.times(s / om));
    let wi = apply(&t.frame, &w_in).map(|f| f.times(s / om));
    let wd = apply(&t.frame, &wdot).map(|f| f.times(s / (om * om)));
    let acc: Vec3 = {
        let wr = cross_const(&wdot, r);
        [0, 1, 2].map(|i| vdot[i].clone().plus(1.0, &wr[i]))
    };
    let hub_acc = apply(&t.frame, &acc);
    let [wa0, wa1, _] = wa;
    let [wi0, wi1, _] = wi;
    let [wd0, wd1, _] = wd;
    let [_, _, wz] = hub_acc;
    HubMotion { mu, air: [wa0, wa1], inertial: [wi0, wi1], accel: [wd0, wd1], wdot_hub: wz }
}

/// The rotor's flap, inflow and load equations; returns its body force and moment forms.
fn rotor_rows(
    ctx: &Ctx,
    (index, r): (usize, &RotorSpec),
    st: &RotorStates,
    cmd: &Command,
    rows: &mut [Option<(f64, Form)>],
) -> (Vec3, Vec3) {
    let t = &r.trim;
    let p = &t.params;
    let hm = hub_motion(ctx, (index, t));
    let om = p.omega_rad_s;
    let lh = t.lambda0;
    let sa = p.solidity * p.lift_slope_per_rad;
    let lambda0 = ctx.x(st.lambda0, 1.0);
    // eps = lambda0 - mu_z - lambda_h w
    let eps = ctx.sum(&[(1.0, &lambda0), (-1.0, &hm.mu[2]), (-lh, &cmd.w)]);
    let (lam1s, lam1c) = match st.lambda1 {
        Some((s, c)) => (ctx.x(s, 1.0), ctx.x(c, 1.0)),
        None => (ctx.zero(), ctx.zero()),
    };
    let flap = match &st.flap {
        Some(f) => flap_rows(ctx, t, f, &hm, cmd, &eps, [&lam1s, &lam1c], rows),
        None => quasi_static_flap(ctx, t, &hm, cmd, &eps),
    };
    // thrust: dC_T = 2 C_T w + (sigma a/6)(theta0 - K_P beta0) - (sigma a/4) eps - (sigma a/6) beta0*
    let dct = ctx.sum(&[
        (2.0 * t.ct, &cmd.w),
        (sa / 6.0, &cmd.theta0),
        (-sa / 6.0 * p.pitch_flap_coupling, &flap.beta0),
        (-sa / 4.0, &eps),
        (-sa / 6.0, &flap.beta0_star),
    ]);
    // uniform inflow row (M11/Omega) lambda0' = dC_T - 4 lambda_h lambda0 + 2 lambda_h mu_z
    let m11 = p.terms.apparent_mass.m11();
    let rhs0 = ctx.sum(&[(1.0, &dct), (-4.0 * lh, &lambda0), (2.0 * lh, &hm.mu[2])]);
    rows[st.lambda0] = Some((m11 / om, rhs0));
    if let Some((is, ic)) = st.lambda1 {
        let vm = p.terms.moment_mass_flow_ratio * lh;
        rows[is] = Some((M22 / om, flap.c1s.clone().plus(-vm / 2.0, &lam1s)));
        rows[ic] = Some((M22 / om, flap.c1c.clone().plus(-vm / 2.0, &lam1c)));
    }
    let cq0 = p.solidity * p.cd0 / 8.0;
    let dcq = ctx.sum(&[
        (lh, &dct),
        (t.ct, &lambda0),
        (-t.ct, &hm.mu[2]),
        (-lh * t.ct + 2.0 * cq0, &cmd.w),
    ]);
    let (thrust, k) = (t.thrust_lb, t.hub_stiffness);
    let f_h: Vec3 = [
        flap.beta1c.clone().times(thrust),
        flap.beta1s.clone().times(-thrust),
        dct.times(-t.f0_lb),
    ];
    let m_h: Vec3 =
        [flap.beta1s.clone().times(-k), flap.beta1c.times(-k), dcq.times(t.f0_lb * p.radius_ft)];
    let force = apply_transpose(&t.frame, &f_h);
    let s = p.spin.sign();
    let own = apply_transpose(&t.frame, &m_h).map(|f| f.times(s));
    let arm = const_cross(p.hub_ft, &force);
    let moment = [0, 1, 2].map(|i| own[i].clone().plus(1.0, &arm[i]));
    (force, moment)
}

/// Flap quantities the loads and inflow need.
struct FlapForms {
    beta0: Form,
    beta0_star: Form,
    beta1c: Form,
    beta1s: Form,
    /// Pitt-Peters forcing `C_1s`, `C_1c` (zero forms without flap states).
    c1s: Form,
    c1c: Form,
}

#[allow(clippy::too_many_arguments)]
fn flap_rows(
    ctx: &Ctx,
    t: &RotorTrim,
    f: &Flap,
    hm: &HubMotion,
    cmd: &Command,
    eps: &Form,
    lam1: [&Form; 2],
    rows: &mut [Option<(f64, Form)>],
) -> FlapForms {
    let p = &t.params;
    let om = p.omega_rad_s;
    let om2 = om * om;
    let d = p.lock_number / 8.0;
    let coupled = p.terms.stiffness_coupling;
    let kc = if coupled { t.nu_e2 - 1.0 } else { 0.0 };
    let kp = if coupled { p.pitch_flap_coupling } else { 0.0 };
    let cs = if p.terms.coning_speed { 4.0 / 3.0 * t.beta0_trim } else { 0.0 };
    let (mu, [pa, qa], [pi, qi], [pd, qd]) = (&hm.mu, &hm.air, &hm.inertial, &hm.accel);
    // coning: beta0'' = Omega^2 (F0 - nu_e^2 beta0) - Omega d beta0'
    let mb_over_ib = 1.5 / p.radius_ft;
    let (b0, b0d) = f.coning;
    let f0 = ctx.sum(&[(d, &cmd.theta0), (-d * 4.0 / 3.0, eps), (mb_over_ib / om2, &hm.wdot_hub)]);
    rows[b0] = Some((1.0, ctx.x(b0d, 1.0)));
    rows[b0d] = Some((
        1.0,
        f0.times(om2).plus(-om2 * t.nu_e2, &ctx.x(b0, 1.0)).plus(-om * d, &ctx.x(b0d, 1.0)),
    ));
    if let Some((bd, bdd)) = f.differential {
        rows[bd] = Some((1.0, ctx.x(bdd, 1.0)));
        rows[bdd] =
            Some((1.0, ctx.sum(&[(-om2 * t.nu_e2, &ctx.x(bd, 1.0)), (-om * d, &ctx.x(bdd, 1.0))])));
    }
    let f1c = ctx.sum(&[
        (d, &cmd.theta1c),
        (-d, lam1[1]),
        (d, qa),
        (d * t.k_mu, &mu[1]),
        (-d * cs, &mu[0]),
        (2.0, pi),
        (1.0, qd),
    ]);
    let f1s = ctx.sum(&[
        (d, &cmd.theta1s),
        (-d, lam1[0]),
        (d, pa),
        (d * t.k_mu, &mu[0]),
        (d * cs, &mu[1]),
        (-2.0, qi),
        (1.0, pd),
    ]);
    let (ic, is) = f.cyclic;
    let (b1c, b1s) = (ctx.x(ic, 1.0), ctx.x(is, 1.0));
    let (b1c_star, b1s_star) = match f.cyclic_rates {
        Some((icd, isd)) => {
            let (vc, vs) = (ctx.x(icd, 1.0), ctx.x(isd, 1.0));
            rows[ic] = Some((1.0, vc.clone()));
            rows[is] = Some((1.0, vs.clone()));
            // beta1c'' = Omega^2 (F1c - kc beta1c - d beta1s) - Omega (d beta1c' + 2 beta1s')
            let c = ctx.sum(&[
                (om2, &f1c),
                (-om2 * kc, &b1c),
                (-om2 * d, &b1s),
                (-om * d, &vc),
                (-2.0 * om, &vs),
            ]);
            // beta1s'' = Omega^2 (F1s + d beta1c - kc beta1s) - Omega (-2 beta1c' + d beta1s')
            let s = ctx.sum(&[
                (om2, &f1s),
                (om2 * d, &b1c),
                (-om2 * kc, &b1s),
                (2.0 * om, &vc),
                (-om * d, &vs),
            ]);
            rows[icd] = Some((1.0, c));
            rows[isd] = Some((1.0, s));
            (vc.times(1.0 / om), vs.times(1.0 / om))
        }
        None => {
            // tau beta1c' = -beta1c + S beta1s - F1s/d, tau beta1s' = -beta1s - S beta1c + F1c/d,
            // without the pbar*, qbar* parts of F (a first-order model has no acceleration
            // feed-through; Padfield's form)
            let tau = 16.0 / (p.lock_number * om);
            let s = kc / d;
            let f1s = f1s.clone().plus(-1.0, pd);
            let f1c = f1c.clone().plus(-1.0, qd);
            rows[ic] = Some((tau, ctx.sum(&[(-1.0, &b1c), (s, &b1s), (-1.0 / d, &f1s)])));
            rows[is] = Some((tau, ctx.sum(&[(-1.0, &b1s), (-s, &b1c), (1.0 / d, &f1c)])));
            (ctx.xd(ic, 1.0 / om), ctx.xd(is, 1.0 / om))
        }
    };
    let sa16 = p.solidity * p.lift_slope_per_rad / 16.0;
    let c1s = ctx
        .sum(&[
            (1.0, &cmd.theta1s),
            (-kp, &b1s),
            (-1.0, lam1[0]),
            (1.0, pa),
            (t.k_mu, &mu[0]),
            (cs, &mu[1]),
            (-1.0, &b1s_star),
            (1.0, &b1c),
        ])
        .times(sa16);
    let c1c = ctx
        .sum(&[
            (1.0, &cmd.theta1c),
            (-kp, &b1c),
            (-1.0, lam1[1]),
            (1.0, qa),
            (t.k_mu, &mu[1]),
            (-cs, &mu[0]),
            (-1.0, &b1c_star),
            (-1.0, &b1s),
        ])
        .times(sa16);
    FlapForms {
        beta0: ctx.x(b0, 1.0),
        beta0_star: ctx.x(b0d, 1.0 / om),
        beta1c: b1c,
        beta1s: b1s,
        c1s,
        c1c,
    }
}

/// Flapping of a rotor without flap states: the closed-form cyclic response of
/// [`RotorTrim::cyclic_flapping`] and quasi-steady coning `beta0 = d (theta0 - (4/3) eps) /
/// nu_e^2`.
fn quasi_static_flap(
    ctx: &Ctx,
    t: &RotorTrim,
    hm: &HubMotion,
    cmd: &Command,
    eps: &Form,
) -> FlapForms {
    let d = t.params.lock_number / 8.0;
    // cyclic_flapping is linear: probe it with unit arguments
    let probe = |mu: [f64; 3], air: [f64; 2], inertial: [f64; 2], th: [f64; 2]| {
        let input = RotorInput { theta1c_rad: th[0], theta1s_rad: th[1], ..RotorInput::default() };
        t.cyclic_flapping(mu, air, inertial, input)
    };
    let e = |k: usize| {
        let mut v = [0.0; 9];
        v[k] = 1.0;
        probe([v[0], v[1], v[2]], [v[3], v[4]], [v[5], v[6]], [v[7], v[8]])
    };
    let args: [&Form; 9] = [
        &hm.mu[0],
        &hm.mu[1],
        &hm.mu[2],
        &hm.air[0],
        &hm.air[1],
        &hm.inertial[0],
        &hm.inertial[1],
        &cmd.theta1c,
        &cmd.theta1s,
    ];
    let coef: Vec<(f64, f64)> = (0..9).map(e).collect();
    let b1c = ctx.sum(&(0..9).map(|k| (coef[k].0, args[k])).collect::<Vec<_>>());
    let b1s = ctx.sum(&(0..9).map(|k| (coef[k].1, args[k])).collect::<Vec<_>>());
    let beta0 = ctx.sum(&[(d, &cmd.theta0), (-d * 4.0 / 3.0, eps)]).times(1.0 / t.nu_e2);
    FlapForms {
        beta0,
        beta0_star: ctx.zero(),
        beta1c: b1c,
        beta1s: b1s,
        c1s: ctx.zero(),
        c1c: ctx.zero(),
    }
}

/// Rigid-body rows: `[u v w]' = F/m + g [-theta, phi, 0]`, `[p q r]' = I^-1 M`,
/// `[phi theta psi]' = [p q r]`.
fn body_rows(
    ctx: &Ctx,
    rows: &mut [Option<(f64, Form)>],
    force: &Vec3,
    moment: &Vec3,
    spec: &VehicleSpec,
) {
    let m = spec.mass_slug;
    let ii = spec.inverse_inertia;
    rows[0] = Some((1.0, force[0].clone().times(1.0 / m).plus(-G_FT_S2, &ctx.x(7, 1.0))));
    rows[1] = Some((1.0, force[1].clone().times(1.0 / m).plus(G_FT_S2, &ctx.x(6, 1.0))));
    rows[2] = Some((1.0, force[2].clone().times(1.0 / m)));
    let acc = apply(&ii, moment);
    for (i, a) in acc.into_iter().enumerate() {
        rows[3 + i] = Some((1.0, a));
        rows[6 + i] = Some((1.0, ctx.x(3 + i, 1.0)));
    }
}

/// The model at `level` from the full descriptor: residualize the kinds the level drops
/// (acceleration coupling dropped), make it explicit.
pub(crate) fn at_level(
    full: &FullModel,
    level: Fidelity,
) -> Result<(turb_lti_sim::Matrix, turb_lti_sim::Matrix, turb_lti_sim::Matrix, Vec<usize>)> {
    let fast: Vec<bool> = full.kinds.iter().map(|&k| !level.keeps(k)).collect();
    let kept: Vec<usize> = (0..fast.len()).filter(|&i| !fast[i]).collect();
    let reduced = full.descriptor.residualize(&fast, false)?;
    let (a, b, g) = reduced.explicit()?;
    Ok((a, b, g, kept))
}

/// The apparent-mass choice, for provenance text.
pub(crate) fn inflow_text(t: &RotorTrim) -> String {
    let p = &t.params;
    match p.inflow {
        Inflow::Uniform => format!(
            "uniform inflow (M11 {})",
            match p.terms.apparent_mass {
                ApparentMass::PittPeters => "128/(75 pi)".to_string(),
                ApparentMass::ImpermeableDisc => "8/(3 pi)".to_string(),
                ApparentMass::Value(m) => format!("{m}"),
            }
        ),
        Inflow::PittPeters => {
            format!("Pitt-Peters inflow (V_m = {} lambda_h)", p.terms.moment_mass_flow_ratio)
        }
    }
}
