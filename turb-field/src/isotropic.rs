//! Homogeneous isotropic turbulence: the correlation functions, the velocity correlation
//! tensor and its cross-spectrum across the flow (`docs/spatial-turbulence.md`, sections 1
//! and 3).
//!
//! **Correlations.** Of variance `sigma^2` per component, the tensor is
//! `R_ij(d) = sigma^2 [g(r) delta_ij + (f(r) - g(r)) e_i e_j]`, `r = |d|`, `e = d / r`
//! (von Karman and Howarth 1938), with the longitudinal `f` and transverse `g`:
//! - Dryden: `f = exp(-r / L)`, `g = (1 - r / (2 L)) exp(-r / L)`;
//! - von Karman: `xi = r / a`, `a = L / c`, `c = Gamma(1/2) Gamma(5/6) / Gamma(1/3)`
//!   (`a = 1.33898 L`), `f = 2^(2/3) / Gamma(1/3) xi^(1/3) K_1/3(xi)`,
//!   `g = 2^(2/3) / Gamma(1/3) xi^(1/3) [K_1/3(xi) - (xi / 2) K_2/3(xi)]`.
//!
//! **Spectrum.** Both come from the energy spectrum
//! `E(k) = alpha sigma^2 a (a k)^4 / (1 + (a k)^2)^nu` (`nu = 3`, `a = L` for Dryden;
//! `nu = 17/6` for von Karman; `alpha = 3 Gamma(nu) / (Gamma(5/2) Gamma(nu - 5/2))` so that
//! `int E dk = 3 sigma^2 / 2`) through the tensor
//! `Phi_ij(k) = E / (4 pi k^4) (k^2 delta_ij - k_i k_j)`.
//!
//! **Cross-spectrum across the flow.** For a separation `(d_y, d_z)` across the `x` axis
//! and wavenumber `k1` along it, `G_ij(k1, d) = int int Phi_ij e^{i (k2 d_y + k3 d_z)}
//! dk2 dk3`, so that `R_ij(x, d_y, d_z) = int G_ij(k1, d) e^{i k1 x} dk1` (two-sided, per
//! rad/length). With `beta^2 = 1 + (a k1)^2`, `c = beta / a`, `mu = nu - 1`,
//! `rho = |d|` and `Psi_m = rho^m K_m(c rho)`, the Hankel transform
//! `int_0^inf kappa J_0(kappa rho) (kappa^2 + c^2)^(-nu) d kappa = (rho / 2c)^mu K_mu(c rho) /
//! Gamma(nu)` and its derivatives (`d Psi_m / d rho = -c rho Psi_(m-1)`) give, with
//! `A = alpha sigma^2 / (2 Gamma(nu)) a^(4 - nu) (2 beta)^(1 - nu)`:
//!
//! ```text
//! G_11 = A (2 c Psi_(mu-1) - c^2 rho^2 Psi_(mu-2))
//! G_22 = A (k1^2 Psi_mu + c Psi_(mu-1) - c^2 d_z^2 Psi_(mu-2))
//! G_33 = A (k1^2 Psi_mu + c Psi_(mu-1) - c^2 d_y^2 Psi_(mu-2))
//! G_23 = A c^2 d_y d_z Psi_(mu-2)
//! G_12 = -i A c k1 d_y Psi_(mu-1),   G_13 = -i A c k1 d_z Psi_(mu-1)
//! ```
//!
//! (the `K_5/6`, `K_1/6` forms of Kristensen and Jensen 1979 for von Karman). At `rho = 0`
//! `G_11 = sigma^2 (L / pi) / (1 + (a k1)^2)^(5/6)`, half the one-sided MIL-F-8785C `Phi_u`,
//! and `G_22 = G_33` half its `Phi_v`: one point of the field is today's spectra. The tests
//! check `G` against a Fourier quadrature of `R_ij` (built from `f` and `g` alone), `f`,
//! `g` against their integrals, and `E` and `Phi_ij` against `3 sigma^2 / 2` and `E / (2 pi k^2)`.

