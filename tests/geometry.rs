//! The suspension geometry drives the steering (docs/model.md §1–4): the steering axis, the roll
//! centres and the load transfer against an independent vector computation and closed forms; the
//! straight pull against a hand calculation.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use kingpin::model::linear_handling::G;
use kingpin::model::vehicle::{self, Aux, STATES, VehicleParams, derivative};
use kingpin_oracle::{Hardpoints, Reference, front_roll_centre};
use nalgebra::SVector;

fn logan() -> VehicleParams {
    kingpin::fmu::default_vehicle()
}

/// The model's readings at the front-left arm angle `left` and the front-right `right` (rack
/// centred): the axis angles of each corner and the front roll-centre height.
fn model_at(
    p: &VehicleParams,
    left: f64,
    right: f64,
) -> ([kingpin::model::kingpin::AxisAngles; 2], f64) {
    let s = p.statics().unwrap();
    let k = [0, 1].map(|i| s.front_wheel(i, [left, right][i], 0.0));
    (k.map(|k| k.axis_angles()), s.front_roll_centre(&k).1)
}

/// The independent reference for corner `i` of `p`.
fn reference(p: &VehicleParams, i: usize) -> Reference {
    let side = if i == 0 { 1.0 } else { -1.0 };
    Reference::new(&Hardpoints::of_front_corner(&p.front[i], side))
}

#[test]
fn axis_angles_and_roll_centre_equal_the_numerical_corner_over_travel_and_roll() {
    // The default corner and one with the ball joint, the top mount, the wheel centre and the arm
    // axis moved (the strut's axis now 60 mm from the ball joint), so nothing special holds.
    let mut other = logan();
    for (c, side) in other.front.iter_mut().zip([1.0, -1.0]) {
        let h = &mut c.hardpoints;
        h.lca_outer = [-0.02, side * 0.62, 0.222];
        h.top_mount = [-0.04, side * 0.55, 0.83];
        h.lca_front[2] += 0.01;
        c.static_toe = 0.1f64.to_radians();
        c.static_camber = -0.5f64.to_radians();
    }
    for p in [logan(), other] {
        let h = [reference(&p, 0), reference(&p, 1)];
        let half_track = p.track_front() / 2.0;
        let mut cases = Vec::new();
        for mm in (-80..=80).step_by(20) {
            let omega = h[0].arm_for_travel(f64::from(mm) * 1e-3);
            cases.push((omega, omega));
        }
        for deg in -4..=4 {
            let rise = half_track * f64::from(deg).to_radians().tan();
            cases.push((
                h[0].arm_for_contact_travel(rise),
                h[1].arm_for_contact_travel(-rise),
            ));
        }
        let mut checked = 0;
        for (left, right) in cases {
            let (angles, rc) = model_at(&p, left, right);
            let r = [h[0].at(left, 0.0), h[1].at(right, 0.0)];
            for i in 0..2 {
                let a = angles[i];
                for (what, model, vectors) in [
                    ("inclination", a.inclination, r[i].inclination),
                    ("caster", a.caster, r[i].caster),
                    ("scrub radius", a.scrub_radius, r[i].scrub_radius),
                    ("caster trail", a.caster_trail, r[i].caster_trail),
                ] {
                    assert!(
                        (model - vectors).abs() < 1e-9,
                        "{what} at Ω = {}: {model} vs {vectors}",
                        [left, right][i]
                    );
                    checked += 1;
                }
            }
            let reference = front_roll_centre(&r[0], &r[1]);
            assert!(
                (rc - reference).abs() < 1e-9,
                "roll centre at ({left}, {right}): {rc} vs {reference}"
            );
        }
        assert_eq!(checked, 8 * 18);
        // The axis moves with travel: the inclination changes by a degree or more over ±80 mm.
        let (up, _) = model_at(&p, h[0].arm_for_travel(0.08), h[1].arm_for_travel(0.08));
        let (down, _) = model_at(&p, h[0].arm_for_travel(-0.08), h[1].arm_for_travel(-0.08));
        assert!((up[0].inclination - down[0].inclination).abs() > 1f64.to_radians());
    }
}

