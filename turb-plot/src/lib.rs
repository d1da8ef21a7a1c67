//! # turb-plot: the figures of a study, as data and as PNG / SVG
//!
//! Two kinds of figure cover the studies of the toolkit: [`LineFigure`] (a grid of panels of
//! lines, each axis linear or logarithmic: time histories, PSDs, coherence, frequency
//! responses, variance against step size) and [`BarFigure`] (grouped bars: RMS per axis,
//! singular values). The kinds are plain data ([`figure`]); rendering them through plotters
//! with an embedded font is the default feature `render`, so a library that only builds
//! figures (or skips them) does not compile plotters.
//!
//! What it is not for: interactive plotting, or data files (the CSV behind each line figure
//! is written by the study that made it; [`BarFigure::to_csv`] gives a bar figure's values).

#![warn(missing_docs)]

pub mod figure;
#[cfg(feature = "render")]
mod render;

pub use figure::{BarFigure, Figure, Line, LineFigure, LineStyle, Panel};

/// A figure that could not be written: the file and what went wrong.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {message}")]
pub struct PlotError {
    /// The file.
    pub path: String,
    /// What went wrong (`plotting: ...` from the backend).
    pub message: String,
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, PlotError>;
