//! ISO 7401 lateral transient response metrics (docs/manoeuvres.md).
//!
//! Step: t0 is the instant the steering-wheel angle reaches 50 % of its final value; steady state is
//! the mean over the last second; response time is from t0 to 90 % of the steady state; peak response
//! time from t0 to the first peak, the largest value before the response first falls back under its
//! steady state; overshoot (peak − steady)/steady; gains steady response over steering-wheel angle (an
//! overdamped response has no peak: NaN time, zero overshoot); the TB value T_peak(ψ̇) × β_steady
//! (s·deg). Sine (one period): the lag from the steering peak to each response's peak and the ratios
//! of the peaks. Every crossing and peak is read between the samples ([`crate::interpolate`]), so the
//! metrics converge as the sampling step is refined.

use serde::Serialize;

use crate::{MetricError, interpolate};

/// The time where `x` first reaches `level` going from below (in the sense of `sign`) at or after
/// index `from`, between the samples.
fn first_crossing(t: &[f64], x: &[f64], level: f64, from: usize, sign: f64) -> Option<f64> {
    let l = sign * level;
    (from.max(1)..x.len())
        .find(|&i| sign * x[i - 1] < l && sign * x[i] >= l)
        .map(|i| interpolate::crossing(t, x, i, level))
}

/// The first peak of `x` at or after index `from` in the sense of `sign`: the largest value before
/// the response, having risen over `steady`, first falls back under it; time and value between the
/// samples. None when it never rises over the steady state, or is still rising at the last sample.
fn first_peak(t: &[f64], x: &[f64], steady: f64, from: usize, sign: f64) -> Option<(f64, f64)> {
    let y: Vec<f64> = x.iter().map(|v| sign * v).collect();
    let level = sign * steady;
    let rise = (from..y.len()).find(|&i| y[i] > level)?;
    let end = (rise..y.len()).find(|&i| y[i] < level).unwrap_or(y.len());
    let top = (rise..end).fold(rise, |best, i| if y[i] > y[best] { i } else { best });
    if top + 1 >= y.len() {
        return None;
    }
    let (tp, vp) = interpolate::peak(t, &y, top);
    Some((tp, sign * vp))
}

/// The steady state of a response: its mean over the last second.
pub fn steady_state(t: &[f64], x: &[f64]) -> f64 {
    let end = t.last().copied().unwrap_or(0.0);
    let (sum, n) = t
        .iter()
        .zip(x)
        .filter(|(ti, _)| **ti >= end - 1.0)
        .fold((0.0, 0), |(s, n), (_, v)| (s + v, n + 1));
    if n == 0 { f64::NAN } else { sum / f64::from(n) }
}

/// The TB value: the yaw rate's peak response time times the steady sideslip angle in degrees,
/// s·deg (NaN when the yaw rate has no peak).
pub fn tb(yaw_rate_peak_time: f64, steady_sideslip: f64) -> f64 {
    yaw_rate_peak_time * steady_sideslip.to_degrees().abs()
}

/// Response time, peak time and overshoot of one response to a step at `t0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Response {
    /// Steady-state value (mean over the last second).
    pub steady: f64,
    /// Time from t0 to 90 % of the steady state, s.
    pub response_time: f64,
    /// Time from t0 to the peak, s (NaN without overshoot).
    pub peak_time: f64,
    /// (peak − steady)/steady.
    pub overshoot: f64,
}

/// Step-response metrics of `x` after `t0`.
pub fn response(t: &[f64], x: &[f64], t0: f64) -> Response {
    let steady = steady_state(t, x);
    let sign = if steady < 0.0 { -1.0 } else { 1.0 };
    let start = t.partition_point(|&ti| ti < t0);
    let response_time =
        first_crossing(t, x, 0.9 * steady, start, sign).map_or(f64::NAN, |tr| tr - t0);
    // An overdamped response has no peak (NaN time, zero overshoot); nor has one that overshoots by
    // no more than 0.1 %, within a measured signal's noise.
    let (peak_time, peak_value) = match first_peak(t, x, steady, start, sign) {
        Some((tp, vp)) if sign * vp > sign * steady * 1.001 => (tp - t0, vp),
        _ => (f64::NAN, steady),
    };
    Response {
        steady,
        response_time,
        peak_time,
        overshoot: (peak_value - steady) / steady,
    }
}

