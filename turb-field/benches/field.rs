//! Field throughput: elements = point-samples (the u v w of one point at one step), for 4,
//! 16 and 64 points on a square grid 5 ft apart, 600 s at 0.05 s of the low-altitude von
//! Karman turbulence (100 ft, W20 25 ft/s, 40 ft/s), IEC coherence (three `N x N` blocks
//! per frequency, the job of `turb-py/bench/bench_field_pyconturb.py`) and the exact
//! isotropic tensor of the medium-altitude model (one `3N x 3N` block). The default block
//! (819 s here); three blocks make the 600 s record.
//! Run: `cargo bench -p turb-field --bench field`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use turb_field::{CoherenceModel, FieldSettings, Point, Points, ValidField};
use turb_lti_sim::NoiseSource;
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams, ValidTurbulence};

/// `n` points on a square grid of 5 ft pitch across the flow (y, z), centred.
pub fn grid(n: usize) -> Vec<Point> {
    let side = (n as f64).sqrt().ceil() as usize;
    (0..n)
        .map(|k| {
            let (i, j) = ((k % side) as f64, (k / side) as f64);
            let c = (side as f64 - 1.0) / 2.0;
            Point::new(format!("p{k}"), [0.0, 5.0 * (i - c), 5.0 * (j - c)])
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let (dt, duration, v) = (0.05, 600.0, 40.0);
    let n = (duration / dt) as usize + 1;
    let low = TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        100.0,
        25.3,
        10.0,
        LengthUnit::Feet,
    )
    .unwrap();
    let iso =
        TurbulenceParams::isotropic(Specification::MilF8785C, 5.0, 1750.0, 10.0, LengthUnit::Feet)
            .unwrap();
    let mut g = c.benchmark_group("field");
    g.sample_size(10);
    for (label, params, coherence) in
        [("iec", low, CoherenceModel::Iec), ("isotropic-tensor", iso, CoherenceModel::Isotropic)]
    {
        for points in [4usize, 16, 64] {
            let turbulence = ValidTurbulence { model: Model::VonKarman, params, airspeed: v };
            let settings = FieldSettings { coherence, ..FieldSettings::default() };
            let noise = NoiseSource::new(1, "bench");
            let f = ValidField::new(
                turbulence,
                Points::new(grid(points)).unwrap(),
                (dt, n),
                noise,
                &settings,
            )
            .unwrap();
            g.throughput(Throughput::Elements((n * points) as u64));
            g.bench_function(format!("{label}/{points}"), |b| {
                b.iter(|| black_box(f.record(0).unwrap()))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
