//! Bounded nonlinear least squares and the uncertainty of its estimate: the fit behind
//! `kingpin calibrate`, knowing nothing of the model whose residuals it minimises.
//!
//! The fit is Levenberg–Marquardt with Marquardt's diagonal scaling (Marquardt 1963; Nielsen's
//! damping update, Madsen, Nielsen & Tingleff 2004, §3.2), each trial point projected onto the
//! bounds. Jacobians are central differences of the caller's residuals, a step of
//! [`Settings::difference`] × the parameter's range, one-sided where a bound is nearer than that.
//! The caller evaluates a batch of parameter points at once (a Jacobian is `2 n` independent runs),
//! in parallel or not as it likes; the fit's arithmetic is sequential, so its result does not depend
//! on how the batch was spread.
//!
//! [`uncertainty`] is the linearised covariance at the optimum (Seber & Wild 1989, §2.1):
//! `(JᵀJ)⁻¹` when the residuals are whitened by a stated noise sd, `s² (JᵀJ)⁻¹` with
//! `s² = Σr² / (m − n)` otherwise, computed by the SVD of the Jacobian with unit-norm columns so
//! that its singular values show how well each direction of the parameters is determined.

use nalgebra::{DMatrix, DVector};

/// How far the fit goes.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// Jacobian evaluations at most.
    pub iterations: usize,
    /// Stop when an accepted step lowers the cost by less than this fraction of it.
    pub cost_tolerance: f64,
    /// Stop when a step moves every parameter by less than this fraction of its range.
    pub step_tolerance: f64,
    /// Finite-difference step, as a fraction of each parameter's range.
    pub difference: f64,
}

impl Default for Settings {
    fn default() -> Settings {
        Settings {
            iterations: 40,
            cost_tolerance: 1e-9,
            step_tolerance: 1e-7,
            difference: 1e-4,
        }
    }
}

/// Why the fit stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stop {
    /// The last accepted step lowered the cost by less than [`Settings::cost_tolerance`].
    Cost,
    /// The last step moved the parameters by less than [`Settings::step_tolerance`].
    Step,
    /// No step within the damping's range lowered the cost: a minimum at the residuals' precision.
    NoDescent,
    /// [`Settings::iterations`] ran out first.
    Iterations,
}

impl Stop {
    /// Whether the fit reached a minimum (every reason but running out of iterations).
    pub fn converged(self) -> bool {
        self != Stop::Iterations
    }
}

/// The residuals of a model against its data.
pub trait Residuals {
    /// The caller's error (a failed run).
    type Error;
    /// The residual vector at each point of `points`, in order; every vector has the same length.
    fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, Self::Error>;
}

/// A fit's failure: the caller's residuals failed, or the problem is malformed.
#[derive(Debug)]
pub enum FitError<E> {
    /// [`Residuals::evaluate`] failed.
    Residuals(E),
    /// Bounds, start or residual lengths that no fit can use; the text says which.
    Problem(String),
}

/// A fit's result.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The estimate.
    pub estimate: Vec<f64>,
    /// The residuals at the estimate.
    pub residuals: Vec<f64>,
    /// ∂r/∂θ at the estimate (rows: residuals, columns: parameters).
    pub jacobian: DMatrix<f64>,
    /// Σr² at the start and at the estimate.
    pub cost: (f64, f64),
    /// Jacobians evaluated.
    pub iterations: usize,
    /// Residual evaluations (runs of the model), Jacobians included.
    pub evaluations: usize,
    /// Why it stopped.
    pub stop: Stop,
    /// Per parameter: whether the estimate sits on a bound (where the linearised interval does not
    /// hold).
    pub at_bound: Vec<bool>,
}

fn sum_squares(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Checks of a problem before any run: finite, ordered bounds and a start inside them.
fn check(start: &[f64], lower: &[f64], upper: &[f64]) -> Result<(), String> {
    if start.len() != lower.len() || start.len() != upper.len() || start.is_empty() {
        return Err(format!(
            "{} start values, {} lower and {} upper bounds: give one of each per parameter, at least one parameter",
            start.len(),
            lower.len(),
            upper.len()
        ));
    }
    for (j, ((&x, &lo), &hi)) in start.iter().zip(lower).zip(upper).enumerate() {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(format!(
                "parameter {j}: bounds [{lo}, {hi}] are not finite with lower < upper"
            ));
        }
        if !(lo..=hi).contains(&x) {
            return Err(format!(
                "parameter {j}: start {x} is outside its bounds [{lo}, {hi}]"
            ));
        }
    }
    Ok(())
}

