//! A study run's files: `pareto.csv` (the front with its objectives, constraints and validation
//! figures), `evaluations.csv` (every design evaluated, in order) and `summary.json` (the settings,
//! timings, execution and hypervolume history). Objectives are written in the user's sense (a
//! maximised objective positive), every number in the shortest form that reads back to the same bits:
//! plain decimal ("0.2211728315117402") unless that runs past 24 characters, then scientific.

use std::path::Path;

/// The moments of each of the `terms` robust terms of `eval`, `per` a term (NaN where it has
/// none): the sample mean and sd, and with noise factors the product and noise sd.
fn moments(eval: &crate::problem::Evaluation, terms: usize, per: usize) -> Vec<String> {
    (0..per * terms)
        .map(|k| number(eval.moments.get(k).copied().unwrap_or(f64::NAN)))
        .collect()
}

/// The median of the finite `values` (the mean of the middle two for an even count); NaN for none.
pub fn median(mut values: Vec<f64>) -> f64 {
    values.retain(|v| v.is_finite());
    values.sort_by(f64::total_cmp);
    let n = values.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => values[n / 2],
        _ => (values[n / 2 - 1] + values[n / 2]) / 2.0,
    }
}

/// How sure a validation is of each term: the median over the front of the validation's own
/// standard error relative to its value, and the median of |optimisation − validation| in those
/// standard errors (a disagreement of about 1 is the validation's noise; much more, the
/// optimisation's estimate).
pub fn agreement_in_errors(optimisation: &[f64], validation: &[f64], errors: &[f64]) -> (f64, f64) {
    let rows = || optimisation.iter().zip(validation).zip(errors);
    (
        median(rows().map(|((_, v), e)| e / v.abs()).collect()),
        median(rows().map(|((o, v), e)| (o - v).abs() / e).collect()),
    )
}

/// How far the front's optimisation estimates of one term are from their validation: the
/// median of |opt − val|/|val| and Spearman's rank correlation (average ranks for ties). NaN
/// where fewer than two designs have finite values.
pub fn agreement(optimisation: &[f64], validation: &[f64]) -> (f64, f64) {
    let pairs: Vec<(f64, f64)> = optimisation
        .iter()
        .zip(validation)
        .filter(|(o, v)| o.is_finite() && v.is_finite())
        .map(|(o, v)| (*o, *v))
        .collect();
    if pairs.len() < 2 {
        return (f64::NAN, f64::NAN);
    }
    let n = pairs.len();
    let median = median(pairs.iter().map(|(o, v)| ((o - v) / v).abs()).collect());
    // Spearman: Pearson's correlation of the (tie-averaged) ranks.
    let rank = |pick: fn(&(f64, f64)) -> f64| {
        crate::sensitivity::ranks(&pairs.iter().map(pick).collect::<Vec<f64>>())
    };
    let (a, b) = (rank(|p| p.0), rank(|p| p.1));
    let mean = a.iter().sum::<f64>() / n as f64;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(&b) {
        sab += (x - mean) * (y - mean);
        saa += (x - mean).powi(2);
        sbb += (y - mean).powi(2);
    }
    let spearman = if saa > 0.0 && sbb > 0.0 {
        sab / (saa * sbb).sqrt()
    } else {
        f64::NAN
    };
    (median, spearman)
}

/// `v` in plain decimal where that is short (Rust's shortest round-trip form), else scientific:
/// both read back to the same bits.
pub fn number(v: f64) -> String {
    let plain = format!("{v}");
    if plain.len() <= 24 {
        plain
    } else {
        format!("{v:e}")
    }
}

use serde_json::json;

use super::run::StudyOutcome;
use super::schema::Study;
use crate::Error;
use crate::checkpoint::write_atomic;

/// Labels of the design variables, objectives and constraints.
pub type Labels = (Vec<String>, Vec<String>, Vec<String>);

/// +1 for minimised objectives, −1 for maximised ones (NSGA-II minimises `sign × value`).
pub fn signs(study: &Study) -> Vec<f64> {
    study.objective.iter().map(|o| o.sense.sign()).collect()
}

