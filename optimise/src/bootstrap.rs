//! A nonlinear check of a least-squares fit's linearised intervals: the moving-block residual
//! bootstrap (Künsch 1989; Davison & Hinkley 1997, §6.3 and §8.2). Each replicate adds residuals
//! resampled in blocks to the fitted values and refits, so the spread of the refits shows what the
//! linearisation may miss: a curved model, a bound, residuals that are correlated in time (blocks
//! keep their correlation) or larger than the stated noise.
//!
//! A replicate's data are `y* = ŷ − r*/w` for residuals `r = w (f(θ) − y)`, so its residuals are
//! `r*(θ) = r(θ) − r(θ̂) + r*`: the caller's model is refitted unchanged, shifted by a vector, and
//! this module knows nothing of what the residuals measure. Residuals outside every segment (a
//! prior, say) keep their fitted values, so each replicate refits under the same prior. Every
//! replicate draws from its own stream of the seed and is fitted in turn, so the result does not
//! depend on how the caller spreads its runs.

use std::ops::Range;

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::least_squares::{self, Fit, FitError, Residuals, Settings};

/// The refits of a bootstrap.
#[derive(Debug, Clone)]
pub struct Bootstrap {
    /// Each converged replicate's estimate, in replicate order.
    pub estimates: Vec<Vec<f64>>,
    /// Replicates whose fit ran out of iterations (left out of the estimates).
    pub unconverged: usize,
    /// The block length of each segment.
    pub blocks: Vec<usize>,
    /// Residual evaluations in all.
    pub evaluations: usize,
}

/// A parameter's bootstrap summary.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Spread {
    /// Standard deviation of the replicates' estimates.
    pub sd: f64,
    /// The 2.5 % and 97.5 % quantiles of the estimates (the percentile interval).
    pub interval: (f64, f64),
}

/// The block length for a segment of `n` residuals: `n^(1/3)`, the order that balances a moving
/// block bootstrap's bias and variance (Hall, Horowitz & Jing 1995), at least 1.
pub fn block_length(n: usize) -> usize {
    ((n as f64).cbrt().round() as usize).clamp(1, n.max(1))
}

/// One replicate's residuals at θ̂: each segment's centred residuals, inflated by `√(m / (m − p))`
/// for the `p` fitted parameters (the fitted residuals are smaller than the errors; Davison &
/// Hinkley 1997, eq. 6.9), resampled in blocks of consecutive residuals from random starts.
fn draw(
    fitted: &[f64],
    segments: &[Range<usize>],
    inflation: f64,
    rng: &mut Xoshiro256PlusPlus,
) -> Vec<f64> {
    let mut out = fitted.to_vec();
    for segment in segments {
        let e = &fitted[segment.clone()];
        let n = e.len();
        if n == 0 {
            continue;
        }
        let mean = e.iter().sum::<f64>() / n as f64;
        let length = block_length(n);
        let mut k = segment.start;
        while k < segment.end {
            let from = rng.random_range(0..=n - length);
            for &x in e[from..from + length].iter().take(segment.end - k) {
                out[k] = (x - mean) * inflation;
                k += 1;
            }
        }
    }
    out
}

/// The model's residuals shifted by a constant vector.
struct Shifted<'a, R> {
    model: &'a R,
    shift: Vec<f64>,
}

impl<R: Residuals> Residuals for Shifted<'_, R> {
    type Error = R::Error;

    fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, R::Error> {
        let mut values = self.model.evaluate(points)?;
        for v in &mut values {
            for (x, s) in v.iter_mut().zip(&self.shift) {
                *x += s;
            }
        }
        Ok(values)
    }
}

