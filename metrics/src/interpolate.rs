//! Event times between samples: where a sampled signal crosses a level and where it peaks, read from
//! the cubic through the four samples around the event, so a metric converges with the sampling step
//! instead of snapping to the grid. A cubic interpolant of a smooth signal is accurate to O(h⁴) in
//! value; a crossing's time to O(h⁴) and a peak's time to O(h³) (the error of the derivative's root).
//! Linear interpolation of a crossing would be O(h²), and the sampled maximum of a peak O(h).

/// A polynomial of degree ≤ 3 through up to four samples, in the local variable s = (t − t_ref)/scale.
#[derive(Debug, Clone, Copy)]
struct Cubic {
    t_ref: f64,
    scale: f64,
    /// Coefficients of 1, s, s², s³.
    c: [f64; 4],
}

impl Cubic {
    /// The interpolant through the samples `lo..hi` (one to four of them, distinct increasing times).
    fn through(t: &[f64], x: &[f64], lo: usize, hi: usize) -> Self {
        let t_ref = t[lo];
        let scale = if hi - lo > 1 { t[hi - 1] - t[lo] } else { 1.0 };
        let s: Vec<f64> = t[lo..hi].iter().map(|ti| (ti - t_ref) / scale).collect();
        // Newton's divided differences, then Horner's scheme expanded into the power basis.
        let mut d: Vec<f64> = x[lo..hi].to_vec();
        for k in 1..d.len() {
            for i in (k..d.len()).rev() {
                d[i] = (d[i] - d[i - 1]) / (s[i] - s[i - k]);
            }
        }
        let mut c = [0.0; 4];
        for k in (0..d.len()).rev() {
            // c ← c·(s − s_k) + d_k
            for j in (1..4).rev() {
                c[j] = c[j - 1] - s[k] * c[j];
            }
            c[0] = d[k] - s[k] * c[0];
        }
        Cubic { t_ref, scale, c }
    }

    fn at(&self, t: f64) -> f64 {
        let s = (t - self.t_ref) / self.scale;
        ((self.c[3] * s + self.c[2]) * s + self.c[1]) * s + self.c[0]
    }

    /// The largest value on `[a, b]` and where it is: at an end or at a root of the derivative.
    fn max_on(&self, a: f64, b: f64) -> (f64, f64) {
        let [_, c1, c2, c3] = self.c;
        // p'(s) = c1 + 2 c2 s + 3 c3 s²
        let (qa, qb, qc) = (3.0 * c3, 2.0 * c2, c1);
        let mut roots = Vec::with_capacity(2);
        if qa.abs() <= 1e-14 * (qb.abs() + qc.abs()) {
            if qb != 0.0 {
                roots.push(-qc / qb);
            }
        } else {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                // The cancellation-free pair of roots.
                let q = -0.5 * (qb + qb.signum() * disc.sqrt());
                roots.push(q / qa);
                if q != 0.0 {
                    roots.push(qc / q);
                }
            }
        }
        let candidates = roots
            .into_iter()
            .map(|s| self.t_ref + s * self.scale)
            .filter(|t| (a..=b).contains(t))
            .chain([a, b]);
        candidates.fold((a, self.at(a)), |best, t| {
            let v = self.at(t);
            if v > best.1 { (t, v) } else { best }
        })
    }
}

/// The window of four consecutive samples (fewer when there are fewer) that starts at `first`, kept
/// inside the signal.
fn window(n: usize, first: isize) -> (usize, usize) {
    let width = n.min(4);
    let lo = first.clamp(0, (n - width) as isize) as usize;
    (lo, lo + width)
}

