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