/// `kingpin kinematics`'s summary of the design position against the reference: each slope over
/// the wheel-centre travel equals the reference's central difference over the same ±0.1 mm, each
/// corner, to 1e-9 of the display unit (°/100 mm, mm/100 mm). The model's bump steer and spring
/// motion ratio are its own rates, the reference's differences have an h² error of 1.6e-7 °/100 mm
/// and 5e-9: to 5e-7 and 2e-8. So do the roll centre's height change (to 2e-4 mm/100 mm) and the
/// camber against the ground per degree of roll (the contact points moved by ∓y sin φ, the spin
/// axis against the rolled ground's normal). On the preset and on a car whose right outer tie-rod
/// joint is 8 mm higher and whose left ball joint is 10 mm further forward (so that neither the
/// corners nor the slopes are alike).
#[test]
fn the_k_and_c_summary_s_slopes_equal_the_reference_s() {
    let mut other = logan();
    other.front[1].hardpoints.tierod_outer[2] += 0.008;
    other.front[0].hardpoints.lca_outer[0] += 0.010;
    let deg = 1f64.to_degrees();
    let mut compared = 0;
    for p in [logan(), other] {
        let summary = kingpin::model::kinematics::summary(&p).unwrap();
        let figure = |label: &str| summary.iter().find(|f| f.label == label).unwrap().value;
        for i in 0..2 {
            let r = reference(&p, i);
            let (up, down) = [1e-4, -1e-4].map(|z| r.at(r.arm_for_travel(z), 0.0)).into();
            let per_100_mm = |q: fn(&kingpin_oracle::CornerReading) -> f64, scale: f64| {
                scale * 0.1 * (q(&up) - q(&down)) / (up.wheel_centre[2] - down.wheel_centre[2])
            };
            for (label, reference, tolerance) in [
                ("bump steer (toe-in)", per_100_mm(|r| r.toe, deg), 5e-7),
                (
                    "spring motion ratio (strut per wheel travel)",
                    per_100_mm(|r| r.strut_length, -10.0),
                    2e-8,
                ),
                (
                    "camber change (bump camber)",
                    per_100_mm(|r| r.camber, deg),
                    1e-9,
                ),
                ("caster change", per_100_mm(|r| r.caster, deg), 1e-9),
                (
                    "kingpin inclination change",
                    per_100_mm(|r| r.inclination, deg),
                    1e-9,
                ),
                (
                    "track change (contact point, outboard)",
                    per_100_mm(|r| r.contact[1], 1e3),
                    1e-9,
                ),
                (
                    "wheel-centre x (forward; negative: recession)",
                    per_100_mm(|r| r.wheel_centre[0], 1e3),
                    1e-9,
                ),
            ] {
                let model = figure(label)[i];
                assert!(
                    (model - reference).abs() < tolerance,
                    "{label}, corner {i}: {model} against the reference's {reference}"
                );
                compared += 1;
            }
        }
        let h = [reference(&p, 0), reference(&p, 1)];
        let parallel = |z: f64| [0, 1].map(|i| h[i].at(h[i].arm_for_travel(z), 0.0));
        let (up, down) = (parallel(1e-4), parallel(-1e-4));
        let rc_change =
            1e3 * 0.1 * (front_roll_centre(&up[0], &up[1]) - front_roll_centre(&down[0], &down[1]))
                / (up[0].wheel_centre[2] - down[0].wheel_centre[2]);
        let model = figure("roll centre height change");
        // The reference's roll centre holds to about 1e-10 m (its rates are differences too),
        // which the ±0.1 mm difference turns into 5e-5 mm/100 mm.
        assert!(
            (model[0] - rc_change).abs() < 2e-4,
            "{model:?} against {rc_change}"
        );
        let phi = 0.01f64.to_radians();
        let ground = |i: usize, phi: f64| {
            let side = [1.0, -1.0][i];
            let y = h[i].at(0.0, 0.0).contact[1];
            let k = h[i].at(h[i].arm_for_contact_travel(-side * y * phi.sin()), 0.0);
            -(k.spin[1] * side * phi.sin() + k.spin[2] * phi.cos()).asin()
        };
        let model = figure("roll camber (against the ground)");
        for (i, model) in model.iter().enumerate() {
            let reference = (ground(i, phi) - ground(i, -phi)) / (2.0 * phi);
            assert!(
                (model - reference).abs() < 1e-9,
                "roll camber {i}: {} against {reference}",
                model
            );
        }
        compared += 3;
        let bump = figure("bump steer (toe-in)");
        assert!(bump[0] != bump[1] || p == logan());
    }
    assert_eq!(compared, 34);
}

