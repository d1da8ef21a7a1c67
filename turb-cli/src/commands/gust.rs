//! `turb gust`: a gust time series `time,u,v,w,p,q,r`.

use super::noise_args::NoiseArgs;
use super::record_args::RecordArgs;
use super::turbulence_args::TurbulenceArgs;
use crate::error::Result;
use crate::output::TableOutput;
use crate::output::{Output, RecordWriter, TABLE_EXTENSIONS, check_streamed};
use clap::Args;
use std::io::IsTerminal;
use turb_filters::{GustConfig, Method, RateSigns, SinusoidOptions};
use turb_output::Format;
use turb_output::Table;
use turb_output::limits::{Limits, TEXT_BYTES_PER_VALUE};
use turb_output::number::number;

/// Options of `turb gust`.
#[derive(Debug, Args)]
pub struct GustArgs {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub turbulence: TurbulenceArgs,
    /// Realization method: ZOH forming filters (MATLAB's continuous blocks), Tustin (JSBSim
    /// ttTustin), the MIL-HDBK-1797 recursion (Dryden only), covariance-exact (Van Loan) at any
    /// step, sum of sinusoids or FFT synthesis on the exact spectrum
    #[arg(long, value_enum, default_value = "zoh")]
    pub method: Method,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub record: RecordArgs,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// Sign pair of the q and r filters: +q-r (MIL upper signs, MATLAB's default), +q+r
    /// (JSBSim), -q+r
    #[arg(long, value_enum, default_value = "+q-r", allow_hyphen_values = true)]
    pub signs: RateSigns,
    /// Terms per noise channel for --method sinusoids
    #[arg(long, default_value_t = 2048, allow_hyphen_values = true)]
    pub terms: usize,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Bytes held per sample by a whole record: the six components, the seven table columns
/// and their text, and for `fft` its spectra and buffer.
fn whole_record_bytes_per_sample(method: Method) -> u64 {
    // fft: two half-length complex spectra (2 x 16 B per 2 samples) and a real buffer (8 B)
    let fft = if method == Method::Fft { 16 + 8 } else { 0 };
    48 + 7 * (8 + TEXT_BYTES_PER_VALUE) + fft
}

/// Bytes of the sinusoid bank per term: four channels of rotor, coefficient and phasor
/// (16 bytes each), two of them with a rate coefficient.
const SINUSOID_BYTES_PER_TERM: f64 = 4.0 * 48.0 + 2.0 * 16.0;

/// Runs `turb gust`: state-space and sinusoid records stream to the output (CSV or NPY) in
/// blocks, so their length is bounded by the disk, not the memory; `fft` records and JSON
/// output are built whole, within the memory cap.
pub fn run(args: &GustArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let params = args.turbulence.params()?;
    let (dt, duration) = (args.record.dt, args.record.duration);
    let n = args.record.samples()?;
    let method = match args.method {
        Method::Sinusoids(_) => {
            limits.check(
                &format!("--terms {}", args.terms),
                args.terms as f64 * SINUSOID_BYTES_PER_TERM,
                &format!("{SINUSOID_BYTES_PER_TERM} B per term"),
            )?;
            Method::Sinusoids(SinusoidOptions { n_terms: args.terms, ..Default::default() })
        }
        other => other,
    };
    let signs = args.signs;
    let cfg = GustConfig::new(args.turbulence.model, params, args.turbulence.airspeed, dt)
        .method(method)
        .signs(signs)
        .noise(args.noise.source(turb_filters::GUST_STREAM))
        .check()?;
    output.check_space(n, 7)?;
    if method == Method::Fft || output.format() == Format::Json {
        let per = whole_record_bytes_per_sample(method);
        limits.check(
            &format!("--duration {} s at --dt {} s", number(duration), number(dt)),
            n as f64 * per as f64,
            &format!("{n} samples x {per} B; --method zoh, tustin, recursive, exact or sinusoids to .csv or .npy streams instead"),
        )?;
        let samples = cfg.generate(n, 0)?.samples;
        let time: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let mut cols = vec![time];
        cols.extend((0..6).map(|i| samples.iter().map(|s| s[i]).collect::<Vec<f64>>()));
        return Table::new(NAMES.map(String::from).to_vec(), cols).write(&output);
    }
    check_streamed(limits, "the streamed gust record", (BLOCK_STEPS.min(n) * 48) as f64)?;
    stream(&cfg, n, dt, &output)
}

const NAMES: [&str; 7] = ["time", "u", "v", "w", "p", "q", "r"];

/// Streams realization 0 of `cfg` to `output` in blocks of [`BLOCK_STEPS`] samples.
fn stream(cfg: &turb_filters::ValidGustConfig, n: usize, dt: f64, output: &Output) -> Result<()> {
    let mut g = cfg.generator(0)?;
    let mut w = RecordWriter::new(output, &NAMES, n)?;
    let mut block = vec![[0.0; 6]; BLOCK_STEPS.min(n)];
    let bar = (std::io::stderr().is_terminal() && n > 10 * BLOCK_STEPS)
        .then(|| indicatif::ProgressBar::new(n as u64));
    let mut k = 0;
    while k < n {
        crate::interrupt::check()?;
        let len = BLOCK_STEPS.min(n - k);
        g.fill(&mut block[..len]);
        for s in &block[..len] {
            let t = k as f64 * dt;
            w.row(&[t, s[0], s[1], s[2], s[3], s[4], s[5]])?;
            k += 1;
        }
        if let Some(b) = &bar {
            b.inc(len as u64);
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    w.finish()
}

/// Samples generated per block when streaming.
pub const BLOCK_STEPS: usize = 65_536;
