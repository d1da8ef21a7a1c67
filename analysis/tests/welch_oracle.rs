//! Welch / CSD / coherence against a naive-DFT oracle written here from the definitions
//! (independent of the crate: its own windows, segmenting, DFT sum and median), seeded
//! random data. Tolerance 1e-12 relative to the largest value: the naive DFT sums nfft
//! terms of O(1) (error ~ nfft * eps ~ 1e-13), the FFT is more accurate than that.

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;
use std::f64::consts::PI;
use turb_analysis::{Average, Detrend, Scaling, WelchParams, Window, coherence, csd, welch};

type C = num_complex::Complex<f64>;

fn window(w: Window, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let x = 2.0 * PI * k as f64 / n as f64;
            match w {
                Window::Hann => 0.5 * (1.0 - x.cos()),
                Window::Hamming => 0.54 - 0.46 * x.cos(),
                Window::Blackman => 0.42 - 0.5 * x.cos() + 0.08 * (2.0 * x).cos(),
                Window::Boxcar => 1.0,
            }
        })
        .collect()
}

fn detrend(seg: &[f64], d: Detrend) -> Vec<f64> {
    let n = seg.len() as f64;
    match d {
        Detrend::None => seg.to_vec(),
        Detrend::Constant => {
            let m = seg.iter().sum::<f64>() / n;
            seg.iter().map(|v| v - m).collect()
        }
        Detrend::Linear => {
            // normal equations for a + b i
            let (mut s1, mut st, mut stt, mut sx, mut stx) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for (i, &v) in seg.iter().enumerate() {
                let t = i as f64;
                s1 += 1.0;
                st += t;
                stt += t * t;
                sx += v;
                stx += t * v;
            }
            let b = (s1 * stx - st * sx) / (s1 * stt - st * st);
            let a = (sx - b * st) / s1;
            seg.iter().enumerate().map(|(i, v)| v - a - b * i as f64).collect()
        }
    }
}

fn dft(x: &[f64], nfft: usize) -> Vec<C> {
    (0..nfft)
        .map(|k| {
            x.iter()
                .enumerate()
                .map(|(n, &v)| {
                    let ang = -2.0 * PI * (k * n % nfft) as f64 / nfft as f64;
                    C::new(v * ang.cos(), v * ang.sin())
                })
                .sum()
        })
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) }
}

/// The oracle: conj(X) Y per segment, scaled, one-sided folded, averaged.
fn naive_csd(x: &[f64], y: &[f64], p: &WelchParams) -> Vec<C> {
    let nperseg = p.nperseg.min(x.len());
    let noverlap = p.noverlap.unwrap_or(nperseg / 2);
    let nfft = p.nfft.unwrap_or(nperseg);
    let w = window(p.window, nperseg);
    let scale = match p.scaling {
        Scaling::Density => 1.0 / (p.fs_hz * w.iter().map(|v| v * v).sum::<f64>()),
        Scaling::Spectrum => 1.0 / w.iter().sum::<f64>().powi(2),
    };
    let step = nperseg - noverlap;
    let mut per_seg: Vec<Vec<C>> = Vec::new();
    let mut start = 0;
    while start + nperseg <= x.len() {
        let prep = |s: &[f64]| -> Vec<f64> {
            detrend(s, p.detrend).iter().zip(&w).map(|(a, b)| a * b).collect()
        };
        let xs = dft(&prep(&x[start..start + nperseg]), nfft);
        let ys = dft(&prep(&y[start..start + nperseg]), nfft);
        per_seg.push(xs.iter().zip(&ys).map(|(a, b)| a.conj() * b * scale).collect());
        start += step;
    }
    let nb = if p.onesided { nfft / 2 + 1 } else { nfft };
    let ns = per_seg.len();
    (0..nb)
        .map(|k| {
            let v = match p.average {
                Average::Mean => per_seg.iter().map(|s| s[k]).sum::<C>() / ns as f64,
                Average::Median => {
                    let bias = 1.0
                        + (1..=(ns - 1) / 2)
                            .map(|i| 1.0 / (2.0 * i as f64 + 1.0) - 1.0 / (2.0 * i as f64))
                            .sum::<f64>();
                    C::new(
                        median(per_seg.iter().map(|s| s[k].re).collect()),
                        median(per_seg.iter().map(|s| s[k].im).collect()),
                    ) / bias
                }
            };
            let fold = p.onesided && k != 0 && !(nfft.is_multiple_of(2) && k == nfft / 2);
            if fold { v * 2.0 } else { v }
        })
        .collect()
}

