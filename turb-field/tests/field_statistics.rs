//! The field's records against oracles that do not use the generator: each bound is the
//! sampling error of the estimate, derived from the record length and the spectra.
//!
//! - One point: the Welch PSD of u, v, w against the MIL-F-8785C spectra (low-altitude, so
//!   per component) within the Welch bound; the sample variance against the generator's
//!   prediction within its standard error, and the prediction against sigma^2 less the
//!   spectrum's tail above the Nyquist frequency (quadrature of the MIL spectrum).
//! - Two points: zero-lag covariances at lateral separations 0.1 L to 2 L (and one
//!   oblique) against the tensor `R_ij = sigma^2 [g delta + (f - g) e e]` of the closed forms
//!   less the cross-spectrum's tail; cross-spectra against `S = G_ij / V`; a separation
//!   along the path is the delay `d_x / V`.
//!
//! Standard errors: for a Gaussian process sampled over `T` s, a sample covariance of
//! channels `p`, `q` has variance `(2 pi / T) int (S_pp S_qq + |S_pq|^2) dw`
//! `<= (2 pi / T) int 2 S_pp S_qq dw` (two-sided, all `w`), evaluated on the generator's
//! grid from the MIL spectra; bounds are 5 of them (a false failure about 1 in 10^6 a
//! check).

use num_complex::Complex;
use std::f64::consts::PI;
use turb_analysis::{Detrend, ValidWelch, WelchParams};
use turb_field::synthesis::Diagnostics;
use turb_field::{FieldSettings, Point, Points, ValidField};
use turb_lti_sim::NoiseSource;
use turb_spectra::{
    Component, LengthUnit, Model, Specification, Spectra, TurbulenceParams, ValidTurbulence,
    VonKarmanConstant,
};

fn field(
    model: Model,
    params: TurbulenceParams,
    points: Vec<Point>,
    v: f64,
    dt: f64,
    n: usize,
) -> ValidField {
    let turbulence = ValidTurbulence { model, params, airspeed: v };
    let noise = NoiseSource::new(11, "field-statistics");
    ValidField::new(
        turbulence,
        Points::new(points).unwrap(),
        (dt, n),
        noise,
        &FieldSettings::default(),
    )
    .unwrap()
}

/// Realizations `0 .. lanes` of `f`'s whole record, each `samples x channels` (row-major).
fn lanes_of(f: &ValidField, lanes: usize) -> Vec<Vec<f64>> {
    let mut recs = vec![vec![0.0; f.samples() * f.channels()]; lanes];
    let mut refs: Vec<&mut [f64]> = recs.iter_mut().map(|b| b.as_mut_slice()).collect();
    f.streams(0, lanes).unwrap().fill_lanes(&mut refs).unwrap();
    recs
}

/// The MIL-F-8785C low-altitude turbulence at `altitude_ft` with W20 = 25.3 ft/s (15 kt)
/// and span `span_ft`.
fn low_altitude(altitude_ft: f64, span_ft: f64) -> TurbulenceParams {
    TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        altitude_ft,
        25.3,
        span_ft,
        LengthUnit::Feet,
    )
    .unwrap()
}

/// Band means of `est` and `target` over bins with `lo <= w < hi` rad/s, and the count.
fn band(freq_hz: &[f64], est: &[f64], target: &[f64], (lo, hi): (f64, f64)) -> (f64, f64, usize) {
    let idx: Vec<usize> =
        (0..freq_hz.len()).filter(|&k| (lo..hi).contains(&(2.0 * PI * freq_hz[k]))).collect();
    let m = idx.len().max(1) as f64;
    let e = idx.iter().map(|&k| est[k]).sum::<f64>() / m;
    let t = idx.iter().map(|&k| target[k]).sum::<f64>() / m;
    (e, t, idx.len())
}

/// The Welch PSD of `x` against `target` (one-sided per rad/s) in `bands` 1/5-decade bands
/// from 0.1 rad/s, each within five standard deviations of its band mean.
fn assert_psd_bands(
    welch: &ValidWelch,
    x: &[f64],
    target: impl Fn(f64) -> f64,
    bands: usize,
    label: &str,
) {
    let rel_var = welch.psd_relative_variance().unwrap();
    let est = welch.psd(x).unwrap();
    let per_rad: Vec<f64> = est.values.iter().map(|v| v / (2.0 * PI)).collect();
    let theory: Vec<f64> = est.frequency_hz.iter().map(|f| target(2.0 * PI * f)).collect();
    for j in 0..bands {
        let lo = 0.1 * 10f64.powf(j as f64 / 5.0);
        let (e, th, m) = band(&est.frequency_hz, &per_rad, &theory, (lo, lo * 10f64.powf(0.2)));
        let bound = 5.0 * (rel_var / welch.independent_bins(m)).sqrt();
        assert!(
            (e / th - 1.0).abs() < bound,
            "{label} band from {lo:.3} rad/s: {e} vs {th} (bound {bound})"
        );
    }
}

