//! Running a study: load and check it (before any simulation), drive NSGA-II over the FMU study with a
//! progress bar, re-evaluate the final front on a fresh, larger sample, and write `pareto.csv`,
//! `evaluations.csv`, `summary.json`, `pareto.svg` and `convergence.svg`.

use std::path::Path;
use std::sync::Arc;

use anyhow::{Context, Result, anyhow, bail};
use fmi::import::Fmu;
use serde_json::json;

use super::farm::Dispatch;
use super::fmu_study::FmuStudy;
use super::hypervolume::hypervolume;
use super::nsga2::{Nsga2, Settings};
use super::study::Study;
use crate::plot::{Axes, Series, Style, panels};

/// The embedded default study (the README's main command runs it).
pub const DEFAULT_STUDY: &str = include_str!("default_study.toml");

/// What `kingpin optimise` was asked to do with a study.
pub struct Options<'a> {
    /// Study file (None: the default study).
    pub path: Option<&'a Path>,
    /// Seed override.
    pub seed: Option<u64>,
    /// Population override.
    pub population: Option<usize>,
    /// Generations override.
    pub generations: Option<usize>,
    /// Worker threads (None: all cores).
    pub threads: Option<usize>,
    /// `paper` for the full-size study.
    pub budget: Option<&'a str>,
    /// Output folder (also holds the checkpoint).
    pub out: &'a Path,
    /// Continue from the checkpoint in `out`.
    pub resume: bool,
    /// Where the FMU runs execute (None: `threads` FMU instances in this process).
    pub dispatch: Option<Arc<dyn Dispatch>>,
}

/// A population member with floats as bit patterns (exact, and JSON cannot hold infinities).
type SavedEvaluation = (usize, Vec<u64>, Vec<u64>, u64, Vec<u64>, Option<String>);

/// Everything a resumed run needs to end exactly where an uninterrupted one would.
#[derive(serde::Serialize, serde::Deserialize)]
struct RunState {
    /// Hash of the study text and the settings in force: a checkpoint only resumes its own run.
    fingerprint: u64,
    algorithm: super::nsga2::Checkpoint,
    batches: u64,
    history: Vec<u64>,
    reference: Option<Vec<u64>>,
    evaluations: Vec<SavedEvaluation>,
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn floats(v: &[u64]) -> Vec<f64> {
    v.iter().map(|x| f64::from_bits(*x)).collect()
}

/// Write `bytes` to `path` atomically (a killed run never leaves a half-written checkpoint).
fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let tmp = path.with_extension("json.tmp");
    std::fs::write(&tmp, bytes).with_context(|| format!("{}", tmp.display()))?;
    std::fs::rename(&tmp, path).with_context(|| format!("{}", path.display()))?;
    Ok(())
}

/// The text of the study file at `path` (None: the default study) and how to name it.
pub fn study_text(path: Option<&Path>) -> Result<(String, String)> {
    Ok(match path {
        Some(p) => (
            std::fs::read_to_string(p)
                .with_context(|| format!("cannot read the study {}", p.display()))?,
            p.display().to_string(),
        ),
        None => (DEFAULT_STUDY.to_string(), "the default study".to_string()),
    })
}