fn record(seed: u64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let x: Vec<f64> = (0..n)
        .map(|k| {
            rng.sample::<f64, _>(StandardNormal) + 0.3 * (0.05 * k as f64).sin() + 1e-3 * k as f64
        })
        .collect();
    let mut y = vec![0.0; n];
    for k in 1..n {
        y[k] = 0.6 * y[k - 1] + 0.5 * x[k] - 0.2 * x[k - 1] + 0.1 * rng.random_range(-1.0..1.0);
    }
    (x, y)
}

fn cases() -> Vec<WelchParams> {
    vec![
        WelchParams::new(1.0),
        WelchParams::new(100.0).nperseg(200).noverlap(50).nfft(256).window(Window::Hamming),
        WelchParams::new(10.0).nperseg(99).window(Window::Blackman).detrend(Detrend::Linear),
        WelchParams::new(2.0).nperseg(64).nfft(101).window(Window::Boxcar).detrend(Detrend::None),
        WelchParams::new(50.0).nperseg(128).scaling(Scaling::Spectrum),
        WelchParams::new(1.0).nperseg(100).average(Average::Median),
        WelchParams::new(1.0).nperseg(90).noverlap(89).average(Average::Median),
        WelchParams::new(4.0).nperseg(64).onesided(false),
        WelchParams::new(4.0).nperseg(63).onesided(false).average(Average::Median),
        WelchParams::new(1.0).nperseg(5000), // longer than the record: cut to N, one segment
    ]
}

fn assert_close(got: &[C], want: &[C], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    let scale = want.iter().map(|v| v.norm()).fold(0.0, f64::max);
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).norm() <= 1e-12 * scale, "{what} bin {k}: {g} vs {w}");
    }
}

#[test]
fn psd_and_csd_equal_the_naive_oracle() {
    let (x, y) = record(11, 1000);
    for p in cases() {
        let name = format!("{p:?}");
        let pxx = welch(&x, &p).unwrap();
        let oracle_xx = naive_csd(&x, &x, &p);
        let got: Vec<C> = pxx.values.iter().map(|&v| C::new(v, 0.0)).collect();
        assert_close(&got, &oracle_xx, &format!("psd {name}"));
        let oracle_xy = naive_csd(&x, &y, &p);
        let pxy = csd(&x, &y, &p).unwrap();
        assert_close(&pxy.values, &oracle_xy, &format!("csd {name}"));
        // coherence from the oracle's spectra: |Pxy|^2 / (Pxx Pyy), each ~1e-12 relative,
        // so the ratio is good to ~1e-11 wherever the spectra are not tiny.
        let coh = coherence(&x, &y, &p).unwrap();
        let oracle_yy = naive_csd(&y, &y, &p);
        for (k, c) in coh.values.iter().enumerate() {
            let want = oracle_xy[k].norm_sqr() / (oracle_xx[k].re * oracle_yy[k].re);
            assert!((c - want).abs() < 1e-10, "coherence {name} bin {k}: {c} vs {want}");
        }
    }
}

#[test]
fn identical_for_any_thread_count() {
    let (x, y) = record(21, 40_000);
    let v = WelchParams::new(1.0).nperseg(64).check(x.len()).unwrap();
    let one = v.clone().with_threads(1);
    let (p1, c1) = (one.psd(&x).unwrap(), one.csd(&x, &y).unwrap());
    for t in [2, 3, 7] {
        let vt = v.clone().with_threads(t);
        assert_eq!(vt.psd(&x).unwrap(), p1, "psd, {t} threads");
        assert_eq!(vt.csd(&x, &y).unwrap(), c1, "csd, {t} threads");
    }
}

