//! What a run gives, in memory, and the files it writes.
//!
//! Output (one folder): `<series>.csv` for every source and simulation (`time` then
//! channels), `<series>_psd.csv` (`frequency_hz` then channels) with the Welch options in
//! `<series>_psd.json`, `<vehicle>_open.json` / `<vehicle>_closed.json` models,
//! `<ade source>_diagnostics.json`, `<wind source>_conditions.csv`,
//! `<test>_vs_<reference>_coherence.csv`, each study's CSV,
//! each figure as PNG and SVG (with the values of a bar figure as CSV), and `summary.json`.
//! Every file is a function of the scenario alone: same scenario, same bytes.

use crate::convert::PsdRecord;
use crate::error::{Context, Result};
use crate::series::Signals;
use crate::spectra::{PairCoherence, psd_table};
use crate::summary::{AdeRecord, SourceRecord, StudyRecord, Summary};
use crate::vehicles::StudyVehicle;
use std::collections::BTreeMap;
use turb_analysis::Spectrum;
use turb_output::{Destination, Table, write_file};
use turb_plot::{Figure, LineFigure};

/// What a study gives: its table, its figure and its record in `summary.json`.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyResult {
    /// The numbers behind the figure (`<name>.csv`).
    pub table: Table,
    /// The figure (`<name>.png`, `<name>.svg`).
    pub figure: LineFigure,
    /// The study's entry in `summary.json`.
    pub summary: StudyRecord,
}

/// A run of a scenario, in memory.
#[derive(Debug, Clone)]
pub struct Results {
    /// The content of `summary.json`.
    pub summary: Summary,
    /// Wall time per stage, s (not deterministic: kept out of `summary.json`).
    pub timings: Vec<(String, f64)>,
    /// Every source and simulation series by name.
    pub series: BTreeMap<String, Signals>,
    /// The conditions series of wind sources (`NAME_conditions`, written as its CSV only).
    pub conditions: BTreeMap<String, Signals>,
    /// The Welch PSD of every channel of every series, in channel order.
    pub psds: BTreeMap<String, Vec<Spectrum>>,
    /// The Welch options of the PSDs of each series.
    pub psd_records: BTreeMap<String, PsdRecord>,
    /// Each vehicle, open and closed loop.
    pub vehicles: BTreeMap<String, StudyVehicle>,
    /// The mapping diagnostics of each ADE source.
    pub ade_diagnostics: BTreeMap<String, AdeRecord>,
    /// The coherence pairs, in the scenario's order.
    pub coherences: Vec<PairCoherence>,
    /// Each study's table, figure and summary.
    pub studies: BTreeMap<String, StudyResult>,
    /// Each figure the scenario asks for.
    pub figures: BTreeMap<String, Figure>,
}

fn json_text(v: &impl serde::Serialize) -> String {
    let value = serde_json::to_value(v).expect("serializable");
    serde_json::to_string_pretty(&value).expect("a value serializes") + "\n"
}

impl Results {
    /// Writes every file of the run into `out` (the staging folder of an output folder, see
    /// [`crate::run_to_folder`], or a plain folder, [`Destination::plain`]). A non-finite
    /// value is an error naming the file and the item.
    pub fn write(&self, out: &Destination) -> Result<()> {
        let json = |name: String, text: String| -> Result<()> {
            Ok(write_file(&out.path(&name)?, text.as_bytes())?)
        };
        for (k, v) in &self.vehicles {
            json(format!("{k}_open.json"), v.open.to_json() + "\n")?;
            json(format!("{k}_closed.json"), v.closed.to_json() + "\n")?;
        }
        for (k, ser) in &self.series {
            let item = if self.summary.sources.contains_key(k) { "sources" } else { "simulations" };
            self.write_series(k, ser, out).context(|| format!("key '{item}.{k}'"))?;
        }
        for (k, ser) in &self.conditions {
            let source = k.strip_suffix("_conditions").unwrap_or(k);
            out.path(&format!("{k}.csv"))
                .map_err(crate::StudyError::from)
                .and_then(|p| Ok(crate::series::table(ser).write_csv_file(&p)?))
                .context(|| format!("key 'sources.{source}'"))?;
        }
        for (k, d) in &self.ade_diagnostics {
            json(format!("{k}_diagnostics.json"), json_text(&SourceRecord::Ade(d.clone())))?;
        }
        for (i, p) in self.coherences.iter().enumerate() {
            out.path(&format!("{}_coherence.csv", p.key()))
                .map_err(crate::StudyError::from)
                .and_then(|path| Ok(p.table().write_csv_file(&path)?))
                .context(|| format!("key 'analysis.coherence[{i}]'"))?;
        }
        for (k, st) in &self.studies {
            write_study(st, out, k).context(|| format!("key 'studies.{k}'"))?;
        }
        for (k, f) in &self.figures {
            write_figure(f, out, k).context(|| format!("key 'figures.{k}'"))?;
        }
        json("summary.json".into(), self.summary.to_json())
    }

    /// `<k>.csv`, `<k>_psd.csv` and `<k>_psd.json`.
    fn write_series(&self, k: &str, ser: &Signals, out: &Destination) -> Result<()> {
        crate::series::table(ser).write_csv_file(&out.path(&format!("{k}.csv"))?)?;
        psd_table(ser.names(), &self.psds[k])
            .write_csv_file(&out.path(&format!("{k}_psd.csv"))?)?;
        let record = json_text(&self.psd_records[k]);
        write_file(&out.path(&format!("{k}_psd.json"))?, record.as_bytes())?;
        Ok(())
    }
}

/// A study's `<k>.csv`, and its figure `<k>.png` and `<k>.svg` (with the feature `plot`).
fn write_study(st: &StudyResult, out: &Destination, k: &str) -> Result<()> {
    st.table.write_csv_file(&out.path(&format!("{k}.csv"))?)?;
    #[cfg(feature = "plot")]
    st.figure.write(&figure_base(out, k)?)?;
    Ok(())
}

/// The base path `<folder>/<k>` of a figure's `<k>.png` and `<k>.svg`, both names recorded.
#[cfg(feature = "plot")]
fn figure_base(out: &Destination, k: &str) -> Result<String> {
    out.path(&format!("{k}.png"))?;
    let svg = out.path(&format!("{k}.svg"))?;
    Ok(svg.with_extension("").to_string_lossy().into_owned())
}

/// `<k>.png` and `<k>.svg` (with the feature `plot`), and the values of a bar figure as
/// `<k>.csv`.
fn write_figure(f: &Figure, out: &Destination, k: &str) -> Result<()> {
    if let Figure::Bar(b) = f {
        let path = out.path(&format!("{k}.csv"))?;
        write_file(&path, &b.to_csv(&path.to_string_lossy())?)?;
    }
    #[cfg(feature = "plot")]
    f.write(&figure_base(out, k)?)?;
    Ok(())
}
