//! The command line's error type: every failure becomes one line on stderr and exit 2.

/// A failure of a `turb` command, with enough context to name the file and the problem.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// What went wrong.
        source: std::io::Error,
    },
    /// A file's content is malformed (CSV, JSON, TOML).
    #[error("{path}: {message}")]
    Format {
        /// The file.
        path: String,
        /// What is wrong and where.
        message: String,
    },
    /// An option value is invalid.
    #[error("{0}")]
    Usage(String),
    /// A request beyond a resource limit (sample count, memory cap, free disk).
    #[error("{0}")]
    Limit(String),
    /// A result holds a non-finite value: where, and why.
    #[error("{0}")]
    NonFinite(String),
    /// A signal asked the command to stop ([`crate::interrupt`]): nothing was written.
    #[error("interrupted by a signal; nothing was written")]
    Interrupted,
    /// Standard output was closed by its reader (`turb gust | head`): ends quietly.
    #[error("standard output closed")]
    BrokenPipe,
    /// An output file or folder refused or failed.
    #[error(transparent)]
    Output(#[from] turb_output::OutputError),
    /// An error with the place it arose: a file and key of a scenario, a series, a command.
    #[error("{context}: {source}")]
    Context {
        /// Where (for example `iris.toml: key 'sources.gust'`).
        context: String,
        /// What went wrong there.
        source: Box<CliError>,
    },
    /// A linear-systems error.
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
    /// A turbulence-parameter error.
    #[error(transparent)]
    Spectra(#[from] turb_spectra::SpectraError),
    /// A gust-generator error.
    #[error(transparent)]
    Filters(#[from] turb_filters::FilterError),
    /// From the wind environment.
    #[error(transparent)]
    Wind(#[from] turb_wind::WindError),
    /// A spectral-analysis error.
    #[error(transparent)]
    Analysis(#[from] turb_analysis::AnalysisError),
    /// A vehicle-model error.
    #[error(transparent)]
    Vehicle(#[from] turb_vehicles::VehicleError),
    /// A study (scenario) error.
    #[error(transparent)]
    Study(#[from] turb_study::StudyError),
}

impl CliError {
    /// Whether the command ended because a signal asked it to stop (through any context).
    pub fn is_interrupted(&self) -> bool {
        match self {
            CliError::Interrupted => true,
            CliError::Study(e) => e.is_interrupted(),
            CliError::Context { source, .. } => source.is_interrupted(),
            _ => false,
        }
    }
}

/// Result alias for commands.
pub type Result<T> = std::result::Result<T, CliError>;

/// Adds the place of an error: `result.context(|| format!("series '{k}'"))`.
pub trait Context<T> {
    /// Wraps the error with `context()`, unless it is a closed pipe (which stays quiet).
    fn context(self, context: impl FnOnce() -> String) -> Result<T>;
}

impl<T, E: Into<CliError>> Context<T> for std::result::Result<T, E> {
    fn context(self, context: impl FnOnce() -> String) -> Result<T> {
        self.map_err(|e| match e.into() {
            CliError::BrokenPipe => CliError::BrokenPipe,
            source => CliError::Context { context: context(), source: Box::new(source) },
        })
    }
}