/// The central-difference points for the Jacobian at `x`: for each parameter a pair (below,
/// above), kept within the bounds, and the distance between them.
fn difference_points(
    x: &[f64],
    lower: &[f64],
    upper: &[f64],
    fraction: f64,
) -> (Vec<Vec<f64>>, Vec<f64>) {
    let mut points = Vec::with_capacity(2 * x.len());
    let mut spans = Vec::with_capacity(x.len());
    for j in 0..x.len() {
        let h = fraction * (upper[j] - lower[j]);
        let below = (x[j] - h).max(lower[j]);
        let above = (x[j] + h).min(upper[j]);
        let (mut a, mut b) = (x.to_vec(), x.to_vec());
        a[j] = below;
        b[j] = above;
        points.push(a);
        points.push(b);
        spans.push(above - below);
    }
    (points, spans)
}

/// The Jacobian at `x` by central differences.
fn jacobian<R: Residuals>(
    model: &R,
    x: &[f64],
    m: usize,
    lower: &[f64],
    upper: &[f64],
    fraction: f64,
) -> Result<DMatrix<f64>, FitError<R::Error>> {
    let (points, spans) = difference_points(x, lower, upper, fraction);
    let values = model.evaluate(&points).map_err(FitError::Residuals)?;
    if values.iter().any(|v| v.len() != m) {
        return Err(FitError::Problem(
            "the residuals changed length between runs".into(),
        ));
    }
    Ok(DMatrix::from_fn(m, x.len(), |i, j| {
        (values[2 * j + 1][i] - values[2 * j][i]) / spans[j]
    }))
}

/// Minimise Σr(θ)² over `lower ≤ θ ≤ upper` from `start`.
pub fn fit<R: Residuals>(
    model: &R,
    start: &[f64],
    lower: &[f64],
    upper: &[f64],
    settings: &Settings,
) -> Result<Fit, FitError<R::Error>> {
    check(start, lower, upper).map_err(FitError::Problem)?;
    let n = start.len();
    let range: Vec<f64> = lower.iter().zip(upper).map(|(lo, hi)| hi - lo).collect();
    let one = |x: &[f64]| -> Result<Vec<f64>, FitError<R::Error>> {
        let mut v = model.evaluate(&[x.to_vec()]).map_err(FitError::Residuals)?;
        v.pop()
            .ok_or_else(|| FitError::Problem("no residuals returned".into()))
    };
    let mut x = start.to_vec();
    let mut r = one(&x)?;
    let m = r.len();
    if m < n {
        return Err(FitError::Problem(format!(
            "{m} residuals for {n} parameters: a fit needs at least as many residuals as parameters"
        )));
    }
    let first_cost = sum_squares(&r);
    let mut cost = first_cost;
    let mut evaluations = 1;
    let mut iterations = 0;
    let mut lambda = 1e-3;
    let mut stop = Stop::Iterations;
    let mut jac = DMatrix::zeros(m, n);
    // Whether `jac` is the Jacobian at `x` (no step accepted since it was evaluated).
    let mut current = false;
    while iterations < settings.iterations {
        jac = jacobian(model, &x, m, lower, upper, settings.difference)?;
        current = true;
        iterations += 1;
        evaluations += 2 * n;
        // In the range-scaled coordinates u = (θ − lower) / range the problem is well scaled
        // whatever the parameters' units.
        let scaled = DMatrix::from_fn(m, n, |i, j| jac[(i, j)] * range[j]);
        let jtj = scaled.transpose() * &scaled;
        let gradient = scaled.transpose() * DVector::from_column_slice(&r);
        let floor = jtj.diagonal().max() * 1e-12 + f64::MIN_POSITIVE;
        let mut accepted = false;
        // Nielsen's rule: shrink the damping after a good step, grow it geometrically after a bad one.
        let mut growth = 2.0;
        while lambda < 1e12 {
            let mut a = jtj.clone();
            for j in 0..n {
                a[(j, j)] += lambda * jtj[(j, j)].max(floor);
            }
            let Some(step) = a.cholesky().map(|c| c.solve(&(-&gradient))) else {
                lambda *= growth;
                growth *= 2.0;
                continue;
            };
            let trial: Vec<f64> = (0..n)
                .map(|j| (x[j] + step[j] * range[j]).clamp(lower[j], upper[j]))
                .collect();
            let moved = (0..n)
                .map(|j| (trial[j] - x[j]).abs() / range[j])
                .fold(0.0, f64::max);
            let rt = one(&trial)?;
            evaluations += 1;
            if rt.len() != m {
                return Err(FitError::Problem(
                    "the residuals changed length between runs".into(),
                ));
            }
            let trial_cost = sum_squares(&rt);
            if trial_cost < cost {
                let gain = (cost - trial_cost) / cost.max(f64::MIN_POSITIVE);
                x = trial;
                current = false;
                r = rt;
                cost = trial_cost;
                lambda = (lambda / 3.0).max(1e-12);
                accepted = true;
                if gain < settings.cost_tolerance {
                    stop = Stop::Cost;
                } else if moved < settings.step_tolerance {
                    stop = Stop::Step;
                }
                break;
            }
            if moved < settings.step_tolerance {
                stop = Stop::Step;
                break;
            }
            lambda *= growth;
            growth *= 2.0;
        }
        if !accepted && stop == Stop::Iterations {
            stop = Stop::NoDescent;
        }
        if stop != Stop::Iterations {
            break;
        }
    }
    if !current {
        // The Jacobian at the estimate itself, for its uncertainty.
        jac = jacobian(model, &x, m, lower, upper, settings.difference)?;
        evaluations += 2 * n;
    }
    let at_bound = (0..n)
        .map(|j| {
            let margin = settings.difference * range[j];
            x[j] - lower[j] < margin || upper[j] - x[j] < margin
        })
        .collect();
    Ok(Fit {
        estimate: x,
        residuals: r,
        jacobian: jac,
        cost: (first_cost, cost),
        iterations,
        evaluations,
        stop,
        at_bound,
    })
}

