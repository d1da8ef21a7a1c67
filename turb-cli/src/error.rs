//! The command line's error type: every failure becomes one line on stderr and exit 2.
//!
//! A library's error is kept as it was raised, in [`turb::Error`] (the facade's one
//! aggregate of every crate's error); the command line adds only what a command line has:
//! a usage error of its own options, a file's malformed content, a signal, a closed pipe, and
//! the place an error arose.

/// A failure of a `turb` command, with enough context to name the file and the problem.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// An error of the toolkit (bad parameters, a file refused, a limit), as it was raised.
    #[error(transparent)]
    Toolkit(turb::Error),
    /// A file's content is malformed (CSV, JSON, TOML).
    #[error("{path}: {message}")]
    Format {
        /// The file.
        path: String,
        /// What is wrong and where.
        message: String,
    },
    /// An option value the command itself refuses (one the libraries do not take).
    #[error("{0}")]
    Usage(String),
    /// A signal asked the command to stop ([`crate::interrupt`]): nothing was written.
    #[error("interrupted by a signal; nothing was written")]
    Interrupted,
    /// Standard output was closed by its reader (`turb gust | head`): ends quietly.
    #[error("standard output closed")]
    BrokenPipe,
    /// An error with the place it arose: a file and key of a scenario, a series, a command.
    #[error("{context}: {source}")]
    Context {
        /// Where (for example `iris.toml: key 'sources.gust'`).
        context: String,
        /// What went wrong there.
        source: Box<CliError>,
    },
}

impl From<turb::Error> for CliError {
    /// The toolkit's error; a closed standard output is [`CliError::BrokenPipe`].
    fn from(e: turb::Error) -> Self {
        match e {
            turb::Error::Output(turb::output::OutputError::BrokenPipe) => CliError::BrokenPipe,
            e => CliError::Toolkit(e),
        }
    }
}

/// `From` every crate's error, through [`turb::Error`].
macro_rules! from_toolkit {
    ($($e:ty),+ $(,)?) => {
        $(impl From<$e> for CliError {
            fn from(e: $e) -> Self {
                CliError::from(turb::Error::from(e))
            }
        })+
    };
}

from_toolkit!(
    turb::signals::SignalError,
    turb::names::ParseNameError,
    turb::names::InvalidParameter,
    turb::spectra::SpectraError,
    turb::filters::FilterError,
    turb::field::FieldError,
    turb::lti::LtiError,
    turb::analysis::AnalysisError,
    turb::ceti::CetiError,
    turb::vehicles::VehicleError,
    turb::ade::AdeError,
    turb::ensemble::EnsembleError,
    turb::wind::WindError,
    turb::output::OutputError,
    turb::study::StudyError,
);

impl CliError {
    /// Whether the command ended because a signal asked it to stop (through any context).
    pub fn is_interrupted(&self) -> bool {
        match self {
            CliError::Interrupted => true,
            CliError::Toolkit(turb::Error::Study(e)) => e.is_interrupted(),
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

/// The message of an error with each parameter the libraries name (`dt must be ...`,
/// `sigma (ft/s) must be ...`) written as the command's flag (`--dt must be ...`) where the
/// command has a flag of that name (`_` as `-`): the libraries name their fields, the
/// command line its options.
pub fn with_flags(message: &str, longs: &[&str]) -> String {
    const MUST: &str = " must be ";
    let mut out = String::with_capacity(message.len() + 8);
    let mut rest = message;
    while let Some(at) = rest.find(MUST) {
        let head = &rest[..at];
        let start = head.rfind(": ").map_or(0, |i| i + 2);
        let name = head[start..].split(" (").next().unwrap_or("");
        let flag = name.replace('_', "-");
        out.push_str(&head[..start]);
        if !name.is_empty() && longs.contains(&flag.as_str()) {
            out.push_str("--");
            out.push_str(&flag);
            out.push_str(&head[start + name.len()..]);
        } else {
            out.push_str(&head[start..]);
        }
        out.push_str(MUST);
        rest = &rest[at + MUST.len()..];
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::with_flags;

    #[test]
    fn parameters_become_the_flags_the_command_has_and_only_those() {
        let longs = ["dt", "omega-min", "sigma"];
        assert_eq!(
            with_flags("dt must be finite and > 0, got 0", &longs),
            "--dt must be finite and > 0, got 0"
        );
        assert_eq!(
            with_flags("omega_min must be finite and > 0, got -1", &longs),
            "--omega-min must be finite and > 0, got -1"
        );
        assert_eq!(
            with_flags("uh60 CETI: sigma (ft/s) must be finite and > 0, got NaN", &longs),
            "uh60 CETI: --sigma (ft/s) must be finite and > 0, got NaN"
        );
        // a parameter without a flag of that name, and a message without a parameter
        assert_eq!(with_flags("lanes must be >= 1, got 0", &longs), "lanes must be >= 1, got 0");
        assert_eq!(with_flags("x.csv: no 'time' column", &longs), "x.csv: no 'time' column");
    }
}
