//! The FMU study as an NSGA-II [`Problem`]: every design is run on every uncertainty sample and load
//! case, each run a [`Task`] executed by a pool of FMU instances (one per worker thread, reused with
//! `fmi2Reset`) here or on MPI worker ranks (see [`super::farm`]); each run's output histories are
//! reduced over time, then over the samples to the robust objectives and constraints. Results are
//! stored by task index, so the outcome does not depend on the number of threads or ranks. A failing
//! or diverging run makes its design infeasible, with the reason.

use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use fmi::import::{Fmu, Instance, StepOutcome};
use fmi::model_description::{ModelDescription, VariableType};

use super::farm::{Dispatch, Task, TaskResult, Tasks, Threads};
use super::problem::{Evaluation, Problem};
use super::sampling::{Method, normal_cdf, normal_quantile, unit_points};
use super::statistics::{Statistic, reduce};
use super::study::{Distribution, Study};

/// A distribution mapped from u ∈ (0, 1).
#[derive(Debug, Clone, Copy)]
enum Dist {
    Normal {
        mean: Option<f64>,
        sd: f64,
    },
    Uniform {
        lo: f64,
        hi: f64,
    },
    UniformAround {
        half: f64,
    },
    LogNormal {
        median: Option<f64>,
        sigma: f64,
    },
    Truncated {
        mean: Option<f64>,
        sd: f64,
        lo: f64,
        hi: f64,
    },
}

struct UncertainParam {
    vr: u32,
    dist: Dist,
    /// The design variable it perturbs (its mean is the design value), if any.
    design: Option<usize>,
    default: f64,
}

/// The reduced values of one run (term index, value), or why it failed.
pub type RunResult = Result<Vec<(usize, f64)>, String>;

enum SetValue {
    Real(u32, f64),
    Integer(u32, i32),
}

struct Case {
    name: String,
    stop: f64,
    step: f64,
    sets: Vec<SetValue>,
}

struct Term {
    case: usize,
    output: u32,
    reduce: String,
    statistic: Statistic,
    /// +1 minimise, −1 maximise (objectives), limits for constraints.
    sign: f64,
    limits: Option<(Option<f64>, Option<f64>)>,
    label: String,
}

/// The prepared study.
pub struct FmuStudy {
    bounds: Vec<(f64, f64)>,
    design_vrs: Vec<u32>,
    uncertain: Vec<UncertainParam>,
    cases: Vec<Case>,
    terms: Vec<Term>,
    objectives: usize,
    method: Method,
    samples: usize,
    crn: String,
    seed: u64,
    steering_vr: Option<u32>,
    batch: AtomicU64,
    /// Every design evaluated by NSGA-II since the last `take_evaluated`, in order.
    evaluated: Mutex<Vec<(Vec<f64>, Evaluation)>>,
    workers: Vec<Mutex<Instance>>,
    dispatch: Arc<dyn Dispatch>,
    /// Labels of the design variables, objectives and constraints, for the output files.
    pub labels: (Vec<String>, Vec<String>, Vec<String>),
}

fn real_vr(md: &ModelDescription, name: &str, field: &str) -> Result<(u32, f64), String> {
    let v = md
        .variable(name)
        .ok_or_else(|| format!("{field}: no variable {name}"))?;
    let real = v
        .real
        .as_ref()
        .ok_or_else(|| format!("{field}: {name} is not a Real variable"))?;
    Ok((v.value_reference, real.start.unwrap_or(0.0)))
}

fn dist(d: &Distribution, kind: &str, field: &str) -> Result<Dist, String> {
    let q = |x: &Option<super::units::Quantity>, what: &str| {
        x.as_ref()
            .map(|v| v.si(&format!("{field}.{what}")))
            .transpose()
    };
    let need =
        |x: Option<f64>, what: &str| x.ok_or_else(|| format!("{field}: {kind} needs {what}"));
    Ok(match kind {
        "normal" => Dist::Normal {
            mean: q(&d.mean, "mean")?,
            sd: need(q(&d.sd, "sd")?, "sd")?,
        },
        "lognormal" => Dist::LogNormal {
            median: q(&d.mean, "mean")?,
            sigma: need(q(&d.sd, "sd")?, "sd")?,
        },
        "truncated_normal" => Dist::Truncated {
            mean: q(&d.mean, "mean")?,
            sd: need(q(&d.sd, "sd")?, "sd")?,
            lo: need(q(&d.min, "min")?, "min")?,
            hi: need(q(&d.max, "max")?, "max")?,
        },
        _ => match (
            q(&d.min, "min")?,
            q(&d.max, "max")?,
            q(&d.half_width, "half_width")?,
        ) {
            (Some(lo), Some(hi), None) => Dist::Uniform { lo, hi },
            (None, None, Some(half)) => Dist::UniformAround { half },
            _ => {
                return Err(format!(
                    "{field}: uniform needs min and max, or half_width around the design value"
                ));
            }
        },
    })
}

