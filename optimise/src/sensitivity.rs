//! Regression sensitivities of a study's outputs — the seed paper's linear-regression step (ζ0, ζ1,
//! ν_i) — as standardized regression coefficients (SRC) and their rank-based form (SRRC), with R²,
//! for every objective and constraint output over the design variables (uniform in their bounds) and
//! the uncertain parameters (their distributions; a tolerance enters as its deviation from the design
//! value), on a Latin hypercube sample. With independent inputs and a linear response, SRC² are the
//! first-order Sobol' indices and sum to R² (Saltelli et al. 2008, *Global Sensitivity Analysis: The
//! Primer*, §1.2); SRC means little when R² is low, SRRC then still ranks monotone effects.

use nalgebra::{DMatrix, DVector};

use crate::Error;
use crate::problem::Problem;
use crate::sampling::{Method, unit_points};
use crate::study::{FmuStudy, Study};

/// The sensitivities of one output.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputSensitivity {
    /// The term's label.
    pub label: String,
    /// SRC per input.
    pub src: Vec<f64>,
    /// R² of the linear fit.
    pub r2: f64,
    /// SRRC per input.
    pub srrc: Vec<f64>,
    /// R² of the rank fit.
    pub rank_r2: f64,
}

/// The analysis of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    /// Input names: the design variables, then the uncertain parameters.
    pub inputs: Vec<String>,
    /// One entry per objective and constraint.
    pub outputs: Vec<OutputSensitivity>,
    /// Samples used.
    pub used: usize,
    /// Samples left out because a run failed.
    pub failed: usize,
}

/// SRC of `y` on the columns of `x`, and R² of the linear fit.
pub fn src(x: &[Vec<f64>], y: &[f64]) -> Result<(Vec<f64>, f64), String> {
    let (n, p) = (y.len(), x.first().map_or(0, Vec::len));
    if n <= p + 1 {
        return Err(format!("{n} samples cannot fit {p} coefficients"));
    }
    let standard = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / n as f64;
        let s = (v.iter().map(|a| (a - m).powi(2)).sum::<f64>() / (n as f64 - 1.0)).sqrt();
        v.iter()
            .map(|a| if s > 0.0 { (a - m) / s } else { 0.0 })
            .collect::<Vec<f64>>()
    };
    let columns: Vec<Vec<f64>> = (0..p)
        .map(|j| standard(&x.iter().map(|r| r[j]).collect::<Vec<_>>()))
        .collect();
    let ys = standard(y);
    let design = DMatrix::from_fn(n, p, |i, j| columns[j][i]);
    let target = DVector::from_vec(ys.clone());
    let beta = design
        .clone()
        .svd(true, true)
        .solve(&target, 1e-12)
        .map_err(|e| e.to_string())?;
    let fitted = &design * &beta;
    let residual: f64 = fitted.iter().zip(&ys).map(|(f, y)| (y - f).powi(2)).sum();
    let total: f64 = ys.iter().map(|y| y * y).sum();
    Ok((
        beta.iter().copied().collect(),
        if total > 0.0 {
            1.0 - residual / total
        } else {
            0.0
        },
    ))
}

/// Ranks (1-based, ties averaged).
pub fn ranks(v: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..v.len()).collect();
    order.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    let mut r = vec![0.0; v.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && v[order[j + 1]] == v[order[i]] {
            j += 1;
        }
        for k in i..=j {
            r[order[k]] = (i + j) as f64 / 2.0 + 1.0;
        }
        i = j + 1;
    }
    r
}