/// The columns every table of evaluated designs shares: the design variables (SI, then those
/// bounded in another unit in that unit), the objectives in the user's sense, the constraints,
/// the violation, and each term's moments.
pub struct Columns<'a> {
    labels: &'a Labels,
    sign: Vec<f64>,
    /// Design variables shown in a display unit: (index, unit, factor).
    display: Vec<(usize, &'static str, f64)>,
    /// Moments per term: mean and sd, with noise factors the product and noise sd too.
    per: usize,
}

impl<'a> Columns<'a> {
    /// The columns of `study` with `labels`.
    pub fn new(study: &Study, labels: &'a Labels) -> Columns<'a> {
        let display = study
            .design
            .iter()
            .enumerate()
            .filter_map(|(i, d)| {
                d.min
                    .display_unit()
                    .or(d.max.display_unit())
                    .filter(|(_, factor)| *factor != 1.0)
                    .map(|(unit, factor)| (i, unit, factor))
            })
            .collect();
        Columns {
            labels,
            sign: signs(study),
            display,
            per: if study.noise.is_empty() { 2 } else { 4 },
        }
    }

    /// How many columns the design takes (SI and display units).
    fn design_width(&self) -> usize {
        self.labels.0.len() + self.display.len()
    }

    /// Each term's moment labels, after `prefix`.
    pub fn moment_labels(&self, prefix: &str) -> Vec<String> {
        let (_, objectives, constraints) = self.labels;
        let noise = self.per == 4;
        objectives
            .iter()
            .chain(constraints)
            .flat_map(|l| {
                let mut labels = vec![
                    format!("{prefix}{l}: sample mean"),
                    format!("{prefix}{l}: sample sd"),
                ];
                if noise {
                    labels.push(format!("{prefix}{l}: product sd"));
                    labels.push(format!("{prefix}{l}: noise sd"));
                }
                labels
            })
            .collect()
    }

    /// The header: design, display-unit design, objectives, constraints, violation, moments.
    pub fn header(&self) -> Vec<String> {
        let (design, objectives, constraints) = self.labels;
        let mut header = design.clone();
        header.extend(
            self.display
                .iter()
                .map(|&(i, unit, _)| format!("{} [{unit}]", design[i])),
        );
        header.extend(objectives.iter().cloned());
        header.extend(constraints.iter().cloned());
        header.push("constraint violation".into());
        header.extend(self.moment_labels(""));
        header
    }

    /// One design's row (its design columns empty when `x` is).
    pub fn row(&self, x: &[f64], eval: &crate::problem::Evaluation) -> Vec<String> {
        let mut row: Vec<String> = x.iter().map(|v| number(*v)).collect();
        if !x.is_empty() {
            row.extend(
                self.display
                    .iter()
                    .map(|&(i, _, factor)| number(x.get(i).copied().unwrap_or(f64::NAN) / factor)),
            );
        } else {
            row.extend(std::iter::repeat_n(String::new(), self.design_width()));
        }
        row.extend(
            eval.objectives
                .iter()
                .zip(&self.sign)
                .map(|(v, s)| number(v * s)),
        );
        row.extend(eval.constraints.iter().map(|v| number(*v)));
        row.push(number(eval.violation));
        let terms = self.labels.1.len() + self.labels.2.len();
        row.extend(moments(eval, terms, self.per));
        row
    }
}

/// A table of evaluated designs as CSV bytes, for the file `path`: the shared columns, a
/// `generation` column first where the rows have one, and each row's failure last.
pub fn evaluations_csv<'e>(
    path: &Path,
    columns: &Columns<'_>,
    rows: impl Iterator<Item = (Option<usize>, &'e [f64], &'e crate::problem::Evaluation)>,
) -> Result<Vec<u8>, Error> {
    let mut rows = rows.peekable();
    let with_generation = rows.peek().is_none_or(|(g, _, _)| g.is_some());
    let mut all = csv::Writer::from_writer(Vec::new());
    let mut header = Vec::new();
    if with_generation {
        header.push("generation".to_string());
    }
    header.extend(columns.header());
    header.push("failure".to_string());
    all.write_record(&header)?;
    for (generation, x, eval) in rows {
        let mut row: Vec<String> = generation.map(|g| g.to_string()).into_iter().collect();
        row.extend(columns.row(x, eval));
        row.push(eval.failure.clone().unwrap_or_default());
        all.write_record(&row)?;
    }
    all.into_inner()
        .map_err(|e| Error::io(path)(e.into_error()))
}

