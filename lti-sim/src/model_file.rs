//! The JSON / TOML model file of `docs/model-files.md`:
//! `{"a": [[..]], "b": [[..]], "c": [[..]], "d": [[..]], "dt": null, "state_names": [..],
//! "input_names": [..], "output_names": [..]}`, matrices as row-major nested arrays,
//! `dt` in seconds (`null` or absent for a continuous model). Unknown fields are an error.

use crate::error::{LtiError, Result};
use crate::matrix::to_rows;
use crate::state_space::StateSpace;

/// A linear model as stored in a file, with channel names.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct ModelFile {
    /// State matrix, row-major.
    pub a: Vec<Vec<f64>>,
    /// Input matrix, row-major.
    pub b: Vec<Vec<f64>>,
    /// Output matrix, row-major.
    pub c: Vec<Vec<f64>>,
    /// Feedthrough matrix, row-major.
    pub d: Vec<Vec<f64>>,
    /// Sample time in seconds; `None` (JSON `null` or absent) for continuous time.
    #[cfg_attr(feature = "serde", serde(default))]
    pub dt: Option<f64>,
    /// State names (empty: `x1, x2, ..`).
    #[cfg_attr(feature = "serde", serde(default))]
    pub state_names: Vec<String>,
    /// Input names (empty: `u1, u2, ..`).
    #[cfg_attr(feature = "serde", serde(default))]
    pub input_names: Vec<String>,
    /// Output names (empty: `y1, y2, ..`).
    #[cfg_attr(feature = "serde", serde(default))]
    pub output_names: Vec<String>,
}

fn default_names(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{prefix}{i}")).collect()
}

fn check_names(name: &'static str, names: &[String], n: usize) -> Result<()> {
    if !names.is_empty() && names.len() != n {
        return Err(LtiError::Dimension {
            name,
            expected: format!("{n} names"),
            got: names.len().to_string(),
        });
    }
    Ok(())
}

impl ModelFile {
    /// Validates the matrices and names and builds the system.
    pub fn to_state_space(&self) -> Result<StateSpace> {
        let sys = StateSpace::from_rows(&self.a, &self.b, &self.c, &self.d, self.dt)?;
        check_names("state_names", &self.state_names, sys.n_states())?;
        check_names("input_names", &self.input_names, sys.n_inputs())?;
        check_names("output_names", &self.output_names, sys.n_outputs())?;
        Ok(sys)
    }

    /// A file for `sys` with the given names (`None`: default names).
    pub fn from_state_space(
        sys: &StateSpace,
        state_names: Option<Vec<String>>,
        input_names: Option<Vec<String>>,
        output_names: Option<Vec<String>>,
    ) -> Result<Self> {
        let s = state_names.unwrap_or_else(|| default_names("x", sys.n_states()));
        let i = input_names.unwrap_or_else(|| default_names("u", sys.n_inputs()));
        let o = output_names.unwrap_or_else(|| default_names("y", sys.n_outputs()));
        check_names("state_names", &s, sys.n_states())?;
        check_names("input_names", &i, sys.n_inputs())?;
        check_names("output_names", &o, sys.n_outputs())?;
        Ok(Self {
            a: to_rows(sys.a()),
            b: to_rows(sys.b()),
            c: to_rows(sys.c()),
            d: to_rows(sys.d()),
            dt: sys.dt(),
            state_names: s,
            input_names: i,
            output_names: o,
        })
    }

    /// State names, defaulted when the file gives none.
    pub fn state_names_or_default(&self) -> Vec<String> {
        if self.state_names.is_empty() {
            default_names("x", self.a.len())
        } else {
            self.state_names.clone()
        }
    }

    /// Output names, defaulted when the file gives none.
    pub fn output_names_or_default(&self) -> Vec<String> {
        let p = if self.c.is_empty() { self.d.len() } else { self.c.len() };
        if self.output_names.is_empty() { default_names("y", p) } else { self.output_names.clone() }
    }

    /// Input names, defaulted when the file gives none.
    pub fn input_names_or_default(&self) -> Vec<String> {
        let m = self.b.first().map(Vec::len).or_else(|| self.d.first().map(Vec::len)).unwrap_or(0);
        if self.input_names.is_empty() { default_names("u", m) } else { self.input_names.clone() }
    }
}
