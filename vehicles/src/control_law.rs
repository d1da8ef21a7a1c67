//! A hover control law beside pole mirroring: attitude command / attitude hold (ACAH) in
//! roll and pitch with a slow ground-speed hold, heading hold in yaw, vertical-speed hold
//! (`docs/vehicles.md`, "Hover control law").
//!
//! The law is a state feedback on the nine body states alone, `delta = -K x_body`, designed
//! on the vehicle's quasi-static body model ([`LinearVehicle::reduce_to_body`]) and flown
//! unchanged at every fidelity level, as a stability augmentation system designed on a
//! low-order model is flown on the aircraft. With `R = (p, q, r, w)` the rows of the body
//! model that the four controls set, `B_R` (4 x 4) their control matrix and `A_R` their
//! state rows, the law asks for the derivatives
//!
//! ```text
//! p' = -2 zeta w_a p - w_a^2 (phi - phi_c),      phi_c   = -v / (tau_v A_v,phi)
//! q' = -2 zeta w_a q - w_a^2 (theta - theta_c),  theta_c = -u / (tau_u A_u,theta)
//! r' = -2 zeta w_h r - w_h^2 psi
//! w' = -w / tau_w
//! ```
//!
//! (`D x_body`, with `A_u,theta ~ -g` and `A_v,phi ~ g` the model's gravity terms, so that
//! the attitude the speed loop commands decelerates the vehicle with time constant about
//! `tau_u`), and inverts the control matrix: `K = B_R^-1 (A_R - D)`. On the design model
//! the closed-loop roll and pitch attitude responses to `phi_c`, `theta_c` are
//! `w_a^2 / (s^2 + 2 zeta w_a s + w_a^2)`, whose -135 deg phase frequency (the ADS-33
//! bandwidth of an attitude-command response) is `w_a (zeta + sqrt(zeta^2 + 1))`; rotor,
//! inflow and servo lags lower it at the higher levels, which [`attitude_bandwidth`]
//! measures from the closed-loop frequency response.

use crate::error::{Result, VehicleError};
use crate::model::{BODY_STATES, LinearVehicle};
use turb_lti_sim::{Matrix, StateSpace, c64};
use turb_names::Params;

/// The design targets of [`attitude_hold`]; defaults give a roll and pitch attitude
/// bandwidth near 5.8 rad/s on the design model, above ADS-33E-PRF's 2 rad/s for hover.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeHoldOptions {
    /// Natural frequency of the roll and pitch attitude loops, rad/s (default 3).
    pub attitude_natural_rad_s: f64,
    /// Damping ratio of the roll, pitch and heading loops (default 0.7).
    pub damping_ratio: f64,
    /// Time constant of the ground-speed hold through attitude, s (default 5).
    pub speed_time_constant_s: f64,
    /// Natural frequency of the heading loop, rad/s (default 1).
    pub heading_natural_rad_s: f64,
    /// Time constant of the vertical-speed hold, s (default 1).
    pub heave_time_constant_s: f64,
}

impl Default for AttitudeHoldOptions {
    fn default() -> Self {
        Self {
            attitude_natural_rad_s: 3.0,
            damping_ratio: 0.7,
            speed_time_constant_s: 5.0,
            heading_natural_rad_s: 1.0,
            heave_time_constant_s: 1.0,
        }
    }
}

impl Params for AttitudeHoldOptions {
    type Valid = AttitudeHoldOptions;
    type Error = VehicleError;

    fn check(&self) -> Result<AttitudeHoldOptions> {
        let positive = |name: &'static str, v: f64| -> Result<f64> {
            turb_names::positive(name, v).map_err(VehicleError::InvalidParameter)
        };
        positive("attitude_natural_rad_s", self.attitude_natural_rad_s)?;
        positive("damping_ratio", self.damping_ratio)?;
        positive("speed_time_constant_s", self.speed_time_constant_s)?;
        positive("heading_natural_rad_s", self.heading_natural_rad_s)?;
        positive("heave_time_constant_s", self.heave_time_constant_s)?;
        Ok(*self)
    }
}

/// The control each law axis uses, by the name of the vehicle's input (a helicopter's
/// `lat lon ped col`, a multirotor mixer's the same names).
const AXIS_INPUTS: [&str; 4] = ["lat", "lon", "ped", "col"];

