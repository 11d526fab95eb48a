//! Time integration of the model's ODE over one interval: classical fixed-step RK4, or an embedded
//! Runge–Kutta pair of orders 5(4) with error control: Tsitouras' pair (Ch. Tsitouras, "Runge–Kutta
//! pairs of order 5(4) satisfying only the first column simplifying assumption", *Computers &
//! Mathematics with Applications* 62(2), 2011, 770–775), the default, or Dormand–Prince's (Dormand &
//! Prince 1980). The error norm, the step-size controller and the starting step follow Hairer,
//! Nørsett & Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., §II.4–II.5. RK4 lands
//! exactly on the interval's end. A pair takes the steps its error control chooses, which may pass
//! the interval's end but never the caller's `stop` (the next event: no step straddles a kink of the
//! inputs, docs/model.md §8), and gives the state anywhere inside its last step by the pair's
//! continuous extension of order 4 (Hairer et al. §II.6; Tsitouras 2011 §3): the solution does not
//! depend on where the caller asks for it.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

mod pairs;

use pairs::{DOPRI5, TSIT5, Tableau};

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
    /// An embedded 5(4) pair with relative and absolute tolerance `tolerance` per state.
    Embedded {
        /// Which pair.
        pair: Pair,
        /// Local error tolerance (relative and absolute).
        tolerance: f64,
        /// Largest step, s.
        max_step: f64,
        /// The step the controller proposed last (carried across intervals), s.
        next: Option<f64>,
    },
}

/// The embedded pairs [`Method::Embedded`] offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Pair {
    /// Tsitouras 5(4) (2011): smaller error constants than Dormand–Prince's, so fewer steps at a
    /// tolerance (12 % fewer on the double lane change; 21 % more on the rough road, README §Speed).
    Tsit5,
    /// Dormand–Prince 5(4) (1980), the pair of DOPRI5, MATLAB's ode45 and SciPy's RK45.
    Dopri5,
}

impl Pair {
    /// The pair's coefficients.
    fn tableau(self) -> &'static Tableau {
        match self {
            Pair::Tsit5 => &TSIT5,
            Pair::Dopri5 => &DOPRI5,
        }
    }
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

/// One accepted step of a pair and its continuous extension x(t0 + θh) = x0 + h Σ_i b_i(θ) k_i,
/// θ ∈ [0, 1], fourth order, equal to the step's ends at θ = 0 and 1. It keeps the stages and
/// weighs them when asked: cheaper than the interpolant's coefficients when a step is asked for
/// fewer than four states, as at 10 ms communication points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DenseStep<const N: usize> {
    /// Start of the step, s.
    pub t0: f64,
    /// Its length, s.
    pub h: f64,
    /// The pair that took it.
    pair: Pair,
    /// The state at `t0`.
    x0: SVector<f64, N>,
    /// The stages.
    k: [SVector<f64, N>; 7],
}

impl<const N: usize> DenseStep<N> {
    /// End of the step, s.
    pub fn t1(&self) -> f64 {
        self.t0 + self.h
    }

    /// The state at `t` inside the step.
    pub fn at(&self, t: f64) -> SVector<f64, N> {
        let theta = ((t - self.t0) / self.h).clamp(0.0, 1.0);
        let d = &self.pair.tableau().d;
        let w: [f64; 7] = std::array::from_fn(|i| {
            self.h * theta * (d[i][0] + theta * (d[i][1] + theta * (d[i][2] + theta * d[i][3])))
        });
        let mut x = self.x0;
        for (w, k) in w.iter().zip(&self.k) {
            x.axpy(*w, k, 1.0);
        }
        x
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
    /// The last accepted step of a pair, ending at `t`.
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
            Method::Embedded { max_step, .. } => (h / max_step).ceil(),
        }
    }

    /// Advance `frontier` until it reaches `t1`: RK4 exactly to `t1`; a pair to `t1` or
    /// past it, never past `stop` (≥ `t1`; a step that would end within a sliver of it ends on it).
    /// `accept` sees every step before it is taken and may refuse it, which stops the integration;
    /// `budget` is decremented by every step tried (accepted or rejected) and the integration fails
    /// when it would go below zero. On failure the frontier holds the last accepted state, and no
    /// step to interpolate in.
    ///
    /// The frontier's `fsal` is ẋ at its state when the caller knows it (the last evaluation, the
    /// inputs unchanged since); on success it holds ẋ at the new state, else `None`. Reusing it
    /// saves one evaluation and changes no bit of the result.
    // Kept out of line (one call per interval): `scripts/bench-fmi` counts the instructions inside
    // it apart from the communication points'.
    #[inline(never)]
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
            Method::Embedded {
                pair,
                tolerance,
                max_step,
                next,
            } => {
                let k1 = known.unwrap_or_else(|| sys.derivative(t0, &frontier.x));
                let settings = (*pair, *tolerance, *max_step);
                let done = pair_steps(sys, frontier, k1, (t1, stop), settings, next, spend, accept);
                if done.is_err() {
                    // The buffer may hold a refused try's stages.
                    frontier.last = None;
                }
                done
            }
        }
    }
}

