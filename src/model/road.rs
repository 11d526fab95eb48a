//! ISO 8608 road profiles as a function of distance only (docs/model.md §6).
//!
//! Displacement PSD G_d(n) = G_d(n0) (n/n0)^−2, n0 = 0.1 cycles/m, G_d(n0) = 16·4^k ×10⁻⁶ m³ for classes
//! A (k = 0) … H (k = 7). A first-order shaping filter in distance s,
//! dz/ds = −2π n00 z + 2π n0 √G_d(n0) w(s), n00 = 0.011 cycles/m,
//! has one-sided PSD G_d(n0) n0²/(n² + n00²) when w has *one-sided* PSD 1 (two-sided ½) — the usual
//! factor-of-two pitfall is using unit two-sided intensity, which doubles the variance. The stationary
//! variance is σ² = π n0² G_d(n0)/(2 n00).
//!
//! The filter is sampled exactly (the Ornstein–Uhlenbeck transition) on a fixed spatial grid of
//! [`GRID`], node k at s = k·GRID, each node drawing its normal numbers from seeded xoshiro256++
//! streams in order; the left and right tracks share their long waves (coherence [`N_C`]). The road
//! between the nodes is the quintic uniform B-spline with the nodes as control points (C⁴, so the
//! integrator keeps its order across the nodes). A road is therefore a function of its seed and the
//! distance alone: any speed, any integration step, any tolerance drives the same road.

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
/// attenuates the amplitude by sinc⁶(n·GRID) and the PSD by sinc¹², 12 % at 2 cycles/m, 40 % at 4
/// ([`track_spectrum`]).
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

/// Coherence of the left and right tracks, γ(n) = 1/(1 + (n/N_C)²): ½ at N_C cycles/m (a 5 m
/// wavelength, some three track widths), the long waves common to both wheels, the short ones
/// independent.
pub const N_C: f64 = 0.2;

/// Road generated behind the rear axle before s = 0, m: the track filters' start-up has decayed
/// over 25 of their length constants by then.
const WARMUP: f64 = 20.0;

/// The grid nodes of one track still needed, from index `first`.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Nodes {
    first: i64,
    values: std::collections::VecDeque<f64>,
}

impl Nodes {
    /// Index of the next node to generate.
    fn end(&self) -> i64 {
        self.first + self.values.len() as i64
    }

    /// Forget nodes before index `keep`.
    fn forget_before(&mut self, keep: i64) {
        while self.first < keep && !self.values.is_empty() {
            self.values.pop_front();
            self.first += 1;
        }
    }

    /// Height (m) and slope dz/ds in cell `c`. Nodes before the kept ones read the first (distance
    /// never decreases along a run, so this does not happen in one).
    fn at(&self, c: &Cell) -> (f64, f64) {
        let node = |k: i64| {
            let j = (k - self.first).max(0) as usize;
            self.values.get(j).copied().unwrap_or(0.0)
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
}

/// The shaping filter sampled exactly on the grid (the Ornstein–Uhlenbeck transition), one normal
/// number per node, from a stationary start.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Ou {
    z: f64,
    decay: f64,
    innovation: f64,
    rng: Xoshiro256PlusPlus,
}

impl Ou {
    fn new(gd_n0: f64, seed: u64) -> Ou {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let sigma = stationary_variance(gd_n0).sqrt();
        let decay = (-2.0 * std::f64::consts::PI * N00 * GRID).exp();
        let xi: f64 = rng.sample(StandardNormal);
        Ou {
            z: sigma * xi,
            decay,
            innovation: sigma * (1.0 - decay * decay).sqrt(),
            rng,
        }
    }

    /// The current node, then advance.
    fn next(&mut self) -> f64 {
        let z = self.z;
        let xi: f64 = self.rng.sample(StandardNormal);
        self.z = z * self.decay + self.innovation * xi;
        z
    }
}

/// A first-order filter (p0 + p1 σ)/(1 + q1 σ) in distance (σ the spatial Laplace variable),
/// discretized on the grid by Tustin's rule, which keeps |F_c|² + |F_d|² = 1 exactly.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct FirstOrder {
    b: [f64; 2],
    a: f64,
    x: f64,
    y: f64,
}