/// Run `samples` Latin-hypercube samples of `study`'s inputs through `problem` (compiled from it) and
/// regress every output on them.
pub fn analyse(study: &Study, problem: &FmuStudy, samples: usize) -> Result<Sensitivity, Error> {
    let bounds = problem.bounds().to_vec();
    let tolerance_of = problem.uncertain_designs();
    let (d, u) = (bounds.len(), tolerance_of.len());
    let points = unit_points(
        Method::LatinHypercube,
        samples,
        d + u,
        study.seed,
        0x5e75_1715,
    );
    let designs: Vec<Vec<f64>> = points
        .iter()
        .map(|p| {
            bounds
                .iter()
                .zip(p)
                .map(|((lo, hi), v)| lo + v * (hi - lo))
                .collect()
        })
        .collect();
    let cases = problem.case_count();
    let runs: Vec<(&[f64], &[f64], usize)> = (0..samples)
        .flat_map(|i| (0..cases).map(move |c| (i, c)))
        .map(|(i, c)| (designs[i].as_slice(), &points[i][d..], c))
        .collect();
    let results = problem.run_all(&runs, &|k| {
        (
            format!("sample {}", k / cases),
            format!("load case {}", k % cases),
        )
    })?;
    let terms = problem.terms();
    let mut inputs: Vec<String> = problem.labels().0.clone();
    inputs.extend(study.uncertain.iter().zip(&tolerance_of).map(|(un, t)| {
        if t.is_some() {
            format!("{} (tolerance)", un.name)
        } else {
            un.name.clone()
        }
    }));
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut outputs: Vec<Vec<f64>> = vec![Vec::new(); terms.len()];
    let mut failed = 0;
    for i in 0..samples {
        let mut values = vec![f64::NAN; terms.len()];
        let mut ok = true;
        for c in 0..cases {
            match &results[i * cases + c] {
                Ok(v) => v.iter().for_each(|(k, x)| values[*k] = *x),
                Err(_) => ok = false,
            }
        }
        if !ok || values.iter().any(|v| !v.is_finite()) {
            failed += 1;
            continue;
        }
        let realised = problem
            .study()
            .uncertain_values(&designs[i], &points[i][d..]);
        let mut row = designs[i].clone();
        row.extend(
            realised
                .iter()
                .zip(&tolerance_of)
                .map(|((_, v), t)| t.map_or(*v, |j| v - designs[i][j])),
        );
        rows.push(row);
        for (k, v) in values.iter().enumerate() {
            outputs[k].push(*v);
        }
    }
    let rank_rows: Vec<Vec<f64>> = {
        let cols: Vec<Vec<f64>> = (0..inputs.len())
            .map(|j| ranks(&rows.iter().map(|r| r[j]).collect::<Vec<_>>()))
            .collect();
        (0..rows.len())
            .map(|i| cols.iter().map(|c| c[i]).collect())
            .collect()
    };
    let outputs = terms
        .iter()
        .enumerate()
        .map(|(k, (label, _))| {
            let fail = |e: String| Error::Settings(format!("{label}: {e}"));
            let (src, r2) = src(&rows, &outputs[k]).map_err(fail)?;
            let (srrc, rank_r2) = self::src(&rank_rows, &ranks(&outputs[k])).map_err(fail)?;
            Ok(OutputSensitivity {
                label: label.clone(),
                src,
                r2,
                srrc,
                rank_r2,
            })
        })
        .collect::<Result<_, Error>>()?;
    Ok(Sensitivity {
        inputs,
        outputs,
        used: rows.len(),
        failed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn src_of_a_known_linear_model() {
        // y = 2 x1 + x2 + 0.5 x3, x_i ~ U(0, 1): SRC = (2, 1, 0.5)/√5.25 = (0.873, 0.436, 0.218), R² = 1.
        let pts = unit_points(Method::LatinHypercube, 512, 3, 3, 0);
        let y: Vec<f64> = pts.iter().map(|p| 2.0 * p[0] + p[1] + 0.5 * p[2]).collect();
        let (c, r2) = src(&pts, &y).unwrap_or_default();
        let want = [0.873, 0.436, 0.218];
        for (a, b) in c.iter().zip(want) {
            assert!((a - b).abs() < 0.02, "{c:?}");
        }
        assert!((r2 - 1.0).abs() < 1e-9);
        assert_eq!(ranks(&[3.0, 1.0, 2.0, 2.0]), vec![4.0, 1.0, 2.5, 2.5]);
    }
}
