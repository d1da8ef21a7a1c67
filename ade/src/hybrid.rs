//! The thesis's Hybrid model (sections 2.2.2 and 3.1.3; ceti-ade.md section 5).
//!
//! - `u_t` and `v_t` from the small-quadrotor ADE: the CETI input `delta_lon = K / (s + a) W`
//!   through the actuator lag `lag / (s + lag)`, mapped by the Iris 3-state ADE with
//!   `M_q = 0` (`u_t = m delta'`, thesis eq. 25), `v_t` the same with independent noise
//!   (lateral symmetry), both scaled by 0.2 for light turbulence (the thesis's scale, chosen
//!   for the identified Iris K; [`HybridModel::calibrated_scale`] gives the scale that makes
//!   the u_t RMS a chosen sigma, such as the von Karman sigma_u at the same conditions);
//! - `w_t = (Z_delta_col / Z_w) delta_col` from the UH-60 collective CETI (the thesis's
//!   `w' = Z_w w + Z_delta_col delta_col = Z_w w + Z_w w_t`, with its +A sign convention);
//! - `p_t = q_t = r_t = 0`.
//!
//! The pure delay of the Iris actuator is left out: the three channels have independent
//! noise, so a delay of one of them changes no statistic of the output.

use crate::{AdeError, AdeMapping, Result};
use turb_ceti::{FirstOrderCeti, NoiseConvention, NoiseSource, Uh60Ceti, generate};
use turb_lti_sim::{Interpolation, Matrix, Signals, StateSpace, TransferFunction, lsim};
use turb_vehicles::LinearVehicle;

/// The stream name of the Hybrid model unless told otherwise: that of `turb hybrid`.
pub const HYBRID_STREAM: &str = "hybrid";

/// The Hybrid model's parts.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridModel {
    /// Iris CETI input `K / (s + a)`.
    pub iris: FirstOrderCeti,
    /// Iris actuator lag, 1/s.
    pub lag_per_s: f64,
    /// `u_t` per unit lagged input, from the Iris ADE with `M_q = 0` (ft/s per input unit).
    pub u_per_delta: f64,
    /// Scale of `u_t` and `v_t` (thesis: 0.2).
    pub lateral_scale: f64,
    /// The UH-60 CETI model (its collective channel is used).
    pub uh60: Uh60Ceti,
    /// `Z_delta_col / Z_w` of the UH-60 model, ft/s per inch.
    pub w_per_col: f64,
}

/// The Iris ADE of thesis eq. 22-25 with `M_q = 0`: the 3-state system `u q theta` with
/// `Bt = [[-X_u, 0], [-M_u, 0], [0, 0]]` for `[u_t, q_t]` and `B_CETI = [0, M_delta, 0]'`
/// acting through the lagged input, from the 4-state model `u q theta delta_lag`.
pub fn iris_mapping(iris_long: &LinearVehicle) -> Result<AdeMapping> {
    let names = iris_long.state_names().join(",");
    if names != "u,q,theta,delta_lag" {
        return Err(AdeError::Mismatch(format!(
            "the Iris model must have states u, q, theta, delta_lag, got {names}"
        )));
    }
    let d = |row: &str, column: &str| iris_long.derivative(row, column);
    let (xu, mu) = (d("u", "u")?, d("q", "u")?);
    let bt = Matrix::from_fn(3, 2, |i, j| match (i, j) {
        (0, 0) => -xu,
        (1, 0) => -mu,
        _ => 0.0, // M_q = 0: no q_t column (thesis)
    });
    let control = [d("u", "delta_lag")?, d("q", "delta_lag")?, d("theta", "delta_lag")?];
    let b = Matrix::from_fn(3, 1, |i, _| control[i]);
    AdeMapping::new(&bt, &b, None)
}

/// The Iris ADE (thesis eq. 22-25, `M_q = 0` as the thesis has it, or the hover `M_q`): a
/// `lon` CETI record through the actuator lag `lag / (s + lag)` (the pure delay shifts every
/// channel alike and is left out), mapped to `u_t` and `q_t` by [`iris_mapping`]. The one
/// implementation of `turb ade --ceti iris-plus`, the scenario source kind `iris-ade` and
/// Python's `turb.iris_ade`.
#[derive(Debug, Clone, PartialEq)]
pub struct IrisAde {
    /// The mapping of the lagged input to `[u_t, q_t]` (its diagnostics).
    pub map: AdeMapping,
    /// `u_t` per unit lagged input, ft/s per input unit.
    pub u_per_delta: f64,
    /// `q_t` per unit lagged input, rad/s per input unit (0 with `M_q = 0`).
    pub q_per_delta: f64,
    /// The actuator lag, 1/s.
    pub lag_per_s: f64,
}

