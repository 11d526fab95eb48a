//! `report.html`: one self-contained page per study run, written by `kingpin optimise` and rebuilt
//! by `kingpin report DIR` from the files in the folder (`study.toml`, `pareto.csv`,
//! `evaluations.csv`, `summary.json`, and `sensitivity.csv` when `kingpin sensitivity` wrote one
//! there). The data go into the page as JSON and are drawn by a small hand-written SVG script
//! (`report.js`, inlined), so the page opens offline from a file:// URL and makes no request. When
//! the page is built, the FMU runs each front design and the baseline (the FMU's own values of the
//! design variables) once per load case on the nominal car, for the time histories; the baseline is
//! also evaluated robustly, as the front was, to place it among the front's points.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Context, Result, anyhow, bail};
use optimise::problem::Problem;
use optimise::study::case_run::{CaseRun, record_case};
use optimise::study::report::signs;

use crate::simulate::Table;
use fmi::model_description::ModelDescription;
use optimise::study::{CompiledStudy, FmuStudy, Study, limits};
use serde_json::{Value, json};

/// Points a history keeps: enough for a smooth line at the page's width.
const POINTS: usize = 400;

/// A CSV file of at most `limit` bytes as its header and rows of cells.
fn read_csv(path: &Path, limit: u64) -> Result<(Vec<String>, Vec<Vec<String>>)> {
    let bytes = fmi::files::read(path, "a results file", limit)?;
    // kingpin ends every row with a newline: a file that does not was cut short.
    if bytes.last().is_some_and(|&b| b != b'\n') {
        bail!(
            "{}: ends inside a row: the file was cut short",
            path.display()
        );
    }
    let mut reader = csv::Reader::from_reader(bytes.as_slice());
    let header = reader
        .headers()
        .with_context(|| format!("{}", path.display()))?
        .iter()
        .map(String::from)
        .collect();
    let rows = reader
        .records()
        .map(|r| {
            r.map(|r| r.iter().map(String::from).collect())
                .with_context(|| format!("{}", path.display()))
        })
        .collect::<Result<_>>()?;
    Ok((header, rows))
}

/// The numbers of column `label` (NaN where a cell is empty or not a number).
fn column(header: &[String], rows: &[Vec<String>], label: &str, file: &str) -> Result<Vec<f64>> {
    let i = header
        .iter()
        .position(|h| h == label)
        .ok_or_else(|| anyhow!("{file}: no column \"{label}\""))?;
    Ok(rows
        .iter()
        .map(|r| r.get(i).and_then(|c| c.parse().ok()).unwrap_or(f64::NAN))
        .collect())
}

/// Four significant digits: the page shows no more, and the file stays small.
fn round(v: f64) -> f64 {
    format!("{v:.4e}").parse().unwrap_or(v)
}

/// Normalised hypervolume per generation of everything evaluated up to it: objectives (minimised)
/// scaled by the final front's ideal and nadir points, the reference at 1.1 in every objective.
fn convergence(
    generations: &[f64],
    objectives: &[Vec<f64>],
    feasible: &[bool],
    front: &[Vec<f64>],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let m = front.first().map_or(0, Vec::len);
    let ideal: Vec<f64> = (0..m)
        .map(|j| front.iter().map(|p| p[j]).fold(f64::INFINITY, f64::min))
        .collect();
    let nadir: Vec<f64> = (0..m)
        .map(|j| front.iter().map(|p| p[j]).fold(f64::NEG_INFINITY, f64::max))
        .collect();
    let scale = |p: &[f64]| -> Vec<f64> {
        p.iter()
            .enumerate()
            .map(|(j, v)| {
                let span = nadir[j] - ideal[j];
                (v - ideal[j]) / if span > 0.0 { span } else { 1.0 }
            })
            .collect()
    };
    let reference = vec![1.1; m];
    let dominates = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x <= y) && a != b;
    let last = generations.iter().copied().fold(0.0, f64::max) as usize;
    let first = generations
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .max(0.0) as usize;
    let mut archive: Vec<Vec<f64>> = Vec::new();
    let mut hv = Vec::new();
    let mut k = 0;
    for g in first.min(last)..=last {
        while k < generations.len() && generations[k] as usize <= g {
            if feasible[k] && objectives[k].iter().all(|v| v.is_finite()) {
                let p = scale(&objectives[k]);
                if !archive.iter().any(|a| dominates(a, &p) || *a == p) {
                    archive.retain(|a| !dominates(&p, a));
                    archive.push(p);
                }
            }
            k += 1;
        }
        hv.push(optimise::hypervolume::hypervolume(&archive, &reference));
    }
    (hv, ideal, nadir)
}

