//! Reducers: one number from a run's time history of an output — rms, max, max_abs, min, mean, final,
//! integral (trapezoid) — a step-response metric of ISO 7401:2011 §10 (response time, peak response
//! time, overshoot), whose t0 comes from the reference (input) signal the study names, or the
//! least-squares gradient of the output against the reference signal, as ISO 4138:2021 reads its
//! steering-wheel-angle, sideslip and roll gradients against the lateral acceleration over a slow
//! ramp (with a window, over the linear range), or the ISO 7401 TB value of a step, which reads a
//! second signal, the sideslip angle.

use serde::Deserialize;

/// How a time history becomes one number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reducer {
    /// Root mean square over the samples.
    Rms,
    /// Largest value.
    Max,
    /// Largest magnitude.
    MaxAbs,
    /// Smallest value.
    Min,
    /// Mean over the samples.
    Mean,
    /// The value at the stop time.
    Final,
    /// Time integral (trapezoid rule).
    Integral,
    /// ISO 7401 response time: from t0 to 90 % of the steady-state value.
    ResponseTime,
    /// ISO 7401 peak response time: from t0 to the first peak (the largest value before the response
    /// first falls back under its steady state), read between the samples.
    PeakTime,
    /// ISO 7401 overshoot of the first peak over the steady state, as a fraction.
    Overshoot,
    /// ISO 4138 gradient: the least-squares slope of the output against the reference signal.
    Gradient,
    /// ISO 7401 TB value: the output's (yaw rate's) peak response time × the steady sideslip angle
    /// in degrees, s·deg; NaN (so infeasible) when the yaw rate has no peak.
    Tb,
}

/// The signals beside the output a reducer reads, over the same window.
#[derive(Debug, Clone, Copy, Default)]
pub struct Signals<'a> {
    /// The reference: the input a step response is timed from, or a gradient's abscissa.
    pub reference: Option<&'a [f64]>,
    /// The sideslip angle, rad, for the TB value.
    pub sideslip: Option<&'a [f64]>,
}

impl Reducer {
    /// Whether it measures a response to the reference signal.
    pub fn needs_reference(self) -> bool {
        matches!(
            self,
            Reducer::ResponseTime
                | Reducer::PeakTime
                | Reducer::Overshoot
                | Reducer::Gradient
                | Reducer::Tb
        )
    }

    /// Whether it reads the sideslip angle as a second signal.
    pub fn needs_sideslip(self) -> bool {
        self == Reducer::Tb
    }

    /// The reducer's name in a study.
    pub fn name(self) -> &'static str {
        match self {
            Reducer::Rms => "rms",
            Reducer::Max => "max",
            Reducer::MaxAbs => "max_abs",
            Reducer::Min => "min",
            Reducer::Mean => "mean",
            Reducer::Final => "final",
            Reducer::Integral => "integral",
            Reducer::ResponseTime => "response_time",
            Reducer::PeakTime => "peak_time",
            Reducer::Overshoot => "overshoot",
            Reducer::Gradient => "gradient",
            Reducer::Tb => "tb",
        }
    }

    /// Reduce `y(t)`, with the other `signals` the reducer reads.
    pub fn apply(self, t: &[f64], y: &[f64], signals: Signals) -> Result<f64, ReduceError> {
        let reference = signals.reference;
        if y.is_empty() {
            return Err(ReduceError::NoSamples);
        }
        let n = y.len() as f64;
        Ok(match self {
            Reducer::Rms => (y.iter().map(|v| v * v).sum::<f64>() / n).sqrt(),
            Reducer::Max => y.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Reducer::MaxAbs => y.iter().map(|v| v.abs()).fold(0.0, f64::max),
            Reducer::Min => y.iter().copied().fold(f64::INFINITY, f64::min),
            Reducer::Mean => y.iter().sum::<f64>() / n,
            Reducer::Final => y[y.len() - 1],
            Reducer::Integral => t
                .windows(2)
                .zip(y.windows(2))
                .map(|(tt, yy)| 0.5 * (yy[0] + yy[1]) * (tt[1] - tt[0]))
                .sum(),
            Reducer::Gradient => {
                let x = reference.ok_or(ReduceError::NoReference(self))?;
                let mx = x.iter().sum::<f64>() / n;
                let my = y.iter().sum::<f64>() / n;
                let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
                let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
                if sxx > 0.0 {
                    sxy / sxx
                } else {
                    return Err(ReduceError::Constant);
                }
            }
            Reducer::ResponseTime | Reducer::PeakTime | Reducer::Overshoot | Reducer::Tb => {
                let reference = reference.ok_or(ReduceError::NoReference(self))?;
                let t0 = metrics::iso7401::t0(t, reference).ok_or(ReduceError::NotAStep)?;
                let r = metrics::iso7401::response(t, y, t0);
                match self {
                    Reducer::ResponseTime => r.response_time,
                    Reducer::PeakTime => r.peak_time,
                    Reducer::Tb => {
                        let beta = signals.sideslip.ok_or(ReduceError::NoSideslip)?;
                        metrics::iso7401::tb(r.peak_time, metrics::iso7401::steady_state(t, beta))
                    }
                    _ => r.overshoot,
                }
            }
        })
    }
}