impl IrisAde {
    /// The ADE of the Iris 4-state longitudinal model (`u q theta delta_lag`).
    pub fn new(iris_long: &LinearVehicle) -> Result<Self> {
        let map = iris_mapping(iris_long)?;
        let lag_per_s = -derivative(iris_long, "delta_lag", "delta_lag")?;
        if !(lag_per_s.is_finite() && lag_per_s > 0.0) {
            return Err(AdeError::Mismatch(format!(
                "the Iris actuator lag must be a stable pole, got d(delta_lag)/d(delta_lag) = {}",
                -lag_per_s
            )));
        }
        let (u_per_delta, q_per_delta) = (map.mapping[(0, 0)], map.mapping[(1, 0)]);
        Ok(Self { map, u_per_delta, q_per_delta, lag_per_s })
    }

    /// The gusts `u v w p q r` (ft/s, rad/s) of the `lon` record of the CETI `ceti` at step
    /// `dt` s: `delta' = lag (lon - delta)` with a first-order hold (as every input of a
    /// study), started at the stationary conditional mean of the lagged input given the first
    /// sample, `delta(0) = lag / (a + lag) lon(0)` for the CETI `K / (s + a)` (the covariance
    /// of a first-order lag of an Ornstein-Uhlenbeck process with its input), so that the
    /// record has no start-up transient in its mean; `u_t = u_per_delta delta`,
    /// `q_t = q_per_delta delta`.
    pub fn map_record(&self, lon: &[f64], dt: f64, ceti: &FirstOrderCeti) -> Result<Signals> {
        let lag = self.lag_per_s;
        let one = |v: f64| Matrix::from_fn(1, 1, |_, _| v);
        let filter = StateSpace::new(one(-lag), one(lag), one(1.0), one(0.0))?;
        let time: Vec<f64> = (0..lon.len()).map(|k| k as f64 * dt).collect();
        let x0 = lon.first().map(|u| [lag / (ceti.break_rad_s + lag) * u]);
        let lagged = lsim(&filter, lon, &time, x0.as_ref().map(|x| &x[..]), Interpolation::Foh)?
            .output_column(0);
        let n = lon.len();
        let (mu, mq) = (self.u_per_delta, self.q_per_delta);
        let scaled = |m: f64| lagged.iter().map(|d| m * d).collect::<Vec<f64>>();
        let channels =
            vec![scaled(mu), vec![0.0; n], vec![0.0; n], vec![0.0; n], scaled(mq), vec![0.0; n]];
        let names = turb_vehicles::GUST_SIGNALS.map(String::from).to_vec();
        let units = ["ft/s", "ft/s", "ft/s", "rad/s", "rad/s", "rad/s"].map(String::from).to_vec();
        Ok(Signals::from_channels(dt, names, units, channels)
            .map_err(turb_lti_sim::LtiError::from)?)
    }
}

fn derivative(v: &LinearVehicle, row: &str, column: &str) -> Result<f64> {
    Ok(v.derivative(row, column)?)
}

impl HybridModel {
    /// From the Iris 4-state longitudinal model (`u q theta delta_lag`, as
    /// `turb_vehicles::presets::iris_longitudinal`), its CETI input, the UH-60 hover model
    /// (inputs `lat lon ped col`) and the UH-60 CETI condition.
    pub fn new(
        iris_long: &LinearVehicle,
        iris: FirstOrderCeti,
        uh60_vehicle: &LinearVehicle,
        uh60: Uh60Ceti,
    ) -> Result<Self> {
        let map = iris_mapping(iris_long)?;
        let lag = -derivative(iris_long, "delta_lag", "delta_lag")?;
        let z_col = uh60_vehicle.control_derivative("w", "col").map_err(|e| {
            AdeError::Mismatch(format!("the UH-60 model needs a w state and a col input: {e}"))
        })?;
        let zw = derivative(uh60_vehicle, "w", "w")?;
        if zw == 0.0 {
            return Err(AdeError::Mismatch(
                "Z_w = 0: w_t = (Z_col / Z_w) delta_col is undefined".into(),
            ));
        }
        Ok(Self {
            iris,
            lag_per_s: lag,
            u_per_delta: map.mapping[(0, 0)],
            lateral_scale: Self::THESIS_LATERAL_SCALE,
            uh60,
            w_per_col: z_col / zw,
        })
    }

