//! Names: turbulence model, specification and component.

/// The spectral form.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Model {
    /// Dryden: rational spectra, exact first/second-order forming filters, slope -2.
    Dryden,
    /// von Karman: irrational spectra with the Kolmogorov -5/3 slope.
    VonKarman,
}

/// Which document's conventions (scale lengths) are used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Specification {
    /// MIL-F-8785C: `Phi_v = sigma^2 (L_v / pi) ...` with the full scale lengths (default).
    #[default]
    MilF8785C,
    /// MIL-HDBK-1797: writes v and w with `2 L`, so its `L_v`, `L_w` are half the 8785C
    /// values; the physical spectra are the same.
    MilHdbk1797,
}

/// A turbulence component: linear velocities u, v, w (length/s) and angular rates p, q, r
/// (rad/s), body axes aligned with the mean wind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Component {
    /// Longitudinal gust velocity.
    U,
    /// Lateral gust velocity.
    V,
    /// Vertical gust velocity.
    W,
    /// Roll-rate gust.
    P,
    /// Pitch-rate gust.
    Q,
    /// Yaw-rate gust.
    R,
}

impl Component {
    /// All six, in output order `u, v, w, p, q, r`.
    pub const ALL: [Component; 6] =
        [Component::U, Component::V, Component::W, Component::P, Component::Q, Component::R];

    /// Index in `u, v, w, p, q, r` order.
    pub fn index(self) -> usize {
        self as usize
    }

    /// True for p, q, r (rad/s); false for u, v, w (length/s).
    pub fn is_rate(self) -> bool {
        matches!(self, Component::P | Component::Q | Component::R)
    }
}

turb_names::names!(Component, "component", {
    U => "u", V => "v", W => "w", P => "p", Q => "q", R => "r",
});

turb_names::names!(Model, "model", {
    Dryden => "dryden",
    VonKarman => "von-karman" | "vonkarman" | "von_karman" | "karman",
});

turb_names::names!(Specification, "specification", {
    MilF8785C => "mil-f-8785c" | "MIL-F-8785C" | "8785c" | "milf8785c",
    MilHdbk1797 => "mil-hdbk-1797" | "MIL-HDBK-1797" | "1797" | "milhdbk1797",
});
