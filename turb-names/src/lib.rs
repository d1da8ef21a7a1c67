//! # turb-names: one spelling per concept
//!
//! Every option of the toolkit that is a choice among names (a spectral model, a realization
//! method, a Welch window, a gust-matrix variant, ...) is a library enum, and its names are
//! written once, in the crate that owns the enum, with [`names!`]:
//!
//! ```
//! #[derive(Debug, Clone, Copy, PartialEq, Eq)]
//! pub enum Window { Hann, Boxcar }
//!
//! turb_names::names!(Window, "window", {
//!     Hann => "hann" | "hanning",
//!     Boxcar => "boxcar" | "rect",
//! });
//!
//! assert_eq!("hann".parse::<Window>(), Ok(Window::Hann));
//! assert_eq!("rect".parse::<Window>(), Ok(Window::Boxcar)); // an alias
//! assert_eq!(Window::Boxcar.to_string(), "boxcar");         // the name
//! let e = "hamming".parse::<Window>().unwrap_err();
//! assert_eq!(e.to_string(), "window 'hamming' is not one of hann, boxcar");
//! ```
//!
//! The macro gives `VARIANTS`, `NAMES`, `name()`, [`std::fmt::Display`] (the name),
//! [`std::str::FromStr`] (the name or an alias; the error is [`ParseNameError`], the one parse
//! error of the toolkit) and, with the feature `clap`, `clap::ValueEnum` (the names as
//! possible values, aliases as clap aliases), so the command line takes the library enum
//! itself and needs no mirror of it. Scenario files and the command line then accept exactly
//! the same names.

#![warn(missing_docs)]

mod parameter;

pub use parameter::{InvalidParameter, Params, at_least, finite, non_negative, positive};

/// A name that is not one of an enum's names.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{what} '{value}' is not one of {}", expected.join(", "))]
pub struct ParseNameError {
    /// What was being parsed (`window`, `model`, ...).
    pub what: &'static str,
    /// The text given.
    pub value: String,
    /// The names accepted.
    pub expected: &'static [&'static str],
}

#[cfg(feature = "clap")]
#[doc(hidden)]
pub use clap as __clap;

/// Implements the names of an enum of unit variants: `VARIANTS`, `NAMES`, `name()`,
/// `Display`, `FromStr` with [`ParseNameError`], and (feature `clap`) `clap::ValueEnum`. Each
/// variant has one name and any number of aliases: `Variant => "name" | "alias"`.
#[macro_export]
macro_rules! names {
    ($ty:ident, $what:literal, { $($variant:ident => $name:literal $(| $alias:literal)*),+ $(,)? }) => {
        $crate::names_with!($ty, $what, {
            $($ty::$variant = $ty::$variant => $name $(| $alias)*),+
        });
    };
}

/// [`names!`] for an enum whose variants carry data: each arm is `PATTERN = VALUE => "name"`,
/// the pattern matching the variant whatever its data and the value (a constant expression)
/// what the name parses to, e.g. `Method::Sinusoids(_) = Method::Sinusoids(DEFAULT) =>
/// "sinusoids"`.
#[macro_export]
macro_rules! names_with {
    ($ty:ident, $what:literal, { $($pat:pat = $value:expr => $name:literal $(| $alias:literal)*),+ $(,)? }) => {
        impl $ty {
            /// One value of each variant, in order (what each name parses to).
            pub const VARIANTS: &'static [$ty] = &[$($value),+];
            /// The names of [`Self::VARIANTS`], as in files and on the command line.
            pub const NAMES: &'static [&'static str] = &[$($name),+];

            /// The name of this variant.
            pub fn name(&self) -> &'static str {
                match self {
                    $($pat => $name,)+
                }
            }
        }

        impl ::core::fmt::Display for $ty {
            fn fmt(&self, f: &mut ::core::fmt::Formatter<'_>) -> ::core::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl ::core::str::FromStr for $ty {
            type Err = $crate::ParseNameError;

            fn from_str(s: &str) -> ::core::result::Result<Self, Self::Err> {
                match s {
                    $($name $(| $alias)* => Ok($value),)+
                    _ => Err($crate::ParseNameError {
                        what: $what,
                        value: s.to_string(),
                        expected: Self::NAMES,
                    }),
                }
            }
        }

        $crate::__value_enum!($ty, { $($name $(| $alias)*),+ });
    };
}

#[cfg(feature = "clap")]
#[doc(hidden)]
#[macro_export]
macro_rules! __value_enum {
    ($ty:ident, { $($name:literal $(| $alias:literal)*),+ }) => {
        impl $crate::__clap::ValueEnum for $ty {
            fn value_variants<'a>() -> &'a [Self] {
                Self::VARIANTS
            }

            fn to_possible_value(&self) -> Option<$crate::__clap::builder::PossibleValue> {
                let name = self.name();
                let aliases: &[&[&str]] = &[$(&[$($alias),*]),+];
                let i = Self::NAMES.iter().position(|n| *n == name)?;
                Some($crate::__clap::builder::PossibleValue::new(name).aliases(aliases[i].iter().copied()))
            }
        }
    };
}

#[cfg(not(feature = "clap"))]
#[doc(hidden)]
#[macro_export]
macro_rules! __value_enum {
    ($($t:tt)*) => {};
}

#[cfg(test)]
mod tests {
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    enum Signs {
        PlusQMinusR,
        PlusQPlusR,
    }

    crate::names!(Signs, "signs", { PlusQMinusR => "+q-r", PlusQPlusR => "+q+r" | "jsbsim" });

    #[derive(Debug, Clone, Copy, PartialEq)]
    enum Hold {
        Zero,
        Tustin { prewarp: Option<f64> },
    }

    crate::names_with!(Hold, "method", {
        Hold::Zero = Hold::Zero => "zoh",
        Hold::Tustin { .. } = Hold::Tustin { prewarp: None } => "tustin" | "bilinear",
    });

    #[test]
    fn a_variant_with_data_parses_to_its_default_and_names_itself_whatever_its_data() {
        assert_eq!("bilinear".parse::<Hold>(), Ok(Hold::Tustin { prewarp: None }));
        assert_eq!(Hold::Tustin { prewarp: Some(3.0) }.to_string(), "tustin");
        assert_eq!(Hold::VARIANTS, &[Hold::Zero, Hold::Tustin { prewarp: None }]);
    }

    #[test]
    fn names_round_trip_and_aliases_parse() {
        for s in Signs::VARIANTS {
            assert_eq!(s.name().parse::<Signs>(), Ok(*s));
            assert_eq!(s.to_string(), s.name());
        }
        assert_eq!("jsbsim".parse::<Signs>(), Ok(Signs::PlusQPlusR));
        assert_eq!(Signs::NAMES, &["+q-r", "+q+r"]);
        let e = "-q-r".parse::<Signs>().unwrap_err();
        assert_eq!((e.what, e.value.as_str()), ("signs", "-q-r"));
        assert_eq!(e.to_string(), "signs '-q-r' is not one of +q-r, +q+r");
    }

    #[cfg(feature = "clap")]
    #[test]
    fn clap_takes_the_names_and_the_aliases() {
        use clap::ValueEnum;
        assert_eq!(Signs::from_str("+q+r", false), Ok(Signs::PlusQPlusR));
        assert_eq!(Signs::from_str("jsbsim", false), Ok(Signs::PlusQPlusR));
        assert!(Signs::from_str("x", false).is_err());
    }
}
