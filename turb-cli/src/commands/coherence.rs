//! `turb coherence`: magnitude-squared coherence between two columns of a CSV file.

use super::welch_args::{check_welch_memory, column, params};
use crate::error::Result;
use clap::Args;
use turb::analysis::WelchOptions;
use turb::output::limits::Limits;
use turb::output::{Output, TABLE_EXTENSIONS, Table};

/// Options of `turb coherence`.
#[derive(Debug, Args)]
pub struct CoherenceArgs {
    /// Input CSV with a header row
    #[arg(long)]
    pub input: String,
    /// Column of the first signal (input)
    #[arg(long)]
    pub x: String,
    /// Column of the second signal (output)
    #[arg(long)]
    pub y: String,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub welch: WelchOptions,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb coherence`: writes `frequency_hz,coherence`.
pub fn run(args: &CoherenceArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let table = Table::read_csv(&args.input, limits)?;
    let params = params(&args.welch, &table, &args.input)?;
    let x = column(&table, &args.x, &args.input)?;
    let y = column(&table, &args.y, &args.input)?;
    let sizes = params.sizes(table.rows())?;
    check_welch_memory(limits, &sizes, Table::text_bytes(sizes.nfft / 2 + 1, 2))?;
    let c = params.check(table.rows())?.coherence(x, y)?;
    let table =
        Table::new(vec!["frequency_hz".into(), "coherence".into()], vec![c.frequency_hz, c.values]);
    Ok(table.write(&output)?)
}
