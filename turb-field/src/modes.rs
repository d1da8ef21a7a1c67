//! The field as a sum of random Fourier modes, sampled at any moving point, frozen or
//! evolving in time by random sweeping (`docs/spatial-turbulence.md`, section 9).
//!
//! **The field.** An isotropic field of variance `sigma^2` per component and energy spectrum
//! `E(k)` ([`crate::isotropic`]) is the sum of `M` modes (Kraichnan 1970):
//!
//! `u(x, t) = sum_n [a_n cos(k_n . x - omega_n t) + b_n sin(k_n . x - omega_n t)]`,
//!
//! - `|k_n|` drawn from `E(k) / (3 sigma^2 / 2)`: with `y = (a k)^2 / (1 + (a k)^2)` that
//!   density is exactly Beta(5/2, nu - 5/2) in `y` (`nu = 17/6` von Karman, 3 Dryden), so
//!   `k = sqrt(y / (1 - y)) / a` with `y` Beta-distributed, no truncation of either tail;
//! - the direction `k_n / |k_n|` uniform on the sphere;
//! - `a_n = q P(k_n) xi_n`, `b_n = q P(k_n) eta_n`, `xi, eta` standard normal 3-vectors,
//!   `P = I - k k^T / k^2` (incompressible), `q^2 = 3 sigma^2 / (2 M)`;
//! - `omega_n` normal with mean 0 and standard deviation `|k_n| V_s` (random sweeping by a
//!   large-scale velocity of rms `V_s` per component; `V_s = 0` is the frozen field).
//!
//! Its covariance is, over realizations, exactly the model's for any `M`:
//! `E u_i(x, t) u_j(x + d, t + tau) = int Phi_ij(k) cos(k . d) exp(-(|k| V_s tau)^2 / 2) d^3k`,
//! that is `R_ij(d)` at `tau = 0` or `V_s = 0`, and at one fixed point
//! `R(tau) = (2/3) int E(k) exp(-(k V_s tau)^2 / 2) dk` per component
//! ([`Isotropic::swept_f_g`]). Given the wavevectors and frequencies, the field is Gaussian
//! (linear in `xi, eta`); over realizations its spectrum is the model's, while one
//! realization's spectrum is a sum of `M` lines (its variance spread over realizations
//! shrinks as `1 / sqrt(M)`).
//!
//! **Why modes, not Veers at more points.** A blade station moves across the disk, so the
//! field is needed at points that change every step; modes give it at any point exactly,
//! with no interpolation. At `V = 0` a frozen Veers field has no temporal spectrum at all,
//! while each mode here decorrelates as the sweeping model requires. The cost is `M`
//! sines and cosines per station and step, against the Veers stream's `O(3N)` per frame
//! after its blocks.
//!
//! **Motion.** A station at body position `s(t)` ([`crate::stations`]) flying at airspeed
//! `V` along body `+x` sees the air at `x = s(t) + V t e_x`. Low-altitude turbulence
//! (`sigma_w < sigma_u`, `L_w = h`) takes, as the Veers field does, each component from an
//! isotropic field of its own sigma and L, the three drawn independently (three mode sets).

use crate::cross::{CoherenceModel, Layout};
use crate::error::{Result, filled};
use crate::field::FieldOptions;
use crate::isotropic::Isotropic;
use crate::points::check_names;
use crate::sincos::sin_cos;
use crate::stations::Station;
use rand_distr::{Beta, Distribution, StandardNormal, UnitSphere};
use rand_pcg::Pcg64;
use turb_lti_sim::NoiseSource;
use turb_names::{InvalidParameter, Params, non_negative, positive};
use turb_spectra::{Specification, ValidTurbulence};

/// The noise stream tag of the modal field (`turb field` with blade stations or sweeping).
pub const MODAL_STREAM: &str = "field-modes";

/// The default number of modes per field.
pub const DEFAULT_MODES: usize = 256;

/// The most modes per field (2^20).
pub const MAX_MODES: usize = 1 << 20;

