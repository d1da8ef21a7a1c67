//! `turb wind`: the wind along a flight path, from a trajectory CSV.

use super::noise_args::NoiseArgs;
use crate::error::{CliError, Result};
use crate::output::{Output, TABLE_EXTENSIONS, TableOutput};
use clap::Args;
use turb_filters::{Method, RateSigns};
use turb_output::Table;
use turb_output::limits::Limits;
use turb_spectra::{Exceedance, LengthUnit, Model, Severity, Specification, TurbulenceSpec};
use turb_wind::{
    AngleUnit, Axis, DEFAULT_POWER_EXPONENT, FlightPhase, GustStart, OneMinusCosine, Shear,
    ShearLaw, TRAJECTORY_COLUMNS, Trajectory, WindConfig,
};

/// Options of `turb wind`.
#[derive(Debug, Args)]
pub struct WindArgs {
    /// Trajectory CSV with columns time (s, uniform steps), height (above ground), airspeed
    /// (true, relative to the air mass), phi, theta, psi (3-2-1 attitude)
    #[arg(long)]
    pub trajectory: String,
    /// Spectral model
    #[arg(long, value_enum)]
    pub model: Model,
    /// Specification whose scale-length convention is used
    #[arg(long, value_enum, default_value = "mil-f-8785c")]
    pub spec: Specification,
    /// Wind speed at 20 ft (6 m), length/s: the low-altitude intensities
    #[arg(long, allow_hyphen_values = true, conflicts_with = "severity")]
    pub w20: Option<f64>,
    /// Severity preset (its W20 and exceedance probability)
    #[arg(long, value_enum)]
    pub severity: Option<Severity>,
    /// Exceedance probability row above 1000 ft [default: 1e-2, or the severity's]
    #[arg(long, value_enum)]
    pub exceedance: Option<Exceedance>,
    /// Span b, length (4 R for a rotorcraft)
    #[arg(long, allow_hyphen_values = true)]
    pub span: f64,
    /// Mean wind at 20 ft, length/s [default: --w20, or the severity's]
    #[arg(long, allow_hyphen_values = true)]
    pub mean_wind: Option<f64>,
    /// Direction the mean wind comes from, deg clockwise from north
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub wind_direction: f64,
    /// Mean-wind profile with height
    #[arg(long, value_enum, default_value = "none")]
    pub shear: ShearLaw,
    /// Flight phase of the logarithmic profile's roughness length (c: 0.15 ft, other: 2 ft)
    #[arg(long, value_enum, default_value = "c")]
    pub flight_phase: FlightPhase,
    /// Exponent of the power-law profile
    #[arg(long, default_value_t = DEFAULT_POWER_EXPONENT, allow_hyphen_values = true)]
    pub shear_exponent: f64,
    /// A 1-cosine gust AXIS:AMPLITUDE:LENGTH:START (axis u, v or w in body axes; amplitude
    /// length/s; build-up length; start time s), repeatable
    #[arg(long, allow_hyphen_values = true)]
    pub discrete_gust: Vec<String>,
    /// Smallest airspeed the turbulence models take (hover), length/s [default: 1 ft/s]
    #[arg(long, allow_hyphen_values = true)]
    pub airspeed_floor: Option<f64>,
    /// Realization method (state-space methods)
    #[arg(long, value_enum, default_value = "zoh")]
    pub method: Method,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub noise: NoiseArgs,
    /// Sign pair of the q and r filters
    #[arg(long, value_enum, default_value = "+q-r", allow_hyphen_values = true)]
    pub signs: RateSigns,
    /// Length unit of the trajectory, the options and the output: ft or m
    #[arg(long, value_enum, default_value = "ft")]
    pub units: LengthUnit,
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
    let per_row = std::mem::size_of::<turb_wind::WindSample>() + 8 * NAMES.len();
    limits.check(
        &format!("{}: {rows} rows", args.trajectory),
        rows as f64 * per_row as f64 + Table::text_bytes(rows, NAMES.len()),
        &format!(
            "{rows} rows x ({per_row} B of samples and columns, and {} columns as text)",
            NAMES.len()
        ),
    )?;
    let cfg = config(args, dt)?.check()?;
    let wind = cfg.record(0, path.states())?;
    let mut cols = vec![Vec::with_capacity(rows); NAMES.len()];
    let f = args.units.from_feet(1.0);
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
    let bad = |e: turb_wind::WindError| CliError::Usage(format!("{path}: {e}"));
    let t = Trajectory::from_columns(cols, args.units, args.angles).map_err(bad)?;
    let dt = t.uniform_step_s().map_err(bad)?;
    Ok((t, dt))
}

/// The environment's configuration from the options (every length converted to ft).
fn config(args: &WindArgs, dt: f64) -> Result<WindConfig> {
    let ft = args.units.to_feet(1.0);
    let scaled = |v: Option<f64>| v.map(|x| x * ft);
    let turbulence = TurbulenceSpec {
        spec: args.spec,
        w20: scaled(args.w20),
        severity: args.severity,
        exceedance: args.exceedance,
        span: args.span * ft,
        units: LengthUnit::Feet,
        ..Default::default()
    };
    let mut cfg = WindConfig::new(args.model, turbulence, dt);
    cfg.method = args.method;
    cfg.noise = args.noise.source(turb_wind::WIND_STREAM);
    cfg.signs = args.signs;
    cfg.wind_from_deg = args.wind_direction;
    cfg.mean_wind_20ft_ft_s = scaled(args.mean_wind);
    cfg.shear = Shear::from_law(args.shear, args.flight_phase, args.shear_exponent)?;
    if let Some(floor) = args.airspeed_floor {
        cfg.airspeed_floor_ft_s = floor * ft;
    }
    cfg.gusts = args.discrete_gust.iter().map(|g| discrete_gust(g, ft)).collect::<Result<_>>()?;
    Ok(cfg)
}

/// `AXIS:AMPLITUDE:LENGTH:START` -> a 1-cosine gust (amplitude and length times `ft`).
fn discrete_gust(text: &str, ft: f64) -> Result<OneMinusCosine> {
    let bad = |why: &str| {
        CliError::Usage(format!(
            "--discrete-gust '{text}': {why} (AXIS:AMPLITUDE:LENGTH:START, e.g. w:3:80:5)"
        ))
    };
    let parts: Vec<&str> = text.split(':').collect();
    let [axis, amplitude, length, start] = parts[..] else { return Err(bad("four fields")) };
    let axis: Axis = axis.parse().map_err(|e: turb_wind::ParseNameError| bad(&e.to_string()))?;
    let num = |s: &str, name: &str| {
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(&format!("{name} must be a finite number")))
    };
    Ok(OneMinusCosine {
        axis,
        amplitude_ft_s: num(amplitude, "amplitude")? * ft,
        length_ft: num(length, "length")? * ft,
        start: GustStart::TimeS(num(start, "start")?),
    })
}