/// The gain `K` (inputs x states of `vehicle`, zero on every non-body state) of the
/// attitude-hold law (module docs) and the closed loop `A - B K`, its provenance extended by
/// the design and the body-state gains. Errors when the vehicle lacks a body state or one of
/// the inputs `lat lon ped col`, or when the four controls cannot set `p' q' r' w'`
/// independently (singular `B_R`).
pub fn attitude_hold(
    vehicle: &LinearVehicle,
    options: &AttitudeHoldOptions,
) -> Result<(Matrix, LinearVehicle)> {
    let o = options.check()?;
    let body = vehicle.reduce_to_body()?;
    let k_body = body_gain(&body, &o)?;
    let columns: Vec<usize> =
        BODY_STATES.iter().map(|s| vehicle.state_index(s)).collect::<Result<_>>()?;
    let mut k = Matrix::zeros(vehicle.n_inputs(), vehicle.n_states());
    for (j, &c) in columns.iter().enumerate() {
        for i in 0..vehicle.n_inputs() {
            k[(i, c)] = k_body[(i, j)];
        }
    }
    let closed = vehicle.with_feedback(&k)?;
    let provenance = format!("{} {}", closed.provenance(), describe(&o, &k_body, vehicle));
    let closed = closed.with_provenance(provenance);
    Ok((k, closed))
}

/// `K_body = B_R^-1 (A_R - D)` (inputs x 9) on the body model `body`.
fn body_gain(body: &LinearVehicle, o: &AttitudeHoldOptions) -> Result<Matrix> {
    let idx = |s: &str| body.state_index(s);
    let (u, v, w, p, q, r) = (idx("u")?, idx("v")?, idx("w")?, idx("p")?, idx("q")?, idx("r")?);
    let (phi, theta, psi) = (idx("phi")?, idx("theta")?, idx("psi")?);
    let inputs: Vec<usize> =
        AXIS_INPUTS.iter().map(|c| body.input_index(c)).collect::<Result<_>>()?;
    if body.n_inputs() != 4 {
        return Err(VehicleError::Field {
            field: "input_names",
            problem: format!(
                "the attitude-hold law needs exactly the controls lat, lon, ped, col; got {}",
                body.input_names().join(", ")
            ),
        });
    }
    let gravity = |row: usize, col: usize, what: &str| -> Result<f64> {
        let g = body.a()[(row, col)];
        if g.abs() < 1e-6 {
            return Err(VehicleError::Field {
                field: "a",
                problem: format!("the speed loop needs the gravity term {what}, got {g}"),
            });
        }
        Ok(g)
    };
    let (g_u, g_v) = (gravity(u, theta, "A(u, theta)")?, gravity(v, phi, "A(v, phi)")?);
    let (wa, z, wh) = (o.attitude_natural_rad_s, o.damping_ratio, o.heading_natural_rad_s);
    let n = body.n_states();
    let mut d = Matrix::zeros(4, n);
    d[(0, p)] = -2.0 * z * wa;
    d[(0, phi)] = -wa * wa;
    d[(0, v)] = wa * wa * (-1.0 / (o.speed_time_constant_s * g_v));
    d[(1, q)] = -2.0 * z * wa;
    d[(1, theta)] = -wa * wa;
    d[(1, u)] = wa * wa * (-1.0 / (o.speed_time_constant_s * g_u));
    d[(2, r)] = -2.0 * z * wh;
    d[(2, psi)] = -wh * wh;
    d[(3, w)] = -1.0 / o.heave_time_constant_s;
    let rows = [p, q, r, w];
    let a_r = Matrix::from_fn(4, n, |i, j| body.a()[(rows[i], j)]);
    let b_r = Matrix::from_fn(4, 4, |i, j| body.b()[(rows[i], inputs[j])]);
    let per_axis = turb_lti_sim::matrix::solve(&b_r, &(&a_r - &d), "the control matrix B_R")
        .map_err(|e| VehicleError::Field {
            field: "b",
            problem: format!("the controls cannot set p' q' r' w' independently: {e}"),
        })?;
    // rows of `per_axis` follow AXIS_INPUTS; the gain's rows follow the vehicle's inputs
    let mut k = Matrix::zeros(body.n_inputs(), n);
    for (a, &i) in inputs.iter().enumerate() {
        for j in 0..n {
            k[(i, j)] = per_axis[(a, j)];
        }
    }
    Ok(k)
}

/// The design and the body-state gains, for the provenance.
fn describe(o: &AttitudeHoldOptions, k_body: &Matrix, vehicle: &LinearVehicle) -> String {
    let rows: Vec<String> = vehicle
        .input_names()
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let g: Vec<String> = (0..9).map(|j| format!("{:.4e}", k_body[(i, j)])).collect();
            format!("{name}: [{}]", g.join(", "))
        })
        .collect();
    format!(
        "Closed by attitude command / attitude hold (turb-vehicles control_law): attitude \
         w_n {} rad/s, damping {}, speed hold tau {} s, heading w_n {} rad/s, vertical-speed \
         tau {} s; delta = -K x, K on [u v w p q r phi theta psi] per input {}.",
        o.attitude_natural_rad_s,
        o.damping_ratio,
        o.speed_time_constant_s,
        o.heading_natural_rad_s,
        o.heave_time_constant_s,
        rows.join("; ")
    )
}

/// The attitude axes of [`attitude_bandwidth`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AttitudeAxis {
    /// Roll attitude `phi` to its command.
    Roll,
    /// Pitch attitude `theta` to its command.
    Pitch,
}