#[test]
fn more_top_mount_offset_means_more_caster_and_more_trail() {
    let mut last = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    for offset in [0.0, 0.01, 0.02, 0.04, 0.08] {
        let mut p = logan();
        p.front[0].hardpoints.top_mount[0] = p.front[0].hardpoints.lca_outer[0] - offset;
        let (a, _) = model_at(&p, 0.0, 0.0);
        assert!(
            a[0].caster > last.0 && a[0].caster_trail > last.1,
            "{offset}"
        );
        last = (a[0].caster, a[0].caster_trail);
    }
}

fn settle(p: &VehicleParams, u: f64, steer: f64) -> (SVector<f64, STATES>, Aux) {
    let s = p.statics().unwrap();
    kingpin::model::equilibrium::settle(p, &s, &common::straight_inputs(u, steer), 12.0)
}

#[test]
fn the_yaw_gain_includes_the_pneumatic_trail_and_the_compliance_steer() {
    for trail in [0.0, 0.03] {
        let mut p = logan();
        // The closed form has no camber thrust.
        for t in &mut p.tyres {
            t.camber_stiffness = 0.0;
        }
        p.pneumatic_trail = trail;
        p.tyre_model = kingpin::model::tyre::TyreModel::Linear;
        let (l, a) = (p.wheelbase, p.cg_to_front);
        // The front axle's compliance steer in the loop (docs/model.md §3.4): each tyre's force
        // F = C_t (α + K F), so the axle acts with C_t / (1 − C_t K).
        let statics = p.statics().unwrap();
        let (k_steer, _) = statics
            .compliance()
            .expect("compliant")
            .in_phase_gains(trail);
        let cf = [0, 1]
            .map(|i| p.tyres[i].cornering_stiffness)
            .iter()
            .map(|c| c / (1.0 - c * k_steer))
            .sum::<f64>();
        let cr = p.tyres[2].cornering_stiffness + p.tyres[3].cornering_stiffness;
        let k = p.mass * ((l - a + trail) / cf - (a - trail) / cr) / l;
        for u in [20.0, 25.0, 30.0] {
            let delta = 1.5 / (u * u / (l + k * u * u));
            let (x, _) = settle(&p, u, delta * p.statics().unwrap().ratio);
            let gain = x[vehicle::R] / delta;
            let oracle = u / (l + k * u * u);
            assert!(
                (gain / oracle - 1.0).abs() < 0.02,
                "t = {trail}, u = {u}: {gain} vs {oracle}"
            );
        }
    }
    // And the trail matters: 30 mm of it moves the gain by more than the 2 % tolerance at 30 m/s.
    let gain = |trail: f64| {
        let mut p = logan();
        p.pneumatic_trail = trail;
        let (x, _) = settle(&p, 30.0, 0.5);
        x[vehicle::R]
    };
    assert!((gain(0.03) / gain(0.0) - 1.0).abs() > 0.02);
}