/// Write `pareto.csv`, `evaluations.csv` and `summary.json` of `outcome` into `out`; `threads` is
/// the worker threads of this process, `version` the front end's, for the summary.
pub fn write(
    out: &Path,
    study: &Study,
    labels: &Labels,
    outcome: &StudyOutcome,
    threads: usize,
    version: &str,
) -> Result<(), Error> {
    let (design_labels, objective_labels, constraint_labels) = labels;
    let StudyOutcome {
        front,
        validation,
        validation_errors,
        evaluations,
        hypervolume,
        ..
    } = outcome;
    // Member i's validation standard error of each term (NaN where there is none).
    let term_errors = |i: usize| -> Vec<f64> {
        (0..terms_count(labels))
            .map(|k| {
                validation_errors
                    .get(i)
                    .and_then(|e| e.get(k))
                    .copied()
                    .unwrap_or(f64::NAN)
            })
            .collect()
    };
    let (history, reference) = (&hypervolume.history, hypervolume.reference.as_deref());
    let sign = signs(study);
    let columns = Columns::new(study, labels);
    let terms: Vec<&String> = objective_labels.iter().chain(constraint_labels).collect();
    let mut pareto = csv::Writer::from_writer(Vec::new());
    let mut header = columns.header();
    header.extend(objective_labels.iter().map(|l| format!("validation: {l}")));
    header.extend(constraint_labels.iter().map(|l| format!("validation: {l}")));
    header.push("validation: constraint violation".into());
    header.extend(columns.moment_labels("validation: "));
    header.extend(
        terms
            .iter()
            .map(|l| format!("validation: {l}: standard error")),
    );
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
        let ind = &front[i];
        let mut row = columns.row(&ind.x, &ind.eval);
        let tail = columns.row(&[], &validation[i]);
        // The validation's terms, violation and moments (no design columns), and its errors.
        row.extend(tail.into_iter().skip(columns.design_width()));
        row.extend(term_errors(i).into_iter().map(number));
        pareto.write_record(&row)?;
    }
    let pareto = pareto
        .into_inner()
        .map_err(|e| Error::io(out.join("pareto.csv"))(e.into_error()))?;
    let all = evaluations_csv(
        &out.join("evaluations.csv"),
        &columns,
        evaluations
            .iter()
            .map(|(g, x, e)| (Some(*g), x.as_slice(), e)),
    )?;
    let failures = evaluations.iter().filter(|e| e.2.failure.is_some()).count();
    // Per term, how well the front's estimates agree with their validation.
    let term_values = |e: &crate::problem::Evaluation| -> Vec<f64> {
        e.objectives
            .iter()
            .zip(&sign)
            .map(|(v, s)| v * s)
            .chain(e.constraints.iter().copied())
            .collect()
    };
    let agreements: Vec<serde_json::Value> = terms
        .iter()
        .enumerate()
        .map(|(k, label)| {
            let column = |evals: &mut dyn Iterator<Item = &crate::problem::Evaluation>| {
                evals
                    .map(|e| term_values(e).get(k).copied().unwrap_or(f64::NAN))
                    .collect::<Vec<f64>>()
            };
            let (optimised, validated) = (
                column(&mut front.iter().map(|i| &i.eval)),
                column(&mut validation.iter()),
            );
            let (median, spearman) = agreement(&optimised, &validated);
            let errors: Vec<f64> = (0..front.len()).map(|i| term_errors(i)[k]).collect();
            let (relative_error, in_errors) =
                agreement_in_errors(&optimised, &validated, &errors);
            json!({"term": label, "median_relative_error": finite_or_null(median), "spearman": finite_or_null(spearman),
                   "median_relative_standard_error": finite_or_null(relative_error),
                   "median_error_in_standard_errors": finite_or_null(in_errors)})
        })
        .collect();
    let summary = json!({
        "study": {"seed": study.seed, "population": study.nsga2.population, "generations": study.nsga2.generations,
                  "sampling": {"method": study.sampling.method, "samples": study.sampling.samples, "common_random_numbers": study.sampling.common_random_numbers, "validation_samples": study.sampling.validation_samples, "repeats": study.sampling.repeats, "reestimate_parents": study.sampling.reestimate_parents, "noise": study.noise.iter().map(|n| &n.name).collect::<Vec<_>>()},
                  "design": design_labels, "objectives": objective_labels, "fmu": study.fmu},
        "versions": {"kingpin": version},
        "threads": threads,
        "execution": outcome.execution,
        "seconds": {"optimisation": outcome.optimise_seconds, "total": outcome.total_seconds},
        "hypervolume_reference_point": reference,
        "hypervolume_per_generation": history,
        "front_size": front.len(),
        "failed_evaluations": failures,
        "validation": {"samples": study.sampling.validation_samples,
                       "front_objectives_optimisation": front.iter().map(|i| i.eval.objectives.iter().zip(&sign).map(|(v, s)| v * s).collect::<Vec<f64>>()).collect::<Vec<_>>(),
                       "front_objectives_validation": validation.iter().map(|e| e.objectives.iter().zip(&sign).map(|(v, s)| v * s).collect::<Vec<f64>>()).collect::<Vec<_>>(),
                       "standard_errors": (0..front.len()).map(|i| term_errors(i).into_iter().map(finite_or_null).collect::<Vec<_>>()).collect::<Vec<_>>(),
                       "bootstrap_resamples": super::statistics::BOOTSTRAP_RESAMPLES,
                       "feasible_on_validation": validation.iter().filter(|e| e.violation == 0.0).count(),
                       "agreement": agreements},
    });
    let path = out.join("summary.json");
    // Each file appears whole or not at all.
    write_atomic(&out.join("pareto.csv"), &pareto)?;
    write_atomic(&out.join("evaluations.csv"), &all)?;
    write_atomic(&path, serde_json::to_string_pretty(&summary)?.as_bytes())?;
    Ok(())
}

