//! Gust generator throughput: elements = time steps (one step = all six components); for
//! the batch group, realization-steps (N lanes x steps); for the normals group, standard
//! normals drawn (the hardware limit of every state-space method: four per Dryden step).
//! Run: `cargo bench -p turb-filters --bench gust`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rand::RngExt;
use rand_distr::StandardNormal;
use std::hint::black_box;
use turb_filters::{GustConfig, Method, SinusoidOptions};
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams};

fn bench(c: &mut Criterion) {
    let p = TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        20.0,
        15.0,
        26.0,
        LengthUnit::Feet,
    )
    .unwrap();
    let steps = 100_000usize;
    let mut g = c.benchmark_group("gust");
    g.throughput(Throughput::Elements(steps as u64));
    for model in [Model::Dryden, Model::VonKarman] {
        let methods = [
            Method::Zoh,
            Method::Tustin,
            Method::Recursive,
            Method::Exact,
            Method::Sinusoids(SinusoidOptions { n_terms: 256, ..Default::default() }),
            Method::Fft,
        ];
        for m in methods {
            let Ok(cfg) = GustConfig::new(model, p, 15.0, 0.01).method(m).seed(1).check() else {
                continue; // recursive is Dryden only
            };
            let id = format!("{}/{}", model.name(), m.name());
            if m == Method::Fft {
                g.bench_function(id, |b| b.iter(|| black_box(cfg.generate(steps, 0).unwrap())));
                continue;
            }
            let mut gen_ = cfg.generator(0).unwrap();
            let mut buf = vec![[0.0; 6]; steps];
            g.bench_function(id, |b| {
                b.iter(|| {
                    gen_.fill(&mut buf);
                    black_box(&buf);
                })
            });
        }
    }
    g.finish();
    // ensemble: 8 realizations x 100000 steps, elements = total steps
    let mut e = c.benchmark_group("gust-ensemble");
    e.throughput(Throughput::Elements(8 * steps as u64));
    e.sample_size(10);
    let cfg = GustConfig::new(Model::Dryden, p, 15.0, 0.01).seed(1).check().unwrap();
    e.bench_function("dryden/zoh/ensemble8", |b| {
        b.iter(|| black_box(cfg.ensemble(steps, 8).unwrap()))
    });
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    e.bench_function("dryden/zoh/ensemble8/one-thread", |b| {
        b.iter(|| one.install(|| black_box(cfg.ensemble(steps, 8).unwrap())))
    });
    e.finish();
}

fn params() -> TurbulenceParams {
    TurbulenceParams::low_altitude(Specification::MilF8785C, 20.0, 15.0, 26.0, LengthUnit::Feet)
        .unwrap()
}

/// GustBatch, Dryden ZOH, N lanes: elements = N x steps realization-steps.
fn batch(c: &mut Criterion) {
    let cfg = GustConfig::new(Model::Dryden, params(), 15.0, 0.01).seed(1).check().unwrap();
    let mut g = c.benchmark_group("gust-batch");
    for lanes in [1usize, 8, 64, 256, 1024, 4096, 10_000] {
        let steps = (1 << 20) / lanes;
        g.throughput(Throughput::Elements((lanes * steps) as u64));
        let mut b = cfg.batch(0, lanes).unwrap();
        let mut out = vec![0.0; steps * 6 * lanes];
        g.bench_function(format!("dryden/zoh/N{lanes}"), |bch| {
            bch.iter(|| {
                b.fill_batch(&mut out).unwrap();
                black_box(&out);
            })
        });
    }
    g.finish();
    // One step per call, as a simulator steps it (the states go to memory between calls).
    let mut g = c.benchmark_group("gust-batch-step");
    for lanes in [64usize, 256, 1024, 4096, 10_000] {
        let steps = (1 << 20) / lanes;
        g.throughput(Throughput::Elements((lanes * steps) as u64));
        let mut b = cfg.batch(0, lanes).unwrap();
        let mut out = vec![0.0; 6 * lanes];
        g.bench_function(format!("dryden/zoh/N{lanes}"), |bch| {
            bch.iter(|| {
                for _ in 0..steps {
                    b.step_batch(&mut out);
                }
                black_box(&out);
            })
        });
    }
    g.finish();
}

/// The normals alone: one PCG64 stream and the ziggurat (its state behind a reference, then
/// copied into a local), two streams in locals (two independent multiply chains, as a batch
/// draws them) and eight streams left in memory. Elements = normals.
fn normals(c: &mut Criterion) {
    let n = 1 << 20;
    let mut g = c.benchmark_group("normals");
    g.throughput(Throughput::Elements(n as u64));
    let mut buf = vec![0.0f64; n];
    let mut one = turb_lti_sim::NoiseSource::new(1, "bench").channel(0, 0);
    g.bench_function("pcg64-ziggurat/1-stream", |b| {
        b.iter(|| {
            for e in buf.iter_mut() {
                *e = one.sample(StandardNormal);
            }
            black_box(&buf);
        })
    });
    g.bench_function("pcg64-ziggurat/1-stream-in-registers", |b| {
        b.iter(|| {
            let mut r = one.clone();
            for e in buf.iter_mut() {
                *e = r.sample(StandardNormal);
            }
            one = r;
            black_box(&buf);
        })
    });
    let (mut a, mut b2) = (
        turb_lti_sim::NoiseSource::new(1, "bench").channel(0, 0),
        turb_lti_sim::NoiseSource::new(1, "bench").channel(1, 0),
    );
    g.bench_function("pcg64-ziggurat/2-streams-in-registers", |b| {
        b.iter(|| {
            let (mut ra, mut rb) = (a.clone(), b2.clone());
            for row in buf.chunks_exact_mut(2) {
                row[0] = ra.sample(StandardNormal);
                row[1] = rb.sample(StandardNormal);
            }
            (a, b2) = (ra, rb);
            black_box(&buf);
        })
    });
    let mut eight: Vec<_> =
        (0..8).map(|k| turb_lti_sim::NoiseSource::new(1, "bench").channel(k, 0)).collect();
    g.bench_function("pcg64-ziggurat/8-streams", |b| {
        b.iter(|| {
            for row in buf.chunks_exact_mut(8) {
                for (e, r) in row.iter_mut().zip(eight.iter_mut()) {
                    *e = r.sample(StandardNormal);
                }
            }
            black_box(&buf);
        })
    });
    g.finish();
}

criterion_group!(benches, bench, batch, normals);
criterion_main!(benches);