/// How the modal field is made, apart from the turbulence, the stations and the time grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalSettings {
    /// Modes `M` per field, 1 to [`MAX_MODES`] (each carries `1 / M` of the energy).
    pub modes: usize,
    /// The sweeping velocity `V_s`, rms per component, length/s (>= 0; 0 is the frozen
    /// field).
    pub sweep: f64,
}

impl Default for ModalSettings {
    /// [`DEFAULT_MODES`] modes, frozen.
    fn default() -> Self {
        Self { modes: DEFAULT_MODES, sweep: 0.0 }
    }
}

impl FieldOptions {
    /// Checks the options for the modal field at `stations` ([`ValidModalField::new`]),
    /// drawing the stream [`MODAL_STREAM`]: the coherence must be isotropic and no block
    /// given (the modes have neither).
    pub fn check_modal(
        &self,
        stations: Vec<Station>,
        modal: ModalSettings,
    ) -> Result<ValidModalField> {
        if self.settings.coherence != CoherenceModel::Isotropic {
            let need = "isotropic with blade stations or sweeping (the modal field)";
            return Err(InvalidParameter::new("coherence", need, self.settings.coherence).into());
        }
        if let Some(b) = self.settings.block {
            let need = "absent with blade stations or sweeping (the modal field has no blocks)";
            return Err(InvalidParameter::new("block", need, b).into());
        }
        let turbulence = self.turbulence.check()?;
        let samples = self.record.samples()?;
        let noise = self.noise.source(MODAL_STREAM);
        ValidModalField::new(turbulence, stations, (self.record.dt, samples), noise, modal)
    }
}

/// A checked modal field: the components, the stations, the grid and the noise.
#[derive(Debug, Clone)]
pub struct ValidModalField {
    stations: Vec<Station>,
    components: [Isotropic; 3],
    layout: Layout,
    airspeed: f64,
    settings: ModalSettings,
    dt: f64,
    samples: usize,
    noise: NoiseSource,
}

impl ValidModalField {
    /// The field of `turbulence` at `stations` (names unique), `samples` samples at `dt` s,
    /// drawing `noise`. The airspeed must be finite and >= 0, the sweeping velocity too,
    /// the modes between 1 and [`MAX_MODES`]; and something must move through the field:
    /// an airspeed > 0, a sweeping velocity > 0 or a rotating blade station (a frozen field
    /// seen from fixed points in hover does not change).
    pub fn new(
        turbulence: ValidTurbulence,
        stations: Vec<Station>,
        (dt, samples): (f64, usize),
        noise: NoiseSource,
        settings: ModalSettings,
    ) -> Result<Self> {
        let airspeed = non_negative("airspeed", turbulence.airspeed)?;
        non_negative("sweep_velocity", settings.sweep)?;
        positive("dt", dt)?;
        if !(1..=MAX_MODES).contains(&settings.modes) {
            let need = format!("between 1 and {MAX_MODES}");
            return Err(InvalidParameter::new("modes", need, settings.modes).into());
        }
        check_names(("stations", "station"), stations.iter().map(|s| s.name.as_str()))?;
        let moves = airspeed > 0.0 || settings.sweep > 0.0;
        if !moves && !stations.iter().any(|s| s.motion.rotates()) {
            let need = "> 0, or a sweep_velocity > 0, or rotating blade stations (a frozen \
                        field seen from fixed points in hover does not change)";
            return Err(InvalidParameter::new("airspeed", need, airspeed).into());
        }
        let p = turbulence.params.to_spec(Specification::MilF8785C);
        let (sigma, length) = (p.sigma(), p.length());
        let components = [0, 1, 2].map(|i| Isotropic::new(turbulence.model, sigma[i], length[i]));
        let same = |f: fn(&Isotropic) -> f64| {
            let v0 = f(&components[0]);
            components.iter().all(|c| (f(c) - v0).abs() <= 1e-12 * v0.abs())
        };
        let layout = if same(Isotropic::variance) && same(Isotropic::length) {
            Layout::Tensor
        } else {
            Layout::PerComponent
        };
        Ok(Self { stations, components, layout, airspeed, settings, dt, samples, noise })
    }

