//! One-sided power spectral densities of MIL-F-8785C and MIL-HDBK-1797
//! (`docs/turbulence.md` section 2).
//!
//! Spatial form `Phi(Omega)`, Omega in rad/length, integral over `[0, inf)` equal to the
//! variance. Temporal form (frozen field, airspeed V): `Phi_t(omega) = Phi(omega / V) / V`,
//! omega in rad/s, same integral.
//!
//! MIL-F-8785C (lengths L):
//! - Dryden `Phi_u = s_u^2 (2 L_u / pi) / (1 + (L_u O)^2)`,
//!   `Phi_v = s_v^2 (L_v / pi) (1 + 3 (L_v O)^2) / (1 + (L_v O)^2)^2`, w likewise;
//! - von Karman `Phi_u = s_u^2 (2 L_u / pi) / (1 + (a L_u O)^2)^(5/6)`,
//!   `Phi_v = s_v^2 (L_v / pi) (1 + (8/3)(a L_v O)^2) / (1 + (a L_v O)^2)^(11/6)`, w likewise;
//! - both: `Phi_p = (s_w^2 / L_w) 0.8 (pi L_w / (4 b))^(1/3) / (1 + (4 b O / pi)^2)`,
//!   `Phi_q = O^2 / (1 + (4 b O / pi)^2) Phi_w`, `Phi_r = O^2 / (1 + (3 b O / pi)^2) Phi_v`.
//!
//! MIL-HDBK-1797 writes v and w (and p) with `2 L`: e.g. Dryden
//! `Phi_v = s_v^2 (2 L_v / pi) (1 + 12 (L_v O)^2) / (1 + 4 (L_v O)^2)^2`. Its lengths are
//! half of 8785C's, so the physical spectra agree; each formula here reads the lengths of
//! its own specification.
//!
//! `a` is the von Karman constant `Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.33898...`; the
//! specifications round it to 1.339 (the default, as MATLAB), which leaves the integral
//! within 1e-4 of `sigma^2`; [`VonKarmanConstant::Exact`] makes it exact.

use crate::error::{Result, positive};
use crate::model::{Component, Model, Specification};
use crate::params::TurbulenceParams;
use std::f64::consts::PI;

/// `Gamma(1/3) / (sqrt(pi) Gamma(5/6))`.
pub const VON_KARMAN_A_EXACT: f64 = 1.3389852790652803;
/// The rounded value printed in MIL-F-8785C and MIL-HDBK-1797.
pub const VON_KARMAN_A_SPEC: f64 = 1.339;

/// Which von Karman constant to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum VonKarmanConstant {
    /// 1.339, as printed in the specifications (default).
    #[default]
    Spec,
    /// 1.3389852790652803, for which the spectra integrate to sigma^2 exactly.
    Exact,
}

impl VonKarmanConstant {
    /// The numerical value.
    pub fn value(self) -> f64 {
        match self {
            VonKarmanConstant::Spec => VON_KARMAN_A_SPEC,
            VonKarmanConstant::Exact => VON_KARMAN_A_EXACT,
        }
    }
}

/// A spectrum evaluator: model, parameters and von Karman constant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spectra {
    model: Model,
    params: TurbulenceParams,
    a: f64,
}

impl Spectra {
    /// Spectra of `model` with `params` (and the specification's rounded constant 1.339).
    pub fn new(model: Model, params: TurbulenceParams) -> Self {
        Self { model, params, a: VON_KARMAN_A_SPEC }
    }

    /// Chooses the von Karman constant.
    pub fn with_constant(mut self, c: VonKarmanConstant) -> Self {
        self.a = c.value();
        self
    }

    /// The model.
    pub fn model(&self) -> Model {
        self.model
    }
    /// The parameters.
    pub fn params(&self) -> &TurbulenceParams {
        &self.params
    }

    /// Spatial PSD `Phi(Omega)` of `component`; Omega in rad/length (>= 0). Units:
    /// (length/s)^2 per rad/length for u, v, w; (rad/s)^2 per rad/length for p, q, r.
    pub fn spatial(&self, component: Component, omega_spatial: f64) -> f64 {
        let o = omega_spatial.abs();
        let b = self.params.span();
        match component {
            Component::U => self.linear(0, o),
            Component::V => self.linear(1, o),
            Component::W => self.linear(2, o),
            Component::P => self.roll(o),
            Component::Q => o * o / (1.0 + (4.0 * b * o / PI).powi(2)) * self.linear(2, o),
            Component::R => o * o / (1.0 + (3.0 * b * o / PI).powi(2)) * self.linear(1, o),
        }
    }

    /// Temporal PSD `Phi_t(omega) = Phi(omega / V) / V`; omega in rad/s, V the true airspeed
    /// in length/s (> 0, else an error: the frozen-field models need motion through the air).
    pub fn temporal(&self, component: Component, omega_rad_s: f64, airspeed: f64) -> Result<f64> {
        let v = positive("airspeed", airspeed)?;
        Ok(self.spatial(component, omega_rad_s / v) / v)
    }