use crate::bessel::{KTable, bessel_k_orders, gamma};
use num_complex::Complex;
use std::f64::consts::PI;
use std::sync::OnceLock;
use turb_spectra::Model;

/// `c = Gamma(1/2) Gamma(5/6) / Gamma(1/3) = 0.746834`: the von Karman `a = L / c`, the
/// inverse of turb-spectra's exact constant.
pub const VON_KARMAN_C: f64 = 1.0 / turb_spectra::VON_KARMAN_A_EXACT;

/// `c rho` beyond which `G` is zero to working precision (`K_nu` below `e^-700`, where
/// `rho^mu` could overflow for separations far beyond a vehicle's).
const FAR: f64 = 700.0;

/// The Bessel tables of the two models' orders `mu, mu - 1, mu - 2`.
static DRYDEN: OnceLock<KTable> = OnceLock::new();
static VON_KARMAN: OnceLock<KTable> = OnceLock::new();

/// The `k1` terms of an isotropic field's cross-spectrum ([`Isotropic::at`]).
#[derive(Debug, Clone, Copy)]
pub struct Wavenumber<'a> {
    k1: f64,
    c: f64,
    mu: f64,
    amp: f64,
    /// `Psi_mu(0)`, `Psi_(mu-1)(0)`.
    zero: (f64, f64),
    table: &'a KTable,
}

impl Wavenumber<'_> {
    /// `G_ij(k1, (d_y, d_z))` (module docs).
    pub fn tensor(&self, (dy, dz): (f64, f64)) -> [[Complex<f64>; 3]; 3] {
        let (k1, c, mu) = (self.k1, self.c, self.mu);
        let rho2 = dy * dy + dz * dz;
        // Psi_mu, Psi_(mu-1), and c^2 Psi_(mu-2) (the last multiplies separations squared)
        let (p0, p1, p2) = if rho2 == 0.0 {
            (self.zero.0, self.zero.1, 0.0)
        } else if c * rho2.sqrt() > FAR {
            // K below e^-700 of its scale: the points are uncorrelated to working precision
            return [[Complex::new(0.0, 0.0); 3]; 3];
        } else {
            let rho = rho2.sqrt();
            let [k0, k1b, k2] = self.table.eval(c * rho);
            (rho.powf(mu) * k0, rho.powf(mu - 1.0) * k1b, c * c * rho.powf(mu - 2.0) * k2)
        };
        let re = |v: f64| Complex::new(self.amp * v, 0.0);
        let im = |v: f64| Complex::new(0.0, self.amp * v);
        let g11 = re(2.0 * c * p1 - rho2 * p2);
        let g22 = re(k1 * k1 * p0 + c * p1 - dz * dz * p2);
        let g33 = re(k1 * k1 * p0 + c * p1 - dy * dy * p2);
        let g23 = re(dy * dz * p2);
        let g12 = im(-c * k1 * dy * p1);
        let g13 = im(-c * k1 * dz * p1);
        [[g11, g12, g13], [g12, g22, g23], [g13, g23, g33]]
    }

    /// `G_ii(k1, 0)`, the two-sided one-point spectrum of component `i` per rad/length.
    pub fn one_point(&self, i: usize) -> f64 {
        let (k1, c) = (self.k1, self.c);
        let (p0, p1) = self.zero;
        self.amp * if i == 0 { 2.0 * c * p1 } else { k1 * k1 * p0 + c * p1 }
    }
}

/// An isotropic field of one model, one intensity and one scale length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isotropic {
    model: Model,
    sigma2: f64,
    length: f64,
    /// `a`: `L` (Dryden) or `L / c` (von Karman), length.
    a: f64,
    /// The exponent `nu` of `E(k)`.
    nu: f64,
    /// `alpha sigma^2 / (2 Gamma(nu))`.
    amp: f64,
}

