//! Requests too large for any machine are errors that name the buffer, never an abort or a
//! capacity-overflow panic.

use turb_filters::{FilterError, GustConfig, Method, SinusoidOptions};
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams};

fn params() -> TurbulenceParams {
    TurbulenceParams::low_altitude(Specification::MilF8785C, 20.0, 15.0, 26.0, LengthUnit::Feet)
        .unwrap()
}

#[test]
fn huge_records_and_term_counts_are_allocation_errors() {
    let base = GustConfig::new(Model::Dryden, params(), 15.0, 0.01);
    // usize::MAX samples of 48 bytes overflow the address space: refused before any work.
    for method in [Method::Zoh, Method::Fft] {
        let cfg = base.method(method).check().unwrap();
        match cfg.generate(usize::MAX, 0) {
            Err(FilterError::Allocation { count, bytes, .. }) => {
                assert_eq!(count, usize::MAX);
                assert_eq!(bytes, usize::MAX as u128 * 48);
            }
            other => panic!("{method:?}: {:?}", other.map(|s| s.samples.len())),
        }
    }
    let opts = SinusoidOptions { n_terms: usize::MAX, ..Default::default() };
    match base.method(Method::Sinusoids(opts)).check() {
        Err(FilterError::Allocation { what, count, .. }) => {
            assert!(what.contains("n_terms"));
            assert_eq!(count, usize::MAX);
        }
        other => panic!("{:?}", other.is_ok()),
    }
}