/// ISO 7401 step-steer metrics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepMetrics {
    /// t0: steering at 50 % of its final value, s.
    pub t0: f64,
    /// Final steering-wheel angle, rad.
    pub steering: f64,
    /// Yaw-rate response.
    pub yaw_rate: Response,
    /// Lateral-acceleration response.
    pub lateral_acceleration: Response,
    /// Steady yaw-rate gain ψ̇/δ_H, 1/s.
    pub yaw_rate_gain: f64,
    /// Steady lateral-acceleration gain a_y/δ_H, m/s² per rad.
    pub lateral_acceleration_gain: f64,
    /// Steady sideslip, rad.
    pub sideslip: f64,
    /// TB value: yaw-rate peak time × steady sideslip in degrees, s·deg.
    pub tb: f64,
}

/// t0 of a step: when the steering reaches 50 % of its final value.
pub fn t0(t: &[f64], steering: &[f64]) -> Option<f64> {
    let last = *steering.last()?;
    (last != 0.0)
        .then(|| first_crossing(t, steering, 0.5 * last, 1, last.signum()))
        .flatten()
}

/// Metrics of a step-steer run from its time histories.
pub fn step(
    t: &[f64],
    steering: &[f64],
    yaw_rate: &[f64],
    lateral_acceleration: &[f64],
    sideslip: &[f64],
) -> Result<StepMetrics, MetricError> {
    let last = *steering.last().ok_or(MetricError::NoSamples)?;
    if last == 0.0 {
        return Err(MetricError::NotThisTest(
            "the steering-wheel angle ends at zero: not a step".into(),
        ));
    }
    let sign = last.signum();
    let t0 = first_crossing(t, steering, 0.5 * last, 1, sign).ok_or_else(|| {
        MetricError::NotThisTest("the steering never reaches 50 % of its final value".into())
    })?;
    let yaw = response(t, yaw_rate, t0);
    let ay = response(t, lateral_acceleration, t0);
    let beta = steady_state(t, sideslip);
    Ok(StepMetrics {
        t0,
        steering: last,
        yaw_rate: yaw,
        lateral_acceleration: ay,
        yaw_rate_gain: yaw.steady / last,
        lateral_acceleration_gain: ay.steady / last,
        sideslip: beta,
        tb: tb(yaw.peak_time, beta),
    })
}

/// ISO 7401 single-period sine metrics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SineMetrics {
    /// Lag from the steering peak to the yaw-rate peak, s.
    pub yaw_rate_lag: f64,
    /// Lag from the steering peak to the lateral-acceleration peak, s.
    pub lateral_acceleration_lag: f64,
    /// Peak yaw rate / peak steering-wheel angle, 1/s.
    pub yaw_rate_gain: f64,
    /// Peak lateral acceleration / peak steering-wheel angle, m/s² per rad.
    pub lateral_acceleration_gain: f64,
}

/// The largest value of `x` and its time, between the samples.
fn maximum(t: &[f64], x: &[f64]) -> (f64, f64) {
    let i = (0..x.len()).fold(0, |best, i| if x[i] > x[best] { i } else { best });
    interpolate::peak(t, x, i)
}

