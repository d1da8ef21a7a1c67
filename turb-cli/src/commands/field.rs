//! `turb field`: correlated turbulence at the points of a CSV `name,x,y,z`; its options are
//! [`turb::field::FieldOptions`]. With a rotor (`--rotor-radius --blades --rpm --stations`),
//! a sweeping velocity or a number of modes it is the modal field
//! ([`turb::field::modes`]): at blade stations of a rotor at each point (one rotor at the
//! origin without `--points`), or at the points, frozen or swept.

use crate::error::{CliError, Result};
use clap::Args;
use turb::field::{
    FieldOptions, ModalSettings, Point, Rotor, Station, ValidModalField, modal_stations,
};
use turb::output::limits::{Limits, TEXT_BYTES_PER_VALUE, quoted, read_text};
use turb::output::number::number;
use turb::output::{Format, Output, RecordWriter, TABLE_EXTENSIONS, Table, check_streamed};

/// Options of `turb field`.
#[derive(Debug, Args)]
pub struct FieldArgs {
    /// Points CSV with columns name,x,y,z: body axes (x forward, y right, z down) from the
    /// reference point, in the length unit of --units
    #[arg(long, required_unless_present = "rotor_radius")]
    pub points: Option<String>,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub field: FieldOptions,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub modal: ModalArgs,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// The modal field's options: blade stations, modes and sweeping.
#[derive(Debug, Args)]
pub struct ModalArgs {
    /// Rotor radius R (length unit of --units): the field at blade stations of a rotor at
    /// each point of --points (one at the origin without it), disk in the body x-y plane;
    /// columns u (radial), v (along the blade's motion), w (body z) of blade k, station j:
    /// u_b{k}_s{j} (u_NAME_b{k}_s{j} with --points)
    #[arg(long, allow_hyphen_values = true, requires_all = ["blades", "rpm", "stations"])]
    pub rotor_radius: Option<f64>,
    /// Blades of the rotor, 1 to 64; blade k at azimuth 2 pi k / N at t = 0
    #[arg(long, requires = "rotor_radius")]
    pub blades: Option<usize>,
    /// Rotor speed, rev/min, signed: > 0 turns from +x towards +y (clockwise seen from
    /// above; a UH-60 main rotor is < 0)
    #[arg(long, allow_hyphen_values = true, requires = "rotor_radius")]
    pub rpm: Option<f64>,
    /// Blade stations as fractions r / R in (0, 1], comma-separated (station j is the j-th)
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        requires = "rotor_radius",
        action = clap::ArgAction::Set
    )]
    pub stations: Option<Vec<f64>>,
    /// Fourier modes per field of the modal synthesis, each 1 / M of the energy
    /// [default: 256]
    #[arg(long)]
    pub modes: Option<usize>,
    /// Random-sweeping velocity V_s, length/s rms per component: the field evolves in time
    /// (each mode decorrelates as exp(-(k V_s tau)^2 / 2)), so hover (--airspeed 0) sees
    /// turbulence; 0 is the frozen field [default: 0]
    #[arg(long, allow_hyphen_values = true)]
    pub sweep_velocity: Option<f64>,
}

impl ModalArgs {
    /// Whether the modal field is asked for.
    fn asked(&self) -> bool {
        self.rotor_radius.is_some() || self.modes.is_some() || self.sweep_velocity.is_some()
    }

    fn settings(&self) -> ModalSettings {
        let d = ModalSettings::default();
        ModalSettings {
            modes: self.modes.unwrap_or(d.modes),
            sweep: self.sweep_velocity.unwrap_or(d.sweep),
        }
    }

    /// The stations: the points, or a rotor at each (at the origin without points).
    fn stations(&self, points: Option<Vec<Point>>) -> Result<Vec<Station>> {
        let rotor = self.rotor_radius.map(|radius| Rotor {
            name: None,
            hub: [0.0; 3],
            normal: [0.0, 0.0, 1.0],
            radius,
            blades: self.blades.unwrap_or(0),
            rpm: self.rpm.unwrap_or(f64::NAN),
            stations: self.stations.clone().unwrap_or_default(),
        });
        Ok(modal_stations(points, rotor.as_ref())?)
    }
}

/// Frames synthesized per write when streaming.
const FRAMES_PER_WRITE: usize = 8192;