#[test]
fn frequency_grid_matches_rfftfreq_and_fftfreq() {
    let (x, _) = record(1, 1000);
    let p = welch(&x, &WelchParams::new(100.0).nperseg(200).nfft(256)).unwrap();
    assert_eq!(p.frequency_hz.len(), 129);
    for (k, f) in p.frequency_hz.iter().enumerate() {
        assert_eq!(*f, k as f64 * 100.0 / 256.0);
    }
    let two = welch(&x, &WelchParams::new(4.0).nperseg(5).onesided(false)).unwrap();
    assert_eq!(two.frequency_hz, vec![0.0, 0.8, 1.6, -1.6, -0.8]);
}

#[test]
fn parseval_boxcar_no_overlap() {
    // Exact identity: with a boxcar window, no overlap and no detrend, the one-sided
    // density integrated over bins (sum * fs / nfft) equals the mean square over the
    // segments (the samples actually used).
    let (x, _) = record(5, 1024);
    let fs = 20.0;
    let p =
        WelchParams::new(fs).nperseg(128).noverlap(0).window(Window::Boxcar).detrend(Detrend::None);
    let s = welch(&x, &p).unwrap();
    let power: f64 = s.values.iter().sum::<f64>() * fs / 128.0;
    let ms = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
    assert!((power - ms).abs() < 1e-12 * ms, "{power} vs {ms}");
}

#[test]
fn sinusoid_power_with_spectrum_scaling() {
    // A sin(2 pi f0 t) on a bin centre: spectrum scaling shows A^2 / 2 at f0 for any window
    // whose periodic form has no leakage at that bin (Hann, boxcar).
    let (fs, n, k0, amp) = (64.0, 4096usize, 10usize, 3.0);
    let f0 = k0 as f64 * fs / 256.0;
    let x: Vec<f64> = (0..n).map(|i| amp * (2.0 * PI * f0 * i as f64 / fs).sin()).collect();
    for w in [Window::Hann, Window::Boxcar] {
        let s = welch(&x, &WelchParams::new(fs).nperseg(256).window(w).scaling(Scaling::Spectrum))
            .unwrap();
        assert!(
            (s.values[k0] - amp * amp / 2.0).abs() < 1e-12 * amp * amp,
            "{w:?}: {}",
            s.values[k0]
        );
    }
}

#[test]
fn bad_parameters_are_errors() {
    let x = vec![0.0; 100];
    assert!(welch(&x, &WelchParams::new(0.0)).is_err());
    assert!(welch(&x, &WelchParams::new(f64::NAN)).is_err());
    assert!(welch(&x, &WelchParams::new(1.0).nperseg(0)).is_err());
    assert!(welch(&x, &WelchParams::new(1.0).nperseg(50).noverlap(50)).is_err());
    assert!(welch(&x, &WelchParams::new(1.0).nperseg(50).nfft(49)).is_err());
    assert!(welch(&[], &WelchParams::new(1.0)).is_err());
    let mut bad = x.clone();
    bad[7] = f64::INFINITY;
    let e = welch(&bad, &WelchParams::new(1.0)).unwrap_err().to_string();
    assert!(e.contains("sample 7"), "{e}");
    assert!(csd(&x, &x[..99], &WelchParams::new(1.0)).is_err());
}

#[test]
fn one_sample_segments_match_scipy_and_huge_nfft_is_refused() {
    // scipy.signal.welch(np.arange(10.0), fs=1, nperseg=1) (SciPy 1.17): the one-sample
    // window is [1.] (`get_window` special-cases length 1), so with the default constant
    // detrend every segment is zero -> [0.]; with detrend=False each periodogram is x_k^2 / fs
    // and their mean is mean(x^2) = 28.5 -> [28.5].
    let x: Vec<f64> = (0..10).map(f64::from).collect();
    for w in [Window::Hann, Window::Hamming, Window::Blackman, Window::Boxcar] {
        let p = WelchParams::new(1.0).nperseg(1).window(w);
        assert_eq!(welch(&x, &p).unwrap().values, [0.0]);
        let r = welch(&x, &p.clone().detrend(Detrend::None)).unwrap();
        assert_eq!(r.frequency_hz, [0.0]);
        assert!((r.values[0] - 28.5).abs() < 1e-12, "{w:?}: {:?}", r.values);
    }
    let huge = WelchParams { nfft: Some(usize::MAX), ..WelchParams::new(1.0) };
    assert!(huge.check(10).unwrap_err().to_string().contains("nfft"));
}
