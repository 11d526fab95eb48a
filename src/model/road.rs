//! ISO 8608 road profiles generated in the space domain (docs/model.md §2, docs/model.md §6).
//!
//! Displacement PSD G_d(n) = G_d(n0) (n/n0)^−2, n0 = 0.1 cycles/m, G_d(n0) = 16·4^k ×10⁻⁶ m³ for classes
//! A (k = 0) … H (k = 7). A first-order shaping filter in distance s,
//! dz/ds = −2π n00 z + 2π n0 √G_d(n0) w(s), n00 = 0.011 cycles/m,
//! has one-sided PSD G_d(n0) n0²/(n² + n00²) when w has *one-sided* PSD 1 (two-sided ½) — the notes'
//! factor-of-two pitfall is using unit two-sided intensity, which doubles the variance. The stationary
//! variance is σ² = π n0² G_d(n0)/(2 n00). Each step is the exact Ornstein–Uhlenbeck transition, so any
//! spatial step (any speed, any sub-step) gives the same statistics. The random numbers come from a
//! seeded xoshiro256++ whose state is plain data, so FMU states capture it.

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// Reference spatial frequency n0, cycles/m.
pub const N0: f64 = 0.1;
/// Lower cut-off of the shaping filter n00, cycles/m.
pub const N00: f64 = 0.011;

/// G_d(n0) of ISO 8608 class `k` (0 = A … 7 = H), m³.
pub fn class_psd(k: u32) -> f64 {
    16.0e-6 * 4f64.powi(k as i32)
}

/// The closed-form stationary variance of the generated profile, m².
pub fn stationary_variance(gd_n0: f64) -> f64 {
    std::f64::consts::PI * N0 * N0 * gd_n0 / (2.0 * N00)
}

/// The one-sided PSD of the generated profile at spatial frequency `n` (the first-order filter).
pub fn filter_psd(gd_n0: f64, n: f64) -> f64 {
    gd_n0 * N0 * N0 / (n * n + N00 * N00)
}

/// One road track: the shaping-filter state and its random stream.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RoadTrack {
    z: f64,
    sigma: f64,
    rng: Xoshiro256PlusPlus,
}

impl RoadTrack {
    /// A track of class PSD `gd_n0`, seeded; starts from the stationary distribution.
    pub fn new(gd_n0: f64, seed: u64) -> RoadTrack {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let sigma = stationary_variance(gd_n0).sqrt();
        let xi: f64 = rng.sample(StandardNormal);
        RoadTrack {
            z: sigma * xi,
            sigma,
            rng,
        }
    }

    /// Current height, m.
    pub fn height(&self) -> f64 {
        self.z
    }

    /// Advance by distance `ds` (> 0) and return the new height.
    pub fn advance(&mut self, ds: f64) -> f64 {
        let decay = (-2.0 * std::f64::consts::PI * N00 * ds).exp();
        let xi: f64 = self.rng.sample(StandardNormal);
        self.z = self.z * decay + self.sigma * (1.0 - decay * decay).sqrt() * xi;
        self.z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_psd_and_variance_match_iso_8608() {
        for (class, seed) in [(2u32, 7u64), (4, 11)] {
            let gd = class_psd(class);
            let ds = 0.02;
            let mut track = RoadTrack::new(gd, seed);
            let z: Vec<f64> = (0..5_000_000).map(|_| track.advance(ds)).collect();
            let var = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
            assert!(
                (var / stationary_variance(gd) - 1.0).abs() < 0.05,
                "class {class}: variance {var}"
            );
            // ±15 % of the class G_d(n) over 0.05–2 cycles/m; each point averages a band of bins.
            let segment = 16_384;
            for &n in &[0.05, 0.1, 0.2, 0.5, 1.0, 2.0] {
                let measured = metrics::analysis::band_psd(&z[..1_600_000], ds, n, segment);
                let iso = gd * (n / N0).powi(-2);
                assert!(
                    (measured / iso - 1.0).abs() < 0.15,
                    "class {class}, n = {n}: {measured:e} vs ISO {iso:e}"
                );
            }
        }
    }
}

/// Spatial step used to pre-fill the road behind the front axle, m.
const PREFILL_STEP: f64 = 0.05;

/// Left and right tracks under the front axle, with the rear wheels following the same tracks one
/// wheelbase later (a history of the profile covering the wheelbase, interpolated linearly).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RoadProfile {
    left: RoadTrack,
    right: RoadTrack,
    travelled: f64,
    wheelbase: f64,
    history: std::collections::VecDeque<[f64; 3]>,
}

impl RoadProfile {
    /// Independent left/right tracks of class PSD `gd_n0` from `seed`; the profile already exists one
    /// wheelbase behind the front axle at the start.
    pub fn new(gd_n0: f64, seed: u64, wheelbase: f64) -> RoadProfile {
        let mut road = RoadProfile {
            left: RoadTrack::new(gd_n0, seed.wrapping_mul(2).wrapping_add(1)),
            right: RoadTrack::new(gd_n0, seed.wrapping_mul(2).wrapping_add(2)),
            travelled: -(wheelbase + 1.0),
            wheelbase,
            history: std::collections::VecDeque::new(),
        };
        road.record();
        while road.travelled < 0.0 {
            road.advance(PREFILL_STEP.min(-road.travelled));
        }
        road
    }

    fn record(&mut self) {
        self.history
            .push_back([self.travelled, self.left.height(), self.right.height()]);
        let behind = self.travelled - self.wheelbase;
        while self.history.len() > 2 && self.history[1][0] <= behind {
            self.history.pop_front();
        }
    }

    /// Move the front axle forward by `ds` ≥ 0.
    pub fn advance(&mut self, ds: f64) {
        if ds <= 0.0 {
            return;
        }
        self.left.advance(ds);
        self.right.advance(ds);
        self.travelled += ds;
        self.record();
    }

    /// Road heights under fl, fr, rl, rr, m.
    pub fn heights(&self) -> [f64; 4] {
        let behind = self.travelled - self.wheelbase;
        let i = self
            .history
            .iter()
            .rposition(|h| h[0] <= behind)
            .unwrap_or(0);
        let a = self.history[i];
        let b = self.history.get(i + 1).copied().unwrap_or(a);
        let w = if b[0] > a[0] {
            ((behind - a[0]) / (b[0] - a[0])).clamp(0.0, 1.0)
        } else {
            0.0
        };
        [
            self.left.height(),
            self.right.height(),
            a[1] + w * (b[1] - a[1]),
            a[2] + w * (b[2] - a[2]),
        ]
    }
}

#[cfg(test)]
mod profile_tests {
    use super::*;

    #[test]
    fn rear_wheels_see_the_front_track_one_wheelbase_later() {
        let mut road = RoadProfile::new(class_psd(2), 3, 2.63);
        let mut front = Vec::new();
        let ds = 0.0137;
        for k in 0..2000 {
            let h = road.heights();
            front.push((k as f64 * ds, h[0], h[1]));
            if k as f64 * ds >= 2.63 + 0.5 {
                let back = k as f64 * ds - 2.63;
                let j = (back / ds).floor() as usize;
                let w = back / ds - j as f64;
                let want_l = front[j].1 + w * (front[j + 1].1 - front[j].1);
                assert!((h[2] - want_l).abs() < 1e-12, "at {}", k as f64 * ds);
            }
            road.advance(ds);
        }
    }
}