/// The time in `[t[i − 1], t[i]]` where `x` reaches `level`, given that `x[i − 1]` and `x[i]` lie on
/// either side of it (or `x[i]` on it): the cubic through samples `i − 2 ..= i + 1` meets the level
/// there, found by bisection (the cubic passes through both ends, so the bracket holds).
pub fn crossing(t: &[f64], x: &[f64], i: usize, level: f64) -> f64 {
    let (lo, hi) = window(x.len(), i as isize - 2);
    let p = Cubic::through(t, x, lo, hi);
    let below = x[i - 1] < level;
    let (mut a, mut b) = (t[i - 1], t[i]);
    for _ in 0..64 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if (p.at(m) < level) == below {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The time and value of the peak around sample `i`, a sample no smaller than its neighbours: the
/// maximum over `[t[i − 1], t[i + 1]]` of the cubic through samples `i − 1`, `i`, `i + 1` and the
/// next one on the side the peak leans to. At either end of the signal, the sample itself.
pub fn peak(t: &[f64], x: &[f64], i: usize) -> (f64, f64) {
    if i == 0 || i + 1 >= x.len() {
        return (t[i], x[i]);
    }
    let first = if x[i + 1] >= x[i - 1] {
        i - 1
    } else {
        i.saturating_sub(2)
    };
    let (lo, hi) = window(x.len(), first as isize);
    let (tp, vp) = Cubic::through(t, x, lo, hi).max_on(t[i - 1], t[i + 1]);
    // A sampled value is a lower bound on the peak: the interpolant never reports less.
    if vp >= x[i] { (tp, vp) } else { (t[i], x[i]) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cubic_is_reproduced_exactly() {
        let f = |t: f64| 0.3 - 1.2 * t + 0.7 * t * t - 0.25 * t * t * t;
        let t = [0.1, 0.35, 0.6, 0.9, 1.3];
        let x: Vec<f64> = t.iter().map(|&v| f(v)).collect();
        let p = Cubic::through(&t, &x, 1, 5);
        for s in [0.4, 0.77, 1.1] {
            assert!((p.at(s) - f(s)).abs() < 1e-13, "{s}");
        }
    }

    #[test]
    fn crossings_and_peaks_of_a_sine_converge_with_the_step() {
        // sin on a grid offset from its events: crossing of 0.5 at π/6 + 1, peak at π/2 + 1.
        let errors = |h: f64| {
            let t: Vec<f64> = (0..((2.5 / h) as usize))
                .map(|k| 1.0 + k as f64 * h)
                .collect();
            let x: Vec<f64> = t.iter().map(|&v| (v - 1.0 + 0.0123).sin()).collect();
            let want_cross = std::f64::consts::FRAC_PI_6 - 0.0123 + 1.0;
            let i = (1..x.len())
                .find(|&i| x[i - 1] < 0.5 && x[i] >= 0.5)
                .unwrap_or(1);
            let c = crossing(&t, &x, i, 0.5);
            let k = (1..x.len() - 1)
                .find(|&k| x[k] >= x[k - 1] && x[k] >= x[k + 1])
                .unwrap_or(1);
            let (tp, vp) = peak(&t, &x, k);
            let want_peak = std::f64::consts::FRAC_PI_2 - 0.0123 + 1.0;
            (
                (c - want_cross).abs(),
                (tp - want_peak).abs(),
                (vp - 1.0).abs(),
            )
        };
        let (c1, p1, v1) = errors(0.05);
        let (c2, p2, v2) = errors(0.005);
        // Fourth order for the crossing and the peak value, at least third for the peak's time.
        assert!(c1 < 1e-5 && c2 < c1 * 1e-3, "crossing {c1:e} {c2:e}");
        assert!(p1 < 1e-4 && p2 < p1 * 1e-2, "peak time {p1:e} {p2:e}");
        assert!(v1 < 1e-6 && v2 < 1e-9, "peak value {v1:e} {v2:e}");
    }

    #[test]
    fn short_signals_fall_back_to_lower_orders() {
        let (t, x) = ([0.0, 1.0], [0.0, 2.0]);
        assert!((crossing(&t, &x, 1, 0.5) - 0.25).abs() < 1e-12);
        let (t, x) = ([0.0, 1.0, 2.0], [0.0, 1.0, 0.0]);
        let (tp, vp) = peak(&t, &x, 1);
        assert!((tp - 1.0).abs() < 1e-12 && (vp - 1.0).abs() < 1e-12);
        assert_eq!(peak(&t, &x, 2), (2.0, 0.0));
    }
}
