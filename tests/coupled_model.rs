//! The coupled model against independent results (docs/model.md, issue 3 acceptance): energy of the
//! undamped Macpherson quarter car, its natural frequencies vs the linearised 2-DOF values, static
//! equilibrium of the full vehicle with static toe and camber, the body's rise when steered at
//! walking pace against a virtual-work statics of the steered corners on the independent
//! reference geometry, and the linear-range handling against the closed forms
//! u/(L + K u²) and m_s h/(K_φ − m_s g h).
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use kingpin::model::linear_handling::G;
use kingpin::model::quarter_car::{QuarterCar, rk4};
use kingpin::model::vehicle::{Aux, derivative};
use kingpin_oracle::{CornerReading, Hardpoints, Reference};
use metrics::analysis::crossing_frequency;
use nalgebra::SVector;

fn quarter(damped: bool) -> QuarterCar {
    QuarterCar::front_of(&kingpin::fmu::default_vehicle(), damped).unwrap()
}

#[test]
fn undamped_quarter_car_conserves_energy_over_ten_seconds() {
    let car = quarter(false);
    // Released from 6 mm of wheel travel: the tyre stays on the road (18.7 mm static deflection).
    let mut x = [0.003, 0.012, 0.0, 0.0];
    let e0 = car.energy(&x);
    let dt = 2.5e-4;
    let mut worst: f64 = 0.0;
    for _ in 0..40_000 {
        x = rk4(&car, &x, dt);
        worst = worst.max((car.energy(&x) - e0).abs() / e0);
    }
    assert!(e0 > 0.5, "the release must store energy: {e0} J");
    assert!(worst < 1e-6, "relative energy drift {worst:e}");
}

#[test]
fn small_amplitude_frequencies_match_the_linearised_two_dof_values() {
    let car = quarter(false);
    let (f_body, f_hop) = car.linear_frequencies();
    assert!(
        f_body > 1.0 && f_body < 1.8 && f_hop > 9.0 && f_hop < 14.0,
        "{f_body} {f_hop}"
    );
    // Excite each mode by its own eigenvector (computed from the same linearised 2-DOF system) and
    // measure the simulated frequency.
    let rest = car.corner.corner.solve(0.0, 0.0);
    let kp = rest.velocity(rest.contact)[2];
    let (ms, mu, kw) = (
        car.sprung_mass,
        car.corner.effective_unsprung_mass(),
        car.corner.wheel_rate(),
    );
    let dt = 2e-4;
    for (f, _name) in [(f_body, "body"), (f_hop, "hop")] {
        let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
        // Body row: (k_w − ω² m_s) z_s = k_w z_w → z_w/z_s.
        let ratio = (kw - w2 * ms) / kw;
        let (zs, zw) = if ratio.abs() < 1.0 {
            (1e-4, 1e-4 * ratio)
        } else {
            (1e-4 / ratio, 1e-4)
        };
        let _ = mu;
        let mut x = [zs, (zw - zs) / kp, 0.0, 0.0];
        let mut heave = Vec::new();
        let mut wheel = Vec::new();
        for _ in 0..50_000 {
            x = rk4(&car, &x, dt);
            heave.push(x[0]);
            wheel.push(x[0] + x[1] * kp);
        }
        let measured = if f < 5.0 {
            crossing_frequency(&heave, dt)
        } else {
            crossing_frequency(&wheel, dt)
        };
        assert!(
            (measured / f - 1.0).abs() < 0.02,
            "{_name}: simulated {measured} Hz vs linearised {f} Hz"
        );
    }
}