/// Why a run's history cannot be reduced.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum ReduceError {
    /// The run recorded nothing.
    #[error("no samples")]
    NoSamples,
    /// A step-response reducer without its reference signal.
    #[error("{0} needs the reference input signal")]
    NoReference(Reducer),
    /// The TB value without the sideslip signal.
    #[error("tb needs the sideslip signal")]
    NoSideslip,
    /// The reference signal has no step to time from.
    #[error("the reference signal is not a step")]
    NotAStep,
    /// The reference signal does not vary, so there is no gradient against it.
    #[error("the reference signal is constant over the window: no gradient against it")]
    Constant,
}

impl std::fmt::Display for Reducer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference(x: &[f64]) -> Signals<'_> {
        Signals {
            reference: Some(x),
            sideslip: None,
        }
    }

    #[test]
    fn reducers_of_a_known_history() {
        let (t, y) = ([0.0, 1.0, 2.0], [0.0, 2.0, 2.0]);
        assert_eq!(Reducer::Integral.apply(&t, &y, Signals::default()), Ok(3.0));
        assert_eq!(
            Reducer::Rms.apply(&t, &y, Signals::default()),
            Ok((8.0f64 / 3.0).sqrt())
        );
        assert_eq!(
            Reducer::Final.apply(&t, &[1.0, -3.0], Signals::default()),
            Ok(-3.0)
        );
        assert_eq!(
            Reducer::MaxAbs.apply(&t, &[1.0, -3.0], Signals::default()),
            Ok(3.0)
        );
        assert!(
            Reducer::ResponseTime
                .apply(&t, &y, Signals::default())
                .is_err()
        );
    }

    #[test]
    fn gradient_of_a_noisy_straight_line() {
        // φ = 0.012 a_y + 0.001 with a zero-mean wobble orthogonal to a_y: slope 0.012 exactly.
        let t: Vec<f64> = (0..=100).map(f64::from).collect();
        let ay: Vec<f64> = t.iter().map(|t| 0.05 * t).collect();
        let phi: Vec<f64> = t
            .iter()
            .zip(&ay)
            .map(|(t, a)| 0.012 * a + 0.001 + 1e-4 * (std::f64::consts::PI * t).cos())
            .collect();
        let g = Reducer::Gradient
            .apply(&t, &phi, reference(&ay))
            .unwrap_or(f64::NAN);
        assert!((g - 0.012).abs() < 1e-6, "{g}");
        assert_eq!(
            Reducer::Gradient.apply(&t, &phi, reference(&vec![1.0; t.len()])),
            Err(ReduceError::Constant)
        );
        assert!(
            Reducer::Gradient
                .apply(&t, &phi, Signals::default())
                .is_err()
        );
    }

    #[test]
    fn response_time_of_a_first_order_lag() {
        // y = 1 − e^(−t/τ) after a step at t0 = 1 s: 90 % at t0 + τ ln 10.
        let tau = 0.2;
        let t: Vec<f64> = (0..=4000).map(|k| k as f64 * 1e-3).collect();
        let input: Vec<f64> = t
            .iter()
            .map(|&t| if t >= 1.0 { 1.0 } else { 0.0 })
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&t| {
                if t >= 1.0 {
                    1.0 - (-(t - 1.0) / tau).exp()
                } else {
                    0.0
                }
            })
            .collect();
        let rt = Reducer::ResponseTime
            .apply(&t, &y, reference(&input))
            .unwrap_or(f64::NAN);
        assert!((rt - tau * 10f64.ln()).abs() < 2e-3, "{rt}");
    }

    #[test]
    fn tb_of_a_second_order_yaw_response() {
        // ψ̇ = 1 − e^(−ζωt)(cos ω_d t + ζ/√(1−ζ²) sin ω_d t) after a step at t0 = 0.5 s peaks at
        // π/ω_d; with a steady sideslip of −0.02 rad, TB = π/ω_d × 0.02·180/π.
        let (zeta, wn) = (0.4_f64, 8.0_f64);
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let t: Vec<f64> = (0..=5000).map(|k| k as f64 * 1e-3).collect();
        let input: Vec<f64> = t
            .iter()
            .map(|&t| if t >= 0.5 { 1.0 } else { 0.0 })
            .collect();
        let yaw: Vec<f64> = t
            .iter()
            .map(|&t| {
                let s = (t - 0.5).max(0.0);
                1.0 - (-zeta * wn * s).exp()
                    * ((wd * s).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * s).sin())
            })
            .collect();
        let beta = vec![-0.02; t.len()];
        let signals = Signals {
            reference: Some(&input),
            sideslip: Some(&beta),
        };
        let tb = Reducer::Tb.apply(&t, &yaw, signals).unwrap_or(f64::NAN);
        let expected = std::f64::consts::PI / wd * 0.02_f64.to_degrees();
        assert!(
            (tb - expected).abs() < 2e-3 * expected,
            "{tb} vs {expected}"
        );
        assert_eq!(
            Reducer::Tb.apply(&t, &yaw, reference(&input)),
            Err(ReduceError::NoSideslip)
        );
    }
}
