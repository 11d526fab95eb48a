//! ISO 4138 steady-state circular driving: gradients against lateral acceleration, by least squares
//! over a lateral-acceleration band (the linear range by default), from a slow, quasi-steady run.
//!
//! The understeer gradient is d(δ_H/i_s − L κ)/d a_y with the path curvature κ = ψ̇/u measured, so it
//! holds for constant-radius and constant-steer runs alike (and does not depend on how exactly the
//! driver holds the radius).

use serde::Serialize;

use crate::MetricError;

/// Gradients from a quasi-steady circular run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gradients {
    /// Lateral-acceleration band used, m/s².
    pub band: [f64; 2],
    /// Samples in the band.
    pub samples: usize,
    /// Steering-wheel angle gradient dδ_H/da_y, rad/(m/s²).
    pub steering_wheel_angle: f64,
    /// Sideslip gradient dβ/da_y, rad/(m/s²).
    pub sideslip: f64,
    /// Roll gradient dφ/da_y, rad/(m/s²).
    pub roll: f64,
    /// Understeer gradient at the road wheels, rad/(m/s²).
    pub understeer: f64,
}

fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}

/// Gradients over `band` from samples of a_y, δ_H, β, φ, ψ̇ and u, with steering ratio `ratio` and
/// wheelbase `wheelbase`.
#[allow(clippy::too_many_arguments)]
pub fn gradients(
    band: [f64; 2],
    ay: &[f64],
    steering: &[f64],
    sideslip: &[f64],
    roll: &[f64],
    yaw_rate: &[f64],
    speed: &[f64],
    ratio: f64,
    wheelbase: f64,
) -> Result<Gradients, MetricError> {
    let keep: Vec<usize> = (0..ay.len())
        .filter(|&i| ay[i].abs() >= band[0] && ay[i].abs() <= band[1])
        .collect();
    if keep.len() < 10 {
        return Err(MetricError::TooFewSamples {
            count: keep.len(),
            low: band[0],
            high: band[1],
        });
    }
    let pick = |v: &[f64]| keep.iter().map(|&i| v[i]).collect::<Vec<f64>>();
    let a = pick(ay);
    let kinematic: Vec<f64> = keep
        .iter()
        .map(|&i| steering[i] / ratio - wheelbase * yaw_rate[i] / speed[i])
        .collect();
    Ok(Gradients {
        band,
        samples: keep.len(),
        steering_wheel_angle: slope(&a, &pick(steering)),
        sideslip: slope(&a, &pick(sideslip)),
        roll: slope(&a, &pick(roll)),
        understeer: slope(&a, &kinematic),
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn recovers_known_gradients() {
        let (l, i_s, k) = (2.6, 16.0, 0.004);
        let ay: Vec<f64> = (0..200).map(|i| f64::from(i) * 0.02).collect();
        let u: Vec<f64> = ay.iter().map(|a| (a * 100.0f64).sqrt().max(1.0)).collect();
        let r: Vec<f64> = ay.iter().zip(&u).map(|(a, u)| a / u).collect();
        let steer: Vec<f64> = ay.iter().map(|a| i_s * (l / 100.0 + k * a)).collect();
        let beta: Vec<f64> = ay.iter().map(|a| 0.01 - 0.002 * a).collect();
        let roll: Vec<f64> = ay.iter().map(|a| 0.008 * a).collect();
        let g = super::gradients([0.5, 3.0], &ay, &steer, &beta, &roll, &r, &u, i_s, l)
            .expect("gradients");
        assert!(
            (g.understeer - k).abs() < 1e-9
                && (g.roll - 0.008).abs() < 1e-12
                && (g.sideslip + 0.002).abs() < 1e-12
        );
        assert!((g.steering_wheel_angle - i_s * k).abs() < 1e-9);
    }
}
