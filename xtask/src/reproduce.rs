//! `cargo xtask reproduce`: every scenario of `scenarios/thesis/`, then `summary.json`,
//! `timings.json` and `REPORT.md` in `results/`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};
use std::time::Instant;
use turb_output::Destination;
use turb_output::limits::Limits;
use turb_study::Plan;

/// Stages the scenario runner reports (for the progress bar's length).
const STAGES: u64 = 6;

/// Options of a reproduction.
#[derive(Debug, Clone)]
pub struct Options {
    /// Folder of the scenario files and `REPORT.template.md`.
    pub scenarios: PathBuf,
    /// Output folder.
    pub out: PathBuf,
    /// A quick run: durations capped at this many seconds (see `Scenario::quick`).
    pub quick: Option<f64>,
}

/// Writes `name` of the output folder `out` (recorded there first).
fn write(out: &Destination, name: &str, text: &str) -> Result<PathBuf, String> {
    let path = out.path(name).map_err(|e| e.to_string())?;
    turb_output::write_file(&path, text.as_bytes()).map_err(|e| e.to_string())?;
    Ok(path)
}

/// The scenario files of `folder`, sorted, parsed, (with `quick`) shortened and resolved,
/// with the memory each run holds checked against the default cap.
fn scenarios(o: &Options) -> Result<Vec<(PathBuf, Plan)>, String> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(&o.scenarios)
        .map_err(|e| format!("{}: {e}", o.scenarios.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(format!("{}: no scenario files", o.scenarios.display()));
    }
    let limits = Limits::default();
    files
        .into_iter()
        .map(|f| {
            let plan = turb_study::plan_file(&f.to_string_lossy(), o.quick, &limits)
                .map_err(|e| e.to_string())?;
            Ok((f, plan))
        })
        .collect()
}

