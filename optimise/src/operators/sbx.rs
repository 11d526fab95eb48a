//! Bounded simulated binary crossover (Deb & Agrawal 1995; the bounded spread of Deb's `realcross`):
//! with probability `probability` per pair, each variable is crossed with probability 0.5, its two
//! children spread by the distribution index `eta` within the variable's bounds, and swapped with
//! probability 0.5.

use rand::RngExt;

use super::Rng;

/// SBX settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sbx {
    /// Probability that a pair is crossed at all.
    pub probability: f64,
    /// Distribution index η_c (larger: children closer to the parents).
    pub eta: f64,
}

impl Sbx {
    /// Two children of parents `p1` and `p2` within `bounds`.
    pub fn cross(
        &self,
        p1: &[f64],
        p2: &[f64],
        bounds: &[(f64, f64)],
        rng: &mut Rng,
    ) -> (Vec<f64>, Vec<f64>) {
        let (mut c1, mut c2) = (p1.to_vec(), p2.to_vec());
        if rng.random::<f64>() > self.probability {
            return (c1, c2);
        }
        let eta = self.eta;
        for i in 0..p1.len() {
            if rng.random::<f64>() > 0.5 || (p1[i] - p2[i]).abs() <= 1e-14 {
                continue;
            }
            let (y1, y2) = (p1[i].min(p2[i]), p1[i].max(p2[i]));
            let (lo, hi) = bounds[i];
            let u = rng.random::<f64>();
            let spread = |beta: f64| {
                let alpha = 2.0 - beta.powf(-(eta + 1.0));
                if u <= 1.0 / alpha {
                    (u * alpha).powf(1.0 / (eta + 1.0))
                } else {
                    (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
                }
            };
            let low = 0.5 * ((y1 + y2) - spread(1.0 + 2.0 * (y1 - lo) / (y2 - y1)) * (y2 - y1));
            let high = 0.5 * ((y1 + y2) + spread(1.0 + 2.0 * (hi - y2) / (y2 - y1)) * (y2 - y1));
            let (low, high) = (low.clamp(lo, hi), high.clamp(lo, hi));
            if rng.random::<f64>() <= 0.5 {
                c1[i] = high;
                c2[i] = low;
            } else {
                c1[i] = low;
                c2[i] = high;
            }
        }
        (c1, c2)
    }
}
