//! `turb ceti`: CETI control histories ([`turb::ceti::CetiOptions`]); `turb ade`: their gust
//! equivalents ([`turb::ade::AdeOptions`]); `turb hybrid`: the thesis's Hybrid model
//! ([`turb::ade::HybridOptions`]).
//!
//! `turb ceti` and `turb ade` draw the stream `ceti` (the ADE maps the very history `turb
//! ceti` writes for the same options), `turb hybrid` the stream `hybrid`
//! (`docs/noise-streams.md`).

use crate::error::{CliError, Result};
use clap::Args;
use turb::ade::records::HybridDiagnostics;
use turb::ade::{AdeMapped, AdeOptions, HybridOptions};
use turb::ceti::{CETI_STREAM, CetiKind, CetiOptions, CetiStream};
use turb::names::Params;
use turb::output::limits::{Limits, TEXT_BYTES_PER_VALUE};
use turb::output::number::number;
use turb::output::{
    FileTarget, Format, Output, RecordWriter, Staged, TABLE_EXTENSIONS, Table, check_streamed,
    stdout_bytes,
};

/// Options of `turb ceti`.
#[derive(Debug, Args)]
pub struct CetiCmd {
    /// CETI model: uh60 (Lusardi 2004 as in the thesis: lat, lon, ped, col in inches) or
    /// iris-plus (lon = K / (s + a), the physics-derived set)
    #[arg(long, value_enum, default_value = "uh60")]
    pub model: CetiKind,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub ceti: CetiOptions,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Options of `turb ade`.
#[derive(Debug, Args)]
pub struct AdeCmd {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub ade: AdeOptions,
    /// Write singular values, rank, tolerance, condition number, residual and the mapping
    #[arg(long)]
    pub diagnostics: Option<String>,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Options of `turb hybrid`.
#[derive(Debug, Args)]
pub struct HybridCmd {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub hybrid: HybridOptions,
    /// Write the model's scales and gains (JSON)
    #[arg(long)]
    pub diagnostics: Option<String>,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Bytes held per sample: the control histories (a 4-value row and its vector header),
/// the gusts, and the seven table columns with their text.
const BYTES_PER_SAMPLE: f64 = 72.0 + 48.0 + 7.0 * (8.0 + TEXT_BYTES_PER_VALUE as f64);

/// Checks the memory a whole record of `n` samples holds ([`BYTES_PER_SAMPLE`]).
fn check_record(n: usize, (dt, duration): (f64, f64), limits: &Limits) -> Result<()> {
    limits.check(
        &format!("duration {} s at dt {} s", number(duration), number(dt)),
        n as f64 * BYTES_PER_SAMPLE,
        &format!("{n} samples x {BYTES_PER_SAMPLE} B"),
    )?;
    Ok(())
}

/// Rows between two looks at the interrupt flag.
const CHECK_ROWS: usize = 4096;

/// Writes `n` rows `[time, values...]` (`time = k dt`; `next` fills the values of each row in
/// turn) to `output`: streamed to CSV or NPY (or stdout) with no memory per sample, built
/// whole for JSON within the memory cap; the file lands together with `staged`.
fn write_rows(
    output: &Output,
    names: &[&str],
    (n, dt): (usize, f64),
    limits: &Limits,
    mut staged: Staged,
    mut next: impl FnMut(&mut [f64]) -> Result<()>,
) -> Result<()> {
    let mut row = vec![0.0; names.len()];
    if output.format() == Format::Json {
        let what = format!("{n} samples x {} columns", names.len());
        limits.check("the JSON table", Table::text_bytes(n, names.len()), &what)?;
        output.check_space(n, names.len())?;
        let mut columns: Vec<Vec<f64>> = vec![Vec::with_capacity(n); names.len()];
        for k in 0..n {
            if k % CHECK_ROWS == 0 {
                crate::interrupt::check()?;
            }
            row[0] = k as f64 * dt;
            next(&mut row[1..])?;
            columns.iter_mut().zip(&row).for_each(|(c, v)| c.push(*v));
        }
        let names = names.iter().map(|s| s.to_string()).collect();
        let bytes = Table::new(names, columns).encode(Format::Json)?;
        if let Output::File(target) = output {
            staged.add(target, &bytes)?;
        }
        return Ok(staged.commit()?);
    }
    check_streamed(limits, "the streamed record", (8 * names.len()) as f64)?;
    output.check_space(n, names.len())?;
    let mut w = RecordWriter::new(output, names, n)?;
    for k in 0..n {
        if k % CHECK_ROWS == 0 {
            crate::interrupt::check()?;
        }
        row[0] = k as f64 * dt;
        next(&mut row[1..])?;
        w.row(&row)?;
    }
    w.finish_into(&mut staged)?;
    Ok(staged.commit()?)
}

/// Runs `turb ceti`: `time,lat,lon,ped,col` (inches), or `time,lon` (Iris+), streamed.
pub fn run_ceti(args: &CetiCmd, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let ceti = args.ceti.check(args.model, CETI_STREAM)?;
    let mut stream = ceti.stream(0)?;
    let mut names = vec!["time"];
    names.extend(ceti.channels().iter().map(|(n, _)| *n));
    write_rows(&output, &names, (ceti.samples, ceti.dt_s), limits, Staged::new(), |values| {
        stream.step(values);
        Ok(())
    })
}

/// The outputs of `turb ade` and `turb hybrid`, checked before any work.
struct GustOutputs {
    gusts: Output,
    diagnostics: Option<FileTarget>,
}

impl GustOutputs {
    fn check(output: Option<&str>, diagnostics: Option<&str>) -> Result<Self> {
        let gusts = Output::check(output, &TABLE_EXTENSIONS, "-o")?;
        let diagnostics = match diagnostics {
            None => None,
            Some(p) => Some(
                FileTarget::check(std::path::Path::new(p), &["json"])
                    .map_err(|e| CliError::Usage(format!("--diagnostics {e}")))?,
            ),
        };
        if let (Output::File(g), Some(d)) = (&gusts, &diagnostics)
            && turb::output::normalize(g.path()).ok() == turb::output::normalize(d.path()).ok()
        {
            return Err(CliError::Usage("-o and --diagnostics name the same file".into()));
        }
        Ok(Self { gusts, diagnostics })
    }

