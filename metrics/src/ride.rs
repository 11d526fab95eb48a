//! Ride comfort: RMS of an acceleration history, plain or ISO 2631-1 Wk frequency-weighted.
//!
//! Wk (ISO 2631-1:1997 Annex A, vertical, seated) is the product of a band limit (high-pass 0.4 Hz,
//! low-pass 100 Hz, both 2nd-order Butterworth), an acceleration–velocity transition (f3 = f4 =
//! 12.5 Hz, Q4 = 0.63) and an upward step (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91). Each
//! second-order section is discretised by the bilinear transform with pre-warping at its own
//! frequency.

use serde::Serialize;

/// RMS of `x` sampled uniformly.
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        0.0
    } else {
        (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
    }
}

/// Ride metrics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Ride {
    /// RMS of the sprung-mass vertical acceleration, m/s².
    pub sprung_rms: f64,
    /// RMS of the seat vertical acceleration, m/s².
    pub seat_rms: f64,
    /// Wk-weighted RMS of the seat vertical acceleration, m/s².
    pub seat_rms_wk: f64,
}

/// An analog second-order section (b2 s² + b1 s + b0)/(a2 s² + a1 s + a0).
#[derive(Debug, Clone, Copy)]
struct Analog {
    b: [f64; 3],
    a: [f64; 3],
    warp: f64,
}

/// The Wk sections of ISO 2631-1 Annex A as analog second-order sections (numerator b, denominator
/// a, coefficients of s⁰, s¹, s²): the high-pass band limit at 0.4 Hz, the low-pass band limit at
/// 100 Hz, the acceleration–velocity transition and the upward step, in that order.
pub fn wk_sections() -> [([f64; 3], [f64; 3]); 4] {
    wk().map(|s| (s.b, s.a))
}

/// The Wk sections (ISO 2631-1 Annex A).
fn wk() -> [Analog; 4] {
    let w = |f: f64| 2.0 * std::f64::consts::PI * f;
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let (q4, q5, q6) = (0.63, 0.91, 0.91);
    let r2 = std::f64::consts::SQRT_2;
    [
        Analog {
            b: [0.0, 0.0, 1.0],
            a: [w1 * w1, r2 * w1, 1.0],
            warp: w1,
        },
        Analog {
            b: [w2 * w2, 0.0, 0.0],
            a: [w2 * w2, r2 * w2, 1.0],
            warp: w2,
        },
        // (1 + s/ω3)/(1 + s/(Q4 ω4) + s²/ω4²)
        Analog {
            b: [1.0, 1.0 / w3, 0.0],
            a: [1.0, 1.0 / (q4 * w4), 1.0 / (w4 * w4)],
            warp: w4,
        },
        // (1 + s/(Q5 ω5) + s²/ω5²)/(1 + s/(Q6 ω6) + s²/ω6²) · (ω5/ω6)²
        Analog {
            b: [
                (w5 / w6).powi(2),
                (w5 / w6).powi(2) / (q5 * w5),
                (w5 / w6).powi(2) / (w5 * w5),
            ],
            a: [1.0, 1.0 / (q6 * w6), 1.0 / (w6 * w6)],
            warp: w6,
        },
    ]
}

/// |Wk(j 2π f)|: the analog weighting, for checks.
pub fn wk_gain(f: f64) -> f64 {
    let s = num(0.0, 2.0 * std::f64::consts::PI * f);
    wk().iter().fold(1.0, |g, sec| {
        let n = add(
            add(scale(mul(s, s), sec.b[2]), scale(s, sec.b[1])),
            num(sec.b[0], 0.0),
        );
        let d = add(
            add(scale(mul(s, s), sec.a[2]), scale(s, sec.a[1])),
            num(sec.a[0], 0.0),
        );
        g * (n.0.hypot(n.1) / d.0.hypot(d.1))
    })
}

type Complex = (f64, f64);
fn num(re: f64, im: f64) -> Complex {
    (re, im)
}
fn add(a: Complex, b: Complex) -> Complex {
    (a.0 + b.0, a.1 + b.1)
}
fn mul(a: Complex, b: Complex) -> Complex {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn scale(a: Complex, k: f64) -> Complex {
    (a.0 * k, a.1 * k)
}

/// Wk-filter `x` sampled at `dt` (zero initial state).
pub fn wk_filter(x: &[f64], dt: f64) -> Vec<f64> {
    let mut y = x.to_vec();
    for sec in wk() {
        // Bilinear transform s = c (1 − z⁻¹)/(1 + z⁻¹), pre-warped at the section's frequency (kept
        // below Nyquist).
        let w = sec.warp.min(0.9 * std::f64::consts::PI / dt);
        let c = w / (w * dt / 2.0).tan();
        let (b, a) = (sec.b, sec.a);
        let n = [
            b[2] * c * c + b[1] * c + b[0],
            2.0 * (b[0] - b[2] * c * c),
            b[2] * c * c - b[1] * c + b[0],
        ];
        let d = [
            a[2] * c * c + a[1] * c + a[0],
            2.0 * (a[0] - a[2] * c * c),
            a[2] * c * c - a[1] * c + a[0],
        ];
        let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
        for v in y.iter_mut() {
            let x0 = *v;
            let out = (n[0] * x0 + n[1] * x1 + n[2] * x2 - d[1] * y1 - d[2] * y2) / d[0];
            (x2, x1, y2, y1) = (x1, x0, y1, out);
            *v = out;
        }
    }
    y
}

/// Ride metrics of uniformly sampled accelerations (`dt` apart).
pub fn ride(sprung: &[f64], seat: &[f64], dt: f64) -> Ride {
    Ride {
        sprung_rms: rms(sprung),
        seat_rms: rms(seat),
        seat_rms_wk: rms(&wk_filter(seat, dt)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wk_filter_reproduces_the_analog_weighting() {
        // ISO 2631-1 Table 3 values of Wk (×1000): 1 Hz 482, 5 Hz 1036 (±about 1 %).
        assert!((wk_gain(1.0) - 0.482).abs() < 0.01, "{}", wk_gain(1.0));
        assert!((wk_gain(5.0) - 1.036).abs() < 0.012, "{}", wk_gain(5.0));
        let dt = 1e-3;
        for f in [0.5, 1.0, 4.0, 8.0, 16.0] {
            let x: Vec<f64> = (0..40_000)
                .map(|k| (2.0 * std::f64::consts::PI * f * k as f64 * dt).sin())
                .collect();
            let y = wk_filter(&x, dt);
            let gain = rms(&y[20_000..]) / rms(&x[20_000..]);
            assert!(
                (gain / wk_gain(f) - 1.0).abs() < 0.02,
                "{f} Hz: {gain} vs {}",
                wk_gain(f)
            );
        }
    }
}
