//! The checks of a scenario beyond its schema that need no run: sample counts in checked
//! arithmetic, the file names it writes (every derived name, so no two items write one file),
//! the figure options, the input files it reads, and an estimate of the memory a run holds.

use crate::schema::{Scenario, Source, Study};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use turb_output::limits::{MAX_SAMPLES, TEXT_BYTES_PER_VALUE, sample_count};

/// Most realizations a variance study may ask for (each is one record per method and step).
pub const MAX_REALIZATIONS: usize = 1_000_000;

/// Samples of the scenario's records.
pub fn samples(s: &Scenario) -> std::result::Result<usize, String> {
    sample_count(s.scenario.duration_s, s.scenario.dt_s, "scenario.duration_s", "scenario.dt_s")
        .map_err(|e| format!("key 'scenario': {e}"))
}

/// Sample counts of the studies (each step of a variance study, each method-PSD record) and
/// the realization count, in checked arithmetic.
pub fn check_study_sizes(s: &Scenario) -> std::result::Result<(), String> {
    for (k, st) in &s.studies {
        match st {
            Study::VarianceVsDt(v) => {
                for (i, dt) in v.dt_s.iter().enumerate() {
                    sample_count(
                        v.duration_s,
                        *dt,
                        &format!("studies.{k}.duration_s"),
                        &format!("studies.{k}.dt_s[{i}]"),
                    )
                    .map_err(|e| format!("key 'studies.{k}': {e}"))?;
                }
                if v.realizations > MAX_REALIZATIONS {
                    return Err(format!(
                        "key 'studies.{k}.realizations': {} is above {MAX_REALIZATIONS}",
                        v.realizations
                    ));
                }
            }
            Study::MethodPsd(m) => {
                sample_count(
                    m.duration_s,
                    s.scenario.dt_s,
                    &format!("studies.{k}.duration_s"),
                    "scenario.dt_s",
                )
                .map_err(|e| format!("key 'studies.{k}': {e}"))?;
                let [lo, hi] = m.slope_band_hz;
                if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
                    return Err(format!(
                        "key 'studies.{k}.slope_band_hz': need 0 < low < high, both finite, got [{lo}, {hi}]"
                    ));
                }
            }
            Study::CetiFit(c) => {
                let [lo, hi] = c.band_hz;
                if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && hi > lo) {
                    return Err(format!(
                        "key 'studies.{k}.band_hz': need 0 <= low < high, both finite, got [{lo}, {hi}]"
                    ));
                }
            }
            Study::CetiAdeFidelity(f) if f.realizations > MAX_REALIZATIONS => {
                return Err(format!(
                    "key 'studies.{k}.realizations': {} is above {MAX_REALIZATIONS}",
                    f.realizations
                ));
            }
            Study::CetiAdeFidelity(_) => {}
            Study::IrisFrequencyResponse(f) => {
                let [lo, hi] = f.omega_rad_s;
                if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
                    return Err(format!(
                        "key 'studies.{k}.omega_rad_s': need 0 < min < max, both finite, got [{lo}, {hi}]"
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The options of figures that serde cannot check: a positive finite `t_max_s`, a
/// non-empty `channels` list without repeats.
pub fn check_figure_options(s: &Scenario) -> std::result::Result<(), String> {
    for (k, f) in &s.figures {
        if let Some(t) = f.t_max_s
            && !(t.is_finite() && t > 0.0)
        {
            return Err(format!("key 'figures.{k}.t_max_s': must be finite and > 0, got {t}"));
        }
        if let Some(c) = &f.channels {
            if c.is_empty() {
                return Err(format!(
                    "key 'figures.{k}.channels': empty (leave it out for every channel)"
                ));
            }
            if let Some((i, ch)) = c.iter().enumerate().find(|(i, ch)| c[..*i].contains(ch)) {
                return Err(format!(
                    "key 'figures.{k}.channels': '{ch}' is listed twice (item {i})"
                ));
            }
        }
    }
    Ok(())
}

/// Every file a run writes, with the item that writes it (for error messages).
pub fn output_files(s: &Scenario) -> Vec<(String, String)> {
    let mut files = vec![("summary.json".to_string(), "the summary".to_string())];
    let series = s
        .sources
        .keys()
        .map(|k| (k, "sources"))
        .chain(s.simulations.keys().map(|k| (k, "simulations")));
    for (k, table) in series {
        let item = format!("{table}.{k}");
        for f in [format!("{k}.csv"), format!("{k}_psd.csv"), format!("{k}_psd.json")] {
            files.push((f, item.clone()));
        }
        match s.sources.get(k) {
            Some(Source::Ade(_)) => files.push((format!("{k}_diagnostics.json"), item.clone())),
            Some(Source::Wind(_)) => files.push((format!("{k}_conditions.csv"), item.clone())),
            _ => {}
        }
    }
    for k in s.vehicles.keys() {
        for f in [format!("{k}_open.json"), format!("{k}_closed.json")] {
            files.push((f, format!("vehicles.{k}")));
        }
    }
    for (i, p) in s.analysis.coherence.iter().enumerate() {
        let f = format!("{}_vs_{}_coherence.csv", p.test, p.reference);
        files.push((f, format!("analysis.coherence[{i}]")));
    }
    for k in s.studies.keys() {
        for ext in ["csv", "png", "svg"] {
            files.push((format!("{k}.{ext}"), format!("studies.{k}")));
        }
    }
    for (k, f) in &s.figures {
        let bar = f.kind.is_bar();
        let exts: &[&str] = if bar { &["png", "svg", "csv"] } else { &["png", "svg"] };
        for ext in exts {
            files.push((format!("{k}.{ext}"), format!("figures.{k}")));
        }
    }
    files
}

/// Refuses two items that would write one file (`X_psd.csv` of series `X` and series
/// `X_psd`, a figure and a study of one name, two identical coherence pairs, ...). File
/// systems that ignore case would merge names differing in case only: those clash too.
pub fn check_file_names(s: &Scenario) -> std::result::Result<(), String> {
    let mut seen: BTreeMap<String, String> = BTreeMap::new();
    for (file, item) in output_files(s) {
        if let Some(first) = seen.insert(file.to_ascii_lowercase(), item.clone())
            && first != item
        {
            return Err(format!(
                "key '{item}': it would write {file}, which '{first}' writes too (rename one)"
            ));
        }
    }
    Ok(())
}

/// A file a scenario names (`key`), resolved inside the scenario's folder `base`: the name
/// must be relative, without `..`, and what it resolves to (symbolic links followed) must be
/// a regular file inside `base`. A scenario is data that may come from anyone: it reads no
/// file outside its own folder.
pub fn scenario_file(base: &Path, name: &str, key: &str) -> std::result::Result<PathBuf, String> {
    let rel = Path::new(name);
    let escapes = rel.is_absolute()
        || rel
            .components()
            .any(|c| !matches!(c, std::path::Component::Normal(_) | std::path::Component::CurDir));
    if name.is_empty() || escapes {
        return Err(format!(
            "key '{key}': '{}' must be a relative path inside the scenario's folder (no leading / and no ..)",
            turb_output::limits::quoted(name)
        ));
    }
    let path = base.join(rel);
    let shown = path.display().to_string();
    let (Ok(real), Ok(root)) = (std::fs::canonicalize(&path), std::fs::canonicalize(base)) else {
        return Err(format!("key '{key}': {shown} does not exist"));
    };
    if !real.starts_with(&root) {
        return Err(format!(
            "key '{key}': {shown} leads outside the scenario's folder (a symbolic link to {}); a scenario reads only files in its own folder",
            real.display()
        ));
    }
    if !real.is_file() {
        return Err(format!("key '{key}': {shown} is not a regular file"));
    }
    Ok(path)
}

/// The files a run reads besides the scenario: vehicle files and trajectories, inside the
/// scenario's folder `base` ([`scenario_file`]); every vehicle must be a known preset or a
/// `.json` / `.toml` file, every trajectory a `.csv` file.
pub fn input_files(s: &Scenario, base: &Path) -> std::result::Result<Vec<PathBuf>, String> {
    let mut files = Vec::new();
    let has_extension = |f: &str, exts: &[&str]| {
        let ext = Path::new(f).extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
        ext.is_some_and(|e| exts.contains(&e.as_str()))
    };
    for (k, src) in &s.sources {
        if let Source::Wind(w) = src {
            let key = format!("sources.{k}.trajectory");
            if !has_extension(&w.trajectory, &["csv"]) {
                return Err(format!("key '{key}': '{}' is not a .csv file", w.trajectory));
            }
            files.push(scenario_file(base, &w.trajectory, &key)?);
        }
    }
    for (k, v) in &s.vehicles {
        if let Some(p) = &v.preset
            && turb_vehicles::presets::preset(p).is_none()
        {
            return Err(format!(
                "key 'vehicles.{k}.preset': unknown preset '{}' (uh60, nasa-quad, nasa-quad-rpm, iris-plus, iris-plus-longitudinal)",
                turb_output::limits::quoted(p)
            ));
        }
        if let Some(f) = &v.file {
            let key = format!("vehicles.{k}.file");
            if !has_extension(f, &["json", "toml"]) {
                return Err(format!("key '{key}': '{f}' is not a .json or .toml file"));
            }
            files.push(scenario_file(base, f, &key)?);
        }
    }
    Ok(files)
}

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