    /// The diagnostics file, staged (`value` as pretty JSON) if one was asked for.
    fn stage_diagnostics(&self, value: &impl serde::Serialize) -> Result<Staged> {
        let mut staged = Staged::new();
        if let Some(target) = &self.diagnostics {
            let text = serde_json::to_string_pretty(value).expect("a record serializes") + "\n";
            staged.add(target, text.as_bytes())?;
        }
        Ok(staged)
    }

    /// Writes the diagnostics and the gusts together: both land, or neither does.
    fn write(&self, gusts: &Table, mut staged: Staged) -> Result<()> {
        let bytes = gusts.encode(self.gusts.format())?;
        match &self.gusts {
            Output::File(target) => {
                staged.add(target, &bytes)?;
                Ok(staged.commit()?)
            }
            Output::Stdout => {
                staged.commit()?;
                Ok(stdout_bytes(&bytes)?)
            }
        }
    }
}

/// Runs `turb hybrid`: `time,u,v,w,p,q,r` (ft/s, rad/s; p, q, r zero), the thesis's Hybrid
/// model (`turb::ade::hybrid::HybridModel`, the scenario's `hybrid` source) drawing the stream
/// `hybrid`.
pub fn run_hybrid(args: &HybridCmd, limits: &Limits) -> Result<()> {
    let outputs = GustOutputs::check(args.output.as_deref(), args.diagnostics.as_deref())?;
    let hybrid = args.hybrid.check()?;
    let record = &args.hybrid.record;
    check_record(hybrid.samples, (record.dt, record.duration), limits)?;
    let gusts = hybrid.generate(0)?;
    let staged = outputs.stage_diagnostics(&HybridDiagnostics::new(&hybrid.model))?;
    outputs.write(&Table::from_signals(&gusts), staged)
}

/// Runs `turb ade`: `time,u,v,w,p,q,r` (ft/s, rad/s) from the same histories `turb ceti`
/// writes for the same options and seed.
pub fn run_ade(args: &AdeCmd, limits: &Limits) -> Result<()> {
    let outputs = GustOutputs::check(args.output.as_deref(), args.diagnostics.as_deref())?;
    let ade = args.ade.check()?;
    let (n, dt) = (ade.ceti.samples, ade.ceti.dt_s);
    let staged = outputs.stage_diagnostics(&ade.mapping.diagnostics())?;
    let mut stream = ade.ceti.stream(0)?;
    match &ade.mapping {
        AdeMapped::Iris { ade: iris, ceti, .. } => {
            check_record(n, (dt, args.ade.history.record.duration), limits)?;
            let lon = history(&mut stream, n)?;
            let gusts = iris.map_record(&lon, dt, ceti)?;
            outputs.write(&Table::from_signals(&gusts), staged)
        }
        AdeMapped::Vehicle { map, .. } => {
            let mut delta = [0.0; 4];
            let names = ["time", "u", "v", "w", "p", "q", "r"];
            write_rows(&outputs.gusts, &names, (n, dt), limits, staged, |values| {
                stream.step(&mut delta);
                values.copy_from_slice(&map.map_one(&delta)?);
                Ok(())
            })
        }
    }
}

/// `n` samples of a one-channel control stream, looking at the interrupt flag as it goes.
fn history(stream: &mut CetiStream, n: usize) -> Result<Vec<f64>> {
    let mut lon = vec![0.0; n];
    for (k, v) in lon.iter_mut().enumerate() {
        if k % CHECK_ROWS == 0 {
            crate::interrupt::check()?;
        }
        stream.step(std::slice::from_mut(v));
    }
    Ok(lon)
}