#[test]
fn the_static_state_is_an_equilibrium_with_any_static_toe_and_camber() {
    let preset = kingpin::fmu::default_vehicle();
    let mut aligned = preset.clone();
    // Toe-in and negative camber on both sides (each in its own corner frame): the tyres' toe and
    // camber forces cancel across the axle but load each arm.
    for corner in &mut aligned.front {
        corner.static_toe = 0.1f64.to_radians();
        corner.static_camber = -0.6f64.to_radians();
    }
    for p in [preset, aligned] {
        let s = p.statics().unwrap();
        let mut aux = Aux::default();
        let dx = derivative(
            &p,
            &s,
            &SVector::zeros(),
            &common::straight_inputs(20.0, 0.0),
            &mut aux,
        );
        // Everything at rest except the path, which advances at the forward speed.
        assert!(
            dx.iter()
                .enumerate()
                .all(|(i, v)| i == 18 || v.abs() < 1e-9),
            "{dx:?}"
        );
        assert_eq!(dx[18], 20.0);
        let total: f64 = aux.fz.iter().sum();
        assert!((total - p.mass * G).abs() < 1e-6);
    }
}

#[test]
fn fmu_step_steer_settles_on_the_oracle_gain() {
    let fmu = common::load();
    let u = 25.0;
    let mut flat = common::LIKE_THE_CLOSED_FORMS.to_vec();
    flat.extend([("vehicle.speed", u), ("manoeuvre.steering_amplitude", 0.2)]);
    let mut inst = common::start(&fmu, "gain", &flat, 4);
    for k in 0..1000 {
        inst.do_step(k as f64 * 0.01, 0.01).expect("step");
    }
    let r = inst.get_real_by_name("handling.yaw_rate").expect("r");
    let delta = inst
        .get_real_by_name("steering.wheel_angle_applied")
        .expect("θ")
        / inst.get_real_by_name("steering.ratio").expect("i");
    // The understeer gradient from the car's own parameters, written here from the bicycle
    // model's closed form (Milliken & Milliken 1995, §5.4; the lateral forces act the pneumatic
    // trail t behind each axle): K = m [(b + t)/C_f − (a − t)/C_r] / L, C the axle's cornering
    // stiffness. The FMU's calculated parameter must agree with it.
    let mut get = |name: &str| inst.get_real_by_name(name).expect(name);
    let (m, a, l, t) = (
        get("vehicle.mass"),
        get("vehicle.cg_to_front_axle"),
        get("vehicle.wheelbase"),
        get("tyre.pneumatic_trail"),
    );
    let cf = get("tyre.fl.cornering_stiffness") + get("tyre.fr.cornering_stiffness");
    let cr = get("tyre.rl.cornering_stiffness") + get("tyre.rr.cornering_stiffness");
    let k = m * ((l - a + t) / cf - (a - t) / cr) / l;
    let reported = get("handling.understeer_gradient");
    assert!(
        (reported - k).abs() < 1e-12 * k.abs(),
        "K: the FMU's {reported} against {k}"
    );
    let oracle = u / (l + k * u * u);
    assert!(
        (r / delta / oracle - 1.0).abs() < 0.02,
        "{} vs {oracle}",
        r / delta
    );
    let ay = inst
        .get_real_by_name("handling.lateral_acceleration")
        .expect("ay");
    assert!((ay - u * r).abs() < 1e-3 * ay.abs(), "steady a_y = u r");
}

/// The tyre's force on the knuckle (corner frame, y outboard) and its aligning moment about the
/// vertical, from the FMU's wheel-axis forces: `fx` forward and `fy` to the left along the wheel's
/// ground line, `fz` up, `mz` counter-clockwise seen from above; `side` +1 left, −1 right (mirrored
/// frame), `heading` the wheel's heading in the corner frame.
fn knuckle_load(side: f64, heading: f64, [fx, fy, fz, mz]: [f64; 4]) -> ([f64; 3], f64) {
    let (sh, ch) = heading.sin_cos();
    let outboard = side * fy;
    (
        [fx * ch - outboard * sh, fx * sh + outboard * ch, fz],
        side * mz,
    )
}

