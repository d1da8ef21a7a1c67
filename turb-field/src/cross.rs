//! The cross-spectral matrix of the field's channels at one frequency (frozen field;
//! `docs/spatial-turbulence.md` sections 2 and 3).
//!
//! Channel `3 a + i` is component `i` (0 u, 1 v, 2 w) at point `a`. A point at body offset
//! `s` flying at `V` along `+x` through the frozen field `U` sees `U(s + V t e_x)`, so two
//! points `a`, `b` with `d = s_b - s_a` have the cross-correlation `R_ij(d + V tau e_x)` and
//! the two-sided temporal cross-spectrum (`R(tau) = int S(w) e^{i w tau} dw`)
//!
//! `S_(a i),(b j)(w) = (1 / V) G_ij(w / V, (d_y, d_z)) e^{i w d_x / V}`:
//!
//! separations along the path are pure delays `d_x / V`, those across it partial coherence.
//!
//! - [`CoherenceModel::Isotropic`]: `G` of [`crate::isotropic`], the exact isotropic
//!   cross-spectrum. When the three components share sigma and L (the medium/high altitude
//!   model, or `--sigma --length`) the matrix is the full `3N x 3N` tensor, cross-component
//!   terms included. When they do not (the low-altitude model: `sigma_w < sigma_u`,
//!   `L_w = h`) each component is the same component of an isotropic field of its own sigma
//!   and L, uncorrelated with the other two (three `N x N` blocks): the one-point spectra
//!   are the specification's and the coherence is isotropic, but no isotropic field has
//!   those three components together.
//! - [`CoherenceModel::Iec`] (IEC 61400-1 ed. 3):
//!   `S = Phi_i(w) exp(-12 sqrt((f r / V)^2 + (0.12 r / L_c)^2)) e^{i w d_x / V}`, `f = w / 2 pi`
//!   Hz, `r = |(d_y, d_z)|`, `L_c = L_u` (IEC's `8.1 Lambda_1` is its `L_u`), applied to each
//!   component (the standard states it for u).
//! - [`CoherenceModel::Davenport`]: `exp(-C f r / V)` in place of the IEC coherence.
//!
//! `Phi_i(w) = G_ii(w / V, 0) / V` is the two-sided MIL-F-8785C spectrum of component `i`
//! (von Karman with `a = L / c` exactly, `c` of [`crate::isotropic::VON_KARMAN_C`]).

use crate::isotropic::Isotropic;
use faer::{Mat, c64};

/// The spatial coherence of the field.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum CoherenceModel {
    /// The exact isotropic coherence of the model's spectral tensor (default).
    #[default]
    Isotropic,
    /// IEC 61400-1 ed. 3: `exp(-12 sqrt((f r / V)^2 + (0.12 r / L_u)^2))`.
    Iec,
    /// Davenport: `exp(-C f r / V)`, `C` the decay.
    Davenport,
}

turb_names::names!(CoherenceModel, "coherence", {
    Isotropic => "isotropic",
    Iec => "iec",
    Davenport => "davenport",
});

/// How the channels group into mutually correlated blocks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// One block of all `3N` channels (the isotropic tensor).
    Tensor,
    /// Three blocks of `N`, one per component.
    PerComponent,
}

/// The cross-spectral model of a set of points (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectra {
    offsets: Vec<[f64; 3]>,
    components: [Isotropic; 3],
    coherence: CoherenceModel,
    decay: f64,
    airspeed: f64,
    layout: Layout,
}

impl CrossSpectra {
    /// The model of points at `offsets` (length), components `components` (u, v, w),
    /// `coherence` (decay `decay` for Davenport), airspeed `airspeed` (length/s; checked > 0
    /// by the caller). The tensor layout where the coherence is isotropic and the three
    /// components share sigma and L.
    pub fn new(
        offsets: Vec<[f64; 3]>,
        components: [Isotropic; 3],
        (coherence, decay): (CoherenceModel, f64),
        airspeed: f64,
    ) -> Self {
        let same = |f: fn(&Isotropic) -> f64| {
            let v0 = f(&components[0]);
            components.iter().all(|c| (f(c) - v0).abs() <= 1e-12 * v0.abs())
        };
        let isotropic = same(Isotropic::variance) && same(Isotropic::length);
        let layout = if coherence == CoherenceModel::Isotropic && isotropic {
            Layout::Tensor
        } else {
            Layout::PerComponent
        };
        Self { offsets, components, coherence, decay, airspeed, layout }
    }

