//! Time integration of the model's ODE over one interval: classical fixed-step RK4, or the
//! Dormand–Prince 5(4) embedded pair with error control (Dormand & Prince 1980; the coefficients,
//! the error norm, the step-size controller and the starting step follow Hairer, Nørsett & Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., §II.4–II.5). RK4 lands exactly on the
//! interval's end. Dormand–Prince takes the steps its error control chooses, which may pass the
//! interval's end but never the caller's `stop` (the next event: no step straddles a kink of the
//! inputs, docs/model.md §8), and gives the state anywhere inside its last step by the method's
//! continuous extension (Hairer et al. §II.6, dense output of order 4): the solution does not depend
//! on where the caller asks for it.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// The right-hand side ẋ = f(t, x).
pub trait System<const N: usize> {
    /// ẋ at `(t, x)`.
    fn derivative(&mut self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N>;

    /// Each state's nominal magnitude: the error control is relative to
    /// `nominal + |x|`, so the tolerance is relative for large values and a fraction of the nominal
    /// one near zero (FMI's `nominal` attribute plays this role for model-exchange states).
    fn nominal(&self) -> SVector<f64, N> {
        SVector::repeat(1.0)
    }
}

impl<F, const N: usize> System<N> for F
where
    F: FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
{
    fn derivative(&mut self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self(t, x)
    }
}

/// The integration method and, for the adaptive one, the step it will try next.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Method {
    /// Classical RK4 with equal steps of at most `step`.
    Rk4 {
        /// Largest step, s.
        step: f64,
    },
    /// Dormand–Prince 5(4) with relative and absolute tolerance `tolerance` per state.
    Dopri5 {
        /// Local error tolerance (relative and absolute).
        tolerance: f64,
        /// Largest step, s.
        max_step: f64,
        /// The step the controller proposed last (carried across intervals), s.
        next: Option<f64>,
    },
}

/// Why an interval was not completed.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure<E> {
    /// More steps than the budget allowed.
    Budget {
        /// The budget, steps.
        steps: u64,
        /// Where the integration stood, s.
        at: f64,
    },
    /// The adaptive step fell below the resolution of the clock: the solution is not smooth there.
    Underflow {
        /// Where, s.
        at: f64,
    },
    /// The caller's `accept` refused a step (divergence).
    Stopped(E),
}

/// One accepted step, for the caller's bookkeeping.
pub struct Accepted<'a, const N: usize> {
    /// Start of the step, s.
    pub t0: f64,
    /// State at the start.
    pub x0: &'a SVector<f64, N>,
    /// End of the step, s.
    pub t1: f64,
    /// State at the end (the system's last derivative call was at `(t1, x1)`, for both methods).
    pub x1: &'a SVector<f64, N>,
}

/// One accepted Dormand–Prince step and its continuous extension: x(t0 + θh), θ ∈ [0, 1], from
/// the coefficients of Hairer et al. §II.6 (the dense output of DOPRI5), fourth order, equal to the
/// step's ends at θ = 0 and 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DenseStep<const N: usize> {
    /// Start of the step, s.
    pub t0: f64,
    /// Its length, s.
    pub h: f64,
    /// The interpolant's coefficients (Hairer's rcont1–5).
    r: [SVector<f64, N>; 5],
}

impl<const N: usize> DenseStep<N> {
    /// End of the step, s.
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// The state at `t` inside the step.
    pub fn at(&self, t: f64) -> SVector<f64, N> {
        let theta = ((t - self.t0) / self.h).clamp(0.0, 1.0);
        let rest = 1.0 - theta;
        let r = &self.r;
        r[0] + (r[1] + (r[2] + (r[3] + r[4] * rest) * theta) * rest) * theta
    }
}

/// Where the integration stands: its time and state, ẋ there when known (first same as last; only
/// while the inputs are the ones it was evaluated with), and the last accepted adaptive step, to
/// interpolate inside it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Frontier<const N: usize> {
    /// Time, s.
    pub t: f64,
    /// State.
    pub x: SVector<f64, N>,
    /// ẋ at (t, x).
    pub fsal: Option<SVector<f64, N>>,
    /// The last accepted Dormand–Prince step, ending at `t`.
    pub last: Option<DenseStep<N>>,
}