#[test]
fn the_wheel_loads_carry_the_sprung_and_unsprung_overturning_moments() {
    let p = logan();
    let s = p.statics().unwrap();
    let unsprung = [
        p.front[0].unsprung_mass,
        p.front[1].unsprung_mass,
        p.rear[0].unsprung_mass,
        p.rear[1].unsprung_mass,
    ];
    let radius = [
        p.front[0].wheel_radius(),
        p.front[1].wheel_radius(),
        p.rear_wheel_radius,
        p.rear_wheel_radius,
    ];
    let sprung_height = s.roll_axis_height + s.roll_arm;
    let mut linear = 0;
    for steer in [0.3, 0.6, 1.0] {
        let (x, aux) = settle(&p, 22.0, steer);
        let ay = aux.lateral_acceleration;
        let phi = x[vehicle::ROLL];
        // Σ F_z y about the centreline (left positive) against the d'Alembert moments about the
        // ground: the sprung mass at its CG height, shifted φ h sideways by the roll, the unsprung
        // masses at their wheel-centre heights.
        let loads: f64 = (0..4).map(|i| aux.fz[i] * s.corners[i][1]).sum();
        let sprung = s.sprung_mass * (ay * sprung_height + G * s.roll_arm * phi);
        let wheels: f64 = (0..4).map(|i| unsprung[i] * ay * radius[i]).sum();
        let expected = -(sprung + wheels);
        assert!(
            (loads / expected - 1.0).abs() < 0.01,
            "δ_sw {steer}: {loads} vs {expected} N m (a_y {ay})"
        );
        // Split into axles with the roll centres: each axle's lateral force carries F_y h_rc
        // through the links (geometric), the rest rolls the body on the springs (elastic), and all
        // of it deflects the tyres. With one body roll φ = M_e/K_s + (M_e + F_y h_rc)/K_t per axle
        // and the elastic moments summing to the total less the geometric ones, φ follows.
        let geometric = [
            (aux.fy[0] + aux.fy[1]) * s.roll_centres[0],
            (aux.fy[2] + aux.fy[3]) * s.roll_centres[1],
        ];
        let elastic = -expected - geometric[0] - geometric[1];
        let load = p.front_static_load();
        let front_rate = p.front_corner(0, load).unwrap().wheel_rate();
        let suspension = [
            0.5 * p.track_front().powi(2) * front_rate + p.arb_front,
            0.5 * p.track_rear.powi(2) * p.rear[0].wheel_rate + p.arb_rear,
        ];
        let tyres = [
            0.5 * p.track_front().powi(2) * p.tyre_stiffness[0],
            0.5 * p.track_rear.powi(2) * p.tyre_stiffness[2],
        ];
        let a = [0, 1].map(|i| 1.0 / suspension[i] + 1.0 / tyres[i]);
        let b = [0, 1].map(|i| geometric[i] / tyres[i]);
        let front = (a[1] * elastic + b[1] - b[0]) / (a[0] + a[1]);
        let oracle = a[0] * front + b[0];
        // In the linear range (the wheel rates and roll centres are the static ones).
        if ay < 4.0 {
            assert!(
                (phi / oracle - 1.0).abs() < 0.03,
                "δ_sw {steer}: roll {phi} vs {oracle} (a_y {ay})"
            );
            linear += 1;
        }
    }
    assert!(linear >= 2, "{linear} steer angles in the linear range");
}

#[test]
fn the_static_car_is_in_equilibrium_with_asymmetric_corners() {
    let mut p = logan();
    p.front[0].strut_stiffness *= 1.2;
    p.front[1].hardpoints.top_mount[0] -= 0.004;
    p.rear[1].unsprung_mass += 5.0;
    p.tyre_stiffness[2] *= 0.9;
    let s = p.statics().unwrap();
    let mut aux = Aux::default();
    let dx = derivative(
        &p,
        &s,
        &SVector::zeros(),
        &common::straight_inputs(20.0, 0.0),
        &mut aux,
    );
    assert!(
        (0..16).all(|i| dx[i].abs() < 1e-9),
        "every acceleration vanishes: {dx:?}"
    );
    // Corner-weighted: equal static loads left and right on each axle.
    assert!((aux.fz[0] - aux.fz[1]).abs() < 1e-9 && (aux.fz[2] - aux.fz[3]).abs() < 1e-9);
}

