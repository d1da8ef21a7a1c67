//! CETI control histories: each channel's transfer function driven by its own seeded
//! white noise, discretized so that the statistics do not depend on the step.
//!
//! Noise conventions:
//! - [`NoiseConvention::UnitIntensity`] (default): continuous white noise of intensity 1
//!   (autocorrelation `delta(tau)`, two-sided PSD 1), realized covariance-exactly (Van Loan):
//!   the sampled history has the continuous process's covariance at any step. For
//!   `G = K / (s + a)` the output variance is `K^2 / (2 a)` whatever T.
//! - [`NoiseConvention::UnitVarianceSamples`]: the MATLAB `randn` practice, samples of
//!   variance 1 held over each step (ZOH): equivalent to intensity T, so the output scales
//!   with `sqrt(T)`. Offered to reproduce results made that way.
//!
//! One PCG stream per channel (`turb_lti_sim::NoiseSource`: channel `c` of realization 0 of
//! the source), so the same seed and source give the same history, and `turb ade` maps
//! exactly what `turb ceti` writes (both draw the stream [`CETI_STREAM`]).

use crate::error::{CetiError, Result, positive};
use rand::RngExt;
use rand_distr::StandardNormal;
use turb_lti_sim::NoiseSource;
use turb_lti_sim::Signals;
use turb_lti_sim::channel::{DiscreteChannel, MAX_STATES};
use turb_lti_sim::{Matrix, TransferFunction, covariance_factor, discretize_noise, zoh_matrices};

/// The stream name of a CETI history unless told otherwise: that of `turb ceti`.
pub const CETI_STREAM: &str = "ceti";

/// How the white noise is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum NoiseConvention {
    /// Continuous noise of unit intensity (default).
    #[default]
    UnitIntensity,
    /// Unit-variance samples held over each step (output scales with sqrt(T)).
    UnitVarianceSamples,
}

turb_names::names!(NoiseConvention, "noise convention", {
    UnitIntensity => "unit-intensity",
    UnitVarianceSamples => "unit-variance-samples" | "unit-variance",
});

fn channel(tf: &TransferFunction, dt: f64, conv: NoiseConvention) -> Result<DiscreteChannel> {
    let ss = tf.to_state_space()?;
    if ss.n_states() > MAX_STATES || ss.n_states() == 0 {
        return Err(CetiError::Mismatch(format!(
            "a CETI channel needs 1-{MAX_STATES} states, got {}",
            ss.n_states()
        )));
    }
    match conv {
        NoiseConvention::UnitIntensity => {
            if ss.d()[(0, 0)] != 0.0 {
                return Err(CetiError::Mismatch(
                    "unit-intensity noise needs a strictly proper transfer function".into(),
                ));
            }
            let w = Matrix::from_fn(1, 1, |_, _| 1.0);
            let (ad, qd) = discretize_noise(ss.a(), ss.b(), &w, dt)?;
            let l = covariance_factor(&qd)?;
            Ok(DiscreteChannel::new(&ad, &l, ss.c(), &Matrix::zeros(1, ss.n_states()))?)
        }
        NoiseConvention::UnitVarianceSamples => {
            let (ad, bd) = zoh_matrices(ss.a(), ss.b(), dt)?;
            Ok(DiscreteChannel::new(&ad, &bd, ss.c(), ss.d())?)
        }
    }
}

/// CETI histories one sample at a time (no allocation per sample), so a long history can be
/// streamed to a file: the same numbers as [`generate`], which is built on it. Each channel
/// keeps its own noise stream, so stepping the channels together changes nothing.
#[derive(Debug, Clone)]
pub struct CetiStream {
    channels: Vec<(DiscreteChannel, rand_pcg::Pcg64)>,
}

impl CetiStream {
    /// The channels of `tfs` at step `dt` (s), noise from `noise` (channel `c` of realization
    /// `realization`), each started in its stationary distribution.
    pub fn new(
        tfs: &[TransferFunction],
        dt: f64,
        (noise, realization): (NoiseSource, u64),
        conv: NoiseConvention,
    ) -> Result<Self> {
        positive("dt (s)", dt)?;
        if tfs.is_empty() || tfs.len() > 8 {
            return Err(CetiError::Mismatch(format!("1-8 channels, got {}", tfs.len())));
        }
        let mut channels = Vec::with_capacity(tfs.len());
        for (c, tf) in tfs.iter().enumerate() {
            let mut ch = channel(tf, dt, conv)?;
            let mut rng = noise.channel(realization, c as u64);
            let nst = ch.n_states();
            let l = ch.stationary_factor()?;
            let eta: Vec<f64> = (0..nst).map(|_| rng.sample(StandardNormal)).collect();
            let x0: Vec<f64> =
                (0..nst).map(|i| (0..nst).map(|j| l[(i, j)] * eta[j]).sum()).collect();
            ch.set_state(&x0);
            channels.push((ch, rng));
        }
        Ok(Self { channels })
    }

    /// Number of channels.
    pub fn n_channels(&self) -> usize {
        self.channels.len()
    }

    /// Writes the next sample of every channel into `out` (`n_channels()` long).
    pub fn step(&mut self, out: &mut [f64]) {
        let mut e = [0.0; MAX_STATES];
        let mut y = [0.0; 2];
        for ((ch, rng), o) in self.channels.iter_mut().zip(out.iter_mut()) {
            for v in e.iter_mut().take(ch.noise_dim()) {
                *v = rng.sample(StandardNormal);
            }
            ch.step(&e, &mut y);
            *o = y[0];
        }
    }
}

/// Generates `n` samples (time-major: `out[k][channel]`) of each transfer function's
/// output at step `dt` (s), noise from realization `realization` of `noise`; channels start
/// in their stationary distribution.
pub fn generate(
    tfs: &[TransferFunction],
    dt: f64,
    n: usize,
    noise: (NoiseSource, u64),
    conv: NoiseConvention,
) -> Result<Vec<Vec<f64>>> {
    let mut stream = CetiStream::new(tfs, dt, noise, conv)?;
    let mut out = vec![vec![0.0; tfs.len()]; n];
    for row in out.iter_mut() {
        stream.step(row);
    }
    Ok(out)
}

/// [`generate`] as [`Signals`]: channel `j` is the output of `tfs[j]`, named and in the
/// unit of `channels[j]` (`(name, unit)`), at step `dt` (s).
pub fn record(
    tfs: &[TransferFunction],
    channels: &[(&str, &str)],
    dt: f64,
    n: usize,
    noise: (NoiseSource, u64),
    conv: NoiseConvention,
) -> Result<Signals> {
    if channels.len() != tfs.len() {
        return Err(CetiError::Mismatch(format!(
            "{} channel names for {} transfer functions",
            channels.len(),
            tfs.len()
        )));
    }
    let rows = generate(tfs, dt, n, noise, conv)?;
    let names = channels.iter().map(|(n, _)| n.to_string()).collect();
    let units = channels.iter().map(|(_, u)| u.to_string()).collect();
    Ok(Signals::from_frames(dt, names, units, &rows).map_err(turb_lti_sim::LtiError::from)?)
}

/// Predicted variance of each channel's samples under the convention.
pub fn predicted_variance(
    tfs: &[TransferFunction],
    dt: f64,
    conv: NoiseConvention,
) -> Result<Vec<f64>> {
    positive("dt (s)", dt)?;
    tfs.iter().map(|tf| Ok(channel(tf, dt, conv)?.predicted_variance()?[0])).collect()
}
