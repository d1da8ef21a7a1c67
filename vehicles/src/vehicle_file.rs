//! The model-file layout of a [`LinearVehicle`]: row-major matrices and parallel name and
//! unit lists, as JSON or TOML (feature `serde`). Unknown fields are rejected;
//! [`VehicleFile::check`] checks every size and entry (errors name the field) on the way to a
//! [`LinearVehicle`].

use crate::error::{Result, VehicleError};
use crate::model::LinearVehicle;
use std::collections::BTreeMap;
use turb_lti_sim::matrix::to_rows;
use turb_lti_sim::state_space::pairs;
use turb_lti_sim::{Matrix, StateSpace, SystemNames};

/// A linear vehicle as it is written in a model file: `x' = A x + B u + Bt x_g`,
/// `y = C x + D u`, every matrix as rows. Convert with `LinearVehicle::try_from` (checked)
/// and [`LinearVehicle::to_file`].
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct VehicleFile {
    /// Model name (`uh60`, `nasa-quad`, ...).
    pub name: String,
    /// State matrix, n x n, row-major.
    pub a: Vec<Vec<f64>>,
    /// Control matrix, n x m.
    pub b: Vec<Vec<f64>>,
    /// Output matrix, p x n.
    pub c: Vec<Vec<f64>>,
    /// Feedthrough, p x m.
    pub d: Vec<Vec<f64>>,
    /// Gust matrix, n x 6, for `[u_g v_g w_g p_g q_g r_g]`.
    pub bt: Vec<Vec<f64>>,
    /// State names (n).
    pub state_names: Vec<String>,
    /// State units (n), e.g. `ft/s`, `rad/s`, `rad`.
    pub state_units: Vec<String>,
    /// Control names (m).
    pub input_names: Vec<String>,
    /// Control units (m), e.g. `in`, `rad`, `rad/s`.
    pub input_units: Vec<String>,
    /// Output names (p).
    pub output_names: Vec<String>,
    /// Output units (p).
    pub output_units: Vec<String>,
    /// Trim condition: named values with units in the key (`thrust_lb`, `airspeed_ft_s`, ...).
    #[cfg_attr(feature = "serde", serde(default))]
    pub trim: BTreeMap<String, f64>,
    /// Where every number came from.
    pub provenance: String,
}

fn shape(field: &'static str, m: &[Vec<f64>], rows: usize, cols: usize) -> Result<()> {
    if m.len() != rows {
        return Err(VehicleError::Field {
            field,
            problem: format!("{} rows, expected {rows}", m.len()),
        });
    }
    for (i, r) in m.iter().enumerate() {
        if r.len() != cols {
            return Err(VehicleError::Field {
                field,
                problem: format!("row {i} has {} entries, expected {cols}", r.len()),
            });
        }
        if let Some(j) = r.iter().position(|v| !v.is_finite()) {
            return Err(VehicleError::Field {
                field,
                problem: format!("entry ({i}, {j}) is not finite"),
            });
        }
    }
    Ok(())
}

fn count(field: &'static str, v: &[String], n: usize) -> Result<()> {
    if v.len() != n {
        return Err(VehicleError::Field {
            field,
            problem: format!("{} names, expected {n}", v.len()),
        });
    }
    Ok(())
}

fn matrix(rows: &[Vec<f64>], cols: usize) -> Matrix {
    Matrix::from_fn(rows.len(), cols, |i, j| rows[i][j])
}

fn split(pairs: &[(String, String)]) -> (Vec<String>, Vec<String>) {
    pairs.iter().cloned().unzip()
}

impl VehicleFile {
    /// Checks every size (n from `a`, m from `input_names`, p from `output_names`) and every
    /// entry; errors name the field.
    pub fn check(&self) -> Result<()> {
        let n = self.a.len();
        let m = self.input_names.len();
        let p = self.output_names.len();
        shape("a", &self.a, n, n)?;
        shape("b", &self.b, n, m)?;
        shape("c", &self.c, p, n)?;
        shape("d", &self.d, p, m)?;
        shape("bt", &self.bt, n, 6)?;
        count("state_names", &self.state_names, n)?;
        count("state_units", &self.state_units, n)?;
        count("input_units", &self.input_units, m)?;
        count("output_units", &self.output_units, p)?;
        if let Some((k, v)) = self.trim.iter().find(|(_, v)| !v.is_finite()) {
            return Err(VehicleError::Field {
                field: "trim",
                problem: format!("{k} = {v} is not finite"),
            });
        }
        Ok(())
    }