/// One front corner's generalised force on its arm at `omega` under the tyre load `load` (held in
/// the wheel's axes), by virtual work on the reference's geometry: strut, unsprung weight, and the
/// tyre's force and moment at the steered contact point.
fn arm_force(
    r: &Reference,
    corner: &kingpin::model::macpherson::FrontCorner,
    side: f64,
    free_length: f64,
    omega: f64,
    rack: f64,
    load: [f64; 4],
) -> f64 {
    let h = 1e-6;
    let (here, up, down) = (
        r.at(omega, rack),
        r.at(omega + h, rack),
        r.at(omega - h, rack),
    );
    let rate = |f: fn(&CornerReading) -> f64| (f(&up) - f(&down)) / (2.0 * h);
    let strut_rate = rate(|c| c.strut_length);
    let centre_rate = rate(|c| c.wheel_centre[2]);
    // The aligning moment works through the wheel's turn about the vertical: its heading's rate.
    let heading_rate = -rate(|c| c.toe);
    let (force, mz) = knuckle_load(side, -here.toe, load);
    let v = here.contact_velocity;
    corner.strut_stiffness * (free_length - here.strut_length) * strut_rate
        - corner.unsprung_mass * G * centre_rate
        + force[0] * v[0]
        + force[1] * v[1]
        + force[2] * v[2]
        + mz * heading_rate
}

#[test]
fn steering_at_walking_pace_raises_the_body_as_the_virtual_work_statics_of_the_steered_wheels() {
    let fmu = common::load();
    let p = kingpin::fmu::default_vehicle();
    let s = p.statics().unwrap();
    // 30° of mean road-wheel angle on centre, at walking pace, held until the car settles.
    let theta = 30f64.to_radians() * s.ratio;
    let mut inst = common::start(
        &fmu,
        "walking",
        &[
            ("vehicle.speed", 1.0),
            ("manoeuvre.steering_amplitude", theta),
            ("manoeuvre.start_time", 0.0),
        ],
        kingpin::fmu::variables::manoeuvre::ISO7401_STEP,
    );
    let names = [
        "tyre.fl.vertical_force",
        "tyre.fr.vertical_force",
        "tyre.rl.vertical_force",
        "tyre.rr.vertical_force",
        "tyre.fl.lateral_force",
        "tyre.fr.lateral_force",
        "tyre.fl.deflection",
        "tyre.fr.deflection",
        "body.heave",
        "body.pitch",
        "steering.kingpin_moment_fl",
        "steering.kingpin_moment_fr",
        "steering.wheel_torque",
        "steering.road_wheel_angle_fl",
        "steering.road_wheel_angle_fr",
    ];
    let read = |inst: &mut fmi::import::Instance| {
        names.map(|n| {
            inst.get_real_by_name(n)
                .unwrap_or_else(|e| panic!("{n}: {e}"))
        })
    };
    let rest = read(&mut inst);
    for k in 0..800 {
        inst.do_step(k as f64 * 0.01, 0.01).expect("step");
    }
    let steady = read(&mut inst);
    let mut later = steady;
    for k in 800..900 {
        inst.do_step(k as f64 * 0.01, 0.01).expect("step");
        later = read(&mut inst);
    }
    assert!(
        (later[8] - steady[8]).abs() < 1e-6,
        "settled: {} {}",
        later[8],
        steady[8]
    );
    // The tyre loads in the wheels' axes: the drive force splits the rolling resistance of all
    // four over the front wheels; the aligning moment is the pneumatic trail's.
    let loads = |o: &[f64; 15], i: usize| {
        let drive = p.rolling_resistance * (o[0] + o[1] + o[2] + o[3]) / 2.0;
        let fy = o[4 + i];
        [
            drive - p.rolling_resistance * o[i],
            fy,
            o[i],
            -p.pneumatic_trail * fy,
        ]
    };
    let mut rise = [0.0; 2];
    for (i, side) in [(0, 1.0), (1, -1.0)] {
        let c = &p.front[i];
        let r = Reference::new(&Hardpoints::of_front_corner(c, side));
        // The free strut length that holds the zero state under its own tyre load.
        let zero = arm_force(&r, c, side, 0.0, 0.0, 0.0, loads(&rest, i));
        let design = r.at(0.0, 0.0);
        let h = 1e-6;
        let strut_rate = (r.at(h, 0.0).strut_length - r.at(-h, 0.0).strut_length) / (2.0 * h);
        let free_length = -zero / (c.strut_stiffness * strut_rate);
        // The arm's equilibrium with the rack at the steered travel (secant iteration).
        let rack = side * s.rack * theta;
        let force =
            |omega: f64| arm_force(&r, c, side, free_length, omega, rack, loads(&steady, i));
        let (mut a, mut b) = (0.0, 0.01);
        let (mut fa, mut fb) = (force(a), force(b));
        for _ in 0..40 {
            // The reference's force is a finite difference of an iterated solution: its noise,
            // a few 1e-7 N m, ends the iteration once the steps reach rounding.
            if fb.abs() < 1e-9 || (b - a).abs() < 1e-13 {
                break;
            }
            let next = b - fb * (b - a) / (fb - fa);
            (a, fa) = (b, fb);
            b = next;
            fb = force(b);
        }
        assert!(fb.abs() < 1e-6, "corner {i}: the arm's residual {fb} N m");
        let contact = r.at(b, rack).contact[2];
        // The body rises as its contact point drops against it, less the tyre's extra deflection.
        rise[i] = -(contact - design.contact[2]) - (steady[6 + i] - rest[6 + i]);
    }
    let statics = (rise[0] + rise[1]) / 2.0;
    let fmu_rise = (steady[8] - rest[8]) - s.corners[0][0] * (steady[9] - rest[9]);
    println!(
        "30° at walking pace (road-wheel angles {:.1}° / {:.1}°): the body's front rises {:.3} mm; \
         the virtual-work statics of the steered corners: {:.3} mm (left {:.3}, right {:.3})",
        steady[13].to_degrees(),
        steady[14].to_degrees(),
        fmu_rise * 1e3,
        statics * 1e3,
        rise[0] * 1e3,
        rise[1] * 1e3
    );
    assert!(statics > 2e-3, "steering lifts the body: {statics}");
    assert!(
        (fmu_rise - statics).abs() < 0.01 * statics,
        "front rise {fmu_rise} m against the statics' {statics} m"
    );
    // The kingpin moments turn the wheels back, and the driver holds against them.
    assert!(
        steady[10] + steady[11] < 0.0,
        "{} {}",
        steady[10],
        steady[11]
    );
    assert!(steady[12] > 0.0, "{}", steady[12]);
}

