//! The ensemble configuration: builder, [`EnsembleConfig::check`], [`ValidEnsemble`].

use crate::error::{Result, invalid};
use turb_analysis::{ValidWelch, WelchAccumulator, WelchParams};
use turb_filters::{Method, ValidGustConfig};
use turb_lti_sim::StateSpace;

/// Default lanes per batch: wide enough for the vector units and the two-stream normal
/// draws, small enough that a batch's working set stays in the first-level caches.
pub const DEFAULT_LANES: usize = 64;
/// Largest number of realizations (2^32).
pub const MAX_REALIZATIONS: usize = 1 << 32;

/// An ensemble of gust realizations, optionally driving a discrete linear system (a
/// vehicle's gust response), reduced to statistics as it runs. Validate with
/// [`EnsembleConfig::check`].
#[derive(Debug, Clone)]
pub struct EnsembleConfig {
    pub(crate) gusts: ValidGustConfig,
    pub(crate) system: Option<StateSpace>,
    pub(crate) n_steps: usize,
    pub(crate) realizations: usize,
    pub(crate) first_realization: u64,
    pub(crate) discard_steps: usize,
    lanes: usize,
    welch: Option<WelchParams>,
    pub(crate) threads: Option<usize>,
}

impl EnsembleConfig {
    /// `realizations` records of `n_steps` steps of the gusts of `gusts` (realizations
    /// `0..realizations`, the numbers of [`ValidGustConfig::generate`]).
    pub fn new(gusts: ValidGustConfig, n_steps: usize, realizations: usize) -> Self {
        Self {
            gusts,
            system: None,
            n_steps,
            realizations,
            first_realization: 0,
            discard_steps: 0,
            lanes: DEFAULT_LANES,
            welch: None,
            threads: None,
        }
    }
    /// Drives the discrete system `sys` (six inputs fed `u v w p q r` in that order, sample
    /// time the gusts' dt, state zero at the start) and takes the statistics of its outputs
    /// instead of the gusts'. A named system's inputs must be the gusts with their units
    /// (a vehicle in ft/s refuses gusts in m/s).
    pub fn system(mut self, sys: StateSpace) -> Self {
        self.system = Some(sys);
        self
    }
    /// Numbers the realizations from `first` (default 0).
    pub fn first_realization(mut self, first: u64) -> Self {
        self.first_realization = first;
        self
    }
    /// Leaves the first `n` steps out of every statistic (a warm-up for a system started
    /// at rest; the gusts themselves start stationary). Default 0.
    pub fn discard_steps(mut self, n: usize) -> Self {
        self.discard_steps = n;
        self
    }
    /// Realizations stepped together per batch (default [`DEFAULT_LANES`]). The results do
    /// not depend on it, only the speed.
    pub fn lanes(mut self, lanes: usize) -> Self {
        self.lanes = lanes;
        self
    }
    /// Also averages Welch PSDs over the realizations (mean average; `fs_hz` must be `1/dt`).
    pub fn welch(mut self, params: WelchParams) -> Self {
        self.welch = Some(params);
        self
    }
    /// Runs on at most `n` threads (default: rayon's global pool). The results do not
    /// depend on it, only the speed.
    pub fn threads(mut self, n: usize) -> Self {
        self.threads = Some(n);
        self
    }

    /// Validates every parameter against the others; the run then cannot fail except on
    /// memory or a non-finite simulated output.
    pub fn check(&self) -> Result<ValidEnsemble> {
        if !(2..=MAX_REALIZATIONS).contains(&self.realizations) {
            return Err(invalid(
                "realizations",
                ">= 2 (a standard error needs two) and <= 2^32",
                self.realizations,
            ));
        }
        if self.first_realization.checked_add(self.realizations as u64).is_none() {
            return Err(invalid(
                "first_realization",
                "such that every realization number fits in 64 bits",
                self.first_realization,
            ));
        }
        let used = self.n_steps.saturating_sub(self.discard_steps);
        if used < 2 {
            return Err(invalid("n_steps", "at least discard_steps + 2", self.n_steps));
        }
        if self.threads == Some(0) {
            return Err(invalid("threads", ">= 1", 0));
        }
        if !(1..=turb_filters::batch::MAX_LANES).contains(&self.lanes) {
            return Err(invalid("lanes", "between 1 and 2^20", self.lanes));
        }
        let lanes = self.lanes.min(self.realizations);
        if matches!(self.gusts.config().method, Method::Sinusoids(_) | Method::Fft) {
            self.gusts.batch(0, 1)?; // the batch's own error, naming the method
        }
        let dt = self.gusts.config().dt;
        let channels = self.channel_names(dt)?;
        let welch = self.welch.as_ref().map(|p| check_welch(p, dt, used)).transpose()?;
        Ok(ValidEnsemble { cfg: self.clone(), lanes, used, channels, welch })
    }

