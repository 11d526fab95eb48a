//! ISO 8608 road profiles as a function of distance only (docs/model.md §6).
//!
//! Displacement PSD G_d(n) = G_d(n0) (n/n0)^−2, n0 = 0.1 cycles/m, G_d(n0) = 16·4^k ×10⁻⁶ m³ for classes
//! A (k = 0) … H (k = 7). A first-order shaping filter in distance s,
//! dz/ds = −2π n00 z + 2π n0 √G_d(n0) w(s), n00 = 0.011 cycles/m,
//! has one-sided PSD G_d(n0) n0²/(n² + n00²) when w has *one-sided* PSD 1 (two-sided ½) — the notes'
//! factor-of-two pitfall is using unit two-sided intensity, which doubles the variance. The stationary
//! variance is σ² = π n0² G_d(n0)/(2 n00).
//!
//! The filter is sampled exactly (the Ornstein–Uhlenbeck transition) on a fixed spatial grid of
//! [`GRID`], node k at s = k·GRID, each node drawing one normal number from a seeded xoshiro256++ in
//! order. The road between the nodes is the quintic uniform B-spline with the nodes as control points
//! (C⁴, so the integrator keeps its order across the nodes). A road is therefore a function of its seed
//! and the distance alone: any speed, any integration step, any tolerance drives the same road.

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

/// Spacing of the road's grid nodes, m: 12.5 per wavelength at the 2 cycles/m end of ISO 8608's
/// assessment band. The quintic B-spline's kernel has the second moment (GRID²/2) of a 100 mm long
/// uniform contact patch, so it also stands for the tyre enveloping the shortest wavelengths: it
/// attenuates the PSD by sinc⁶(n·GRID), 6 % at 2 cycles/m, 22 % at 4.
pub const GRID: f64 = 0.04;

/// Nodes kept behind the rear wheels and generated beyond the need (the spline spans 6 nodes).
const MARGIN: i64 = 8;

/// The six quintic uniform B-spline weights at fraction `f` ∈ [0, 1) of a grid cell (for nodes
/// i−5 … i), and the five quartic ones (their differences give the slope). Cox–de Boor on unit knots.
fn bspline_weights(f: f64) -> ([f64; 6], [f64; 5]) {
    let mut n = [0.0; 6];
    n[0] = 1.0;
    let mut quartic = [0.0; 5];
    const INVERSE: [f64; 6] = [0.0, 1.0, 0.5, 1.0 / 3.0, 0.25, 0.2];
    for (d, inverse) in INVERSE.iter().enumerate().skip(1) {
        let df = d as f64;
        let mut next = [0.0; 6];
        for (m, slot) in next.iter_mut().enumerate().take(d + 1) {
            let left = if m > 0 { n[m - 1] } else { 0.0 };
            let right = if m < d { n[m] } else { 0.0 };
            *slot = ((f + df - m as f64) * left + (m as f64 + 1.0 - f) * right) * inverse;
        }
        if d == 4 {
            quartic.copy_from_slice(&next[..5]);
        }
        n = next;
    }
    (n, quartic)
}

/// Where a distance falls on the grid: the cell and its spline weights (shared by the left and
/// right tracks at one distance).
struct Cell {
    index: i64,
    value: [f64; 6],
    slope: [f64; 5],
}

impl Cell {
    fn of(s: f64) -> Cell {
        let x = s / GRID;
        let cell = x.floor();
        let (value, slope) = bspline_weights(x - cell);
        Cell {
            index: cell as i64,
            value,
            slope,
        }
    }
}

/// One road track: its grid nodes from the first one still needed, and the generator of the rest.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RoadTrack {
    /// Index of `nodes[0]`.
    first: i64,
    nodes: std::collections::VecDeque<f64>,
    decay: f64,
    innovation: f64,
    rng: Xoshiro256PlusPlus,
}

