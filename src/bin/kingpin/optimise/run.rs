//! `kingpin optimise [STUDY.toml]` (the embedded default study without one) or `--problem NAME` (a
//! benchmark): NSGA-II with the hypervolume per generation, the front and every evaluation written to
//! an output folder.

use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result, anyhow};
use serde_json::json;

use super::benchmarks::Benchmark;
use super::farm::Dispatch;
use super::hypervolume::hypervolume;
use super::nsga2::{Nsga2, Settings};
use super::problem::Problem;

/// Arguments of `kingpin optimise`.
#[derive(clap::Args)]
pub struct Args {
    /// Study file (TOML); without it and without --problem, the embedded default study.
    pub study: Option<PathBuf>,
    /// Benchmark problem instead of a study: zdt1, zdt2, zdt3, zdt4, zdt6 or dtlz2.
    #[arg(long)]
    pub problem: Option<String>,
    /// Random seed (default: the study's; 1 for benchmarks). Every random choice flows from it.
    #[arg(long)]
    seed: Option<u64>,
    /// Population size (a multiple of 4; default: the study's, 100 for benchmarks).
    #[arg(long)]
    population: Option<usize>,
    /// Generations (default: the study's, 250 for benchmarks).
    #[arg(long)]
    generations: Option<usize>,
    /// Worker threads, each with its own FMU instance (default: all cores; with --mpi, per worker
    /// rank, default 1).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Continue the run whose checkpoint is in the output folder (same study and settings).
    #[arg(long)]
    resume: bool,
    /// `paper`: the full-size study (population 100, 100 generations, 32 samples, 256 for validation).
    #[arg(long)]
    budget: Option<String>,
    /// Output folder (pareto.csv, summary.json).
    #[arg(long, default_value = "target/optimise")]
    out: PathBuf,
    /// Run under MPI (`mpirun -n K kingpin optimise … --mpi`): rank 0 runs NSGA-II, ranks 1…K−1
    /// evaluate. Needs a kingpin built with `--features mpi`.
    #[arg(long)]
    pub mpi: bool,
    /// With --mpi: runs per message to a worker (default: about 1/16 of a generation's runs per
    /// worker, at least the worker's threads).
    #[arg(long, requires = "mpi")]
    pub mpi_batch: Option<usize>,
}

/// Final front and the hypervolume per generation of one benchmark run.
pub struct Outcome {
    /// Objective vectors of the final feasible first front.
    pub front: Vec<Vec<f64>>,
    /// Its designs.
    pub designs: Vec<Vec<f64>>,
    /// Hypervolume at the reference point 1.1 per objective after each generation.
    pub hypervolume: Vec<f64>,
}

/// Run NSGA-II on `benchmark` (the tests' entry point).
#[cfg(test)]
pub fn benchmark(benchmark: Benchmark, settings: Settings, seed: u64) -> Result<Outcome, String> {
    solve(&benchmark.problem(), settings, seed)
}

/// Run NSGA-II on a benchmark `problem` (evaluated here, or on MPI ranks).
fn solve(problem: &dyn Problem, settings: Settings, seed: u64) -> Result<Outcome, String> {
    let reference = vec![1.1; problem.objectives()];
    let mut algorithm = Nsga2::new(problem, settings, seed)?;
    let mut history = Vec::with_capacity(settings.generations);
    algorithm.run(problem, false, |a| {
        let front: Vec<Vec<f64>> = a
            .front()
            .iter()
            .map(|i| i.eval.objectives.clone())
            .collect();
        history.push(hypervolume(&front, &reference));
        true
    })?;
    let front = algorithm.front();
    Ok(Outcome {
        front: front.iter().map(|i| i.eval.objectives.clone()).collect(),
        designs: front.iter().map(|i| i.x.clone()).collect(),
        hypervolume: history,
    })
}

/// The command.
pub fn run(args: &Args) -> Result<()> {
    if args.threads == Some(0) || args.mpi_batch == Some(0) {
        anyhow::bail!("--threads and --mpi-batch take at least 1");
    }
    if args.mpi {
        #[cfg(feature = "mpi")]
        return super::mpi::run(args);
        #[cfg(not(feature = "mpi"))]
        anyhow::bail!(
            "--mpi: this kingpin was built without MPI; build it with `cargo build --release --features mpi` (needs an MPI library and libclang, e.g. Debian's libopenmpi-dev and libclang-dev)"
        );
    }
    run_here(args, None)
}

/// Run on this process: a benchmark (evaluated here), or the study with its FMU runs on `dispatch`
/// (None: this process's threads).
pub fn run_here(args: &Args, dispatch: Option<Arc<dyn Dispatch>>) -> Result<()> {
    match &args.problem {
        Some(name) => {
            let kind = parse_benchmark(name)?;
            run_benchmark(
                args,
                kind,
                &kind.problem(),
                &|| json!({"kind": "this process"}),
            )
        }
        None => super::study_run::run(&super::study_run::Options {
            path: args.study.as_deref(),
            seed: args.seed,
            population: args.population,
            generations: args.generations,
            threads: args.threads,
            budget: args.budget.as_deref(),
            out: &args.out,
            resume: args.resume,
            dispatch,
        }),
    }
}

