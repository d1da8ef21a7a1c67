//! The streamed Welch accumulator against the record version: bit for bit.

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;
use turb_analysis::{AnalysisError, Average, Detrend, WelchParams, Window};

fn series(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut x = 0.0;
    (0..n)
        .map(|_| {
            x = 0.95 * x + rng.sample::<f64, _>(StandardNormal);
            x + 0.3
        })
        .collect()
}

#[test]
fn streamed_psd_equals_the_record_psd_bit_for_bit() {
    // 3 series; lengths giving 1, 31, 32, 33 and 70 segments (around the chunk of 32), a
    // remainder that does not complete a segment, odd nperseg / overlap, two-sided output
    for (n, nperseg, noverlap, detrend, onesided) in [
        (256, 256, 128, Detrend::Constant, true),
        (128 * 32 + 128 + 17, 256, 128, Detrend::Constant, true),
        (128 * 33 + 128, 256, 128, Detrend::Linear, true),
        (128 * 34 + 128, 256, 128, Detrend::None, false),
        (70 * 61 + 39 + 5, 100, 39, Detrend::Constant, true),
    ] {
        let p = WelchParams::new(50.0)
            .nperseg(nperseg)
            .noverlap(noverlap)
            .detrend(detrend)
            .window(Window::Hann)
            .onesided(onesided);
        let w = p.check(n).unwrap();
        let recs: Vec<Vec<f64>> = (0..3).map(|s| series(n, s)).collect();
        let mut acc = w.accumulator(3).unwrap();
        for ((a, b), c) in recs[0].iter().zip(&recs[1]).zip(&recs[2]) {
            acc.push(&[*a, *b, *c]);
        }
        let streamed = acc.spectra().unwrap();
        for (rec, s) in recs.iter().zip(&streamed) {
            let whole = w.psd(rec).unwrap();
            assert_eq!(whole.n_segments, s.n_segments, "n {n}");
            assert_eq!(whole.frequency_hz, s.frequency_hz);
            for (a, b) in whole.values.iter().zip(&s.values) {
                assert_eq!(a.to_bits(), b.to_bits(), "n {n} nperseg {nperseg}");
            }
        }
    }
}

#[test]
fn accumulator_refuses_median_empty_short_and_non_finite() {
    let w = WelchParams::new(1.0).nperseg(64).check(1000).unwrap();
    assert!(matches!(
        w.accumulator(0),
        Err(AnalysisError::InvalidParameter(p)) if p.name == "series"
    ));
    let med = WelchParams::new(1.0).nperseg(64).average(Average::Median).check(1000).unwrap();
    assert!(matches!(
        med.accumulator(2),
        Err(AnalysisError::InvalidParameter(p)) if p.name == "average"
    ));
    let mut a = w.accumulator(1).unwrap();
    for k in 0..63 {
        a.push(&[k as f64]);
    }
    assert!(matches!(a.spectra(), Err(AnalysisError::TooShort { got: 63, .. })));
    a.push(&[f64::NAN]);
    assert!(matches!(a.spectra(), Err(AnalysisError::NonFinite { index: 63, .. })));
}
