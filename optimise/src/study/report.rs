//! A study run's files: `pareto.csv` (the front with its objectives, constraints and validation
//! figures), `evaluations.csv` (every design evaluated, in order) and `summary.json` (the settings,
//! timings, execution and hypervolume history). Objectives are written in the user's sense (a
//! maximised objective positive), every number in the shortest form that reads back to the same bits:
//! plain decimal ("0.2211728315117402") unless that runs past 24 characters, then scientific.

use std::path::Path;

/// The sample mean and sd of each of the `terms` robust terms of `eval` (NaN where it has none).
fn moments(eval: &crate::problem::Evaluation, terms: usize) -> Vec<String> {
    (0..2 * terms)
        .map(|k| number(eval.moments.get(k).copied().unwrap_or(f64::NAN)))
        .collect()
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
        evaluations,
        hypervolume,
        ..
    } = outcome;
    let (history, reference) = (&hypervolume.history, hypervolume.reference.as_deref());
    let sign = signs(study);
    let mut pareto = csv::Writer::from_writer(Vec::new());
    let terms: Vec<&String> = objective_labels.iter().chain(constraint_labels).collect();
    let moment_labels = |prefix: &str| {
        terms
            .iter()
            .flat_map(|l| {
                [
                    format!("{prefix}{l}: sample mean"),
                    format!("{prefix}{l}: sample sd"),
                ]
            })
            .collect::<Vec<String>>()
    };
    // Design variables bounded in a unit other than SI also appear in that unit.
    let display: Vec<(usize, &str, f64)> = study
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
    let in_display = |x: &[f64]| -> Vec<String> {
        display
            .iter()
            .map(|&(i, _, factor)| number(x.get(i).copied().unwrap_or(f64::NAN) / factor))
            .collect()
    };
    let display_labels: Vec<String> = display
        .iter()
        .map(|&(i, unit, _)| format!("{} [{unit}]", design_labels[i]))
        .collect();
    let mut header: Vec<String> = design_labels.clone();
    header.extend(display_labels.iter().cloned());
    header.extend(objective_labels.iter().cloned());
    header.extend(constraint_labels.iter().cloned());
    header.push("constraint violation".into());
    header.extend(moment_labels(""));
    header.extend(objective_labels.iter().map(|l| format!("validation: {l}")));
    header.extend(constraint_labels.iter().map(|l| format!("validation: {l}")));
    header.push("validation: constraint violation".into());
    header.extend(moment_labels("validation: "));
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
        let mut row: Vec<String> = ind.x.iter().map(|v| number(*v)).collect();
        row.extend(in_display(&ind.x));
        row.extend(
            ind.eval
                .objectives
                .iter()
                .zip(&sign)
                .map(|(v, s)| number(v * s)),
        );
        row.extend(ind.eval.constraints.iter().map(|v| number(*v)));
        row.push(number(ind.eval.violation));
        row.extend(moments(&ind.eval, terms.len()));
        row.extend(
            validation[i]
                .objectives
                .iter()
                .zip(&sign)
                .map(|(v, s)| number(v * s)),
        );
        row.extend(validation[i].constraints.iter().map(|v| number(*v)));
        row.push(number(validation[i].violation));
        row.extend(moments(&validation[i], terms.len()));
        pareto.write_record(&row)?;
    }
    let pareto = pareto
        .into_inner()
        .map_err(|e| Error::io(out.join("pareto.csv"))(e.into_error()))?;
    let mut all = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["generation".to_string()];
    header.extend(design_labels.iter().cloned());
    header.extend(display_labels.iter().cloned());
    header.extend(objective_labels.iter().cloned());
    header.extend(constraint_labels.iter().cloned());
    header.push("constraint violation".to_string());
    header.extend(moment_labels(""));
    header.push("failure".to_string());
    all.write_record(&header)?;
    for (generation, x, eval) in evaluations {
        let mut row = vec![generation.to_string()];
        row.extend(x.iter().map(|v| number(*v)));
        row.extend(in_display(x));
        row.extend(
            eval.objectives
                .iter()
                .zip(&sign)
                .map(|(v, s)| number(v * s)),
        );
        row.extend(eval.constraints.iter().map(|v| number(*v)));
        row.push(number(eval.violation));
        row.extend(moments(eval, terms.len()));
        row.push(eval.failure.clone().unwrap_or_default());
        all.write_record(&row)?;
    }
    let all = all
        .into_inner()
        .map_err(|e| Error::io(out.join("evaluations.csv"))(e.into_error()))?;
    let failures = evaluations.iter().filter(|e| e.2.failure.is_some()).count();
    let summary = json!({
        "study": {"seed": study.seed, "population": study.nsga2.population, "generations": study.nsga2.generations,
                  "sampling": {"method": study.sampling.method, "samples": study.sampling.samples, "common_random_numbers": study.sampling.common_random_numbers, "validation_samples": study.sampling.validation_samples},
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
                       "feasible_on_validation": validation.iter().filter(|e| e.violation == 0.0).count()},
    });
    let path = out.join("summary.json");
    // Each file appears whole or not at all.
    write_atomic(&out.join("pareto.csv"), &pareto)?;
    write_atomic(&out.join("evaluations.csv"), &all)?;
    write_atomic(&path, serde_json::to_string_pretty(&summary)?.as_bytes())?;
    Ok(())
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