impl<const N: usize> Frontier<N> {
    /// A frontier at `(t, x)` with nothing known about ẋ.
    pub fn at(t: f64, x: SVector<f64, N>) -> Frontier<N> {
        Frontier {
            t,
            x,
            fsal: None,
            last: None,
        }
    }

    /// The state at `t`: the frontier's own within `within` of it, else interpolated when `t` is
    /// behind it within its last step (`None` outside what the frontier knows).
    pub fn state_at(&self, t: f64, within: f64) -> Option<SVector<f64, N>> {
        if (t - self.t).abs() <= within {
            return Some(self.x);
        }
        self.last
            .as_ref()
            .filter(|_| self.knows(t, 0.0))
            .map(|d| d.at(t))
    }

    /// Whether [`Frontier::state_at`] has the state at `t`, without interpolating it.
    pub fn knows(&self, t: f64, within: f64) -> bool {
        (t - self.t).abs() <= within || self.last.as_ref().is_some_and(|d| t >= d.t0 && t <= self.t)
    }
}

/// The smallest step the adaptive method may take at `t`: a few ulps of the clock.
fn min_step(t: f64) -> f64 {
    64.0 * f64::EPSILON * t.abs().max(1.0)
}

impl Method {
    /// The fewest steps any interval of length `h` needs (the budget check before any work).
    pub fn least_steps(&self, h: f64) -> f64 {
        match *self {
            Method::Rk4 { step } => (h / step).ceil(),
            Method::Dopri5 { max_step, .. } => (h / max_step).ceil(),
        }
    }

