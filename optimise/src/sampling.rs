//! Samples of the uncertain parameters: points in the unit hypercube by plain Monte Carlo, Latin
//! hypercube (McKay et al. 1979) or scrambled Sobol' (Joe–Kuo D6 direction numbers from the `sobol`
//! crate, randomised by Matoušek's linear matrix scrambling with a digital shift, which keeps the
//! (t, m, s)-net stratification), mapped through each distribution's inverse CDF. No coordinate is
//! ever 0 or 1 (which would map to ±∞: the unscrambled sequence starts at the origin). Every stream
//! is seeded, so a (seed, stream) pair gives the same points every time.

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// How to fill the unit hypercube (`mc`, `lhs` or `sobol` in a study).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Method {
    /// Independent uniform points.
    #[serde(rename = "mc")]
    MonteCarlo,
    /// One point per stratum in every dimension, strata paired at random.
    #[serde(rename = "lhs")]
    LatinHypercube,
    /// Scrambled Sobol' low-discrepancy points.
    #[serde(rename = "sobol")]
    Sobol,
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Method::MonteCarlo => "mc",
            Method::LatinHypercube => "lhs",
            Method::Sobol => "sobol",
        })
    }
}

/// `n` points in `[0, 1)^d` from the stream (`seed`, `stream`).
pub fn unit_points(method: Method, n: usize, d: usize, seed: u64, stream: u64) -> Vec<Vec<f64>> {
    let mut rng =
        Xoshiro256PlusPlus::seed_from_u64(seed ^ stream.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    // Keep away from the 0/1 corners: (k + u)/n with u in (0, 1).
    let open = |rng: &mut Xoshiro256PlusPlus| rng.random::<f64>().clamp(1e-12, 1.0 - 1e-12);
    match method {
        Method::MonteCarlo => (0..n)
            .map(|_| (0..d).map(|_| open(&mut rng)).collect())
            .collect(),
        Method::Sobol => {
            // Per dimension: a random lower-triangular binary matrix with unit diagonal (row k keeps
            // digit k and mixes in the more significant ones) and a random digital shift.
            let scrambles: Vec<([u32; 32], u32)> = (0..d)
                .map(|_| {
                    let mut rows = [0u32; 32];
                    for (k, row) in rows.iter_mut().enumerate() {
                        let digit = 1u32 << (31 - k);
                        let above = if k == 0 { 0 } else { !0u32 << (32 - k) };
                        *row = digit | (rng.random::<u32>() & above);
                    }
                    (rows, rng.random::<u32>())
                })
                .collect();
            let params = sobol::params::JoeKuoD6::minimal();
            sobol::Sobol::<u32>::new(d.max(1), &params)
                .take(n)
                .map(|point| {
                    point
                        .iter()
                        .zip(&scrambles)
                        .take(d)
                        .map(|(&x, (rows, shift))| {
                            let y = rows.iter().enumerate().fold(0u32, |y, (k, row)| {
                                y | (((x & row).count_ones() & 1) << (31 - k))
                            }) ^ shift;
                            (f64::from(y) + 0.5) / 4_294_967_296.0
                        })
                        .collect()
                })
                .collect()
        }
        Method::LatinHypercube => {
            let mut points = vec![vec![0.0; d]; n];
            for j in 0..d {
                let mut strata: Vec<usize> = (0..n).collect();
                for i in (1..n).rev() {
                    let k = ((rng.random::<f64>() * (i + 1) as f64) as usize).min(i);
                    strata.swap(i, k);
                }
                for (i, point) in points.iter_mut().enumerate() {
                    point[j] = (strata[i] as f64 + open(&mut rng)) / n as f64;
                }
            }
            points
        }
    }
}

/// Inverse of the standard normal CDF (Acklam's rational approximation, refined by one Halley step
/// to full double precision).
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.383_577_518_672_69e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e1,
        1.615858368580409e2,
        -1.556989798598866e2,
        6.680131188771972e1,
        -1.328068155288572e1,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [
        7.784695709041462e-3,
        3.224671290700398e-1,
        2.445134137142996,
        3.754408661907416,
    ];
    let tail = |q: f64| {
        let r = (-2.0 * q.ln()).sqrt();
        (((((C[0] * r + C[1]) * r + C[2]) * r + C[3]) * r + C[4]) * r + C[5])
            / ((((D[0] * r + D[1]) * r + D[2]) * r + D[3]) * r + 1.0)
    };
    let x = if p < 0.02425 {
        tail(p)
    } else if p > 1.0 - 0.02425 {
        -tail(1.0 - p)
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    };
    // Halley refinement with the complementary error function.
    let e = 0.5 * erfc(-x / std::f64::consts::SQRT_2) - p;
    let u = e * (2.0 * std::f64::consts::PI).sqrt() * (x * x / 2.0).exp();
    x - u / (1.0 + x * u / 2.0)
}

/// Standard normal CDF.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// erfc by the Numerical Recipes Chebyshev fit (relative error < 1.2e-7), good enough for the
/// Halley step, which then converges to full precision from Acklam's start.
fn erfc(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let r = t
        * (-z * z - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398
                                    + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    if x >= 0.0 { r } else { 2.0 - r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_and_strata() {
        assert!(normal_quantile(0.5).abs() < 1e-7);
        assert!((normal_quantile(0.975) - 1.959964).abs() < 1e-5);
        assert!((normal_quantile(0.001) + 3.090232).abs() < 1e-5);
        let pts = unit_points(Method::LatinHypercube, 10, 3, 1, 2);
        for j in 0..3 {
            let mut strata: Vec<usize> = pts.iter().map(|p| (p[j] * 10.0) as usize).collect();
            strata.sort_unstable();
            assert_eq!(strata, (0..10).collect::<Vec<_>>(), "one point per stratum");
        }
        assert_eq!(
            unit_points(Method::MonteCarlo, 5, 2, 7, 1),
            unit_points(Method::MonteCarlo, 5, 2, 7, 1)
        );
        assert!(
            unit_points(Method::MonteCarlo, 1000, 2, 3, 0)
                .iter()
                .flatten()
                .all(|&u| u > 0.0 && u < 1.0)
        );
    }
}