    /// The stations, in channel order.
    pub fn stations(&self) -> &[Station] {
        &self.stations
    }
    /// The components' fields (u, v, w).
    pub fn components(&self) -> &[Isotropic; 3] {
        &self.components
    }
    /// One mode set of all three components ([`Layout::Tensor`]) or one per component.
    pub fn layout(&self) -> Layout {
        self.layout
    }
    /// The airspeed `V`, length/s.
    pub fn airspeed(&self) -> f64 {
        self.airspeed
    }
    /// Modes and sweeping.
    pub fn settings(&self) -> ModalSettings {
        self.settings
    }
    /// The record's samples.
    pub fn samples(&self) -> usize {
        self.samples
    }
    /// The time step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// Channels, three per station.
    pub fn channels(&self) -> usize {
        3 * self.stations.len()
    }
    /// Bytes of one stream's modes (10 values of 8 B per mode and set).
    pub fn stream_bytes(&self) -> f64 {
        let sets = if self.layout == Layout::Tensor { 1.0 } else { 3.0 };
        sets * self.settings.modes as f64 * 80.0
    }

    /// The stream of realization `realization`: mode set `m` draws the noise source's
    /// channel `m` of that realization, so a realization does not depend on the others.
    pub fn stream(&self, realization: u64) -> Result<ModalStream<'_>> {
        let sets = match self.layout {
            Layout::Tensor => vec![(None, self.components[0])],
            Layout::PerComponent => (0..3).map(|i| (Some(i), self.components[i])).collect(),
        };
        let mut drawn = Vec::with_capacity(sets.len());
        for (m, (component, field)) in sets.into_iter().enumerate() {
            let mut rng = self.noise.channel(realization, m as u64);
            drawn.push(Modes::draw(&field, component, self.settings, &mut rng)?);
        }
        Ok(ModalStream { field: self, sets: drawn, step: 0 })
    }

    /// The whole record of realization `realization`: `samples x stations x 3` values
    /// (row-major, the three components of each station in its frame).
    pub fn record(&self, realization: u64) -> Result<Vec<f64>> {
        let mut out = filled(self.samples * self.channels(), 0.0, "modal record")?;
        self.stream(realization)?.fill(&mut out)?;
        Ok(out)
    }
}

/// One realization's modes of one isotropic field (module docs), structure of arrays: the
/// wavevector, the frequency and the amplitudes per mode, and a scratch for the phases'
/// sines and cosines.
#[derive(Debug, Clone)]
struct Modes {
    /// The component this set gives (per-component layout), or all three.
    component: Option<usize>,
    k: [Vec<f64>; 3],
    omega: Vec<f64>,
    a: [Vec<f64>; 3],
    b: [Vec<f64>; 3],
    sin: Vec<f64>,
    cos: Vec<f64>,
}

impl Modes {
    fn draw(
        field: &Isotropic,
        component: Option<usize>,
        settings: ModalSettings,
        rng: &mut Pcg64,
    ) -> Result<Self> {
        let m = settings.modes;
        let nu = if field.model() == turb_spectra::Model::Dryden { 3.0 } else { 17.0 / 6.0 };
        let beta = Beta::new(2.5, nu - 2.5).expect("Beta(5/2, nu - 5/2) with nu > 5/2");
        let q = (1.5 * field.variance() / m as f64).sqrt();
        let column = || filled(m, 0.0, "modes (--modes)");
        let mut out = Self {
            component,
            k: [column()?, column()?, column()?],
            omega: column()?,
            a: [column()?, column()?, column()?],
            b: [column()?, column()?, column()?],
            sin: column()?,
            cos: column()?,
        };
        for n in 0..m {
            let magnitude = loop {
                let y: f64 = beta.sample(rng);
                let kk = (y / (1.0 - y)).sqrt() / field.a();
                if kk.is_finite() && kk > 0.0 {
                    break kk;
                }
            };
            let e: [f64; 3] = UnitSphere.sample(rng);
            let normal =
                |rng: &mut Pcg64| -> [f64; 3] { [0, 1, 2].map(|_| StandardNormal.sample(rng)) };
            let project = |v: [f64; 3]| {
                let dot = v[0] * e[0] + v[1] * e[1] + v[2] * e[2];
                [0, 1, 2].map(|i| q * (v[i] - dot * e[i]))
            };
            let (a, b) = (project(normal(rng)), project(normal(rng)));
            let w: f64 = StandardNormal.sample(rng);
            out.omega[n] = w * magnitude * settings.sweep;
            for i in 0..3 {
                out.k[i][n] = e[i] * magnitude;
                out.a[i][n] = a[i];
                out.b[i][n] = b[i];
            }
        }
        Ok(out)
    }