/// Metrics of a one-period sine run (the first, positive half-wave).
pub fn sine(
    t: &[f64],
    steering: &[f64],
    yaw_rate: &[f64],
    lateral_acceleration: &[f64],
) -> Result<SineMetrics, MetricError> {
    if t.is_empty() {
        return Err(MetricError::NoSamples);
    }
    let (s, r, a) = (
        maximum(t, steering),
        maximum(t, yaw_rate),
        maximum(t, lateral_acceleration),
    );
    if s.1 <= 0.0 {
        return Err(MetricError::NotThisTest(
            "the steering-wheel angle never goes positive".into(),
        ));
    }
    Ok(SineMetrics {
        yaw_rate_lag: r.0 - s.0,
        lateral_acceleration_lag: a.0 - s.0,
        yaw_rate_gain: r.1 / s.1,
        lateral_acceleration_gain: a.1 / s.1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Unit step response of ω²/(s² + 2ζω s + ω²) starting at `t0`.
    fn second_order(t: f64, t0: f64, wn: f64, zeta: f64) -> f64 {
        if t < t0 {
            return 0.0;
        }
        let s = t - t0;
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        1.0 - (-zeta * wn * s).exp()
            * ((wd * s).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * s).sin())
    }

    #[test]
    fn metrics_of_a_known_second_order_response() {
        let (wn, zeta, t0, dt) = (9.0, 0.5, 1.0, 1e-3);
        let t: Vec<f64> = (0..8000).map(|k| k as f64 * dt).collect();
        let steer: Vec<f64> = t
            .iter()
            .map(|&ti| if ti >= t0 { 0.5 } else { 0.0 })
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&ti| 0.2 * second_order(ti, t0, wn, zeta))
            .collect();
        let m = step(&t, &steer, &y, &y, &vec![0.01; t.len()]).expect("metrics");
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let peak = std::f64::consts::PI / wd;
        let overshoot = (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
        // 90 % rise time by bisection on the analytic response.
        let (mut lo, mut hi) = (0.0, peak);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if second_order(t0 + mid, t0, wn, zeta) < 0.9 {
                lo = mid
            } else {
                hi = mid
            }
        }
        assert!((m.t0 - t0).abs() <= dt, "t0 {}", m.t0);
        assert!(
            (m.yaw_rate.response_time - lo).abs() <= dt,
            "rise {} vs {lo}",
            m.yaw_rate.response_time
        );
        assert!(
            (m.yaw_rate.peak_time - peak).abs() <= dt,
            "peak {} vs {peak}",
            m.yaw_rate.peak_time
        );
        assert!(
            (m.yaw_rate.overshoot - overshoot).abs() < 1e-4,
            "overshoot {} vs {overshoot}",
            m.yaw_rate.overshoot
        );
        assert!((m.yaw_rate_gain - 0.4).abs() < 1e-6);
        assert!((m.tb - m.yaw_rate.peak_time * 0.01f64.to_degrees()).abs() < 1e-12);
    }

    #[test]
    fn step_metrics_converge_with_the_sampling_step() {
        // A 0.2 s steering ramp whose midpoint (t0) and the response's events fall between the
        // samples; the metrics at 10, 1 and 0.1 ms against the analytic ones to 1e-3 relative (the
        // sampled maximum alone would be off by up to half a step, 1.2 % of the peak time at 10 ms).
        let (wn, zeta, t0) = (9.0, 0.45, 1.003_7);
        let wd = wn * (1.0f64 - zeta * zeta).sqrt();
        let peak = std::f64::consts::PI / wd;
        let overshoot = (-zeta * std::f64::consts::PI / (1.0f64 - zeta * zeta).sqrt()).exp();
        let (mut lo, mut hi) = (0.0, peak);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if second_order(t0 + mid, t0, wn, zeta) < 0.9 {
                lo = mid
            } else {
                hi = mid
            }
        }
        for h in [1e-2f64, 1e-3, 1e-4] {
            let t: Vec<f64> = (0..=(4.0 / h).round() as usize)
                .map(|k| k as f64 * h)
                .collect();
            let steer: Vec<f64> = t
                .iter()
                .map(|&ti| 0.5 * ((ti - t0) / 0.2 + 0.5).clamp(0.0, 1.0))
                .collect();
            let y: Vec<f64> = t
                .iter()
                .map(|&ti| 0.2 * second_order(ti, t0, wn, zeta))
                .collect();
            let m = step(&t, &steer, &y, &y, &vec![0.01; t.len()]).expect("metrics");
            assert!((m.t0 - t0).abs() < 1e-9, "{h}: t0 {}", m.t0);
            let r = m.yaw_rate;
            assert!(
                (r.peak_time / peak - 1.0).abs() < 1e-3,
                "{h}: peak {} vs {peak}",
                r.peak_time
            );
            assert!(
                (r.response_time / lo - 1.0).abs() < 1e-3,
                "{h}: rise {} vs {lo}",
                r.response_time
            );
            assert!(
                (r.overshoot / overshoot - 1.0).abs() < 1e-3,
                "{h}: overshoot {}",
                r.overshoot
            );
        }
    }

    #[test]
    fn the_first_peak_not_a_later_larger_one() {
        // Over the steady state (1) near 0.25 s, back under it, then higher near 1.25 s: the first
        // one counts.
        let t: Vec<f64> = (0..=300).map(|k| f64::from(k) * 0.01).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&ti| match ti {
                ti if ti < 2.0 => 1.0 + (0.1 + 0.1 * ti) * (2.0 * std::f64::consts::PI * ti).sin(),
                _ => 1.0,
            })
            .collect();
        let r = response(&t, &y, 0.0);
        assert!(r.peak_time > 0.25 && r.peak_time < 0.3, "{r:?}");
    }

    #[test]
    fn sine_lags_and_gains() {
        let dt = 1e-3;
        let t: Vec<f64> = (0..4000).map(|k| k as f64 * dt).collect();
        let w = std::f64::consts::PI;
        let steer: Vec<f64> = t
            .iter()
            .map(|&ti| if ti < 2.0 { (w * ti).sin() } else { 0.0 })
            .collect();
        let yaw: Vec<f64> = t
            .iter()
            .map(|&ti| {
                if (0.1..2.1).contains(&ti) {
                    0.3 * (w * (ti - 0.1)).sin()
                } else {
                    0.0
                }
            })
            .collect();
        let m = sine(&t, &steer, &yaw, &yaw).expect("metrics");
        assert!((m.yaw_rate_lag - 0.1).abs() <= dt && (m.yaw_rate_gain - 0.3).abs() < 1e-6);
    }
}