/// `int_a^b h(w) dw` on a log grid (the spectra span decades).
fn log_integral(h: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let n = 20_000;
    let (la, lb) = (a.ln(), b.ln());
    let d = (lb - la) / n as f64;
    (0..=n)
        .map(|k| {
            let w = (la + k as f64 * d).exp();
            (if k == 0 || k == n { 0.5 } else { 1.0 }) * h(w) * w
        })
        .sum::<f64>()
        * d
}

#[test]
fn one_point_has_the_mil_spectra_and_variance() {
    let (v, dt, n) = (50.0, 0.05, 1 << 17);
    let p = low_altitude(100.0, 30.0);
    let mil = Spectra::new(Model::VonKarman, p).with_constant(VonKarmanConstant::Exact);
    let f = field(Model::VonKarman, p, vec![Point::new("hub", [0.0; 3])], v, dt, n);
    let rec = f.record(0).unwrap();
    assert_eq!(rec.diagnostics, Diagnostics::default(), "one point is positive definite");
    let welch = WelchParams::new(1.0 / dt).nperseg(2048).detrend(Detrend::None).check(n).unwrap();
    let nyquist = PI / dt;
    for (i, comp) in [Component::U, Component::V, Component::W].into_iter().enumerate() {
        let x = rec.channel(0, i);
        // the prediction against sigma^2 less the tail above Nyquist
        let target = |w: f64| mil.temporal(comp, w, v).unwrap();
        let tail = log_integral(target, nyquist, nyquist * 1e6);
        let sigma2 = p.sigma()[i].powi(2);
        let predicted = f.covariance(i, i, 0.0);
        assert!(
            (predicted - (sigma2 - tail)).abs() < 2e-3 * sigma2,
            "{comp:?}: predicted {predicted}, sigma^2 - tail {}",
            sigma2 - tail
        );
        // the sample variance within 5 standard errors
        let sample = x.iter().map(|a| a * a).sum::<f64>() / n as f64;
        let t = n as f64 * dt;
        let se = (2.0 * PI / t * log_integral(|w| target(w).powi(2), 1e-6, nyquist)).sqrt();
        assert!(
            (sample - predicted).abs() < 5.0 * se,
            "{comp:?}: variance {sample} vs {predicted} (se {se})"
        );
        // the Welch PSD in 1/5-decade bands, 0.1 to 40 rad/s
        assert_psd_bands(&welch, &x, target, 14, &format!("{comp:?}"));
    }
}

/// `2 int_kn^inf Re G_ij(k1, d) dk1`: the part of `R_ij(d)` above the Nyquist wavenumber.
fn tail(
    f: &turb_field::isotropic::Isotropic,
    kn: f64,
    d: (f64, f64),
    (i, j): (usize, usize),
) -> f64 {
    2.0 * log_integral(|k| f.cross_spectrum(k, d)[i][j].re, kn, kn * 1e6)
}