#[test]
fn released_steering_wheel_returns_more_with_more_caster_and_not_on_a_vertical_axis() {
    let fmu = common::load();
    let residual = |extra: &[(&str, f64)]| {
        let mut starts = vec![("vehicle.speed", 4.0), ("steering.wheel_angle", 2.0)];
        starts.extend_from_slice(extra);
        let mut inst = fmu.instantiate("release", false).expect("instantiate");
        inst.setup_experiment(None, 0.0, None).expect("setup");
        for (n, v) in &starts {
            inst.set_real_by_name(n, *v).expect(n);
        }
        let (control, _) = inst.lookup("steering.control").expect("control");
        let (manoeuvre, _) = inst.lookup("manoeuvre").expect("manoeuvre");
        inst.set_integer(&[control, manoeuvre], &[2, 1])
            .expect("torque control, external");
        inst.enter_initialization_mode().expect("init");
        inst.exit_initialization_mode().expect("exit");
        for k in 0..400 {
            inst.do_step(k as f64 * 0.01, 0.01).expect("step");
        }
        inst.get_real_by_name("steering.wheel_angle_applied")
            .expect("angle")
    };
    let with_geometry = residual(&[]);
    let vertical = common::vertical_steering_axis();
    let extra: Vec<(&str, f64)> = vertical.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let without = residual(&extra);
    // More top-mount offset (the top mount further behind the ball joint): more caster and more
    // trail, and a better return.
    let w = kingpin::model::logan::LCA_OUTER.at[0];
    let caster = |offset: f64| {
        residual(&[
            ("suspension.fl.top_mount.x", w - offset),
            ("suspension.fr.top_mount.x", w - offset),
        ])
    };
    let (less, more) = (caster(0.01), caster(0.04));
    assert!(
        more < with_geometry && with_geometry < less,
        "residual angle {less} (10 mm), {with_geometry} (default), {more} (40 mm) rad"
    );
    assert!(
        with_geometry < 2.0 * 0.5,
        "the released wheel returns towards centre: {with_geometry} rad"
    );
    assert!(
        without > 2.0 * 0.9,
        "on a vertical axis through the contact point nothing returns it: {without} rad"
    );
}