impl FirstOrder {
    /// The filter at rest on input `x` (its DC response `p0 x`).
    fn new(p0: f64, p1: f64, q1: f64, x: f64) -> FirstOrder {
        let k = 2.0 / GRID;
        let d = 1.0 + q1 * k;
        FirstOrder {
            b: [(p0 + p1 * k) / d, (p0 - p1 * k) / d],
            a: (1.0 - q1 * k) / d,
            x,
            y: p0 * x,
        }
    }

    fn next(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.b[1] * self.x - self.a * self.y;
        (self.x, self.y) = (x, y);
        y
    }
}

/// Both tracks' nodes: left = c + d, right = c − d, with c the shaping filter through the lag-lead
/// F_c = (1 + σ/(√2 ω))/(1 + σ/ω) and d an independent one through the high-pass
/// F_d = (σ/(√2 ω))/(1 + σ/ω), ω = 2π N_C. Each track's PSD is the filter's times
/// |F_c|² + |F_d|² = 1 (the class spectrum), and their coherence is (|F_c|² − |F_d|²) = 1/(1 + (n/N_C)²)
/// (the isotropic road of Dodds & Robson makes long waves common to parallel tracks; this rational
/// form is one of those fitted to measured roads by Kropáč & Múčka).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Generator {
    common: Ou,
    difference: Ou,
    lag_lead: FirstOrder,
    high_pass: FirstOrder,
}

impl Generator {
    fn new(gd_n0: f64, seed: u64) -> Generator {
        let mut common = Ou::new(gd_n0, seed.wrapping_mul(2).wrapping_add(1));
        let mut difference = Ou::new(gd_n0, seed.wrapping_mul(2).wrapping_add(2));
        let q1 = 1.0 / (2.0 * std::f64::consts::PI * N_C);
        let p1 = q1 / std::f64::consts::SQRT_2;
        let (c0, d0) = (common.next(), difference.next());
        Generator {
            lag_lead: FirstOrder::new(1.0, p1, q1, c0),
            high_pass: FirstOrder::new(0.0, p1, q1, d0),
            common,
            difference,
        }
    }

    /// The next node of the left and the right track.
    fn next(&mut self) -> (f64, f64) {
        let c = self.lag_lead.next(self.common.next());
        let d = self.high_pass.next(self.difference.next());
        (c + d, c - d)
    }
}

/// The exact spectrum of the generated road at spatial frequency `n` (cycles/m), from its
/// construction rather than from the class line: the one-sided PSD of each track (m³) and the
/// left/right coherence (real: the tracks share the common part `c` and differ by `d`, so their
/// cross-spectrum is S_c − S_d). The node sequence is the Ornstein–Uhlenbeck transition (an AR(1)
/// with two-sided spectrum σ²(1 − a²)/|1 − a e^{−iθ}|², θ = 2π n GRID) through the two Tustin
/// filters; the quintic B-spline with the nodes as control points is the six-fold convolution of
/// a GRID-wide box, so its amplitude response is sinc⁶(n GRID) and the continuous road's one-sided
/// PSD is 2 GRID P(θ) sinc¹²(n GRID) (the phase-averaged spectrum of a spline with stationary
/// control points). This is what the stationary ride response integrates.
pub fn track_spectrum(gd_n0: f64, n: f64) -> (f64, f64) {
    use std::f64::consts::PI;
    let theta = 2.0 * PI * n * GRID;
    let cos = libm::cos(theta);
    // |p + q e^{−iθ}|² for real p, q.
    let magnitude = |p: f64, q: f64| p * p + q * q + 2.0 * p * q * cos;
    let decay = (-2.0 * PI * N00 * GRID).exp();
    let ou = stationary_variance(gd_n0) * (1.0 - decay * decay) / magnitude(1.0, -decay);
    let q1 = 1.0 / (2.0 * PI * N_C);
    let p1 = q1 / std::f64::consts::SQRT_2;
    let tustin = |p0: f64| {
        let f = FirstOrder::new(p0, p1, q1, 0.0);
        magnitude(f.b[0], f.b[1]) / magnitude(1.0, f.a)
    };
    let (common, difference) = (tustin(1.0), tustin(0.0));
    let x = PI * n * GRID;
    let sinc = if x.abs() < 1e-8 {
        1.0
    } else {
        libm::sin(x) / x
    };
    let psd = 2.0 * GRID * ou * (common + difference) * sinc.powi(12);
    (psd, (common - difference) / (common + difference))
}

