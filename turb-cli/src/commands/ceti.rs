//! `turb ceti`: CETI control histories; `turb ade`: their gust equivalents.

use super::vehicle::load;
use crate::error::{CliError, Result};
use crate::output::{Output, RecordWriter, TABLE_EXTENSIONS, check_streamed, stdout_bytes};
use clap::Args;
use turb_ade::hybrid::{HybridModel, iris_mapping};
use turb_ade::{AdeModel, BtVariant, Weighting, vehicle_mapping_weighted};
use turb_output::Format;
use turb_output::Table;
use turb_output::limits::{Limits, TEXT_BYTES_PER_VALUE, sample_count};
use turb_output::number::number;

use turb_ceti::{
    CetiStream, FirstOrderCeti, NoiseConvention, UH60_CHANNELS, Uh60Ceti, Uh60Coefficients,
    generate,
};
use turb_output::{FileTarget, Staged};

/// Options shared by `turb ceti` and `turb ade` (sigma, U0, L scale the UH-60 model and the
/// Hybrid model's collective part; the Iris set is at its derivation condition).
#[derive(Debug, Args)]
pub struct CetiArgs {
    /// Turbulence intensity sigma_v = sigma_w, ft/s
    #[arg(long, allow_hyphen_values = true)]
    pub sigma: f64,
    /// Mean wind U0, ft/s
    #[arg(long, allow_hyphen_values = true)]
    pub u0: f64,
    /// Length L, ft (thesis: the UH-60 rotor radius)
    #[arg(long, default_value_t = 26.83, allow_hyphen_values = true)]
    pub length: f64,
    /// Use the alternative published coefficient set (pole 9.45, factor 3, pedal L 5.5 ft)
    #[arg(long)]
    pub alternative: bool,
    /// Time step, s
    #[arg(long, allow_hyphen_values = true)]
    pub dt: f64,
    /// Duration, s
    #[arg(long, allow_hyphen_values = true)]
    pub duration: f64,
    /// Seed of the noise streams (one per channel)
    #[arg(long, default_value_t = 0, allow_hyphen_values = true)]
    pub seed: u64,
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
    pub model: AdeModel,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub common: CetiArgs,
}

/// Options of `turb ade`.
#[derive(Debug, Args)]
pub struct AdeCmd {
    /// CETI model whose inputs are mapped: uh60, iris-plus, or hybrid (the thesis's Hybrid
    /// model: u, v from the Iris ADE x 0.2, w from the UH-60 collective)
    #[arg(long, value_enum, default_value = "uh60")]
    pub ceti: AdeModel,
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
    /// the uh60 CETI [default: uh60]; iris-plus and hybrid map through their own fixed
    /// vehicles and refuse it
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
    Uh60Ceti::new(coeffs, a.sigma, a.u0, a.length).map_err(|e| CliError::Usage(e.to_string()))
}

/// Bytes held per sample: the control histories (a 4-value row and its vector header),
/// the gusts, and the seven table columns with their text.
const BYTES_PER_SAMPLE: f64 = 72.0 + 48.0 + 7.0 * (8.0 + TEXT_BYTES_PER_VALUE as f64);

/// Number of samples of the run: validates dt and duration (and, first, the UH-60
/// parameters, which every model's options carry) and the memory the run holds.
fn steps(a: &CetiArgs, limits: &Limits) -> Result<usize> {
    uh60_model(a)?;
    let n = sample_count(a.duration, a.dt, "--duration", "--dt")?;
    limits.check(
        &format!("--duration {} s at --dt {} s", number(a.duration), number(a.dt)),
        n as f64 * BYTES_PER_SAMPLE,
        &format!("{n} samples x {BYTES_PER_SAMPLE} B"),
    )?;
    Ok(n)
}

/// The control stream of `model` (`UH60_CHANNELS`, or `lon` for the Iris) and its sample
/// count; validates dt, duration and (first) the UH-60 parameters.
fn control_stream(model: AdeModel, a: &CetiArgs) -> Result<(usize, CetiStream)> {
    uh60_model(a)?;
    let n = sample_count(a.duration, a.dt, "--duration", "--dt")?;
    let usage = |e: turb_ceti::CetiError| CliError::Usage(e.to_string());
    let tfs = match model {
        AdeModel::Uh60 => uh60_model(a)?.transfer_functions().map_err(usage)?.to_vec(),
        AdeModel::IrisPlus => {
            vec![FirstOrderCeti::iris_plus_derived().transfer_function().map_err(usage)?]
        }
        AdeModel::Hybrid => {
            return Err(CliError::Usage(
                "the hybrid model has no control history of its own: use turb ade --ceti hybrid"
                    .into(),
            ));
        }
    };
    let stream = CetiStream::new(&tfs, a.dt, a.seed, a.noise).map_err(usage)?;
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
    if args.model == AdeModel::Uh60 {
        names.extend(UH60_CHANNELS);
    } else {
        names.push("lon");
    }
    write_rows(&output, &names, (n, args.common.dt), limits, Staged::new(), |values| {
        stream.step(values);
        Ok(())
    })
}

