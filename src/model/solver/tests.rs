//! The solvers against exact solutions and Butcher's order conditions.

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
            let bt: Column =
                std::array::from_fn(|i| (0..4).map(|m| t.d[i][m] * theta.powi(m as i32 + 1)).sum());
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
            let mut d = DenseStep {
                t0,
                h,
                pair,
                x0,
                k: [k1; 7],
            };
            let mut x1 = x0;
            embedded_step(&mut f, tableau, &mut d, &mut x1, 1.0);
            assert_eq!(d.at(t0), x0);
            assert!((d.at(t0 + h) - x1).amax() <= 1e-15);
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
