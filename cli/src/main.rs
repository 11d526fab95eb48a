//! The `kingpin` command-line tool, a thin layer over the packages: clap commands, plots and progress
//! bars. `build-fmu` and `describe` use the vehicle package's FMU; `simulate` drives any FMI 2.0 or
//! 3.0 Co-Simulation FMU through `fmi::import`, `compare` sets such runs against a measured test and
//! `calibrate` fits parameters to it;
//! `optimise` and `sensitivity` call the `optimise` library.

/// `println!` that returns the write error instead of panicking (a full disk or a closed pipe on
/// standard output is an error, reported with exit code 2, never a panic).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout(), $($arg)*)
            .map_err(|e| anyhow::anyhow!("cannot write to standard output: {e}"))
    }};
}

mod build_fmu;
mod calibrate;
mod compare;
mod hardpoint_table;
mod hardpoints;
mod kinematics;
mod kinematics_compliance;
mod manoeuvre_report;
mod optimise;
mod plot;
#[cfg(feature = "mpi")]
mod ranks;
mod report;
mod report_kinematics;
mod rig_files;
mod sensitivity;
mod simulate;
mod validate;
mod validation_report;
mod vehicle_file;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "kingpin",
    version,
    about = "Suspension-steering-handling FMU and robust optimiser"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Package target/<profile>/libkingpin.so as an FMI 2.0 (or, with --fmi 3, FMI 3.0)
    /// Co-Simulation FMU.
    BuildFmu {
        /// Where to write the FMU (default: target/fmu/kingpin.fmu, or
        /// target/fmu/kingpin-fmi3.fmu with --fmi 3).
        #[arg(long)]
        out: Option<PathBuf>,
        /// The compiled FMU library (default: libkingpin.so next to this executable).
        #[arg(long)]
        library: Option<PathBuf>,
        /// The FMI version: 2 (the default) or 3. The library is the same; the modelDescription
        /// and the binary's folder differ.
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        fmi: u8,
        /// A vehicle file (TOML of the FMU's parameters by name, SI units): the FMU's start values
        /// are that car, for users of other FMI tools (shipped in resources/start-values.json).
        #[arg(long)]
        vehicle: Option<PathBuf>,
    },
    /// Print the modelDescription.xml of the kingpin FMU.
    Describe {
        /// The FMI version to describe it in: 2 (the default) or 3 (the FMI 3.0 modelDescription
        /// of the same variable table).
        #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
        fmi: u8,
    },
    /// Simulate an FMU (default: target/fmu/kingpin.fmu) and write the outputs as CSV.
    Simulate(simulate::Args),
    /// Compare simulations (CSV files or FMU runs) with a measured test: errors, ISO metrics, overlay.
    Compare(compare::Args),
    /// Identify parameters from measured tests and K&C rig tables (bounded least squares), with
    /// standard errors, 95 % intervals, correlations and identifiability warnings.
    Calibrate(calibrate::Args),
    /// Robust NSGA-II over an FMU study (or a benchmark with --problem), on threads or MPI ranks.
    Optimise(optimise::Args),
    /// Rebuild report.html in a study's output folder from the files there.
    Report {
        /// The output folder of `kingpin optimise`.
        #[arg(default_value = "target/optimise")]
        dir: PathBuf,
        /// The FMU to run for the histories (default: the study's).
        #[arg(long)]
        fmu: Option<PathBuf>,
    },
    /// A K&C rig on the kingpin car's front axle, with --set parameters against the baseline: the
    /// kinematic half (parallel travel, roll, steer) and the compliance half (lateral force in phase
    /// and opposed, braking, traction, aligning moment; the joints' rates), as CSV and SVG, and the
    /// compliance gradients printed.
    Kinematics(kinematics::Args),
    /// Read a front axle's hardpoint table (Adams Car [HARDPOINT] block, CSV or vehicle file),
    /// write it as a vehicle file and print its static alignment.
    Hardpoints(hardpoints::Args),
    /// Standardized regression coefficients (SRC, SRRC) with R² of a study's outputs.
    Sensitivity(sensitivity::Args),
    /// Re-evaluate designs (e.g. a pareto.csv) under a study's uncertainty on one common sample.
    Validate(validate::Args),
    /// Compare the model with its independent oracles and write a Markdown report with SVG plots.
    ValidationReport {
        /// Output folder.
        #[arg(long, default_value = "tests/validation")]
        out: PathBuf,
    },
}