    #[cfg(feature = "serde")]
    /// Parses JSON (unknown fields rejected); sizes are checked by the conversion.
    pub fn from_json(text: &str) -> Result<Self> {
        serde_json::from_str(text).map_err(|e| VehicleError::Parse(e.to_string()))
    }

    #[cfg(feature = "serde")]
    /// Parses TOML (unknown fields rejected), the parser's message on one line.
    pub fn from_toml(text: &str) -> Result<Self> {
        toml::from_str(text).map_err(|e| {
            VehicleError::Parse(e.to_string().lines().map(str::trim).collect::<Vec<_>>().join(" "))
        })
    }

    #[cfg(feature = "serde")]
    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a vehicle file serializes to JSON") + "\n"
    }

    #[cfg(feature = "serde")]
    /// TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a vehicle file serializes to TOML")
    }
}

/// The model-file forms of a vehicle.
impl LinearVehicle {
    /// The model-file layout of this vehicle.
    pub fn to_file(&self) -> VehicleFile {
        VehicleFile::from(self)
    }
    #[cfg(feature = "serde")]
    /// Parses a JSON model file and checks it.
    pub fn from_json(text: &str) -> Result<Self> {
        VehicleFile::from_json(text)?.try_into()
    }
    #[cfg(feature = "serde")]
    /// Parses a TOML model file and checks it.
    pub fn from_toml(text: &str) -> Result<Self> {
        VehicleFile::from_toml(text)?.try_into()
    }
    #[cfg(feature = "serde")]
    /// The model file as pretty JSON.
    pub fn to_json(&self) -> String {
        self.to_file().to_json()
    }
    #[cfg(feature = "serde")]
    /// The model file as TOML.
    pub fn to_toml(&self) -> String {
        self.to_file().to_toml()
    }
}

impl TryFrom<VehicleFile> for LinearVehicle {
    type Error = VehicleError;

    /// Checks the file ([`VehicleFile::check`]) and builds the named system.
    fn try_from(f: VehicleFile) -> Result<Self> {
        f.check()?;
        let (n, m) = (f.a.len(), f.input_names.len());
        let system =
            StateSpace::new(matrix(&f.a, n), matrix(&f.b, m), matrix(&f.c, n), matrix(&f.d, m))?
                .named(SystemNames {
                    states: pairs(&f.state_names, &f.state_units),
                    inputs: pairs(&f.input_names, &f.input_units),
                    outputs: pairs(&f.output_names, &f.output_units),
                })?;
        let level = crate::fidelity::recorded_in(&f.provenance);
        let v = LinearVehicle::new(f.name, system, matrix(&f.bt, 6), f.trim, f.provenance)?;
        Ok(match level {
            Some(level) => v.with_fidelity(level),
            None => v,
        })
    }
}

impl From<&LinearVehicle> for VehicleFile {
    fn from(v: &LinearVehicle) -> Self {
        let (state_names, state_units) = split(v.states());
        let (input_names, input_units) = split(v.inputs());
        let (output_names, output_units) = split(v.outputs());
        VehicleFile {
            name: v.name().to_string(),
            a: to_rows(v.a()),
            b: to_rows(v.b()),
            c: to_rows(v.c()),
            d: to_rows(v.d()),
            bt: to_rows(v.bt()),
            state_names,
            state_units,
            input_names,
            input_units,
            output_names,
            output_units,
            trim: v.trim().clone(),
            provenance: v.provenance().to_string(),
        }
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for LinearVehicle {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        serde::Serialize::serialize(&VehicleFile::from(self), s)
    }
}

#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for LinearVehicle {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let file = <VehicleFile as serde::Deserialize>::deserialize(d)?;
        LinearVehicle::try_from(file).map_err(serde::de::Error::custom)
    }
}