/// Straight pull through the FMU: (holding torque, lateral drift, yaw drift) after the 100 m mark.
fn pull(starts: &[(&str, f64)]) -> (f64, f64, f64) {
    let fmu = common::load();
    let mut inst = common::start(&fmu, "pull", starts, 9);
    for k in 0..900 {
        inst.do_step(k as f64 * 0.01, 0.01).expect("step");
    }
    let mut get = |n: &str| inst.get_real_by_name(n).expect(n);
    (
        get("pull.holding_torque"),
        get("pull.lateral_drift"),
        get("pull.yaw_drift"),
    )
}

#[test]
fn the_symmetric_car_does_not_pull() {
    let (torque, drift, yaw) = pull(&[]);
    assert!(
        torque.abs() < 1e-12 && drift.abs() < 1e-12 && yaw.abs() < 1e-12,
        "{torque} N m, {drift} m, {yaw} rad"
    );
}

#[test]
fn a_caster_difference_pulls_towards_the_side_with_less_caster() {
    let p = logan();
    let h = p.front[0].hardpoints;
    let (x, base) = (h.top_mount[0], h.lca_outer[0] - h.top_mount[0]);
    // The left top mount 2 mm further back than the right: more caster there.
    let (torque, drift, yaw) = pull(&[
        ("suspension.fl.top_mount.x", x - 0.001),
        ("suspension.fr.top_mount.x", x + 0.001),
    ]);
    // Hand calculation: at zero steer each wheel's load acts on its contact point's lateral offset
    // from the ball joint, d, with the axis tilted back by the caster ν: M ≈ −F_z d tan ν (left;
    // the right mirrors it). The left–right difference through the steering ratio is the torque
    // the driver holds: T = F_z d (tan ν_l − tan ν_r)/i_s (both wheels' dδ/dθ = 1/i_s at centre).
    let h = Hardpoints::of_front_corner(&p.front[0], 1.0);
    let height = h.top_mount[2] - h.ball_joint[2];
    let d = Reference::new(&h).at(0.0, 0.0).contact[1] - h.ball_joint[1];
    let fz = p.front_static_load();
    let hand =
        fz * d * ((base + 0.001) / height - (base - 0.001) / height) / p.statics().unwrap().ratio;
    assert!(
        (torque / hand - 1.0).abs() < 0.10,
        "holding torque {torque} N m vs hand calculation {hand} N m"
    );
    // Hands off, the car drifts to the right (the side with less caster).
    assert!(drift < 0.0 && yaw < 0.0, "{drift} m, {yaw} rad");
}