/// A clap value parser for a count or a seed: a whole number, a negative one refused with the range
/// (clap alone would read `-1` as an unknown flag or as an unparsable digit).
pub fn whole<T: TryFrom<u64>>(s: &str) -> Result<T, String> {
    let short: String = s.chars().take(40).collect();
    match s.trim().parse::<i128>() {
        Ok(v) if v < 0 => Err(format!("{v} is negative: give a whole number from 0 up")),
        Ok(v) => u64::try_from(v)
            .ok()
            .and_then(|v| T::try_from(v).ok())
            .ok_or_else(|| format!("{v} is too large for a whole number here")),
        Err(_) => Err(format!("\"{short}\" is not a whole number")),
    }
}

/// The FMU at `path`, or why not: the importer's reason names the file where it can; else the
/// message says which (one place, so that no message names it twice). `hint` follows the reason.
pub fn load_fmu(path: &std::path::Path, hint: &str) -> anyhow::Result<fmi::import::Fmu> {
    fmi::import::Fmu::load(path).map_err(|e| {
        let (reason, shown) = (e.to_string(), path.display().to_string());
        if reason.contains(&shown) {
            anyhow::anyhow!("{reason}{hint}")
        } else {
            anyhow::anyhow!("cannot load {shown}: {reason}{hint}")
        }
    })
}

/// The refusal of `--mpi` by a kingpin built without the feature.
#[cfg(not(feature = "mpi"))]
pub const NO_MPI: &str = "--mpi: this kingpin was built without MPI; build it with `cargo build --release --features mpi` (needs an MPI library and libclang, e.g. Debian's libopenmpi-dev and libclang-dev)";

/// The worker threads a command runs: `--threads` if given (each owns an FMU instance, and more
/// than a few per core only add memory, so at most 8 per core), else one per core.
pub fn check_threads(threads: Option<usize>) -> anyhow::Result<usize> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    match threads {
        Some(t) if t == 0 || t > 8 * cores => anyhow::bail!(
            "--threads {t}: give 1 to {} (8 per core on this machine's {cores} cores)",
            8 * cores
        ),
        Some(t) => Ok(t),
        None => Ok(cores),
    }
}

fn main() -> ExitCode {
    // A reader that goes away (`kingpin … | head`) ends the process quietly, as for any Unix tool,
    // instead of making every write fail.
    // SAFETY: restoring the default disposition of SIGPIPE before any thread exists.
    unsafe { libc::signal(libc::SIGPIPE, libc::SIG_DFL) };
    let cli = Cli::parse();
    let result = match cli.command {
        Command::BuildFmu {
            out,
            library,
            fmi,
            vehicle,
        } => {
            let version = build_fmu::version(fmi);
            let out = out.unwrap_or_else(|| build_fmu::default_out(version));
            build_fmu::run(&out, library, version, vehicle.as_deref())
        }
        Command::Describe { fmi } => build_fmu::describe(build_fmu::version(fmi)),
        Command::Simulate(args) => simulate::run(&args),
        Command::Compare(args) => compare::run(&args),
        Command::Calibrate(args) => calibrate::run(&args),
        Command::ValidationReport { out } => validation_report::run(&out),
        Command::Optimise(args) => optimise::run(&args),
        Command::Kinematics(args) => kinematics::run(&args),
        Command::Hardpoints(args) => hardpoints::run(&args),
        Command::Sensitivity(args) => sensitivity::run(&args),
        Command::Validate(args) => validate::run(&args),
        Command::Report { dir, fmu } => report::write(&dir, fmu.as_deref())
            .and_then(|_| say!("wrote {}", dir.join("report.html").display())),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            use std::io::Write as _;
            let _ = writeln!(std::io::stderr(), "kingpin: error: {e:#}");
            ExitCode::from(2)
        }
    }
}