impl FmuStudy {
    /// Prepare `study` for `fmu` with `threads` FMU instances (none on an MPI master, whose runs are
    /// dispatched to the worker ranks).
    pub fn new(study: &Study, fmu: &Fmu, threads: usize) -> Result<FmuStudy, String> {
        let md = fmu.model_description();
        study.check(md)?;
        let mut bounds = Vec::new();
        let mut design_vrs = Vec::new();
        for (i, d) in study.design.iter().enumerate() {
            let (vr, _) = real_vr(md, &d.name, &format!("design[{i}]"))?;
            bounds.push((d.min.si("min")?, d.max.si("max")?));
            design_vrs.push(vr);
        }
        let mut uncertain = Vec::new();
        for (i, u) in study.uncertain.iter().enumerate() {
            let field = format!("uncertain[{i}] ({})", u.name);
            let (vr, default) = real_vr(md, &u.name, &field)?;
            let (kind, d) = [
                ("normal", &u.normal),
                ("uniform", &u.uniform),
                ("lognormal", &u.lognormal),
                ("truncated_normal", &u.truncated_normal),
            ]
            .into_iter()
            .find_map(|(k, d)| d.as_ref().map(|d| (k, d)))
            .ok_or_else(|| format!("{field}: no distribution"))?;
            uncertain.push(UncertainParam {
                vr,
                dist: dist(d, kind, &field)?,
                design: study.design.iter().position(|x| x.name == u.name),
                default,
            });
        }
        let mut cases = Vec::new();
        for (i, c) in study.load_case.iter().enumerate() {
            let mut sets = Vec::new();
            let mut entries: Vec<(String, toml::Value)> =
                c.set.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
            if let Some(m) = &c.manoeuvre {
                entries.insert(0, ("manoeuvre".into(), toml::Value::String(m.clone())));
            }
            for (name, value) in entries {
                let field = format!("load_case[{i}] ({}).set.{name}", c.name);
                let v = md
                    .variable(&name)
                    .ok_or_else(|| format!("{field}: no such variable"))?;
                let set = match (v.variable_type(), &value) {
                    (Some(VariableType::Real), toml::Value::Float(x)) => {
                        SetValue::Real(v.value_reference, *x)
                    }
                    (Some(VariableType::Real), toml::Value::Integer(x)) => {
                        SetValue::Real(v.value_reference, *x as f64)
                    }
                    (Some(VariableType::Real), toml::Value::String(s)) => SetValue::Real(
                        v.value_reference,
                        super::units::Quantity::Text(s.clone()).si(&field)?,
                    ),
                    (
                        Some(VariableType::Integer | VariableType::Enumeration),
                        toml::Value::Integer(x),
                    ) => SetValue::Integer(v.value_reference, *x as i32),
                    (Some(VariableType::Enumeration), toml::Value::String(s)) => {
                        let declared = v
                            .enumeration
                            .as_ref()
                            .map(|e| e.declared_type.clone())
                            .unwrap_or_default();
                        let items: Vec<(String, i32)> = md
                            .type_definitions
                            .iter()
                            .flat_map(|t| &t.simple_types)
                            .filter(|t| t.name == declared)
                            .filter_map(|t| t.enumeration.as_ref())
                            .flat_map(|e| e.items.iter().map(|i| (i.name.clone(), i.value)))
                            .collect();
                        let value = items
                            .iter()
                            .find(|(n, _)| n == s)
                            .map(|(_, v)| *v)
                            .ok_or_else(|| {
                                let names: Vec<&str> =
                                    items.iter().map(|(n, _)| n.as_str()).collect();
                                format!("{field}: \"{s}\" is not one of {}", names.join(", "))
                            })?;
                        SetValue::Integer(v.value_reference, value)
                    }
                    _ => {
                        return Err(format!(
                            "{field}: {value} does not fit a variable of type {:?}",
                            v.variable_type()
                        ));
                    }
                };
                sets.push(set);
            }
            cases.push(Case {
                name: c.name.clone(),
                stop: c.stop_time,
                step: c.step,
                sets,
            });
        }
        let case_index = |name: &str| cases.iter().position(|c| c.name == name).unwrap_or(0);
        let mut terms = Vec::new();
        for (i, o) in study.objective.iter().enumerate() {
            let (vr, _) = real_vr(md, &o.output, &format!("objective[{i}].output"))?;
            terms.push(Term {
                case: case_index(&o.load_case),
                output: vr,
                reduce: o.reduce.clone(),
                statistic: Statistic::parse(&o.statistic, &format!("objective[{i}].statistic"))?,
                sign: if o.sense == "max" { -1.0 } else { 1.0 },
                limits: None,
                label: format!("{} {} {} ({})", o.sense, o.output, o.reduce, o.load_case),
            });
        }
        for (i, c) in study.constraint.iter().enumerate() {
            let (vr, _) = real_vr(md, &c.output, &format!("constraint[{i}].output"))?;
            terms.push(Term {
                case: case_index(&c.load_case),
                output: vr,
                reduce: c.reduce.clone(),
                statistic: Statistic::parse(&c.statistic, &format!("constraint[{i}].statistic"))?,
                sign: 1.0,
                limits: Some((c.min, c.max)),
                label: format!("{} {} ({})", c.output, c.reduce, c.load_case),
            });
        }
        let workers = (0..threads)
            .map(|k| {
                fmu.instantiate(&format!("worker{k}"), false)
                    .map(Mutex::new)
                    .map_err(|e| e.to_string())
            })
            .collect::<Result<Vec<_>, String>>()?;
        let labels = (
            study.design.iter().map(|d| d.name.clone()).collect(),
            terms
                .iter()
                .filter(|t| t.limits.is_none())
                .map(|t| t.label.clone())
                .collect(),
            terms
                .iter()
                .filter(|t| t.limits.is_some())
                .map(|t| t.label.clone())
                .collect(),
        );
        Ok(FmuStudy {
            bounds,
            design_vrs,
            uncertain,
            cases,
            objectives: study.objective.len(),
            terms,
            method: match study.sampling.method.as_str() {
                "mc" => Method::MonteCarlo,
                "sobol" => Method::Sobol,
                _ => Method::LatinHypercube,
            },
            samples: study.sampling.samples,
            crn: study.sampling.common_random_numbers.clone(),
            seed: study.seed,
            steering_vr: md
                .variable("steering.wheel_angle_applied")
                .map(|v| v.value_reference),
            batch: AtomicU64::new(0),
            evaluated: Mutex::new(Vec::new()),
            workers,
            dispatch: Arc::new(Threads),
            labels,
        })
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

    /// "design 3 (steering.caster = 0.05, …)", for messages.
    fn design_label(&self, index: usize, design: &[f64]) -> String {
        let values: Vec<String> = self
            .labels
            .0
            .iter()
            .zip(design)
            .map(|(name, v)| format!("{name} = {v}"))
            .collect();
        format!("design {index} ({})", values.join(", "))
    }

    /// Parameter values of the uncertain variables for `design` at unit point `u`.
    pub fn uncertain_values(&self, design: &[f64], u: &[f64]) -> Vec<(u32, f64)> {
        self.uncertain
            .iter()
            .zip(u)
            .map(|(p, &u)| {
                let centre =
                    |given: Option<f64>| given.or(p.design.map(|d| design[d])).unwrap_or(p.default);
                let value = match p.dist {
                    Dist::Normal { mean, sd } => centre(mean) + sd * normal_quantile(u),
                    Dist::Uniform { lo, hi } => lo + u * (hi - lo),
                    Dist::UniformAround { half } => centre(None) + (2.0 * u - 1.0) * half,
                    Dist::LogNormal { median, sigma } => {
                        centre(median) * (sigma * normal_quantile(u)).exp()
                    }
                    Dist::Truncated { mean, sd, lo, hi } => {
                        let m = centre(mean);
                        let (a, b) = (normal_cdf((lo - m) / sd), normal_cdf((hi - m) / sd));
                        m + sd * normal_quantile(a + u * (b - a))
                    }
                };
                (p.vr, value)
            })
            .collect()
    }

    /// One FMU run: the reduced value of every term of the case, or why it failed.
    fn run_one(
        &self,
        inst: &mut Instance,
        design: &[f64],
        u: &[f64],
        case: usize,
    ) -> Result<Vec<(usize, f64)>, String> {
        let c = &self.cases[case];
        inst.reset().map_err(|e| e.to_string())?;
        inst.setup_experiment(0.0, Some(c.stop))
            .map_err(|e| e.to_string())?;
        for set in &c.sets {
            match *set {
                SetValue::Real(vr, v) => inst.set_real(&[vr], &[v]),
                SetValue::Integer(vr, v) => inst.set_integer(&[vr], &[v]),
            }
            .map_err(|e| format!("load case {}: {e}", c.name))?;
        }
        inst.set_real(&self.design_vrs, design)
            .map_err(|e| e.to_string())?;
        for (vr, v) in self.uncertain_values(design, u) {
            inst.set_real(&[vr], &[v])
                .map_err(|e| format!("an uncertain sample was rejected: {e}"))?;
        }
        inst.enter_initialization_mode()
            .map_err(|e| e.to_string())?;
        inst.exit_initialization_mode().map_err(|e| e.to_string())?;
        let terms: Vec<usize> = (0..self.terms.len())
            .filter(|&k| self.terms[k].case == case)
            .collect();
        let mut vrs: Vec<u32> = terms.iter().map(|&k| self.terms[k].output).collect();
        vrs.extend(self.steering_vr);
        let mut history: Vec<Vec<f64>> = vec![Vec::new(); vrs.len()];
        let mut time = Vec::new();
        let mut values = vec![0.0; vrs.len()];
        let n = (c.stop / c.step - 1e-9).ceil() as usize;
        for k in 0..=n {
            let t = (k as f64 * c.step).min(c.stop);
            if k > 0 {
                let t_prev = ((k - 1) as f64 * c.step).min(c.stop);
                match inst
                    .do_step(t_prev, t - t_prev)
                    .map_err(|e| e.to_string())?
                {
                    StepOutcome::Completed => {}
                    StepOutcome::Discarded {
                        last_successful_time,
                    } => {
                        let why: Vec<String> =
                            inst.take_log().into_iter().map(|m| m.message).collect();
                        return Err(format!(
                            "load case {} stopped at t = {last_successful_time} s: {}",
                            c.name,
                            why.join("; ")
                        ));
                    }
                }
            }
            inst.get_real(&vrs, &mut values)
                .map_err(|e| e.to_string())?;
            time.push(t);
            for (h, v) in history.iter_mut().zip(&values) {
                h.push(*v);
            }
        }
        let steering = self.steering_vr.map(|_| history[vrs.len() - 1].as_slice());
        terms
            .iter()
            .enumerate()
            .map(|(j, &k)| {
                reduce(&self.terms[k].reduce, &time, &history[j], steering)
                    .map(|v| (k, v))
                    .map_err(|e| format!("{}: {e}", self.terms[k].label))
            })
            .collect()
    }

    /// Run every (design, unit point of the uncertain parameters, load case) through the dispatch
    /// (this process's instance pool, or the MPI worker ranks); `label(k)` names run k's design and
    /// the run itself, for error messages. `Err`: the execution itself broke, not a run.
    pub fn run_all(
        &self,
        runs: &[(&[f64], &[f64], usize)],
        label: &dyn Fn(usize) -> (String, String),
    ) -> Result<Vec<RunResult>, String> {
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
        self.uncertain.iter().map(|u| u.design).collect()
    }

    /// Number of load cases.
    pub fn case_count(&self) -> usize {
        self.cases.len()
    }

    /// Number of objective and constraint terms, and which are objectives (in order).
    pub fn terms(&self) -> Vec<(String, bool)> {
        self.terms
            .iter()
            .map(|t| (t.label.clone(), t.limits.is_none()))
            .collect()
    }

    /// Evaluate `designs` on `samples` unit points each, design i's points from stream `stream(i)`.
    pub fn evaluate_with(
        &self,
        designs: &[Vec<f64>],
        samples: usize,
        stream: impl Fn(usize) -> u64,
    ) -> Result<Vec<Evaluation>, String> {
        let d = self.uncertain.len();
        let points: Vec<Vec<Vec<f64>>> = (0..designs.len())
            .map(|i| unit_points(self.method, samples, d, self.seed, stream(i)))
            .collect();
        let tasks: Vec<(usize, usize, usize)> = (0..designs.len())
            .flat_map(|i| {
                (0..samples).flat_map(move |s| (0..self.cases.len()).map(move |c| (i, s, c)))
            })
            .collect();
        let runs: Vec<(&[f64], &[f64], usize)> = tasks
            .iter()
            .map(|&(i, s, c)| (designs[i].as_slice(), points[i][s].as_slice(), c))
            .collect();
        let label = |k: usize| {
            let (i, s, c) = tasks[k];
            (
                self.design_label(i, &designs[i]),
                format!("sample {s} in load case {}", self.cases[c].name),
            )
        };
        let results = self.run_all(&runs, &label)?;
        let mut per_design: Vec<(Vec<Vec<f64>>, Option<String>)> = designs
            .iter()
            .map(|_| (vec![Vec::new(); self.terms.len()], None))
            .collect();
        for ((i, _, _), result) in tasks.iter().zip(results) {
            match result {
                Ok(values) => values
                    .into_iter()
                    .for_each(|(k, v)| per_design[*i].0[k].push(v)),
                Err(e) => {
                    per_design[*i].1.get_or_insert(e);
                }
            }
        }
        Ok(per_design
            .into_iter()
            .map(|(values, failure)| {
                if let Some(f) = failure {
                    return Evaluation {
                        objectives: vec![f64::INFINITY; self.objectives],
                        violation: f64::INFINITY,
                        constraints: vec![f64::NAN; self.terms.len() - self.objectives],
                        failure: Some(f),
                    };
                }
                let stats: Vec<f64> = self
                    .terms
                    .iter()
                    .zip(&values)
                    .map(|(t, v)| t.statistic.of(v))
                    .collect();
                let objectives = self
                    .terms
                    .iter()
                    .zip(&stats)
                    .filter(|(t, _)| t.limits.is_none())
                    .map(|(t, s)| t.sign * s)
                    .collect();
                let violation = self
                    .terms
                    .iter()
                    .zip(&stats)
                    .filter_map(|(t, s)| {
                        t.limits.map(|(lo, hi)| {
                            lo.map_or(0.0, |l| (l - s).max(0.0))
                                + hi.map_or(0.0, |h| (s - h).max(0.0))
                        })
                    })
                    .sum();
                Evaluation {
                    objectives,
                    violation,
                    constraints: self
                        .terms
                        .iter()
                        .zip(&stats)
                        .filter(|(t, _)| t.limits.is_some())
                        .map(|(_, s)| *s)
                        .collect(),
                    failure: None,
                }
            })
            .collect())
    }
}

impl FmuStudy {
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
}

impl Problem for FmuStudy {
    fn name(&self) -> &str {
        "fmu-study"
    }

    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    fn objectives(&self) -> usize {
        self.objectives
    }

