//! Rendering through plotters (feature `render`): every figure written twice, `<base>.png`
//! (raster, readable at its pixel size) and `<base>.svg` (vector), with DejaVu Sans
//! embedded in the binary, so no system font is needed and a figure renders the same on
//! every machine. Both renderings are deterministic: the same data give the same bytes.

use crate::figure::{BarFigure, Figure, Line, LineFigure, LineStyle, Panel};
use crate::{PlotError, Result};
use plotters::chart::{ChartContext, SeriesAnno};
use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use std::sync::Once;

/// The embedded font (DejaVu Sans, Bitstream Vera license: `assets/DejaVuSans-LICENSE.txt`).
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

/// A chart on two ranged f64 axes (linear or logarithmic).
type Chart<'a, DB, X, Y> = ChartContext<'a, DB, Cartesian2d<X, Y>>;

fn register_font() {
    REGISTER.call_once(|| {
        // The font is a valid TrueType file compiled into the binary; failure is a build bug.
        if plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_err() {
            panic!("embedded DejaVu Sans failed to load");
        }
    });
}

/// Distinct, colour-blind-friendly line colours (Okabe-Ito), in order of use.
const COLOURS: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
    RGBColor(120, 120, 120),
];

/// The colour of the `i`-th line or bar series.
fn colour(i: usize) -> RGBColor {
    COLOURS[i % COLOURS.len()]
}

fn plot_err<E: std::fmt::Display>(path: &str) -> impl Fn(E) -> PlotError + '_ {
    move |e| PlotError { path: path.to_string(), message: format!("plotting: {e}") }
}

/// Pixel size of a figure with `rows` rows of panels.
fn size(rows: usize, columns: usize) -> (u32, u32) {
    let w = if columns > 1 { 1400 } else { 1100 };
    (w, 120 + 330 * rows.max(1) as u32)
}

/// A figure that draws itself on any plotters backend.
trait Draw {
    /// Pixel size.
    fn dims(&self) -> (u32, u32);
    /// Draws on `root`.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> std::result::Result<(), String>;
}

/// Writes `<base>.png` and `<base>.svg` of a figure.
fn write_png_svg<F: Draw>(f: &F, base: &str) -> Result<()> {
    register_font();
    let dims = f.dims();
    let png = format!("{base}.png");
    let svg = format!("{base}.svg");
    {
        let root = BitMapBackend::new(&png, dims).into_drawing_area();
        f.draw(&root).map_err(plot_err(&png))?;
        root.present().map_err(plot_err(&png))?;
    }
    let root = SVGBackend::new(&svg, dims).into_drawing_area();
    f.draw(&root).map_err(plot_err(&svg))?;
    root.present().map_err(plot_err(&svg))
}

impl LineFigure {
    /// Writes `<base>.png` and `<base>.svg`.
    pub fn write(&self, base: &str) -> Result<()> {
        write_png_svg(self, base)
    }
}

impl Draw for LineFigure {
    fn dims(&self) -> (u32, u32) {
        size(self.panels.len().div_ceil(self.columns.max(1)), self.columns)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> std::result::Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let body = root.titled(&self.title, ("sans-serif", 26)).map_err(|e| e.to_string())?;
        let rows = self.panels.len().div_ceil(self.columns.max(1));
        let areas = body.split_evenly((rows, self.columns.max(1)));
        for (area, panel) in areas.iter().zip(&self.panels) {
            draw_panel_dispatch(area, panel)?;
        }
        Ok(())
    }
}

/// Data range of a panel, padded; positive values only on log axes.
fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return if log { (1e-3, 1.0) } else { (-1.0, 1.0) };
    }
    if log {
        if hi <= lo * 1.0001 {
            return (lo / 2.0, hi * 2.0);
        }
        let span = (hi / lo).ln();
        (lo / (0.04 * span).exp(), hi * (0.04 * span).exp())
    } else {
        let pad = if hi > lo { 0.05 * (hi - lo) } else { lo.abs().max(1.0) * 0.1 };
        (lo - pad, hi + pad)
    }
}