/// Run a study file (or the default study).
pub fn run(o: &Options<'_>) -> Result<()> {
    let (text, origin) = study_text(o.path)?;
    let mut study = Study::parse(&text, &origin).map_err(|e| anyhow!(e))?;
    match o.budget {
        None => {}
        Some("paper") => {
            study.nsga2.population = 100;
            study.nsga2.generations = 100;
            study.sampling.samples = 32;
            study.sampling.validation_samples = 256;
        }
        Some(other) => bail!("--budget {other}: the only budget is \"paper\""),
    }
    if let Some(s) = o.seed {
        study.seed = s;
    }
    if let Some(p) = o.population {
        study.nsga2.population = p;
    }
    if let Some(g) = o.generations {
        study.nsga2.generations = g;
    }
    let fmu_path = Path::new(&study.fmu);
    if !fmu_path.exists() {
        bail!(
            "fmu: {} does not exist (build it with scripts/build-fmu, or set fmu in the study)",
            study.fmu
        );
    }
    let fmu = Fmu::load(fmu_path).with_context(|| format!("cannot load {}", study.fmu))?;
    let threads = o
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let problem = match &o.dispatch {
        Some(d) => FmuStudy::new(&study, &fmu, 0).map(|p| p.with_dispatch(d.clone())),
        None => FmuStudy::new(&study, &fmu, threads),
    }
    .map_err(|e| anyhow!("{origin}: {e}"))?;
    let execution = match &o.dispatch {
        Some(d) => d.report()["summary"]
            .as_str()
            .unwrap_or("dispatched")
            .to_string(),
        None => format!("{threads} threads"),
    };
    let settings = Settings {
        population: study.nsga2.population,
        generations: study.nsga2.generations,
        crossover_probability: study.nsga2.crossover_probability,
        crossover_eta: study.nsga2.crossover_eta,
        mutation_probability: None,
        mutation_eta: study.nsga2.mutation_eta,
    };
    let fingerprint = fmi::guid::fnv1a64(
        0xcbf2_9ce4_8422_2325,
        format!(
            "{text}|{}|{:?}|{}|{}",
            study.seed, settings, study.sampling.samples, study.sampling.validation_samples
        )
        .as_bytes(),
    );
    let checkpoint_path = o.out.join("checkpoint.json");
    let runs =
        settings.population * settings.generations * study.sampling.samples * study.load_case.len();
    println!(
        "kingpin optimise: {origin}, seed {}, N = {}, {} generations, {} samples ({}), {} load cases, {execution}: about {runs} FMU runs",
        study.seed,
        settings.population,
        settings.generations,
        study.sampling.samples,
        study.sampling.method,
        study.load_case.len()
    );
    std::fs::create_dir_all(o.out).with_context(|| format!("{}", o.out.display()))?;
    let started = std::time::Instant::now();
    let mut reference = study.nsga2.reference_point.clone();
    let mut history: Vec<f64> = Vec::new();
    let mut evaluations: Vec<(usize, Vec<f64>, super::problem::Evaluation)> = Vec::new();
    super::interrupt::install();
    let (mut algorithm, resumed) = if o.resume {
        let bytes = std::fs::read(&checkpoint_path)
            .with_context(|| format!("--resume: no checkpoint {}", checkpoint_path.display()))?;
        let state: RunState = serde_json::from_slice(&bytes).map_err(|e| {
            anyhow!(
                "{}: not a kingpin checkpoint ({e})",
                checkpoint_path.display()
            )
        })?;
        if state.fingerprint != fingerprint {
            bail!(
                "--resume: {} belongs to another study or other settings",
                checkpoint_path.display()
            );
        }
        println!("resuming after generation {}", state.algorithm.generation);
        problem.set_batches(state.batches);
        history = floats(&state.history);
        reference = state.reference.as_deref().map(floats);
        evaluations = state
            .evaluations
            .iter()
            .map(|(g, x, obj, v, c, f)| {
                let eval = super::problem::Evaluation {
                    objectives: floats(obj),
                    violation: f64::from_bits(*v),
                    constraints: floats(c),
                    failure: f.clone(),
                };
                (*g, floats(x), eval)
            })
            .collect();
        (Nsga2::resume(&problem, settings, state.algorithm), true)
    } else {
        (
            Nsga2::new(&problem, settings, study.seed).map_err(|e| anyhow!(e))?,
            false,
        )
    };
    let progress = indicatif::ProgressBar::new(settings.generations as u64).with_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} generation {pos}/{len} [{bar:30}] ETA {eta}  {msg}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let mut failure: Option<anyhow::Error> = None;
    let outcome = algorithm.run(&problem, resumed, |a| {
        // Every design evaluated in this generation (the initial population, then the offspring).
        for (x, eval) in problem.take_evaluated() {
            evaluations.push((a.generation, x, eval));
        }
        let front: Vec<Vec<f64>> = a
            .front()
            .iter()
            .map(|i| i.eval.objectives.clone())
            .collect();
        if reference.is_none() && !front.is_empty() {
            // Fixed after the first generation with a feasible design: 10 % beyond its worst values.
            let m = front[0].len();
            reference = Some(
                (0..m)
                    .map(|k| {
                        let (lo, hi) = front
                            .iter()
                            .map(|f| f[k])
                            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                                (a.min(v), b.max(v))
                            });
                        hi + 0.1 * (hi - lo).max(hi.abs() * 0.1).max(1e-9)
                    })
                    .collect(),
            );
        }
        let hv = reference.as_ref().map_or(0.0, |r| hypervolume(&front, r));
        history.push(hv);
        let state = RunState {
            fingerprint,
            algorithm: a.checkpoint(),
            batches: problem.batches(),
            history: bits(&history),
            reference: reference.as_deref().map(bits),
            evaluations: evaluations
                .iter()
                .map(|(g, x, e)| {
                    (
                        *g,
                        bits(x),
                        bits(&e.objectives),
                        e.violation.to_bits(),
                        bits(&e.constraints),
                        e.failure.clone(),
                    )
                })
                .collect(),
        };
        if let Err(e) = serde_json::to_vec(&state)
            .map_err(anyhow::Error::from)
            .and_then(|b| write_atomic(&checkpoint_path, &b))
        {
            failure = Some(e);
            return false;
        }
        progress.set_position(a.generation as u64);
        progress.set_message(format!(
            "hypervolume {hv:.4e}, {} on the front",
            front.len()
        ));
        super::interrupt::received().is_none()
    });
    progress.finish_and_clear();
    if let Err(e) = outcome {
        // Generation 1 (the initial population) always has its checkpoint by now.
        bail!(
            "generation {}: {e}; the checkpoint of generation {} in {} is intact: continue with --resume (with or without --mpi)",
            algorithm.generation + 1,
            algorithm.generation,
            checkpoint_path.display()
        );
    }
    if algorithm.generation < settings.generations {
        bail!(
            "interrupted ({}) after generation {}: the checkpoint is in {}; continue with --resume",
            super::interrupt::received().unwrap_or("stopped"),
            algorithm.generation,
            checkpoint_path.display()
        );
    }
    let optimise_seconds = started.elapsed().as_secs_f64();
    // Taken before the validation runs, so that its timings are the optimisation's.
    let execution = problem.execution();
    let front: Vec<&super::nsga2::Individual> = algorithm.front();
    let designs: Vec<Vec<f64>> = front.iter().map(|i| i.x.clone()).collect();
    let validation = problem
        .evaluate_with(&designs, study.sampling.validation_samples, |i| {
            u64::MAX / 2 + i as u64
        })
        .map_err(|e| {
            anyhow!(
                "validating the front: {e}; the checkpoint in {} is intact",
                checkpoint_path.display()
            )
        })?;
    write_outputs(
        o.out,
        &study,
        &problem,
        &front,
        &validation,
        &evaluations,
        &history,
        reference.as_deref(),
        optimise_seconds,
        started.elapsed().as_secs_f64(),
        (threads, execution),
    )?;
    println!(
        "{} designs on the front, final hypervolume {:.4e}, {:.1} s; wrote {}",
        front.len(),
        history.last().copied().unwrap_or(0.0),
        started.elapsed().as_secs_f64(),
        o.out.display()
    );
    Ok(())
}