/// The rear roll centre at a travel, by velocities: each wheel carrier turns in roll about the 3-D
/// line from its pivot to the (moved) shear centre; its contact point's velocity in front view is
/// square to the line from the contact point to the roll centre. The arms' angles by bisection.
fn rear_roll_centre_by_velocities(p: &VehicleParams, travel: [f64; 2]) -> f64 {
    let b = &p.twist_beam;
    let (r, t2) = (p.rear_wheel_radius, p.track_rear / 2.0);
    // Side view about the pivot line: (x, z) relative to the pivot, turned by β.
    let turn = |x: f64, z: f64, beta: f64| {
        (
            x * beta.cos() - z * beta.sin(),
            x * beta.sin() + z * beta.cos(),
        )
    };
    let arm = |rise: f64| {
        let z0 = r - b.pivot_height;
        let (mut lo, mut hi) = (-1.0, 1.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            // The wheel centre is behind the pivot: a negative β lifts it.
            if turn(-b.arm_length, z0, mid).1 - z0 > rise {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    };
    let beta = travel.map(arm);
    let (sx, sz) = turn(
        -b.beam_offset,
        b.shear_centre_height - b.pivot_height,
        (beta[0] + beta[1]) / 2.0,
    );
    let shear = [sx, 0.0, b.pivot_height + sz];
    let line = |i: usize, sign: f64| {
        let (wx, wz) = turn(-b.arm_length, r - b.pivot_height, beta[i]);
        let contact = [wx, sign * t2, b.pivot_height + wz - r];
        let pivot = [0.0, sign * b.pivot_lateral, b.pivot_height];
        let a = [
            shear[0] - pivot[0],
            shear[1] - pivot[1],
            shear[2] - pivot[2],
        ];
        let d = [
            contact[0] - pivot[0],
            contact[1] - pivot[1],
            contact[2] - pivot[2],
        ];
        // v = a × d; front view (y, z), the roll-centre line square to it.
        let v = [a[2] * d[0] - a[0] * d[2], a[0] * d[1] - a[1] * d[0]];
        ([contact[1], contact[2]], [-v[1], v[0]])
    };
    kingpin_oracle::roll_centre_of_lines(line(0, 1.0), line(1, -1.0))
}

#[test]
fn the_rear_roll_centre_follows_the_beam_construction_in_bounce_and_roll() {
    let p = logan();
    let (t2, r) = (p.track_rear / 2.0, p.rear_wheel_radius);
    let at = |travel: [f64; 2]| p.twist_beam.roll_centre_at(t2, r, travel).unwrap();
    let static_height = p.twist_beam.roll_centre_height(t2);
    assert!((at([0.0; 2]) - static_height).abs() < 1e-12);
    let mut worst: f64 = 0.0;
    for mm in (-80..=80).step_by(10) {
        let z = f64::from(mm) * 1e-3;
        for travel in [[z, z], [z, -z], [z, 0.0]] {
            let reference = rear_roll_centre_by_velocities(&p, travel);
            worst = worst.max((at(travel) - reference).abs());
            assert!(
                (at(travel) - reference).abs() < 1e-4,
                "travel {travel:?}: {} vs {reference}",
                at(travel)
            );
        }
    }
    // In bounce the instant centres rise with the wheels: the height above the ground barely moves
    // (it was read as the static height less the travel, 47 mm at +11.4 mm).
    let bounce = at([0.0114; 2]);
    assert!(
        (bounce - static_height).abs() < 2e-3,
        "{bounce} vs {static_height}"
    );
    println!(
        "rear roll centre: static {static_height:.4} m, +11.4 mm bounce {bounce:.4} m, worst difference {worst:.1e} m"
    );
}

/// ISO 7401's reference level from the steady-turn solve (`equilibrium::steady_turn`) against a
/// second computation: 12 s of time integration at the steering-wheel angle it found settles on
/// the same lateral acceleration, roll and sideslip, on the nonlinear tyres at 4 and 7 m/s².
#[test]
fn the_steady_turn_solve_agrees_with_the_settled_time_integration() {
    let p = logan();
    let s = p.statics().unwrap();
    let u = 80.0 / 3.6;
    for target in [4.0, 7.0] {
        let (angle, x) = kingpin::model::equilibrium::steady_turn(&p, &s, u, target, 0.5).unwrap();
        let (settled, aux) = settle(&p, u, angle);
        println!(
            "{target} m/s²: {:.4} deg at the wheel; settled a_y {}, roll {} against {}",
            angle.to_degrees(),
            aux.lateral_acceleration,
            settled[vehicle::ROLL],
            x[vehicle::ROLL]
        );
        assert!(
            (aux.lateral_acceleration / target - 1.0).abs() < 1e-5,
            "{target}: settled at {}",
            aux.lateral_acceleration
        );
        for (i, what) in [
            (vehicle::ROLL, "roll"),
            (vehicle::V, "v"),
            (vehicle::R, "r"),
        ] {
            assert!(
                (settled[i] - x[i]).abs() < 1e-5 * x[i].abs(),
                "{target}: {what} {} settled against {} solved",
                settled[i],
                x[i]
            );
        }
    }
    // Past what the tyres can give there is no steady turn.
    assert!(kingpin::model::equilibrium::steady_turn(&p, &s, u, 11.0, 0.5).is_none());
}
