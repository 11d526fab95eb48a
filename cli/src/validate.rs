//! `kingpin validate [STUDY] --designs FILE.csv`: re-evaluate given designs (a `pareto.csv`, or any
//! CSV with the study's design columns in SI units) under a study's uncertainty on one fresh sample
//! that every design shares, and write them as `validation.csv` in the `evaluations.csv` layout.
//! One common sample makes designs from different runs, or from different formulations of the same
//! problem, comparable: their validated fronts and hypervolumes differ by the designs alone.

use std::path::PathBuf;

use anyhow::{Context, Result, anyhow, bail};
use optimise::study::report::{Columns, evaluations_csv};
use optimise::study::{CompiledStudy, FmuStudy};

use crate::optimise::{read_study, study_fmu};

/// The stream of the common validation sample (no optimisation stream reaches it).
const STREAM: u64 = u64::MAX / 4;

/// Designs read from a file at most.
const MOST_DESIGNS: usize = 100_000;

/// Arguments of `kingpin validate`.
#[derive(clap::Args)]
pub struct Args {
    /// Study file (TOML); without it, the embedded default study.
    study: Option<PathBuf>,
    /// The designs: a CSV file with a column per design variable of the study, named as in
    /// pareto.csv, in SI units.
    #[arg(long)]
    designs: PathBuf,
    /// Uncertainty samples (default: the study's validation_samples).
    #[arg(long, allow_negative_numbers = true)]
    samples: Option<i64>,
    /// The sample's seed (default: the study's).
    #[arg(long, allow_negative_numbers = true)]
    seed: Option<i64>,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = crate::whole::<usize>, allow_negative_numbers = true)]
    threads: Option<usize>,
    /// Where to write the table.
    #[arg(long, default_value = "target/validation.csv")]
    out: PathBuf,
}

/// The command.
pub fn run(args: &Args) -> Result<()> {
    let threads = crate::check_threads(args.threads)?;
    let (mut study, _, origin) = read_study(args.study.as_deref())?;
    let most = optimise::study::schema::limits::SAMPLES;
    let samples = match args.samples {
        None => study.sampling.validation_samples,
        Some(n) if (2..=most as i64).contains(&n) => n as usize,
        Some(n) => bail!("--samples {n}: give 2 to {most}"),
    };
    match args.seed {
        None => {}
        Some(s) if s >= 0 => study.seed = s as u64,
        Some(s) => bail!("--seed {s}: give a whole number from 0 to {}", u64::MAX),
    }
    let path = study_fmu(&study);
    let fmu = crate::load_fmu(
        std::path::Path::new(path),
        " (build it with scripts/build-fmu)",
    )?;
    let compiled = CompiledStudy::new(&study, fmu.model_description())
        .map_err(|e| anyhow!("{origin}: {e}"))?;
    let designs = read_designs(args, &study, &compiled)?;
    let problem = FmuStudy::new(compiled, &fmu, threads)?;
    say!(
        "kingpin validate: {} designs of {} under {origin}, {samples} common samples, seed {}",
        designs.len(),
        args.designs.display(),
        study.seed
    )?;
    optimise::interrupt::install();
    let evaluations = problem.evaluate_with(&designs, samples, |_| STREAM)?;
    let labels = problem.labels();
    let columns = Columns::new(&study, labels);
    let table = evaluations_csv(
        &args.out,
        &columns,
        designs
            .iter()
            .zip(&evaluations)
            .map(|(x, e)| (None, x.as_slice(), e)),
    )?;
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    optimise::checkpoint::write_atomic(&args.out, &table)?;
    let feasible = evaluations.iter().filter(|e| e.violation == 0.0).count();
    say!(
        "{feasible} of {} feasible on the validation sample; wrote {}",
        designs.len(),
        args.out.display()
    )
}

/// The design columns of `--designs`, each value within its variable's bounds in the study.
fn read_designs(
    args: &Args,
    study: &optimise::study::Study,
    compiled: &CompiledStudy,
) -> Result<Vec<Vec<f64>>> {
    let file = &args.designs;
    let text = crate::simulate::read_text(file).map_err(|e| anyhow!("--designs: {e:#}"))?;
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    let header = reader
        .headers()
        .with_context(|| format!("--designs {}: no header row", file.display()))?
        .clone();
    let columns: Vec<usize> = study
        .design
        .iter()
        .map(|d| {
            header.iter().position(|h| h == d.name).ok_or_else(|| {
                anyhow!(
                    "--designs {}: no column \"{}\" (the study's design variable); the columns are {}",
                    file.display(),
                    d.name,
                    header.iter().take(8).collect::<Vec<_>>().join(", ")
                )
            })
        })
        .collect::<Result<_>>()?;
    let mut designs = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let row = k + 2;
        let record = record.with_context(|| format!("--designs {}: row {row}", file.display()))?;
        if designs.len() == MOST_DESIGNS {
            bail!(
                "--designs {}: more than {MOST_DESIGNS} designs",
                file.display()
            );
        }
        let x = columns
            .iter()
            .zip(&study.design)
            .zip(&compiled.bounds)
            .map(|((&c, d), &(lo, hi))| {
                let cell = record.get(c).unwrap_or("");
                let v: f64 = cell.trim().parse().map_err(|_| {
                    anyhow!("--designs {}: row {row}, {}: \"{cell}\" is not a number", file.display(), d.name)
                })?;
                if !(lo..=hi).contains(&v) {
                    bail!(
                        "--designs {}: row {row}, {}: {v} is outside the study's bounds [{lo}, {hi}]",
                        file.display(),
                        d.name
                    );
                }
                Ok(v)
            })
            .collect::<Result<Vec<f64>>>()?;
        designs.push(x);
    }
    if designs.is_empty() {
        bail!("--designs {}: no designs (only a header)", file.display());
    }
    Ok(designs)
}
