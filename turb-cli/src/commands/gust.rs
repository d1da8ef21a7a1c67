//! `turb gust`: a gust time series `time,u,v,w,p,q,r`; its options are
//! [`turb::filters::GustOptions`].

use crate::error::Result;
use clap::Args;
use turb::filters::{GustOptions, Method, ValidGustConfig, record_bytes_per_sample};
use turb::names::Params;
use turb::output::limits::{Limits, TEXT_BYTES_PER_VALUE};
use turb::output::number::number;
use turb::output::{Format, Output, RecordWriter, TABLE_EXTENSIONS, Table, check_streamed};

/// Options of `turb gust`.
#[derive(Debug, Args)]
pub struct GustArgs {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub gust: GustOptions,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Bytes a table of the record holds per sample: seven columns and their text.
const TABLE_BYTES_PER_SAMPLE: f64 = 7.0 * (8 + TEXT_BYTES_PER_VALUE) as f64;

/// Runs `turb gust`: state-space and sinusoid records stream to the output (CSV or NPY) in
/// blocks, so their length is bounded by the disk, not the memory; `fft` records and JSON
/// output are built whole, within the memory cap.
pub fn run(args: &GustArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let realization = &args.gust.realization;
    let terms = realization.terms;
    limits.check(&format!("--terms {terms}"), realization.setup_bytes(), "the sinusoid bank")?;
    let valid = args.gust.check()?;
    let (cfg, n, dt) = (&valid.config, valid.samples, args.gust.record.dt);
    let method = cfg.config().method;
    if method == Method::Fft || output.format() == Format::Json {
        let per = record_bytes_per_sample(method) + TABLE_BYTES_PER_SAMPLE;
        limits.check(
            &format!("duration {} s at dt {} s", number(args.gust.record.duration), number(dt)),
            n as f64 * per,
            &format!("{n} samples x {per} B; --method zoh, tustin, recursive, exact or sinusoids to .csv or .npy streams instead"),
        )?;
        output.check_space(n, 7)?;
        let samples = cfg.generate(n, 0)?.samples;
        let time: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let mut cols = vec![time];
        cols.extend((0..6).map(|i| samples.iter().map(|s| s[i]).collect::<Vec<f64>>()));
        return Ok(Table::new(NAMES.map(String::from).to_vec(), cols).write(&output)?);
    }
    check_streamed(limits, "the streamed gust record", (BLOCK_STEPS.min(n) * 48) as f64)?;
    output.check_space(n, 7)?;
    stream(cfg, n, dt, &output)
}

const NAMES: [&str; 7] = ["time", "u", "v", "w", "p", "q", "r"];

/// Streams realization 0 of `cfg` to `output` in blocks of [`BLOCK_STEPS`] samples.
fn stream(cfg: &ValidGustConfig, n: usize, dt: f64, output: &Output) -> Result<()> {
    let mut g = cfg.generator(0)?;
    let mut w = RecordWriter::new(output, &NAMES, n)?;
    let mut block = vec![[0.0; 6]; BLOCK_STEPS.min(n)];
    super::progress::in_blocks(n, BLOCK_STEPS, |first, len| {
        g.fill(&mut block[..len]);
        for (k, s) in block[..len].iter().enumerate() {
            let t = (first + k) as f64 * dt;
            w.row(&[t, s[0], s[1], s[2], s[3], s[4], s[5]])?;
        }
        Ok(())
    })?;
    Ok(w.finish()?)
}

/// Samples generated per block when streaming.
pub const BLOCK_STEPS: usize = 65_536;