    /// The thesis's Hybrid model at the UH-60 CETI condition `uh60`: the Iris ADE of the
    /// preset `iris-plus-longitudinal` with the Iris+ derived CETI, and `Z_col / Z_w` of the
    /// preset `uh60` (what `turb hybrid`, the scenario's `hybrid` source and Python build).
    pub fn thesis(uh60: Uh60Ceti) -> Result<Self> {
        let iris = turb_vehicles::Preset::IrisPlusLongitudinal.build()?;
        let vehicle = turb_vehicles::Preset::Uh60.build()?;
        Self::new(&iris, FirstOrderCeti::iris_plus_derived(), &vehicle, uh60)
    }

    /// The thesis's scale of `u_t` and `v_t`.
    pub const THESIS_LATERAL_SCALE: f64 = 0.2;

    /// The RMS of `u_t` (and `v_t`) in closed form, ft/s: the lagged input
    /// `K lag / ((s + a)(s + lag))` driven by unit-intensity noise has variance
    /// `K^2 lag / (2 a (a + lag))` (for `c / ((s + a)(s + b))`, `c^2 / (2 a b (a + b))`), times
    /// `(lateral_scale u_per_delta)^2`.
    pub fn u_rms_closed_form(&self) -> f64 {
        let (k, a, lag) = (self.iris.gain, self.iris.break_rad_s, self.lag_per_s);
        let var = k * k * lag / (2.0 * a * (a + lag));
        (self.lateral_scale * self.u_per_delta).abs() * var.sqrt()
    }

    /// The lateral scale that makes the `u_t` and `v_t` RMS equal `sigma_ft_s` (finite and
    /// > 0): `sigma / (|u_per_delta| sqrt(var))`, [`Self::u_rms_closed_form`] at scale 1.
    pub fn calibrated_scale(&self, sigma_ft_s: f64) -> Result<f64> {
        turb_names::positive("the sigma to calibrate the Hybrid scale to (ft/s)", sigma_ft_s)?;
        let unit = Self { lateral_scale: 1.0, ..self.clone() }.u_rms_closed_form();
        if !(unit.is_finite() && unit > 0.0) {
            return Err(AdeError::Mismatch(format!(
                "the Hybrid u_t has no power at scale 1 (RMS {unit}): no scale reaches a sigma"
            )));
        }
        Ok(sigma_ft_s / unit)
    }

    /// The same model with `u_t` and `v_t` scaled by `scale` (finite and > 0).
    pub fn with_lateral_scale(self, scale: f64) -> Result<Self> {
        turb_names::positive("lateral_scale", scale)?;
        Ok(Self { lateral_scale: scale, ..self })
    }

    /// The lagged Iris CETI input `K lag / ((s + a)(s + lag))`.
    pub fn lagged_input(&self) -> Result<TransferFunction> {
        let lag = TransferFunction::new(&[self.lag_per_s], &[1.0, self.lag_per_s])?;
        Ok(self.iris.transfer_function()?.series(&lag)?)
    }

    /// `n` samples of the gusts `u v w p q r` (ft/s, rad/s; `p = q = r = 0`) at step `dt`
    /// (s), noise from realization `realization` of `noise` (channels 0, 1, 2: u, v,
    /// collective), unit-intensity noise.
    pub fn generate(
        &self,
        dt: f64,
        n: usize,
        (noise, realization): (NoiseSource, u64),
    ) -> Result<Signals> {
        let lagged = self.iris.transfer_function().and_then(|g| {
            Ok(g.series(&TransferFunction::new(&[self.lag_per_s], &[1.0, self.lag_per_s])?)?)
        })?;
        let col = self.uh60.transfer_functions()?[3].clone();
        let conv = NoiseConvention::UnitIntensity;
        let h = generate(&[lagged.clone(), lagged, col], dt, n, (noise, realization), conv)?;
        let k = self.lateral_scale * self.u_per_delta;
        let scaled = |j: usize, s: f64| h.iter().map(|r| s * r[j]).collect::<Vec<f64>>();
        let mut channels = vec![scaled(0, k), scaled(1, k), scaled(2, self.w_per_col)];
        channels.extend([vec![0.0; n], vec![0.0; n], vec![0.0; n]]);
        let names = turb_vehicles::GUST_SIGNALS.map(String::from).to_vec();
        let units = ["ft/s", "ft/s", "ft/s", "rad/s", "rad/s", "rad/s"].map(String::from).to_vec();
        Ok(Signals::from_channels(dt, names, units, channels)
            .map_err(turb_lti_sim::LtiError::from)?)
    }
}