/// The car starts at rest in equilibrium on the road under its wheels (the tyre springs carrying the
/// weight) for every seed of every class, A to H, so nothing diverges at t = 0.
#[test]
fn the_car_starts_in_equilibrium_on_its_road() {
    let fmu = common::load();
    for class in 1..=8 {
        for seed in 1..=10 {
            let mut inst = fmu.instantiate("road", true).expect("instantiate");
            inst.setup_experiment(None, 0.0, None).expect("setup");
            inst.set_real_by_name("vehicle.speed", 20.0).expect("speed");
            let ids = ["manoeuvre", "road.class", "road.seed", "tyre.model"]
                .map(|n| inst.lookup(n).expect(n).0);
            inst.set_integer(&ids, &[8, class, seed, 2])
                .expect("settings");
            inst.enter_initialization_mode().expect("init");
            inst.exit_initialization_mode()
                .unwrap_or_else(|e| panic!("class {class}, seed {seed}: {e}"));
            // The springs carry the weight (the tyre dampers already feel the road's slope at
            // 20 m/s, so the loads themselves differ a little); on a warped road a wheel may hang.
            let springs: f64 = ["fl", "fr", "rl", "rr"]
                .map(|c| {
                    let mut get = |n: String| inst.get_real_by_name(&n).expect(c);
                    let k = get(format!("tyre.{c}.vertical_stiffness"));
                    let d = get(format!("tyre.{c}.deflection"));
                    kingpin::model::tyre::vertical_load(k, 0.0, d, 0.0)
                })
                .iter()
                .sum();
            let weight = inst.get_real_by_name("vehicle.mass").expect("mass") * G;
            assert!(
                (springs - weight).abs() < 1e-6 * weight,
                "class {class}, seed {seed}: the tyre springs carry {springs} N of {weight} N"
            );
            // And it drives off: the first 0.1 s complete on classes A–F. G and H at 20 m/s run
            // for 10 s or until a wheel meets the road beyond its tyre or its travel: a physical
            // divergence, after the start.
            let steps = if class >= 7 { 1000 } else { 10 };
            for k in 0..steps {
                match inst.do_step(k as f64 * 0.01, 0.01).expect("step") {
                    fmi::import::StepOutcome::Completed => {}
                    fmi::import::StepOutcome::Discarded {
                        last_successful_time,
                    } => {
                        let log: Vec<String> =
                            inst.take_log().into_iter().map(|m| m.message).collect();
                        assert!(
                            class >= 7
                                && last_successful_time > 0.0
                                && log
                                    .iter()
                                    .any(|m| m.contains("the rim would be on the road")
                                        || m.contains("beyond its bump or rebound stop")),
                            "class {class}, seed {seed}: diverged at {last_successful_time} s: {log:?}"
                        );
                        break;
                    }
                }
            }
        }
    }
}