fn draw_panel_dispatch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
) -> std::result::Result<(), String> {
    let in_x = |x: f64| p.x_range.is_none_or(|[lo, hi]| x >= lo && x <= hi);
    let xs = match p.x_range {
        Some([lo, hi]) => (lo, hi),
        None => range(p.lines.iter().flat_map(|l| l.x.iter().copied()), p.log_x),
    };
    let ys = match p.y_range {
        Some([lo, hi]) => (lo, hi),
        None => range(
            p.lines
                .iter()
                .flat_map(|l| l.x.iter().zip(&l.y))
                .filter(|(x, _)| in_x(**x))
                .map(|(_, y)| *y)
                .filter(|y| p.y_min.is_none_or(|m| *y >= m)),
            p.log_y,
        ),
    };
    let spans = (xs.1 - xs.0, ys.1 - ys.0);
    match (p.log_x, p.log_y) {
        (false, false) => draw_panel(area, p, xs.0..xs.1, ys.0..ys.1, spans),
        (true, false) => draw_panel(area, p, (xs.0..xs.1).log_scale(), ys.0..ys.1, spans),
        (false, true) => draw_panel(area, p, xs.0..xs.1, (ys.0..ys.1).log_scale(), spans),
        (true, true) => {
            draw_panel(area, p, (xs.0..xs.1).log_scale(), (ys.0..ys.1).log_scale(), spans)
        }
    }
}

fn sci(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e4).contains(&a) {
        // three significant digits, trailing zeros of the mantissa dropped: 2.5e-5, 1e-6
        let t = format!("{v:.2e}");
        let (m, e) = t.split_once('e').unwrap_or((&t, "0"));
        let m = if m.contains('.') { m.trim_end_matches('0').trim_end_matches('.') } else { m };
        format!("{m}e{e}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The name of category `v` when `v` is (to 1e-9) one of the integers 0, 1, ..., else none.
fn category_label(names: &[String], v: f64) -> String {
    let k = v.round();
    if (v - k).abs() > 1e-9 || k < 0.0 {
        return String::new();
    }
    names.get(k as usize).cloned().unwrap_or_default()
}

/// `v` to `digits` significant digits: fixed notation from 1e-3 to 1e5, else scientific.
fn significant(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let magnitude = v.abs().log10().floor() as i32;
    if (-3..5).contains(&magnitude) {
        let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.*e}", digits - 1)
    }
}

/// Tick label of a linear axis spanning `span`: a tick computed as 3e-17 on a 0.3 wide axis
/// is zero.
fn sci_linear(v: f64, span: f64) -> String {
    if v.abs() < 1e-9 * span { "0".into() } else { sci(&v) }
}

/// Tick label of a logarithmic axis: only 1, 2 and 5 times a power of ten are labelled.
fn sci_log(v: &f64) -> String {
    if *v <= 0.0 {
        return String::new();
    }
    let m = *v / 10f64.powf(v.log10().floor());
    if [1.0, 2.0, 5.0, 10.0].iter().any(|k| (m - k).abs() < 1e-6 * k) {
        sci(v)
    } else {
        String::new()
    }
}

/// Lines with more points than this are drawn as a pixel-column envelope ([`envelope`]).
const DENSE: usize = 1500;

/// Pixel-column envelope of a dense line, from its points in backend pixels: one
/// `(x, y_min, y_max)` per column, each column also spanning the last point of the column
/// just left of it, so adjacent columns touch (sparse stretches are left to the line). Drawn as one-pixel-wide bars this is the
/// oscilloscope picture of a series with more points than pixels; it sidesteps plotters'
/// line rasterizer, which drops pixels of near-vertical segments.
fn envelope(px: &[(i32, i32)]) -> Vec<(i32, i32, i32)> {
    let mut out: Vec<(i32, i32, i32)> = Vec::new();
    let mut last: Option<(i32, i32)> = None;
    for &(x, y) in px {
        match out.last_mut() {
            Some(col) if col.0 == x => {
                col.1 = col.1.min(y);
                col.2 = col.2.max(y);
            }
            _ => {
                let (lo, hi) = match last {
                    Some((lx, ly)) if (x - lx).abs() == 1 => (ly.min(y), ly.max(y)),
                    _ => (y, y),
                };
                out.push((x, lo, hi));
            }
        }
        last = Some((x, y));
    }
    out
}

fn draw_panel<DB, X, Y>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
    x: X,
    y: Y,
    spans: (f64, f64),
) -> std::result::Result<(), String>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let body = area.titled(&p.title, ("sans-serif", 19)).map_err(e)?;
    let mut entries: Vec<LegendEntry> = p
        .lines
        .iter()
        .filter(|l| !l.label.is_empty())
        .map(|l| LegendEntry {
            label: l.label.clone(),
            colour: colour(l.colour),
            mark: l.style.into(),
        })
        .collect();
    if let Some((_, label)) = &p.shade_x {
        entries.push(LegendEntry { label: label.clone(), colour: SHADE, mark: Mark::Box });
    }
    let body = legend_strip(&body, &entries, 14)?;
    let mut chart = ChartBuilder::on(&body)
        .margin(10)
        .x_label_area_size(48)
        .y_label_area_size(78)
        .build_cartesian_2d(x, y)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(&p.x_label)
        .y_desc(&p.y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .x_label_formatter(&|v| match &p.x_categories {
            Some(names) => category_label(names, *v),
            None if p.log_x => sci_log(v),
            None => sci_linear(*v, spans.0),
        })
        .y_label_formatter(&|v| if p.log_y { sci_log(v) } else { sci_linear(*v, spans.1) })
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    if let Some(([lo, hi], _)) = &p.shade_x {
        let (y0, y1) = (chart.y_range().start, chart.y_range().end);
        let band = Rectangle::new([(*lo, y0), (*hi, y1)], SHADE.filled());
        chart.draw_series(std::iter::once(band)).map_err(e)?;
    }
    for line in &p.lines {
        draw_line(&mut chart, &body, line, visible_points(p, line))?;
    }
    Ok(())
}

