//! The gust generator: configuration (builder, `check()`), streaming generator, block
//! fill, records, and ensembles.
//!
//! Output order is always `[u, v, w, p, q, r]`: velocities in length/s (the unit of the
//! parameters), rates in rad/s, sample k at time `k dt`. State-space methods start from the
//! stationary distribution (a draw from the stationary covariance), so there is no warm-up
//! transient. The same seed gives the same numbers whether streamed or block-filled and
//! whatever the thread count of an ensemble.

use crate::discretize::{StateSpaceMethod, discrete_channels};
use crate::error::{FilterError, Result, positive};
use crate::fft;
use crate::forming::{NoiseChannel, RateSigns, channel_systems, continuous_output_variance};
use crate::sinusoids::{SinusoidBank, SinusoidOptions};
use rand::RngExt;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use rayon::prelude::*;
use turb_lti_sim::NoiseSource;
use turb_lti_sim::Signals;
use turb_lti_sim::channel::{DiscreteChannel, MAX_STATES};
use turb_spectra::{Model, Spectra, TurbulenceParams, VonKarmanConstant};

turb_names::names_with!(Method, "method", {
    Method::Zoh = Method::Zoh => "zoh",
    Method::Tustin = Method::Tustin => "tustin",
    Method::Recursive = Method::Recursive => "recursive",
    Method::Exact = Method::Exact => "exact",
    Method::Sinusoids(_) = Method::Sinusoids(SinusoidOptions::DEFAULT) => "sinusoids",
    Method::Fft = Method::Fft => "fft",
});

/// Realization method.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Method {
    /// ZOH-discretized forming filters, held noise samples.
    Zoh,
    /// Tustin-discretized forming filters.
    Tustin,
    /// MIL-HDBK-1797 first-order recursions (Dryden only).
    Recursive,
    /// Covariance-exact (Van Loan) discretization.
    Exact,
    /// Sum of sinusoids on the exact spectrum.
    Sinusoids(SinusoidOptions),
    /// FFT synthesis on the exact spectrum (block only).
    Fft,
}

impl Method {
    fn state_space(&self) -> Option<StateSpaceMethod> {
        match self {
            Method::Zoh => Some(StateSpaceMethod::Zoh),
            Method::Tustin => Some(StateSpaceMethod::Tustin),
            Method::Recursive => Some(StateSpaceMethod::Recursive),
            Method::Exact => Some(StateSpaceMethod::Exact),
            _ => None,
        }
    }
}

/// The stream name of a gust generator unless told otherwise: that of `turb gust`.
pub const GUST_STREAM: &str = "gust";

/// Gust-generator configuration (builder). Validate with [`GustConfig::check`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GustConfig {
    /// Spectral model.
    pub model: Model,
    /// Intensities, lengths, span and units.
    pub params: TurbulenceParams,
    /// True airspeed, length/s (> 0).
    pub airspeed: f64,
    /// Time step, s (> 0).
    pub dt: f64,
    /// Realization method (default zoh).
    pub method: Method,
    /// Rate sign pair (default +q -r).
    pub signs: RateSigns,
    /// The noise source: the seed (default 0) and the source's identity (default the name
    /// [`GUST_STREAM`], that of `turb gust`); see `turb_lti_sim::streams`.
    pub noise: NoiseSource,
    /// von Karman constant of the exact spectra used by the spectral methods.
    pub constant: VonKarmanConstant,
}

impl GustConfig {
    /// A ZOH generator of `model` with `params` at `airspeed` (length/s) and step `dt` (s).
    pub fn new(model: Model, params: TurbulenceParams, airspeed: f64, dt: f64) -> Self {
        Self {
            model,
            params,
            airspeed,
            dt,
            method: Method::Zoh,
            signs: RateSigns::default(),
            noise: NoiseSource::new(0, GUST_STREAM),
            constant: VonKarmanConstant::Spec,
        }
    }
    /// Sets the method.
    pub fn method(mut self, m: Method) -> Self {
        self.method = m;
        self
    }
    /// Sets the rate sign pair.
    pub fn signs(mut self, s: RateSigns) -> Self {
        self.signs = s;
        self
    }
    /// Sets the seed (the source's identity is kept).
    pub fn seed(mut self, seed: u64) -> Self {
        self.noise = self.noise.with_seed(seed);
        self
    }
    /// Sets the noise source: the seed and the identity (a scenario source's name, or a
    /// command's tag); two configurations of different identities draw unrelated noise.
    pub fn noise(mut self, noise: NoiseSource) -> Self {
        self.noise = noise;
        self
    }
    /// Sets the von Karman constant for the spectral methods.
    pub fn constant(mut self, c: VonKarmanConstant) -> Self {
        self.constant = c;
        self
    }