    /// Advance `frontier` until it reaches `t1`: RK4 exactly to `t1`; Dormand–Prince to `t1` or
    /// past it, never past `stop` (≥ `t1`; a step that would end within a sliver of it ends on it).
    /// `accept` sees every step before it is taken and may refuse it, which stops the integration;
    /// `budget` is decremented by every step tried (accepted or rejected) and the integration fails
    /// when it would go below zero. On failure the frontier holds the last accepted state.
    ///
    /// The frontier's `fsal` is ẋ at its state when the caller knows it (the last evaluation, the
    /// inputs unchanged since); on success it holds ẋ at the new state, else `None`. Reusing it
    /// saves one evaluation and changes no bit of the result.
    pub fn advance<S: System<N>, E, const N: usize>(
        &mut self,
        sys: &mut S,
        frontier: &mut Frontier<N>,
        t1: f64,
        stop: f64,
        budget: &mut u64,
        mut accept: impl FnMut(&mut S, Accepted<'_, N>) -> Result<(), E>,
    ) -> Result<(), Failure<E>> {
        let known = frontier.fsal.take();
        let total = *budget;
        let mut spend = |at: f64| {
            if *budget == 0 {
                Err(Failure::Budget { steps: total, at })
            } else {
                *budget -= 1;
                Ok(())
            }
        };
        let t0 = frontier.t;
        match self {
            Method::Rk4 { step } => {
                frontier.last = None;
                let x = &mut frontier.x;
                let n = (((t1 - t0) / *step) * (1.0 - 1e-9)).ceil().max(1.0);
                let n = n as u64;
                let h = (t1 - t0) / n as f64;
                let mut k1 = known.unwrap_or_else(|| sys.derivative(t0, x));
                for k in 0..n {
                    let ta = t0 + k as f64 * h;
                    spend(ta)?;
                    let tb = if k + 1 == n {
                        t1
                    } else {
                        t0 + (k + 1) as f64 * h
                    };
                    let next = rk4_from(sys, ta, x, &k1, tb - ta);
                    // ẋ at the new state: the next step's first stage, and what `accept` checks.
                    let k_next = sys.derivative(tb, &next);
                    accept(
                        sys,
                        Accepted {
                            t0: ta,
                            x0: x,
                            t1: tb,
                            x1: &next,
                        },
                    )
                    .map_err(Failure::Stopped)?;
                    *x = next;
                    frontier.t = tb;
                    k1 = k_next;
                }
                frontier.fsal = Some(k1);
                Ok(())
            }
            Method::Dopri5 {
                tolerance,
                max_step,
                next,
            } => {
                let (tol, hmax) = (*tolerance, *max_step);
                let mut t = t0;
                let mut k1 = known.unwrap_or_else(|| sys.derivative(t, &frontier.x));
                let mut h =
                    next.unwrap_or_else(|| initial_step(sys, t, &frontier.x, &k1, tol, hmax));
                let mut rejected = false;
                while t1 - t > min_step(t1) {
                    spend(t)?;
                    h = h.min(hmax);
                    // Never past `stop`; stretch a step that would leave a sliver before it.
                    let last = t + h >= stop - min_step(stop) * 1e3;
                    let step = if last { stop - t } else { h };
                    let x = &frontier.x;
                    let s = dopri5_step(sys, t, x, &k1, step, tol);
                    if s.err <= 1.0 {
                        let t_new = if last { stop } else { t + step };
                        accept(
                            sys,
                            Accepted {
                                t0: t,
                                x0: x,
                                t1: t_new,
                                x1: &s.x,
                            },
                        )
                        .map_err(Failure::Stopped)?;
                        frontier.last = Some(s.dense(t, x, &k1, step));
                        frontier.x = s.x;
                        t = t_new;
                        frontier.t = t;
                        k1 = s.k[4];
                        let grow = if rejected { 1.0 } else { 5.0 };
                        let proposed = step * controller(s.err).min(grow);
                        // A step clipped to land on `stop` does not shrink the next one.
                        if !last || proposed > h {
                            h = proposed;
                        }
                        rejected = false;
                    } else {
                        // Not finite (the state blew up) or too large: shrink and retry.
                        h = if s.err.is_finite() {
                            step * controller(s.err)
                        } else {
                            step * 0.2
                        };
                        rejected = true;
                        if h < min_step(t) {
                            return Err(Failure::Underflow { at: t });
                        }
                    }
                }
                *next = Some(h);
                frontier.fsal = Some(k1);
                Ok(())
            }
        }
    }
}

/// The step-size factor for a scaled error `err` (safety 0.9, exponent 1/5, within [0.2, 5]).
fn controller(err: f64) -> f64 {
    if err <= 0.0 {
        5.0
    } else {
        (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
    }
}

/// Hairer's scaled RMS norm: each component against tol·(nominal + max(|a|, |b|)).
fn scaled_norm<const N: usize>(
    e: &SVector<f64, N>,
    a: &SVector<f64, N>,
    b: &SVector<f64, N>,
    nominal: &SVector<f64, N>,
    tol: f64,
) -> f64 {
    let sum: f64 = (0..N)
        .map(|i| {
            let sk = tol * (nominal[i] + a[i].abs().max(b[i].abs()));
            (e[i] / sk).powi(2)
        })
        .sum();
    (sum / N as f64).sqrt()
}

/// The starting step (Hairer et al. §II.4, "automatic step size control", starting step size).
fn initial_step<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    x: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    tol: f64,
    hmax: f64,
) -> f64 {
    let nominal = sys.nominal();
    let d0 = scaled_norm(x, x, x, &nominal, tol);
    let d1 = scaled_norm(f0, x, x, &nominal, tol);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(hmax);
    let x1 = x + f0 * h0;
    let f1 = sys.derivative(t + h0, &x1);
    let d2 = scaled_norm(&(f1 - f0), x, x, &nominal, tol) / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    (100.0 * h0).min(h1).min(hmax)
}

/// One classical RK4 step.
pub fn rk4<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    x: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    let k1 = sys.derivative(t, x);
    rk4_from(sys, t, x, &k1, h)
}

/// One classical RK4 step with ẋ = `k1` at `(t, x)` already known.
fn rk4_from<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    x: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    let k2 = sys.derivative(t + h / 2.0, &(x + k1 * (h / 2.0)));
    let k3 = sys.derivative(t + h / 2.0, &(x + k2 * (h / 2.0)));
    let k4 = sys.derivative(t + h, &(x + k3 * h));
    x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

/// One Dormand–Prince step's result: the 5th-order solution, the stages k3–k7 (k7 = ẋ at the
/// solution, first same as last) and the scaled norm of the embedded error estimate.
struct Dopri5Step<const N: usize> {
    x: SVector<f64, N>,
    k: [SVector<f64, N>; 5],
    err: f64,
}

