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
    /// tolerance (12 % fewer on the double lane change, scripts/bench-fmi).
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
    /// when it would go below zero. On failure the frontier holds the last accepted state.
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
                let (tableau, tol, hmax) = (pair.tableau(), *tolerance, *max_step);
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
                    let s = embedded_step(sys, tableau, t, x, &k1, step, tol);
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
                        frontier.last = Some(DenseStep {
                            t0: t,
                            h: step,
                            pair: *pair,
                            x0: frontier.x,
                            k: s.k,
                        });
                        frontier.x = s.x;
                        t = t_new;
                        frontier.t = t;
                        k1 = s.k[6];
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

/// An explicit embedded pair of orders 5(4) in seven stages whose last is ẋ at the new solution
/// (first same as last): the nodes c_i, the stages' weights a_ij (the last row is the solution's
/// weights b), the error weights e = b − b̂ (b̂ the embedded fourth-order solution's) and the
/// continuous extension's b_i(θ) = Σ_m d_im θ^m, m = 1…4.
struct Tableau {
    c: [f64; 7],
    a: [[f64; 6]; 7],
    e: [f64; 7],
    d: [[f64; 4]; 7],
}

/// Tsitouras (2011), Table 1 and the continuous extension of §3 in power form (as OrdinaryDiffEq.jl
/// states it); the tests check the order conditions.
const TSIT5: Tableau = Tableau {
    c: [0.0, 0.161, 0.327, 0.9, 0.980_025_540_904_509_7, 1.0, 1.0],
    a: [
        [0.0; 6],
        [0.161, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            -0.008_480_655_492_356_989,
            0.335_480_655_492_357,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            2.897_153_057_105_493_5,
            -6.359_448_489_975_075,
            4.362_295_432_869_581_5,
            0.0,
            0.0,
            0.0,
        ],
        [
            5.325_864_828_439_257,
            -11.748_883_564_062_828,
            7.495_539_342_889_836_5,
            -0.092_495_066_361_755_25,
            0.0,
            0.0,
        ],
        [
            5.861_455_442_946_42,
            -12.920_969_317_847_11,
            8.159_367_898_576_159,
            -0.071_584_973_281_401,
            -0.028_269_050_394_068_383,
            0.0,
        ],
        [
            0.096_460_766_818_065_23,
            0.01,
            0.479_889_650_414_499_6,
            1.379_008_574_103_742,
            -3.290_069_515_436_081,
            2.324_710_524_099_774,
        ],
    ],
    e: [
        -0.001_780_011_052_225_777,
        -0.000_816_434_459_656_746_9,
        0.007_880_878_010_261_995,
        -0.144_711_007_173_262_9,
        0.582_357_165_452_555_2,
        -0.458_082_105_929_186_97,
        1.0 / 66.0,
    ],
    d: [
        [
            1.0,
            -2.763_706_197_274_826,
            2.913_255_461_821_912_6,
            -1.053_088_497_729_021_6,
        ],
        [0.0, 0.1317, -0.2234, 0.1017],
        [
            0.0,
            3.930_296_236_894_751_6,
            -5.941_033_872_131_505,
            2.490_627_285_651_253,
        ],
        [
            0.0,
            -12.411_077_166_933_676,
            30.338_188_630_282_32,
            -16.548_102_889_244_902,
        ],
        [
            0.0,
            37.509_313_416_511_04,
            -88.178_904_894_766_4,
            47.379_521_962_819_28,
        ],
        [
            0.0,
            -27.896_526_289_197_286,
            65.091_894_674_793_66,
            -34.870_657_861_496_61,
        ],
        [0.0, 1.5, -4.0, 2.5],
    ],
};