    /// Whether this set gives component `i`.
    fn gives(&self, i: usize) -> bool {
        self.component.is_none_or(|c| c == i)
    }

    /// Adds this set's velocity at air position `x` and time `t` to `out` (the components
    /// `wanted`): the phases' sines and cosines in one vectorized pass
    /// ([`crate::sincos`]), then the sums in four interleaved partial sums.
    fn add(&mut self, x: [f64; 3], t: f64, wanted: [bool; 3], out: &mut [f64; 3]) {
        let [kx, ky, kz] = &self.k;
        let phases = kx.iter().zip(ky).zip(kz).zip(&self.omega);
        for (((((kx, ky), kz), w), s), c) in phases.zip(&mut self.sin).zip(&mut self.cos) {
            (*s, *c) = sin_cos(kx * x[0] + ky * x[1] + kz * x[2] - w * t);
        }
        for i in (0..3).filter(|&i| wanted[i] && self.gives(i)) {
            out[i] += dot2(&self.a[i], &self.cos, &self.b[i], &self.sin);
        }
    }
}

/// `sum_n (a_n c_n + b_n s_n)` in four interleaved partial sums (a fixed order: the same
/// result on every machine).
fn dot2(a: &[f64], c: &[f64], b: &[f64], s: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let chunks = a.len() / 4;
    for j in 0..chunks {
        for (l, acc) in acc.iter_mut().enumerate() {
            let n = 4 * j + l;
            *acc += a[n] * c[n] + b[n] * s[n];
        }
    }
    for n in 4 * chunks..a.len() {
        acc[0] += a[n] * c[n] + b[n] * s[n];
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// One realization of a modal field, stepped in frames: allocation-free after its modes.
pub struct ModalStream<'a> {
    field: &'a ValidModalField,
    sets: Vec<Modes>,
    step: usize,
}

impl ModalStream<'_> {
    /// The velocity (length/s, body axes) of the air at air-relative position `x` (length)
    /// and time `t` (s).
    pub fn velocity(&mut self, x: [f64; 3], t: f64) -> [f64; 3] {
        self.components(x, t, [true; 3])
    }

    /// The components `wanted` of [`ModalStream::velocity`] (the others 0): a station that
    /// needs only `w` skips the `u` and `v` mode sets of the per-component layout.
    pub fn components(&mut self, x: [f64; 3], t: f64, wanted: [bool; 3]) -> [f64; 3] {
        let mut out = [0.0; 3];
        for set in self.sets.iter_mut().filter(|s| (0..3).any(|i| wanted[i] && s.gives(i))) {
            set.add(x, t, wanted, &mut out);
        }
        out
    }

    /// Fills `out` (a multiple of the channels) with the next frames: per station, its
    /// three components in its frame, at `t = step dt`.
    pub fn fill(&mut self, out: &mut [f64]) -> Result<()> {
        let c = self.field.channels();
        if !out.len().is_multiple_of(c) {
            let need = format!("a multiple of the {c} channels");
            return Err(InvalidParameter::new("out.len()", need, out.len()).into());
        }
        let (dt, v) = (self.field.dt, self.field.airspeed);
        for frame in out.chunks_mut(c) {
            let t = self.step as f64 * dt;
            let stations = &self.field.stations;
            for (station, values) in stations.iter().zip(frame.chunks_mut(3)) {
                let s = station.motion.position(t);
                let body = self.velocity([s[0] + v * t, s[1], s[2]], t);
                values.copy_from_slice(&station.motion.to_frame(t, body));
            }
            self.step += 1;
        }
        Ok(())
    }
}