/// How sure an estimate is, to first order.
#[derive(Debug, Clone)]
pub struct Uncertainty {
    /// Covariance of the estimate.
    pub covariance: DMatrix<f64>,
    /// √ of its diagonal.
    pub standard_errors: Vec<f64>,
    /// The correlation matrix.
    pub correlation: DMatrix<f64>,
    /// Singular values of the Jacobian with unit-norm columns, largest first: 1 each for
    /// orthogonal sensitivities, near 0 for a direction the data do not determine.
    pub singular_values: Vec<f64>,
    /// The singular vector of the smallest singular value, in the same scaling: the combination
    /// of parameters the data determine worst.
    pub weakest: Vec<f64>,
    /// Singular values above `1e-8` × the largest.
    pub rank: usize,
    /// The residual variance used: 1 when the residuals are whitened by a known noise, else
    /// `Σr² / (m − n)`.
    pub residual_variance: f64,
    /// `Σr² / (m − n)` whatever the scale: near 1 when a stated noise is right.
    pub reduced_chi_square: f64,
    /// Degrees of freedom, `m − n`.
    pub dof: usize,
}

/// The linearised uncertainty of a fit at its estimate. `known_noise`: the residuals are divided
/// by the data's noise sd (so their variance is 1); otherwise it is estimated from them.
pub fn uncertainty(jacobian: &DMatrix<f64>, residuals: &[f64], known_noise: bool) -> Uncertainty {
    let (m, n) = jacobian.shape();
    let dof = m.saturating_sub(n);
    let chi = sum_squares(residuals) / dof.max(1) as f64;
    let variance = if known_noise { 1.0 } else { chi };
    let norms: Vec<f64> = (0..n).map(|j| jacobian.column(j).norm()).collect();
    let unit = DMatrix::from_fn(m, n, |i, j| {
        if norms[j] > 0.0 {
            jacobian[(i, j)] / norms[j]
        } else {
            0.0
        }
    });
    let svd = unit.svd(false, true);
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let singular: Vec<f64> = order.iter().map(|&k| svd.singular_values[k]).collect();
    let largest = singular.first().copied().unwrap_or(0.0);
    let rank = singular.iter().filter(|&&s| s > 1e-8 * largest).count();
    let (weakest, covariance) = match &svd.v_t {
        Some(vt) => {
            let weakest = order
                .last()
                .map_or_else(Vec::new, |&k| vt.row(k).iter().copied().collect());
            // (JᵀJ)⁻¹ = N⁻¹ V Σ⁻² Vᵀ N⁻¹ with N the column norms; a direction below the rank
            // cut-off has no finite variance.
            let mut c = DMatrix::<f64>::zeros(n, n);
            for (k, &s) in svd.singular_values.iter().enumerate() {
                let inverse = if s > 1e-8 * largest {
                    1.0 / (s * s)
                } else {
                    f64::INFINITY
                };
                let v = vt.row(k);
                for a in 0..n {
                    for b in 0..n {
                        let term = v[a] * v[b];
                        if term != 0.0 {
                            c[(a, b)] += inverse * term;
                        }
                    }
                }
            }
            let covariance =
                DMatrix::from_fn(n, n, |a, b| variance * c[(a, b)] / (norms[a] * norms[b]));
            (weakest, covariance)
        }
        None => (Vec::new(), DMatrix::from_element(n, n, f64::INFINITY)),
    };
    let standard_errors: Vec<f64> = (0..n).map(|j| covariance[(j, j)].sqrt()).collect();
    let correlation = DMatrix::from_fn(n, n, |a, b| {
        if a == b {
            1.0
        } else {
            covariance[(a, b)] / (standard_errors[a] * standard_errors[b])
        }
    });
    Uncertainty {
        covariance,
        standard_errors,
        correlation,
        singular_values: singular,
        weakest,
        rank,
        residual_variance: variance,
        reduced_chi_square: chi,
        dof,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// y = a·exp(−b·t) + c sampled at 40 points: the residuals of a fit to `data`.
    struct Decay {
        t: Vec<f64>,
        data: Vec<f64>,
        sd: f64,
    }

    impl Residuals for Decay {
        type Error = ();
        fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, ()> {
            Ok(points
                .iter()
                .map(|p| {
                    self.t
                        .iter()
                        .zip(&self.data)
                        .map(|(t, y)| (p[0] * (-p[1] * t).exp() + p[2] - y) / self.sd)
                        .collect()
                })
                .collect())
        }
    }

    fn decay(noise: f64, seed: u64) -> Decay {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        let t: Vec<f64> = (0..40).map(|k| k as f64 * 0.1).collect();
        let data = t
            .iter()
            .map(|t| {
                let z: f64 = rng.sample(rand_distr::StandardNormal);
                2.0 * (-1.3 * t).exp() + 0.5 + noise * z
            })
            .collect();
        Decay {
            t,
            data,
            sd: if noise > 0.0 { noise } else { 1.0 },
        }
    }

    #[test]
    fn noise_free_data_are_fitted_to_their_parameters() {
        let model = decay(0.0, 1);
        let f = fit(
            &model,
            &[1.0, 0.5, 0.0],
            &[0.1, 0.1, -1.0],
            &[5.0, 5.0, 1.0],
            &Settings::default(),
        )
        .unwrap_or_else(|_| panic!("fit"));
        for (got, want) in f.estimate.iter().zip([2.0, 1.3, 0.5]) {
            assert!((got - want).abs() < 1e-7, "{:?}", f.estimate);
        }
        assert!(f.stop.converged(), "{:?}", f.stop);
    }

    #[test]
    fn a_bound_holds_and_is_reported() {
        let model = decay(0.0, 1);
        let f = fit(
            &model,
            &[1.0, 0.5, 0.0],
            &[0.1, 0.1, -1.0],
            &[5.0, 1.0, 1.0],
            &Settings::default(),
        )
        .unwrap_or_else(|_| panic!("fit"));
        assert_eq!(f.estimate[1], 1.0);
        assert_eq!(f.at_bound, vec![false, true, false]);
    }

    #[test]
    fn a_linear_model_s_covariance_is_the_textbook_one() {
        // y = p0 + p1 t with unit noise: cov = (XᵀX)⁻¹ exactly, whatever the data.
        struct Line(Vec<f64>);
        impl Residuals for Line {
            type Error = ();
            fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, ()> {
                Ok(points
                    .iter()
                    .map(|p| {
                        self.0
                            .iter()
                            .enumerate()
                            .map(|(k, y)| p[0] + p[1] * k as f64 - y)
                            .collect()
                    })
                    .collect())
            }
        }
        let line = Line(vec![0.3, 1.1, 1.9, 3.2, 3.9]);
        let f = fit(
            &line,
            &[0.0, 0.0],
            &[-10.0, -10.0],
            &[10.0, 10.0],
            &Settings::default(),
        )
        .unwrap_or_else(|_| panic!("fit"));
        // Normal equations by hand: n = 5, Σt = 10, Σt² = 30, det = 50.
        let u = uncertainty(&f.jacobian, &f.residuals, true);
        let want = [[30.0 / 50.0, -10.0 / 50.0], [-10.0 / 50.0, 5.0 / 50.0]];
        for (a, row) in want.iter().enumerate() {
            for (b, w) in row.iter().enumerate() {
                assert!((u.covariance[(a, b)] - w).abs() < 1e-9);
            }
        }
        // Least-squares slope and intercept of the data.
        let (sy, sty) = (10.4, 0.0 * 0.3 + 1.1 + 2.0 * 1.9 + 3.0 * 3.2 + 4.0 * 3.9);
        let slope = (5.0 * sty - 10.0 * sy) / 50.0;
        assert!((f.estimate[1] - slope).abs() < 1e-9);
        assert!((u.correlation[(0, 1)] + 10.0 / (30.0f64 * 5.0).sqrt()).abs() < 1e-9);
        assert_eq!(u.rank, 2);
        assert_eq!(u.dof, 3);
    }

    #[test]
    fn intervals_cover_the_truth_as_often_as_they_claim() {
        // 200 noisy data sets: the true decay rate within ±1.96 se in about 95 % of them
        // (binomial sd 1.5 %, so 90 % is four of them below), and the estimates' spread matches
        // the reported se.
        let mut hits = 0;
        let mut estimates = Vec::new();
        let mut ses = Vec::new();
        for seed in 0..200 {
            let model = decay(0.02, seed);
            let f = fit(
                &model,
                &[1.0, 0.5, 0.0],
                &[0.1, 0.1, -1.0],
                &[5.0, 5.0, 1.0],
                &Settings::default(),
            )
            .unwrap_or_else(|_| panic!("fit"));
            let u = uncertainty(&f.jacobian, &f.residuals, true);
            if (f.estimate[1] - 1.3).abs() < 1.96 * u.standard_errors[1] {
                hits += 1;
            }
            estimates.push(f.estimate[1]);
            ses.push(u.standard_errors[1]);
        }
        assert!(hits >= 180, "{hits} of 200");
        let mean = estimates.iter().sum::<f64>() / 200.0;
        let sd = (estimates.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / 199.0).sqrt();
        let se = ses.iter().sum::<f64>() / 200.0;
        assert!((sd / se - 1.0).abs() < 0.15, "spread {sd}, se {se}");
    }

    #[test]
    fn a_parameter_the_data_cannot_see_lowers_the_rank() {
        // y = (p0 + p1)·t: only the sum is determined.
        struct Sum;
        impl Residuals for Sum {
            type Error = ();
            fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, ()> {
                Ok(points
                    .iter()
                    .map(|p| {
                        (0..5)
                            .map(|t| (p[0] + p[1]) * t as f64 - t as f64)
                            .collect()
                    })
                    .collect())
            }
        }
        let f = fit(
            &Sum,
            &[0.2, 0.2],
            &[-2.0, -2.0],
            &[2.0, 2.0],
            &Settings::default(),
        )
        .unwrap_or_else(|_| panic!("fit"));
        let u = uncertainty(&f.jacobian, &f.residuals, true);
        assert_eq!(u.rank, 1);
        assert!(u.standard_errors.iter().all(|s| s.is_infinite()));
        assert!(
            (u.weakest[0] + u.weakest[1]).abs() < 1e-9,
            "{:?}",
            u.weakest
        );
    }

    #[test]
    fn malformed_problems_are_refused() {
        let model = decay(0.0, 1);
        for (start, lo, hi, says) in [
            (vec![9.0, 1.0, 0.0], vec![0.0; 3], vec![5.0; 3], "outside"),
            (
                vec![1.0, 1.0, 0.0],
                vec![0.0; 3],
                vec![5.0, 0.0, 1.0],
                "lower < upper",
            ),
        ] {
            match fit(&model, &start, &lo, &hi, &Settings::default()) {
                Err(FitError::Problem(text)) if text.contains(says) => {}
                other => panic!("{says}: {other:?}"),
            }
        }
    }
}
