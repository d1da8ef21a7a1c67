//! CETI models as data (`docs/ceti-ade.md` sections 2-3).
//!
//! UH-60 (Lusardi 2004, as given in the thesis, eqs. 13-15; outputs in inches of mixer input,
//! sigma and U0 in ft/s, L in ft):
//! - lateral, longitudinal: `G = k_c sigma_w^-p_c sqrt(sigma_v^2 U0 / (pi L)) / (s + b_c U0 / L)`
//!   with `k_c = 0.08192`, `p_c = 0.6265`, `b_c = 2`;
//! - pedal: `G = k_p sigma_v^-p_p sqrt(sigma_v^2 U0 / (pi L_p)) / (s + U0 / L_p)` with
//!   `k_p = 0.08464`, `p_p = 0.6493`;
//! - collective: `G = k_k sigma_w^-p_k sqrt(f sigma_w^2 U0 / (pi L)) (s + z U0/L) /
//!   ((s + q1 U0/L)(s + q2 U0/L))` with `k_k = 0.01286`, `p_k = 0.7069`, `z = 33.91`,
//!   `q1 = 1.46`, `q2 = 9.42`, `f = 1`.
//!
//! The coefficients are a value ([`Uh60Coefficients`]): the thesis's set is the default, and
//! the other public transcription (second collective pole 9.45, a factor 3 inside the
//! collective square root, the tail-rotor radius 5.5 ft as the pedal length) is
//! [`Uh60Coefficients::alternative`]. The thesis sets `sigma_w = sigma_v = sigma` and
//! `L = R = 26.83 ft`.
//!
//! Small quadrotor (Juhasz et al., thesis eqs. 21-26): `delta_lon / W_noise = K / (s + a)`,
//! followed by the actuator lag and delay `lag e^{-tau s} / (s + lag)` inside the vehicle.

use crate::error::{Result, positive};
use std::f64::consts::PI;
use turb_lti_sim::TransferFunction;

/// Coefficients of the UH-60 CETI model.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Uh60Coefficients {
    /// Cyclic gain k_c and exponent p_c.
    pub cyclic: (f64, f64),
    /// Cyclic break factor b_c (pole at b_c U0 / L).
    pub cyclic_break: f64,
    /// Pedal gain and exponent.
    pub pedal: (f64, f64),
    /// Pedal length override, ft (`None`: the common L).
    pub pedal_length_ft: Option<f64>,
    /// Collective gain and exponent.
    pub collective: (f64, f64),
    /// Collective zero and poles, in units of U0 / L.
    pub collective_zero: f64,
    /// Collective poles.
    pub collective_poles: (f64, f64),
    /// Factor inside the collective square root.
    pub collective_root_factor: f64,
    /// Where the numbers come from.
    pub source: String,
}

impl Default for Uh60Coefficients {
    fn default() -> Self {
        Self {
            cyclic: (0.08192, 0.6265),
            cyclic_break: 2.0,
            pedal: (0.08464, 0.6493),
            pedal_length_ft: None,
            collective: (0.01286, 0.7069),
            collective_zero: 33.91,
            collective_poles: (1.46, 9.42),
            collective_root_factor: 1.0,
            source: "Lusardi (2004) as given in Agren (2020), eqs. 13-15".into(),
        }
    }
}

impl Uh60Coefficients {
    /// The other public transcription (ceti-ade.md section 2): second collective pole 9.45,
    /// factor 3 inside the collective square root, pedal length 5.5 ft (tail-rotor radius).
    pub fn alternative() -> Self {
        Self {
            collective_poles: (1.46, 9.45),
            collective_root_factor: 3.0,
            pedal_length_ft: Some(5.5),
            source: "alternative public transcription of Lusardi (2004): pole 9.45, factor 3, pedal L = 5.5 ft".into(),
            ..Self::default()
        }
    }
}

/// The UH-60 CETI model at one condition: intensity sigma (ft/s, used for sigma_v and
/// sigma_w as in the thesis), mean wind U0 (ft/s) and length L (ft).
#[derive(Debug, Clone, PartialEq)]
pub struct Uh60Ceti {
    /// Coefficients.
    pub coefficients: Uh60Coefficients,
    /// sigma_v = sigma_w, ft/s.
    pub sigma_ft_s: f64,
    /// Mean wind U0, ft/s.
    pub u0_ft_s: f64,
    /// Length L, ft (thesis: the rotor radius 26.83 ft).
    pub length_ft: f64,
}