/// The benchmark named by `--problem`.
pub fn parse_benchmark(name: &str) -> Result<Benchmark> {
    Benchmark::parse(name).ok_or_else(|| {
        let names: Vec<&str> = Benchmark::ALL.iter().map(|b| b.name()).collect();
        anyhow!(
            "--problem {name}: not a benchmark; choose one of {}",
            names.join(", ")
        )
    })
}

/// NSGA-II on the benchmark `kind` as `problem` (evaluated here, or on MPI ranks); `execution` says
/// where, for summary.json.
pub fn run_benchmark(
    args: &Args,
    kind: Benchmark,
    problem: &dyn Problem,
    execution: &dyn Fn() -> serde_json::Value,
) -> Result<()> {
    let settings = Settings {
        population: args.population.unwrap_or(100),
        generations: args.generations.unwrap_or(250),
        ..Settings::default()
    };
    let seed = args.seed.unwrap_or(1);
    println!(
        "NSGA-II on {} (N = {}, {} generations), seed {seed}",
        kind.name(),
        settings.population,
        settings.generations
    );
    let started = std::time::Instant::now();
    let outcome = solve(problem, settings, seed).map_err(anyhow::Error::msg)?;
    let seconds = started.elapsed().as_secs_f64();
    let hv = outcome.hypervolume.last().copied().unwrap_or(0.0);
    std::fs::create_dir_all(&args.out).with_context(|| format!("{}", args.out.display()))?;
    let mut csv = csv::Writer::from_path(args.out.join("pareto.csv"))?;
    let m = outcome.front.first().map_or(0, Vec::len);
    let n = outcome.designs.first().map_or(0, Vec::len);
    let mut header: Vec<String> = (1..=m).map(|k| format!("f{k}")).collect();
    header.extend((1..=n).map(|k| format!("x{k}")));
    csv.write_record(&header)?;
    let mut rows: Vec<(Vec<f64>, Vec<f64>)> = outcome
        .front
        .iter()
        .cloned()
        .zip(outcome.designs.iter().cloned())
        .collect();
    rows.sort_by(|a, b| {
        a.0.iter()
            .zip(&b.0)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    for (f, x) in rows {
        csv.write_record(f.iter().chain(&x).map(|v| format!("{v:e}")))?;
    }
    csv.flush()?;
    let summary = json!({
        "problem": kind.problem().name(), "seed": seed, "population": settings.population, "generations": settings.generations,
        "crossover": {"probability": settings.crossover_probability, "eta": settings.crossover_eta},
        "mutation": {"probability_per_variable": settings.mutation_probability.unwrap_or(1.0 / n.max(1) as f64), "eta": settings.mutation_eta},
        "reference_point": vec![1.1; m], "hypervolume": hv, "true_front_hypervolume": kind.true_hypervolume(),
        "hypervolume_per_generation": outcome.hypervolume, "seconds": seconds, "kingpin": env!("CARGO_PKG_VERSION"), "execution": execution(),
    });
    std::fs::write(
        args.out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    println!(
        "hypervolume {hv:.6} (true front {:.6}), {} points on the front, {seconds:.2} s; wrote {}",
        kind.true_hypervolume(),
        outcome.front.len(),
        args.out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Median hypervolume over 11 seeds, N = 100, 250 generations, at least the levels a correct
    /// implementation reaches (issue 5; pymoo 0.6.2 measured in nsga2-robust-notes §3.2).
    #[test]
    fn benchmark_hypervolumes_reach_the_reference_levels() {
        let levels = [
            (Benchmark::Zdt1, 0.8690),
            (Benchmark::Zdt2, 0.5355),
            (Benchmark::Zdt3, 1.3270),
            (Benchmark::Zdt4, 0.860),
            (Benchmark::Zdt6, 0.493),
            (Benchmark::Dtlz2, 0.69),
        ];
        let settings = Settings::default();
        let results: Vec<(Benchmark, f64, f64)> = std::thread::scope(|s| {
            let handles: Vec<_> = levels
                .iter()
                .map(|&(b, level)| {
                    s.spawn(move || {
                        let mut hv: Vec<f64> = (1..=11)
                            .map(|seed| {
                                benchmark(b, settings, seed)
                                    .map(|o| o.hypervolume.last().copied().unwrap_or(0.0))
                                    .unwrap_or(0.0)
                            })
                            .collect();
                        hv.sort_by(f64::total_cmp);
                        (b, hv[5], level)
                    })
                })
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or((Benchmark::Zdt1, 0.0, 1.0)))
                .collect()
        });
        for (b, median, level) in results {
            assert!(
                median >= level,
                "{}: median hypervolume {median:.4} below {level}",
                b.name()
            );
            assert!(
                median <= b.true_hypervolume() + 1e-9,
                "{}: above the true front",
                b.name()
            );
        }
    }
}
