//! The compiled study as an NSGA-II [`Problem`]: every design is run on every uncertainty sample and
//! load case, each run a [`Task`] executed by a pool of FMU instances (one per worker thread, reused
//! with `fmi2Reset`) here or on MPI worker ranks (see [`crate::dispatch`]); each run's output
//! histories are reduced over time, then over the samples to the robust objectives and constraints.
//! Results are stored by task index, so the outcome does not depend on the number of threads or
//! ranks. A failing or diverging run makes its design infeasible, with the reason.

use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use fmi::import::{Fmu, Instance};

use super::case_run::run_case;
use super::compile::CompiledStudy;
use super::schema::CommonRandomNumbers;
use super::statistics::Statistic;
use crate::Error;
use crate::dispatch::{Dispatch, Task, TaskResult, Tasks, Threads};
use crate::problem::{Evaluation, Problem};
use crate::sampling::unit_points;

/// The reduced values of one run (term index, value), or why it failed.
pub type RunResult = Result<Vec<(usize, f64)>, String>;

/// The study with its FMU instances and where its runs execute.
pub struct FmuStudy {
    study: Arc<CompiledStudy>,
    /// The FMU's GUID (checkpoints are bound to it).
    guid: String,
    batch: AtomicU64,
    /// Every design evaluated by NSGA-II since the last `take_evaluated`, in order.
    evaluated: Mutex<Vec<(Vec<f64>, Evaluation)>>,
    /// One FMU instance per slot; None once a run on it hung (the instance stays with its thread).
    workers: Mutex<Vec<Option<Arc<Mutex<Instance>>>>>,
    dispatch: Arc<dyn Dispatch>,
    /// With pooling, every design of the latest batch (by its bits) with all its draws so far.
    pool: Mutex<BTreeMap<Vec<u64>, Draws>>,
}

/// One design's draws of every term (sample-major, the noise repeats of a sample together), or
/// its first failure.
#[derive(Debug, Clone, PartialEq)]
pub struct Draws {
    /// Per term, its value in every run.
    pub values: Vec<Vec<f64>>,
    /// Why a run failed.
    pub failure: Option<String>,
}

