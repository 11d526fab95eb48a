//! Ride comfort as ISO 2631-1:1997 defines it for a seated person's vertical vibration: the
//! acceleration weighted by Wk (Annex A), integrated with the model as a continuous filter, so its
//! running RMS is an FMU output like any other. The sections are `metrics::ride::wk_sections`
//! (one definition for the FMU and for `kingpin simulate --metrics`), each in controllable canonical
//! form. The 100 Hz low-pass band limit is left out: it is unity to 0.2 % below 10 Hz, where the
//! model's accelerations live, and its 628 rad/s poles would hold an explicit integrator to
//! millisecond steps in every manoeuvre.

use crate::model::lanes::Lane;

/// Filter states per weighted signal: three second-order sections.
pub const STATES: usize = 6;

/// The sections used: the 0.4 Hz high-pass band limit, the a–v transition and the upward step.
fn sections() -> [([f64; 3], [f64; 3]); 3] {
    let [high, _band_limit_100_hz, transition, step] = metrics::ride::wk_sections();
    [high, transition, step]
}

/// |W(j2πf)|² of this filter (the sections [`wk`] integrates) at `f` Hz: the weighting the
/// stationary ride response applies in the frequency domain, so that it and the running RMS
/// outputs weight alike.
pub fn gain_squared(f: f64) -> f64 {
    let s = nalgebra::Complex::new(0.0, 2.0 * std::f64::consts::PI * f);
    sections()
        .iter()
        .map(|(b, a)| ((b[2] * s + b[1]) * s + b[0]) / ((a[2] * s + a[1]) * s + a[0]))
        .product::<nalgebra::Complex<f64>>()
        .norm_sqr()
}

/// The filter states' rates for input `u` (m/s²), and the weighted acceleration: for one signal
/// (`f64`), or for two at once ([`crate::model::lanes::Pair`]: the body's and the seat's, each
/// lane doing its own filter's scalar operations).
#[inline(always)]
pub fn wk<L: Lane>(q: &[L; STATES], u: L) -> ([L; STATES], L) {
    let mut dq = [L::default(); STATES];
    let mut input = u;
    for (k, (a, c)) in canonical().iter().enumerate() {
        let (x1, x2) = (q[2 * k], q[2 * k + 1]);
        let [a0, a1, a2, c0, c1, c2] = [a[0], a[1], a[2], c[0], c[1], c[2]].map(L::splat);
        dq[2 * k] = x2;
        dq[2 * k + 1] = (input - a0 * x1 - a1 * x2) / a2;
        input = c0 * x1 + c1 * x2 + c2 * input;
    }
    (dq, input)
}

/// Each section (b2 s² + b1 s + b0)/(a2 s² + a1 s + a0) in controllable canonical form, x1′ = x2,
/// x2′ = (u − a0 x1 − a1 x2)/a2, y = c0 x1 + c1 x2 + c2 u with c = (b0 − b2 a0/a2, b1 − b2 a1/a2,
/// b2/a2): the denominators and the output row, worked out once (the filter runs in every
/// derivative call).
fn canonical() -> &'static [([f64; 3], [f64; 3]); 3] {
    static CANONICAL: std::sync::OnceLock<[([f64; 3], [f64; 3]); 3]> = std::sync::OnceLock::new();
    CANONICAL.get_or_init(|| {
        sections().map(|(b, a)| {
            let c = [
                b[0] - b[2] * a[0] / a[2],
                b[1] - b[2] * a[1] / a[2],
                b[2] / a[2],
            ];
            (a, c)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_continuous_filter_has_the_standard_gain() {
        // A sine through the filter (RK4 at 0.1 ms), after the transient: its gain against
        // metrics::ride::wk_gain, which includes the 100 Hz band limit (unity here to 0.2 %).
        for f in [0.5, 1.0, 5.0, 8.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let dt = 1e-4;
            let mut q = [0.0; STATES];
            let (mut peak, mut t) = (0.0f64, 0.0);
            let settle = 20.0f64.max(8.0 / f);
            while t < settle + 2.0 / f {
                let step = |q: &[f64; STATES], t: f64| wk(q, libm::sin(w * t)).0;
                let k1 = step(&q, t);
                let add = |q: &[f64; STATES], k: &[f64; STATES], h: f64| {
                    let mut r = *q;
                    for i in 0..STATES {
                        r[i] += h * k[i];
                    }
                    r
                };
                let k2 = step(&add(&q, &k1, dt / 2.0), t + dt / 2.0);
                let k3 = step(&add(&q, &k2, dt / 2.0), t + dt / 2.0);
                let k4 = step(&add(&q, &k3, dt), t + dt);
                for i in 0..STATES {
                    q[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
                t += dt;
                if t > settle {
                    peak = peak.max(wk(&q, libm::sin(w * t)).1.abs());
                }
            }
            let want = metrics::ride::wk_gain(f);
            assert!(
                (peak / want - 1.0).abs() < 0.005,
                "{f} Hz: {peak} vs {want}"
            );
        }
    }
}
