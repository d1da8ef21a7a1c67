//! The CETI options of every front end (`turb ceti`, `turb ade` and `turb hybrid` flatten
//! them; Python's `turb.ceti` and the scenario's `ceti` sources build them): the model's
//! condition, the coefficient set, the time grid, the noise and its convention; checked once
//! into the model of a [`CetiKind`], its transfer functions and channels, and streams of
//! its control histories.

use crate::error::{CetiError, Result};
use crate::history::{CetiStream, NoiseConvention, record};
use crate::model::{CetiKind, FirstOrderCeti, UH60_CHANNELS, Uh60Ceti, Uh60Coefficients};
use turb_lti_sim::{NoiseOptions, NoiseSource, Signals, TransferFunction};
use turb_output::RecordOptions;

/// The condition of the UH-60 CETI model, whose gains and breaks follow sigma, U0 and L
/// (the Iris+ set is at its derivation condition and takes none).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct Uh60Condition {
    /// Turbulence intensity sigma_v = sigma_w, ft/s (the uh60 model)
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub sigma: Option<f64>,
    /// Mean wind U0, ft/s (the uh60 model)
    #[cfg_attr(feature = "clap", arg(long, allow_hyphen_values = true))]
    pub u0: Option<f64>,
    /// Length L, ft (thesis: the UH-60 rotor radius)
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 26.83, allow_hyphen_values = true))]
    pub length: f64,
}

impl Default for Uh60Condition {
    /// No sigma or U0; L the UH-60 rotor radius, 26.83 ft.
    fn default() -> Self {
        Self { sigma: None, u0: None, length: 26.83 }
    }
}

impl Uh60Condition {
    /// The UH-60 CETI model at this condition with `coefficients`; sigma and U0 are needed.
    pub fn model(&self, coefficients: Uh60Coefficients) -> Result<Uh60Ceti> {
        let (Some(sigma), Some(u0)) = (self.sigma, self.u0) else {
            return Err(CetiError::Mismatch(
                "the uh60 CETI model needs sigma and u0 (ft/s)".into(),
            ));
        };
        Uh60Ceti::new(coefficients, sigma, u0, self.length)
    }
}

/// A CETI model of either kind.
#[derive(Debug, Clone, PartialEq)]
pub enum CetiModel {
    /// The UH-60 model (Lusardi 2004, as the thesis): `lat lon ped col`, inches.
    Uh60(Uh60Ceti),
    /// The Iris+ model `lon = K / (s + a)`, rad/s.
    IrisPlus(FirstOrderCeti),
}

impl CetiModel {
    /// The kind of this model.
    pub fn kind(&self) -> CetiKind {
        match self {
            CetiModel::Uh60(_) => CetiKind::Uh60,
            CetiModel::IrisPlus(_) => CetiKind::IrisPlus,
        }
    }

    /// The channels `(name, unit)`: `lat lon ped col` in inches (UH-60), or `lon` in rad/s
    /// (Iris+).
    pub fn channels(&self) -> Vec<(&'static str, &'static str)> {
        match self {
            CetiModel::Uh60(_) => UH60_CHANNELS.map(|c| (c, "in")).to_vec(),
            CetiModel::IrisPlus(_) => vec![("lon", "rad/s")],
        }
    }

    /// The transfer functions of the channels, in order.
    pub fn transfer_functions(&self) -> Result<Vec<TransferFunction>> {
        match self {
            CetiModel::Uh60(m) => Ok(m.transfer_functions()?.to_vec()),
            CetiModel::IrisPlus(m) => Ok(vec![m.transfer_function()?]),
        }
    }
}