#[test]
fn two_points_have_the_isotropic_correlations_and_cross_spectra() {
    let (sigma, l, v, dt, n) = (5.0, 200.0, 60.0, 0.1, 1 << 16);
    let lanes = 4;
    let p = TurbulenceParams::isotropic(Specification::MilF8785C, sigma, l, 30.0, LengthUnit::Feet)
        .unwrap();
    let lateral = [0.1, 0.5, 1.0, 2.0];
    let mut points = vec![Point::new("c", [0.0; 3])];
    points.extend(lateral.iter().map(|r| Point::new(format!("y{r}"), [0.0, r * l, 0.0])));
    points.push(Point::new("oblique", [0.0, 0.5 * l, 0.5 * l]));
    points.push(Point::new("ahead", [v * 1.0, 0.0, 0.0]));
    let f = field(Model::VonKarman, p, points.clone(), v, dt, n);
    let iso = f.spectra().components()[0];
    let c = f.channels();
    let bufs = lanes_of(&f, lanes);
    let chan = |lane: usize, ch: usize| -> Vec<f64> {
        bufs[lane].iter().skip(ch).step_by(c).copied().collect()
    };
    let kn = PI / (dt * v);
    let t_total = (n * lanes) as f64 * dt;
    // the one-point two-sided spectra on a fine grid, for the standard errors
    let mil = Spectra::new(Model::VonKarman, p).with_constant(VonKarmanConstant::Exact);
    let two_sided = |comp: Component, w: f64| mil.temporal(comp, w, v).unwrap() / 2.0;
    let comps = [Component::U, Component::V, Component::W];
    let se = |i: usize, j: usize| {
        let int = 2.0
            * log_integral(
                |w| 2.0 * two_sided(comps[i], w) * two_sided(comps[j], w),
                1e-6,
                PI / dt,
            );
        (2.0 * PI / t_total * int).sqrt()
    };
    let sample_cov = |p: usize, q: usize| -> f64 {
        (0..lanes)
            .map(|r| chan(r, p).iter().zip(chan(r, q)).map(|(a, b)| a * b).sum::<f64>())
            .sum::<f64>()
            / (n * lanes) as f64
    };
    for (a, point) in points.iter().enumerate().skip(1).take(lateral.len() + 1) {
        let d = (point.offset[1], point.offset[2]);
        for (i, j) in [(0, 0), (1, 1), (2, 2), (1, 2)] {
            let oracle = iso.correlation(point.offset)[i][j] - tail(&iso, kn, d, (i, j));
            let predicted = f.covariance(i, 3 * a + j, 0.0);
            assert!(
                (predicted - oracle).abs() < 2e-3 * sigma * sigma,
                "{} ({i}, {j}): predicted {predicted}, closed form less tail {oracle}",
                point.name
            );
            let sample = sample_cov(i, 3 * a + j);
            let bound = 5.0 * se(i, j);
            assert!(
                (sample - oracle).abs() < bound,
                "{} ({i}, {j}): sample covariance {sample} vs {oracle} (bound {bound})",
                point.name
            );
        }
    }
    // cross-spectra of c and y0.5 against S = G / V, by Welch
    for i in [0, 1, 2] {
        check_cross_spectrum(&f, &bufs, (i, 3 * 2 + i), &format!("S_(c {i}),(y0.5 {i})"));
    }
    // along the path: the point ahead leads by d_x / V = 1 s = 10 samples
    let ahead = points.len() - 1;
    for i in 0..3 {
        let var = sample_cov(i, i);
        let lagged = |lag: usize| -> f64 {
            (0..lanes)
                .map(|r| {
                    let (x0, x1) = (chan(r, i), chan(r, 3 * ahead + i));
                    (0..n - lag).map(|k| x1[k] * x0[k + lag]).sum::<f64>() / (n - lag) as f64
                })
                .sum::<f64>()
                / lanes as f64
        };
        let (before, at, after) = (lagged(9), lagged(10), lagged(11));
        // the cross-fade's factor at 1 s in a block of T_b s is at least cos(pi / T_b)
        let floor = (PI * 1.0 / (f.block() as f64 * dt)).cos();
        assert!(at / var > floor - 1e-3, "component {i}: correlation at the delay {}", at / var);
        assert!(at > before && at > after, "component {i}: the peak is at the delay");
    }
}

#[test]
fn one_point_predicts_the_variance_turb_gust_fft_predicts() {
    // both Riemann sums of one spectrum below Nyquist (the field's with a = L / c exactly, the
    // gust's with the specification's 1.339: 1e-4 apart) on different grids; the gust's FFT
    // leaves out the DC bin, [0, dw / 2) of the one-sided spectrum, which the field keeps
    let p = low_altitude(100.0, 30.0);
    let (v, dt, n) = (50.0, 0.05, 1 << 16);
    for model in [Model::Dryden, Model::VonKarman] {
        let f = field(model, p, vec![Point::new("hub", [0.0; 3])], v, dt, 10);
        let gust = turb_filters::GustConfig::new(model, p, v, dt)
            .method(turb_filters::Method::Fft)
            .check()
            .unwrap();
        let predicted = gust.predicted_variance(n).unwrap();
        let mil = Spectra::new(model, p);
        let dc_bin = PI / (n as f64 * dt);
        for (i, comp) in [Component::U, Component::V, Component::W].into_iter().enumerate() {
            let ours = f.covariance(i, i, 0.0);
            let theirs = predicted[i] + mil.temporal(comp, 0.0, v).unwrap() * dc_bin;
            assert!((ours / theirs - 1.0).abs() < 1e-3, "{model:?} {comp:?}: {ours} vs {theirs}");
        }
    }
}

