//! The errors of a study: each names the scenario key, the file or the option it is about.

/// Why a scenario cannot be resolved, run or written.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A scenario or vehicle file is malformed or refers to something that is not there.
    #[error("{path}: {message}")]
    Format {
        /// The file, as given.
        path: String,
        /// What is wrong and where (line, key).
        message: String,
    },
    /// A value is invalid (a preset that does not exist, channels that do not match).
    #[error("{0}")]
    Invalid(String),
    /// A run would need more memory than the cap allows.
    #[error("{0}")]
    Limit(String),
    /// The caller asked the run to stop ([`Stop`]): nothing was written.
    #[error("interrupted")]
    Interrupted,
    /// An error with the place it arose: a file, a key of a scenario, a model.
    #[error("{context}: {source}")]
    Context {
        /// Where (for example `iris.toml: key 'sources.gust'`).
        context: String,
        /// What went wrong there.
        source: Box<StudyError>,
    },
    /// A file or folder could not be read or written.
    #[error(transparent)]
    Output(#[from] turb_output::OutputError),
    /// A figure could not be rendered.
    #[error(transparent)]
    Plot(#[from] turb_plot::PlotError),
    /// A linear-systems error.
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
    /// A turbulence-parameter error.
    #[error(transparent)]
    Spectra(#[from] turb_spectra::SpectraError),
    /// A gust-generator error.
    #[error(transparent)]
    Filters(#[from] turb_filters::FilterError),
    /// A spectral-analysis error.
    #[error(transparent)]
    Analysis(#[from] turb_analysis::AnalysisError),
    /// A vehicle-model error.
    #[error(transparent)]
    Vehicle(#[from] turb_vehicles::VehicleError),
    /// An ADE-mapping error (a pseudo-inverse, a gust matrix).
    #[error(transparent)]
    Ade(#[from] turb_ade::AdeError),
    /// From an ensemble of realizations.
    #[error(transparent)]
    Ensemble(#[from] turb_ensemble::EnsembleError),
    /// From the wind environment (a trajectory, a flight state, its options).
    #[error(transparent)]
    Wind(#[from] turb_wind::WindError),
    /// Signals that cannot be built or lack a channel.
    #[error(transparent)]
    Signal(#[from] turb_lti_sim::SignalError),
    /// A CETI-model error.
    #[error(transparent)]
    Ceti(#[from] turb_ceti::CetiError),
    /// From the correlated field (points, its options, its synthesis).
    #[error(transparent)]
    Field(#[from] turb_field::FieldError),
}

impl StudyError {
    /// Whether the run ended because it was asked to stop (through any context).
    pub fn is_interrupted(&self) -> bool {
        match self {
            StudyError::Interrupted => true,
            StudyError::Ensemble(turb_ensemble::EnsembleError::Interrupted) => true,
            StudyError::Context { source, .. } => source.is_interrupted(),
            _ => false,
        }
    }
}

/// Asks long work whether to stop: called between stages, items, realizations and blocks
/// (each well under a second), it ends the run with [`StudyError::Interrupted`] when the
/// function says `true` (a signal handler's flag on the command line, Ctrl-C in Python).
#[derive(Clone, Copy)]
pub struct Stop<'a>(pub &'a (dyn Fn() -> bool + Sync));

impl Stop<'_> {
    /// Never stops.
    pub const NEVER: Stop<'static> = Stop(&|| false);

    /// `Err(Interrupted)` if asked to stop.
    pub fn check(&self) -> Result<()> {
        if (self.0)() { Err(StudyError::Interrupted) } else { Ok(()) }
    }
}

impl std::fmt::Debug for Stop<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Stop")
    }
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, StudyError>;

/// Adds the place of an error: `result.context(|| format!("key 'sources.{k}'"))`.
pub trait Context<T> {
    /// Wraps the error with `context()`.
    fn context(self, context: impl FnOnce() -> String) -> Result<T>;
}

impl<T, E: Into<StudyError>> Context<T> for std::result::Result<T, E> {
    fn context(self, context: impl FnOnce() -> String) -> Result<T> {
        self.map_err(|e| StudyError::Context { context: context(), source: Box::new(e.into()) })
    }
}