/// The fill of a shaded band.
const SHADE: RGBColor = RGBColor(236, 239, 246);

/// How a legend entry is marked.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mark {
    /// A solid line sample.
    Line,
    /// A dashed line sample.
    Dashed,
    /// A dot.
    Dot,
    /// A filled box (bars, shaded bands).
    Box,
}

impl From<LineStyle> for Mark {
    fn from(s: LineStyle) -> Self {
        match s {
            LineStyle::Solid => Mark::Line,
            LineStyle::Dashed => Mark::Dashed,
            LineStyle::Points => Mark::Dot,
        }
    }
}

/// One entry of a legend strip.
struct LegendEntry {
    label: String,
    colour: RGBColor,
    mark: Mark,
}

/// Draws the entries in rows across the top of `area`, outside the data, and returns the
/// area below them (`area` itself when there is none).
fn legend_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    font_px: u32,
) -> std::result::Result<DrawingArea<DB, Shift>, String> {
    if entries.is_empty() {
        return Ok(area.clone());
    }
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let font = TextStyle::from(("sans-serif", font_px).into_font()).color(&BLACK);
    let (width, _) = area.dim_in_pixel();
    let (left, sample, gap, row_h) = (88i32, 24i32, 18i32, font_px as i32 + 8);
    // place the entries in rows
    let mut placed = Vec::new();
    let (mut x, mut row) = (left, 0i32);
    for entry in entries {
        let (tw, _) = area.estimate_text_size(&entry.label, &font).map_err(e)?;
        let w = sample + 6 + tw as i32;
        if x > left && x + w > width as i32 - 10 {
            x = left;
            row += 1;
        }
        placed.push((entry, x, row));
        x += w + gap;
    }
    let (strip, rest) = area.split_vertically((row + 1) * row_h + 4);
    for (entry, x, row) in placed {
        let y = row * row_h + row_h / 2 + 2;
        let c = entry.colour;
        match entry.mark {
            Mark::Line => {
                strip.draw(&PathElement::new(vec![(x, y), (x + sample, y)], c.stroke_width(3)))
            }
            Mark::Dashed => {
                for k in 0..3 {
                    let x0 = x + k * 9;
                    strip
                        .draw(&PathElement::new(vec![(x0, y), (x0 + 5, y)], c.stroke_width(3)))
                        .map_err(e)?;
                }
                Ok(())
            }
            Mark::Dot => strip.draw(&Circle::new((x + sample / 2, y), 4, c.filled())),
            Mark::Box => {
                strip.draw(&Rectangle::new([(x + 4, y - 6), (x + sample - 4, y + 6)], c.filled()))
            }
        }
        .map_err(e)?;
        let text = Text::new(
            entry.label.clone(),
            (x + sample + 6, y - font_px as i32 / 2 - 1),
            font.clone(),
        );
        strip.draw(&text).map_err(e)?;
    }
    Ok(rest)
}

/// The finite points of `line` that the panel's axes can show (positive on log axes).
fn visible_points(p: &Panel, line: &Line) -> Vec<(f64, f64)> {
    line.x
        .iter()
        .zip(&line.y)
        .filter(|(a, b)| {
            a.is_finite() && b.is_finite() && (!p.log_x || **a > 0.0) && (!p.log_y || **b > 0.0)
        })
        .filter(|(a, _)| p.x_range.is_none_or(|[lo, hi]| **a >= lo && **a <= hi))
        .map(|(a, b)| (*a, *b))
        .collect()
}

