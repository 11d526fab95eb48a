//! The linear 3-DOF model against closed forms (docs/model.md §4): the steady yaw-rate gain
//! u/(L + K u²), the roll gradient m_s h/(K_φ − m_s g h), and — with the roll coupling removed — the
//! 2-DOF bicycle's natural frequency and damping.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use kingpin::model::linear_handling::{G, LinearParams, system};
use nalgebra::Matrix2;

fn logan() -> LinearParams {
    kingpin::model::logan::linear_handling()
}

#[test]
fn steady_state_matches_the_closed_forms() {
    let p = logan();
    let k = p.understeer_gradient();
    for u in [10.0, 20.0, 30.0, 40.0] {
        let sys = system(&p, u).expect("system");
        let x = sys.steady_state(0.01).expect("steady state");
        let gain = x[1] / 0.01;
        let oracle = u / (p.wheelbase + k * u * u);
        assert!(
            (gain / oracle - 1.0).abs() < 1e-9,
            "u = {u}: {gain} vs {oracle}"
        );
        let ay = u * x[1];
        let roll_gradient = x[2] / ay;
        let msh = p.sprung_mass * p.roll_arm;
        let oracle = msh / (p.roll_stiffness() - msh * G);
        assert!(
            (roll_gradient / oracle - 1.0).abs() < 1e-9,
            "{roll_gradient} vs {oracle}"
        );
    }
    // The Logan preset's gradient from its published and estimated figures alone (docs/logan.md,
    // "Estimates": m = 1250 kg, a = 1.026 m of L = 2.630 m, axle cornering stiffnesses 90 and
    // 95 kN/rad): K = m (b/C_f − a/C_r)/L = 3.3375e-3 rad/(m/s²), the table's 1.9 °/g rounded.
    let by_hand = 1250.0 * ((2.630 - 1.026) / 90_000.0 - 1.026 / 95_000.0) / 2.630;
    assert!((k / by_hand - 1.0).abs() < 1e-12, "{k} vs {by_hand}");
    assert!(
        (by_hand.to_degrees() * G - 1.9).abs() < 0.05,
        "{} deg/g",
        by_hand.to_degrees() * G
    );
}

#[test]
fn without_roll_coupling_the_yaw_modes_are_the_bicycle_ones() {
    let mut p = logan();
    p.roll_arm = 0.0;
    for u in [15.0, 22.2, 35.0] {
        let sys = system(&p, u).expect("system");
        let yaw = Matrix2::new(sys.a[(0, 0)], sys.a[(0, 1)], sys.a[(1, 0)], sys.a[(1, 1)]);
        let (tr, det) = (yaw.trace(), yaw.determinant());
        let (wn, zeta) = (det.sqrt(), -tr / (2.0 * det.sqrt()));
        let (wn_oracle, zeta_oracle) = p.bicycle_modes(u);
        assert!((wn / wn_oracle - 1.0).abs() < 1e-3, "ω_n at {u}");
        assert!((zeta / zeta_oracle - 1.0).abs() < 1e-3, "ζ at {u}");
        // The roll block is decoupled: the yaw–sideslip rows take nothing from φ or p.
        assert_eq!(sys.a[(0, 2)], 0.0);
        assert_eq!(sys.a[(1, 3)], 0.0);
    }
}