/// The Welch cross-spectrum of channels `p`, `q` of `lanes` records against
/// `2 (2 pi) S_pq(w)` per Hz in quarter-decade bands from 0.05 rad/s, within five standard
/// deviations of a band mean (`|C - C_true|^2` has mean `P_p P_q / K_eff` per bin).
fn check_cross_spectrum(f: &ValidField, recs: &[Vec<f64>], (p, q): (usize, usize), label: &str) {
    let (c, dt) = (f.channels(), f.dt());
    let chan =
        |r: &Vec<f64>, ch: usize| -> Vec<f64> { r.iter().skip(ch).step_by(c).copied().collect() };
    let n = recs[0].len() / c;
    let welch = WelchParams::new(1.0 / dt).nperseg(1024).detrend(Detrend::None).check(n).unwrap();
    let rel_var = welch.psd_relative_variance().unwrap();
    let mut est = vec![Complex::new(0.0, 0.0); 513];
    let mut freq = vec![];
    for r in recs {
        let s = welch.csd(&chan(r, p), &chan(r, q)).unwrap();
        est.iter_mut().zip(&s.values).for_each(|(e, v)| *e += v / recs.len() as f64);
        freq = s.frequency_hz;
    }
    let sp = f.spectra();
    let per_hz = |w: f64| 4.0 * PI * sp.spectrum((p / 3, p % 3), (q / 3, q % 3), w);
    let auto = |ch: usize, w: f64| 4.0 * PI * sp.one_point(ch % 3, w);
    for j in 0..10 {
        let lo = 0.15 * 10f64.powf(j as f64 / 4.0);
        let hi = lo * 10f64.powf(0.25);
        let sel: Vec<usize> =
            (0..freq.len()).filter(|&k| (lo..hi).contains(&(2.0 * PI * freq[k]))).collect();
        let m = sel.len() as f64;
        let e: Complex<f64> = sel.iter().map(|&k| est[k]).sum::<Complex<f64>>() / m;
        let t: Complex<f64> =
            sel.iter().map(|&k| per_hz(2.0 * PI * freq[k])).sum::<Complex<f64>>() / m;
        let scale = sel
            .iter()
            .map(|&k| (auto(p, 2.0 * PI * freq[k]) * auto(q, 2.0 * PI * freq[k])).sqrt())
            .sum::<f64>()
            / m;
        let bound = 5.0
            * scale
            * (rel_var / (recs.len() as f64 * welch.independent_bins(sel.len()))).sqrt();
        assert!((e - t).norm() < bound, "{label} from {lo:.3} rad/s: {e} vs {t} (bound {bound})");
    }
}

#[test]
fn low_altitude_fields_have_their_cross_spectra_for_each_coherence() {
    // per component (real matrices without delays, complex with one), shared IEC and
    // Davenport coherence: the sampled cross-spectra and zero-lag covariances are the model's
    let p = low_altitude(60.0, 10.0);
    let (v, dt, n, lanes) = (40.0, 0.05, 1 << 15, 4);
    let lateral = vec![Point::new("a", [0.0; 3]), Point::new("b", [0.0, 20.0, 0.0])];
    let mut ahead = lateral.clone();
    ahead.push(Point::new("c", [30.0, 10.0, 0.0]));
    for (coherence, points) in [
        (turb_field::CoherenceModel::Isotropic, lateral.clone()),
        (turb_field::CoherenceModel::Isotropic, ahead.clone()),
        (turb_field::CoherenceModel::Iec, lateral),
        (turb_field::CoherenceModel::Davenport, ahead),
    ] {
        let turbulence = ValidTurbulence { model: Model::VonKarman, params: p, airspeed: v };
        let settings = FieldSettings { coherence, ..FieldSettings::default() };
        let pts = Points::new(points.clone()).unwrap();
        let f = ValidField::new(turbulence, pts, (dt, n), NoiseSource::new(2, "cross"), &settings)
            .unwrap();
        let recs = lanes_of(&f, lanes);
        let last = points.len() - 1;
        if coherence == turb_field::CoherenceModel::Iec {
            // the IEC formula written out: exp(-12 sqrt((f r / V)^2 + (0.12 r / L_u)^2)), r = 20 ft
            for w in [0.1, 1.0, 10.0] {
                let (r, f_hz) = (20.0, w / (2.0 * PI));
                let iec = (-12.0
                    * ((f_hz * r / v).powi(2) + (0.12 * r / p.length()[0]).powi(2)).sqrt())
                .exp();
                for i in 0..3 {
                    let coh =
                        f.spectra().spectrum((0, i), (1, i), w).re / f.spectra().one_point(i, w);
                    assert!(
                        (coh - iec).abs() < 1e-12,
                        "IEC coherence at {w} rad/s: {coh} vs {iec}"
                    );
                }
            }
        }
        for i in 0..3 {
            let label = format!("{coherence:?} with {} points, component {i}", points.len());
            check_cross_spectrum(&f, &recs, (i, 3 * last + i), &label);
        }
    }
}

