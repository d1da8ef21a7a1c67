//! Cost per step of the modal field (random Fourier modes) at the blade stations of a
//! UH-60-like rotor (radius 26.83 ft, 4 blades, 258 rpm, stations at 0.3, 0.5, 0.7, 0.85 and
//! 0.95 R: 20 stations) and at its hub alone, against the hub-sampled Veers field at the same
//! hub (its overlap-add stream, blocks included). Medium-altitude von Karman turbulence
//! (sigma 5 ft/s, L 1750 ft), 15 ft/s, dt 0.005 s, 256 modes; elements = steps.
//! Run: `cargo bench -p turb-field --bench modal`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use turb_field::{
    FieldSettings, ModalSettings, Point, Points, Rotor, Station, ValidField, ValidModalField,
};
use turb_lti_sim::NoiseSource;
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams, ValidTurbulence};

/// Steps per iteration.
const STEPS: usize = 4000;

fn bench(c: &mut Criterion) {
    let params =
        TurbulenceParams::isotropic(Specification::MilF8785C, 5.0, 1750.0, 10.0, LengthUnit::Feet)
            .unwrap();
    let turbulence = ValidTurbulence { model: Model::VonKarman, params, airspeed: 15.0 };
    let dt = 0.005;
    let noise = NoiseSource::new(1, "bench");
    let rotor = Rotor {
        name: None,
        hub: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
        radius: 26.83,
        blades: 4,
        rpm: 258.0,
        stations: vec![0.3, 0.5, 0.7, 0.85, 0.95],
    };
    let hub = vec![Point::new("hub", [0.0; 3])];
    let mut g = c.benchmark_group("per-step");
    g.sample_size(10);
    g.throughput(Throughput::Elements(STEPS as u64));
    for (label, stations) in [
        ("modal/20-blade-stations", rotor.blade_stations().unwrap()),
        ("modal/hub", Station::fixed(hub.clone()).unwrap()),
    ] {
        let f = ValidModalField::new(
            turbulence,
            stations,
            (dt, STEPS),
            noise,
            ModalSettings::default(),
        )
        .unwrap();
        let mut frames = vec![0.0; STEPS * f.channels()];
        g.bench_function(label, |b| {
            b.iter(|| {
                let mut s = f.stream(0).unwrap();
                s.fill(&mut frames).unwrap();
                black_box(frames[0])
            })
        });
    }
    // the hub-sampled field: a long stream, so its blocks are amortized as in a flight
    let veers = ValidField::new(
        turbulence,
        Points::new(hub).unwrap(),
        (dt, 1 << 24),
        noise,
        &FieldSettings::default(),
    )
    .unwrap();
    let mut s = veers.stream(0).unwrap();
    let mut frames = vec![0.0; STEPS * 3];
    g.bench_function("veers/hub", |b| {
        b.iter(|| {
            s.fill(&mut frames).unwrap();
            black_box(frames[0])
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
