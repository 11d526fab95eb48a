//! Steering returnability (ISO 17288-style release test, docs/manoeuvres.md): after the wheel is let go,
//! the residual angle at the end and the time to come back to 10 % of the released angle.

use serde::Serialize;

use crate::MetricError;

/// Release metrics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Returnability {
    /// Steering-wheel angle at the release, rad.
    pub released_angle: f64,
    /// Steering-wheel angle at the end, rad.
    pub residual_angle: f64,
    /// residual / released.
    pub residual_fraction: f64,
    /// Time from the release to |angle| ≤ 10 % of the released angle, s (NaN if never).
    pub return_time: f64,
}

/// Metrics of a release at `release` s from the steering-wheel angle history.
pub fn release(t: &[f64], angle: &[f64], release: f64) -> Result<Returnability, MetricError> {
    let i = t.partition_point(|&ti| ti < release);
    let released = *angle
        .get(i)
        .ok_or_else(|| MetricError::NotThisTest("the run ends before the release".into()))?;
    let residual = *angle.last().ok_or(MetricError::NoSamples)?;
    let back = (i..angle.len())
        .find(|&j| angle[j].abs() <= 0.1 * released.abs())
        .map_or(f64::NAN, |j| t[j] - release);
    Ok(Returnability {
        released_angle: released,
        residual_angle: residual,
        residual_fraction: residual / released,
        return_time: back,
    })
}