    /// u (axis 0), v (1) or w (2).
    fn linear(&self, axis: usize, o: f64) -> f64 {
        let s2 = self.params.sigma()[axis].powi(2);
        let l = self.params.length()[axis];
        let a = self.a;
        let x = l * o;
        match (self.model, self.params.spec(), axis) {
            (Model::Dryden, _, 0) => s2 * (2.0 * l / PI) / (1.0 + x * x),
            (Model::Dryden, Specification::MilF8785C, _) => {
                s2 * (l / PI) * (1.0 + 3.0 * x * x) / (1.0 + x * x).powi(2)
            }
            (Model::Dryden, Specification::MilHdbk1797, _) => {
                s2 * (2.0 * l / PI) * (1.0 + 12.0 * x * x) / (1.0 + 4.0 * x * x).powi(2)
            }
            (Model::VonKarman, _, 0) => {
                s2 * (2.0 * l / PI) / (1.0 + (a * x).powi(2)).powf(5.0 / 6.0)
            }
            (Model::VonKarman, Specification::MilF8785C, _) => {
                let y = (a * x).powi(2);
                s2 * (l / PI) * (1.0 + (8.0 / 3.0) * y) / (1.0 + y).powf(11.0 / 6.0)
            }
            (Model::VonKarman, Specification::MilHdbk1797, _) => {
                let y = (2.0 * a * x).powi(2);
                s2 * (2.0 * l / PI) * (1.0 + (8.0 / 3.0) * y) / (1.0 + y).powf(11.0 / 6.0)
            }
        }
    }

    fn roll(&self, o: f64) -> f64 {
        let s2 = self.params.sigma()[2].powi(2);
        let b = self.params.span();
        // 8785C uses L_w; 1797 writes 2 L_w with its halved L_w (the same physical length).
        let lw = match self.params.spec() {
            Specification::MilF8785C => self.params.length()[2],
            Specification::MilHdbk1797 => 2.0 * self.params.length()[2],
        };
        (s2 / lw) * 0.8 * (PI * lw / (4.0 * b)).powf(1.0 / 3.0) / (1.0 + (4.0 * b * o / PI).powi(2))
    }

    /// Closed-form standard deviation of p: `sqrt(0.8 pi^2 / 8 (pi / 4)^(1/3)) sigma_w /
    /// (b^(2/3) L_w^(1/3)) = 0.954 sigma_w / (b^(2/3) L_w^(1/3))` (8785C L_w), rad/s.
    pub fn sigma_p(&self) -> f64 {
        let lw = match self.params.spec() {
            Specification::MilF8785C => self.params.length()[2],
            Specification::MilHdbk1797 => 2.0 * self.params.length()[2],
        };
        let c = (0.8 * PI * PI / 8.0 * (PI / 4.0).powf(1.0 / 3.0)).sqrt();
        c * self.params.sigma()[2] / (self.params.span().powf(2.0 / 3.0) * lw.powf(1.0 / 3.0))
    }

    /// High-frequency exponent alpha of the spatial PSD (`Phi ~ Omega^-alpha`): 2 for
    /// Dryden and for p; 5/3 for von Karman u, v, w, q, r.
    pub fn tail_exponent(&self, component: Component) -> f64 {
        match (self.model, component) {
            (_, Component::P) | (Model::Dryden, _) => 2.0,
            (Model::VonKarman, _) => 5.0 / 3.0,
        }
    }

    /// Variance of `component`, the integral of its PSD over `[0, inf)`, by the trapezoidal
    /// rule in `ln Omega` (geometric convergence for these smooth integrands) from
    /// `1e-12 / b` to `1e8 / b` with 40 points per e-fold, plus the power-law tail
    /// `Phi(X) X / (alpha - 1)` beyond X. Relative accuracy ~1e-12 for u, v, w, p, q, r.
    pub fn variance(&self, component: Component) -> f64 {
        let scale = self
            .params
            .span()
            .min(self.params.length().iter().copied().fold(f64::INFINITY, f64::min));
        let (lo, hi) = ((1e-12 / scale).ln(), (1e8 / scale).ln());
        let n = ((hi - lo) * 40.0).ceil() as usize;
        let h = (hi - lo) / n as f64;
        let f = |s: f64| {
            let o = s.exp();
            self.spatial(component, o) * o
        };
        let mut sum = 0.5 * (f(lo) + f(hi));
        for i in 1..n {
            sum += f(lo + i as f64 * h);
        }
        let x = hi.exp();
        let tail = self.spatial(component, x) * x / (self.tail_exponent(component) - 1.0);
        sum * h + tail
    }
}