#[test]
fn whole_records_have_the_isotropic_covariances() {
    // 64 realizations of a record that fits one block: zero-lag covariances of the three
    // components at 0.15 L across the flow against the closed forms less the tail, within
    // five standard errors of the pooled estimate
    let (sigma, l, v, dt, n, lanes) = (5.0, 200.0, 60.0, 0.1, 1500, 64);
    let p = TurbulenceParams::isotropic(Specification::MilF8785C, sigma, l, 30.0, LengthUnit::Feet)
        .unwrap();
    let points = vec![Point::new("c", [0.0; 3]), Point::new("side", [0.0, 0.15 * l, 0.0])];
    let f = field(Model::VonKarman, p, points.clone(), v, dt, n);
    assert!(f.is_whole());
    let c = f.channels();
    let recs = lanes_of(&f, lanes);
    let iso = f.spectra().components()[0];
    let mil = Spectra::new(Model::VonKarman, p).with_constant(VonKarmanConstant::Exact);
    let comps = [Component::U, Component::V, Component::W];
    let t_total = (n * lanes) as f64 * dt;
    for (i, comp) in comps.into_iter().enumerate() {
        let oracle = iso.correlation(points[1].offset)[i][i]
            - tail(&iso, PI / (dt * v), (0.15 * l, 0.0), (i, i));
        let sample = recs
            .iter()
            .map(|r| (0..n).map(|k| r[k * c + i] * r[k * c + 3 + i]).sum::<f64>())
            .sum::<f64>()
            / (n * lanes) as f64;
        let s2 = |w: f64| (mil.temporal(comp, w, v).unwrap() / 2.0).powi(2);
        let se = (2.0 * PI / t_total * 2.0 * 2.0 * log_integral(s2, 1e-6, PI / dt)).sqrt();
        assert!((sample - oracle).abs() < 5.0 * se, "{comp:?}: {sample} vs {oracle} (se {se})");
    }
}

#[test]
fn the_finite_difference_gradient_has_the_closed_form_spectrum() {
    // (w(+y) - w(-y)) / 2y of the field, y = 0.05 L: its Welch PSD equals
    // (G_33(k1, 0) - G_33(k1, 2y)) / y^2 / V (one-sided per rad/s) within the Welch bound;
    // how that compares with the MIL p_g form is in docs/spatial-turbulence.md section 7
    let (sigma, l, v, dt, n) = (5.0, 200.0, 60.0, 0.1, 1 << 16);
    let y = 0.05 * l;
    let p =
        TurbulenceParams::isotropic(Specification::MilF8785C, sigma, l, 2.0 * y, LengthUnit::Feet)
            .unwrap();
    let points = vec![Point::new("left", [0.0, -y, 0.0]), Point::new("right", [0.0, y, 0.0])];
    let f = field(Model::VonKarman, p, points, v, dt, n);
    let rec = f.record(0).unwrap();
    let (left, right) = (rec.channel(0, 2), rec.channel(1, 2));
    let grad: Vec<f64> = left.iter().zip(&right).map(|(a, b)| (b - a) / (2.0 * y)).collect();
    let welch = WelchParams::new(1.0 / dt).nperseg(1024).detrend(Detrend::None).check(n).unwrap();
    let iso = f.spectra().components()[0];
    let closed = |w: f64| {
        let wn = iso.at(w / v);
        (wn.tensor((0.0, 0.0))[2][2].re - wn.tensor((2.0 * y, 0.0))[2][2].re) / (y * y) / v
    };
    assert_psd_bands(&welch, &grad, closed, 10, "the gradient");
}
