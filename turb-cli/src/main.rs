//! `turb`: turbulence, linear simulation and spectral analysis from the command line.
//!
//! Every subcommand writes CSV to stdout unless `-o FILE` names a `.csv`, `.npy` or `.json`
//! file; bad input prints one line on stderr and exits with status 2, and an output file is
//! written whole or not at all.

use turb::output::limits::Limits;
use turb_cli::error::{CliError, with_flags};
use turb_cli::{commands, model_io};

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

/// Turbulence for rotorcraft and UAM flight simulation: spectra, gusts, linear simulation.
#[derive(Debug, Parser)]
#[command(name = "turb", version, about, long_about = None)]
struct Cli {
    /// Memory a command may use, e.g. 4GiB or 500MB [default: half of this machine's memory]
    #[arg(long, global = true, value_name = "SIZE")]
    max_memory: Option<String>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Welch power spectral density of CSV columns (defaults as scipy.signal.welch)
    #[command(
        after_help = "Example:\n  turb psd --input flight.csv --columns u,w --nperseg 1024 -o psd.csv"
    )]
    Psd(commands::psd::PsdArgs),
    /// Magnitude-squared coherence of two CSV columns
    #[command(after_help = "Example:\n  turb coherence --input log.csv --x lat --y p -o coh.csv")]
    Coherence(commands::coherence::CoherenceArgs),
    /// Discretize a continuous model file (ZOH, FOH or Tustin)
    #[command(
        after_help = "Example:\n  turb c2d --model filter.json --dt 0.01 --method tustin -o filter_d.json"
    )]
    C2d(commands::c2d::C2dArgs),
    /// Gust time series time,u,v,w,p,q,r (Dryden / von Karman, six methods)
    #[command(
        after_help = "Examples:\n  turb gust --model von-karman --altitude 20 --w20 15 --airspeed 15 --span 26 --dt 0.01 --duration 600 --seed 1 -o gusts.csv\n  turb gust --model dryden --method exact --sigma 3 --length 500 --airspeed 50 --span 30 --dt 0.1 --duration 60 -o g.npy"
    )]
    Gust(commands::gust::GustArgs),
    /// Correlated turbulence at many points of a vehicle: time and u_NAME, v_NAME, w_NAME
    /// per point of a CSV name,x,y,z (body axes, the length unit of --units)
    #[command(
        after_help = "Examples:\n  turb field --points rotors.csv --model von-karman --altitude 100 --w20 25 --airspeed 40 --span 10 --dt 0.01 --duration 600 --seed 1 -o field.csv\n  turb field --points hubs.csv --model dryden --sigma 5 --length 1750 --airspeed 60 --span 10 --dt 0.02 --duration 60 --coherence iec -o f.npy"
    )]
    Field(commands::field::FieldArgs),
    /// The wind along a flight path: body-axis wind, rotational gusts and the NED wind from
    /// a trajectory CSV (time,height,airspeed,phi,theta,psi)
    #[command(
        after_help = "Example:\n  turb wind --trajectory climb.csv --model dryden --w20 15 --span 26 --shear log --wind-direction 270 --angles deg --discrete-gust w:3:80:5 -o wind.csv"
    )]
    Wind(commands::wind::WindArgs),
    /// Analytic temporal PSD of one turbulence component: omega_rad_s,psd
    #[command(
        after_help = "Example:\n  turb spectrum --model von-karman --component w --altitude 20 --w20 15 --airspeed 15 --span 26 -o w.csv"
    )]
    Spectrum(commands::spectrum::SpectrumArgs),
    /// Write or describe a vehicle model (presets from rotor physics, or a file)
    #[command(
        after_help = "Examples:\n  turb vehicle --preset uh60 -o uh60.json\n  turb vehicle --preset nasa-quad --describe"
    )]
    Vehicle(commands::vehicle::VehicleArgs),
    /// Response of a vehicle to a gust CSV (outputs u, v, w, p, q, r)
    #[command(
        after_help = "Example:\n  turb simulate --vehicle nasa-quad --gusts gusts.csv --stabilize mirror -o response.csv"
    )]
    Simulate(commands::simulate::SimulateArgs),
    /// CETI control histories (UH-60: time,lat,lon,ped,col in inches)
    #[command(
        after_help = "Example:\n  turb ceti --model uh60 --sigma 3 --u0 15 --dt 0.01 --duration 600 --seed 1 -o ceti.csv"
    )]
    Ceti(commands::ceti::CetiCmd),
    /// Gust equivalents (ADE) of CETI histories: time,u,v,w,p,q,r
    #[command(
        after_help = "Example:\n  turb ade --ceti uh60 --bt columns --sigma 3 --u0 15 --dt 0.01 --duration 600 --seed 1 --diagnostics ade.json -o ade.csv"
    )]
    Ade(commands::ceti::AdeCmd),
    /// The thesis's Hybrid model: time,u,v,w,p,q,r (u, v from the Iris ADE, w from the
    /// UH-60 collective CETI)
    #[command(
        after_help = "Example:\n  turb hybrid --sigma 3 --u0 15 --dt 0.01 --duration 600 --seed 1 -o hybrid.csv"
    )]
    Hybrid(commands::ceti::HybridCmd),
    /// Simulate a model file over inputs from a CSV file
    #[command(
        after_help = "Example:\n  turb lsim --model plant.json --input u.csv --interp zoh -o y.csv"
    )]
    Lsim(commands::lsim::LsimArgs),
    /// Run a whole study from a scenario file (series, spectra, figures, summary.json)
    #[command(
        after_help = "Example:\n  turb run scenarios/thesis/uh60_ceti_ade.toml -o results/uh60"
    )]
    Run(commands::run::RunArgs),
}

