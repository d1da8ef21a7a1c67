//! The one shape of a parameter error: which parameter, what it must be, what it was.
//!
//! Every numerical crate's error has a variant `InvalidParameter(InvalidParameter)` (with
//! `#[from]`), so a check written once here serves them all through `?`:
//!
//! ```
//! use turb_names::{InvalidParameter, positive};
//!
//! assert_eq!(positive("dt_s", 0.01), Ok(0.01));
//! let e: InvalidParameter = positive("dt_s", f64::NAN).unwrap_err();
//! assert_eq!(e.to_string(), "dt_s must be finite and > 0, got NaN");
//! assert_eq!((e.name.as_ref(), e.requirement.as_ref()), ("dt_s", "finite and > 0"));
//! ```

use std::borrow::Cow;
use std::fmt::Display;

/// Options checked once into the form the fast path takes (linfa's `ParamGuard`):
/// `Options -> check() -> Valid*`. Every front end (the command line's flattened options,
/// Python's keywords, a scenario's keys) builds the same options type and calls the same
/// `check`, so a value is validated in one place, and the validated form cannot fail on it.
pub trait Params {
    /// The validated form.
    type Valid;
    /// The error, naming the parameter and its value.
    type Error;
    /// Checks every option; the validated form or the first error.
    fn check(&self) -> Result<Self::Valid, Self::Error>;
}

/// A parameter outside its valid range: `{name} must be {requirement}, got {value}`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{name} must be {requirement}, got {value}")]
pub struct InvalidParameter {
    /// Parameter name, with its unit where it has one (`dt_s`, `altitude_ft`, `lanes`,
    /// `gusts[0].length_ft`, `--dt`).
    pub name: Cow<'static, str>,
    /// What the parameter must be (`finite and > 0`, `>= 1`, ...).
    pub requirement: Cow<'static, str>,
    /// The value given, as `Display` writes it (`NaN`, `0`, `-3.5`).
    pub value: String,
}

impl InvalidParameter {
    /// The error of parameter `name` given `value`, which must be `requirement`.
    pub fn new(
        name: impl Into<Cow<'static, str>>,
        requirement: impl Into<Cow<'static, str>>,
        value: impl Display,
    ) -> Self {
        Self { name: name.into(), requirement: requirement.into(), value: value.to_string() }
    }
}

/// Requires a finite value > 0.
pub fn positive(name: impl Into<Cow<'static, str>>, value: f64) -> Result<f64, InvalidParameter> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(InvalidParameter::new(name, "finite and > 0", value))
    }
}

/// Requires a finite value >= 0.
pub fn non_negative(
    name: impl Into<Cow<'static, str>>,
    value: f64,
) -> Result<f64, InvalidParameter> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(InvalidParameter::new(name, "finite and >= 0", value))
    }
}

/// Requires a finite value.
pub fn finite(name: impl Into<Cow<'static, str>>, value: f64) -> Result<f64, InvalidParameter> {
    if value.is_finite() { Ok(value) } else { Err(InvalidParameter::new(name, "finite", value)) }
}

/// Requires a count of at least `least`.
pub fn at_least(
    name: impl Into<Cow<'static, str>>,
    value: usize,
    least: usize,
) -> Result<usize, InvalidParameter> {
    if value >= least {
        Ok(value)
    } else {
        Err(InvalidParameter::new(name, format!(">= {least}"), value))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_check_refuses_exactly_outside_its_range_and_names_the_value() {
        assert_eq!(positive("x", 1e-300), Ok(1e-300));
        for bad in [0.0, -1.0, f64::INFINITY, f64::NAN] {
            assert!(positive("x", bad).is_err(), "{bad}");
        }
        assert_eq!(non_negative("x", 0.0), Ok(0.0));
        assert_eq!(
            non_negative("x", -0.5).unwrap_err().to_string(),
            "x must be finite and >= 0, got -0.5"
        );
        assert_eq!(finite("x", -2.0), Ok(-2.0));
        assert_eq!(
            finite("x", f64::NEG_INFINITY).unwrap_err().to_string(),
            "x must be finite, got -inf"
        );
        assert_eq!(at_least("lanes", 1, 1), Ok(1));
        assert_eq!(at_least("lanes", 0, 1).unwrap_err().to_string(), "lanes must be >= 1, got 0");
        // A name built at run time, a requirement with a number in it.
        let e = InvalidParameter::new(format!("gusts[{}].length_ft", 2), format!("< {}", 3), 4.5);
        assert_eq!(e.to_string(), "gusts[2].length_ft must be < 3, got 4.5");
    }
}