/// The metrics of the test `manoeuvre` is (as `kingpin simulate --metrics` gives them) from a
/// nominal run of `design`, as (dotted name, value, unit) in display units (angles in degrees);
/// none for another manoeuvre or FMU.
fn test_metrics(
    manoeuvre: Option<&str>,
    run: &CaseRun,
    study: &Study,
    design: &[f64],
    unit_of: &dyn Fn(u32) -> (String, String),
) -> Vec<(String, f64, String)> {
    let Some(manoeuvre) = manoeuvre.filter(|m| *m != "external") else {
        return Vec::new();
    };
    let (names, units) = run.signals.iter().map(|(vr, _)| unit_of(*vr)).unzip();
    let table = Table {
        names,
        units,
        time: run.time.clone(),
        rows: (0..run.time.len())
            .map(|k| run.signals.iter().map(|(_, y)| y[k]).collect())
            .collect(),
        parameters: study
            .design
            .iter()
            .zip(design)
            .flat_map(|(d, &x)| {
                std::iter::once(d.name.clone())
                    .chain(d.also.iter().cloned())
                    .map(move |n| (n, x))
            })
            .collect(),
    };
    let mut out = Vec::new();
    if let Ok(value) = crate::manoeuvre_report::test_metrics(Some(manoeuvre), &table) {
        crate::compare::flatten("", &value, &mut out);
    }
    // A metric the unit table misses keeps its SI value, labelled as such.
    let units = crate::manoeuvre_report::units_of(manoeuvre, &out, &table)
        .unwrap_or_else(|_| vec!["SI".into(); out.len()]);
    out.into_iter()
        .zip(units)
        .map(|((k, v), unit)| {
            let (shown, factor) = crate::manoeuvre_report::display_unit(&unit);
            (k, round(v * factor), shown)
        })
        .collect()
}

/// A history cut to about [`POINTS`] samples.
fn thin(v: &[f64]) -> Vec<f64> {
    let every = v.len().div_ceil(POINTS).max(1);
    v.iter().step_by(every).map(|&x| round(x)).collect()
}

/// The settings in force as `summary.json` records them (a --budget or --population changes them
/// from the study text), checked against the study.
struct Summary {
    json: Value,
    generations: usize,
}

impl Summary {
    /// A setting at `path` in the summary's `study` section, else `default`.
    fn setting(&self, path: &[&str], default: usize) -> usize {
        path.iter()
            .try_fold(&self.json["study"], |v, k| v.get(k))
            .and_then(Value::as_u64)
            .map_or(default, |v| v as usize)
    }

    fn read(dir: &Path, study: &Study, study_path: &Path) -> Result<Summary> {
        let path = dir.join("summary.json");
        let json: Value = serde_json::from_str(&fmi::files::read_text(
            &path,
            "a results file",
            limits::SUMMARY_BYTES,
        )?)
        .with_context(|| format!("{}: not JSON", path.display()))?;
        let mut summary = Summary {
            json,
            generations: 0,
        };
        let generations = summary.setting(&["generations"], study.nsga2.generations);
        let most = optimise::nsga2::MAX_GENERATIONS;
        if generations == 0 || generations > most {
            bail!(
                "{}: study.generations = {generations}; a run has 1 … {most} generations",
                path.display()
            );
        }
        summary.generations = generations;
        let designed: Vec<&str> = study.design.iter().map(|d| d.name.as_str()).collect();
        let recorded: Option<Vec<&str>> = summary.json["study"]["design"]
            .as_array()
            .map(|a| a.iter().filter_map(Value::as_str).collect());
        if recorded.as_ref().is_some_and(|r| *r != designed) {
            bail!(
                "{}: the design variables {:?} are not those of {} ({designed:?}): the files are of different runs",
                path.display(),
                recorded.unwrap_or_default(),
                study_path.display()
            );
        }
        Ok(summary)
    }
}