/// [`Method::advance`] for a pair, from `frontier` (ẋ = `k1` there) to `t1` or past it, never
/// past `stop`. Each try writes its stages into the frontier's last step in place (a step's stages
/// are 7 states: building and moving them was 1.4 % of the lane change's instructions), which holds the last accepted
/// step when this returns `Ok`.
#[allow(clippy::too_many_arguments)]
fn pair_steps<S: System<N>, E, const N: usize>(
    sys: &mut S,
    frontier: &mut Frontier<N>,
    k1: SVector<f64, N>,
    (t1, stop): (f64, f64),
    (pair, tol, hmax): (Pair, f64, f64),
    next: &mut Option<f64>,
    mut spend: impl FnMut(f64) -> Result<(), Failure<E>>,
    mut accept: impl FnMut(&mut S, Accepted<'_, N>) -> Result<(), E>,
) -> Result<(), Failure<E>> {
    let tableau = pair.tableau();
    let mut t = frontier.t;
    let mut h = next.unwrap_or_else(|| initial_step(sys, t, &frontier.x, &k1, tol, hmax));
    if t1 - t <= min_step(t1) {
        *next = Some(h);
        frontier.fsal = Some(k1);
        return Ok(());
    }
    let mut rejected = false;
    let mut xi = frontier.x;
    // The last step's buffer, reused: only its first stage and its start are set here.
    let dense = match &mut frontier.last {
        Some(d) => {
            (d.pair, d.x0, d.k[0]) = (pair, frontier.x, k1);
            d
        }
        None => frontier.last.insert(DenseStep {
            t0: t,
            h,
            pair,
            x0: frontier.x,
            k: [k1; 7],
        }),
    };
    while t1 - t > min_step(t1) {
        spend(t)?;
        h = h.min(hmax);
        // Never past `stop`; stretch a step that would leave a sliver before it.
        let last = t + h >= stop - min_step(stop) * 1e3;
        let step = if last { stop - t } else { h };
        (dense.t0, dense.h) = (t, step);
        let err = embedded_step(sys, tableau, dense, &mut xi, tol);
        if err <= 1.0 {
            let t_new = if last { stop } else { t + step };
            accept(
                sys,
                Accepted {
                    t0: t,
                    x0: &dense.x0,
                    t1: t_new,
                    x1: &xi,
                },
            )
            .map_err(Failure::Stopped)?;
            frontier.x = xi;
            t = t_new;
            frontier.t = t;
            let grow = if rejected { 1.0 } else { 5.0 };
            let proposed = step * controller(err).min(grow);
            // A step clipped to land on `stop` does not shrink the next one.
            if !last || proposed > h {
                h = proposed;
            }
            rejected = false;
            if t1 - t > min_step(t1) {
                // The next step starts here, from this one's last stage (first same as last).
                dense.x0 = xi;
                dense.k[0] = dense.k[6];
            }
        } else {
            // Not finite (the state blew up) or too large: shrink and retry.
            h = if err.is_finite() {
                step * controller(err)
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
    frontier.fsal = Some(dense.k[6]);
    Ok(())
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

/// One step of the pair `tableau` over `d` (from `(d.t0, d.x0)`, length `d.h`, ẋ = `d.k[0]` at
/// its start): the other six stages into `d.k` (the last ẋ at the solution, first same as last),
/// the fifth-order solution into `xi`. Returns the scaled norm of the embedded error estimate
/// (infinite when it is not a number).
fn embedded_step<S: System<N>, const N: usize>(
    sys: &mut S,
    tableau: &Tableau,
    d: &mut DenseStep<N>,
    xi: &mut SVector<f64, N>,
    tol: f64,
) -> f64 {
    let (t, h, x, k) = (d.t0, d.h, &d.x0, &mut d.k);
    let mut sum = SVector::<f64, N>::zeros();
    for i in 1..7 {
        let a = &tableau.a[i];
        sum.copy_from(&k[0]);
        sum *= a[0];
        for j in 1..i {
            sum.axpy(a[j], &k[j], 1.0);
        }
        xi.copy_from(x);
        xi.axpy(h, &sum, 1.0);
        k[i] = sys.derivative(t + tableau.c[i] * h, xi);
    }
    let mut e = k[0] * tableau.e[0];
    for (w, k) in tableau.e.iter().zip(k.iter()).skip(1) {
        e.axpy(*w, k, 1.0);
    }
    e *= h;
    let err = scaled_norm(&e, x, xi, &sys.nominal(), tol);
    if err.is_nan() { f64::INFINITY } else { err }
}

#[cfg(test)]
mod tests;
