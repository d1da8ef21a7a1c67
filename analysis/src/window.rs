//! Periodic (DFT-even) windows, as `scipy.signal.get_window(name, n)` returns them for
//! spectral estimation (`fftbins=True`): `w[k] = f(2 pi k / n)` for `k = 0..n-1`.

use std::f64::consts::PI;

/// Window functions for Welch estimates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Window {
    /// Hann: `0.5 - 0.5 cos(2 pi k / n)` (SciPy's default for `welch`).
    #[default]
    Hann,
    /// Hamming: `0.54 - 0.46 cos(2 pi k / n)`.
    Hamming,
    /// Blackman: `0.42 - 0.5 cos(2 pi k / n) + 0.08 cos(4 pi k / n)`.
    Blackman,
    /// Rectangular (`boxcar`): all ones.
    Boxcar,
}

impl Window {
    /// The `n` periodic window samples.
    pub fn samples(self, n: usize) -> Vec<f64> {
        if n == 1 {
            // SciPy's `get_window` returns ones for a length of 1 (`_len_guards`); the
            // periodic formula would give the zero window, and a Welch scale of 1 / 0.
            return vec![1.0];
        }
        let nf = n as f64;
        (0..n)
            .map(|k| {
                let x = 2.0 * PI * k as f64 / nf;
                match self {
                    Window::Hann => 0.5 - 0.5 * x.cos(),
                    Window::Hamming => 0.54 - 0.46 * x.cos(),
                    Window::Blackman => 0.42 - 0.5 * x.cos() + 0.08 * (2.0 * x).cos(),
                    Window::Boxcar => 1.0,
                }
            })
            .collect()
    }
}

turb_names::names!(Window, "window", {
    Hann => "hann" | "hanning",
    Hamming => "hamming",
    Blackman => "blackman",
    Boxcar => "boxcar" | "rect" | "rectangular",
});
