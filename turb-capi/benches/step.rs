//! One step of the wind environment through the C ABI against the Rust call
//! (`Throughput::Elements`: steps).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::ffi::CString;
use turb_capi::*;
use turb_wind::{FlightState, WIND_STREAM, WindOptions};

const STEPS: usize = 1000;

fn bench(c: &mut Criterion) {
    let json = CString::new(
        r#"{"model": "dryden", "w20_ft_s": 15.0, "span_ft": 26.0, "method": "exact", "dt_s": 0.01}"#,
    )
    .unwrap();
    let mut handle = std::ptr::null_mut();
    assert_eq!(turb_wind_new_json(json.as_ptr(), &mut handle), TURB_OK);
    let state = TurbFlightState {
        height_ft: 200.0,
        airspeed_ft_s: 40.0,
        phi_rad: 0.1,
        theta_rad: 0.0,
        psi_rad: 0.5,
    };
    let mut group = c.benchmark_group("wind_step");
    group.throughput(Throughput::Elements(STEPS as u64));
    let mut out = [0.0; TURB_WIND_OUTPUTS];
    group.bench_function("c_abi", |b| {
        b.iter(|| {
            for _ in 0..STEPS {
                turb_wind_step(handle, &state, out.as_mut_ptr(), out.len());
            }
            out[0]
        })
    });
    let mut options = WindOptions::new(
        turb_spectra::Model::Dryden,
        turb_spectra::IntensityOptions {
            spec: turb_spectra::Specification::MilF8785C,
            w20: Some(15.0),
            severity: None,
            exceedance: None,
            span: 26.0,
            units: turb_spectra::LengthUnit::Feet,
        },
    );
    options.method = turb_filters::Method::Exact;
    let cfg = options.config(0.01, WIND_STREAM).unwrap().check().unwrap();
    let fs = FlightState {
        height_ft: 200.0,
        airspeed_ft_s: 40.0,
        phi_rad: 0.1,
        theta_rad: 0.0,
        psi_rad: 0.5,
    };
    let mut env = cfg.environment(0, &fs).unwrap();
    group.bench_function("rust", |b| {
        b.iter(|| {
            let mut last = 0.0;
            for _ in 0..STEPS {
                last = env.step(&fs).unwrap().body_ft_s[0];
            }
            last
        })
    });
    group.finish();
    turb_wind_free(handle);
}

criterion_group!(benches, bench);
criterion_main!(benches);
