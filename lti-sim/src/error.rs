//! Errors of the `turb-lti-sim` crate.

/// Every way a constructor or algorithm of this crate can refuse its input.
///
/// Each variant names the offending parameter (and where useful its value) so
/// that a message such as `matrix a: entry (1, 0) is NaN` can be shown to a user
/// as it is.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LtiError {
    /// A matrix or vector entry is NaN or infinite.
    #[error("{name}: entry ({row}, {col}) is not finite ({value})")]
    NonFinite {
        /// Parameter name (`a`, `b`, `num`, ...).
        name: &'static str,
        /// Row index (0-based).
        row: usize,
        /// Column index (0-based; 0 for vectors).
        col: usize,
        /// The offending value.
        value: f64,
    },
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// Matrix dimensions do not agree.
    #[error("{name}: expected {expected}, got {got}")]
    Dimension {
        /// Parameter name.
        name: &'static str,
        /// The expected shape, in words.
        expected: String,
        /// The shape that was given.
        got: String,
    },
    /// A matrix that must be inverted is singular to working precision.
    #[error("{what} is singular to working precision")]
    Singular {
        /// Which matrix (for example `I - a dt / 2` for Tustin).
        what: &'static str,
    },
    /// The transfer function has a numerator of higher degree than its denominator.
    #[error("transfer function is improper: numerator degree {num} > denominator degree {den}")]
    Improper {
        /// Numerator degree.
        num: usize,
        /// Denominator degree.
        den: usize,
    },
    /// An operation needs a continuous (or a discrete) system and got the other kind.
    #[error("{operation} needs a {needed} system")]
    WrongDomain {
        /// The operation, for example `c2d`.
        operation: &'static str,
        /// `continuous` or `discrete`.
        needed: &'static str,
    },
    /// Two discrete systems with different sample times were combined.
    #[error("sample times differ: {0} s and {1} s")]
    SampleTimeMismatch(f64, f64),
    /// An eigenvalue or other decomposition did not converge.
    #[error("{0} did not converge")]
    NoConvergence(&'static str),
    /// A simulation left the floating-point range (an output or state became infinite or
    /// NaN), which for finite inputs means the model is unstable over the run.
    #[error("lsim: the output overflowed at t = {time_s} s; {why}")]
    Diverged {
        /// Time of the first non-finite output or state, s.
        time_s: f64,
        /// Why, in words: the largest real part of the poles (continuous) or the largest
        /// pole magnitude (discrete).
        why: String,
    },
    /// The pole-mirroring feedback cannot be built (uncontrollable unstable mode, defective
    /// unstable eigenvalue, or an eigenvalue on the imaginary axis within tolerance).
    #[error("cannot mirror the unstable poles: {0}")]
    Mirror(String),
    /// Signals that cannot be built or lack a channel.
    #[error(transparent)]
    Signal(#[from] turb_signals::SignalError),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, LtiError>;
