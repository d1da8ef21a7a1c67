//! `turb field`: correlated turbulence at the points of a CSV `name,x,y,z`; its options are
//! [`turb::field::FieldOptions`].

use crate::error::{CliError, Result};
use clap::Args;
use turb::field::{FieldOptions, Point, ValidField};
use turb::output::limits::{Limits, TEXT_BYTES_PER_VALUE, quoted, read_text};
use turb::output::number::number;
use turb::output::{Format, Output, RecordWriter, TABLE_EXTENSIONS, Table, check_streamed};

/// Options of `turb field`.
#[derive(Debug, Args)]
pub struct FieldArgs {
    /// Points CSV with columns name,x,y,z: body axes (x forward, y right, z down) from the
    /// reference point, in the length unit of --units
    #[arg(long)]
    pub points: String,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub field: FieldOptions,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Frames synthesized per write when streaming.
const FRAMES_PER_WRITE: usize = 8192;

/// Runs `turb field`: CSV and NPY stream (memory of two synthesis blocks, whatever the
/// duration); JSON is built whole, within the memory cap.
pub fn run(args: &FieldArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let points = read_points(&args.points, limits)?;
    let field = args.field.check(points)?;
    let (n, columns) = (field.samples(), 1 + field.channels());
    let what = format!("{} points at block {} samples", field.points().len(), field.block());
    let stream_bytes = field.stream_bytes() + FRAMES_PER_WRITE as f64 * columns as f64 * 8.0;
    check_streamed(limits, &what, stream_bytes)?;
    let names = column_names(&field);
    if output.format() == Format::Json {
        let per = columns as f64 * (16 + TEXT_BYTES_PER_VALUE) as f64;
        let duration = number(args.field.record.duration);
        let detail = format!("{n} samples x {columns} columns; .csv or .npy stream instead");
        limits.check(&format!("duration {duration} s to JSON"), n as f64 * per, &detail)?;
        output.check_space(n, columns)?;
        return write_whole(&field, names, &output);
    }
    output.check_space(n, columns)?;
    stream(&field, &names, &output)
}

/// `time`, then `u_NAME, v_NAME, w_NAME` per point.
fn column_names(field: &ValidField) -> Vec<String> {
    let mut names = vec!["time".to_string()];
    for p in field.points().as_slice() {
        names.extend(["u", "v", "w"].map(|c| format!("{c}_{}", p.name)));
    }
    names
}

fn write_whole(field: &ValidField, names: Vec<String>, output: &Output) -> Result<()> {
    let rec = field.record(0)?;
    let c = field.channels();
    let mut cols = vec![(0..rec.len()).map(|k| k as f64 * field.dt()).collect::<Vec<f64>>()];
    cols.extend((0..c).map(|ch| rec.values.iter().skip(ch).step_by(c).copied().collect()));
    Ok(Table::new(names, cols).write(output)?)
}

fn stream(field: &ValidField, names: &[String], output: &Output) -> Result<()> {
    let (n, c) = (field.samples(), field.channels());
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut w = RecordWriter::new(output, &refs, n)?;
    let mut s = field.stream(0)?;
    let mut frames = vec![0.0; FRAMES_PER_WRITE.min(n) * c];
    let mut row = vec![0.0; c + 1];
    super::progress::in_blocks(n, FRAMES_PER_WRITE, |first, len| {
        s.fill(&mut frames[..len * c])?;
        for (k, frame) in frames[..len * c].chunks(c).enumerate() {
            row[0] = (first + k) as f64 * field.dt();
            row[1..].copy_from_slice(frame);
            w.row(&row)?;
        }
        Ok(())
    })?;
    Ok(w.finish()?)
}

/// The points of a CSV `name,x,y,z` (header required, any column order), read within a
/// fifth of the memory cap; a missing column, a cell that is not a number, or a row of
/// the wrong width is an error naming the file and the line.
fn read_points(path: &str, limits: &Limits) -> Result<Vec<Point>> {
    let text = read_text(
        path,
        limits.max_memory_bytes / 5,
        "a fifth of the memory cap: --max-memory to change it",
    )?;
    let bad = |m: String| CliError::Usage(format!("{path}: {m}"));
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
    let header: Vec<String> =
        rdr.headers().map_err(|e| bad(e.to_string()))?.iter().map(String::from).collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| bad(format!("no '{name}' column (need name,x,y,z)")))
    };
    let (ci, cx, cy, cz) = (col("name")?, col("x")?, col("y")?, col("z")?);
    let mut points = Vec::new();
    for (r, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| bad(e.to_string()))?;
        let line = r + 2;
        let num = |c: usize| -> Result<f64> {
            let cell = rec.get(c).unwrap_or("");
            cell.parse().map_err(|_| {
                bad(format!(
                    "line {line}, column '{}': '{}' is not a number",
                    quoted(&header[c]),
                    quoted(cell)
                ))
            })
        };
        let name = rec.get(ci).unwrap_or("").to_string();
        points.push(Point::new(name, [num(cx)?, num(cy)?, num(cz)?]));
    }
    Ok(points)
}