/// The front as `pareto.csv` gives it (objectives in the user's sense): per design variable and per
/// term one column over the front's designs, the page's rows and each term's agreement with its
/// validation.
struct Front {
    xs: Vec<Vec<f64>>,
    opt: Vec<Vec<f64>>,
    rows: Vec<Value>,
    agreement: Vec<Value>,
}

impl Front {
    fn len(&self) -> usize {
        self.rows.len()
    }

    /// Design `i`'s values of the design variables.
    fn design(&self, i: usize) -> Vec<f64> {
        self.xs.iter().map(|c| c[i]).collect()
    }

    fn read(dir: &Path, compiled: &CompiledStudy) -> Result<Front> {
        let (design_labels, objective_labels, constraint_labels) = &compiled.labels;
        let (ph, pr) = read_csv(&dir.join("pareto.csv"), limits::PARETO_BYTES)?;
        let pc = |label: &str| column(&ph, &pr, label, "pareto.csv");
        let xs: Vec<Vec<f64>> = design_labels.iter().map(|l| pc(l)).collect::<Result<_>>()?;
        if pr.is_empty() {
            bail!(
                "{}: no front designs (only a header)",
                dir.join("pareto.csv").display()
            );
        }
        let terms: Vec<&String> = objective_labels.iter().chain(constraint_labels).collect();
        let values = |prefix: &str, suffix: &str| -> Result<Vec<Vec<f64>>> {
            terms
                .iter()
                .map(|l| pc(&format!("{prefix}{l}{suffix}")))
                .collect()
        };
        let (opt, mean, sd) = (
            values("", "")?,
            values("", ": sample mean")?,
            values("", ": sample sd")?,
        );
        let (val, val_mean, val_sd) = (
            values("validation: ", "")?,
            values("validation: ", ": sample mean")?,
            values("validation: ", ": sample sd")?,
        );
        // The validation's own standard errors (a run before they were written has none).
        let val_se = values("validation: ", ": standard error").ok();
        let val_violation = pc("validation: constraint violation")?;
        // With noise factors, each term's product and noise sd (the variance components).
        let components = ["product sd", "noise sd"].map(|c| values("", &format!(": {c}")).ok());
        // How far each term's optimisation estimates are from their validation.
        let agreement = opt
            .iter()
            .zip(&val)
            .enumerate()
            .map(|(k, (o, v))| {
                let (median, spearman) = optimise::study::report::agreement(o, v);
                let (relative_error, in_errors) =
                    val_se.as_ref().map_or((f64::NAN, f64::NAN), |e| {
                        optimise::study::report::agreement_in_errors(o, v, &e[k])
                    });
                let shown = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
                json!({"median_relative_error": shown(median), "spearman": shown(spearman),
                       "median_relative_standard_error": shown(relative_error),
                       "median_error_in_standard_errors": shown(in_errors)})
            })
            .collect();
        let at = |cols: &[Vec<f64>], i: usize| -> Vec<f64> { cols.iter().map(|c| c[i]).collect() };
        let rows = (0..pr.len())
            .map(|i| {
                let component = |c: &Option<Vec<Vec<f64>>>| c.as_ref().map(|c| at(c, i));
                json!({
                    "x": at(&xs, i),
                    "terms": at(&opt, i), "mean": at(&mean, i), "sd": at(&sd, i),
                    "product_sd": component(&components[0]), "noise_sd": component(&components[1]),
                    "validation": at(&val, i), "validation_mean": at(&val_mean, i),
                    "validation_sd": at(&val_sd, i), "validation_violation": val_violation[i],
                })
            })
            .collect();
        Ok(Front {
            xs,
            opt,
            rows,
            agreement,
        })
    }
}

/// The convergence from `evaluations.csv`: the normalised hypervolume per generation, the ideal and
/// nadir points it is scaled by, and the number of evaluations.
struct Convergence {
    hv: Vec<f64>,
    ideal: Vec<f64>,
    nadir: Vec<f64>,
    evaluations: usize,
}

