//! `turb lsim`: simulate a model file over inputs from a CSV file.

use crate::error::{CliError, Result};
use crate::model_io::read_model;
use clap::Args;
use turb::lti::{Interpolation, LsimStepper, StateSpace, lsim};
use turb::output::limits::Limits;
use turb::output::{Format, Output, RecordWriter, TABLE_EXTENSIONS, Table};

/// Options of `turb lsim`.
#[derive(Debug, Args)]
pub struct LsimArgs {
    /// Model file (.json or .toml); a discrete model (dt set) is stepped directly
    #[arg(long)]
    pub model: String,
    /// Input CSV: a `time` column in s, then the inputs (by the model's input names, or
    /// all other columns in order)
    #[arg(long)]
    pub input: String,
    /// Initial state, comma separated
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub x0: Option<Vec<f64>>,
    /// Input interpolation for a continuous model
    #[arg(long, value_enum, default_value = "foh")]
    pub interp: Interpolation,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb lsim`: writes `time` then one column per model output.
pub fn run(args: &LsimArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let file = read_model(&args.model, limits)?;
    let sys = file.to_state_space()?;
    if sys.n_outputs() == 0 {
        return Err(CliError::Usage(format!("{}: the model has no outputs", args.model)));
    }
    let table = Table::read_csv(&args.input, limits)?;
    let time = table
        .column("time")
        .ok_or_else(|| CliError::Usage(format!("{}: no 'time' column", args.input)))?
        .to_vec();
    let input_names = file.input_names_or_default();
    let by_name: Option<Vec<&[f64]>> = input_names.iter().map(|n| table.column(n)).collect();
    let inputs: Vec<&[f64]> = match by_name {
        Some(cols) => cols,
        None => {
            let others: Vec<&[f64]> = table
                .names
                .iter()
                .zip(&table.columns)
                .filter(|(n, _)| *n != "time")
                .map(|(_, c)| c.as_slice())
                .collect();
            if others.len() != sys.n_inputs() {
                return Err(CliError::Usage(format!(
                    "{}: the model has {} inputs ({}) but the file has {} input columns",
                    args.input,
                    sys.n_inputs(),
                    input_names.join(", "),
                    others.len()
                )));
            }
            others
        }
    };
    let interp = args.interp;
    let mut names = vec!["time".to_string()];
    names.extend(file.output_names_or_default());
    let sim =
        Simulation { sys: &sys, time: &time, inputs: &inputs, x0: args.x0.as_deref(), interp };
    sim.write(&names, &output, limits)
}

/// A simulation over sampled inputs, written as `time` then the outputs.
pub struct Simulation<'a> {
    /// The model.
    pub sys: &'a StateSpace,
    /// Sample times, s (uniform).
    pub time: &'a [f64],
    /// One column per model input.
    pub inputs: &'a [&'a [f64]],
    /// Initial state (zero if `None`).
    pub x0: Option<&'a [f64]>,
    /// Input interpolation of a continuous model.
    pub interp: Interpolation,
}

impl Simulation<'_> {
    /// Streams the rows to a CSV or NPY output (or stdout) as they are computed: the memory
    /// is the input table's, whatever the length. JSON output is built whole, within the
    /// memory cap. An output that overflows is an error naming the time and the poles.
    pub fn write(&self, names: &[String], output: &Output, limits: &Limits) -> Result<()> {
        let rows = self.time.len();
        let (m, p) = (self.sys.n_inputs(), self.sys.n_outputs());
        if output.format() == Format::Json {
            check_simulation_memory(limits, rows, self.sys)?;
            let mut u = vec![0.0; rows * m];
            for (j, col) in self.inputs.iter().enumerate() {
                for (k, v) in col.iter().enumerate() {
                    u[k * m + j] = *v;
                }
            }
            let r = lsim(self.sys, &u, self.time, self.x0, self.interp)?;
            let mut cols = vec![self.time.to_vec()];
            cols.extend((0..p).map(|j| r.output_column(j)));
            return Ok(Table::new(names.to_vec(), cols).write(output)?);
        }
        output.check_space(rows, p + 1)?;
        let input_row = |k: usize, u: &mut [f64]| {
            for (j, col) in self.inputs.iter().enumerate() {
                u[j] = col[k];
            }
        };
        let (mut u, mut row) = (vec![0.0; m], vec![0.0; p + 1]);
        input_row(0, &mut u);
        let dt = turb::lti::lsim::uniform_step(self.time)?;
        let mut sim = LsimStepper::new(self.sys, dt, self.x0, &u, self.interp)?;
        let header: Vec<&str> = names.iter().map(String::as_str).collect();
        let mut w = RecordWriter::new(output, &header, rows)?;
        for (k, &t) in self.time.iter().enumerate() {
            if k % 4096 == 0 {
                crate::interrupt::check()?;
            }
            input_row(k, &mut u);
            row[0] = t;
            sim.step(&u, &mut row[1..]);
            if row[1..].iter().any(|y| !y.is_finite()) {
                return Err(turb::lti::diverged(self.sys, t).into());
            }
            w.row(&row)?;
        }
        Ok(w.finish()?)
    }
}

/// Refuses a simulation of `rows` samples whose inputs, states, outputs and output text
/// (8 bytes a value held, plus the text of `time` and the outputs) exceed the memory cap.
pub fn check_simulation_memory(limits: &Limits, rows: usize, sys: &StateSpace) -> Result<()> {
    let (n, m, p) = (sys.n_states(), sys.n_inputs(), sys.n_outputs());
    let held = rows as f64 * (m + n + 2 * p) as f64 * 8.0;
    limits.check(
        "the simulation",
        held + Table::text_bytes(rows, p + 1),
        &format!("{rows} samples x ({m} inputs + {n} states + {p} outputs)"),
    )?;
    Ok(())
}