/// The FMU's Wk-weighted comfort RMS (a continuous filter integrated with the model) against the
/// digital ISO 2631-1 filter of `metrics` applied to the seat and sprung-mass accelerations the FMU
/// outputs at 1 ms, on a class-C road.
#[test]
fn the_weighted_comfort_rms_agrees_with_the_digital_wk_filter() {
    let fmu = common::load();
    let mut inst = fmu.instantiate("wk", false).expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.set_real_by_name("vehicle.speed", 20.0).expect("speed");
    let (manoeuvre, _) = inst.lookup("manoeuvre").expect("manoeuvre");
    inst.set_integer(&[manoeuvre], &[8]).expect("rough road");
    inst.enter_initialization_mode().expect("init");
    inst.exit_initialization_mode().expect("exit");
    let (mut seat, mut sprung) = (vec![0.0], vec![0.0]);
    let (mut seat_wk, mut sprung_wk) = (vec![0.0], vec![0.0]);
    let h = 1e-3;
    for k in 0..8000 {
        inst.do_step(k as f64 * h, h).expect("step");
        seat.push(inst.get_real_by_name("seat.acceleration").expect("seat"));
        sprung.push(
            inst.get_real_by_name("body.heave_acceleration")
                .expect("body"),
        );
        seat_wk.push(inst.get_real_by_name("ride.seat_accel_wk").expect("wk"));
        sprung_wk.push(inst.get_real_by_name("ride.sprung_accel_wk").expect("wk"));
    }
    let digital = |x: &[f64]| metrics::ride::rms(&metrics::ride::wk_filter(x, h));
    // The weighted signals themselves, past the first 2 s (a window as a study would read them),
    // against the digital filter over the same window.
    for (name, weighted, signal) in [
        ("ride.seat_accel_wk", &seat_wk, &seat),
        ("ride.sprung_accel_wk", &sprung_wk, &sprung),
    ] {
        let windowed = metrics::ride::rms(&weighted[2000..]);
        let reference = metrics::ride::rms(&metrics::ride::wk_filter(signal, h)[2000..]);
        assert!(
            (windowed / reference - 1.0).abs() < 0.02,
            "{name}: {windowed} vs {reference}"
        );
    }
    // The same run at the default 10 ms communication steps: the filter is outside the error
    // control, and as accurate as the steps the road sets.
    let mut coarse = fmu.instantiate("wk10", false).expect("instantiate");
    coarse.setup_experiment(None, 0.0, None).expect("setup");
    coarse
        .set_real_by_name("vehicle.speed", 20.0)
        .expect("speed");
    coarse.set_integer(&[manoeuvre], &[8]).expect("rough road");
    coarse.enter_initialization_mode().expect("init");
    coarse.exit_initialization_mode().expect("exit");
    for k in 0..800 {
        coarse.do_step(k as f64 * 0.01, 0.01).expect("step");
    }
    // With the measurement from 2 s, the running RMS at 10 ms steps is the RMS of the weighted
    // signal over [2 s, 8 s] read at 1 ms.
    let mut late = fmu.instantiate("wk-late", false).expect("instantiate");
    late.setup_experiment(None, 0.0, None).expect("setup");
    late.set_real_by_name("vehicle.speed", 20.0).expect("speed");
    late.set_real_by_name("ride.measurement_start", 2.0)
        .expect("start");
    late.set_integer(&[manoeuvre], &[8]).expect("rough road");
    late.enter_initialization_mode().expect("init");
    late.exit_initialization_mode().expect("exit");
    for k in 0..800 {
        late.do_step(k as f64 * 0.01, 0.01).expect("step");
    }
    for (name, weighted) in [
        ("ride.seat_accel_wk_rms", &seat_wk),
        ("ride.sprung_accel_wk_rms", &sprung_wk),
    ] {
        let measured = late.get_real_by_name(name).expect(name);
        let reference = metrics::ride::rms(&weighted[2001..]);
        assert!(
            (measured / reference - 1.0).abs() < 0.01,
            "{name} from 2 s: {measured} vs {reference}"
        );
    }
    for (name, signal) in [
        ("ride.seat_accel_wk_rms", &seat),
        ("ride.sprung_accel_wk_rms", &sprung),
    ] {
        let fmu_value = inst.get_real_by_name(name).expect(name);
        let at_10_ms = coarse.get_real_by_name(name).expect(name);
        assert!(
            (at_10_ms / fmu_value - 1.0).abs() < 0.01,
            "{name}: {at_10_ms} at 10 ms steps vs {fmu_value} at 1 ms"
        );
        let reference = digital(signal);
        assert!(
            (fmu_value / reference - 1.0).abs() < 0.02,
            "{name}: {fmu_value} vs {reference}"
        );
        // Weighting takes off the wheel-hop content: below the plain RMS.
        let plain = metrics::ride::rms(signal);
        assert!(fmu_value < plain, "{name}: {fmu_value} vs plain {plain}");
    }
}