fn read_convergence(
    dir: &Path,
    generations: usize,
    compiled: &CompiledStudy,
    sign: &[f64],
    front: &Front,
) -> Result<Convergence> {
    let objective_labels = &compiled.labels.1;
    let evaluations_path = dir.join("evaluations.csv");
    let (eh, er) = read_csv(&evaluations_path, limits::EVALUATIONS_BYTES)?;
    let ec = |label: &str| column(&eh, &er, label, "evaluations.csv");
    let generation = ec("generation")?;
    // The convergence history has one entry per generation: a generation is checked before it
    // sizes anything. Rows are counted as in the file, the header being row 1.
    if let Some((k, g)) = generation
        .iter()
        .enumerate()
        .find(|(_, g)| !(g.fract() == 0.0 && (1.0..=generations as f64).contains(*g)))
    {
        bail!(
            "{}: row {}: generation {g}; the run had generations 1 … {generations}",
            evaluations_path.display(),
            k + 2
        );
    }
    let violation = ec("constraint violation")?;
    let failure = eh.iter().position(|h| h == "failure");
    let cols: Vec<Vec<f64>> = objective_labels
        .iter()
        .map(|l| ec(l))
        .collect::<Result<_>>()?;
    let eval_objectives: Vec<Vec<f64>> = (0..er.len())
        .map(|k| cols.iter().zip(sign).map(|(c, s)| c[k] * s).collect())
        .collect();
    let feasible: Vec<bool> = (0..er.len())
        .map(|k| violation[k] == 0.0 && failure.is_none_or(|f| er[k][f].is_empty()))
        .collect();
    let front_min: Vec<Vec<f64>> = (0..front.len())
        .map(|i| {
            (0..objective_labels.len())
                .map(|j| front.opt[j][i] * sign[j])
                .collect()
        })
        .collect();
    let (hv, ideal, nadir) = convergence(&generation, &eval_objectives, &feasible, &front_min);
    Ok(Convergence {
        hv,
        ideal,
        nadir,
        evaluations: er.len(),
    })
}

/// The nominal car's runs of each of `designs` (the front's, then the baseline) in every load
/// case, for the page's histories and each test's own metrics.
struct Nominal {
    cases: Vec<Value>,
    histories: Vec<Vec<Vec<Vec<f64>>>>,
    metrics: Vec<Vec<Vec<(String, f64, String)>>>,
    values: Vec<Vec<f64>>,
    failures: Vec<String>,
}

