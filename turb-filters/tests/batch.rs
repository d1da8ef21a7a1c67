//! The gust batch against the scalar generator: every lane of every state-space method,
//! bit for bit, however the steps are split into calls.

use turb_filters::{FilterError, GustConfig, Method, SinusoidOptions};
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams};

fn config(model: Model, method: Method) -> GustConfig {
    let p = TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        20.0,
        15.0,
        26.0,
        LengthUnit::Feet,
    )
    .unwrap();
    GustConfig::new(model, p, 15.0, 0.01).method(method).seed(2026)
}

#[test]
fn every_lane_equals_the_scalar_realization_bit_for_bit() {
    let steps = 700; // not a multiple of the internal block or of any split below
    for model in [Model::Dryden, Model::VonKarman] {
        for method in [Method::Zoh, Method::Tustin, Method::Recursive, Method::Exact] {
            if model == Model::VonKarman && method == Method::Recursive {
                continue; // Dryden only (refused by check)
            }
            let cfg = config(model, method).check().unwrap();
            for (first, lanes) in [(0u64, 1usize), (5, 3), (11, 17), (0, 64)] {
                let mut batch = cfg.batch(first, lanes).unwrap();
                // a first step alone, then blocks of uneven lengths
                let mut out = vec![0.0; steps * 6 * lanes];
                batch.step_batch(&mut out[..6 * lanes]);
                let mut at = 6 * lanes;
                for len in [1usize, 250, 448] {
                    let end = at + len * 6 * lanes;
                    batch.fill_batch(&mut out[at..end]).unwrap();
                    at = end;
                }
                assert_eq!(at, out.len());
                for l in 0..lanes {
                    let scalar = cfg.generate(steps, first + l as u64).unwrap();
                    for (s, sample) in scalar.samples.iter().enumerate() {
                        for (c, v) in sample.iter().enumerate() {
                            let b = out[(s * 6 + c) * lanes + l];
                            assert_eq!(
                                v.to_bits(),
                                b.to_bits(),
                                "{model:?} {method:?} lanes {lanes} lane {l} step {s} comp {c}"
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn batches_of_spectral_methods_and_bad_sizes_are_errors() {
    for method in [Method::Sinusoids(SinusoidOptions::DEFAULT), Method::Fft] {
        let cfg = config(Model::VonKarman, method).check().unwrap();
        assert!(matches!(cfg.batch(0, 4), Err(FilterError::NotApplicable(_))), "{method:?}");
    }
    let cfg = config(Model::Dryden, Method::Zoh).check().unwrap();
    for lanes in [0usize, usize::MAX] {
        match cfg.batch(0, lanes) {
            Err(FilterError::InvalidParameter(p)) if p.name == "lanes" => {}
            other => panic!("lanes {lanes}: {other:?}"),
        }
    }
    match cfg.batch(u64::MAX, 2) {
        Err(FilterError::InvalidParameter(p)) if p.name == "first realization" => {}
        other => panic!("{other:?}"),
    }
    let mut b = cfg.batch(0, 3).unwrap();
    assert!(matches!(b.fill_batch(&mut [0.0; 17]), Err(FilterError::InvalidParameter(_))));
}