/// Channel names of the UH-60 model, in output order.
pub const UH60_CHANNELS: [&str; 4] = ["lat", "lon", "ped", "col"];

impl Uh60Ceti {
    /// Validated model: sigma, U0, L finite and > 0.
    ///
    /// Under unit-intensity noise `G = K / (s + a)` has variance `K^2 / (2 a)`, so the cyclic
    /// RMS is `k sigma^(1-p) / (2 sqrt(pi))` whatever U0 and L (`docs/ceti-ade.md` section 2):
    ///
    /// ```
    /// use turb_ceti::{Uh60Ceti, Uh60Coefficients};
    /// let m = Uh60Ceti::new(Uh60Coefficients::default(), 3.0, 15.0, 26.83)?;
    /// let (k, p) = (0.08192, 0.6265);
    /// let closed = k * 3.0_f64.powf(1.0 - p) / (2.0 * std::f64::consts::PI.sqrt());
    /// assert!((m.cyclic_rms_closed_form() - closed).abs() < 1e-12 * closed);
    /// let lat = &m.transfer_functions()?[0];                 // lat = K / (s + 2 U0 / L)
    /// assert!((lat.den()[1] / lat.den()[0] - 2.0 * 15.0 / 26.83).abs() < 1e-12);
    /// assert!(Uh60Ceti::new(Uh60Coefficients::default(), -3.0, 15.0, 26.83).is_err());
    /// # Ok::<(), turb_ceti::CetiError>(())
    /// ```
    pub fn new(
        coefficients: Uh60Coefficients,
        sigma_ft_s: f64,
        u0_ft_s: f64,
        length_ft: f64,
    ) -> Result<Self> {
        positive("sigma (ft/s)", sigma_ft_s)?;
        positive("u0 (ft/s)", u0_ft_s)?;
        positive("length (ft)", length_ft)?;
        if let Some(l) = coefficients.pedal_length_ft {
            positive("pedal length (ft)", l)?;
        }
        Ok(Self { coefficients, sigma_ft_s, u0_ft_s, length_ft })
    }

    /// The thesis's condition (Tables 1 and 3): sigma 3 ft/s, U0 15 ft/s, L = R = 26.83 ft.
    pub fn thesis() -> Self {
        Self::new(Uh60Coefficients::default(), 3.0, 15.0, 26.83).expect("valid constants")
    }

    /// The four transfer functions `lat, lon, ped, col` (inches per unit-intensity noise).
    pub fn transfer_functions(&self) -> Result<[TransferFunction; 4]> {
        let c = &self.coefficients;
        let (s, u0, l) = (self.sigma_ft_s, self.u0_ft_s, self.length_ft);
        let root = |len: f64, f: f64| (f * s * s * u0 / (PI * len)).sqrt();
        let kc = c.cyclic.0 * s.powf(-c.cyclic.1) * root(l, 1.0);
        let cyc = TransferFunction::new(&[kc], &[1.0, c.cyclic_break * u0 / l])?;
        let lp = c.pedal_length_ft.unwrap_or(l);
        let kp = c.pedal.0 * s.powf(-c.pedal.1) * root(lp, 1.0);
        let ped = TransferFunction::new(&[kp], &[1.0, u0 / lp])?;
        let kk = c.collective.0 * s.powf(-c.collective.1) * root(l, c.collective_root_factor);
        let (p1, p2) = (c.collective_poles.0 * u0 / l, c.collective_poles.1 * u0 / l);
        let col = TransferFunction::new(
            &[kk, kk * c.collective_zero * u0 / l],
            &[1.0, p1 + p2, p1 * p2],
        )?;
        Ok([cyc.clone(), cyc, ped, col])
    }

    /// Closed-form RMS of a cyclic channel under unit-intensity noise: `sqrt(K^2 / (2 a))`
    /// with `K = k sigma^(1-p) sqrt(U0 / (pi L))`, `a = b U0 / L`, i.e.
    /// `k sigma^(1-p) / sqrt(2 pi b)` = `k sigma^(1-p) / (2 sqrt(pi))` for b = 2: independent
    /// of U0 and L (inches).
    pub fn cyclic_rms_closed_form(&self) -> f64 {
        let (k, p) = self.coefficients.cyclic;
        k * self.sigma_ft_s.powf(1.0 - p) / (2.0 * PI * self.coefficients.cyclic_break).sqrt()
    }
}