fn nominal_runs(
    study: &Study,
    compiled: &CompiledStudy,
    fmu: &fmi::import::Fmu,
    designs: &[Vec<f64>],
) -> Result<Nominal> {
    let md = fmu.model_description();
    let baseline = designs.len() - 1;
    let mut inst = fmu.instantiate("kingpin-report", false)?;
    let unit_of = |vr: u32| {
        md.model_variables
            .variables
            .iter()
            .find(|v| v.value_reference == vr && v.real.is_some())
            .map(|v| {
                (
                    v.name.clone(),
                    v.real
                        .as_ref()
                        .and_then(|r| r.unit.clone())
                        .unwrap_or_else(|| "1".into()),
                )
            })
            .unwrap_or_else(|| (format!("vr {vr}"), "1".into()))
    };
    // Every Real output is recorded too, for the test's own metrics (ISO 7401, ISO 4138, …) of each
    // nominal run; only the terms' signals are kept as histories.
    let outputs: Vec<u32> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| {
            v.causality == fmi::variables::Causality::Output
                && v.variable_type() == Some(fmi::model_description::VariableType::Real)
        })
        .map(|v| v.value_reference)
        .collect();
    let mut metrics: Vec<Vec<Vec<(String, f64, String)>>> = vec![Vec::new(); designs.len()];
    let mut cases = Vec::new();
    let mut failures = Vec::new();
    let mut histories: Vec<Vec<Vec<Vec<f64>>>> = vec![Vec::new(); designs.len()];
    let mut nominal: Vec<BTreeMap<usize, f64>> = vec![BTreeMap::new(); designs.len()];
    for (c, case) in compiled.cases.iter().enumerate() {
        let step = (case.step >= case.stop).then(|| 0.01_f64.min(case.stop));
        let manoeuvre = study.load_case[c].manoeuvre.as_deref();
        let own = compiled
            .terms
            .iter()
            .filter(|t| t.case == c)
            .flat_map(|t| [Some(t.output), t.reference, t.sideslip])
            .flatten()
            .fold(Vec::new(), |mut own, vr| {
                if !own.contains(&vr) {
                    own.push(vr);
                }
                own
            })
            .len();
        let mut time = Vec::new();
        let mut signals = Vec::new();
        for (d, design) in designs.iter().enumerate() {
            match record_case(compiled, &mut inst, design, None, c, step, &outputs) {
                Ok(run) => {
                    let kept = &run.signals[..own.min(run.signals.len())];
                    if signals.is_empty() {
                        time = thin(&run.time);
                        signals = kept.iter().map(|(vr, _)| unit_of(*vr)).collect();
                    }
                    histories[d].push(kept.iter().map(|(_, y)| thin(y)).collect());
                    metrics[d].push(test_metrics(manoeuvre, &run, study, design, &unit_of));
                    nominal[d].extend(run.values);
                }
                // A design whose nominal run fails (its samples may not have) has no histories
                // there; the page says why.
                Err(e) => {
                    histories[d].push(Vec::new());
                    metrics[d].push(Vec::new());
                    let who = if d == baseline {
                        "baseline".to_string()
                    } else {
                        format!("design {d}")
                    };
                    failures.push(format!("{who}: load case {}: {e}", case.name));
                }
            }
        }
        cases.push(json!({
            "name": case.name,
            "time": time,
            "signals": signals.iter().map(|(name, unit)| json!({"name": name, "unit": unit})).collect::<Vec<_>>(),
        }));
    }
    let terms = compiled.labels.1.len() + compiled.labels.2.len();
    let values = nominal
        .iter()
        .map(|m| {
            (0..terms)
                .map(|k| m.get(&k).copied().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    Ok(Nominal {
        cases,
        histories,
        metrics,
        values,
        failures,
    })
}

/// The design variables for the page: name, linked names, the unit the study wrote its bounds in
/// (else the declared one) with its factor from SI, and the bounds.
fn design_info(study: &Study, compiled: &CompiledStudy, md: &ModelDescription) -> Vec<Value> {
    study
        .design
        .iter()
        .zip(&compiled.bounds)
        .map(|(d, (lo, hi))| {
            let declared = md
                .variable(&d.name)
                .and_then(|v| v.real.as_ref())
                .and_then(|r| r.unit.clone())
                .unwrap_or_else(|| "1".into());
            let (unit, factor) = d
                .min
                .display_unit()
                .or(d.max.display_unit())
                .map_or((declared, 1.0), |(u, f)| (u.to_string(), f));
            json!({"name": d.name, "also": d.also, "unit": unit, "factor": factor, "min": lo, "max": hi})
        })
        .collect()
}

/// The terms for the page: label, whether an objective, and a constraint's limits.
fn term_info(study: &Study, compiled: &CompiledStudy) -> Vec<Value> {
    let objectives = compiled.labels.1.len();
    compiled
        .labels
        .1
        .iter()
        .chain(&compiled.labels.2)
        .enumerate()
        .map(|(k, label)| {
            let constraint = study.constraint.get(k.wrapping_sub(objectives));
            json!({
                "label": label,
                "objective": k < objectives,
                "min": constraint.and_then(|c| c.min),
                "max": constraint.and_then(|c| c.max),
            })
        })
        .collect()
}

/// The FMU's own values of the design variables: the baseline.
fn baseline_design(study: &Study, md: &ModelDescription) -> Result<Vec<f64>> {
    study
        .design
        .iter()
        .map(|d| {
            md.variable(&d.name)
                .and_then(|v| v.real.as_ref())
                .and_then(|r| r.start)
                .ok_or_else(|| anyhow!("design variable {} has no start value in the FMU", d.name))
        })
        .collect()
}

/// Build `report.html` in `dir` from the run's files, running `fmu` (default: the study's) for the
/// histories and the baseline; returns the normalised hypervolume per generation.
pub fn write(dir: &Path, fmu: Option<&Path>) -> Result<Vec<f64>> {
    let study_path = dir.join("study.toml");
    let text = fmi::files::read_text(&study_path, "a study file", limits::STUDY_BYTES)
        .context("kingpin optimise writes study.toml beside pareto.csv")?;
    let mut study = Study::parse(&text, &study_path.display().to_string())?;
    study.read_inputs()?;
    let fmu_path = fmu.map_or_else(
        || Path::new(crate::optimise::study_fmu(&study)).to_path_buf(),
        Path::to_path_buf,
    );
    let fmu = crate::load_fmu(&fmu_path, "")?;
    let md = fmu.model_description().clone();
    let compiled = CompiledStudy::new(&study, &md)?;
    let sign = signs(&study);
    let summary = Summary::read(dir, &study, &study_path)?;
    let front = Front::read(dir, &compiled)?;
    let Convergence {
        hv,
        ideal,
        nadir,
        evaluations,
    } = read_convergence(dir, summary.generations, &compiled, &sign, &front)?;
    let mut run_study = study.clone();
    run_study.nsga2.population = summary.setting(&["population"], study.nsga2.population);
    run_study.sampling.samples = summary.setting(&["sampling", "samples"], study.sampling.samples);
    let seed = summary.setting(&["seed"], study.seed as usize);
    let runs: Vec<f64> = (0..hv.len())
        .map(|g| {
            run_study.nsga2.generations = g + 1;
            run_study.runs()
        })
        .collect();

    // The baseline, evaluated as the front was.
    let baseline = baseline_design(&study, &md)?;
    let problem = FmuStudy::new(compiled.clone(), &fmu, 2)?;
    let base_eval = problem
        .evaluate(std::slice::from_ref(&baseline))?
        .into_iter()
        .next()
        .ok_or_else(|| anyhow!("the baseline was not evaluated"))?;
    let base_terms: Vec<f64> = base_eval
        .objectives
        .iter()
        .zip(&sign)
        .map(|(v, s)| v * s)
        .chain(base_eval.constraints.iter().copied())
        .collect();
    let designs: Vec<Vec<f64>> = (0..front.len())
        .map(|i| front.design(i))
        .chain([baseline.clone()])
        .collect();
    let nominal = nominal_runs(&study, &compiled, &fmu, &designs)?;
    let sensitivity = dir.join("sensitivity.csv");
    let sensitivity = if sensitivity.exists() {
        let (header, rows) = read_csv(&sensitivity, limits::SUMMARY_BYTES)?;
        json!({"header": header, "rows": rows})
    } else {
        Value::Null
    };
    let kinematics = crate::report_kinematics::curves(
        &study,
        &designs,
        md.co_simulation
            .as_ref()
            .map_or("", |c| c.model_identifier.as_str()),
    );
    let data = json!({
        "title": study_path.display().to_string(),
        "design": design_info(&study, &compiled, &md),
        "terms": term_info(&study, &compiled),
        "objectives": compiled.labels.1.len(),
        "front": front.rows,
        "agreement": front.agreement,
        "baseline": {"x": baseline, "terms": base_terms, "violation": base_eval.violation,
                     "failure": base_eval.failure},
        "convergence": {"hv": &hv, "runs": runs, "ideal": ideal, "nadir": nadir,
                        "senses": study.objective.iter().map(|o| o.sense.to_string()).collect::<Vec<_>>()},
        "cases": nominal.cases,
        "histories": nominal.histories,
        "nominal": nominal.values,
        "nominal_failures": nominal.failures,
        "metrics": nominal.metrics,
        "sensitivity": sensitivity,
        "kinematics": kinematics,
        "study_text": text,
        "seed": seed,
        "summary": summary.json,
        "evaluations": evaluations,
    });
    // `<` never appears raw inside the script element, so no text in the data can end it.
    let json = serde_json::to_string(&data)?.replace('<', "\\u003c");
    let html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>kingpin study report</title>\n<style>\n{STYLE}\n</style>\n</head>\n<body>\n<div id=\"errors\"></div>\n<main id=\"report\"></main>\n<script type=\"application/json\" id=\"data\">{json}</script>\n<script>\n{SCRIPT}\n</script>\n</body>\n</html>\n"
    );
    let path = dir.join("report.html");
    optimise::checkpoint::write_atomic(&path, html.as_bytes())
        .map_err(|e| anyhow!("{}: {e}", path.display()))?;
    Ok(hv)
}

const STYLE: &str = include_str!("report.css");
const SCRIPT: &str = include_str!("report.js");