/// Draws one line of a panel in its style (a dashed line stays dashed however dense, so a
/// curve drawn over another one shows both).
fn draw_line<'a, DB, X, Y>(
    chart: &mut Chart<'a, DB, X, Y>,
    area: &DrawingArea<DB, Shift>,
    line: &Line,
    pts: Vec<(f64, f64)>,
) -> std::result::Result<(), String>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let c = colour(line.colour);
    if pts.len() > DENSE && line.style == LineStyle::Solid {
        draw_dense(chart, area, line, pts)?;
    } else {
        match line.style {
            LineStyle::Solid => {
                chart.draw_series(LineSeries::new(pts, c.stroke_width(2))).map_err(e)?
            }
            LineStyle::Dashed => {
                chart.draw_series(DashedLineSeries::new(pts, 8, 5, c.stroke_width(2))).map_err(e)?
            }
            LineStyle::Points => chart
                .draw_series(pts.into_iter().map(|q| Circle::new(q, 4, c.filled())))
                .map_err(e)?,
        };
    }
    Ok(())
}

/// A dense line: plotters' rasterizer drops pixels of near-vertical segments, so its
/// pixel-column envelope ([`envelope`]) is filled and the line drawn over it.
fn draw_dense<'c, 'a, DB, X, Y>(
    chart: &'c mut Chart<'a, DB, X, Y>,
    area: &DrawingArea<DB, Shift>,
    line: &Line,
    pts: Vec<(f64, f64)>,
) -> std::result::Result<&'c mut SeriesAnno<'a, DB>, String>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let c = colour(line.colour);
    let base = area.get_base_pixel();
    let px: Vec<(i32, i32)> = pts.iter().map(|q| chart.backend_coord(q)).collect();
    let style = if line.style == LineStyle::Dashed { c.mix(0.6) } else { c.mix(1.0) };
    for (x, lo, hi) in envelope(&px) {
        let r = Rectangle::new(
            [(x - base.0, lo - base.1), (x + 1 - base.0, hi + 1 - base.1)],
            style.filled(),
        );
        area.draw(&r).map_err(e)?;
    }
    chart.draw_series(LineSeries::new(pts, style.stroke_width(1))).map_err(e)
}

impl BarFigure {
    /// Writes `<base>.png` and `<base>.svg` (the values behind them: [`BarFigure::to_csv`]).
    pub fn write(&self, base: &str) -> Result<()> {
        write_png_svg(self, base)
    }
}

impl Figure {
    /// Writes `<base>.png` and `<base>.svg` of either kind.
    pub fn write(&self, base: &str) -> Result<()> {
        match self {
            Figure::Line(f) => f.write(base),
            Figure::Bar(f) => f.write(base),
        }
    }
}

impl Draw for BarFigure {
    fn dims(&self) -> (u32, u32) {
        (1100, 620)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> std::result::Result<(), String> {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let n = self.categories.len().max(1) as f64;
        let vals = self.series.iter().flat_map(|(_, v)| v.iter().copied());
        let (lo, hi) = range(vals.chain([if self.log_y { f64::NAN } else { 0.0 }]), self.log_y);
        // headroom for the value printed over each bar
        let hi = if self.log_y { hi * (hi / lo).powf(0.08) } else { hi + 0.08 * (hi - lo) };
        if self.log_y {
            self.draw_with(root, 0.0..n, (lo..hi).log_scale(), lo)
        } else {
            self.draw_with(root, 0.0..n, lo.min(0.0)..hi, 0.0)
        }
    }
}

impl BarFigure {
    fn draw_with<DB, Y>(
        &self,
        root: &DrawingArea<DB, Shift>,
        x: std::ops::Range<f64>,
        y: Y,
        base: f64,
    ) -> std::result::Result<(), String>
    where
        DB: DrawingBackend,
        Y: AsRangedCoord<Value = f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let body = root.titled(&self.title, ("sans-serif", 24)).map_err(e)?;
        let entries: Vec<LegendEntry> = self
            .series
            .iter()
            .enumerate()
            .map(|(i, (l, _))| LegendEntry { label: l.clone(), colour: colour(i), mark: Mark::Box })
            .collect();
        let body = legend_strip(&body, &entries, 15)?;
        let mut chart = ChartBuilder::on(&body)
            .margin(14)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(x, y)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .y_desc(&self.y_label)
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .x_labels(0)
            .y_label_formatter(&sci)
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(e)?;
        self.draw_category_labels(root, &chart, base)?;
        self.draw_bars(&mut chart, base)
    }

