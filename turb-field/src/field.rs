//! The field's options, checked once ([`FieldOptions::check`] into [`ValidField`]), and its
//! records: streamed ([`FieldStream`], memory of two blocks) or whole ([`ValidField::record`]).

use crate::cross::{CoherenceModel, CrossSpectra, Layout};
use crate::error::{Result, filled};
use crate::isotropic::Isotropic;
use crate::points::{Point, Points};
use crate::synthesis::{BinFactors, Diagnostics, blocks, default_block, factor_bytes, factors};
use rand_pcg::Pcg64;
use turb_lti_sim::{NoiseOptions, NoiseSource};
use turb_names::{InvalidParameter, Params, positive};
use turb_output::RecordOptions;
use turb_output::number::number;
use turb_spectra::{Specification, TurbulenceOptions, ValidTurbulence};

/// The largest factor cache a stream keeps (bytes): below it the factors of every
/// frequency are computed once and every block after the first only applies them.
pub const FACTOR_CACHE_BYTES: f64 = 256.0 * 1024.0 * 1024.0;

/// The longest block, samples (2^40): a default block longer than that means a correlation
/// time no record can resolve, and is refused.
const MAX_BLOCK: usize = 1 << 40;

/// The noise stream tag of `turb field`.
pub const FIELD_STREAM: &str = "field";

/// How the field is made, apart from the turbulence, the points and the time grid.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct FieldSettings {
    /// Spatial coherence: isotropic (exact, from the model's spectral tensor), iec
    /// (IEC 61400-1 ed. 3) or davenport
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value = "isotropic"))]
    pub coherence: CoherenceModel,
    /// Decay C of the Davenport coherence exp(-C f r / V)
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 7.0, allow_hyphen_values = true))]
    pub decay: f64,
    /// Block length of the synthesis, s; the record is then the overlap-add of such blocks
    /// [default: one block when the record and 8 correlation times (a_max + x extent) / V
    /// fit 32 of them, else blocks of 32 correlation times; powers of two of samples]
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub block: Option<f64>,
}

impl Default for FieldSettings {
    /// Isotropic coherence, Davenport decay 7, the default block.
    fn default() -> Self {
        Self { coherence: CoherenceModel::Isotropic, decay: 7.0, block: None }
    }
}

/// Everything that defines a field record but its points (`turb field`; Python's
/// `turb.field`): the turbulence, the time grid, the noise, the settings.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct FieldOptions {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub turbulence: TurbulenceOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub record: RecordOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub noise: NoiseOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub settings: FieldSettings,
}

impl FieldOptions {
    /// Checks the options with `points` (body axes, the turbulence's length unit): the
    /// turbulence, the samples, the points, the settings and the block.
    pub fn check(&self, points: Vec<Point>) -> Result<ValidField> {
        let turbulence = self.turbulence.check()?;
        let samples = self.record.samples()?;
        let noise = self.noise.source(FIELD_STREAM);
        ValidField::new(
            turbulence,
            Points::new(points)?,
            (self.record.dt, samples),
            noise,
            &self.settings,
        )
    }
}

/// A checked field: the cross-spectral model, the grid, the noise and the block length.
#[derive(Debug, Clone)]
pub struct ValidField {
    points: Points,
    spectra: CrossSpectra,
    dt: f64,
    samples: usize,
    block: usize,
    /// The record is one block's first samples (it fits with a margin), not a stream.
    whole: bool,
    noise: NoiseSource,
}