/// `replicates` refits of `fit` (the fit of `model` in `lower…upper`), each from the estimate,
/// with the residuals of `segments` resampled; `seed` and the replicate's index pick the blocks.
/// `progress` is told each finished replicate.
#[allow(clippy::too_many_arguments)]
pub fn bootstrap<R: Residuals>(
    model: &R,
    fit: &Fit,
    segments: &[Range<usize>],
    lower: &[f64],
    upper: &[f64],
    settings: &Settings,
    replicates: usize,
    seed: u64,
    progress: &mut dyn FnMut(usize),
) -> Result<Bootstrap, FitError<R::Error>> {
    let m = fit.residuals.len();
    let p = fit.estimate.len();
    if segments.iter().any(|s| s.start > s.end || s.end > m) {
        return Err(FitError::Problem(format!(
            "a bootstrap segment lies outside the {m} residuals"
        )));
    }
    let resampled: usize = segments.iter().map(|s| s.len()).sum();
    if resampled <= p {
        return Err(FitError::Problem(format!(
            "{resampled} resampled residuals for {p} parameters: a bootstrap needs more"
        )));
    }
    let inflation = (resampled as f64 / (resampled - p) as f64).sqrt();
    let mut out = Bootstrap {
        estimates: Vec::with_capacity(replicates),
        unconverged: 0,
        blocks: segments.iter().map(|s| block_length(s.len())).collect(),
        evaluations: 0,
    };
    for k in 0..replicates {
        // A stream per replicate: replicate k's blocks do not depend on how many came before.
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(
            seed ^ (k as u64 + 1).wrapping_mul(0xd1b5_4a32_d192_ed03),
        );
        let star = draw(&fit.residuals, segments, inflation, &mut rng);
        let shifted = Shifted {
            model,
            shift: star
                .iter()
                .zip(&fit.residuals)
                .map(|(s, r)| s - r)
                .collect(),
        };
        let refit = least_squares::fit(&shifted, &fit.estimate, lower, upper, settings)?;
        out.evaluations += refit.evaluations;
        if refit.stop.converged() {
            out.estimates.push(refit.estimate);
        } else {
            out.unconverged += 1;
        }
        progress(k + 1);
    }
    Ok(out)
}

impl Bootstrap {
    /// Each parameter's spread over the converged replicates (None with fewer than two).
    pub fn spreads(&self) -> Option<Vec<Spread>> {
        let n = self.estimates.len();
        if n < 2 {
            return None;
        }
        let p = self.estimates[0].len();
        Some(
            (0..p)
                .map(|j| {
                    let mut v: Vec<f64> = self.estimates.iter().map(|e| e[j]).collect();
                    let mean = v.iter().sum::<f64>() / n as f64;
                    let sd =
                        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
                    v.sort_by(f64::total_cmp);
                    Spread {
                        sd,
                        interval: (quantile(&v, 0.025), quantile(&v, 0.975)),
                    }
                })
                .collect(),
        )
    }
}