/// Runs `turb field`: CSV and NPY stream (memory of two synthesis blocks, whatever the
/// duration); JSON is built whole, within the memory cap.
pub fn run(args: &FieldArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let points = args.points.as_deref().map(|p| read_points(p, limits)).transpose()?;
    if args.modal.asked() {
        let stations = args.modal.stations(points)?;
        let field = args.field.check_modal(stations, args.modal.settings())?;
        return run_modal(args, &field, limits, &output);
    }
    let Some(points) = points else {
        let need = "a points CSV (--points) without --rotor-radius";
        return Err(turb::names::InvalidParameter::new("points", need, "none").into());
    };
    let field = args.field.check(points)?;
    let (n, columns) = (field.samples(), 1 + field.channels());
    let what = format!("{} points at block {} samples", field.points().len(), field.block());
    let stream_bytes = field.stream_bytes() + FRAMES_PER_WRITE as f64 * columns as f64 * 8.0;
    check_streamed(limits, &what, stream_bytes)?;
    let names = column_names(field.points().as_slice().iter().map(|p| p.name.as_str()));
    if output.format() == Format::Json {
        check_json(args, limits, &output, n, columns)?;
        let rec = field.record(0)?;
        return write_whole(&rec.values, field.dt(), names, &output);
    }
    output.check_space(n, columns)?;
    let mut s = field.stream(0)?;
    stream(|out| Ok(s.fill(out)?), (field.dt(), n, columns - 1), &names, &output)
}

/// The modal field's run: streamed as the Veers field's (memory of its modes).
fn run_modal(
    args: &FieldArgs,
    field: &ValidModalField,
    limits: &Limits,
    output: &Output,
) -> Result<()> {
    let (n, columns) = (field.samples(), 1 + field.channels());
    let what = format!("{} stations of {} modes", field.stations().len(), field.settings().modes);
    let stream_bytes = field.stream_bytes() + FRAMES_PER_WRITE as f64 * columns as f64 * 8.0;
    check_streamed(limits, &what, stream_bytes)?;
    let names = column_names(field.stations().iter().map(|s| s.name.as_str()));
    if output.format() == Format::Json {
        check_json(args, limits, output, n, columns)?;
        return write_whole(&field.record(0)?, field.dt(), names, output);
    }
    output.check_space(n, columns)?;
    let mut s = field.stream(0)?;
    stream(|out| Ok(s.fill(out)?), (field.dt(), n, columns - 1), &names, output)
}

/// A JSON table is built whole: its size within the memory cap, and the disk.
fn check_json(
    args: &FieldArgs,
    limits: &Limits,
    output: &Output,
    n: usize,
    columns: usize,
) -> Result<()> {
    let per = columns as f64 * (16 + TEXT_BYTES_PER_VALUE) as f64;
    let duration = number(args.field.record.duration);
    let detail = format!("{n} samples x {columns} columns; .csv or .npy stream instead");
    limits.check(&format!("duration {duration} s to JSON"), n as f64 * per, &detail)?;
    Ok(output.check_space(n, columns)?)
}

/// `time`, then `u_NAME, v_NAME, w_NAME` per point or station.
fn column_names<'a>(names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut out = vec!["time".to_string()];
    for name in names {
        out.extend(["u", "v", "w"].map(|c| format!("{c}_{name}")));
    }
    out
}

/// A whole record (`samples x channels`, row-major) as a table with its time column.
fn write_whole(values: &[f64], dt: f64, names: Vec<String>, output: &Output) -> Result<()> {
    let c = names.len() - 1;
    let len = values.len() / c;
    let mut cols = vec![(0..len).map(|k| k as f64 * dt).collect::<Vec<f64>>()];
    cols.extend((0..c).map(|ch| values.iter().skip(ch).step_by(c).copied().collect()));
    Ok(Table::new(names, cols).write(output)?)
}

/// Streams `n` frames of `c` channels from `fill` to the output, with the time column.
fn stream(
    mut fill: impl FnMut(&mut [f64]) -> Result<()>,
    (dt, n, c): (f64, usize, usize),
    names: &[String],
    output: &Output,
) -> Result<()> {
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut w = RecordWriter::new(output, &refs, n)?;
    let mut frames = vec![0.0; FRAMES_PER_WRITE.min(n) * c];
    let mut row = vec![0.0; c + 1];
    super::progress::in_blocks(n, FRAMES_PER_WRITE, |first, len| {
        fill(&mut frames[..len * c])?;
        for (k, frame) in frames[..len * c].chunks(c).enumerate() {
            row[0] = (first + k) as f64 * dt;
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
