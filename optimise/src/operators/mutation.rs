//! Bounded polynomial mutation (Deb & Goyal 1996, in the bounded form of Deb's `real_mutate_ind`,
//! nsga2-r v1.1): each variable mutates with probability `probability` (1/n by default), by a step
//! whose distribution index `eta` shrinks it near the bounds.

use rand::RngExt;

use super::Rng;

/// Polynomial mutation settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolynomialMutation {
    /// Mutation probability per variable (None: 1/n).
    pub probability: Option<f64>,
    /// Distribution index η_m.
    pub eta: f64,
}

impl PolynomialMutation {
    /// Mutate `x` in place within `bounds`.
    pub fn mutate(&self, x: &mut [f64], bounds: &[(f64, f64)], rng: &mut Rng) {
        let pm = self.probability.unwrap_or(1.0 / x.len() as f64);
        let eta = self.eta;
        for (i, value) in x.iter_mut().enumerate() {
            if rng.random::<f64>() > pm {
                continue;
            }
            let (lo, hi) = bounds[i];
            let y = *value;
            let (d1, d2) = ((y - lo) / (hi - lo), (hi - y) / (hi - lo));
            let u = rng.random::<f64>();
            let power = 1.0 / (eta + 1.0);
            let dq = if u <= 0.5 {
                (2.0 * u + (1.0 - 2.0 * u) * (1.0 - d1).powf(eta + 1.0)).powf(power) - 1.0
            } else {
                1.0 - (2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - d2).powf(eta + 1.0)).powf(power)
            };
            *value = (y + dq * (hi - lo)).clamp(lo, hi);
        }
    }
}
