//! The figure kinds as data: what is drawn, with no dependency on a plotting library.

use crate::{PlotError, Result};

/// How a line is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LineStyle {
    /// A solid line in the series colour.
    #[default]
    Solid,
    /// A dashed line (reference curves: analytic spectra, slope marks).
    Dashed,
    /// Markers only (discrete points: variance against step size).
    Points,
}

/// One line of a panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Legend text.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates (same length as `x`).
    pub y: Vec<f64>,
    /// Drawing style.
    pub style: LineStyle,
    /// Colour index (lines with the same index share a colour across panels).
    pub colour: usize,
}

/// One panel of a [`LineFigure`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Panel caption.
    pub title: String,
    /// X-axis label with unit, e.g. `time, s`.
    pub x_label: String,
    /// Y-axis label with unit.
    pub y_label: String,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// The lines.
    pub lines: Vec<Line>,
    /// Lower limit of the y axis (default: the data's).
    pub y_min: Option<f64>,
    /// A fixed y range `[low, high]` (one range for a set of panels, such as coherence in
    /// [0, 1]); overrides `y_min` and the data's range.
    pub y_range: Option<[f64; 2]>,
    /// A fixed x range `[low, high]` (the band that carries information); lines are clipped
    /// to it.
    pub x_range: Option<[f64; 2]>,
    /// An x interval shaded behind the lines (an analysis band), with its legend text.
    pub shade_x: Option<([f64; 2], String)>,
    /// Names of the integer abscissae 0, 1, 2, ... (categories such as fidelity levels): the
    /// x ticks at those integers carry the names, the others no label.
    pub x_categories: Option<Vec<String>>,
}

/// A grid of line panels under one title.
#[derive(Debug, Clone, PartialEq)]
pub struct LineFigure {
    /// Figure title.
    pub title: String,
    /// Panels, filled row by row.
    pub panels: Vec<Panel>,
    /// Number of panel columns.
    pub columns: usize,
}

/// Grouped bars: one group per category, one bar per series.
#[derive(Debug, Clone, PartialEq)]
pub struct BarFigure {
    /// Figure title.
    pub title: String,
    /// Y-axis label with unit.
    pub y_label: String,
    /// Category names (x axis).
    pub categories: Vec<String>,
    /// (legend text, one value per category).
    pub series: Vec<(String, Vec<f64>)>,
    /// Logarithmic y axis (values must be > 0).
    pub log_y: bool,
}

/// Either kind of figure.
#[derive(Debug, Clone, PartialEq)]
pub enum Figure {
    /// A grid of line panels.
    Line(LineFigure),
    /// Grouped bars.
    Bar(BarFigure),
}

impl BarFigure {
    /// The values as CSV: a `category` column, then one column per series headed by its
    /// legend text (values in Rust's shortest round-trip form, an empty cell where a series
    /// has fewer values than there are categories). `path` names the file in errors.
    pub fn to_csv(&self, path: &str) -> Result<Vec<u8>> {
        let mut w = csv::Writer::from_writer(Vec::new());
        let fail = |e: csv::Error| PlotError { path: path.to_string(), message: e.to_string() };
        let mut header = vec!["category".to_string()];
        header.extend(self.series.iter().map(|(l, _)| l.clone()));
        w.write_record(&header).map_err(fail)?;
        for (i, c) in self.categories.iter().enumerate() {
            let mut row = vec![c.clone()];
            row.extend(
                self.series.iter().map(|(_, v)| v.get(i).map_or(String::new(), |x| x.to_string())),
            );
            w.write_record(&row).map_err(fail)?;
        }
        w.into_inner().map_err(|e| PlotError { path: path.to_string(), message: e.to_string() })
    }
}
