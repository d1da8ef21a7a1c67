//! Errors of the `turb-output` crate.

use std::path::PathBuf;

/// Why an output cannot be written; every variant names the path as the user gave it.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file-system call failed.
    #[error("{path}: {source}")]
    Io {
        /// The path the call was about.
        path: PathBuf,
        /// What the operating system said.
        source: std::io::Error,
    },
    /// The output is refused before any work; `reason` says why and how to proceed.
    #[error("{path}: {reason}")]
    Refused {
        /// The output path, as given.
        path: PathBuf,
        /// Why, and what to do instead.
        reason: String,
    },
    /// Another run holds the lock of this output folder.
    #[error(
        "{path}: another turb run is writing this folder (lock {lock} is held); wait for it or choose another folder"
    )]
    Locked {
        /// The output folder, as given.
        path: PathBuf,
        /// The lock file.
        lock: PathBuf,
    },
    /// Standard output was closed by its reader (`turb gust | head`): a command line ends
    /// quietly on it.
    #[error("standard output closed")]
    BrokenPipe,
    /// A resource limit refused the request (a sample count, the memory cap, a file bound).
    #[error("{0}")]
    Limit(String),
    /// A value to write is not finite: where, and what it is.
    #[error("{0}")]
    NonFinite(String),
    /// An option or size is invalid (a memory cap that is not a size, a step that is not > 0).
    #[error("{0}")]
    Invalid(String),
    /// A parameter outside its valid range (a step that is not > 0, a record longer than a
    /// time grid can count).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// An input file's content is malformed (not UTF-8, a CSV cell that is not a number).
    #[error("{path}: {message}")]
    Format {
        /// The file, as given.
        path: String,
        /// What is wrong and where.
        message: String,
    },
}

impl OutputError {
    pub(crate) fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| OutputError::Io { path, source }
    }

    pub(crate) fn refused(path: impl Into<PathBuf>, reason: impl Into<String>) -> Self {
        OutputError::Refused { path: path.into(), reason: reason.into() }
    }
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, OutputError>;