fn signs(study: &Study) -> Vec<f64> {
    study
        .objective
        .iter()
        .map(|o| if o.sense == "max" { -1.0 } else { 1.0 })
        .collect()
}

#[allow(clippy::too_many_arguments)]
fn write_outputs(
    out: &Path,
    study: &Study,
    problem: &FmuStudy,
    front: &[&super::nsga2::Individual],
    validation: &[super::problem::Evaluation],
    evaluations: &[(usize, Vec<f64>, super::problem::Evaluation)],
    history: &[f64],
    reference: Option<&[f64]>,
    optimise_seconds: f64,
    total_seconds: f64,
    (threads, execution): (usize, serde_json::Value),
) -> Result<()> {
    let (design_labels, objective_labels, constraint_labels) = &problem.labels;
    let sign = signs(study);
    let mut pareto = csv::Writer::from_path(out.join("pareto.csv"))?;
    let mut header: Vec<String> = design_labels.clone();
    header.extend(objective_labels.iter().cloned());
    header.extend(constraint_labels.iter().cloned());
    header.push("constraint violation".into());
    header.extend(objective_labels.iter().map(|l| format!("validation: {l}")));
    header.extend(constraint_labels.iter().map(|l| format!("validation: {l}")));
    header.push("validation: constraint violation".into());
    pareto.write_record(&header)?;
    let mut order: Vec<usize> = (0..front.len()).collect();
    order.sort_by(|&a, &b| {
        front[a]
            .eval
            .objectives
            .iter()
            .zip(&front[b].eval.objectives)
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    for &i in &order {
        let ind = front[i];
        let mut row: Vec<String> = ind.x.iter().map(|v| format!("{v:e}")).collect();
        row.extend(
            ind.eval
                .objectives
                .iter()
                .zip(&sign)
                .map(|(v, s)| format!("{:e}", v * s)),
        );
        row.extend(ind.eval.constraints.iter().map(|v| format!("{v:e}")));
        row.push(format!("{:e}", ind.eval.violation));
        row.extend(
            validation[i]
                .objectives
                .iter()
                .zip(&sign)
                .map(|(v, s)| format!("{:e}", v * s)),
        );
        row.extend(validation[i].constraints.iter().map(|v| format!("{v:e}")));
        row.push(format!("{:e}", validation[i].violation));
        pareto.write_record(&row)?;
    }
    pareto.flush()?;
    let mut all = csv::Writer::from_path(out.join("evaluations.csv"))?;
    let mut header = vec!["generation".to_string()];
    header.extend(design_labels.iter().cloned());
    header.extend(objective_labels.iter().cloned());
    header.extend(constraint_labels.iter().cloned());
    header.extend(["constraint violation".to_string(), "failure".to_string()]);
    all.write_record(&header)?;
    for (generation, x, eval) in evaluations {
        let mut row = vec![generation.to_string()];
        row.extend(x.iter().map(|v| format!("{v:e}")));
        row.extend(
            eval.objectives
                .iter()
                .zip(&sign)
                .map(|(v, s)| format!("{:e}", v * s)),
        );
        row.extend(eval.constraints.iter().map(|v| format!("{v:e}")));
        row.push(format!("{:e}", eval.violation));
        row.push(eval.failure.clone().unwrap_or_default());
        all.write_record(&row)?;
    }
    all.flush()?;
    let failures = evaluations.iter().filter(|e| e.2.failure.is_some()).count();
    let summary = json!({
        "study": {"seed": study.seed, "population": study.nsga2.population, "generations": study.nsga2.generations,
                  "sampling": {"method": study.sampling.method, "samples": study.sampling.samples, "common_random_numbers": study.sampling.common_random_numbers, "validation_samples": study.sampling.validation_samples},
                  "design": design_labels, "objectives": objective_labels, "fmu": study.fmu},
        "versions": {"kingpin": env!("CARGO_PKG_VERSION")},
        "threads": threads,
        "execution": execution,
        "seconds": {"optimisation": optimise_seconds, "total": total_seconds},
        "hypervolume_reference_point": reference,
        "hypervolume_per_generation": history,
        "front_size": front.len(),
        "failed_evaluations": failures,
        "validation": {"samples": study.sampling.validation_samples,
                       "front_objectives_optimisation": front.iter().map(|i| i.eval.objectives.iter().zip(&sign).map(|(v, s)| v * s).collect::<Vec<f64>>()).collect::<Vec<_>>(),
                       "front_objectives_validation": validation.iter().map(|e| e.objectives.iter().zip(&sign).map(|(v, s)| v * s).collect::<Vec<f64>>()).collect::<Vec<_>>(),
                       "feasible_on_validation": validation.iter().filter(|e| e.violation == 0.0).count()},
    });
    std::fs::write(
        out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    // Plots: the front (pairwise panels for more than two objectives) and the convergence.
    let m = objective_labels.len();
    let points = |a: usize, b: usize| {
        front
            .iter()
            .map(|i| {
                (
                    i.eval.objectives[a] * sign[a],
                    i.eval.objectives[b] * sign[b],
                )
            })
            .collect::<Vec<_>>()
    };
    let pairs: Vec<(usize, usize)> = (0..m)
        .flat_map(|a| ((a + 1)..m).map(move |b| (a, b)))
        .collect();
    let titles: Vec<String> = pairs
        .iter()
        .map(|(a, b)| {
            format!(
                "Pareto front: {} vs {}",
                objective_labels[*b], objective_labels[*a]
            )
        })
        .collect();
    let axes: Vec<Axes<'_>> = pairs
        .iter()
        .zip(&titles)
        .map(|((a, b), t)| Axes {
            title: t,
            x: &objective_labels[*a],
            y: &objective_labels[*b],
            log_x: false,
            log_y: false,
        })
        .collect();
    let series: Vec<[Series; 1]> = pairs
        .iter()
        .map(|(a, b)| {
            [Series {
                name: "final front".into(),
                points: points(*a, *b),
                style: Style::Points,
            }]
        })
        .collect();
    let charts: Vec<(&Axes<'_>, &[Series])> = axes
        .iter()
        .zip(&series)
        .map(|(a, s)| (a, s.as_slice()))
        .collect();
    if !charts.is_empty() {
        panels(&out.join("pareto.svg"), &charts, (820, 360))?;
    }
    let conv = [Series {
        name: "hypervolume of the feasible front".into(),
        points: history
            .iter()
            .enumerate()
            .map(|(g, h)| ((g + 1) as f64, *h))
            .collect(),
        style: Style::Line,
    }];
    let axes = Axes {
        title: "Convergence",
        x: "generation",
        y: "hypervolume",
        log_x: false,
        log_y: false,
    };
    panels(&out.join("convergence.svg"), &[(&axes, &conv)], (820, 360))?;
    Ok(())
}
