//! The memory a run holds at its peak, estimated from the scenario before any work.

use crate::schema::{Scenario, Source, Study};
use turb_output::limits::{MAX_SAMPLES, TEXT_BYTES_PER_VALUE};

/// An estimate of the bytes a run holds at its peak, with how it was made: every series
/// (its channels twice: the record and its columns), each simulation's inputs, states and
/// outputs, the text of the largest series file, and the largest study's records (one per
/// thread at once for a variance study).
pub fn memory_estimate(s: &Scenario, states_of: &dyn Fn(&str) -> usize) -> (f64, String) {
    let n = s.scenario.duration_s / s.scenario.dt_s + 1.0;
    let channels = |src: &Source| -> f64 {
        match src {
            Source::Ceti(c) if c.model == turb_ceti::CetiKind::IrisPlus => 1.0,
            Source::Ceti(_) => 4.0,
            // the body-axis wind, its conditions, and the environment's samples (20 values)
            Source::Wind(_) => 6.0 + 13.0 + 20.0,
            // u v w at up to 8 rotors, and the synthesis's two blocks per channel
            Source::Field(_) => 3.0 * 8.0 * 3.0,
            _ => 6.0,
        }
    };
    let series: f64 =
        s.sources.values().map(channels).sum::<f64>() + 6.0 * s.simulations.len() as f64;
    let mut bytes = 2.0 * 8.0 * n * series;
    let sims: f64 = s
        .simulations
        .values()
        .map(|sim| 8.0 * n * (6.0 + 12.0 + states_of(&sim.vehicle) as f64))
        .fold(0.0, f64::max);
    bytes += sims;
    bytes += n * 7.0 * (8 + TEXT_BYTES_PER_VALUE) as f64;
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get()) as f64;
    // ensembles of sources: per realization two values of six channels and the mean / mean
    // square kept, and one batch of 64 lanes in flight per thread (a 256-step gust block,
    // states and sums)
    let ensembles: f64 = s
        .sources
        .values()
        .filter_map(|src| match src {
            Source::Theoretical(t) => t.realizations,
            _ => None,
        })
        .map(|r| r as f64 * 6.0 * 4.0 * 8.0 + threads * 64.0 * 8.0 * (6.0 * 256.0 + 64.0))
        .fold(0.0, f64::max);
    bytes += ensembles;
    let study = s
        .studies
        .values()
        .map(|st| match st {
            Study::VarianceVsDt(v) => {
                let longest = v.dt_s.iter().map(|dt| v.duration_s / dt).fold(0.0, f64::max);
                let jobs = v.realizations as f64 * (v.methods.len() * v.dt_s.len()) as f64;
                // records in flight, one per thread, and the job list with its results
                threads.min(jobs) * longest * 2.0 * 48.0 + jobs * (16.0 + 48.0)
            }
            Study::MethodPsd(m) => 2.0 * 48.0 * m.duration_s / s.scenario.dt_s,
            Study::CetiAdeFidelity(f) => {
                crate::fidelity::memory_bytes(f, n, s.analysis.welch.nperseg, threads)
            }
            Study::CetiAdeSensitivity(f) => {
                crate::sensitivity::memory_bytes(f, n, s.analysis.welch.nperseg, threads)
            }
            Study::CetiExtraction(e) => crate::extraction::memory_bytes(e, n, threads),
            Study::RotorField(f) => {
                crate::rotor_field::memory_bytes(f, f.duration_s / s.scenario.dt_s, threads)
            }
            Study::BladeElement(b) => {
                crate::rotor_blades::memory_bytes(b, b.duration_s / s.scenario.dt_s, threads)
            }
            _ => 4.0 * 48.0 * n,
        })
        .fold(0.0, f64::max);
    bytes += study;
    let detail = format!(
        "{:.0} samples x {series} series channels, simulations and studies",
        n.min(MAX_SAMPLES)
    );
    (bytes, detail)
}
