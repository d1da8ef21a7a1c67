//! The checks of a scenario beyond its schema that need no run: sample counts in checked
//! arithmetic, the file names it writes (every derived name, so no two items write one file),
//! the figure options, the input files it reads, and an estimate of the memory a run holds.

use crate::schema::{Scenario, Source, Study};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use turb_output::limits::sample_count;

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
            Study::CetiAdeSensitivity(f) if f.realizations > MAX_REALIZATIONS => {
                return Err(format!(
                    "key 'studies.{k}.realizations': {} is above {MAX_REALIZATIONS}",
                    f.realizations
                ));
            }
            Study::CetiAdeSensitivity(_) => {}
            Study::CetiExtraction(e) if e.realizations.is_some_and(|r| r > MAX_REALIZATIONS) => {
                return Err(format!(
                    "key 'studies.{k}.realizations': {} is above {MAX_REALIZATIONS}",
                    e.realizations.unwrap_or(0)
                ));
            }
            Study::CetiExtraction(_) => {}
            Study::RotorField(f) if f.realizations > MAX_REALIZATIONS => {
                return Err(format!(
                    "key 'studies.{k}.realizations': {} is above {MAX_REALIZATIONS}",
                    f.realizations
                ));
            }
            Study::RotorField(_) => {}
            Study::BladeElement(b) if b.realizations > MAX_REALIZATIONS => {
                return Err(format!(
                    "key 'studies.{k}.realizations': {} is above {MAX_REALIZATIONS}",
                    b.realizations
                ));
            }
            Study::BladeElement(_) => {}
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
            && p.parse::<turb_vehicles::Preset>().is_err()
        {
            return Err(format!(
                "key 'vehicles.{k}.preset': unknown preset '{}' ({})",
                turb_output::limits::quoted(p),
                turb_vehicles::Preset::NAMES.join(", ")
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
