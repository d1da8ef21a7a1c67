//! `turb ceti`: CETI control histories; `turb ade`: their gust equivalents; `turb hybrid`:
//! the thesis's Hybrid model.
//!
//! `turb ceti` and `turb ade` draw the stream `ceti` (the ADE maps the very history `turb
//! ceti` writes for the same options), `turb hybrid` the stream `hybrid`
//! (`docs/noise-streams.md`).

use super::noise_args::NoiseArgs;
use super::record_args::RecordArgs;
use super::vehicle::load;
use crate::error::{CliError, Result};
use crate::output::{Output, RecordWriter, TABLE_EXTENSIONS, check_streamed, stdout_bytes};
use clap::Args;
use turb_ade::hybrid::{HYBRID_STREAM, HybridModel, IrisAde};
use turb_ade::{BtVariant, Weighting, vehicle_mapping_weighted};
use turb_output::Format;
use turb_output::Table;
use turb_output::limits::{Limits, TEXT_BYTES_PER_VALUE};
use turb_output::number::number;

use turb_ceti::{
    CETI_STREAM, CetiKind, CetiStream, FirstOrderCeti, NoiseConvention, UH60_CHANNELS, Uh60Ceti,
    Uh60Coefficients,
};
use turb_output::{FileTarget, Staged};

/// The condition of the UH-60 CETI model (its gains and breaks follow sigma, U0 and L),
/// shared by `turb ceti`, `turb ade` and `turb hybrid`.
#[derive(Debug, Clone, Args)]
pub struct Uh60Condition {
    /// Turbulence intensity sigma_v = sigma_w, ft/s
    #[arg(long, allow_hyphen_values = true)]
    pub sigma: f64,
    /// Mean wind U0, ft/s
    #[arg(long, allow_hyphen_values = true)]
    pub u0: f64,
    /// Length L, ft (thesis: the UH-60 rotor radius)
    #[arg(long, default_value_t = 26.83, allow_hyphen_values = true)]
    pub length: f64,
}

impl Uh60Condition {
    /// The UH-60 CETI model at this condition with `coefficients`.
    fn model(&self, coefficients: Uh60Coefficients) -> Result<Uh60Ceti> {
        Uh60Ceti::new(coefficients, self.sigma, self.u0, self.length)
            .map_err(|e| CliError::Usage(e.to_string()))
    }
}