/// The `q` quantile of sorted `v`, linear between order statistics (Hyndman & Fan 1996, type 7).
fn quantile(v: &[f64], q: f64) -> f64 {
    let h = (v.len() - 1) as f64 * q;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    v[lo] + (h - lo as f64) * (v[hi] - v[lo])
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_distr::{Distribution, Normal};

    /// y = a exp(−b t) + noise: a mildly nonlinear model with a known linearised covariance.
    struct Decay {
        t: Vec<f64>,
        y: Vec<f64>,
        sd: f64,
    }

    impl Residuals for Decay {
        type Error = String;
        fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, String> {
            Ok(points
                .iter()
                .map(|x| {
                    self.t
                        .iter()
                        .zip(&self.y)
                        .map(|(t, y)| (x[0] * (-x[1] * t).exp() - y) / self.sd)
                        .collect()
                })
                .collect())
        }
    }

    fn decay(seed: u64, sd: f64) -> Decay {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let noise = Normal::new(0.0, sd).unwrap();
        let t: Vec<f64> = (0..120).map(|k| k as f64 * 0.05).collect();
        let y = t
            .iter()
            .map(|t| 2.0 * (-0.7 * t).exp() + noise.sample(&mut rng))
            .collect();
        Decay { t, y, sd }
    }

    /// The decay's bounds, and its fit from (1, 1).
    const LOWER: [f64; 2] = [0.1, 0.01];
    const UPPER: [f64; 2] = [10.0, 5.0];

    fn fitted(model: &Decay) -> Fit {
        least_squares::fit(model, &[1.0, 1.0], &LOWER, &UPPER, &Settings::default()).unwrap()
    }

    /// `n` refits of `fit` with `segments` resampled from `seed`.
    fn refits(
        model: &Decay,
        fit: &Fit,
        segments: &[Range<usize>],
        n: usize,
        seed: u64,
    ) -> Result<Bootstrap, FitError<String>> {
        let settings = Settings::default();
        bootstrap(
            model,
            fit,
            segments,
            &LOWER,
            &UPPER,
            &settings,
            n,
            seed,
            &mut |_| {},
        )
    }

    /// Each parameter's bootstrap sd over its linearised standard error (residual variance).
    fn ratios(b: &Bootstrap, fit: &Fit) -> Vec<f64> {
        let linear = least_squares::uncertainty(&fit.jacobian, &fit.residuals, false);
        b.spreads()
            .unwrap()
            .iter()
            .zip(&linear.standard_errors)
            .map(|(s, se)| s.sd / se)
            .collect()
    }

    #[test]
    fn with_white_noise_the_bootstrap_spread_matches_the_linearised_standard_errors() {
        let model = decay(5, 0.05);
        let fit = fitted(&model);
        let b = refits(&model, &fit, std::slice::from_ref(&(0..120)), 400, 9).unwrap();
        assert_eq!(b.unconverged, 0);
        assert_eq!(b.blocks, vec![5]);
        let linear = least_squares::uncertainty(&fit.jacobian, &fit.residuals, false);
        for (j, (ratio, s)) in ratios(&b, &fit)
            .iter()
            .zip(b.spreads().unwrap())
            .enumerate()
        {
            // 400 replicates: the sd's own sampling error is about 1/√800 ≈ 3.5 %, and blocks of
            // white residuals add no correlation; both scales come from the fitted residuals.
            assert!((0.9..1.1).contains(ratio), "parameter {j}: ratio {ratio}");
            let (lo, hi) = s.interval;
            assert!(lo < fit.estimate[j] && fit.estimate[j] < hi);
            let width = (hi - lo) / (2.0 * 1.96 * linear.standard_errors[j]);
            assert!(
                (0.8..1.2).contains(&width),
                "parameter {j}: width ratio {width}"
            );
        }
    }

    #[test]
    fn correlated_residuals_widen_the_bootstrap_beyond_the_linearised_interval() {
        // Noise that is white noise summed over 8 neighbouring samples: each residual is
        // correlated with its neighbours, which the stated-noise interval ignores.
        let mut model = decay(3, 0.05);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
        let white: Vec<f64> = (0..127).map(|_| rng.random::<f64>() - 0.5).collect();
        for (k, y) in model.y.iter_mut().enumerate() {
            *y = 2.0 * (-0.7 * model.t[k]).exp() + white[k..k + 8].iter().sum::<f64>() * 0.06;
        }
        let fit = fitted(&model);
        let b = refits(&model, &fit, std::slice::from_ref(&(0..120)), 300, 2).unwrap();
        let ratio = ratios(&b, &fit)[0];
        assert!(
            ratio > 1.3,
            "blocks keep the correlation the linear interval ignores: {ratio}"
        );
    }

    #[test]
    fn replicates_are_reproducible_and_a_bad_segment_is_refused() {
        let model = decay(1, 0.05);
        let fit = fitted(&model);
        let run = |n| {
            refits(&model, &fit, &[0..60, 60..120], n, 4)
                .unwrap()
                .estimates
        };
        // Replicate k is the same whether 5 or 10 are drawn.
        assert_eq!(run(5)[..], run(10)[..5]);
        assert!(refits(&model, &fit, std::slice::from_ref(&(0..121)), 1, 4).is_err());
        assert!(refits(&model, &fit, std::slice::from_ref(&(0..2)), 1, 4).is_err());
        assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.25), 2.0);
        assert_eq!(quantile(&[0.0, 10.0], 0.975), 9.75);
    }
}