/// The left and right tracks under the front axle; the rear wheels follow the same tracks one
/// wheelbase later.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RoadProfile {
    left: Nodes,
    right: Nodes,
    generator: Generator,
    wheelbase: f64,
}

impl RoadProfile {
    /// The road of class PSD `gd_n0` from `seed`; it already exists under the rear axle at s = 0.
    pub fn new(gd_n0: f64, seed: u64, wheelbase: f64) -> RoadProfile {
        let first = (-(wheelbase + WARMUP) / GRID).floor() as i64 - MARGIN;
        let empty = Nodes {
            first,
            values: std::collections::VecDeque::new(),
        };
        RoadProfile {
            left: empty.clone(),
            right: empty,
            generator: Generator::new(gd_n0, seed),
            wheelbase,
        }
    }

    /// Generate nodes up to index `last`.
    fn extend_to(&mut self, last: i64) {
        while self.left.end() <= last {
            let (l, r) = self.generator.next();
            self.left.values.push_back(l);
            self.right.values.push_back(r);
        }
    }

    /// Heights (m) and slopes dz/ds under fl, fr, rl, rr when the front axle has travelled `s`.
    pub fn at(&mut self, s: f64) -> ([f64; 4], [f64; 4]) {
        let (front, rear) = (Cell::of(s), Cell::of(s - self.wheelbase));
        self.extend_to(front.index + MARGIN);
        let (fl, fr) = (self.left.at(&front), self.right.at(&front));
        let (rl, rr) = (self.left.at(&rear), self.right.at(&rear));
        ([fl.0, fr.0, rl.0, rr.0], [fl.1, fr.1, rl.1, rr.1])
    }

    /// The front axle has reached `s`: forget the road the rear wheels have left.
    pub fn passed(&mut self, s: f64) {
        let keep = ((s - self.wheelbase) / GRID).floor() as i64 - MARGIN;
        self.left.forget_before(keep);
        self.right.forget_before(keep);
    }