/// Options shared by `turb ceti` and `turb ade` (sigma, U0, L scale the UH-60 model; the
/// Iris set is at its derivation condition).
#[derive(Debug, Args)]
pub struct CetiArgs {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub condition: Uh60Condition,
    /// Use the alternative published coefficient set (pole 9.45, factor 3, pedal L 5.5 ft)
    #[arg(long)]
    pub alternative: bool,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub record: RecordArgs,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub noise_source: NoiseArgs,
    /// Noise convention: unit-intensity continuous white noise (statistics independent of
    /// dt), or unit-variance samples held over each step (MATLAB randn practice; scales with
    /// sqrt(dt))
    #[arg(long, value_enum, default_value = "unit-intensity")]
    pub noise: NoiseConvention,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Options of `turb ceti`.
#[derive(Debug, Args)]
pub struct CetiCmd {
    /// CETI model: uh60 (Lusardi 2004 as in the thesis: lat, lon, ped, col in inches) or
    /// iris-plus (lon = K / (s + a), the physics-derived set)
    #[arg(long, value_enum, default_value = "uh60")]
    pub model: CetiKind,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub common: CetiArgs,
}

/// Options of `turb ade`.
#[derive(Debug, Args)]
pub struct AdeCmd {
    /// CETI model whose history is mapped: uh60 (through --vehicle's gust matrix) or
    /// iris-plus (the Iris ADE, thesis eq. 22-25: u_t of the lagged input, M_q = 0)
    #[arg(long, value_enum, default_value = "uh60")]
    pub ceti: CetiKind,
    /// Gust matrix: the u..r columns of A with the kinematic rows (thesis variant a), without
    /// the three kinematic rows, without phi' and theta' only (the thesis's variant b), or the
    /// vehicle's physics-derived Bt
    #[arg(long, value_enum, default_value = "columns")]
    pub bt: BtVariant,
    /// Row weighting of the least-squares fit: none (the thesis's pseudo-inverse, in the
    /// model's units) or row-norm (unit-invariant: rows divided by the controls' authority)
    #[arg(long, value_enum, default_value = "none")]
    pub weighting: Weighting,
    /// Vehicle whose B is B_CETI and whose A / Bt give the gust matrix (preset or file) of
    /// the uh60 CETI [default: uh60]; iris-plus maps through the Iris+ longitudinal model and
    /// refuses it
    #[arg(long)]
    pub vehicle: Option<String>,
    /// Write singular values, rank, tolerance, condition number, residual and the mapping
    #[arg(long)]
    pub diagnostics: Option<String>,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub common: CetiArgs,
}

fn uh60_model(a: &CetiArgs) -> Result<Uh60Ceti> {
    let coeffs =
        if a.alternative { Uh60Coefficients::alternative() } else { Uh60Coefficients::default() };
    a.condition.model(coeffs)
}

/// Bytes held per sample: the control histories (a 4-value row and its vector header),
/// the gusts, and the seven table columns with their text.
const BYTES_PER_SAMPLE: f64 = 72.0 + 48.0 + 7.0 * (8.0 + TEXT_BYTES_PER_VALUE as f64);

/// The samples of `record`, with the memory a whole record holds ([`BYTES_PER_SAMPLE`])
/// checked against the cap.
fn record_samples(record: &RecordArgs, limits: &Limits) -> Result<usize> {
    let n = record.samples()?;
    let (dt, duration) = (record.dt, record.duration);
    limits.check(
        &format!("--duration {} s at --dt {} s", number(duration), number(dt)),
        n as f64 * BYTES_PER_SAMPLE,
        &format!("{n} samples x {BYTES_PER_SAMPLE} B"),
    )?;
    Ok(n)
}

/// Number of samples of the run: validates dt and duration (and, first, the UH-60
/// parameters, which every model's options carry) and the memory the run holds.
fn steps(a: &CetiArgs, limits: &Limits) -> Result<usize> {
    uh60_model(a)?;
    record_samples(&a.record, limits)
}

/// The control stream of `model` (`UH60_CHANNELS`, or `lon` for the Iris) and its sample
/// count; validates dt, duration and (first) the UH-60 parameters.
fn control_stream(model: CetiKind, a: &CetiArgs) -> Result<(usize, CetiStream)> {
    uh60_model(a)?;
    let n = a.record.samples()?;
    let usage = |e: turb_ceti::CetiError| CliError::Usage(e.to_string());
    let tfs = match model {
        CetiKind::Uh60 => uh60_model(a)?.transfer_functions().map_err(usage)?.to_vec(),
        CetiKind::IrisPlus => {
            vec![FirstOrderCeti::iris_plus_derived().transfer_function().map_err(usage)?]
        }
    };
    let noise = (a.noise_source.source(CETI_STREAM), 0);
    let stream = CetiStream::new(&tfs, a.record.dt, noise, a.noise).map_err(usage)?;
    Ok((n, stream))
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
    output.check_space(n, names.len())?;
    let mut row = vec![0.0; names.len()];
    if output.format() == Format::Json {
        let what = format!("{n} samples x {} columns", names.len());
        limits.check("the JSON table", Table::text_bytes(n, names.len()), &what)?;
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

/// Runs `turb ceti`: `time,lat,lon,ped,col` (inches), streamed.
pub fn run_ceti(args: &CetiCmd, limits: &Limits) -> Result<()> {
    let output = Output::check(args.common.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let (n, mut stream) = control_stream(args.model, &args.common)?;
    let mut names = vec!["time"];
    if args.model == CetiKind::Uh60 {
        names.extend(UH60_CHANNELS);
    } else {
        names.push("lon");
    }
    write_rows(&output, &names, (n, args.common.record.dt), limits, Staged::new(), |values| {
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
            && turb_output::normalize(g.path()).ok() == turb_output::normalize(d.path()).ok()
        {
            return Err(CliError::Usage("-o and --diagnostics name the same file".into()));
        }
        Ok(Self { gusts, diagnostics })
    }

    /// Writes the diagnostics and the gusts together: both land, or neither does.
    fn write(&self, gusts: &Table, diagnostics: Option<serde_json::Value>) -> Result<()> {
        let bytes = gusts.encode(self.gusts.format())?;
        let mut staged = Staged::new();
        if let (Some(target), Some(value)) = (&self.diagnostics, diagnostics) {
            let text = serde_json::to_string_pretty(&value).expect("json") + "\n";
            staged.add(target, text.as_bytes())?;
        }
        match &self.gusts {
            Output::File(target) => {
                staged.add(target, &bytes)?;
                Ok(staged.commit()?)
            }
            Output::Stdout => {
                staged.commit()?;
                stdout_bytes(&bytes)
            }
        }
    }
}

/// `turb ade --ceti iris-plus`: the Iris ADE (`turb_ade::hybrid::IrisAde`, the scenario's
/// `iris-ade` source) of the history `turb ceti --model iris-plus` writes.
fn run_iris_ade(args: &AdeCmd, outputs: &GustOutputs, limits: &Limits) -> Result<()> {
    let usage = |e: turb_ade::AdeError| CliError::Usage(e.to_string());
    let iris = load("iris-plus-longitudinal")?;
    let ade = IrisAde::new(&iris).map_err(usage)?;
    let n = steps(&args.common, limits)?;
    let (_, mut stream) = control_stream(CetiKind::IrisPlus, &args.common)?;
    let mut lon = vec![0.0; n];
    for (k, v) in lon.iter_mut().enumerate() {
        if k % CHECK_ROWS == 0 {
            crate::interrupt::check()?;
        }
        stream.step(std::slice::from_mut(v));
    }
    let ceti = FirstOrderCeti::iris_plus_derived();
    let gusts = ade.map_record(&lon, args.common.record.dt, &ceti).map_err(usage)?;
    let diagnostics = args.diagnostics.is_some().then(|| {
        let record = turb_study::sources::iris_ade_record(&ade);
        let mut d = serde_json::to_value(record).expect("a record serializes");
        d["vehicle"] = serde_json::json!(iris.name());
        d["iris_ceti"] = serde_json::json!({"gain": ceti.gain, "break_rad_s": ceti.break_rad_s});
        d
    });
    outputs.write(&turb_study::series::table(&gusts), diagnostics)
}

/// Options of `turb hybrid`.
#[derive(Debug, Args)]
pub struct HybridCmd {
    #[allow(missing_docs)] // flattened: documented on its own type (of the collective CETI)
    #[command(flatten)]
    pub condition: Uh60Condition,
    /// Scale of u_t and v_t from the Iris ADE [default: the thesis's 0.2]
    #[arg(long, allow_hyphen_values = true)]
    pub lateral_scale: Option<f64>,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub record: RecordArgs,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub noise_source: NoiseArgs,
    /// Write the model's scales and gains (JSON)
    #[arg(long)]
    pub diagnostics: Option<String>,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb hybrid`: `time,u,v,w,p,q,r` (ft/s, rad/s; p, q, r zero), the thesis's Hybrid
/// model (`turb_ade::hybrid::HybridModel`, the scenario's `hybrid` source) drawing the stream
/// `hybrid`.
pub fn run_hybrid(args: &HybridCmd, limits: &Limits) -> Result<()> {
    let outputs = GustOutputs::check(args.output.as_deref(), args.diagnostics.as_deref())?;
    let usage = |e: turb_ade::AdeError| CliError::Usage(e.to_string());
    let uh60 = args.condition.model(Uh60Coefficients::default())?;
    let iris = load("iris-plus-longitudinal")?;
    let mut h = HybridModel::new(&iris, FirstOrderCeti::iris_plus_derived(), &load("uh60")?, uh60)
        .map_err(usage)?;
    if let Some(scale) = args.lateral_scale {
        h = h.with_lateral_scale(scale).map_err(usage)?;
    }
    let n = record_samples(&args.record, limits)?;
    let noise = (args.noise_source.source(HYBRID_STREAM), 0);
    let gusts = h.generate(args.record.dt, n, noise).map_err(usage)?;
    let diagnostics = args.diagnostics.is_some().then(|| {
        serde_json::json!({
            "lateral_scale": h.lateral_scale,
            "u_per_delta": h.u_per_delta,
            "w_per_col_ft_s_per_in": h.w_per_col,
            "u_rms_closed_form_ft_s": h.u_rms_closed_form(),
            "iris_ceti": {"gain": h.iris.gain, "break_rad_s": h.iris.break_rad_s, "lag_per_s": h.lag_per_s},
        })
    });
    outputs.write(&turb_study::series::table(&gusts), diagnostics)
}

/// Runs `turb ade`: `time,u,v,w,p,q,r` (ft/s, rad/s) from the same histories `turb ceti`
/// writes for the same options and seed.
pub fn run_ade(args: &AdeCmd, limits: &Limits) -> Result<()> {
    let outputs = GustOutputs::check(args.common.output.as_deref(), args.diagnostics.as_deref())?;
    if args.ceti == CetiKind::IrisPlus {
        if let Some(v) = &args.vehicle {
            return Err(CliError::Usage(format!(
                "--vehicle {}: the iris-plus ADE maps through the Iris+ longitudinal model; --vehicle applies to --ceti uh60",
                turb_output::limits::quoted(v),
            )));
        }
        return run_iris_ade(args, &outputs, limits);
    }
    let spec = args.vehicle.as_deref().unwrap_or("uh60");
    let vehicle = load(spec)?;
    if vehicle.input_names() != UH60_CHANNELS {
        return Err(CliError::Usage(format!(
            "{}: the vehicle's inputs ({}) are not the CETI channels lat, lon, ped, col",
            spec,
            vehicle.input_names().join(", ")
        )));
    }
    let variant = args.bt;
    let map = vehicle_mapping_weighted(&vehicle, variant, args.weighting, None)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let (n, mut stream) = control_stream(CetiKind::Uh60, &args.common)?;
    let mut staged = Staged::new();
    if let Some(target) = &outputs.diagnostics {
        let d = turb_study::sources::ade_record(&map, &vehicle, variant);
        let text = serde_json::to_string_pretty(&d).expect("json") + "\n";
        staged.add(target, text.as_bytes())?;
    }
    let mut delta = [0.0; 4];
    let names = ["time", "u", "v", "w", "p", "q", "r"];
    write_rows(&outputs.gusts, &names, (n, args.common.record.dt), limits, staged, |values| {
        stream.step(&mut delta);
        let x = map.map_one(&delta).map_err(|e| CliError::Usage(e.to_string()))?;
        values.copy_from_slice(&x);
        Ok(())
    })
}
