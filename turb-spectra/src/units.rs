//! Length units. The MIL formulas for scale lengths and intensities are written in feet and
//! ft/s (altitude in ft); everything else is unit-agnostic as long as one length unit is
//! used throughout (lengths in L, speeds in L/s, spatial frequency in rad/L).

/// Metres per foot (exact, international foot).
pub const M_PER_FT: f64 = 0.3048;
/// Feet per second per knot (1852 m / 3600 s / 0.3048 m).
pub const FT_S_PER_KNOT: f64 = 1852.0 / 3600.0 / M_PER_FT;

/// The length unit of a parameter set: lengths in this unit, speeds in this unit per second.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum LengthUnit {
    /// Feet (ft, ft/s): the unit of the MIL specifications and of the thesis.
    #[default]
    #[cfg_attr(feature = "serde", serde(rename = "ft", alias = "feet"))]
    Feet,
    /// Metres (m, m/s).
    #[cfg_attr(feature = "serde", serde(rename = "m", alias = "meters"))]
    Meters,
}

turb_names::names!(LengthUnit, "units", { Feet => "ft" | "feet", Meters => "m" | "meters" });

impl LengthUnit {
    /// Feet per unit: 1 for feet, 1 / 0.3048 for metres.
    pub fn feet_per_unit(self) -> f64 {
        match self {
            LengthUnit::Feet => 1.0,
            LengthUnit::Meters => 1.0 / M_PER_FT,
        }
    }
    /// A value in this unit expressed in feet.
    pub fn to_feet(self, v: f64) -> f64 {
        v * self.feet_per_unit()
    }
    /// A value in feet expressed in this unit.
    pub fn from_feet(self, v_ft: f64) -> f64 {
        v_ft / self.feet_per_unit()
    }
    /// Short name: `ft` or `m`.
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Feet => "ft",
            LengthUnit::Meters => "m",
        }
    }
}