const IRIS_PLUS_GAIN: f64 = 5.115;
const IRIS_PLUS_BREAK_RAD_S: f64 = 12.68;

/// The small-quadrotor CETI input `delta_lon / W_noise = K / (s + a)`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct FirstOrderCeti {
    /// Gain K (input units per sqrt(s) under unit-intensity noise).
    pub gain: f64,
    /// Break frequency a, rad/s.
    pub break_rad_s: f64,
}

impl FirstOrderCeti {
    /// Validated: K and a finite and > 0.
    pub fn new(gain: f64, break_rad_s: f64) -> Result<Self> {
        positive("gain K", gain)?;
        positive("break frequency a (rad/s)", break_rad_s)?;
        Ok(Self { gain, break_rad_s })
    }
    /// The Iris+ class parameter set shipped with the project (the identified values of
    /// Juhasz et al. are not available): the first-order fit of the `lon` input that the
    /// physics-derived `iris-plus` model (turb-vehicles) needs to reproduce its response to
    /// von Karman turbulence at the thesis's Table 2 condition (h 20 ft, W20 15 ft/s,
    /// V 15 ft/s, b = 4 R = 1.667 ft, MIL-F-8785C), `delta = B+ Bt x_g`, fitted over
    /// 0.01-5 Hz (input unit: rad/s of differential rotor speed). Recomputed by the test
    /// `turb-cli/tests/iris_ceti.rs`.
    pub fn iris_plus_derived() -> Self {
        Self { gain: IRIS_PLUS_GAIN, break_rad_s: IRIS_PLUS_BREAK_RAD_S }
    }

    /// `K / (s + a)`.
    pub fn transfer_function(&self) -> Result<TransferFunction> {
        Ok(TransferFunction::new(&[self.gain], &[1.0, self.break_rad_s])?)
    }
    /// Output variance under unit-intensity noise, `K^2 / (2 a)`.
    pub fn variance(&self) -> f64 {
        self.gain * self.gain / (2.0 * self.break_rad_s)
    }
}

/// A generic second-order CETI input `K (s + z) / ((s + p1)(s + p2))` (the UH-60 collective
/// form; what [`crate::fit_second_order`] estimates).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SecondOrderCeti {
    /// Gain K.
    pub gain: f64,
    /// Zero z, rad/s (>= 0).
    pub zero_rad_s: f64,
    /// Poles p1, p2, rad/s (> 0).
    pub poles_rad_s: (f64, f64),
}

impl SecondOrderCeti {
    /// Validated: K, p1, p2 finite and > 0, z finite and >= 0.
    pub fn new(gain: f64, zero_rad_s: f64, poles_rad_s: (f64, f64)) -> Result<Self> {
        positive("gain K", gain)?;
        positive("pole p1 (rad/s)", poles_rad_s.0)?;
        positive("pole p2 (rad/s)", poles_rad_s.1)?;
        if !(zero_rad_s.is_finite() && zero_rad_s >= 0.0) {
            return Err(crate::error::CetiError::InvalidParameter(
                turb_names::InvalidParameter::new("zero z (rad/s)", "finite and >= 0", zero_rad_s),
            ));
        }
        Ok(Self { gain, zero_rad_s, poles_rad_s })
    }
    /// `K (s + z) / ((s + p1)(s + p2))`.
    pub fn transfer_function(&self) -> Result<TransferFunction> {
        let (a, b) = self.poles_rad_s;
        Ok(TransferFunction::new(&[self.gain, self.gain * self.zero_rad_s], &[1.0, a + b, a * b])?)
    }
}

/// The CETI models this crate ships.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CetiKind {
    /// The UH-60 model of Lusardi (2004), four channels `lat lon ped col` (in).
    Uh60,
    /// The Iris+ first-order longitudinal model, one channel `lon` (rad/s).
    IrisPlus,
}

turb_names::names!(CetiKind, "CETI model", { Uh60 => "uh60", IrisPlus => "iris-plus" });