    /// Validates: airspeed and dt finite and > 0, the method applicable to the model, a
    /// recursive step stable (`V T / L < 2` and the rate-filter ratios), sinusoid options.
    pub fn check(&self) -> Result<ValidGustConfig> {
        positive("airspeed", self.airspeed)?;
        positive("dt", self.dt)?;
        if let Some(m) = self.method.state_space() {
            // builds (and so validates) the channels once
            let ch =
                discrete_channels(self.model, &self.params, self.airspeed, self.dt, self.signs, m)?;
            for c in &ch {
                c.stationary_covariance()?;
            }
            return Ok(ValidGustConfig { cfg: *self, channels: Some(ch) });
        }
        if let Method::Sinusoids(o) = self.method {
            self.sinusoid_bank(&o, &mut self.rngs(0))?;
        }
        Ok(ValidGustConfig { cfg: *self, channels: None })
    }

    fn sinusoid_bank(&self, opts: &SinusoidOptions, rngs: &mut [Pcg64; 4]) -> Result<SinusoidBank> {
        SinusoidBank::new(&self.spectra(), self.airspeed, self.dt, self.signs, opts, rngs)
    }

    fn fft_record(&self, n: usize, realization: u64) -> Result<(Vec<[f64; 6]>, [f64; 6])> {
        fft::synthesize(
            &self.spectra(),
            self.airspeed,
            self.dt,
            self.signs,
            n,
            &mut self.rngs(realization),
        )
    }

    fn spectra(&self) -> Spectra {
        Spectra::new(self.model, self.params).with_constant(self.constant)
    }

    fn rngs(&self, realization: u64) -> [Pcg64; 4] {
        [0, 1, 2, 3].map(|c| self.noise.channel(realization, c))
    }
}

/// A validated configuration: makes generators, records and ensembles.
#[derive(Debug, Clone)]
pub struct ValidGustConfig {
    cfg: GustConfig,
    channels: Option<[DiscreteChannel; 4]>,
}

/// A record of gust samples `[u, v, w, p, q, r]` at `k dt`.
#[derive(Debug, Clone, PartialEq)]
pub struct GustSeries {
    /// Time step, s.
    pub dt: f64,
    /// Samples, time-major.
    pub samples: Vec<[f64; 6]>,
}

impl GustSeries {
    /// The record as [`Signals`]: channels `u v w p q r`, the velocities in `units` per
    /// second, the rates in rad/s.
    pub fn signals(&self, units: turb_spectra::LengthUnit) -> Result<Signals> {
        let speed = format!("{}/s", units.symbol());
        let names = ["u", "v", "w", "p", "q", "r"].map(String::from).to_vec();
        let mut unit_names = vec![speed; 3];
        unit_names.extend(["rad/s"; 3].map(String::from));
        Ok(Signals::from_frames(self.dt, names, unit_names, &self.samples)
            .map_err(turb_lti_sim::LtiError::from)?)
    }

    /// One component's history (index in `u v w p q r` order).
    pub fn component(&self, i: usize) -> Vec<f64> {
        self.samples.iter().map(|s| s[i]).collect()
    }
    /// Sample times `k dt`, s.
    pub fn time(&self) -> Vec<f64> {
        (0..self.samples.len()).map(|k| k as f64 * self.dt).collect()
    }
}

impl ValidGustConfig {
    /// The configuration.
    pub fn config(&self) -> &GustConfig {
        &self.cfg
    }

    /// A streaming generator for realization `realization` (0 for a single run). The FFT
    /// method has none (it is block-only): an error.
    pub fn generator(&self, realization: u64) -> Result<GustGenerator> {
        let mut rngs = self.cfg.rngs(realization);
        let kind = match (&self.channels, self.cfg.method) {
            (Some(ch), _) => {
                let mut ch = ch.clone();
                for (c, rng) in ch.iter_mut().zip(rngs.iter_mut()) {
                    let l = c.stationary_factor()?;
                    let n = c.n_states();
                    let eta: Vec<f64> = (0..n).map(|_| rng.sample(StandardNormal)).collect();
                    let x0: Vec<f64> =
                        (0..n).map(|i| (0..n).map(|j| l[(i, j)] * eta[j]).sum()).collect();
                    c.set_state(&x0);
                }
                Kind::StateSpace(Box::new(ch))
            }
            (None, Method::Sinusoids(o)) => {
                Kind::Sinusoids(Box::new(self.cfg.sinusoid_bank(&o, &mut rngs)?))
            }
            _ => {
                return Err(FilterError::NotApplicable(
                    "the fft method makes whole records only: use generate(), not a streaming generator".into(),
                ));
            }
        };
        Ok(GustGenerator { cfg: self.cfg, kind, rngs })
    }

