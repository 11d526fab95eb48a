//! Signal analysis shared by the tests, the validation report and the metrics: a Welch PSD estimate at
//! chosen frequencies and a zero-crossing frequency estimate.

/// One-sided PSD estimate of `x` (sample spacing `dx`) at frequency `f` (cycles per unit of x):
/// Hann-windowed periodograms of non-overlapping segments of `segment` samples, averaged (Welch). The
/// window keeps a steep spectrum (such as a road's n⁻²) from leaking upward.
pub fn psd(x: &[f64], dx: f64, f: f64, segment: usize) -> f64 {
    let tau = 2.0 * std::f64::consts::PI;
    let window: Vec<f64> = (0..segment)
        .map(|k| 0.5 - 0.5 * (tau * k as f64 / segment as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let segments = x.len() / segment;
    if segments == 0 {
        return f64::NAN;
    }
    let mut sum = 0.0;
    for seg in x.chunks_exact(segment) {
        let mean = seg.iter().sum::<f64>() / segment as f64;
        let (mut re, mut im) = (0.0, 0.0);
        for (k, (&v, &w)) in seg.iter().zip(&window).enumerate() {
            let (s, c) = (tau * f * k as f64 * dx).sin_cos();
            re += (v - mean) * w * c;
            im -= (v - mean) * w * s;
        }
        sum += 2.0 * dx * (re * re + im * im) / power;
    }
    sum / segments as f64
}

/// [`psd`] averaged over seven frequencies within ±3 % of `f`: one segment-averaged periodogram bin
/// scatters by about 1/√segments, the band average by a third of that.
pub fn band_psd(x: &[f64], dx: f64, f: f64, segment: usize) -> f64 {
    (-3..=3)
        .map(|j| psd(x, dx, f * (1.0 + 0.01 * f64::from(j)), segment))
        .sum::<f64>()
        / 7.0
}

/// Mean frequency of `x` (spacing `dt`) from its upward crossings of its mean, interpolated linearly;
/// NaN with fewer than two crossings.
pub fn crossing_frequency(x: &[f64], dt: f64) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    let times: Vec<f64> = x
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] - mean <= 0.0 && w[1] - mean > 0.0)
        .map(|(i, w)| (i as f64 + (mean - w[0]) / (w[1] - w[0])) * dt)
        .collect();
    match (times.first(), times.last()) {
        (Some(a), Some(b)) if times.len() > 1 => (times.len() - 1) as f64 / (b - a),
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn known_signals() {
        let dt = 1e-3;
        let x: Vec<f64> = (0..20_000)
            .map(|k| (2.0 * std::f64::consts::PI * 3.3 * k as f64 * dt).sin())
            .collect();
        assert!((super::crossing_frequency(&x, dt) - 3.3).abs() < 1e-3);
        // White noise of variance σ² sampled at dx has one-sided PSD 2 σ² dx.
        let mut state = 1u64;
        let noise: Vec<f64> = (0..1 << 16)
            .map(|_| {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 12f64.sqrt()
            })
            .collect();
        let level = super::psd(&noise, 0.01, 7.0, 1024);
        assert!((level / 0.02 - 1.0).abs() < 0.15, "{level}");
    }
}