/// Dormand–Prince 5(4): the coefficients and the dense output of DOPRI5 (Hairer et al. §II.5
/// table 5.2 and §II.6), the latter turned into power form by [`dopri5_dense`].
const DOPRI5: Tableau = {
    const B: [f64; 7] = [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
        0.0,
    ];
    Tableau {
        c: [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0],
        a: [
            [0.0; 6],
            [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
            [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
            [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
            [
                19372.0 / 6561.0,
                -25360.0 / 2187.0,
                64448.0 / 6561.0,
                -212.0 / 729.0,
                0.0,
                0.0,
            ],
            [
                9017.0 / 3168.0,
                -355.0 / 33.0,
                46732.0 / 5247.0,
                49.0 / 176.0,
                -5103.0 / 18656.0,
                0.0,
            ],
            [B[0], B[1], B[2], B[3], B[4], B[5]],
        ],
        e: [
            71.0 / 57600.0,
            0.0,
            -71.0 / 16695.0,
            71.0 / 1920.0,
            -17253.0 / 339200.0,
            22.0 / 525.0,
            -1.0 / 40.0,
        ],
        d: dopri5_dense(
            &B,
            &[
                -12715105075.0 / 11282082432.0,
                0.0,
                87487479700.0 / 32700410799.0,
                -10690763975.0 / 1880347072.0,
                701980252875.0 / 199316789632.0,
                -1453857185.0 / 822651844.0,
                69997945.0 / 29380423.0,
            ],
        ),
    }
};

/// DOPRI5's continuous extension x0 + θ r1 + θ(1 − θ) r2 + θ²(1 − θ) r3 + θ²(1 − θ)² r4 (Hairer's
/// rcont2–5: r1 = h Σ b_i k_i, r2 = h k1 − r1, r3 = r1 − h k7 − r2, r4 = h Σ d_i k_i) in powers of θ.
const fn dopri5_dense(b: &[f64; 7], dd: &[f64; 7]) -> [[f64; 4]; 7] {
    let mut d = [[0.0; 4]; 7];
    let mut i = 0;
    while i < 7 {
        let first = if i == 0 { 1.0 } else { 0.0 };
        let last = if i == 6 { 1.0 } else { 0.0 };
        d[i] = [
            first,
            3.0 * b[i] - 2.0 * first - last + dd[i],
            -2.0 * b[i] + first + last - 2.0 * dd[i],
            dd[i],
        ];
        i += 1;
    }
    d
}

/// One step of a pair: the fifth-order solution, the seven stages (the last ẋ at the solution,
/// first same as last) and the scaled norm of the embedded error estimate.
struct EmbeddedStep<const N: usize> {
    x: SVector<f64, N>,
    k: [SVector<f64, N>; 7],
    err: f64,
}

/// One step of length `h` of the pair `tableau` from `(t, x)` with ẋ = `k1` there.
fn embedded_step<S: System<N>, const N: usize>(
    sys: &mut S,
    tableau: &Tableau,
    t: f64,
    x: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    tol: f64,
) -> EmbeddedStep<N> {
    let mut k = [*k1; 7];
    let mut xi = *x;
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
        k[i] = sys.derivative(t + tableau.c[i] * h, &xi);
    }
    let mut e = k[0] * tableau.e[0];
    for (w, k) in tableau.e.iter().zip(&k).skip(1) {
        e.axpy(*w, k, 1.0);
    }
    e *= h;
    let err = scaled_norm(&e, x, &xi, &sys.nominal(), tol);
    EmbeddedStep {
        x: xi,
        k,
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

    const PAIRS: [Pair; 2] = [Pair::Tsit5, Pair::Dopri5];

    fn embedded(pair: Pair, tolerance: f64, max_step: f64) -> Method {
        Method::Embedded {
            pair,
            tolerance,
            max_step,
            next: None,
        }
    }

    type Column = [f64; 7];

    fn times(a: &Column, b: &Column) -> Column {
        std::array::from_fn(|i| a[i] * b[i])
    }

    fn apply(t: &Tableau, v: &Column) -> Column {
        std::array::from_fn(|i| (0..6).map(|j| t.a[i][j] * v[j]).sum())
    }

    fn weigh(b: &Column, v: &Column) -> f64 {
        b.iter().zip(v).map(|(b, v)| b * v).sum()
    }

    /// The elementary weights Φ(t) of weights `b` for the rooted trees of orders 1–5 (Butcher's order
    /// conditions, Hairer et al. §II.2), against 1/γ(t): (Φ, 1/γ, order) per tree.
    fn conditions(t: &Tableau, b: &Column) -> Vec<(f64, f64, u32)> {
        let one = [1.0; 7];
        let c = t.c;
        let c2 = times(&c, &c);
        let c3 = times(&c2, &c);
        let ac = apply(t, &c);
        let ac2 = apply(t, &c2);
        let aac = apply(t, &ac);
        vec![
            (weigh(b, &one), 1.0, 1),
            (weigh(b, &c), 1.0 / 2.0, 2),
            (weigh(b, &c2), 1.0 / 3.0, 3),
            (weigh(b, &ac), 1.0 / 6.0, 3),
            (weigh(b, &c3), 1.0 / 4.0, 4),
            (weigh(b, &times(&c, &ac)), 1.0 / 8.0, 4),
            (weigh(b, &ac2), 1.0 / 12.0, 4),
            (weigh(b, &aac), 1.0 / 24.0, 4),
            (weigh(b, &times(&c3, &c)), 1.0 / 5.0, 5),
            (weigh(b, &times(&c2, &ac)), 1.0 / 10.0, 5),
            (weigh(b, &times(&c, &ac2)), 1.0 / 15.0, 5),
            (weigh(b, &times(&c, &aac)), 1.0 / 30.0, 5),
            (weigh(b, &times(&ac, &ac)), 1.0 / 20.0, 5),
            (weigh(b, &apply(t, &c3)), 1.0 / 20.0, 5),
            (weigh(b, &apply(t, &times(&c, &ac))), 1.0 / 40.0, 5),
            (weigh(b, &apply(t, &ac2)), 1.0 / 60.0, 5),
            (weigh(b, &apply(t, &aac)), 1.0 / 120.0, 5),
        ]
    }

    /// Each pair's coefficients against the order conditions, which share nothing with how the
    /// tableaus were written down: the rows sum to the nodes, the solution is fifth order, the
    /// embedded one fourth (and not fifth: the error estimate is not zero), the continuous extension
    /// fourth order at every θ and equal to the solution at θ = 1.
    #[test]
    fn each_pairs_coefficients_meet_their_order_conditions() {
        for pair in PAIRS {
            let t = pair.tableau();
            for i in 0..7 {
                let row: f64 = t.a[i].iter().sum();
                assert!(
                    (row - t.c[i]).abs() < 1e-14,
                    "{pair:?} row {i}: {row} vs {}",
                    t.c[i]
                );
            }
            let b: Column = std::array::from_fn(|j| if j < 6 { t.a[6][j] } else { 0.0 });
            for (k, (phi, want, order)) in conditions(t, &b).into_iter().enumerate() {
                assert!(
                    (phi - want).abs() < 1e-13,
                    "{pair:?} b, tree {k} (order {order}): {phi} vs {want}"
                );
            }
            let embedded: Column = std::array::from_fn(|j| b[j] - t.e[j]);
            let mut fifth = 0.0f64;
            for (k, (phi, want, order)) in conditions(t, &embedded).into_iter().enumerate() {
                if order <= 4 {
                    assert!(
                        (phi - want).abs() < 1e-13,
                        "{pair:?} b̂, tree {k}: {phi} vs {want}"
                    );
                } else {
                    fifth = fifth.max((phi - want).abs());
                }
            }
            assert!(
                fifth > 1e-4,
                "{pair:?}: the embedded solution meets every fifth-order condition"
            );
            for theta in [0.1f64, 0.37, 0.5, 0.81, 1.0] {
                let bt: Column = std::array::from_fn(|i| {
                    (0..4).map(|m| t.d[i][m] * theta.powi(m as i32 + 1)).sum()
                });
                for (k, (phi, want, order)) in conditions(t, &bt).into_iter().enumerate() {
                    if order <= 4 {
                        let want = want * theta.powi(order as i32);
                        assert!(
                            (phi - want).abs() < 1e-13,
                            "{pair:?} b(θ = {theta}), tree {k}: {phi} vs {want}"
                        );
                    }
                }
                if theta == 1.0 {
                    for i in 0..7 {
                        assert!((bt[i] - b[i]).abs() < 1e-14, "{pair:?} b({i}) at θ = 1");
                    }
                }
            }
        }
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
        let exact = libm::cos(3.0f64 * 2.0);
        let err = |h: f64| (run(Method::Rk4 { step: h }, 2.0, 1).0[0] - exact).abs();
        let order = (err(0.01) / err(0.005)).log2();
        assert!((order - 4.0).abs() < 0.1, "order {order}");
    }

    #[test]
    fn each_pair_meets_its_tolerance_and_its_error_falls_with_it() {
        let exact = libm::cos(3.0f64 * 10.0);
        for pair in PAIRS {
            let mut last = f64::INFINITY;
            for tol in [1e-4, 1e-6, 1e-8, 1e-10] {
                let (x, steps) = run(embedded(pair, tol, 1.0), 10.0, 7);
                let err = (x[0] - exact).abs();
                // Global error within a modest multiple of the local tolerance over 5 periods.
                assert!(
                    err < 200.0 * tol,
                    "{pair:?} tol {tol}: error {err:e} in {steps} steps"
                );
                assert!(err < last, "{pair:?} tol {tol}: error {err:e} did not fall");
                last = err;
            }
        }
    }

    #[test]
    fn a_pair_lands_exactly_on_each_interval_end_and_carries_its_step() {
        let mut m = embedded(Pair::Tsit5, 1e-6, 0.5);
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
        assert!(matches!(m, Method::Embedded { next: Some(h), .. } if h > 0.0 && h <= 0.5));
    }

    #[test]
    fn reusing_the_last_stage_changes_no_bit() {
        let run = |pair: Pair, reuse: bool| {
            let mut m = embedded(pair, 1e-8, 0.5);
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
        for pair in PAIRS {
            let (with, without) = (run(pair, true), run(pair, false));
            assert_eq!(with.0, without.0);
            assert!(with.1 == without.1);
        }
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
        let mut m = embedded(Pair::Tsit5, 1e-6, 0.1);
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
        let exact = |t: f64| libm::cos(w * t);
        for pair in PAIRS {
            let error = |h: f64| {
                let mut f = oscillator(w);
                let t0 = 0.4;
                let x0 = V2::new(exact(t0), -w * libm::sin(w * t0));
                let k1 = f(t0, &x0);
                let tableau = pair.tableau();
                let s = embedded_step(&mut f, tableau, t0, &x0, &k1, h, 1.0);
                let d = DenseStep {
                    t0,
                    h,
                    pair,
                    x0,
                    k: s.k,
                };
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
            assert!((order - 5.0).abs() < 0.3, "{pair:?}: local order {order}");
        }
    }

    /// Steps chosen by the error control alone: asked for a grid of points with `stop` far ahead,
    /// the integration takes the same steps whatever the grid, and the state it gives at each point
    /// (interpolated) is the exact solution to the tolerance.
    #[test]
    fn the_solution_does_not_depend_on_where_it_is_asked_for() {
        let tol = 1e-8;
        for pair in PAIRS {
            let run = |points: usize| {
                let mut m = embedded(pair, tol, 1.0);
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
                    worst = worst.max((x[0] - libm::cos(3.0 * t)).abs());
                }
                (ends, worst)
            };
            let (coarse, e1) = run(7);
            let (fine, e2) = run(500);
            let common = coarse.len().min(fine.len());
            assert!(common > 20);
            assert_eq!(coarse[..common], fine[..common]);
            assert!(
                e1 < 200.0 * tol && e2 < 200.0 * tol,
                "{pair:?}: {e1:e} {e2:e}"
            );
        }
    }

    #[test]
    fn no_step_passes_the_stop() {
        let mut m = embedded(Pair::Tsit5, 1e-4, 1.0);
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