    /// A record of `n_steps` samples of realization `realization`.
    pub fn generate(&self, n_steps: usize, realization: u64) -> Result<GustSeries> {
        if self.cfg.method == Method::Fft {
            let (samples, _) = self.cfg.fft_record(n_steps, realization)?;
            return Ok(GustSeries { dt: self.cfg.dt, samples });
        }
        let mut g = self.generator(realization)?;
        let mut samples = crate::error::filled(n_steps, [0.0; 6], "gust record (n_steps)")?;
        g.fill(&mut samples);
        Ok(GustSeries { dt: self.cfg.dt, samples })
    }

    /// [`ValidGustConfig::generate`] as [`Signals`]: channels `u v w p q r` in the unit of the
    /// turbulence parameters (`ft/s` or `m/s`) and `rad/s`.
    pub fn record(&self, n_steps: usize, realization: u64) -> Result<Signals> {
        self.generate(n_steps, realization)?.signals(self.cfg.params.units())
    }

    /// `realizations` independent records (realizations `0..realizations`), in parallel
    /// with rayon; the result is identical for any number of threads.
    pub fn ensemble(&self, n_steps: usize, realizations: usize) -> Result<Vec<GustSeries>> {
        (0..realizations as u64).into_par_iter().map(|r| self.generate(n_steps, r)).collect()
    }

    /// Predicted variance of each output `[u, v, w, p, q, r]` for this method: the discrete
    /// Lyapunov solution of the recursion (state-space methods), the realization-0 sum of
    /// line powers (sinusoids), or the grid sum for an `n_steps` record (fft; an error for
    /// `n_steps < 2`, where it would be an empty sum).
    pub fn predicted_variance(&self, n_steps: usize) -> Result<[f64; 6]> {
        let mut out = [0.0; 6];
        match (&self.channels, self.cfg.method) {
            (Some(ch), _) => {
                for (c, nc) in ch.iter().zip(NoiseChannel::ALL) {
                    for (v, &i) in c.predicted_variance()?.iter().zip(nc.outputs()) {
                        out[i] = *v;
                    }
                }
            }
            (None, Method::Sinusoids(o)) => {
                out = self.cfg.sinusoid_bank(&o, &mut self.cfg.rngs(0))?.predicted_variance();
            }
            _ if n_steps < 2 => {
                return Err(FilterError::InvalidParameter(turb_names::InvalidParameter::new(
                    "n_steps",
                    ">= 2 for the fft method (its variance is that of an n_steps record)",
                    n_steps as f64,
                )));
            }
            _ => out = self.cfg.fft_record(n_steps, 0)?.1,
        }
        Ok(out)
    }

    /// Variance of the continuous forming filters (the state-space methods' target): equal
    /// to sigma^2 for Dryden u, v, w; about 96-97 % of it for the von Karman rational
    /// approximations.
    pub fn filter_variance(&self) -> Result<[f64; 6]> {
        let sys =
            channel_systems(self.cfg.model, &self.cfg.params, self.cfg.airspeed, self.cfg.signs)?;
        let mut out = [0.0; 6];
        for (s, nc) in sys.iter().zip(NoiseChannel::ALL) {
            for (v, &i) in continuous_output_variance(s)?.iter().zip(nc.outputs()) {
                out[i] = *v;
            }
        }
        Ok(out)
    }
}

/// Steps per block in [`GustGenerator::fill`].
pub const BLOCK: usize = 256;

#[derive(Debug, Clone)]
enum Kind {
    StateSpace(Box<[DiscreteChannel; 4]>),
    Sinusoids(Box<SinusoidBank>),
}

/// A streaming gust generator: one sample per [`GustGenerator::step`], no allocation.
#[derive(Debug, Clone)]
pub struct GustGenerator {
    cfg: GustConfig,
    kind: Kind,
    rngs: [Pcg64; 4],
}

impl GustGenerator {
    /// The four channels (state set to the start of the realization) and their noise
    /// streams, for a state-space method; `None` for sinusoids.
    pub(crate) fn into_channels(self) -> Option<(Box<[DiscreteChannel; 4]>, [Pcg64; 4])> {
        match self.kind {
            Kind::StateSpace(ch) => Some((ch, self.rngs)),
            Kind::Sinusoids(_) => None,
        }
    }

    /// The next sample `[u, v, w, p, q, r]`.
    #[inline]
    pub fn step(&mut self) -> [f64; 6] {
        let mut out = [0.0; 6];
        match &mut self.kind {
            Kind::StateSpace(ch) => {
                for ((c, rng), nc) in ch.iter_mut().zip(self.rngs.iter_mut()).zip(NoiseChannel::ALL)
                {
                    let mut eta = [0.0; MAX_STATES];
                    for e in eta.iter_mut().take(c.noise_dim()) {
                        *e = rng.sample(StandardNormal);
                    }
                    let mut y = [0.0; 2];
                    c.step(&eta, &mut y);
                    for (k, &i) in nc.outputs().iter().enumerate() {
                        out[i] = y[k];
                    }
                }
            }
            Kind::Sinusoids(b) => b.step(&mut out),
        }
        out
    }

