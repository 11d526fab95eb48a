//! `kingpin calibrate STUDY`: the parameters that explain measured tests and rig tables, with how
//! sure they are. The study ([`study`], checked by [`check`]) names the parameters with bounds and
//! optional priors, the measured time histories (driven through the FMU as `kingpin compare`
//! drives them) and K&C rig tables ([`rig`]: both halves of `kingpin kinematics`); [`residuals`]
//! turns a parameter point into weighted residuals; the bounded Levenberg–Marquardt fit and its
//! linearised covariance are `optimise::least_squares`, the optional residual bootstrap
//! `optimise::bootstrap` ([`bootstrap`]); [`outputs`] writes calibration.json, the calibrated
//! vehicle file, the `[[uncertain]]` fragment, the overlays and the HTML report.

mod bootstrap;
pub mod check;
mod outputs;
mod residuals;
mod rig;
pub mod study;

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use anyhow::{Result, bail};
use optimise::least_squares::{self, Fit, FitError, Settings};
use optimise::sampling::{Method, unit_points};

use residuals::Model;
use study::limits;

/// `kingpin calibrate` arguments.
#[derive(clap::Args)]
pub struct Args {
    /// The calibration study (TOML; docs/calibrate.md).
    pub study: PathBuf,
    /// Output folder: calibration.json, calibrated.toml, uncertain.toml, the overlays and
    /// calibration.html.
    #[arg(long, default_value = "target/calibrate")]
    pub out: PathBuf,
    /// Worker threads, each running one FMU instance (default: one per core).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Seed of the extra starts' draws (default: the study's, else 1).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Run under MPI (`mpirun -n K kingpin calibrate … --mpi`): rank 0 fits, ranks 1…K−1 run the
    /// tests (--threads each, default 1). Needs a kingpin built with `--features mpi`.
    #[arg(long)]
    pub mpi: bool,
    /// With --mpi: runs per message to a worker (default: about 1/16 of a batch's runs per worker).
    #[arg(long, requires = "mpi", value_parser = crate::whole::<usize>, allow_negative_numbers = true)]
    pub mpi_batch: Option<usize>,
}

/// A correlation above this in magnitude means the tests cannot separate the pair.
pub const INSEPARABLE: f64 = 0.95;

/// The best of the fits from every start, with where each start began and ended.
pub struct Outcome {
    /// The best fit (lowest cost; the earlier start on a tie).
    pub best: Fit,
    /// Per start: its first point, its cost at the end, its stop reason and Jacobians.
    pub starts: Vec<(Vec<f64>, f64, least_squares::Stop, usize)>,
    /// The linearised uncertainty at the best fit.
    pub uncertainty: least_squares::Uncertainty,
    /// FMU runs of the fit.
    pub runs: usize,
    /// The bootstrap's refits, if the study asks for them.
    pub bootstrap: Option<bootstrap::Replicates>,
}

/// The fit's starting points: the study's start values, then `starts − 1` Latin-hypercube points
/// in the bounds from the seed.
fn starting_points(s: &check::Checked) -> Vec<Vec<f64>> {
    let first: Vec<f64> = s.parameters.iter().map(|p| p.start).collect();
    let extra = unit_points(
        Method::LatinHypercube,
        s.fit.starts - 1,
        s.parameters.len(),
        s.seed,
        0,
    );
    std::iter::once(first)
        .chain(extra.into_iter().map(|u| {
            u.iter()
                .zip(&s.parameters)
                .map(|(u, p)| p.lower + u * (p.upper - p.lower))
                .collect()
        }))
        .collect()
}

/// The fit's bounds (lower, upper) and settings from the study: every fit of a calibration, the
/// bootstrap's refits included, runs with these.
fn fit_problem(s: &check::Checked) -> (Vec<f64>, Vec<f64>, Settings) {
    let lower = s.parameters.iter().map(|p| p.lower).collect();
    let upper = s.parameters.iter().map(|p| p.upper).collect();
    let settings = Settings {
        iterations: s.fit.iterations,
        difference: s.fit.difference,
        ..Settings::default()
    };
    (lower, upper, settings)
}

/// Fit from every start and keep the best.
pub fn calibrate(model: &Model) -> Result<Outcome> {
    let s = &model.study;
    let (lower, upper, settings) = fit_problem(s);
    let mut best: Option<Fit> = None;
    let mut starts = Vec::new();
    for (k, x0) in starting_points(s).into_iter().enumerate() {
        let fit = least_squares::fit(model, &x0, &lower, &upper, &settings).map_err(|e| {
            let runs = model.runs.load(Ordering::Relaxed);
            match (e, optimise::interrupt::received()) {
                (_, Some(signal)) => anyhow::anyhow!(
                    "stopped by {signal} in start {} of {} after {runs} runs; nothing written",
                    k + 1,
                    s.fit.starts
                ),
                (FitError::Residuals(e), None) => e.context(format!(
                    "start {} of {}, after {runs} runs",
                    k + 1,
                    s.fit.starts
                )),
                (FitError::Problem(text), None) => anyhow::anyhow!("start {}: {text}", k + 1),
            }
        })?;
        say!(
            "start {}: cost {} → {} after {} Jacobians ({:?}), {} runs so far",
            k + 1,
            short(fit.cost.0),
            short(fit.cost.1),
            fit.iterations,
            fit.stop,
            model.runs.load(Ordering::Relaxed)
        )?;
        starts.push((x0, fit.cost.1, fit.stop, fit.iterations));
        if best.as_ref().is_none_or(|b| fit.cost.1 < b.cost.1) {
            best = Some(fit);
        }
    }
    let Some(best) = best else {
        bail!("fit.starts = 0: nothing was fitted");
    };
    let uncertainty = least_squares::uncertainty(&best.jacobian, &best.residuals, s.known_noise);
    let mut outcome = Outcome {
        best,
        starts,
        uncertainty,
        runs: model.runs.load(Ordering::Relaxed),
        bootstrap: None,
    };
    if s.fit.bootstrap > 0 {
        outcome.bootstrap = Some(bootstrap::run(model, &outcome, s.fit.bootstrap)?);
    }
    Ok(outcome)
}