impl Isotropic {
    /// The field of `model` with intensity `sigma` (length/s) and MIL-F-8785C scale length
    /// `length` (length); both finite and > 0 (the caller checks).
    pub fn new(model: Model, sigma: f64, length: f64) -> Self {
        let (a, nu) = match model {
            Model::Dryden => (length, 3.0),
            Model::VonKarman => (length / VON_KARMAN_C, 17.0 / 6.0),
        };
        let alpha = 3.0 * gamma(nu) / (gamma(2.5) * gamma(nu - 2.5));
        let sigma2 = sigma * sigma;
        Self { model, sigma2, length, a, nu, amp: alpha * sigma2 / (2.0 * gamma(nu)) }
    }

    /// The model.
    pub fn model(&self) -> Model {
        self.model
    }
    /// The variance `sigma^2` per component, (length/s)^2.
    pub fn variance(&self) -> f64 {
        self.sigma2
    }
    /// The scale length `L`, length.
    pub fn length(&self) -> f64 {
        self.length
    }
    /// `a`, length: `L` for Dryden, `L / c = 1.33898 L` for von Karman.
    pub fn a(&self) -> f64 {
        self.a
    }

    /// The longitudinal and transverse correlations `(f(r), g(r))` at `r >= 0` (length).
    pub fn f_g(&self, r: f64) -> (f64, f64) {
        let r = r.abs();
        if r == 0.0 {
            return (1.0, 1.0);
        }
        match self.model {
            Model::Dryden => {
                let e = (-r / self.length).exp();
                (e, (1.0 - r / (2.0 * self.length)) * e)
            }
            Model::VonKarman => {
                let xi = r / self.a;
                let [k13, k23] = bessel_k_orders([1.0 / 3.0, 2.0 / 3.0], xi);
                let c = 2f64.powf(2.0 / 3.0) / gamma(1.0 / 3.0) * xi.powf(1.0 / 3.0);
                (c * k13, c * (k13 - 0.5 * xi * k23))
            }
        }
    }

