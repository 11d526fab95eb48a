//! ISO 7401 lateral transient response metrics (docs/manoeuvres.md).
//!
//! Step: t0 is the instant the steering-wheel angle reaches 50 % of its final value; steady state is
//! the mean over the last second; response time is from t0 to 90 % of the steady state; peak response
//! time from t0 to the maximum; overshoot (peak − steady)/steady; gains steady response over
//! steering-wheel angle (an overdamped response has no peak: NaN time, zero overshoot); the TB value T_peak(ψ̇) × β_steady (s·deg). Sine (one period): the lag from
//! the steering peak to each response's peak and the ratios of the peaks.

use serde::Serialize;

use crate::MetricError;

/// Linear interpolation of the time where `x` first reaches `level` going from below (in the sense of
/// `sign`) at or after index `from`.
fn first_crossing(t: &[f64], x: &[f64], level: f64, from: usize, sign: f64) -> Option<f64> {
    (from.max(1)..x.len()).find_map(|i| {
        let (a, b) = (sign * x[i - 1], sign * x[i]);
        let l = sign * level;
        (a < l && b >= l).then(|| t[i - 1] + (l - a) / (b - a) * (t[i] - t[i - 1]))
    })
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
    // The peak: the largest response after t0, if it overshoots the steady state; an overdamped
    // response has none (NaN time, zero overshoot).
    let peak = (start..x.len()).fold(None, |best: Option<usize>, i| match best {
        Some(b) if sign * x[b] >= sign * x[i] => Some(b),
        _ => Some(i),
    });
    let (peak_time, peak_value) = match peak {
        Some(i) if sign * x[i] > sign * steady * 1.001 => (t[i] - t0, x[i]),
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

fn argmax(x: &[f64]) -> usize {
    (0..x.len()).fold(0, |best, i| if x[i] > x[best] { i } else { best })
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
        argmax(steering),
        argmax(yaw_rate),
        argmax(lateral_acceleration),
    );
    if steering[s] <= 0.0 {
        return Err(MetricError::NotThisTest(
            "the steering-wheel angle never goes positive".into(),
        ));
    }
    Ok(SineMetrics {
        yaw_rate_lag: t[r] - t[s],
        lateral_acceleration_lag: t[a] - t[s],
        yaw_rate_gain: yaw_rate[r] / steering[s],
        lateral_acceleration_gain: lateral_acceleration[a] / steering[s],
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