impl FmuStudy {
    /// Prepare the compiled `study` on `fmu` with `threads` FMU instances (none on an MPI master,
    /// whose runs are dispatched to the worker ranks).
    pub fn new(study: CompiledStudy, fmu: &Fmu, threads: usize) -> Result<FmuStudy, Error> {
        let workers = (0..threads)
            .map(|k| {
                fmu.instantiate(&format!("worker{k}"), false)
                    .map(|i| Some(Arc::new(Mutex::new(i))))
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(FmuStudy {
            study: Arc::new(study),
            guid: fmu.model_description().guid.clone(),
            batch: AtomicU64::new(0),
            evaluated: Mutex::new(Vec::new()),
            workers: Mutex::new(workers),
            dispatch: Arc::new(Threads),
            pool: Mutex::new(BTreeMap::new()),
        })
    }

    /// The GUID of the FMU it runs.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The compiled study.
    pub fn study(&self) -> &CompiledStudy {
        &self.study
    }

    /// Labels of the design variables, objectives and constraints, for the output files.
    pub fn labels(&self) -> &(Vec<String>, Vec<String>, Vec<String>) {
        &self.study.labels
    }

    /// Run the study's FMU runs through `dispatch` instead of this process's threads.
    pub fn with_dispatch(mut self, dispatch: Arc<dyn Dispatch>) -> FmuStudy {
        self.dispatch = dispatch;
        self
    }

    /// What executed the runs, for `summary.json`.
    pub fn execution(&self) -> serde_json::Value {
        self.dispatch.report()
    }

    /// "design 3 (suspension.fl.top_mount.x = -0.02, …)", for messages.
    fn design_label(&self, index: usize, design: &[f64]) -> String {
        let values: Vec<String> = self
            .study
            .labels
            .0
            .iter()
            .zip(design)
            .map(|(name, v)| format!("{name} = {v}"))
            .collect();
        format!("design {index} ({})", values.join(", "))
    }

    /// Run every (design, unit point of the uncertain parameters, load case) through the dispatch
    /// (this process's instance pool, or the MPI worker ranks); `label(k)` names run k's design and
    /// the run itself, for error messages. `Err`: the execution itself broke, not a run.
    pub fn run_all(
        &self,
        runs: &[(&[f64], &[f64], usize)],
        label: &dyn Fn(usize) -> (String, String),
    ) -> Result<Vec<RunResult>, Error> {
        // Task layout: [load case, design…, unit point…]; result layout: [term, value, term, value…].
        let list: Vec<Task> = runs
            .iter()
            .map(|(design, u, case)| {
                let mut task = Vec::with_capacity(1 + design.len() + u.len());
                task.push(*case as f64);
                task.extend_from_slice(design);
                task.extend_from_slice(u);
                task
            })
            .collect();
        let describe = |r: Range<usize>| {
            let (first, last) = (label(r.start), label(r.end.saturating_sub(1)));
            match (first.0 == last.0, first.1 == last.1) {
                (true, true) => format!("{}, {}", first.0, first.1),
                (true, false) => format!("{}, {} to {}", first.0, first.1, last.1),
                _ => format!("{}, {} to {}, {}", first.0, first.1, last.0, last.1),
            }
        };
        let results = self.dispatch.run(self, &list, &describe)?;
        // Runs stopped by a signal are not design failures: the whole evaluation is abandoned.
        if let Some(signal) = crate::interrupt::received() {
            return Err(Error::Stopped(signal));
        }
        Ok(results
            .into_iter()
            .map(|r| {
                r.map(|pairs| {
                    pairs
                        .chunks_exact(2)
                        .map(|p| (p[0] as usize, p[1]))
                        .collect()
                })
            })
            .collect())
    }

    /// Number of uncertain parameters, and for each the design variable it is a tolerance on.
    pub fn uncertain_designs(&self) -> Vec<Option<usize>> {
        self.study
            .uncertain
            .iter()
            .map(|u| u.design.map(|(d, _)| d))
            .collect()
    }

    /// Number of load cases.
    pub fn case_count(&self) -> usize {
        self.study.cases.len()
    }

    /// Number of objective and constraint terms, and which are objectives (in order).
    pub fn terms(&self) -> Vec<(String, bool)> {
        self.study
            .terms
            .iter()
            .map(|t| (t.label.clone(), t.limits.is_none()))
            .collect()
    }

    /// Evaluate `designs` on `samples` unit points each, design i's points from stream `stream(i)`.
    /// With noise factors, each sample runs `repeats` times: repeat 0 takes the noise part of the
    /// joint point (so one repeat is the same study as the noise declared uncertain), repeat r ≥ 1
    /// fresh noise points from stream `stream(i) + r·2⁵⁶`, which no other design's stream reaches.
    /// A term's per-sample value is the mean over its repeats.
    pub fn evaluate_with(
        &self,
        designs: &[Vec<f64>],
        samples: usize,
        stream: impl Fn(usize) -> u64,
    ) -> Result<Vec<Evaluation>, Error> {
        let draws = self.draws(designs, samples, stream)?;
        Ok(draws.iter().map(|d| self.evaluation(d)).collect())
    }

    /// [`FmuStudy::evaluate_with`] for a validation: each design's evaluation with each term's
    /// bootstrap standard error over its samples ([`Statistic::standard_error`], seeded by the
    /// study's seed, the design's stream and the term), NaN for a failed design.
    pub fn validate_with(
        &self,
        designs: &[Vec<f64>],
        samples: usize,
        stream: impl Fn(usize) -> u64,
    ) -> Result<Vec<(Evaluation, Vec<f64>)>, Error> {
        let s = &self.study;
        let draws = self.draws(designs, samples, &stream)?;
        Ok(draws
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let errors = s
                    .terms
                    .iter()
                    .zip(&d.values)
                    .enumerate()
                    .map(|(k, (t, v))| match &d.failure {
                        Some(_) => f64::NAN,
                        None => t.statistic.standard_error(
                            &VarianceComponents::of(v, s.repeats).means,
                            s.seed
                                ^ stream(i).rotate_left(17)
                                ^ (k as u64).wrapping_mul(0x9e37_79b9),
                        ),
                    })
                    .collect();
                (self.evaluation(d), errors)
            })
            .collect())
    }