impl ValidField {
    /// The field of `turbulence` at `points`, `samples` samples at `dt` s, drawing `noise`.
    /// The airspeed must be > 0 (a frozen field needs motion through the air), the decay
    /// positive, the block (s) positive and at least 8 steps. Without a block, a record that fits in
    /// the default block with a margin of 8 correlation times is made whole from one block
    /// ([`ValidField::is_whole`]); otherwise, and always with a block given, it is the
    /// overlap-add stream.
    pub fn new(
        turbulence: ValidTurbulence,
        points: Points,
        (dt, samples): (f64, usize),
        noise: NoiseSource,
        settings: &FieldSettings,
    ) -> Result<Self> {
        let airspeed = positive("airspeed", turbulence.airspeed)?;
        positive("dt", dt)?;
        positive("decay", settings.decay)?;
        let p = turbulence.params.to_spec(Specification::MilF8785C);
        let (sigma, length) = (p.sigma(), p.length());
        let components = [0, 1, 2].map(|i| Isotropic::new(turbulence.model, sigma[i], length[i]));
        let a_max = components.iter().map(Isotropic::a).fold(0.0, f64::max);
        let correlation_s = (a_max + points.longitudinal_extent()) / airspeed;
        let (block, whole) = match settings.block {
            None => {
                let (block, whole) = Self::default_grid(correlation_s, dt, samples);
                if block > MAX_BLOCK {
                    let name = "block (default: 32 correlation times (a_max + x extent) / V)";
                    let need = format!("at most 2^40 steps of dt {} s", number(dt));
                    return Err(InvalidParameter::new(name, need, block).into());
                }
                (block, whole)
            }
            Some(b) => {
                let steps = positive("block", b)? / dt;
                if !(8.0..=MAX_BLOCK as f64).contains(&steps) {
                    let need = format!("between 8 steps and 2^40 steps of dt {} s", number(dt));
                    return Err(InvalidParameter::new("block", need, number(b)).into());
                }
                ((steps.round() as usize).next_power_of_two(), false)
            }
        };
        let offsets = points.as_slice().iter().map(|p| p.offset).collect();
        let spectra =
            CrossSpectra::new(offsets, components, (settings.coherence, settings.decay), airspeed);
        Ok(Self { points, spectra, dt, samples, block, whole, noise })
    }

    /// The block and whether the record is made whole from it: a record that fits in the
    /// default block ([`default_block`]) with a margin of 8 correlation times is the first
    /// samples of one block of the power of two at least that long (no cross-fade; the wrap
    /// adds `R(T_b - tau)`, `T_b - tau` at least 8 correlation times); a longer one is the
    /// overlap-add stream of default blocks.
    fn default_grid(correlation_s: f64, dt: f64, samples: usize) -> (usize, bool) {
        let default = default_block(correlation_s, dt);
        let margin = (8.0 * correlation_s / dt).ceil();
        let want = samples as f64 + margin;
        if want <= default as f64 {
            ((want as usize).next_power_of_two().max(64), true)
        } else {
            (default, false)
        }
    }

    /// Whether the record is one block's first samples (see [`ValidField::new`]'s grid)
    /// rather than the overlap-add stream.
    pub fn is_whole(&self) -> bool {
        self.whole
    }

    /// The points.
    pub fn points(&self) -> &Points {
        &self.points
    }
    /// The cross-spectral model.
    pub fn spectra(&self) -> &CrossSpectra {
        &self.spectra
    }
    /// The record's samples, `round(duration / dt) + 1`.
    pub fn samples(&self) -> usize {
        self.samples
    }
    /// The time step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }
    /// The block length `n_b`, samples (a power of two).
    pub fn block(&self) -> usize {
        self.block
    }
    /// Channels `3N`.
    pub fn channels(&self) -> usize {
        self.spectra.channels()
    }

    /// The covariance the synthesis gives channels `p = 3 a + i` and `q = 3 b + j` at lag
    /// `lag_s` (s), `E x_p(t) x_q(t + lag)`, of a block before the cross-fade: the Riemann
    /// sum `dw [S_pq(0) + 2 sum_k Re (S_pq(w_k) e^{i w_k lag})]` over the block's grid below
    /// the Nyquist frequency (synthesis module docs), (length/s)^2. At lag 0 every sample of
    /// the stream has it exactly.
    pub fn covariance(&self, p: usize, q: usize, lag_s: f64) -> f64 {
        let dw = 2.0 * std::f64::consts::PI / (self.block as f64 * self.dt);
        let (a, b) = ((p / 3, p % 3), (q / 3, q % 3));
        let mut sum = self.spectra.spectrum(a, b, 0.0).re;
        for k in 1..self.block / 2 {
            let w = k as f64 * dw;
            let s =
                self.spectra.spectrum(a, b, w) * num_complex::Complex::from_polar(1.0, w * lag_s);
            sum += 2.0 * s.re;
        }
        sum * dw
    }