    /// Heights of the left and right tracks of class PSD `gd_n0` from `seed` at s = 0, ds, 2 ds, …
    /// (n of each), for the spectral checks.
    pub fn sample(gd_n0: f64, seed: u64, ds: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
        let mut road = RoadProfile::new(gd_n0, seed, 0.0);
        (0..n)
            .map(|k| {
                let s = k as f64 * ds;
                let (h, _) = road.at(s);
                road.passed(s);
                (h[0], h[1])
            })
            .unzip()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_track_has_the_class_psd_and_variance_and_the_tracks_their_coherence() {
        let gd = class_psd(2);
        let ds = 0.02;
        // 400 km: the Welch estimate's scatter within a ±3 % band at 0.05 cycles/m is then about
        // 1/√(length × bandwidth) = 3 % (one sigma).
        let (left, right) = RoadProfile::sample(gd, 7, ds, 20_000_000);
        for (side, z) in [("left", &left), ("right", &right)] {
            let var = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
            assert!(
                (var / stationary_variance(gd) - 1.0).abs() < 0.05,
                "{side}: variance {var}"
            );
        }
        // ±15 % of the class G_d(n) over 0.05–2 cycles/m. The model's own spectrum is 4.6 % below the
        // class line at 0.05 (the filter's cut-off n00) and 6 % below at 2 (the spline's smoothing).
        for &n in &[0.05, 0.1, 0.2, 0.5, 1.0, 2.0] {
            let measured = metrics::analysis::band_psd(&left, ds, n, 16_384);
            let iso = gd * (n / N0).powi(-2);
            assert!(
                (measured / iso - 1.0).abs() < 0.15,
                "n = {n}: {measured:e} vs ISO {iso:e}"
            );
        }
        // The difference of the tracks has PSD 2 G (1 − γ): a fraction (n/N_C)²/(1 + (n/N_C)²) of
        // twice one track's.
        let diff: Vec<f64> = left.iter().zip(&right).map(|(l, r)| l - r).collect();
        for &n in &[0.05, 0.2, 0.8] {
            let x2 = (n / N_C).powi(2);
            let want = x2 / (1.0 + x2);
            let ratio = metrics::analysis::band_psd(&diff, ds, n, 16_384)
                / (2.0 * metrics::analysis::band_psd(&left, ds, n, 16_384));
            assert!(
                (ratio / want - 1.0).abs() < 0.15,
                "n = {n}: {ratio} vs {want}"
            );
        }
        // Every class is the same road scaled by √(G_d(n0)): class E is class C times 4.
        let (e, _) = RoadProfile::sample(class_psd(4), 7, ds, 10_000);
        for (c, e) in left.iter().zip(&e) {
            assert!(
                (e - 4.0 * c).abs() <= 1e-12 * e.abs().max(1e-3),
                "{e} vs 4 × {c}"
            );
        }
    }

    #[test]
    fn the_exact_spectrum_is_the_generated_road_s() {
        // A Welch estimate of 40 km of road against the spectrum from the construction, where the
        // spline's smoothing matters: at 8 cycles/m it is sinc¹² = 0.12 of the filter's.
        let gd = class_psd(2);
        let ds = 0.01;
        let (left, right) = RoadProfile::sample(gd, 11, ds, 4_000_000);
        let diff: Vec<f64> = left.iter().zip(&right).map(|(l, r)| l - r).collect();
        for &n in &[0.1, 0.5, 2.0, 4.0, 8.0] {
            let (psd, coherence) = track_spectrum(gd, n);
            let measured = metrics::analysis::band_psd(&left, ds, n, 8_192);
            assert!(
                (measured / psd - 1.0).abs() < 0.1,
                "n = {n}: {measured:e} vs {psd:e}"
            );
            // The difference of the tracks: 2 G (1 − γ).
            let measured = metrics::analysis::band_psd(&diff, ds, n, 8_192);
            let want = 2.0 * psd * (1.0 - coherence);
            assert!(
                (measured / want - 1.0).abs() < 0.1,
                "n = {n}: {measured:e} vs {want:e}"
            );
        }
    }

    #[test]
    fn the_weights_are_a_partition_of_unity_and_the_slope_is_the_derivative() {
        let mut road = RoadProfile::new(class_psd(3), 5, 2.5);
        for k in 0..400 {
            let f = k as f64 / 400.0;
            let (w5, w4) = bspline_weights(f);
            assert!((w5.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            assert!((w4.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            // Central difference of the height against the analytic slope, every wheel.
            let s = 1.0 + k as f64 * 0.0137;
            let e = 1e-6;
            let (up, down, (_, slope)) = (road.at(s + e).0, road.at(s - e).0, road.at(s));
            for w in 0..4 {
                let numeric = (up[w] - down[w]) / (2.0 * e);
                assert!(
                    (numeric - slope[w]).abs() < 1e-6 * (1.0 + slope[w].abs()),
                    "s = {s}, wheel {w}: {numeric} vs {}",
                    slope[w]
                );
            }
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
    fn rear_wheels_see_the_front_tracks_one_wheelbase_later() {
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