    /// Every run of `designs` on `samples` unit points each (see [`FmuStudy::evaluate_with`]):
    /// each design's draws of every term, or its first failure.
    fn draws(
        &self,
        designs: &[Vec<f64>],
        samples: usize,
        stream: impl Fn(usize) -> u64,
    ) -> Result<Vec<Draws>, Error> {
        let s = &self.study;
        let d = s.uncertain.len();
        let product = d - s.noise;
        let repeats = s.repeats;
        let points: Vec<Vec<Vec<f64>>> = (0..designs.len())
            .map(|i| {
                let joint = unit_points(s.method, samples, d, s.seed, stream(i));
                let extra: Vec<Vec<Vec<f64>>> = (1..repeats)
                    .map(|r| {
                        let noise_stream = stream(i).wrapping_add((r as u64) << 56);
                        unit_points(s.method, samples, s.noise, s.seed, noise_stream)
                    })
                    .collect();
                (0..samples)
                    .flat_map(|k| {
                        let joint = &joint[k];
                        std::iter::once(joint.clone()).chain(extra.iter().map(move |noise| {
                            let mut p = joint[..product].to_vec();
                            p.extend_from_slice(&noise[k]);
                            p
                        }))
                    })
                    .collect()
            })
            .collect();
        let draws = samples * repeats;
        let tasks: Vec<(usize, usize, usize)> = (0..designs.len())
            .flat_map(|i| (0..draws).flat_map(move |k| (0..s.cases.len()).map(move |c| (i, k, c))))
            .collect();
        let runs: Vec<(&[f64], &[f64], usize)> = tasks
            .iter()
            .map(|&(i, k, c)| (designs[i].as_slice(), points[i][k].as_slice(), c))
            .collect();
        let label = |k: usize| {
            let (i, draw, c) = tasks[k];
            let (sample, repeat) = (draw / repeats, draw % repeats);
            let run = if repeats > 1 {
                format!(
                    "sample {sample}, noise draw {repeat} in load case {}",
                    s.cases[c].name
                )
            } else {
                format!("sample {sample} in load case {}", s.cases[c].name)
            };
            (self.design_label(i, &designs[i]), run)
        };
        let results = self.run_all(&runs, &label)?;
        let mut per_design: Vec<Draws> = designs
            .iter()
            .map(|_| Draws {
                values: vec![Vec::new(); s.terms.len()],
                failure: None,
            })
            .collect();
        for ((i, _, _), result) in tasks.iter().zip(results) {
            match result {
                Ok(values) => values
                    .into_iter()
                    .for_each(|(k, v)| per_design[*i].values[k].push(v)),
                Err(e) => {
                    per_design[*i].failure.get_or_insert(e);
                }
            }
        }
        Ok(per_design)
    }

    /// The robust evaluation of one design's `draws`: each term's statistic over the samples
    /// (means over their noise repeats), the objectives and the violation, and the moments.
    fn evaluation(&self, draws: &Draws) -> Evaluation {
        let s = &self.study;
        let repeats = s.repeats;
        if let Some(f) = &draws.failure {
            return Evaluation {
                objectives: vec![f64::INFINITY; s.objectives],
                violation: f64::INFINITY,
                constraints: vec![f64::NAN; s.terms.len() - s.objectives],
                failure: Some(f.clone()),
                moments: vec![f64::NAN; moments_per_term(s) * s.terms.len()],
            };
        }
        let components: Vec<VarianceComponents> = draws
            .values
            .iter()
            .map(|v| VarianceComponents::of(v, repeats))
            .collect();
        let stats: Vec<f64> = s
            .terms
            .iter()
            .zip(&components)
            .map(|(t, c)| t.statistic.of(&c.means))
            .collect();
        let objectives = s
            .terms
            .iter()
            .zip(&stats)
            .filter(|(t, _)| t.limits.is_none())
            .map(|(t, s)| t.sign * s)
            .collect();
        let violation = s
            .terms
            .iter()
            .zip(&stats)
            .filter_map(|(t, s)| {
                t.limits.map(|(lo, hi)| {
                    lo.map_or(0.0, |l| (l - s).max(0.0)) + hi.map_or(0.0, |h| (s - h).max(0.0))
                })
            })
            .sum();
        Evaluation {
            objectives,
            violation,
            constraints: s
                .terms
                .iter()
                .zip(&stats)
                .filter(|(t, _)| t.limits.is_some())
                .map(|(_, s)| *s)
                .collect(),
            failure: None,
            moments: components
                .iter()
                .flat_map(|c| {
                    let v = &c.means;
                    let mut m = vec![Statistic::Mean.of(v), Statistic::Std.of(v)];
                    if s.noise > 0 {
                        m.extend([c.product_sd, c.noise_sd]);
                    }
                    m
                })
                .collect(),
        }
    }