/// The ADS-33 bandwidth of an attitude-command response, rad/s: the lowest frequency where
/// the phase of `attitude / command` reaches -135 deg (45 deg phase margin), the command
/// entering as the gain's attitude column does (`delta = K_att (att_c - att) - ...`, input
/// `B K(:, att)`), read off the closed loop's frequency response on a logarithmic grid of
/// 200 points per decade from 0.01 to 1000 rad/s, interpolated linearly in log frequency.
/// `None` when the phase never reaches -135 deg on the grid.
pub fn attitude_bandwidth(
    closed: &LinearVehicle,
    k: &Matrix,
    axis: AttitudeAxis,
) -> Result<Option<f64>> {
    let state = match axis {
        AttitudeAxis::Roll => "phi",
        AttitudeAxis::Pitch => "theta",
    };
    let s = closed.state_index(state)?;
    let n = closed.n_states();
    let b_cmd = Matrix::from_fn(n, 1, |i, _| {
        (0..closed.n_inputs()).map(|j| closed.b()[(i, j)] * k[(j, s)]).sum()
    });
    let c = Matrix::from_fn(1, n, |_, j| f64::from(j == s));
    let sys = StateSpace::new(closed.a().clone(), b_cmd, c, Matrix::zeros(1, 1))?;
    let omega: Vec<f64> = (0..=1000).map(|i| 10f64.powf(-2.0 + i as f64 / 200.0)).collect();
    let h: Vec<c64> = sys.freq_response(&omega)?.iter().map(|m| m[(0, 0)]).collect();
    Ok(phase_crossing(&omega, &h, -135.0))
}

/// The first frequency where the unwrapped phase of `h` (deg, starting near 0) falls to
/// `target`, interpolated in log frequency.
fn phase_crossing(omega: &[f64], h: &[c64], target: f64) -> Option<f64> {
    let mut previous = h[0].arg().to_degrees();
    let mut phase = vec![previous];
    for z in &h[1..] {
        let mut p = z.arg().to_degrees();
        while p - previous > 180.0 {
            p -= 360.0;
        }
        while p - previous < -180.0 {
            p += 360.0;
        }
        phase.push(p);
        previous = p;
    }
    (1..omega.len()).find(|&i| phase[i] <= target && phase[i - 1] > target).map(|i| {
        let t = (target - phase[i - 1]) / (phase[i] - phase[i - 1]);
        (omega[i - 1].ln() + t * (omega[i].ln() - omega[i - 1].ln())).exp()
    })
}

/// The time constants of a vehicle's poles: the slowest `1 / |Re(lambda)|` over the
/// decaying ones, s, and how many poles are neutral or unstable (`Re(lambda) > -1e-9` 1/s,
/// the integrators [`crate::modes`] names as such: pole mirroring's heading, for one).
pub fn time_constants(vehicle: &LinearVehicle) -> Result<TimeConstants> {
    let poles = vehicle.system().poles()?;
    let decaying = poles.iter().filter(|l| l.re < -NEUTRAL_RATE);
    Ok(TimeConstants {
        slowest_s: decaying.map(|l| -1.0 / l.re).fold(0.0, f64::max),
        neutral_or_unstable: poles.iter().filter(|l| l.re >= -NEUTRAL_RATE).count(),
    })
}

/// The real part below which a pole counts as decaying, 1/s.
const NEUTRAL_RATE: f64 = 1e-9;

/// What [`time_constants`] finds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeConstants {
    /// The slowest time constant of the decaying poles, s.
    pub slowest_s: f64,
    /// Poles with `Re(lambda) >= -1e-9` 1/s.
    pub neutral_or_unstable: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The -135 deg frequency of `w^2 / (s^2 + 2 zeta w s + w^2)` is `w (zeta + sqrt(zeta^2
    /// + 1))` (from `tan(135 deg) = -1 = 2 zeta w W / (w^2 - W^2)`).
    #[test]
    fn the_phase_crossing_of_a_second_order_response_is_the_closed_form() {
        for (wn, zeta) in [(3.0, 0.7), (1.0, 0.3), (8.0, 1.2)] {
            let omega: Vec<f64> = (0..=1000).map(|i| 10f64.powf(-2.0 + i as f64 / 200.0)).collect();
            let h: Vec<c64> = omega
                .iter()
                .map(|&w| {
                    let s = c64::new(0.0, w);
                    c64::new(wn * wn, 0.0) / (s * s + s * (2.0 * zeta * wn) + wn * wn)
                })
                .collect();
            let expected = wn * (zeta + (zeta * zeta + 1.0f64).sqrt());
            let got = phase_crossing(&omega, &h, -135.0).unwrap();
            // linear interpolation in log w over a 10^(1/200) step: error far below 1e-3
            assert!((got / expected - 1.0).abs() < 1e-4, "{got} vs {expected}");
        }
    }
}
