//! Sensitivities of a study's outputs. Variance-based: first-order and total Sobol' indices from
//! Saltelli's sampling (matrices A, B and A with column i from B, on a scrambled Sobol' sequence)
//! with Jansen's estimators, S_i = 1 − Σ(f(B) − f(A_B^i))²/(2N V) and
//! ST_i = Σ(f(A) − f(A_B^i))²/(2N V) (M. J. W. Jansen, *Analysis of variance designs for model output*,
//! Comput. Phys. Commun. 117:35–43, 1999; A. Saltelli et al., *Variance based sensitivity analysis of
//! model output*, Comput. Phys. Commun. 181:259–270, 2010), with percentile bootstrap intervals.
//! Regression: the seed paper's linear-regression step (ζ0, ζ1, ν_i) as coefficients in the
//! inputs' own units with the intercept, standardized regression coefficients (SRC) and their
//! rank-based form (SRRC), with R²,
//! for every objective and constraint output over the design variables (uniform in their bounds) and
//! the uncertain parameters (their distributions; a tolerance enters as its deviation from the design
//! value), on a Latin hypercube sample. With independent inputs and a linear response, SRC² are the
//! first-order Sobol' indices and sum to R² (Saltelli et al. 2008, *Global Sensitivity Analysis: The
//! Primer*, §1.2); SRC means little when R² is low, SRRC then still ranks monotone effects.

use nalgebra::{DMatrix, DVector};

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::Error;
use crate::problem::Problem;
use crate::sampling::{Method, unit_points};
use crate::study::{FmuStudy, Study};

/// An index with its bootstrap interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The estimate from all samples.
    pub value: f64,
    /// Lower end of the 95 % percentile bootstrap interval.
    pub low: f64,
    /// Upper end.
    pub high: f64,
}

/// First-order and total Sobol' indices per input.
#[derive(Debug, Clone, PartialEq)]
pub struct SobolIndices {
    /// First-order S_i.
    pub first: Vec<Estimate>,
    /// Total ST_i.
    pub total: Vec<Estimate>,
}

/// Saltelli's design for `k` inputs and base size `n`: rows of A (the first k coordinates of a
/// scrambled Sobol' point in 2k dimensions) and B (the last k), from the stream (`seed`, `stream`).
pub fn saltelli(n: usize, k: usize, seed: u64, stream: u64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let points = unit_points(Method::Sobol, n, 2 * k, seed, stream);
    let a = points.iter().map(|p| p[..k].to_vec()).collect();
    let b = points.iter().map(|p| p[k..].to_vec()).collect();
    (a, b)
}

/// A with column `i` taken from B.
pub fn mixed(a: &[Vec<f64>], b: &[Vec<f64>], i: usize) -> Vec<Vec<f64>> {
    a.iter()
        .zip(b)
        .map(|(ra, rb)| {
            let mut r = ra.clone();
            r[i] = rb[i];
            r
        })
        .collect()
}

/// Jansen's indices from f(A), f(B) and f(A_B^i) for each input i, with `resamples` bootstrap
/// resamples of the N rows (seeded) for 95 % percentile intervals.
pub fn sobol_indices(
    fa: &[f64],
    fb: &[f64],
    fab: &[Vec<f64>],
    resamples: usize,
    seed: u64,
) -> SobolIndices {
    let estimate = |rows: &[usize]| -> (Vec<f64>, Vec<f64>) {
        let n = rows.len() as f64;
        let all: Vec<f64> = rows.iter().flat_map(|&j| [fa[j], fb[j]]).collect();
        let mean = all.iter().sum::<f64>() / all.len() as f64;
        let var = all.iter().map(|y| (y - mean).powi(2)).sum::<f64>() / (all.len() as f64 - 1.0);
        let first = fab
            .iter()
            .map(|f| {
                let d: f64 = rows.iter().map(|&j| (fb[j] - f[j]).powi(2)).sum();
                if var > 0.0 {
                    1.0 - d / (2.0 * n * var)
                } else {
                    0.0
                }
            })
            .collect();
        let total = fab
            .iter()
            .map(|f| {
                let d: f64 = rows.iter().map(|&j| (fa[j] - f[j]).powi(2)).sum();
                if var > 0.0 { d / (2.0 * n * var) } else { 0.0 }
            })
            .collect();
        (first, total)
    };
    let n = fa.len();
    let every: Vec<usize> = (0..n).collect();
    let (first, total) = estimate(&every);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed ^ 0xb007_57a9);
    let mut boot: Vec<(Vec<f64>, Vec<f64>)> = Vec::with_capacity(resamples);
    for _ in 0..resamples {
        let rows: Vec<usize> = (0..n)
            .map(|_| ((rng.random::<f64>() * n as f64) as usize).min(n - 1))
            .collect();
        boot.push(estimate(&rows));
    }
    let interval = |values: Vec<f64>, value: f64| {
        let mut v = values;
        v.sort_by(f64::total_cmp);
        let at = |q: f64| {
            v.get(((q * (v.len() as f64 - 1.0)).round() as usize).min(v.len().saturating_sub(1)))
                .copied()
                .unwrap_or(value)
        };
        Estimate {
            value,
            low: at(0.025),
            high: at(0.975),
        }
    };
    let pick = |which: usize, i: usize| -> Vec<f64> {
        boot.iter()
            .map(|(f, t)| if which == 0 { f[i] } else { t[i] })
            .collect()
    };
    SobolIndices {
        first: (0..fab.len())
            .map(|i| interval(pick(0, i), first[i]))
            .collect(),
        total: (0..fab.len())
            .map(|i| interval(pick(1, i), total[i]))
            .collect(),
    }
}