    /// The correlation tensor `R_ij(d)` at separation `d = [x, y, z]` (length),
    /// (length/s)^2.
    pub fn correlation(&self, d: [f64; 3]) -> [[f64; 3]; 3] {
        let r = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let (f, g) = self.f_g(r);
        let mut out = [[0.0; 3]; 3];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let ee = if r > 0.0 { d[i] * d[j] / (r * r) } else { 0.0 };
                let delta = if i == j { 1.0 } else { 0.0 };
                *v = self.sigma2 * (g * delta + (f - g) * ee);
            }
        }
        out
    }

    /// The cross-spectrum `G_ij(k1, d)` (module docs) at wavenumber `k1` (rad/length, either
    /// sign) and separation `(d_y, d_z)` across the flow (length): two-sided, (length/s)^2 per
    /// rad/length. For many separations at one `k1`, [`Isotropic::at`] once.
    pub fn cross_spectrum(&self, k1: f64, d: (f64, f64)) -> [[Complex<f64>; 3]; 3] {
        self.at(k1).tensor(d)
    }

    /// The terms of `G` that depend on `k1` only.
    pub fn at(&self, k1: f64) -> Wavenumber<'_> {
        let beta = (1.0 + (self.a * k1).powi(2)).sqrt();
        let c = beta / self.a;
        let mu = self.nu - 1.0;
        let amp = self.amp * self.a.powf(4.0 - self.nu) * (2.0 * beta).powf(1.0 - self.nu);
        let at_zero = |m: f64| gamma(m) * 2f64.powf(m - 1.0) * c.powf(-m);
        let table = match self.model {
            Model::Dryden => DRYDEN.get_or_init(|| KTable::new([2.0, 1.0, 0.0])),
            Model::VonKarman => {
                VON_KARMAN.get_or_init(|| KTable::new([11.0 / 6.0, 5.0 / 6.0, -1.0 / 6.0]))
            }
        };
        Wavenumber { k1, c, mu, amp, zero: (at_zero(mu), at_zero(mu - 1.0)), table }
    }

    /// The one-sided spectrum of component `axis` (0 u, 1 v, 2 w) along the flow at `k1`
    /// (rad/length): `2 G_ii(k1, 0)`, the MIL-F-8785C spectrum with `a = L / c` exactly.
    pub fn one_sided(&self, axis: usize, k1: f64) -> f64 {
        2.0 * self.cross_spectrum(k1, (0.0, 0.0))[axis][axis].re
    }

    /// The energy spectrum `E(k)` (module docs), (length/s)^2 per rad/length.
    pub fn energy(&self, k: f64) -> f64 {
        let x = self.a * k;
        let alpha = self.amp * 2.0 * gamma(self.nu) / self.sigma2;
        alpha * self.sigma2 * self.a * x.powi(4) / (1.0 + x * x).powf(self.nu)
    }

    /// The longitudinal and transverse space-time correlations `(f, g)` of the field
    /// swept at rms `sweep` (length/s) per component ([`crate::modes`]): at separation `r`
    /// (length) and lag `tau` (s), normalized by `sigma^2`,
    ///
    /// `(f, g) = (1 / sigma^2) int E(k) (2 j_1(k r) / (k r), j_0(k r) - j_1(k r) / (k r))
    /// exp(-(k sweep tau)^2 / 2) dk`,
    ///
    /// the shell averages of `P_ij cos(k . d)` along and across `d` (`j_n` the spherical
    /// Bessel functions). Without sweeping or at zero lag it is [`Isotropic::f_g`]; else the
    /// quadrature: Gauss-Legendre 8-point panels in `k` from `1e-6 / a` to where the
    /// Gaussian is below `e^-40`, growing by 1.25 and no wider than `1 / r`.
    pub fn swept_f_g(&self, r: f64, tau: f64, sweep: f64) -> (f64, f64) {
        let s = (sweep * tau).abs();
        if s == 0.0 || !s.is_finite() {
            return self.f_g(r);
        }
        let r = r.abs();
        let k_max = 9.0 / s;
        let mut lo = 1e-6 / self.a;
        let (mut f, mut g) = (0.0, 0.0);
        while lo < k_max {
            let mut hi = (lo * 1.25).min(k_max);
            if r > 0.0 {
                hi = hi.min(lo + 1.0 / r);
            }
            let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
            for (x, w) in GAUSS_LEGENDRE_8 {
                for sign in [-1.0, 1.0] {
                    let k = mid + sign * x * half;
                    let weight = w * half * self.energy(k) * (-0.5 * (k * s).powi(2)).exp();
                    let (long, trans) = shell(k * r);
                    f += weight * long;
                    g += weight * trans;
                }
            }
            lo = hi;
        }
        (f / self.sigma2, g / self.sigma2)
    }

    /// The spectral tensor `Phi_ij(k)` at the wavenumber vector `k` (rad/length).
    pub fn tensor(&self, k: [f64; 3]) -> [[f64; 3]; 3] {
        let k2 = k[0] * k[0] + k[1] * k[1] + k[2] * k[2];
        let mut out = [[0.0; 3]; 3];
        if k2 == 0.0 {
            return out;
        }
        let e = self.energy(k2.sqrt()) / (4.0 * PI * k2 * k2);
        for (i, row) in out.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                let delta = if i == j { k2 } else { 0.0 };
                *v = e * (delta - k[i] * k[j]);
            }
        }
        out
    }
}

/// The positive nodes and weights of 8-point Gauss-Legendre quadrature on `[-1, 1]`
/// (Abramowitz and Stegun, table 25.4).
const GAUSS_LEGENDRE_8: [(f64, f64); 4] = [
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// The shell averages `(2 j_1(x) / x, j_0(x) - j_1(x) / x)` of `P_ij cos(k . d)` along and
/// across `d`, `x = k |d|` (series below `x = 0.05`, where the closed forms cancel).
fn shell(x: f64) -> (f64, f64) {
    let x2 = x * x;
    let (j0, j1_x) = if x < 0.05 {
        (1.0 - x2 / 6.0 + x2 * x2 / 120.0, 1.0 / 3.0 - x2 / 30.0 + x2 * x2 / 840.0)
    } else {
        let (s, c) = x.sin_cos();
        (s / x, (s - x * c) / (x2 * x))
    };
    (2.0 * j1_x, j0 - j1_x)
}