    fn evaluate(&self, designs: &[Vec<f64>]) -> Result<Vec<Evaluation>, String> {
        let batch = self.batch.fetch_add(1, Ordering::Relaxed);
        let crn = self.crn.clone();
        let n = designs.len() as u64;
        // Common random numbers: the same points for every design of a batch (generation) or of the
        // whole run; "none": every design its own stream.
        let evaluations =
            self.evaluate_with(designs, self.samples, move |i| match crn.as_str() {
                "run" => 1,
                "generation" => 2 + batch,
                _ => 1_000_000 + batch * n + i as u64,
            })?;
        if let Ok(mut log) = self.evaluated.lock() {
            log.extend(designs.iter().cloned().zip(evaluations.iter().cloned()));
        }
        Ok(evaluations)
    }
}

impl Tasks for FmuStudy {
    fn slots(&self) -> usize {
        self.workers.len()
    }

    fn run_task(&self, slot: usize, task: &[f64]) -> TaskResult {
        let n = self.bounds.len();
        if task.len() != 1 + n + self.uncertain.len() || task[0] as usize >= self.cases.len() {
            return Err(format!("a malformed run of {} numbers", task.len()));
        }
        let (design, u) = task[1..].split_at(n);
        let mut inst = self
            .workers
            .get(slot)
            .ok_or_else(|| format!("no FMU instance {slot} in this process"))?
            .lock()
            .map_err(|_| format!("FMU instance {slot} was poisoned by an earlier failure"))?;
        let values = self.run_one(&mut inst, design, u, task[0] as usize)?;
        Ok(values
            .into_iter()
            .flat_map(|(k, v)| [k as f64, v])
            .collect())
    }
}