    /// Whether a stream keeps the factors of every frequency: a stream of more than one
    /// block whose factors take at most [`FACTOR_CACHE_BYTES`].
    pub fn caches_factors(&self) -> bool {
        !self.whole && factor_bytes(&self.spectra, self.block) <= FACTOR_CACHE_BYTES
    }

    /// Bytes a stream of one lane holds: two blocks and the one being made (8 B per sample and
    /// channel), its noise and coefficients (8 B per sample and channel), the FFT scratch,
    /// per thread a frequency's matrices and factors (16 B per entry, twice), and the factor
    /// cache where kept.
    pub fn stream_bytes(&self) -> f64 {
        let (c, n) = (self.channels() as f64, self.block as f64);
        let entries: f64 = match self.spectra.layout() {
            Layout::Tensor => c * c,
            Layout::PerComponent => c * c / 3.0,
        };
        let threads = rayon::current_num_threads() as f64;
        let cache =
            if self.caches_factors() { factor_bytes(&self.spectra, self.block) } else { 0.0 };
        c * n * (3.0 * 8.0 + 8.0) + n * 24.0 + threads * entries * 32.0 + cache
    }

    /// The stream of realization `realization` (0 for a single run): channel `c` draws the
    /// noise source's channel `c` of that realization.
    pub fn stream(&self, realization: u64) -> Result<FieldStream<'_>> {
        self.streams(realization, 1)
    }

    /// Realizations `first .. first + lanes` streamed together: each frequency's factor is
    /// computed once for all of them, and lane `k` is realization `first + k` whatever the
    /// batch.
    pub fn streams(&self, first: u64, lanes: usize) -> Result<FieldStream<'_>> {
        let c = self.channels() as u64;
        let rngs: Vec<Vec<Pcg64>> = (0..lanes as u64)
            .map(|r| (0..c).map(|ch| self.noise.channel(first + r, ch)).collect())
            .collect();
        FieldStream::new(self, rngs)
    }

    /// The whole record of realization `realization`: `samples x points x 3` values
    /// (row-major, u v w per point, the turbulence's length unit per s).
    pub fn record(&self, realization: u64) -> Result<FieldRecord> {
        let mut stream = self.stream(realization)?;
        let mut values =
            filled(self.samples * self.channels(), 0.0, "field record (samples x channels)")?;
        stream.fill(&mut values)?;
        Ok(FieldRecord {
            dt: self.dt,
            points: self.points.len(),
            values,
            diagnostics: stream.diagnostics(),
        })
    }
}

/// A whole field record.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldRecord {
    /// Time step, s.
    pub dt: f64,
    /// Points.
    pub points: usize,
    /// `samples x points x 3` (row-major): `values[(k points + a) 3 + i]` is component `i` at
    /// point `a`, sample `k`.
    pub values: Vec<f64>,
    /// What the factorizations met.
    pub diagnostics: Diagnostics,
}

impl FieldRecord {
    /// Samples.
    pub fn len(&self) -> usize {
        self.values.len() / (3 * self.points)
    }
    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
    /// Component `i` at point `a` over time.
    pub fn channel(&self, a: usize, i: usize) -> Vec<f64> {
        self.values.iter().skip(3 * a + i).step_by(3 * self.points).copied().collect()
    }
}

/// Realizations of a field in frames (synthesis module docs): the overlap-add of
/// independent blocks, two blocks in memory, or a record made whole from one block.
pub struct FieldStream<'a> {
    field: &'a ValidField,
    rngs: Vec<Vec<Pcg64>>,
    /// Per lane, the block whose second half is being faded out and the next one.
    current: Vec<Vec<f64>>,
    next: Vec<Vec<f64>>,
    /// Position in the overlap, `0 .. n_b / 2`.
    pos: usize,
    diagnostics: Diagnostics,
    /// The factors of every bin, where they fit [`FACTOR_CACHE_BYTES`].
    cache: Option<Vec<BinFactors>>,
}