    /// The designs whose samples are pooled, with their draws so far, for checkpoints.
    pub fn pool(&self) -> Vec<(Vec<f64>, Draws)> {
        self.pool
            .lock()
            .map(|p| {
                p.iter()
                    .map(|(k, d)| (k.iter().map(|b| f64::from_bits(*b)).collect(), d.clone()))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Continue the pool of a resumed run.
    pub fn set_pool(&self, pool: Vec<(Vec<f64>, Draws)>) {
        if let Ok(mut p) = self.pool.lock() {
            *p = pool
                .into_iter()
                .map(|(x, d)| (x.iter().map(|v| v.to_bits()).collect(), d))
                .collect();
        }
    }

    /// Pool `draws` of `designs` (one batch) with each design's earlier draws, and keep only this
    /// batch's designs: under re-estimation every survivor is in every batch, so a design missing
    /// from one has left the population for good.
    fn pooled(&self, designs: &[Vec<f64>], draws: Vec<Draws>) -> Vec<Draws> {
        let Ok(mut pool) = self.pool.lock() else {
            return draws;
        };
        let mut next: BTreeMap<Vec<u64>, Draws> = BTreeMap::new();
        for (x, new) in designs.iter().zip(draws) {
            let key: Vec<u64> = x.iter().map(|v| v.to_bits()).collect();
            // A design twice in one batch (a child equal to its parent) ran on the same samples:
            // it is pooled once.
            if next.contains_key(&key) {
                continue;
            }
            let mut merged = pool.remove(&key).unwrap_or(Draws {
                values: vec![Vec::new(); new.values.len()],
                failure: None,
            });
            for (old, add) in merged.values.iter_mut().zip(new.values) {
                old.extend(add);
            }
            merged.failure = merged.failure.or(new.failure);
            next.insert(key, merged);
        }
        *pool = next;
        designs
            .iter()
            .map(|x| {
                let key: Vec<u64> = x.iter().map(|v| v.to_bits()).collect();
                pool.get(&key).cloned().unwrap_or(Draws {
                    values: Vec::new(),
                    failure: Some("internal: a design of the batch is not in the pool".into()),
                })
            })
            .collect()
    }

    /// Batches evaluated so far (the common-random-number stream counter), for checkpoints.
    pub fn batches(&self) -> u64 {
        self.batch.load(Ordering::Relaxed)
    }

    /// The designs evaluated since the last call, with their evaluations (for evaluations.csv).
    pub fn take_evaluated(&self) -> Vec<(Vec<f64>, Evaluation)> {
        self.evaluated
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }

    /// Continue the stream counter of a resumed run.
    pub fn set_batches(&self, n: u64) {
        self.batch.store(n, Ordering::Relaxed);
    }

    /// The wall-clock limit of a task's run (its load case's `time_limit`), s.
    fn time_limit(&self, task: &[f64]) -> f64 {
        let case = task.first().map_or(0, |c| *c as usize);
        self.study.cases.get(case).map_or(60.0, |c| c.time_limit)
    }

    /// How long a run may stay inside the FMU before its thread is given up as hung: twice its
    /// wall-clock limit (which the run checks itself between steps) and a second.
    fn hang_limit(&self, task: &[f64]) -> f64 {
        2.0 * self.time_limit(task) + 1.0
    }
}

impl Problem for FmuStudy {
    fn name(&self) -> &str {
        "fmu-study"
    }

    fn bounds(&self) -> &[(f64, f64)] {
        &self.study.bounds
    }

    fn objectives(&self) -> usize {
        self.study.objectives
    }

    fn evaluate(&self, designs: &[Vec<f64>]) -> Result<Vec<Evaluation>, Error> {
        let batch = self.batch.fetch_add(1, Ordering::Relaxed);
        let crn = self.study.crn;
        let n = designs.len() as u64;
        // Common random numbers: the same points for every design of a batch (generation) or of the
        // whole run; "none": every design its own stream.
        let draws = self.draws(designs, self.study.samples, move |i| match crn {
            CommonRandomNumbers::Run => 1,
            CommonRandomNumbers::Generation => 2 + batch,
            CommonRandomNumbers::None => 1_000_000 + batch * n + i as u64,
        })?;
        // Re-estimated parents: every sample a design has been run on counts.
        let draws = if self.study.pool {
            self.pooled(designs, draws)
        } else {
            draws
        };
        let evaluations: Vec<Evaluation> = draws.iter().map(|d| self.evaluation(d)).collect();
        if let Ok(mut log) = self.evaluated.lock() {
            log.extend(designs.iter().cloned().zip(evaluations.iter().cloned()));
        }
        Ok(evaluations)
    }
}

/// Moments an evaluation carries per term: the samples' mean and sd, and with noise factors the
/// product and noise standard deviations ([`VarianceComponents`]).
pub fn moments_per_term(s: &CompiledStudy) -> usize {
    if s.noise > 0 { 4 } else { 2 }
}

/// One term's values over `samples × repeats` draws (sample-major), split as a one-way random
/// effects analysis of variance: the per-sample means, the noise variance within a sample (pooled
/// over the samples, unbiased), and the product variance between samples, which is the variance of
/// the means less the noise's share σ²_w/R (floored at 0). With one repeat the noise is not
/// separable: its sd is NaN and the product sd is the means' sd.
pub struct VarianceComponents {
    /// Mean over each sample's repeats.
    pub means: Vec<f64>,
    /// Standard deviation between samples from the product alone.
    pub product_sd: f64,
    /// Standard deviation of one noise draw within a sample.
    pub noise_sd: f64,
}

impl VarianceComponents {
    /// Split `draws` (sample k's repeat r at k·repeats + r).
    pub fn of(draws: &[f64], repeats: usize) -> VarianceComponents {
        let means: Vec<f64> = draws
            .chunks(repeats.max(1))
            .map(|c| c.iter().sum::<f64>() / c.len() as f64)
            .collect();
        let between = Statistic::Std.of(&means).powi(2);
        if repeats < 2 {
            return VarianceComponents {
                product_sd: between.sqrt(),
                noise_sd: f64::NAN,
                means,
            };
        }
        let within = draws
            .chunks(repeats)
            .zip(&means)
            .map(|(c, m)| c.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (repeats - 1) as f64)
            .sum::<f64>()
            / means.len().max(1) as f64;
        VarianceComponents {
            product_sd: (between - within / repeats as f64).max(0.0).sqrt(),
            noise_sd: within.sqrt(),
            means,
        }
    }
}

/// One task (a run encoded as numbers) of study `s` on `inst`.
fn run_encoded(s: &CompiledStudy, inst: &Mutex<Instance>, task: &[f64]) -> TaskResult {
    if let Some(signal) = crate::interrupt::received() {
        return Err(format!("stopped by {signal}"));
    }
    let n = s.bounds.len();
    if task.len() != 1 + n + s.uncertain.len() || task[0] as usize >= s.cases.len() {
        return Err(format!("a malformed run of {} numbers", task.len()));
    }
    let (design, u) = task[1..].split_at(n);
    let mut inst = inst
        .lock()
        .map_err(|_| "the FMU instance was poisoned by an earlier failure".to_string())?;
    let values = run_case(s, &mut inst, design, u, task[0] as usize)?;
    Ok(values
        .into_iter()
        .flat_map(|(k, v)| [k as f64, v])
        .collect())
}

/// What a pool thread reports.
enum Report {
    Started(usize, usize),
    Done(usize, usize, TaskResult),
}

impl Tasks for FmuStudy {
    fn slots(&self) -> usize {
        self.workers.lock().map_or(0, |w| w.len())
    }

    fn run_task(&self, slot: usize, task: &[f64]) -> TaskResult {
        let inst = self
            .workers
            .lock()
            .ok()
            .and_then(|w| w.get(slot).cloned().flatten())
            .ok_or_else(|| format!("no FMU instance {slot} in this process"))?;
        run_encoded(&self.study, &inst, task)
    }

    /// Each live instance runs on a thread of its own that takes the next task not yet taken. A run
    /// that stays inside the FMU past its hang limit (an FMU that never returns from fmi2DoStep) is
    /// a design failure with that reason; its instance and thread are given up and the others go on.
    fn run_list(&self, list: &[Task]) -> Vec<TaskResult> {
        let live: Vec<(usize, Arc<Mutex<Instance>>)> = self.workers.lock().map_or_else(
            |_| Vec::new(),
            |w| {
                w.iter()
                    .enumerate()
                    .filter_map(|(k, i)| i.clone().map(|i| (k, i)))
                    .collect()
            },
        );
        if live.is_empty() {
            return list
                .iter()
                .map(|_| Err("not run: every FMU instance of this process is hung".into()))
                .collect();
        }
        let tasks = Arc::new(list.to_vec());
        let next = Arc::new(AtomicUsize::new(0));
        let (tx, rx) = std::sync::mpsc::channel::<Report>();
        let mut abandon = Vec::new();
        for (slot, inst) in live {
            let (study, tasks, next, tx) = (
                Arc::clone(&self.study),
                Arc::clone(&tasks),
                Arc::clone(&next),
                tx.clone(),
            );
            let gone = Arc::new(std::sync::atomic::AtomicBool::new(false));
            abandon.push((slot, Arc::clone(&gone)));
            // Detached: a thread stuck inside the FMU must not keep the run waiting.
            std::thread::spawn(move || {
                while !gone.load(Ordering::Relaxed) {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(task) = tasks.get(k) else { break };
                    if tx.send(Report::Started(slot, k)).is_err() {
                        break;
                    }
                    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        run_encoded(&study, &inst, task)
                    }))
                    .unwrap_or_else(|_| Err("the worker thread running it failed".into()));
                    if tx.send(Report::Done(slot, k, result)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        let mut results: Vec<Option<TaskResult>> = (0..list.len()).map(|_| None).collect();
        let mut running: Vec<(usize, usize, Instant)> = Vec::new();
        let mut missing = list.len();
        while missing > 0 {
            match rx.recv_timeout(std::time::Duration::from_millis(100)) {
                Ok(Report::Started(slot, k)) => running.push((slot, k, Instant::now())),
                Ok(Report::Done(slot, k, result)) => {
                    running.retain(|r| r.0 != slot);
                    if results[k].is_none() {
                        results[k] = Some(result);
                        missing -= 1;
                    }
                }
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                    let hung: Vec<(usize, usize, f64)> = running
                        .iter()
                        .map(|&(slot, k, at)| (slot, k, at.elapsed().as_secs_f64()))
                        .filter(|&(_, k, took)| took > self.hang_limit(&list[k]))
                        .collect();
                    for (slot, k, took) in hung {
                        running.retain(|r| r.0 != slot);
                        if let Some((_, gone)) = abandon.iter().find(|a| a.0 == slot) {
                            gone.store(true, Ordering::Relaxed);
                        }
                        if let Ok(mut w) = self.workers.lock() {
                            w[slot] = None;
                        }
                        if results[k].is_none() {
                            results[k] = Some(Err(format!(
                                "the FMU did not return from its DoStep call for {took:.1} s (time_limit {} s): the run hangs, and its FMU instance was given up",
                                self.time_limit(&list[k])
                            )));
                            missing -= 1;
                        }
                    }
                    let alive = self
                        .workers
                        .lock()
                        .map_or(0, |w| w.iter().flatten().count());
                    if alive == 0 {
                        break;
                    }
                }
                // Every thread has ended (or is gone): what is left was not run.
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
        results
            .into_iter()
            .map(|r| {
                r.unwrap_or_else(|| {
                    Err("not run: every FMU instance of this process is hung".into())
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_variance_split_recovers_known_product_and_noise_components() {
        // Two-level normal data, value = product effect (sd 0.3) + noise (sd 1.2): 4000 samples × 4
        // repeats. The estimates' own standard errors are about 1 % (noise) and 6 % (product).
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(17);
        let mut normal = || crate::sampling::normal_quantile(rng.random_range(1e-12..1.0 - 1e-12));
        let (samples, repeats) = (4000, 4);
        let mut draws = Vec::new();
        let mut effects = Vec::new();
        for _ in 0..samples {
            let effect = 0.3 * normal();
            effects.push(effect);
            for _ in 0..repeats {
                draws.push(5.0 + effect + 1.2 * normal());
            }
        }
        let c = VarianceComponents::of(&draws, repeats);
        assert!(
            (c.noise_sd / 1.2 - 1.0).abs() < 0.03,
            "noise sd {}",
            c.noise_sd
        );
        assert!(
            (c.product_sd / 0.3 - 1.0).abs() < 0.15,
            "product sd {}",
            c.product_sd
        );
        // The per-sample means are the repeats' means, in sample order.
        let first = draws[..repeats].iter().sum::<f64>() / repeats as f64;
        assert_eq!(c.means.len(), samples);
        assert!((c.means[0] - first).abs() < 1e-15);
        // One repeat: no noise estimate, the product sd is the values' sd.
        let one = VarianceComponents::of(&effects, 1);
        assert!(one.noise_sd.is_nan());
        assert_eq!(one.product_sd, Statistic::Std.of(&effects));
    }
}
