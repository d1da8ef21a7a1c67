//! Errors of the `turb-filters` crate.

/// Every way a gust generator can refuse its configuration; each names the parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FilterError {
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// A method that cannot realize the requested model (for example `recursive` for von
    /// Karman), or an operation the method does not support.
    #[error("{0}")]
    NotApplicable(String),
    /// A buffer of the requested size cannot be had (its byte count overflows, or the
    /// allocator refused it): the request is too large for this machine.
    #[error("{what}: cannot allocate {count} elements ({bytes} bytes)")]
    Allocation {
        /// What the buffer holds, with the parameter that sized it.
        what: &'static str,
        /// Elements requested.
        count: usize,
        /// Bytes requested (may exceed the address space).
        bytes: u128,
    },
    /// An error from the spectra.
    #[error(transparent)]
    Spectra(#[from] turb_spectra::SpectraError),
    /// An error from the linear-systems layer.
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, FilterError>;

pub use turb_names::positive;

/// A vector of `count` copies of `value`, or [`FilterError::Allocation`] where the memory
/// cannot be had (`Vec::try_reserve_exact`): a huge request is an error, never an abort.
pub fn filled<T: Clone>(count: usize, value: T, what: &'static str) -> Result<Vec<T>> {
    let mut v = reserved(count, what)?;
    v.resize(count, value);
    Ok(v)
}

/// An empty vector with room for `count` elements, or [`FilterError::Allocation`].
pub fn reserved<T>(count: usize, what: &'static str) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(count).map_err(|_| FilterError::Allocation {
        what,
        count,
        bytes: count as u128 * std::mem::size_of::<T>() as u128,
    })?;
    Ok(v)
}