/// Runs the study into `o.out` (one output folder, checked and locked before any work and
/// swapped into place whole once everything is written: see `turb_output::OutputDir`);
/// returns the wall time per scenario and stage.
pub fn reproduce(o: &Options) -> Result<Value, String> {
    let start = Instant::now();
    let scenarios = scenarios(o)?;
    let template_path = o.scenarios.join("REPORT.template.md");
    let mut inputs: Vec<PathBuf> = vec![template_path.clone()];
    for (f, plan) in &scenarios {
        inputs.push(f.clone());
        inputs.extend(plan.inputs().iter().cloned());
    }
    let refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    let dir = turb_output::OutputDir::prepare(&o.out, &refs).map_err(|e| e.to_string())?;
    let out = dir.destination();
    let bar = ProgressBar::with_draw_target(
        Some(STAGES * scenarios.len() as u64),
        ProgressDrawTarget::stderr(),
    );
    bar.set_style(
        ProgressStyle::with_template("reproduce [{bar:30}] {pos}/{len} {msg} ({elapsed})")
            .expect("template")
            .progress_chars("=> "),
    );
    let mut summary = Map::new();
    let mut timings = Map::new();
    for (file, plan) in &scenarios {
        let name = plan.scenario().scenario.name.clone();
        let t0 = Instant::now();
        let mut first = true;
        let report = plan
            .execute(&mut |stage| {
                if !first {
                    bar.inc(1);
                }
                first = false;
                bar.set_message(format!("{name}: {stage}"));
            })
            .and_then(|r| {
                let folder = out.folder(&name)?;
                r.write(&folder).map(|()| r)
            })
            .map_err(|e| format!("{}: {e}", file.display()))?;
        bar.inc(1);
        let mut t = Map::new();
        for (stage, secs) in &report.timings {
            t.insert(stage.clone(), json!(secs));
        }
        t.insert("total".into(), json!(t0.elapsed().as_secs_f64()));
        timings.insert(name.clone(), Value::Object(t));
        let value = serde_json::to_value(&report.summary).map_err(|e| e.to_string())?;
        summary.insert(name, value);
    }
    bar.set_message("report");
    let summary_path = write(
        &out,
        "summary.json",
        &(serde_json::to_string_pretty(&Value::Object(summary)).expect("json") + "\n"),
    )?;
    // The report reads the numbers back from the file it quotes.
    let text = std::fs::read_to_string(&summary_path)
        .map_err(|e| format!("{}: {e}", summary_path.display()))?;
    let parsed: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", summary_path.display()))?;
    let template = std::fs::read_to_string(&template_path)
        .map_err(|e| format!("{}: {e}", template_path.display()))?;
    let report = crate::report::render(&template, &parsed)
        .map_err(|e| format!("{}: {e}", template_path.display()))?;
    write(&out, "REPORT.md", &report)?;
    bar.finish_and_clear();
    timings.insert("total".into(), json!(start.elapsed().as_secs_f64()));
    let timings = Value::Object(timings);
    write(&out, "timings.json", &(serde_json::to_string_pretty(&timings).expect("json") + "\n"))?;
    dir.commit("reproduce").map_err(|e| e.to_string())?;
    Ok(timings)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn files(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                files(&p, out);
            } else {
                out.push(p);
            }
        }
    }

    /// `results/` must be turb's own: a folder of the user's is refused before any scenario
    /// runs, and left byte for byte as it was; so is the folder holding the scenarios.
    #[test]
    fn reproduce_refuses_a_folder_it_did_not_write() {
        let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/thesis");
        let tmp = tempfile::tempdir().unwrap();
        let mine = tmp.path().join("mine");
        std::fs::create_dir(&mine).unwrap();
        std::fs::write(mine.join("notes.txt"), "mine").unwrap();
        for (out, needle) in [(mine.clone(), "not an output of turb"), (scenarios.clone(), "input")]
        {
            let o = Options { scenarios: scenarios.clone(), out, quick: Some(5.0) };
            let e = reproduce(&o).unwrap_err();
            assert!(e.contains(needle), "{e}");
        }
        assert_eq!(std::fs::read_dir(&mine).unwrap().count(), 1);
        assert_eq!(std::fs::read_to_string(mine.join("notes.txt")).unwrap(), "mine");
        let names: Vec<_> =
            std::fs::read_dir(tmp.path()).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, ["mine"], "no staging folder or lock left");
    }

    /// The whole thesis set, shortened to 30 s, twice: byte-identical CSV, JSON, SVG and PNG
    /// files (timings.json aside), and a report whose numbers are the summary's.
    #[test]
    fn reproduce_is_deterministic_and_the_report_quotes_the_summary() {
        let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/thesis");
        let tmp = tempfile::tempdir().unwrap();
        let run = |name: &str| {
            let o = Options {
                scenarios: scenarios.clone(),
                out: tmp.path().join(name),
                quick: Some(30.0),
            };
            reproduce(&o).unwrap();
            o.out
        };
        let (a, b) = (run("a"), run("b"));
        let mut fa = Vec::new();
        files(&a, &mut fa);
        fa.sort();
        let mut compared: std::collections::BTreeMap<String, usize> = Default::default();
        for p in &fa {
            let rel = p.strip_prefix(&a).unwrap();
            if rel == Path::new("timings.json") {
                continue;
            }
            assert!(
                std::fs::read(p).unwrap() == std::fs::read(b.join(rel)).unwrap(),
                "{} differs",
                rel.display()
            );
            let ext = p.extension().map_or_else(String::new, |e| e.to_string_lossy().to_string());
            *compared.entry(ext).or_default() += 1;
        }
        // The comparison covered what the summary lists: every series with its PSD (CSV, JSON
        // record) and every figure (PNG, SVG) of every scenario, and the report.
        let summary: Value =
            serde_json::from_str(&std::fs::read_to_string(a.join("summary.json")).unwrap())
                .unwrap();
        let listed =
            |rel: PathBuf| assert!(fa.contains(&a.join(&rel)), "{} not compared", rel.display());
        for (scenario, s) in summary.as_object().unwrap() {
            for series in s["rms"].as_object().unwrap().keys() {
                for suffix in [".csv", "_psd.csv", "_psd.json"] {
                    listed(Path::new(scenario).join(format!("{series}{suffix}")));
                }
            }
            for figure in s["figures"].as_object().unwrap().keys() {
                for ext in ["png", "svg"] {
                    listed(Path::new(scenario).join(format!("{figure}.{ext}")));
                }
            }
        }
        assert_eq!(compared.get("md"), Some(&1), "{compared:?}");
        // The output folder is marked as turb's, listing every file it holds.
        let marker: Value =
            serde_json::from_str(&std::fs::read_to_string(a.join(".turb-output")).unwrap())
                .unwrap();
        assert_eq!(marker["files"].as_array().unwrap().len(), fa.len() - 1);
        let mut fb = Vec::new();
        files(&b, &mut fb);
        assert_eq!(fa.len(), fb.len());

        let report = std::fs::read_to_string(a.join("REPORT.md")).unwrap();
        assert!(!report.contains("{{"));
        let v = summary["uh60_ceti_ade"]["compare"]["sim_ade_columns_vs_sim_ceti"]["v"]["rel_diff"]
            .as_f64()
            .unwrap();
        let row = report.lines().find(|l| l.starts_with("| v, ft/s |")).unwrap();
        assert!(row.contains(&format!("| {:.1} % ± ", 100.0 * v)), "{row} vs {v}");
        // Every image the report shows was written.
        for l in report.lines().filter(|l| l.starts_with("![")) {
            let path = &l[l.find("](").unwrap() + 2..l.len() - 1];
            assert!(a.join(path).is_file(), "{path}");
        }
        let t: Value =
            serde_json::from_str(&std::fs::read_to_string(a.join("timings.json")).unwrap())
                .unwrap();
        assert!(t["total"].as_f64().unwrap() > 0.0);
        assert!(t["uh60_ceti_ade"]["spectra"].as_f64().is_some());
    }
}
