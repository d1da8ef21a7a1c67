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

use crate::isotropic::{Isotropic, Wavenumber};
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

    /// Whether the three components share one coherence matrix (IEC, Davenport): the
    /// synthesis then factors it once per frequency and scales it by each component's
    /// spectrum.
    pub fn shared_coherence(&self) -> bool {
        self.layout == Layout::PerComponent && self.coherence != CoherenceModel::Isotropic
    }

    /// Whether the matrices the synthesis factors are real: every point at one `x` (no
    /// delays) and no cross-component terms (the imaginary `G_12`, `G_13`).
    pub fn real(&self) -> bool {
        let x0 = self.offsets.first().map_or(0.0, |o| o[0]);
        self.layout == Layout::PerComponent && self.offsets.iter().all(|o| o[0] == x0)
    }

    /// The two-sided one-point spectrum `Phi_i(w) / 2` of component `i` at `w` rad/s,
    /// (length/s)^2 per rad/s.
    pub fn one_point(&self, i: usize, w: f64) -> f64 {
        self.components[i].at(w / self.airspeed).one_point(i) / self.airspeed
    }

    /// Fills `m` (`N x N`) with the conjugate of the shared coherence with its delays,
    /// `coh_ab(w) e^{i w d_x / V}` (IEC or Davenport): `S` of component `i` is `Phi_i / 2`
    /// times it.
    pub fn fill_coherence(&self, w: f64, m: &mut Mat<c64>) {
        let n = self.offsets.len();
        for a in 0..n {
            for b in a..n {
                let s = self.coherence_between(a, b, w);
                m[(a, b)] = s.conj();
                m[(b, a)] = s;
            }
        }
    }

    /// `coh_ab(w) e^{i w d_x / V}` of the IEC or Davenport coherence.
    fn coherence_between(&self, a: usize, b: usize, w: f64) -> c64 {
        let d = self.separation(a, b);
        let phase = if d[0] == 0.0 {
            c64::new(1.0, 0.0)
        } else {
            c64::from_polar(1.0, w / self.airspeed * d[0])
        };
        let r = (d[1] * d[1] + d[2] * d[2]).sqrt();
        let f_r_v = w / (2.0 * std::f64::consts::PI) * r / self.airspeed;
        let coh = match self.coherence {
            CoherenceModel::Iec => {
                let lc = self.components[0].length();
                (-12.0 * (f_r_v.powi(2) + (0.12 * r / lc).powi(2)).sqrt()).exp()
            }
            _ => (-self.decay * f_r_v).exp(),
        };
        phase * coh
    }

    /// The two-sided temporal cross-spectrum `S_(a i),(b j)(w)` (module docs) at `w >= 0`
    /// rad/s, (length/s)^2 per rad/s; zero between components in the per-component layout.
    pub fn spectrum(&self, (a, i): (usize, usize), (b, j): (usize, usize), w: f64) -> c64 {
        let k1 = w / self.airspeed;
        match self.layout {
            Layout::Tensor => {
                let d = self.separation(a, b);
                self.components[0].at(k1).tensor((d[1], d[2]))[i][j] * self.delay(k1, d[0])
            }
            Layout::PerComponent if i != j => c64::new(0.0, 0.0),
            Layout::PerComponent => {
                let wn = self.components[i].at(k1);
                self.same_component(&wn, (i, wn.one_point(i)), (a, b), w)
            }
        }
    }

    /// `S_(a i),(b i)(w)` in the per-component layout, `auto` the one-point `G_ii(k1, 0)`.
    fn same_component(
        &self,
        wn: &Wavenumber,
        (i, auto): (usize, f64),
        (a, b): (usize, usize),
        w: f64,
    ) -> c64 {
        if self.coherence == CoherenceModel::Isotropic {
            let d = self.separation(a, b);
            return wn.tensor((d[1], d[2]))[i][i] * self.delay(w / self.airspeed, d[0]);
        }
        self.coherence_between(a, b, w) * (auto / self.airspeed)
    }

    /// `e^{i k1 d_x} / V`: the delay of a separation along the path, and the `1 / V` of
    /// the temporal spectrum.
    fn delay(&self, k1: f64, dx: f64) -> c64 {
        c64::from_polar(1.0 / self.airspeed, k1 * dx)
    }

    /// Fills `m` (square, the size of group `group`) with `conj(S(w))` over the group's
    /// channels: the matrix the synthesis factors (`E[X X^H] = dw conj(S)` for the inverse
    /// real FFT's coefficients, see [`crate::synthesis`]). The `k1` terms are computed once.
    pub fn fill(&self, group: &[usize], w: f64, m: &mut Mat<c64>) {
        let k1 = w / self.airspeed;
        match self.layout {
            Layout::Tensor => self.fill_tensor(&self.components[0].at(k1), k1, m),
            Layout::PerComponent => {
                let i = group.first().map_or(0, |c| c % 3);
                let wn = self.components[i].at(k1);
                let auto = wn.one_point(i);
                for (p, &ca) in group.iter().enumerate() {
                    for (q, &cb) in group.iter().enumerate().skip(p) {
                        let s = self.same_component(&wn, (i, auto), (ca / 3, cb / 3), w);
                        m[(p, q)] = s.conj();
                        m[(q, p)] = s;
                    }
                }
            }
        }
    }

    /// The tensor layout: one `G` per pair of points gives its nine entries.
    fn fill_tensor(&self, wn: &Wavenumber, k1: f64, m: &mut Mat<c64>) {
        let n = self.offsets.len();
        for a in 0..n {
            for b in a..n {
                let d = self.separation(a, b);
                let phase = self.delay(k1, d[0]);
                let g = wn.tensor((d[1], d[2]));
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