/// The sensitivities of one output.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputSensitivity {
    /// The term's label.
    pub label: String,
    /// Regression coefficients in the inputs' own (SI) units: output per unit of each input.
    pub coefficients: Vec<f64>,
    /// The regression's intercept, in the output's units.
    pub intercept: f64,
    /// SRC per input.
    pub src: Vec<f64>,
    /// R² of the linear fit.
    pub r2: f64,
    /// SRRC per input.
    pub srrc: Vec<f64>,
    /// R² of the rank fit.
    pub rank_r2: f64,
    /// Sobol' indices (when asked for).
    pub sobol: Option<SobolIndices>,
}

/// The analysis of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    /// Input names: the design variables, the uncertain parameters, then the noise factors.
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

/// The least-squares fit y = c + Σ b_j x_j in the inputs' own units: (b, c). With SRC β_j,
/// b_j = β_j s_y/s_j and c = ȳ − Σ b_j x̄_j.
pub fn coefficients(x: &[Vec<f64>], y: &[f64], src: &[f64]) -> (Vec<f64>, f64) {
    let n = y.len() as f64;
    let stats = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / n;
        let s = (v.iter().map(|a| (a - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        (m, s)
    };
    let (my, sy) = stats(y);
    let mut intercept = my;
    let b = src
        .iter()
        .enumerate()
        .map(|(j, beta)| {
            let (m, s) = stats(&x.iter().map(|r| r[j]).collect::<Vec<_>>());
            let b = if s > 0.0 { beta * sy / s } else { 0.0 };
            intercept -= b * m;
            b
        })
        .collect();
    (b, intercept)
}

/// The design values at unit point `p`: each variable uniform within its bounds.
fn scale(bounds: &[(f64, f64)], p: &[f64]) -> Vec<f64> {
    bounds
        .iter()
        .zip(p)
        .map(|((lo, hi), v)| lo + v * (hi - lo))
        .collect()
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
/// regress every output on them; with `sobol` > 0, also Saltelli's design of base size `sobol`
/// (N (k + 2) samples for k inputs) for the Sobol' indices, with 200 bootstrap resamples.
pub fn analyse(
    study: &Study,
    problem: &FmuStudy,
    samples: usize,
    sobol: usize,
) -> Result<Sensitivity, Error> {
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
    let designs: Vec<Vec<f64>> = points.iter().map(|p| scale(&bounds, p)).collect();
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
    // The noise factors come last, as in the sample points: their share is the test's.
    let noise = study.uncertain.len();
    inputs.extend(
        study
            .uncertain
            .iter()
            .chain(&study.noise)
            .zip(&tolerance_of)
            .enumerate()
            .map(|(k, (un, t))| match (k >= noise, t.is_some()) {
                (true, _) => format!("{} (noise)", un.name),
                (false, true) => format!("{} (tolerance)", un.name),
                (false, false) => un.name.clone(),
            }),
    );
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
    let variance = if sobol > 0 {
        Some(sobol_runs(study, problem, sobol, &bounds)?)
    } else {
        None
    };
    let outputs = terms
        .iter()
        .enumerate()
        .map(|(k, (label, _))| {
            let fail = |e: String| Error::Settings(format!("{label}: {e}"));
            let (src, r2) = src(&rows, &outputs[k]).map_err(fail)?;
            let (srrc, rank_r2) = self::src(&rank_rows, &ranks(&outputs[k])).map_err(fail)?;
            let (coefficients, intercept) = coefficients(&rows, &outputs[k], &src);
            Ok(OutputSensitivity {
                label: label.clone(),
                coefficients,
                intercept,
                src,
                r2,
                srrc,
                rank_r2,
                sobol: variance.as_ref().map(|v| v[k].clone()),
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

/// Saltelli's design of base size `n` over the study's inputs (design variables uniform in their
/// bounds, uncertain parameters through their distributions), run through `problem`: the Sobol'
/// indices of every output. A row whose run failed in any of the k + 2 matrices is left out of all.
fn sobol_runs(
    study: &Study,
    problem: &FmuStudy,
    n: usize,
    bounds: &[(f64, f64)],
) -> Result<Vec<SobolIndices>, Error> {
    let d = bounds.len();
    let k = d + problem.uncertain_designs().len();
    let (a, b) = saltelli(n, k, study.seed, 0x50b0_1a11);
    let mut matrices = vec![a.clone(), b.clone()];
    matrices.extend((0..k).map(|i| mixed(&a, &b, i)));
    let designs: Vec<Vec<Vec<f64>>> = matrices
        .iter()
        .map(|m| m.iter().map(|p| scale(bounds, p)).collect())
        .collect();
    let cases = problem.case_count();
    let runs: Vec<(&[f64], &[f64], usize)> = (0..matrices.len())
        .flat_map(|m| (0..n).flat_map(move |j| (0..cases).map(move |c| (m, j, c))))
        .map(|(m, j, c)| (designs[m][j].as_slice(), &matrices[m][j][d..], c))
        .collect();
    let results = problem.run_all(&runs, &|r| {
        (
            format!(
                "Sobol' sample {} of matrix {}",
                (r / cases) % n,
                r / (cases * n)
            ),
            format!("load case {}", r % cases),
        )
    })?;
    let terms = problem.terms().len();
    // values[m][j][t]
    let mut values = vec![vec![vec![f64::NAN; terms]; n]; matrices.len()];
    for (r, result) in results.iter().enumerate() {
        let (m, j) = (r / (cases * n), (r / cases) % n);
        if let Ok(v) = result {
            for (t, x) in v {
                values[m][j][*t] = *x;
            }
        }
    }
    let good: Vec<usize> = (0..n)
        .filter(|&j| values.iter().all(|m| m[j].iter().all(|v| v.is_finite())))
        .collect();
    if good.len() < 8 {
        return Err(Error::Settings(format!(
            "only {} of {n} Sobol' rows ran without a failure: too few for the indices",
            good.len()
        )));
    }
    Ok((0..terms)
        .map(|t| {
            let column = |m: usize| good.iter().map(|&j| values[m][j][t]).collect::<Vec<f64>>();
            let fab: Vec<Vec<f64>> = (0..k).map(|i| column(2 + i)).collect();
            sobol_indices(&column(0), &column(1), &fab, 200, study.seed)
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ishigami: f = sin x1 + 7 sin² x2 + 0.1 x3⁴ sin x1 on (−π, π)³ (Saltelli et al. 2008, §4.6),
    /// S1 = (0.3139, 0.4424, 0), ST = (0.5576, 0.4424, 0.2437).
    #[test]
    fn sobol_indices_of_the_ishigami_function() {
        let n = 1 << 14;
        let (a, b) = saltelli(n, 3, 7, 1);
        let pi = std::f64::consts::PI;
        let f = |p: &Vec<f64>| {
            let x: Vec<f64> = p.iter().map(|u| -pi + 2.0 * pi * u).collect();
            x[0].sin() + 7.0 * x[1].sin().powi(2) + 0.1 * x[2].powi(4) * x[0].sin()
        };
        let eval = |m: &[Vec<f64>]| m.iter().map(f).collect::<Vec<f64>>();
        let fab: Vec<Vec<f64>> = (0..3).map(|i| eval(&mixed(&a, &b, i))).collect();
        let s = sobol_indices(&eval(&a), &eval(&b), &fab, 100, 7);
        for (i, (s1, st)) in [(0.3139, 0.5576), (0.4424, 0.4424), (0.0, 0.2437)]
            .into_iter()
            .enumerate()
        {
            assert!(
                (s.first[i].value - s1).abs() < 0.02,
                "S1[{i}] {:?}",
                s.first[i]
            );
            assert!(
                (s.total[i].value - st).abs() < 0.02,
                "ST[{i}] {:?}",
                s.total[i]
            );
            // The analytic value lies within the bootstrap interval, or near it.
            assert!(s.first[i].low - 0.01 <= s1 && s1 <= s.first[i].high + 0.01);
            assert!(s.total[i].low - 0.01 <= st && st <= s.total[i].high + 0.01);
        }
    }

    #[test]
    fn on_a_linear_model_the_first_order_indices_are_the_squared_src() {
        let n = 1 << 13;
        let (a, b) = saltelli(n, 3, 3, 2);
        let f = |p: &Vec<f64>| 2.0 * p[0] + p[1] + 0.5 * p[2];
        let eval = |m: &[Vec<f64>]| m.iter().map(f).collect::<Vec<f64>>();
        let fab: Vec<Vec<f64>> = (0..3).map(|i| eval(&mixed(&a, &b, i))).collect();
        let s = sobol_indices(&eval(&a), &eval(&b), &fab, 50, 3);
        let (src, _) = src(&a, &eval(&a)).unwrap_or_default();
        for (i, beta) in src.iter().enumerate() {
            assert!(
                (s.first[i].value - beta.powi(2)).abs() < 0.01,
                "{i}: {:?} vs {}",
                s.first[i],
                beta.powi(2)
            );
            // Additive: total = first-order.
            assert!((s.total[i].value - s.first[i].value).abs() < 0.01);
        }
        // The coefficients in the inputs' units recover the model, with its intercept.
        let ya = eval(&a);
        let (c, intercept) = coefficients(&a, &ya, &src);
        for (got, want) in c.iter().zip([2.0, 1.0, 0.5]) {
            assert!((got - want).abs() < 1e-9, "{c:?}");
        }
        assert!(intercept.abs() < 1e-9);
    }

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
