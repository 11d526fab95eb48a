//! Statistics over the uncertainty samples: mean, standard deviation, mean ± kσ, quantile, probability
//! above or below a limit — the robust measures of a design (Beyer & Sendhoff 2007 survey them).

use std::collections::BTreeMap;

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use super::StudyError;

/// Resamples behind a bootstrap standard error: the error's own relative sampling error is then
/// about 1/√(2·400) = 3.5 %.
pub const BOOTSTRAP_RESAMPLES: usize = 400;

/// A statistic as written in a study.
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(untagged)]
pub enum StatisticSpec {
    /// "mean", "std", "mean+3std", "mean-2std".
    Name(String),
    /// { quantile = q } or { probability_above = x } or { probability_below = x }.
    Table(BTreeMap<String, f64>),
}

/// A statistic over samples.
#[derive(Debug, Clone, Copy, PartialEq, serde::Deserialize)]
#[serde(try_from = "StatisticSpec")]
pub enum Statistic {
    /// Mean.
    Mean,
    /// Sample standard deviation (n − 1).
    Std,
    /// Mean + k · std (k may be negative).
    MeanPlusK(f64),
    /// Quantile q (linear interpolation between order statistics).
    Quantile(f64),
    /// Fraction of samples above x.
    ProbabilityAbove(f64),
    /// Fraction of samples below x.
    ProbabilityBelow(f64),
}

impl TryFrom<StatisticSpec> for Statistic {
    type Error = StudyError;

    fn try_from(spec: StatisticSpec) -> Result<Statistic, StudyError> {
        Statistic::parse(&spec, "statistic")
    }
}

impl std::fmt::Display for Statistic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Statistic::Mean => write!(f, "mean"),
            Statistic::Std => write!(f, "std"),
            Statistic::MeanPlusK(k) if k >= 0.0 => write!(f, "mean+{k}std"),
            Statistic::MeanPlusK(k) => write!(f, "mean-{}std", -k),
            Statistic::Quantile(q) => write!(f, "quantile {q}"),
            Statistic::ProbabilityAbove(x) => write!(f, "P(> {x})"),
            Statistic::ProbabilityBelow(x) => write!(f, "P(< {x})"),
        }
    }
}

impl Statistic {
    /// Whether its value is a probability (no unit) rather than in the reduced output's unit.
    pub fn is_probability(self) -> bool {
        matches!(
            self,
            Statistic::ProbabilityAbove(_) | Statistic::ProbabilityBelow(_)
        )
    }

    /// From the study's spelling; `field` names it in errors.
    pub fn parse(spec: &StatisticSpec, field: &str) -> Result<Statistic, StudyError> {
        match spec {
            StatisticSpec::Name(name) => {
                let n = name.replace(' ', "");
                match n.as_str() {
                    "mean" => Ok(Statistic::Mean),
                    "std" => Ok(Statistic::Std),
                    _ => {
                        let (sign, rest) = if let Some(r) = n.strip_prefix("mean+") {
                            (1.0, r)
                        } else if let Some(r) = n.strip_prefix("mean-") {
                            (-1.0, r)
                        } else {
                            return Err(StudyError::new(format!(
                                "{field}: \"{name}\" is not mean, std, mean+kstd or mean-kstd"
                            )));
                        };
                        let k: f64 = rest
                            .strip_suffix("std")
                            .and_then(|k| {
                                if k.is_empty() {
                                    Some(1.0)
                                } else {
                                    k.parse().ok()
                                }
                            })
                            .ok_or_else(|| {
                                StudyError::new(format!("{field}: \"{name}\" is not mean±kstd"))
                            })?;
                        Ok(Statistic::MeanPlusK(sign * k))
                    }
                }
            }
            StatisticSpec::Table(t) => match t.iter().next() {
                Some((k, v)) if t.len() == 1 && k == "quantile" && (0.0..=1.0).contains(v) => {
                    Ok(Statistic::Quantile(*v))
                }
                Some((k, v)) if t.len() == 1 && k == "probability_above" => {
                    Ok(Statistic::ProbabilityAbove(*v))
                }
                Some((k, v)) if t.len() == 1 && k == "probability_below" => {
                    Ok(Statistic::ProbabilityBelow(*v))
                }
                _ => Err(StudyError::new(format!(
                    "{field}: give one of {{ quantile = q }}, {{ probability_above = x }}, {{ probability_below = x }}"
                ))),
            },
        }
    }