/// The outputs of `turb ade`, checked before any work.
struct AdeOutputs {
    gusts: Output,
    diagnostics: Option<FileTarget>,
}

impl AdeOutputs {
    fn check(args: &AdeCmd) -> Result<Self> {
        let gusts = Output::check(args.common.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
        let diagnostics = match &args.diagnostics {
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

/// `turb ade --ceti iris-plus|hybrid`: the Iris ADE (M_q = 0: u_t only) and the Hybrid model.
fn run_small_quad(args: &AdeCmd, outputs: &AdeOutputs, limits: &Limits) -> Result<()> {
    let usage = |e: turb_ade::AdeError| CliError::Usage(e.to_string());
    let iris = load("iris-plus-longitudinal")?;
    let uh60 = load("uh60")?;
    let h = HybridModel::new(
        &iris,
        FirstOrderCeti::iris_plus_derived(),
        &uh60,
        uh60_model(&args.common)?,
    )
    .map_err(usage)?;
    let n = steps(&args.common, limits)?;
    let gusts = if args.ceti == AdeModel::Hybrid {
        h.generate(args.common.dt, n, args.common.seed).map_err(usage)?
    } else {
        let tf = h.lagged_input().map_err(usage)?;
        let d = generate(&[tf], args.common.dt, n, args.common.seed, args.common.noise)
            .map_err(|e| CliError::Usage(e.to_string()))?;
        let rows: Vec<[f64; 6]> =
            d.iter().map(|r| [h.u_per_delta * r[0], 0.0, 0.0, 0.0, 0.0, 0.0]).collect();
        turb_study::series::gusts(args.common.dt, &rows)?
    };
    let mut diagnostics = None;
    if args.diagnostics.is_some() {
        let map = iris_mapping(&iris).map_err(usage)?;
        let mut d = diagnostics_value(&map, &["u_t", "q_t"], &["delta_lag"]);
        d["vehicle"] = serde_json::json!(iris.name());
        d["iris_ceti"] = serde_json::json!({"gain": h.iris.gain, "break_rad_s": h.iris.break_rad_s, "lag_per_s": h.lag_per_s});
        if args.ceti == AdeModel::Hybrid {
            d["lateral_scale"] = serde_json::json!(h.lateral_scale);
            d["w_per_col_ft_s_per_in"] = serde_json::json!(h.w_per_col);
        }
        diagnostics = Some(d);
    }
    outputs.write(&turb_study::series::table(&gusts), diagnostics)
}

/// Runs `turb ade`: `time,u,v,w,p,q,r` (ft/s, rad/s) from the same histories `turb ceti`
/// writes for the same options and seed.
pub fn run_ade(args: &AdeCmd, limits: &Limits) -> Result<()> {
    let outputs = AdeOutputs::check(args)?;
    if args.ceti != AdeModel::Uh60 {
        if let Some(v) = &args.vehicle {
            return Err(CliError::Usage(format!(
                "--vehicle {}: the {} ADE maps through its own vehicles (the Iris+ longitudinal model{}); --vehicle applies to --ceti uh60",
                turb_output::limits::quoted(v),
                args.ceti,
                if args.ceti == AdeModel::Hybrid { " and the UH-60" } else { "" }
            )));
        }
        return run_small_quad(args, &outputs, limits);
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
    let (n, mut stream) = control_stream(AdeModel::Uh60, &args.common)?;
    let mut staged = Staged::new();
    if let Some(target) = &outputs.diagnostics {
        let d = turb_study::sources::ade_record(&map, &vehicle, variant);
        let text = serde_json::to_string_pretty(&d).expect("json") + "\n";
        staged.add(target, text.as_bytes())?;
    }
    let mut delta = [0.0; 4];
    let names = ["time", "u", "v", "w", "p", "q", "r"];
    write_rows(&outputs.gusts, &names, (n, args.common.dt), limits, staged, |values| {
        stream.step(&mut delta);
        let x = map.map_one(&delta).map_err(|e| CliError::Usage(e.to_string()))?;
        values.copy_from_slice(&x);
        Ok(())
    })
}

/// The mapping's diagnostics as a JSON object, for the command's own keys to join.
fn diagnostics_value(
    map: &turb_ade::AdeMapping,
    rows: &[&str],
    cols: &[&str],
) -> serde_json::Value {
    let d = turb_study::sources::mapping_diagnostics(map, rows, cols);
    serde_json::to_value(d).expect("diagnostics serialize")
}