/// How many robust terms the labels name (objectives, then constraints).
fn terms_count((_, objectives, constraints): &Labels) -> usize {
    objectives.len() + constraints.len()
}

/// JSON has no NaN: a missing figure is null.
fn finite_or_null(v: f64) -> serde_json::Value {
    if v.is_finite() {
        json!(v)
    } else {
        serde_json::Value::Null
    }
}

#[cfg(test)]
mod agreement_tests {
    use super::agreement;

    #[test]
    fn agreement_is_the_median_error_and_the_rank_correlation() {
        // Errors 0, 10 %, 50 %, 0 %: median 5 %; ranks (0 1 2 3) against (0 2 1 3): ρ = 1 − 6·2/(4·15).
        let (median, rho) = agreement(&[1.0, 2.2, 4.5, 4.0], &[1.0, 2.0, 3.0, 4.0]);
        assert!((median - 0.05).abs() < 1e-12, "{median}");
        assert!((rho - 0.8).abs() < 1e-12, "{rho}");
        // Ties share their average rank; a reversed order is −1.
        let (_, rho) = agreement(&[3.0, 2.0, 1.0], &[1.0, 2.0, 3.0]);
        assert!((rho + 1.0).abs() < 1e-12, "{rho}");
        let (_, rho) = agreement(&[1.0, 1.0, 2.0], &[1.0, 2.0, 3.0]);
        assert!((rho - 0.75f64.sqrt()).abs() < 1e-12, "{rho}");
        assert!(agreement(&[1.0], &[1.0]).0.is_nan());
    }
}

#[cfg(test)]
mod number_tests {
    use super::number;

    #[test]
    fn numbers_read_back_to_the_same_bits_in_plain_decimal_where_short() {
        assert_eq!(number(0.2211728315117402), "0.2211728315117402");
        assert_eq!(number(12.5), "12.5");
        assert_eq!(number(-3.0), "-3");
        assert_eq!(number(1e-30), "1e-30");
        for v in [
            0.1 + 0.2,
            1e-300,
            5e-324,
            1.7976931348623157e308,
            -2.5e-7,
            123456.789,
            0.0,
        ] {
            let s = number(v);
            assert_eq!(s.parse::<f64>().map(f64::to_bits), Ok(v.to_bits()), "{s}");
            assert!(s.len() <= 24, "{s}");
        }
    }
}