    /// The layout (module docs).
    pub fn layout(&self) -> Layout {
        self.layout
    }
    /// Channels, `3N`.
    pub fn channels(&self) -> usize {
        3 * self.offsets.len()
    }
    /// The components' fields (u, v, w).
    pub fn components(&self) -> &[Isotropic; 3] {
        &self.components
    }

    /// The channel indices of each mutually correlated block.
    pub fn groups(&self) -> Vec<Vec<usize>> {
        let n = self.offsets.len();
        match self.layout {
            Layout::Tensor => vec![(0..3 * n).collect()],
            Layout::PerComponent => (0..3).map(|i| (0..n).map(|a| 3 * a + i).collect()).collect(),
        }
    }

    /// The two-sided temporal cross-spectrum `S_(a i),(b j)(w)` (module docs) at `w >= 0`
    /// rad/s, (length/s)^2 per rad/s; zero between components in the per-component layout.
    pub fn spectrum(&self, (a, i): (usize, usize), (b, j): (usize, usize), w: f64) -> c64 {
        if self.layout == Layout::PerComponent && i != j {
            return c64::new(0.0, 0.0);
        }
        let (k1, d) = (w / self.airspeed, self.separation(a, b));
        let phase = c64::from_polar(1.0 / self.airspeed, k1 * d[0]);
        match (self.layout, self.coherence) {
            (Layout::Tensor, _) => {
                self.components[0].cross_spectrum(k1, (d[1], d[2]))[i][j] * phase
            }
            (_, CoherenceModel::Isotropic) => {
                self.components[i].cross_spectrum(k1, (d[1], d[2]))[i][i] * phase
            }
            (_, model) => {
                let r = d[1].hypot(d[2]);
                let f_r_v = w / (2.0 * std::f64::consts::PI) * r / self.airspeed;
                let coh = match model {
                    CoherenceModel::Iec => {
                        let lc = self.components[0].length();
                        (-12.0 * (f_r_v.powi(2) + (0.12 * r / lc).powi(2)).sqrt()).exp()
                    }
                    _ => (-self.decay * f_r_v).exp(),
                };
                self.components[i].cross_spectrum(k1, (0.0, 0.0))[i][i] * phase * coh
            }
        }
    }

    /// Fills `m` (square, the size of group `group`) with `conj(S(w))` over the group's
    /// channels: the matrix the synthesis factors (`E[X X^H] = dw conj(S)` for the inverse
    /// real FFT's coefficients, see [`crate::synthesis`]).
    pub fn fill(&self, group: &[usize], w: f64, m: &mut Mat<c64>) {
        match self.layout {
            Layout::Tensor => self.fill_tensor(w, m),
            Layout::PerComponent => {
                for (p, &ca) in group.iter().enumerate() {
                    for (q, &cb) in group.iter().enumerate().skip(p) {
                        let s = self.spectrum((ca / 3, ca % 3), (cb / 3, cb % 3), w);
                        m[(p, q)] = s.conj();
                        m[(q, p)] = s;
                    }
                }
            }
        }
    }

    /// The tensor layout: one `G` per pair of points gives its nine entries.
    fn fill_tensor(&self, w: f64, m: &mut Mat<c64>) {
        let k1 = w / self.airspeed;
        let n = self.offsets.len();
        for a in 0..n {
            for b in a..n {
                let d = self.separation(a, b);
                let phase = c64::from_polar(1.0 / self.airspeed, k1 * d[0]);
                let g = self.components[0].cross_spectrum(k1, (d[1], d[2]));
                for (i, row) in g.iter().enumerate() {
                    for (j, gij) in row.iter().enumerate() {
                        let s = gij * phase;
                        m[(3 * a + i, 3 * b + j)] = s.conj();
                        m[(3 * b + j, 3 * a + i)] = s;
                    }
                }
            }
        }
    }

    fn separation(&self, a: usize, b: usize) -> [f64; 3] {
        let (sa, sb) = (self.offsets[a], self.offsets[b]);
        [sb[0] - sa[0], sb[1] - sa[1], sb[2] - sa[2]]
    }
}