    /// Fills `out` with consecutive samples (the same numbers as repeated `step`).
    ///
    /// State-space methods work in blocks of [`BLOCK`] steps: each channel's normals for the
    /// block are drawn first, then its recursion runs over the block. Channels have their
    /// own streams, so the numbers equal those of `step`; the gain is a tight RNG loop and a
    /// tight filter loop instead of one interleaved with the other.
    pub fn fill(&mut self, out: &mut [[f64; 6]]) {
        let Kind::StateSpace(ch) = &mut self.kind else {
            for o in out.iter_mut() {
                *o = self.step();
            }
            return;
        };
        let mut eta = [0.0; BLOCK * MAX_STATES];
        for block in out.chunks_mut(BLOCK) {
            for ((c, rng), nc) in ch.iter_mut().zip(self.rngs.iter_mut()).zip(NoiseChannel::ALL) {
                let len = block.len() * c.noise_dim();
                for e in eta[..len].iter_mut() {
                    *e = rng.sample(StandardNormal);
                }
                c.run_block(&eta[..len], block, nc.outputs());
            }
        }
    }

    /// The configuration the generator runs at now (its parameters and airspeed follow
    /// [`GustGenerator::set_conditions`]).
    pub fn config(&self) -> &GustConfig {
        &self.cfg
    }

    /// Moves the generator to turbulence `params` and `airspeed` (length/s) from the next
    /// step on, keeping the process stationary (state-space methods): the channels are
    /// re-discretized and each takes over its state in normalized form
    /// ([`DiscreteChannel::carry_state_from`]: `x = L_new L_old^-1 x_old`, `P = L L'` the
    /// stationary covariances). So an intensity change acts at once (the output is scaled
    /// on the next sample), a length or airspeed change changes the time scale only, and
    /// the variance is the new parameters' at every step. The same parameters and airspeed
    /// as now change nothing (not a bit). The noise streams go on as before. Errors: the
    /// spectral methods, parameters in another unit, or a step that the new parameters make
    /// unstable (recursive `V T / L >= 2`).
    pub fn set_conditions(&mut self, params: TurbulenceParams, airspeed: f64) -> Result<()> {
        positive("airspeed", airspeed)?;
        if params == self.cfg.params && airspeed == self.cfg.airspeed {
            return Ok(());
        }
        let Kind::StateSpace(ch) = &mut self.kind else {
            return Err(FilterError::NotApplicable(
                "changing conditions needs a state-space method (zoh, tustin, recursive, exact)"
                    .into(),
            ));
        };
        if params.units() != self.cfg.params.units() {
            return Err(FilterError::NotApplicable(format!(
                "new conditions in {} while the generator runs in {}",
                params.units().symbol(),
                self.cfg.params.units().symbol()
            )));
        }
        let m = self.cfg.method.state_space().expect("state-space kind");
        let mut new =
            discrete_channels(self.cfg.model, &params, airspeed, self.cfg.dt, self.cfg.signs, m)?;
        for (n, o) in new.iter_mut().zip(ch.iter()) {
            n.carry_state_from(o)?;
        }
        **ch = new;
        self.cfg.params = params;
        self.cfg.airspeed = airspeed;
        Ok(())
    }

    /// Changes the airspeed (length/s) from the next step on, for the state-space methods.
    ///
    /// The channels are re-discretized at the new V (a few small matrix exponentials, some
    /// microseconds: fine once per step of a 100 Hz loop, wasteful at 10 MHz) and the filter
    /// states are kept. That is an approximation: the forming-filter states are tied to the
    /// old coefficients, so right after a change the output is not exactly the stationary
    /// process at the new V (it relaxes to it within a few filter time constants); use
    /// [`GustGenerator::set_conditions`] for a change that stays stationary. The spectral
    /// methods are defined at one airspeed and return an error.
    pub fn set_airspeed(&mut self, airspeed: f64) -> Result<()> {
        positive("airspeed", airspeed)?;
        let Kind::StateSpace(ch) = &mut self.kind else {
            return Err(FilterError::NotApplicable(
                "airspeed changes need a state-space method (zoh, tustin, recursive, exact)".into(),
            ));
        };
        let m = self.cfg.method.state_space().expect("state-space kind");
        let mut new = discrete_channels(
            self.cfg.model,
            &self.cfg.params,
            airspeed,
            self.cfg.dt,
            self.cfg.signs,
            m,
        )?;
        for (n, o) in new.iter_mut().zip(ch.iter()) {
            n.set_state(o.state());
        }
        **ch = new;
        self.cfg.airspeed = airspeed;
        Ok(())
    }
}