impl<const N: usize> Dopri5Step<N> {
    /// The continuous extension of the step of length `h` from `(t, x0)` with ẋ = `k1` there
    /// (Hairer et al. §II.6: the coefficients d_i of DOPRI5's dense output).
    fn dense(&self, t: f64, x0: &SVector<f64, N>, k1: &SVector<f64, N>, h: f64) -> DenseStep<N> {
        const D: [f64; 6] = [
            -12715105075.0 / 11282082432.0,
            87487479700.0 / 32700410799.0,
            -10690763975.0 / 1880347072.0,
            701980252875.0 / 199316789632.0,
            -1453857185.0 / 822651844.0,
            69997945.0 / 29380423.0,
        ];
        let [k3, k4, k5, k6, k7] = &self.k;
        let r2 = self.x - *x0;
        let r3 = k1 * h - r2;
        let r4 = r2 - k7 * h - r3;
        let r5 = (k1 * D[0] + k3 * D[1] + k4 * D[2] + k5 * D[3] + k6 * D[4] + k7 * D[5]) * h;
        DenseStep {
            t0: t,
            h,
            r: [*x0, r2, r3, r4, r5],
        }
    }
}

/// One Dormand–Prince step of length `h` from `(t, x)` with ẋ = `k1` there.
fn dopri5_step<S: System<N>, const N: usize>(
    sys: &mut S,
    t: f64,
    x: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    tol: f64,
) -> Dopri5Step<N> {
    let k2 = sys.derivative(t + h / 5.0, &(x + k1 * (h / 5.0)));
    let k3 = sys.derivative(
        t + 3.0 * h / 10.0,
        &(x + (k1 * (3.0 / 40.0) + k2 * (9.0 / 40.0)) * h),
    );
    let k4 = sys.derivative(
        t + 4.0 * h / 5.0,
        &(x + (k1 * (44.0 / 45.0) - k2 * (56.0 / 15.0) + k3 * (32.0 / 9.0)) * h),
    );
    let k5 = sys.derivative(
        t + 8.0 * h / 9.0,
        &(x + (k1 * (19372.0 / 6561.0) - k2 * (25360.0 / 2187.0) + k3 * (64448.0 / 6561.0)
            - k4 * (212.0 / 729.0))
            * h),
    );
    let k6 = sys.derivative(
        t + h,
        &(x + (k1 * (9017.0 / 3168.0) - k2 * (355.0 / 33.0)
            + k3 * (46732.0 / 5247.0)
            + k4 * (49.0 / 176.0)
            - k5 * (5103.0 / 18656.0))
            * h),
    );
    let x_new = x
        + (k1 * (35.0 / 384.0) + k3 * (500.0 / 1113.0) + k4 * (125.0 / 192.0)
            - k5 * (2187.0 / 6784.0)
            + k6 * (11.0 / 84.0))
            * h;
    let k7 = sys.derivative(t + h, &x_new);
    let e = (k1 * (71.0 / 57600.0) - k3 * (71.0 / 16695.0) + k4 * (71.0 / 1920.0)
        - k5 * (17253.0 / 339200.0)
        + k6 * (22.0 / 525.0)
        - k7 * (1.0 / 40.0))
        * h;
    let err = scaled_norm(&e, x, &x_new, &sys.nominal(), tol);
    Dopri5Step {
        x: x_new,
        k: [k3, k4, k5, k6, k7],
        err: if err.is_nan() { f64::INFINITY } else { err },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type V2 = SVector<f64, 2>;

    /// Undamped oscillator ẍ = −ω² x with x(0) = 1: x(t) = cos ωt.
    fn oscillator(w: f64) -> impl FnMut(f64, &V2) -> V2 {
        move |_, x| V2::new(x[1], -w * w * x[0])
    }

    fn ok(_: &mut impl FnMut(f64, &V2) -> V2, _: Accepted<'_, 2>) -> Result<(), ()> {
        Ok(())
    }

    /// x at `t1` after `intervals` equal intervals, each landing on its end, and the steps tried.
    fn run(method: Method, t1: f64, intervals: usize) -> (V2, u64) {
        let mut m = method;
        let mut frontier = Frontier::at(0.0, V2::new(1.0, 0.0));
        let mut budget = 10_000_000;
        let start = budget;
        let mut f = oscillator(3.0);
        for k in 0..intervals {
            let b = t1 * (k + 1) as f64 / intervals as f64;
            m.advance(&mut f, &mut frontier, b, b, &mut budget, ok)
                .unwrap_or_else(|e| panic!("{e:?}"));
        }
        (frontier.x, start - budget)
    }

    #[test]
    fn rk4_converges_at_fourth_order() {
        let exact = (3.0f64 * 2.0).cos();
        let err = |h: f64| (run(Method::Rk4 { step: h }, 2.0, 1).0[0] - exact).abs();
        let order = (err(0.01) / err(0.005)).log2();
        assert!((order - 4.0).abs() < 0.1, "order {order}");
    }

    #[test]
    fn dopri5_meets_its_tolerance_and_its_error_falls_with_it() {
        let exact = (3.0f64 * 10.0).cos();
        let mut last = f64::INFINITY;
        for tol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let method = Method::Dopri5 {
                tolerance: tol,
                max_step: 1.0,
                next: None,
            };
            let (x, steps) = run(method, 10.0, 7);
            let err = (x[0] - exact).abs();
            // Global error within a modest multiple of the local tolerance over 5 periods.
            assert!(
                err < 200.0 * tol,
                "tol {tol}: error {err:e} in {steps} steps"
            );
            assert!(err < last, "tol {tol}: error {err:e} did not fall");
            last = err;
        }
    }

    #[test]
    fn dopri5_lands_exactly_on_each_interval_end_and_carries_its_step() {
        let mut m = Method::Dopri5 {
            tolerance: 1e-6,
            max_step: 0.5,
            next: None,
        };
        let mut f = oscillator(1.0);
        let mut frontier = Frontier::at(0.0, V2::new(1.0, 0.0));
        let mut budget = 1000;
        let mut ends = Vec::new();
        m.advance(&mut f, &mut frontier, 0.3, 0.3, &mut budget, |_, s| {
            ends.push(s.t1);
            Ok::<(), ()>(())
        })
        .unwrap_or_else(|e| panic!("{e:?}"));
        assert_eq!(ends.last().copied(), Some(0.3));
        assert_eq!(frontier.t, 0.3);
        assert!(matches!(m, Method::Dopri5 { next: Some(h), .. } if h > 0.0 && h <= 0.5));
    }

    #[test]
    fn reusing_the_last_stage_changes_no_bit() {
        let run = |reuse: bool| {
            let mut m = Method::Dopri5 {
                tolerance: 1e-8,
                max_step: 0.5,
                next: None,
            };
            let mut f = oscillator(2.0);
            let mut frontier = Frontier::at(0.0, V2::new(1.0, 0.0));
            let mut budget = 100_000;
            for k in 0..50 {
                let b = (k + 1) as f64 * 0.1;
                if !reuse {
                    frontier.fsal = None;
                }
                m.advance(&mut f, &mut frontier, b, b, &mut budget, ok)
                    .unwrap_or_else(|e| panic!("{e:?}"));
            }
            (frontier.x, budget)
        };
        let (with, without) = (run(true), run(false));
        assert_eq!(with.0, without.0);
        assert!(with.1 == without.1);
    }

    #[test]
    fn a_budget_stops_the_integration() {
        let mut m = Method::Rk4 { step: 1e-3 };
        let mut f = oscillator(1.0);
        let mut frontier = Frontier::at(0.0, V2::new(1.0, 0.0));
        let mut budget = 10;
        let r = m.advance(&mut f, &mut frontier, 1.0, 1.0, &mut budget, ok);
        assert_eq!(
            r,
            Err(Failure::Budget {
                steps: 10,
                at: 0.01
            })
        );
        assert!((frontier.x[0] - 0.01f64.cos()).abs() < 1e-12);
    }

    #[test]
    fn a_blow_up_is_an_underflow_not_a_hang() {
        // ẋ = x² from x(0) = 1 blows up at t = 1.
        let mut m = Method::Dopri5 {
            tolerance: 1e-6,
            max_step: 0.1,
            next: None,
        };
        let mut f = |_: f64, x: &SVector<f64, 1>| SVector::<f64, 1>::new(x[0] * x[0]);
        let mut frontier = Frontier::at(0.0, SVector::<f64, 1>::new(1.0));
        let mut budget = 1_000_000;
        let r = m.advance(&mut f, &mut frontier, 2.0, 2.0, &mut budget, |_, _| {
            Ok::<(), ()>(())
        });
        match r {
            Err(Failure::Underflow { at }) | Err(Failure::Budget { at, .. }) => {
                assert!((at - 1.0).abs() < 1e-3, "at {at}")
            }
            other => panic!("{other:?}"),
        }
    }

    /// The continuous extension against the exact solution: inside one step from the exact state
    /// its error falls as h⁵ (a fourth-order interpolant), and it meets the step's ends exactly.
    #[test]
    fn the_dense_output_is_fourth_order_and_meets_the_steps_ends() {
        let w = 3.0;
        let exact = |t: f64| (w * t).cos();
        let error = |h: f64| {
            let mut f = oscillator(w);
            let t0 = 0.4;
            let x0 = V2::new(exact(t0), -w * (w * t0).sin());
            let k1 = f(t0, &x0);
            let s = dopri5_step(&mut f, t0, &x0, &k1, h, 1.0);
            let d = s.dense(t0, &x0, &k1, h);
            assert_eq!(d.at(t0), x0);
            assert!((d.at(t0 + h) - s.x).amax() <= 1e-15);
            (0..=8)
                .map(|i| {
                    let t = t0 + h * f64::from(i) / 8.0;
                    (d.at(t)[0] - exact(t)).abs()
                })
                .fold(0.0, f64::max)
        };
        let order = (error(0.02) / error(0.01)).log2();
        assert!((order - 5.0).abs() < 0.3, "local order {order}");
    }

    /// Steps chosen by the error control alone: asked for a grid of points with `stop` far ahead,
    /// the integration takes the same steps whatever the grid, and the state it gives at each point
    /// (interpolated) is the exact solution to the tolerance.
    #[test]
    fn the_solution_does_not_depend_on_where_it_is_asked_for() {
        let tol = 1e-8;
        let run = |points: usize| {
            let mut m = Method::Dopri5 {
                tolerance: tol,
                max_step: 1.0,
                next: None,
            };
            let mut f = oscillator(3.0);
            let mut frontier = Frontier::at(0.0, V2::new(1.0, 0.0));
            let mut budget = 100_000;
            let mut ends = Vec::new();
            let mut worst = 0.0f64;
            for k in 1..=points {
                let t = 5.0 * k as f64 / points as f64;
                m.advance(&mut f, &mut frontier, t, 100.0, &mut budget, |_, s| {
                    ends.push(s.t1);
                    Ok::<(), ()>(())
                })
                .unwrap_or_else(|e| panic!("{e:?}"));
                assert!(frontier.t >= t && frontier.t <= 100.0);
                let x = frontier
                    .state_at(t, 0.0)
                    .unwrap_or_else(|| panic!("{t} not covered"));
                worst = worst.max((x[0] - (3.0 * t).cos()).abs());
            }
            (ends, worst)
        };
        let (coarse, e1) = run(7);
        let (fine, e2) = run(500);
        let common = coarse.len().min(fine.len());
        assert!(common > 20);
        assert_eq!(coarse[..common], fine[..common]);
        assert!(e1 < 200.0 * tol && e2 < 200.0 * tol, "{e1:e} {e2:e}");
    }

    #[test]
    fn no_step_passes_the_stop() {
        let mut m = Method::Dopri5 {
            tolerance: 1e-4,
            max_step: 1.0,
            next: None,
        };
        let mut f = oscillator(1.0);
        let mut frontier = Frontier::at(0.0, V2::new(1.0, 0.0));
        let mut budget = 1000;
        m.advance(&mut f, &mut frontier, 0.25, 0.7, &mut budget, ok)
            .unwrap_or_else(|e| panic!("{e:?}"));
        m.advance(&mut f, &mut frontier, 0.7, 0.7, &mut budget, ok)
            .unwrap_or_else(|e| panic!("{e:?}"));
        assert_eq!(frontier.t, 0.7);
    }
}
