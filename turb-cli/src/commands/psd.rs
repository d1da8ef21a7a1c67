//! `turb psd`: Welch PSD of columns of a CSV file.

use super::welch_args::{WelchArgs, column};
use crate::error::Result;
use crate::output::TableOutput;
use crate::output::{Output, TABLE_EXTENSIONS};
use clap::Args;
use turb_output::Table;
use turb_output::limits::Limits;

/// Options of `turb psd`.
#[derive(Debug, Args)]
pub struct PsdArgs {
    /// Input CSV with a header row (a `time` column in s gives the sampling frequency)
    #[arg(long)]
    pub input: String,
    /// Columns to analyse, comma separated [default: every column but `time`]
    #[arg(long, value_delimiter = ',')]
    pub columns: Option<Vec<String>>,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub welch: WelchArgs,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb psd`: writes `frequency_hz` then one PSD column per input column.
pub fn run(args: &PsdArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let table = Table::read_csv(&args.input, limits)?;
    let params = args.welch.params(&table, &args.input)?;
    let names: Vec<String> = match &args.columns {
        Some(c) => c.clone(),
        None => table.names.iter().filter(|n| *n != "time").cloned().collect(),
    };
    let valid = params.check(table.rows())?;
    let bins = valid.frequencies_hz().len();
    limits.check("the PSD", Table::text_bytes(bins, names.len() + 1), "columns as text")?;
    let mut out_names = vec!["frequency_hz".to_string()];
    let mut out_cols = vec![valid.frequencies_hz()];
    for name in &names {
        let x = column(&table, name, &args.input)?;
        out_cols.push(valid.psd(x)?.values);
        out_names.push(name.clone());
    }
    Table::new(out_names, out_cols).write(&output)
}
