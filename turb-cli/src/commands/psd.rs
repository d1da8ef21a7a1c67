//! `turb psd`: Welch PSD of columns of a CSV file.

use super::welch_args::{check_welch_memory, column, params};
use crate::error::CliError;
use crate::error::Result;
use clap::Args;
use turb::analysis::WelchOptions;
use turb::output::limits::Limits;
use turb::output::{Output, TABLE_EXTENSIONS, Table};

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
    pub welch: WelchOptions,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb psd`: writes `frequency_hz` then one PSD column per input column.
pub fn run(args: &PsdArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let names = column_names(args)?;
    let table = Table::read_csv(&args.input, limits)?;
    let params = params(&args.welch, &table, &args.input)?;
    let names = match names {
        Some(n) => n,
        None => table.names.iter().filter(|n| *n != "time").cloned().collect(),
    };
    let sizes = params.sizes(table.rows())?;
    let bins = sizes.nfft / 2 + 1;
    check_welch_memory(limits, &sizes, Table::text_bytes(bins, names.len() + 1))?;
    let valid = params.check(table.rows())?;
    let mut out_names = vec!["frequency_hz".to_string()];
    let mut out_cols = vec![valid.frequencies_hz()];
    for name in &names {
        let x = column(&table, name, &args.input)?;
        out_cols.push(valid.psd(x)?.values);
        out_names.push(name.clone());
    }
    Ok(Table::new(out_names, out_cols).write(&output)?)
}

/// The columns asked for, each once (`--columns u,w --columns u` names `u` twice: an
/// error, as the table's own reader would refuse the header).
fn column_names(args: &PsdArgs) -> Result<Option<Vec<String>>> {
    let Some(c) = &args.columns else { return Ok(None) };
    if let Some((i, n)) = c.iter().enumerate().find(|(i, n)| c[..*i].contains(n)) {
        return Err(CliError::Usage(format!(
            "--columns: '{}' is named twice (item {})",
            turb::output::limits::quoted(n),
            i + 1
        )));
    }
    if c.iter().any(String::is_empty) {
        return Err(CliError::Usage("--columns: an empty column name".into()));
    }
    Ok(Some(c.clone()))
}