impl RoadTrack {
    /// A track of class PSD `gd_n0` from `seed` whose grid starts at node `first` (stationary there).
    pub fn new(gd_n0: f64, seed: u64, first: i64) -> RoadTrack {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let sigma = stationary_variance(gd_n0).sqrt();
        let decay = (-2.0 * std::f64::consts::PI * N00 * GRID).exp();
        let xi: f64 = rng.sample(StandardNormal);
        RoadTrack {
            first,
            nodes: std::collections::VecDeque::from([sigma * xi]),
            decay,
            innovation: sigma * (1.0 - decay * decay).sqrt(),
            rng,
        }
    }

    /// Generate nodes up to index `last`.
    fn extend_to(&mut self, last: i64) {
        while self.first + (self.nodes.len() as i64) <= last {
            let z = self.nodes.back().copied().unwrap_or(0.0);
            let xi: f64 = self.rng.sample(StandardNormal);
            self.nodes.push_back(z * self.decay + self.innovation * xi);
        }
    }

    /// Forget nodes before index `keep` (never the last one: it seeds the next).
    fn forget_before(&mut self, keep: i64) {
        while self.first < keep && self.nodes.len() > 1 {
            self.nodes.pop_front();
            self.first += 1;
        }
    }

    /// Height (m) and slope dz/ds at distance `s`. Distances before the kept nodes read the first
    /// node (distance never decreases along a run, so this does not happen in one).
    pub fn at(&mut self, s: f64) -> (f64, f64) {
        self.at_cell(&Cell::of(s))
    }

    fn at_cell(&mut self, c: &Cell) -> (f64, f64) {
        self.extend_to(c.index + MARGIN);
        let node = |k: i64| {
            let j = (k - self.first).max(0) as usize;
            self.nodes.get(j).copied().unwrap_or(0.0)
        };
        let z: f64 = (0..6)
            .map(|m| c.value[m] * node(c.index - 5 + m as i64))
            .sum();
        let slope: f64 = (0..5)
            .map(|m| {
                let k = c.index - 4 + m as i64;
                c.slope[m] * (node(k) - node(k - 1))
            })
            .sum();
        (z, slope / GRID)
    }

    /// Heights of one track of class PSD `gd_n0` from `seed` at s = 0, ds, 2 ds, … (n of them).
    pub fn sample(gd_n0: f64, seed: u64, ds: f64, n: usize) -> Vec<f64> {
        let mut track = RoadTrack::new(gd_n0, seed, -MARGIN);
        (0..n)
            .map(|k| {
                let s = k as f64 * ds;
                let z = track.at(s).0;
                track.forget_before((s / GRID).floor() as i64 - MARGIN);
                z
            })
            .collect()
    }
}

/// Left and right tracks (independent) under the front axle; the rear wheels follow the same tracks
/// one wheelbase later.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RoadProfile {
    left: RoadTrack,
    right: RoadTrack,
    wheelbase: f64,
}

impl RoadProfile {
    /// The road of class PSD `gd_n0` from `seed`; it already exists under the rear axle at s = 0.
    pub fn new(gd_n0: f64, seed: u64, wheelbase: f64) -> RoadProfile {
        let first = (-(wheelbase + 1.0) / GRID).floor() as i64 - MARGIN;
        RoadProfile {
            left: RoadTrack::new(gd_n0, seed.wrapping_mul(2).wrapping_add(1), first),
            right: RoadTrack::new(gd_n0, seed.wrapping_mul(2).wrapping_add(2), first),
            wheelbase,
        }
    }

    /// Heights (m) and slopes dz/ds under fl, fr, rl, rr when the front axle has travelled `s`.
    pub fn at(&mut self, s: f64) -> ([f64; 4], [f64; 4]) {
        let (front, rear) = (Cell::of(s), Cell::of(s - self.wheelbase));
        let (fl, fr) = (self.left.at_cell(&front), self.right.at_cell(&front));
        let (rl, rr) = (self.left.at_cell(&rear), self.right.at_cell(&rear));
        ([fl.0, fr.0, rl.0, rr.0], [fl.1, fr.1, rl.1, rr.1])
    }