    /// The category names under their groups, centred.
    fn draw_category_labels<'a, DB, X, Y>(
        &self,
        root: &DrawingArea<DB, Shift>,
        chart: &Chart<'a, DB, X, Y>,
        base: f64,
    ) -> std::result::Result<(), String>
    where
        DB: DrawingBackend + 'a,
        X: Ranged<ValueType = f64>,
        Y: Ranged<ValueType = f64>,
    {
        let label_style = TextStyle::from(("sans-serif", 17).into_font()).color(&BLACK).pos(
            plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Center,
                plotters::style::text_anchor::VPos::Top,
            ),
        );
        let ymin_px = chart.backend_coord(&(0.0, base)).1;
        for (i, name) in self.categories.iter().enumerate() {
            let (px, _) = chart.backend_coord(&(i as f64 + 0.5, base));
            root.draw(&Text::new(name.clone(), (px, ymin_px + 8), label_style.clone()))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    /// One group of bars per category, one bar per series, from `base` up (or down).
    fn draw_bars<'a, DB, X, Y>(
        &self,
        chart: &mut Chart<'a, DB, X, Y>,
        base: f64,
    ) -> std::result::Result<(), String>
    where
        DB: DrawingBackend + 'a,
        X: Ranged<ValueType = f64>,
        Y: Ranged<ValueType = f64>,
    {
        let k = self.series.len().max(1) as f64;
        let width = 0.8 / k;
        let value_style = TextStyle::from(("sans-serif", 11).into_font()).color(&BLACK).pos(
            plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Center,
                plotters::style::text_anchor::VPos::Bottom,
            ),
        );
        for (s, (_, values)) in self.series.iter().enumerate() {
            let c = colour(s);
            let x0 = |i: usize| i as f64 + 0.1 + s as f64 * width;
            let bars = values.iter().enumerate().map(|(i, v)| {
                Rectangle::new([(x0(i), base), (x0(i) + width * 0.92, *v)], c.filled())
            });
            chart.draw_series(bars).map_err(|e| e.to_string())?;
            let labels = values.iter().enumerate().map(|(i, v)| {
                Text::new(significant(*v, 3), (x0(i) + width * 0.46, *v), value_style.clone())
            });
            chart.draw_series(labels).map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelope_spans_each_column_and_joins_columns() {
        let px = [(0, 5), (0, 9), (0, 7), (1, 2), (1, 3), (3, 10), (3, 10)];
        // column 1 starts from column 0's last point (7); column 3 is not adjacent to 1
        assert_eq!(envelope(&px), vec![(0, 5, 9), (1, 2, 7), (3, 10, 10)]);
        let dense: Vec<(i32, i32)> = (0..10_000).map(|k| (k / 20, (k * 7919) % 300)).collect();
        let e = envelope(&dense);
        assert_eq!(e.len(), 500);
        for (x, y) in &dense {
            let c = e[*x as usize];
            assert!(c.1 <= *y && *y <= c.2);
        }
        assert!(e.windows(2).all(|w| w[1].1 <= w[0].2 && w[0].1 <= w[1].2), "columns touch");
    }

    #[test]
    fn tick_labels() {
        assert_eq!(sci_linear(-3e-17, 0.3), "0");
        assert_eq!(sci_linear(-3e-17, 1e-15), "-3e-17");
        assert_eq!(sci_log(&1e-15), "1e-15");
        assert_eq!(sci(&0.05), "0.05");
        assert_eq!(sci(&2.5e-5), "2.5e-5");
        assert_eq!(sci(&-1e-6), "-1e-6");
        assert_eq!(sci(&12000.0), "1.2e4");
        assert_eq!(sci_log(&0.02), "0.02");
        assert_eq!(sci_log(&0.03), "");
        assert_eq!(sci_log(&1e-6), "1e-6");
        let names = ["quasi-static".to_string(), "full".to_string()];
        assert_eq!(category_label(&names, 1.0), "full");
        assert_eq!(category_label(&names, 0.5), "");
        assert_eq!(category_label(&names, 2.0), "");
        assert_eq!(category_label(&names, -1.0), "");
        assert_eq!(significant(0.012345, 3), "0.0123");
        assert_eq!(significant(4.6712, 3), "4.67");
        assert_eq!(significant(1234.5, 3), "1234");
        assert_eq!(significant(43631.0, 3), "43631");
        assert_eq!(significant(2.5e-5, 3), "2.50e-5");
        assert_eq!(significant(-0.5, 3), "-0.500");
    }
}
