//! Errors of the `turb-field` crate.

/// Every way a field can refuse its configuration; each names the parameter and its value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FieldError {
    /// A parameter outside its valid range.
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// Two points (or stations) of one name.
    #[error("{set}[{index}].name '{name}' appears twice (first at {set}[{first}])")]
    DuplicateName {
        /// The set: `points` or `stations`.
        set: &'static str,
        /// The name.
        name: String,
        /// The later index.
        index: usize,
        /// The first index.
        first: usize,
    },
    /// A buffer whose size cannot be had.
    #[error("{what}: cannot allocate {count} elements ({bytes} bytes)")]
    Allocation {
        /// What the buffer holds, with the parameter that sized it.
        what: &'static str,
        /// Elements requested.
        count: usize,
        /// Bytes requested.
        bytes: u128,
    },
    /// A decomposition that did not converge (a cross-spectral matrix at `w` rad/s).
    #[error("the eigendecomposition of the cross-spectral matrix at {0} rad/s did not converge")]
    NoConvergence(f64),
    /// The inverse FFT refused its input (a length the plan does not have).
    #[error("inverse FFT: {0}")]
    Fft(String),
    /// An error from the spectra.
    #[error(transparent)]
    Spectra(#[from] turb_spectra::SpectraError),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, FieldError>;

/// A vector of `count` copies of `value`, or [`FieldError::Allocation`] where the memory
/// cannot be had: a huge request is an error, never an abort.
pub fn filled<T: Clone>(count: usize, value: T, what: &'static str) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(count).map_err(|_| FieldError::Allocation {
        what,
        count,
        bytes: count as u128 * std::mem::size_of::<T>() as u128,
    })?;
    v.resize(count, value);
    Ok(v)
}