    /// The gust channels `(name, unit)`: `u v w` in the parameters' length unit per second,
    /// `p q r` in rad/s.
    fn gust_channels(&self) -> Vec<(String, String)> {
        let speed = format!("{}/s", self.gusts.config().params.units().symbol());
        ["u", "v", "w", "p", "q", "r"]
            .iter()
            .enumerate()
            .map(|(i, n)| (n.to_string(), if i < 3 { speed.clone() } else { "rad/s".into() }))
            .collect()
    }

    fn channel_names(&self, dt: f64) -> Result<Vec<(String, String)>> {
        let Some(sys) = &self.system else {
            return Ok(self.gust_channels());
        };
        match sys.dt() {
            Some(t) if (t - dt).abs() <= 1e-12 * dt => {}
            other => {
                return Err(invalid(
                    "system dt (s)",
                    &format!("the gusts' dt {dt} s (a discrete system)"),
                    format!("{other:?}"),
                ));
            }
        }
        if sys.n_inputs() != 6 {
            return Err(invalid("system inputs", "6 (the gusts u v w p q r)", sys.n_inputs()));
        }
        let gusts = self.gust_channels();
        if let Some(n) = sys.names()
            && n.inputs != gusts
        {
            let want = format!("the gusts {gusts:?} (names and units)");
            return Err(invalid("system inputs", &want, format!("{:?}", n.inputs)));
        }
        Ok(match sys.names() {
            Some(n) => n.outputs.clone(),
            None => (0..sys.n_outputs()).map(|i| (format!("y{i}"), String::new())).collect(),
        })
    }
}

/// Most gust steps generated per block inside a batch.
const BLOCK_STEPS: usize = 256;
/// Lane-steps per gust block: wide batches take fewer steps per block, so that the block
/// (6 values per lane-step) stays in the second-level cache beside the states.
const BLOCK_LANE_STEPS: usize = 8192;

/// Steps per gust block for `lanes` lanes: `8192 / lanes`, between 1 and [`BLOCK_STEPS`].
pub(crate) fn block_steps(lanes: usize) -> usize {
    (BLOCK_LANE_STEPS / lanes).clamp(1, BLOCK_STEPS)
}

fn check_welch(p: &WelchParams, dt: f64, used: usize) -> Result<ValidWelch> {
    if (p.fs_hz * dt - 1.0).abs() > 1e-9 {
        return Err(invalid("welch fs_hz", &format!("1 / dt = {} Hz", 1.0 / dt), p.fs_hz));
    }
    let w = p.check(used)?;
    w.accumulator(1)?; // refuses the median average
    Ok(w)
}

/// A checked ensemble: [`ValidEnsemble::run`] (or [`crate::ensemble_statistics`]) makes the
/// statistics.
#[derive(Debug, Clone)]
pub struct ValidEnsemble {
    pub(crate) cfg: EnsembleConfig,
    /// Lanes per batch (at most the number of realizations).
    pub(crate) lanes: usize,
    /// Steps per record that enter the statistics.
    pub(crate) used: usize,
    pub(crate) channels: Vec<(String, String)>,
    pub(crate) welch: Option<ValidWelch>,
}

impl ValidEnsemble {
    /// Output channels `(name, unit)`.
    pub fn channels(&self) -> &[(String, String)] {
        &self.channels
    }
    /// Number of realizations.
    pub fn realizations(&self) -> usize {
        self.cfg.realizations
    }
    /// Memory the run holds at its peak, bytes (an estimate from the buffer sizes): each
    /// batch in flight (gust block, states, Welch buffers) and the per-realization results.
    pub fn memory_bytes(&self) -> u128 {
        let p = self.channels.len() as u128;
        let lanes = self.lanes as u128;
        let n = self.cfg.system.as_ref().map_or(0, |s| s.n_states()) as u128;
        let welch =
            self.welch.as_ref().map_or(0, |w| WelchAccumulator::memory_bytes(w, self.lanes));
        let batch =
            8 * lanes * (6 * block_steps(self.lanes) as u128 + 4 * (n + 6 + p) + 2 * p) + p * welch;
        let threads = self.cfg.threads.unwrap_or_else(rayon::current_num_threads) as u128;
        let bins = self.welch.as_ref().map_or(0, |w| w.nfft() / 2 + 1) as u128;
        batch * threads + 8 * self.cfg.realizations as u128 * p * (2 + bins)
    }
}