    /// Its numbers are finite (`field` names it in the error).
    pub fn check(&self, field: &str) -> Result<(), StudyError> {
        let x = match *self {
            Statistic::Mean | Statistic::Std => return Ok(()),
            Statistic::MeanPlusK(x)
            | Statistic::Quantile(x)
            | Statistic::ProbabilityAbove(x)
            | Statistic::ProbabilityBelow(x) => x,
        };
        if x.is_finite() {
            Ok(())
        } else {
            Err(StudyError::new(format!("{field}: {x} is not finite")))
        }
    }

    /// The statistic of `values` (NaN of none).
    pub fn of(self, values: &[f64]) -> f64 {
        if values.is_empty() {
            return f64::NAN;
        }
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let std = if values.len() > 1 {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        match self {
            Statistic::Mean => mean,
            Statistic::Std => std,
            Statistic::MeanPlusK(k) => mean + k * std,
            Statistic::Quantile(q) => {
                let mut sorted = values.to_vec();
                sorted.sort_by(f64::total_cmp);
                let pos = q * (n - 1.0);
                let (i, w) = (pos.floor() as usize, pos - pos.floor());
                sorted[i] + w * (sorted[(i + 1).min(sorted.len() - 1)] - sorted[i])
            }
            Statistic::ProbabilityAbove(x) => values.iter().filter(|v| **v > x).count() as f64 / n,
            Statistic::ProbabilityBelow(x) => values.iter().filter(|v| **v < x).count() as f64 / n,
        }
    }
}

impl Statistic {
    /// The statistic's standard error over the sample `values`, by the bootstrap (B. Efron,
    /// R. Tibshirani, *An Introduction to the Bootstrap*, 1993, ch. 6): its standard deviation
    /// (ddof 1) over [`BOOTSTRAP_RESAMPLES`] resamples of the values with replacement, drawn from
    /// `seed` alone, so the same on any thread or rank. It treats the sample as independent draws:
    /// for a Latin hypercube or Sobol' sample, whose estimates vary less, it is an upper bound.
    /// NaN with fewer than two values or a non-finite one.
    pub fn standard_error(self, values: &[f64], seed: u64) -> f64 {
        let n = values.len();
        if n < 2 || values.iter().any(|v| !v.is_finite()) {
            return f64::NAN;
        }
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut resample = vec![0.0; n];
        let estimates: Vec<f64> = (0..BOOTSTRAP_RESAMPLES)
            .map(|_| {
                for slot in resample.iter_mut() {
                    *slot = values[rng.random_range(0..n)];
                }
                self.of(&resample)
            })
            .collect();
        Statistic::Std.of(&estimates)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bootstrap_errors_of_a_normal_sample_are_the_textbook_ones() {
        // 1000 normal values (Box–Muller from a fixed stream): the bootstrap error of the mean is
        // sd/√n and of the sd sd/√(2(n − 1)), each within 10 %: the bootstrap's own 3.5 % (1/√(2B))
        // and the sample's kurtosis and skew; mean + 3 sd combines them (independent for a normal
        // law).
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
        let values: Vec<f64> = (0..1000)
            .map(|_| {
                let (u, v): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
                2.0 + 0.5 * (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
            })
            .collect();
        let (n, sd) = (values.len() as f64, Statistic::Std.of(&values));
        let checks = [
            (Statistic::Mean, sd / n.sqrt()),
            (Statistic::Std, sd / (2.0 * (n - 1.0)).sqrt()),
            (
                Statistic::MeanPlusK(3.0),
                sd * (1.0 / n + 9.0 / (2.0 * (n - 1.0))).sqrt(),
            ),
        ];
        for (statistic, textbook) in checks {
            let se = statistic.standard_error(&values, 5);
            assert!(
                (se / textbook - 1.0).abs() < 0.1,
                "{statistic}: {se} against {textbook}"
            );
            assert_eq!(se, statistic.standard_error(&values, 5), "seeded");
        }
        assert!(Statistic::Mean.standard_error(&[1.0], 5).is_nan());
    }

    #[test]
    fn statistics() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(Statistic::Mean.of(&v), 2.5);
        assert!((Statistic::Std.of(&v) - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert_eq!(Statistic::Quantile(0.5).of(&v), 2.5);
        assert_eq!(Statistic::ProbabilityAbove(2.5).of(&v), 0.5);
        let spec = StatisticSpec::Name("mean+3std".into());
        assert_eq!(Statistic::parse(&spec, "x"), Ok(Statistic::MeanPlusK(3.0)));
        assert!(
            Statistic::parse(
                &StatisticSpec::Name("median".into()),
                "objective[0].statistic"
            )
            .is_err_and(|e| e.0.contains("objective[0].statistic"))
        );
    }
}