impl<'a> FieldStream<'a> {
    fn new(field: &'a ValidField, mut rngs: Vec<Vec<Pcg64>>) -> Result<Self> {
        let grid = (field.block, field.dt);
        let cache =
            if field.caches_factors() { Some(factors(&field.spectra, grid)?) } else { None };
        let (current, diagnostics) = blocks(&field.spectra, grid, &mut rngs, cache.as_deref())?;
        let next = if field.whole {
            Vec::new()
        } else {
            blocks(&field.spectra, grid, &mut rngs, cache.as_deref())?.0
        };
        Ok(Self { field, rngs, current, next, pos: 0, diagnostics, cache })
    }

    /// What the factorizations have met so far.
    pub fn diagnostics(&self) -> Diagnostics {
        self.diagnostics
    }

    /// Fills `out` with the next frames of lane 0: `out.len() / channels` samples, each the
    /// `3N` channels (u v w per point). `out.len()` must be a multiple of the channels.
    pub fn fill(&mut self, out: &mut [f64]) -> Result<()> {
        self.fill_lanes(&mut [out])
    }

    /// Fills each `outs[k]` (equal lengths, multiples of the channels) with lane `k`'s next
    /// frames.
    pub fn fill_lanes(&mut self, outs: &mut [&mut [f64]]) -> Result<()> {
        let c = self.field.channels();
        let n_b = self.field.block;
        let hop = n_b / 2;
        let frames = outs.first().map_or(0, |o| o.len() / c);
        if outs.len() != self.rngs.len() || outs.iter().any(|o| o.len() != frames * c) {
            let got = format!(
                "{} buffers of lengths {:?}",
                outs.len(),
                outs.iter().map(|o| o.len()).collect::<Vec<_>>()
            );
            let need = format!("{} buffers of one length, a multiple of {c}", self.rngs.len());
            return Err(InvalidParameter::new("outs", need, got).into());
        }
        if self.field.whole {
            return self.fill_whole(outs, frames);
        }
        for m in 0..frames {
            if self.pos == hop {
                self.advance()?;
            }
            let p = self.pos;
            let theta = std::f64::consts::PI * p as f64 / n_b as f64;
            let (fade_out, fade_in) = (theta.cos(), theta.sin());
            for ((out, cur), nxt) in outs.iter_mut().zip(&self.current).zip(&self.next) {
                for ch in 0..c {
                    out[m * c + ch] =
                        fade_out * cur[ch * n_b + hop + p] + fade_in * nxt[ch * n_b + p];
                }
            }
            self.pos += 1;
        }
        Ok(())
    }

    /// A record made whole: the block's samples in order, at most the record's.
    fn fill_whole(&mut self, outs: &mut [&mut [f64]], frames: usize) -> Result<()> {
        let (c, n_b) = (self.field.channels(), self.field.block);
        if self.pos + frames > self.field.samples {
            let need = format!(
                "at most the record's {} samples (made whole from one block)",
                self.field.samples
            );
            return Err(InvalidParameter::new("frames", need, self.pos + frames).into());
        }
        for (out, cur) in outs.iter_mut().zip(&self.current) {
            for m in 0..frames {
                for ch in 0..c {
                    out[m * c + ch] = cur[ch * n_b + self.pos + m];
                }
            }
        }
        self.pos += frames;
        Ok(())
    }

    fn advance(&mut self) -> Result<()> {
        let grid = (self.field.block, self.field.dt);
        let (fresh, _) = blocks(&self.field.spectra, grid, &mut self.rngs, self.cache.as_deref())?;
        self.current = std::mem::replace(&mut self.next, fresh);
        self.pos = 0;
        Ok(())
    }
}
