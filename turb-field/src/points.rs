//! The points of a field: names and body-axis offsets (x forward, y right, z down; the
//! length unit of the turbulence), checked once.

use crate::error::{FieldError, Result};
use std::collections::HashMap;
use turb_names::InvalidParameter;

/// One point: its name (the column suffix of its `u_NAME, v_NAME, w_NAME`) and its body-axis
/// offset `[x, y, z]` from the reference point (length).
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// The name: non-empty, without commas, quotes or white space, unique in its set.
    pub name: String,
    /// `[x, y, z]`, body axes (x forward, y right, z down), length.
    pub offset: [f64; 3],
}

impl Point {
    /// The point `name` at `offset` (length).
    pub fn new(name: impl Into<String>, offset: [f64; 3]) -> Self {
        Self { name: name.into(), offset }
    }
}

/// The largest coordinate magnitude a point may have, length (ft or m): room for any
/// vehicle, and far below where a separation's powers in the cross-spectrum overflow.
pub const MAX_OFFSET: f64 = 1e9;

/// Points checked: at least one, every coordinate finite and at most [`MAX_OFFSET`] in
/// magnitude, names non-empty, of letters, digits, `_`, `-` or `.`, and unique.
#[derive(Debug, Clone, PartialEq)]
pub struct Points(Vec<Point>);

/// Names of a set (`what = (plural, singular)`, e.g. `("points", "point")`): at least one,
/// each non-empty, of letters, digits, `_`, `-` or `.`, and unique; the error names the
/// index (`points[i].name`) and the value.
pub(crate) fn check_names<'a>(
    (plural, singular): (&'static str, &str),
    names: impl Iterator<Item = &'a str>,
) -> Result<()> {
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (i, name) in names.enumerate() {
        let ok = |c: char| c.is_ascii_alphanumeric() || "_-.".contains(c);
        if name.is_empty() || !name.chars().all(ok) {
            let need = "non-empty, of letters, digits, _ - .";
            return Err(InvalidParameter::new(format!("{plural}[{i}].name"), need, name).into());
        }
        if let Some(&first) = seen.get(name) {
            let name = name.to_string();
            return Err(FieldError::DuplicateName { set: plural, name, index: i, first });
        }
        seen.insert(name, i);
    }
    if seen.is_empty() {
        let need = format!("at least one {singular}");
        return Err(InvalidParameter::new(plural, need, "none").into());
    }
    Ok(())
}

impl Points {
    /// Checks `points` (the error names the point's index and the value).
    pub fn new(points: Vec<Point>) -> Result<Self> {
        check_names(("points", "point"), points.iter().map(|p| p.name.as_str()))?;
        for (i, p) in points.iter().enumerate() {
            for (axis, v) in ["x", "y", "z"].iter().zip(p.offset) {
                let name = format!("points[{i}].{axis}");
                turb_names::finite(name.clone(), v)?;
                if v.abs() > MAX_OFFSET {
                    let value = turb_output::number::number(v);
                    return Err(
                        InvalidParameter::new(name, "at most 1e9 in magnitude", value).into()
                    );
                }
            }
        }
        Ok(Self(points))
    }

    /// The points, in order.
    pub fn as_slice(&self) -> &[Point] {
        &self.0
    }
    /// How many.
    pub fn len(&self) -> usize {
        self.0.len()
    }
    /// Never true (a set holds at least one point); for clippy's `len_without_is_empty`.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    /// The largest `|x_a - x_b|` over pairs, length.
    pub fn longitudinal_extent(&self) -> f64 {
        let xs = self.0.iter().map(|p| p.offset[0]);
        let (lo, hi) =
            xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| (l.min(x), h.max(x)));
        hi - lo
    }
}