/// A clap error as one line: its first paragraph (which lists missing arguments by name),
/// without the `error: ` prefix.
fn clap_one_line(e: &clap::Error) -> String {
    let text = e.to_string();
    let first: Vec<&str> = text
        .lines()
        .skip_while(|l| l.trim().is_empty())
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect();
    let line = first.join(" ");
    let line = line.trim_start_matches("error: ");
    if line.is_empty() { "invalid arguments".to_string() } else { line.to_string() }
}

/// The long flags of the subcommand `name` (and the global ones).
fn command_flags(name: Option<&str>) -> Vec<String> {
    let cli = Cli::command();
    let global = cli.get_arguments().filter_map(|a| a.get_long()).map(String::from);
    let sub = name.and_then(|n| cli.find_subcommand(n)).into_iter();
    let local = sub.flat_map(|s| s.get_arguments().filter_map(|a| a.get_long()).map(String::from));
    global.chain(local).collect()
}

fn main() {
    let parsed = Cli::command().try_get_matches().and_then(|m| Ok((Cli::from_arg_matches(&m)?, m)));
    let (cli, matches) = match parsed {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                // Through the checked writer: `turb help > /dev/full` is an error (exit 2),
                // a closed pipe quiet (141).
                match turb::output::stdout_bytes(e.to_string().as_bytes()).map_err(CliError::from) {
                    Ok(()) => std::process::exit(0),
                    Err(CliError::BrokenPipe) => std::process::exit(141),
                    Err(err) => {
                        eprintln!("turb: {err}");
                        std::process::exit(2);
                    }
                }
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                let _ = e.print();
                std::process::exit(2);
            }
            eprintln!("turb: {}", clap_one_line(&e));
            std::process::exit(2);
        }
    };
    turb_cli::interrupt::install();
    let result =
        Limits::new(cli.max_memory.as_deref()).map_err(CliError::from).and_then(|limits| {
            let l = &limits;
            match &cli.command {
                Command::Psd(a) => commands::psd::run(a, l),
                Command::Coherence(a) => commands::coherence::run(a, l),
                Command::C2d(a) => commands::c2d::run(a, l),
                Command::Lsim(a) => commands::lsim::run(a, l),
                Command::Gust(a) => commands::gust::run(a, l),
                Command::Field(a) => commands::field::run(a, l),
                Command::Wind(a) => commands::wind::run(a, l),
                Command::Ceti(a) => commands::ceti::run_ceti(a, l),
                Command::Ade(a) => commands::ceti::run_ade(a, l),
                Command::Hybrid(a) => commands::ceti::run_hybrid(a, l),
                Command::Vehicle(a) => commands::vehicle::run(a, l),
                Command::Simulate(a) => commands::simulate::run(a, l),
                Command::Spectrum(a) => commands::spectrum::run(a, l),
                Command::Run(a) => commands::run::run(a, l),
            }
        });
    match result {
        Ok(()) => {}
        // A closed pipe ends quietly with the status of a process killed by SIGPIPE
        // (128 + 13), as `yes | head` does.
        Err(CliError::BrokenPipe) => std::process::exit(141),
        Err(e) if e.is_interrupted() => {
            eprintln!("turb: {}", CliError::Interrupted);
            std::process::exit(turb_cli::interrupt::EXIT_INTERRUPTED);
        }
        Err(e) => {
            let message = model_io::one_line(&e.to_string());
            let flags = command_flags(matches.subcommand_name());
            let flags: Vec<&str> = flags.iter().map(String::as_str).collect();
            eprintln!("turb: {}", with_flags(&message, &flags));
            std::process::exit(2);
        }
    }
}