fn short(x: f64) -> String {
    optimise::study::schema::short(x)
}

/// The command's name in an MPI setup.
#[cfg(feature = "mpi")]
pub const COMMAND: &str = "calibrate";

/// Everything before the first run: the study's text and the files it names, checked against the
/// FMU, as the model the fit runs.
pub struct Prepared {
    /// The study's text (for the MPI workers).
    #[cfg_attr(not(feature = "mpi"), allow(dead_code))]
    pub text: String,
    /// Its files, by path (for the MPI workers).
    #[cfg_attr(not(feature = "mpi"), allow(dead_code))]
    pub files: study::Files,
    /// The model.
    pub model: Model,
}

/// Read and check the study of `args` and load its FMU.
pub fn prepare(args: &Args) -> Result<Prepared> {
    let text = fmi::files::read_text(&args.study, "a calibration study", limits::STUDY_BYTES)?;
    let mut spec = study::parse(&text, &args.study.display().to_string())?;
    if let Some(seed) = args.seed {
        spec.seed = Some(seed);
    }
    let threads = crate::check_threads(args.threads)?;
    if args.mpi_batch == Some(0) {
        bail!("--mpi-batch 0: give at least 1 run per message");
    }
    let fmu_path = spec
        .fmu
        .clone()
        .unwrap_or_else(|| crate::optimise::DEFAULT_FMU.to_string());
    if !Path::new(&fmu_path).exists() {
        bail!(
            "fmu: {fmu_path} does not exist (build it with scripts/build-fmu, or set fmu in the study)"
        );
    }
    let fmu = crate::load_fmu(Path::new(&fmu_path), "")?;
    let files = spec.read_files()?;
    let checked = spec.check(fmu.model_description(), &files)?;
    Ok(Prepared {
        text,
        files,
        model: Model::new(checked, fmu, threads),
    })
}

#[cfg(feature = "mpi")]
/// An MPI worker's model, from rank 0's setup and the FMU's bytes: the same study checked against
/// the same files, its runs on `threads` of this rank.
pub fn worker(setup: &optimise::mpi::CommandSetup, fmu: &[u8], threads: usize) -> Result<Model> {
    let spec = study::parse(&setup.text, &setup.origin)?;
    let name = format!("kingpin-calibrate-{}", std::process::id());
    let fmu = fmi::import::Fmu::from_bytes(fmu, &name)
        .map_err(|e| anyhow::anyhow!("cannot load the FMU here: {e}"))?;
    let checked = spec.check(fmu.model_description(), &setup.files)?;
    Ok(Model::new(checked, fmu, threads))
}

/// Run the calibration and write what it found.
pub fn run(args: &Args) -> Result<()> {
    if args.mpi {
        #[cfg(feature = "mpi")]
        return crate::ranks::calibrate(args);
        #[cfg(not(feature = "mpi"))]
        bail!(crate::NO_MPI);
    }
    optimise::interrupt::install();
    lead(args, prepare(args)?)
}

/// Fit the prepared model and write the outputs (on MPI's rank 0, with the model's runs on the
/// worker ranks).
pub fn lead(args: &Args, prepared: Prepared) -> Result<()> {
    let began = std::time::Instant::now();
    let model = prepared.model;
    let checked = &model.study;
    std::fs::create_dir_all(&args.out)
        .map_err(|e| anyhow::anyhow!("--out {}: {e}", args.out.display()))?;
    let executed = match &model.dispatch {
        Some(d) => d.report()["summary"].as_str().unwrap_or("MPI").to_string(),
        None => format!("{} threads", model.threads),
    };
    say!(
        "kingpin calibrate: {} parameters from {} tests and {} rig tables, {} residuals ({}), {} starts, seed {}, runs on {executed}",
        checked.parameters.len(),
        checked.tests.len(),
        checked.rigs.len(),
        checked.residual_count(),
        if checked.known_noise {
            "weighted by the stated sensor noise"
        } else {
            "weighted; the noise is estimated from the residuals"
        },
        checked.fit.starts,
        checked.seed,
    )?;
    let outcome = calibrate(&model)?;
    let flags = outputs::flags(checked, &outcome);
    outputs::print(checked, &outcome, &flags)?;
    outputs::write(&args.out, &args.study, &model, &outcome, &flags)?;
    let bootstrap_runs = outcome
        .bootstrap
        .as_ref()
        .map_or(String::new(), |b| format!(" and {} bootstrap runs", b.runs));
    say!(
        "{} runs{bootstrap_runs} in {:.1} s; wrote calibration.json, calibrated.toml, uncertain.toml, the overlays and calibration.html in {}",
        outcome.runs,
        began.elapsed().as_secs_f64(),
        args.out.display()
    )
}