/// The options of a CETI control history.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct CetiOptions {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub condition: Uh60Condition,
    /// Use the alternative published UH-60 coefficient set (pole 9.45, factor 3, pedal L
    /// 5.5 ft)
    #[cfg_attr(feature = "clap", arg(long))]
    pub alternative: bool,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub record: RecordOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[cfg_attr(feature = "clap", command(flatten))]
    pub noise: NoiseOptions,
    /// Noise convention: unit-intensity continuous white noise (statistics independent of
    /// dt), or unit-variance samples held over each step (MATLAB randn practice; scales with
    /// sqrt(dt))
    #[cfg_attr(
        feature = "clap",
        arg(long = "noise", value_enum, default_value = "unit-intensity")
    )]
    pub convention: NoiseConvention,
}

/// Checked CETI options: the model, its transfer functions, the grid and the noise.
#[derive(Debug, Clone)]
pub struct ValidCeti {
    /// The model.
    pub model: CetiModel,
    /// Its channels' transfer functions.
    pub transfer_functions: Vec<TransferFunction>,
    /// Time step, s.
    pub dt_s: f64,
    /// Samples of a record, `round(duration / dt) + 1`.
    pub samples: usize,
    /// The noise drawn: the options' seed and stream.
    pub noise: NoiseSource,
    /// The noise convention.
    pub convention: NoiseConvention,
}

impl CetiOptions {
    /// The UH-60 coefficient set of [`CetiOptions::alternative`].
    pub fn coefficients(&self) -> Uh60Coefficients {
        if self.alternative { Uh60Coefficients::alternative() } else { Uh60Coefficients::default() }
    }

    /// The model of `kind`: the UH-60 at the options' condition and coefficients, or the
    /// Iris+ derived set. A sigma or U0 given is checked whatever the kind.
    pub fn model(&self, kind: CetiKind) -> Result<CetiModel> {
        if let (Some(_), Some(_)) = (self.condition.sigma, self.condition.u0) {
            self.condition.model(self.coefficients())?;
        }
        Ok(match kind {
            CetiKind::Uh60 => CetiModel::Uh60(self.condition.model(self.coefficients())?),
            CetiKind::IrisPlus => CetiModel::IrisPlus(FirstOrderCeti::iris_plus_derived()),
        })
    }

    /// The model of `kind`, the sample count and the noise source (the stream `common_noise`
    /// names, or `own`: a command's tag such as [`CETI_STREAM`](crate::CETI_STREAM), or a
    /// scenario source's name).
    pub fn check(&self, kind: CetiKind, own: &str) -> Result<ValidCeti> {
        self.check_drawing(kind, self.noise.source(own))
    }

    /// [`CetiOptions::check`] drawing `noise` instead of the options' own.
    pub fn check_drawing(&self, kind: CetiKind, noise: NoiseSource) -> Result<ValidCeti> {
        let model = self.model(kind)?;
        let samples = self.record.samples()?;
        let transfer_functions = model.transfer_functions()?;
        Ok(ValidCeti {
            model,
            transfer_functions,
            dt_s: self.record.dt,
            samples,
            noise,
            convention: self.convention,
        })
    }
}

impl ValidCeti {
    /// The channels `(name, unit)` of the record.
    pub fn channels(&self) -> Vec<(&'static str, &'static str)> {
        self.model.channels()
    }

    /// A stream of realization `realization`, started in its stationary distribution.
    pub fn stream(&self, realization: u64) -> Result<CetiStream> {
        CetiStream::new(
            &self.transfer_functions,
            self.dt_s,
            (self.noise, realization),
            self.convention,
        )
    }

    /// Realization `realization` as [`Signals`] of [`ValidCeti::samples`] samples.
    pub fn record(&self, realization: u64) -> Result<Signals> {
        let channels = self.channels();
        record(
            &self.transfer_functions,
            &channels,
            self.dt_s,
            self.samples,
            (self.noise, realization),
            self.convention,
        )
    }

    /// The predicted variance of each channel's samples ([`crate::predicted_variance`]).
    pub fn predicted_variance(&self) -> Result<Vec<f64>> {
        crate::predicted_variance(&self.transfer_functions, self.dt_s, self.convention)
    }
}