    /// The front axle has reached `s`: forget the road the rear wheels have left.
    pub fn passed(&mut self, s: f64) {
        let keep = ((s - self.wheelbase) / GRID).floor() as i64 - MARGIN;
        self.left.forget_before(keep);
        self.right.forget_before(keep);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_psd_and_variance_match_iso_8608() {
        let gd = class_psd(2);
        let ds = 0.02;
        // 400 km: the Welch estimate's scatter within a ±3 % band at 0.05 cycles/m is then about
        // 1/√(length × bandwidth) = 3 % (one sigma).
        let z = RoadTrack::sample(gd, 7, ds, 20_000_000);
        let var = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
        assert!(
            (var / stationary_variance(gd) - 1.0).abs() < 0.05,
            "variance {var}"
        );
        // ±15 % of the class G_d(n) over 0.05–2 cycles/m. The model's own spectrum is 4.6 % below the
        // class line at 0.05 (the filter's cut-off n00) and 6 % below at 2 (the spline's smoothing).
        for &n in &[0.05, 0.1, 0.2, 0.5, 1.0, 2.0] {
            let measured = metrics::analysis::band_psd(&z, ds, n, 16_384);
            let iso = gd * (n / N0).powi(-2);
            assert!(
                (measured / iso - 1.0).abs() < 0.15,
                "n = {n}: {measured:e} vs ISO {iso:e}"
            );
        }
        // Every class is the same road scaled by √(G_d(n0)): class E is class C times 4.
        let e = RoadTrack::sample(class_psd(4), 7, ds, 10_000);
        for (c, e) in z.iter().zip(&e) {
            assert!(
                (e - 4.0 * c).abs() <= 1e-12 * e.abs().max(1e-3),
                "{e} vs 4 × {c}"
            );
        }
    }

    #[test]
    fn the_weights_are_a_partition_of_unity_and_the_slope_is_the_derivative() {
        let mut track = RoadTrack::new(class_psd(3), 5, -MARGIN);
        for k in 0..400 {
            let f = k as f64 / 400.0;
            let (w5, w4) = bspline_weights(f);
            assert!((w5.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            assert!((w4.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            // Central difference of the height against the analytic slope.
            let s = 1.0 + k as f64 * 0.0137;
            let e = 1e-6;
            let numeric = (track.at(s + e).0 - track.at(s - e).0) / (2.0 * e);
            let slope = track.at(s).1;
            assert!(
                (numeric - slope).abs() < 1e-6 * (1.0 + slope.abs()),
                "s = {s}: {numeric} vs {slope}"
            );
        }
    }

    #[test]
    fn a_road_is_a_function_of_its_seed_and_the_distance_only() {
        // Walk the same road with two very different distance sequences (a slow car with fine
        // steps, a fast one with coarse steps), forgetting as a run does.
        let walk = |ds: f64| {
            let mut road = RoadProfile::new(class_psd(5), 9, 2.6);
            let mut seen = Vec::new();
            let mut s = 0.0;
            while s < 120.0 {
                let (h, _) = road.at(s);
                if (s / 0.5 - (s / 0.5).round()).abs() < 1e-9 {
                    seen.push(((s / 0.5).round() as i64, h));
                }
                road.passed(s);
                s = ((s / ds).round() + 1.0) * ds;
            }
            seen
        };
        let (slow, fast) = (walk(0.001), walk(0.25));
        let mut compared = 0;
        for (k, h) in &fast {
            if let Some((_, g)) = slow.iter().find(|(j, _)| j == k) {
                for w in 0..4 {
                    assert!((h[w] - g[w]).abs() < 1e-12, "node {k}, wheel {w}");
                }
                compared += 1;
            }
        }
        assert!(compared > 200, "{compared}");
    }

    #[test]
    fn rear_wheels_see_the_front_track_one_wheelbase_later() {
        let mut road = RoadProfile::new(class_psd(2), 3, 2.63);
        let mut again = RoadProfile::new(class_psd(2), 3, 2.63);
        for k in 0..2000 {
            let s = 2.63 + k as f64 * 0.0137;
            let rear = road.at(s).0;
            let front = again.at(s - 2.63).0;
            assert!((rear[2] - front[0]).abs() < 1e-15 && (rear[3] - front[1]).abs() < 1e-15);
            road.passed(s);
            again.passed(s - 2.63);
        }
    }
}
