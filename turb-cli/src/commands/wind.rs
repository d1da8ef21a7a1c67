//! `turb wind`: the wind along a flight path, from a trajectory CSV; its options are
//! [`turb::wind::WindOptions`].

use crate::error::{CliError, Result};
use clap::Args;
use turb::output::limits::Limits;
use turb::output::{Output, TABLE_EXTENSIONS, Table};
use turb::wind::{AngleUnit, TRAJECTORY_COLUMNS, Trajectory, WIND_STREAM, WindOptions};

/// Options of `turb wind`.
#[derive(Debug, Args)]
pub struct WindArgs {
    /// Trajectory CSV with columns time (s, uniform steps), height (above ground), airspeed
    /// (true, relative to the air mass), phi, theta, psi (3-2-1 attitude)
    #[arg(long)]
    pub trajectory: String,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub wind: WindOptions,
    /// Angle unit of the trajectory's phi, theta, psi
    #[arg(long, value_enum, default_value = "rad")]
    pub angles: AngleUnit,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Output columns: time, the body-axis wind, the rotational gusts, the NED wind, the
/// turbulence parameters used and the airspeed used.
const NAMES: [&str; 17] = [
    "time",
    "u",
    "v",
    "w",
    "p",
    "q",
    "r",
    "wind_north",
    "wind_east",
    "wind_down",
    "sigma_u",
    "sigma_v",
    "sigma_w",
    "length_u",
    "length_v",
    "length_w",
    "airspeed_used",
];

/// Runs `turb wind`.
pub fn run(args: &WindArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let table = Table::read_csv(&args.trajectory, limits)?;
    let (path, dt) = trajectory(args, &table)?;
    let rows = path.states().len();
    let per_row = std::mem::size_of::<turb::wind::WindSample>() + 8 * NAMES.len();
    limits.check(
        &format!("{}: {rows} rows", args.trajectory),
        rows as f64 * per_row as f64 + Table::text_bytes(rows, NAMES.len()),
        &format!(
            "{rows} rows x ({per_row} B of samples and columns, and {} columns as text)",
            NAMES.len()
        ),
    )?;
    let cfg = args.wind.config(dt, WIND_STREAM)?.check()?;
    let wind = cfg.record(0, path.states())?;
    let mut cols = vec![Vec::with_capacity(rows); NAMES.len()];
    let f = args.wind.intensity.units.from_feet(1.0);
    for (k, w) in wind.iter().enumerate() {
        let row = [
            path.time_s()[k],
            w.body_ft_s[0] * f,
            w.body_ft_s[1] * f,
            w.body_ft_s[2] * f,
            w.rates_rad_s[0],
            w.rates_rad_s[1],
            w.rates_rad_s[2],
            w.ned_ft_s[0] * f,
            w.ned_ft_s[1] * f,
            w.ned_ft_s[2] * f,
            w.sigma_ft_s[0] * f,
            w.sigma_ft_s[1] * f,
            w.sigma_ft_s[2] * f,
            w.length_ft[0] * f,
            w.length_ft[1] * f,
            w.length_ft[2] * f,
            w.airspeed_used_ft_s * f,
        ];
        for (c, v) in cols.iter_mut().zip(row) {
            c.push(v);
        }
    }
    Table::new(NAMES.map(String::from).to_vec(), cols).write(&output)?;
    Ok(())
}

/// The trajectory (ft, rad) and its step (s): the time column
/// must be uniform.
fn trajectory(args: &WindArgs, table: &Table) -> Result<(Trajectory, f64)> {
    let path = &args.trajectory;
    let column = |n: &str| {
        table.column(n).ok_or_else(|| {
            CliError::Usage(format!(
                "{path}: no '{n}' column (need {})",
                TRAJECTORY_COLUMNS.join(",")
            ))
        })
    };
    let cols = [
        column("time")?,
        column("height")?,
        column("airspeed")?,
        column("phi")?,
        column("theta")?,
        column("psi")?,
    ];
    let bad = |e: turb::wind::WindError| CliError::Usage(format!("{path}: {e}"));
    let t = Trajectory::from_columns(cols, args.wind.intensity.units, args.angles).map_err(bad)?;
    let dt = t.uniform_step_s().map_err(bad)?;
    Ok((t, dt))
}
