//! The steering linkage from its hardpoints (docs/model.md §3.2): the road-wheel angles, toe, bump
//! steer, roll steer, ratio and Ackermann of the tie-rod model against an independent 3-D vector
//! numerical solution of the corner's constraint equations (`kingpin_oracle`: the
//! knuckle placed by Gauss–Newton on its joints' residuals, no code shared with `corner`), over
//! ±80 mm of travel, ±4° of roll and the whole steer range; the tie-rod and rack forces against
//! virtual work.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use kingpin::model::statics::Statics;
use kingpin::model::vehicle::VehicleParams;
use kingpin_oracle::{Hardpoints, Reference as Corner};

fn logan() -> VehicleParams {
    kingpin::fmu::default_vehicle()
}

/// A linkage with nothing special: the outer joints moved, a rack ahead of the axle on one car.
fn variants() -> Vec<VehicleParams> {
    let mut front_rack = logan();
    for (c, side) in front_rack.front.iter_mut().zip([1.0, -1.0]) {
        // Ahead of the axle the arms splay outboard for Ackermann.
        c.hardpoints.tierod_outer = [0.141, side * 0.7296, 0.285];
        c.hardpoints.tierod_inner = [0.131, side * 0.2809, 0.3264];
        c.static_toe = 0.1f64.to_radians();
    }
    let mut uneven = logan();
    uneven.front[0].hardpoints.tierod_outer[2] += 0.004;
    // The right rack joint 10 mm inboard (its y is negative).
    uneven.front[1].hardpoints.tierod_inner[1] += 0.01;
    uneven.front[1].static_toe = -0.15f64.to_radians();
    vec![logan(), front_rack, uneven]
}

/// The independent reference for one corner, and the rack's travel per steering-wheel radian for
/// this corner (its y, outboard), with the sign that turns the car left for a positive angle.
struct Reference {
    h: Corner,
    rack: f64,
    side: f64,
}

fn corner(p: &VehicleParams, i: usize) -> Corner {
    let side = if i == 0 { 1.0 } else { -1.0 };
    Corner::new(&Hardpoints::of_front_corner(&p.front[i], side))
}

fn references(p: &VehicleParams) -> [Reference; 2] {
    // Which way the rack must move for the left wheel to turn left.
    let left = corner(p, 0);
    let e = 1e-4;
    let sense = (left.at(0.0, -e).toe - left.at(0.0, e).toe).signum();
    [0, 1].map(|i| {
        let side = if i == 0 { 1.0 } else { -1.0 };
        Reference {
            h: corner(p, i),
            rack: side * sense * p.steering.rack_gain,
            side,
        }
    })
}

impl Reference {
    /// The road-wheel angle (vehicle axes, left positive) at arm `omega`, steering-wheel `theta`.
    fn angle(&self, omega: f64, theta: f64) -> f64 {
        -self.side * self.h.at(omega, self.rack * theta).toe
    }

    /// The arm angle for a wheel-centre travel `z`.
    fn arm(&self, z: f64) -> f64 {
        self.h.arm_for_travel(z)
    }
}

fn statics(p: &VehicleParams) -> Statics {
    p.statics().unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn road_wheel_angles_and_toe_equal_the_vector_computation_over_travel_roll_and_steer() {
    for p in variants() {
        let s = statics(&p);
        let r = references(&p);
        let lock = p.steering.lock();
        let mut cases = Vec::new();
        for mm in (-80..=80).step_by(20) {
            let z = f64::from(mm) * 1e-3;
            cases.push([z, z]);
        }
        for deg in -4..=4 {
            // Roll: the left wheel drops against the body, the right rises.
            let z = p.track_front() / 2.0 * f64::from(deg).to_radians().sin();
            cases.push([-z, z]);
        }
        let mut worst: f64 = 0.0;
        for z in cases {
            let omega = [r[0].arm(z[0]), r[1].arm(z[1])];
            for j in -5..=5 {
                let theta = lock * f64::from(j) / 5.0;
                let model = s.road_wheel_angles(omega, theta);
                let kc = s.steering_kinematics(omega, theta);
                for i in 0..2 {
                    let reference = r[i].angle(omega[i], theta);
                    worst = worst.max((model[i] - reference).abs());
                    assert!(
                        (model[i] - reference).abs() < 1e-9,
                        "corner {i} at travel {z:?}, θ {theta}: {} vs {reference}",
                        model[i]
                    );
                    // Toe-in is the angle with the wheel's front inboard: −δ on the left, +δ on
                    // the right.
                    let toe = -r[i].side * reference;
                    assert!(
                        (kc.toe[i] - toe).abs() < 1e-9,
                        "toe {i}: {} vs {toe}",
                        kc.toe[i]
                    );
                }
            }
        }
        println!("road-wheel angles: largest difference {worst:.2e} rad");
    }
}

#[test]
fn bump_steer_roll_steer_and_ratio_equal_the_vector_computation() {
    for p in variants() {
        let s = statics(&p);
        let r = references(&p);
        for mm in (-80..=80).step_by(40) {
            for theta in [0.0, 1.5, -4.0] {
                let z = f64::from(mm) * 1e-3;
                let omega = [r[0].arm(z), r[1].arm(z)];
                let kc = s.steering_kinematics(omega, theta);
                let h = 1e-5;
                for i in 0..2 {
                    // Toe against the steered wheel's own wheel-centre travel, the rack held, by
                    // central differences of the reference.
                    let at = |d: f64| r[i].h.at(omega[i] + d, r[i].rack * theta);
                    let (up, down) = (at(h), at(-h));
                    let bump = (up.toe - down.toe) / (up.wheel_centre[2] - down.wheel_centre[2]);
                    assert!(
                        (kc.bump_steer[i] - bump).abs() < 1e-9,
                        "bump steer {i} at {mm} mm, θ {theta}: {} vs {bump}",
                        kc.bump_steer[i]
                    );
                    let e = 1e-6;
                    let ratio = 2.0 * e
                        / (r[i].angle(omega[i], theta + e) - r[i].angle(omega[i], theta - e));
                    assert!(
                        (kc.ratio[i] / ratio - 1.0).abs() < 1e-7,
                        "ratio {i}: {} vs {ratio}",
                        kc.ratio[i]
                    );
                }
            }
        }
        // Roll steer at the design position: the contact points move ∓t/2 per radian of roll.
        let kc = s.steering_kinematics([0.0; 2], 0.0);
        let e = 1e-5;
        for (i, reference) in r.iter().enumerate() {
            let rise = p.track_front() / 2.0 * e * if i == 0 { -1.0 } else { 1.0 };
            let up = reference.angle(reference.h.arm_for_contact_travel(rise), 0.0);
            let down = reference.angle(reference.h.arm_for_contact_travel(-rise), 0.0);
            let roll_steer = (up - down) / (2.0 * e);
            assert!(
                (kc.roll_steer[i] - roll_steer).abs() < 1e-8,
                "roll steer {i}: {} vs {roll_steer}",
                kc.roll_steer[i]
            );
        }
    }
}

#[test]
fn ackermann_matches_the_cotangent_rule_from_the_vector_computation() {
    for p in variants() {
        let s = statics(&p);
        let r = references(&p);
        let lock = p.steering.lock();
        // Inner and outer wheel at five steering-wheel angles.
        for j in 1..=5 {
            let theta = lock * f64::from(j) / 5.0;
            let model = s.road_wheel_angles([0.0; 2], theta);
            for i in 0..2 {
                assert!((model[i] - r[i].angle(0.0, theta)).abs() < 1e-9);
            }
        }
        // The steering-wheel angle that turns the inner (left) wheel 20° from its straight-ahead.
        let straight = [r[0].angle(0.0, 0.0), r[1].angle(0.0, 0.0)];
        let target = 20f64.to_radians();
        let (mut lo, mut hi) = (0.0, lock);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if r[0].angle(0.0, mid) - straight[0] < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let theta = 0.5 * (lo + hi);
        let (inner, outer) = (
            r[0].angle(0.0, theta) - straight[0],
            r[1].angle(0.0, theta) - straight[1],
        );
        let expected =
            100.0 * (1.0 / outer.tan() - 1.0 / inner.tan()) * p.wheelbase / p.track_front();
        let kc = s.steering_kinematics([0.0; 2], theta);
        assert!(
            (kc.ackermann - expected).abs() < 1e-9 * expected.abs().max(1.0),
            "Ackermann {} % vs {expected} %",
            kc.ackermann
        );
        assert!(expected > 0.0 && expected < 150.0, "{expected} %");
        println!("Ackermann at 20° inner: {expected:.2} %");
    }
}

#[test]
fn ackermann_is_continuous_through_centre_at_any_travel() {
    // Within ±5° of mean steer (as a steering-wheel angle through the on-centre ratio) the output is
    // the straight line between the cotangent rule's values at ±5° at the current travel, and the
    // cotangent rule beyond: checked against the vector computation at the design position, in
    // heave and in roll, on every variant, and swept finely through both ends of the band.
    for p in variants() {
        let s = statics(&p);
        let r = references(&p);
        let (l, w) = (p.wheelbase, p.track_front());
        let band = 5f64.to_radians() * s.ratio;
        for z in [[0.0, 0.0], [0.04, 0.04], [-0.03, 0.03]] {
            let omega = [r[0].arm(z[0]), r[1].arm(z[1])];
            let straight = [r[0].angle(omega[0], 0.0), r[1].angle(omega[1], 0.0)];
            let rule = |theta: f64| {
                let d = [0, 1].map(|i| r[i].angle(omega[i], theta) - straight[i]);
                let (inner, outer) = if d[0] + d[1] > 0.0 {
                    (d[0], d[1])
                } else {
                    (-d[1], -d[0])
                };
                100.0 * (1.0 / outer.tan() - 1.0 / inner.tan()) * l / w
            };
            let expected = |theta: f64| {
                if theta.abs() >= band {
                    rule(theta)
                } else {
                    let t = 0.5 * (theta / band + 1.0);
                    rule(-band) + t * (rule(band) - rule(-band))
                }
            };
            let n = 600;
            let sweep: Vec<f64> = (-n..=n)
                .map(|k| {
                    let theta = 2.0 * band * f64::from(k) / f64::from(n);
                    let a = s.steering_kinematics(omega, theta).ackermann;
                    let want = expected(theta);
                    assert!(
                        a.is_finite() && (a - want).abs() < 1e-6,
                        "{z:?} at {theta}: {a} % against {want} %"
                    );
                    a
                })
                .collect();
            // At each end of the band (k = ±n/2) the step is no larger than the sweep's own steps
            // beside it.
            for end in [n / 2, 3 * n / 2] {
                let step = |k: usize| (sweep[k + 1] - sweep[k]).abs();
                let (k, beside) = (
                    end as usize,
                    step(end as usize - 2).max(step(end as usize + 2)),
                );
                let jump = step(k - 1).max(step(k));
                assert!(
                    jump <= 2.0 * beside + 1e-9,
                    "{z:?}: step {jump} % at the band's end, {beside} % beside it"
                );
            }
        }
    }
}

#[test]
fn the_symmetric_preset_has_zero_toe_and_its_mirror_images_mirror() {
    let p = logan();
    let s = statics(&p);
    let kc = s.steering_kinematics([0.0; 2], 0.0);
    assert!(
        kc.toe[0].abs() < 1e-12 && kc.toe[1].abs() < 1e-12,
        "{:?}",
        kc.toe
    );
    for theta in [0.3, 2.0, 5.0] {
        let a = s.road_wheel_angles([0.0; 2], theta);
        let b = s.road_wheel_angles([0.0; 2], -theta);
        assert!((a[0] + b[1]).abs() < 1e-12 && (a[1] + b[0]).abs() < 1e-12);
    }
}

/// Straight pull through the FMU (the wheel held to 3 s, then hands off): the holding torque and the
/// lateral drift over the next 100 m, on a smooth road or on the class-C road of `seed`.
fn pull(fmu: &fmi::import::Fmu, reals: &[(&str, f64)], seed: Option<i32>) -> (f64, f64) {
    let mut inst = fmu.instantiate("pull", false).expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    for (n, v) in reals {
        inst.set_real_by_name(n, *v).expect("set start value");
    }
    let mut integers = vec![("manoeuvre", 9)];
    if let Some(seed) = seed {
        integers.extend([("road.profile", 2), ("road.class", 3), ("road.seed", seed)]);
    }
    for (n, v) in integers {
        let (vr, _) = inst.lookup(n).expect(n);
        inst.set_integer(&[vr], &[v]).expect(n);
    }
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    for k in 0..900 {
        inst.do_step(k as f64 * 0.01, 0.01).expect("step");
    }
    (
        inst.get_real_by_name("pull.holding_torque")
            .expect("torque"),
        inst.get_real_by_name("pull.lateral_drift").expect("drift"),
    )
}

#[test]
fn mirror_image_tie_rod_offsets_give_mirror_image_pull() {
    let fmu = common::load();
    // A shorter steering arm on one side (outer joint 3 mm further inboard): that wheel's moment
    // reaches the rack with more leverage, so the two wheels' moments no longer cancel at the wheel.
    let y = logan().front[0].hardpoints.tierod_outer[1] - 0.003;
    // The driver's seat on the centreline: the car's only other asymmetry.
    let (tl, dl) = pull(
        &fmu,
        &[("suspension.fl.tierod_outer.y", y), ("seat.y", 0.0)],
        None,
    );
    let (tr, dr) = pull(
        &fmu,
        &[("suspension.fr.tierod_outer.y", -y), ("seat.y", 0.0)],
        None,
    );
    // Small (the moments at zero steer are), but a pull, and mirrored: the drift to 1e-12 m, the
    // torque to 1e-11 N m. The torque is the small difference of the two wheels' moments about
    // their axes (±15.9 N m each, `steering.kingpin_moment_*`), and the mirrored runs round those
    // differently (the wheels' sums in the other order) over a run's thousands of steps: 1e-11 N m
    // is 6e-13 of them (2e-12 N m measured).
    assert!(
        tl.abs() > 1e-5 && dl.abs() > 1e-5,
        "a pull: {tl} N m, {dl} m"
    );
    assert!(
        (tl + tr).abs() < 1e-11 && (dl + dr).abs() < 1e-12,
        "mirror images: {tl} vs {tr} N m, {dl} vs {dr} m"
    );
}

/// One output of the kingpin FMU just after initialisation, with `reals` set.
fn at_start(fmu: &fmi::import::Fmu, reals: &[(&str, f64)], name: &str) -> f64 {
    let mut inst = fmu.instantiate("start", false).expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    for (n, v) in reals {
        inst.set_real_by_name(n, *v).expect("set start value");
    }
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst.get_real_by_name(name).expect(name)
}

/// docs/model.md §3.2, "one outer joint higher", step by step. Bump steer: raising one outer joint
/// makes that wheel toe out in bump (its tie rod, behind the axle, pulls the arm inboard as the
/// knuckle rises), by about Δz/(L a) per metre of travel. Drift: each wheel's load turns it towards
/// toe-in with F_z (d sin τ + t sin σ); raising the joint cuts that arm's leverage, the ratio rising
/// by Δz (sin σ/L − sin τ/a); so the lowered side's toe-in wins at the rack and the axle steers
/// towards the raised side. The column's friction holds most of that on a smooth road; a rough road
/// dithers the friction, and the car drifts as with a frictionless column.
#[test]
fn a_two_millimetre_outer_joint_height_difference_gives_bump_steer_and_drift_of_the_argued_sign() {
    let p = logan();
    let raise = |dz: f64| {
        let mut q = p.clone();
        q.front[0].hardpoints.tierod_outer[2] += dz;
        q.front[1].hardpoints.tierod_outer[2] -= dz;
        q
    };
    let centred = |q: &VehicleParams| statics(q).steering_kinematics([0.0; 2], 0.0);
    let (base, raised) = (centred(&p), centred(&raise(0.001)));
    let difference =
        (raised.bump_steer[0] - raised.bump_steer[1]) - (base.bump_steer[0] - base.bump_steer[1]);
    // The hand estimate: 2 mm over the rod length and the steering arm's lever about the axis.
    let h = p.front[0].hardpoints;
    let length = (0..3)
        .map(|j| (h.tierod_outer[j] - h.tierod_inner[j]).powi(2))
        .sum::<f64>()
        .sqrt();
    let arm = h.lca_outer[0] - h.tierod_outer[0];
    let hand = -0.002 / (length * arm);
    assert!(
        difference < 0.0,
        "left more toe-out in bump: {difference} rad/m"
    );
    assert!(
        (difference / hand - 1.0).abs() < 0.3,
        "bump-steer difference {difference} rad/m vs hand estimate {hand} rad/m"
    );

    // 1. The load's moment about each steering axis, towards toe-in (the left wheel's front turned
    //    right: negative in vehicle axes), against F_z (d sin τ + t sin σ).
    let s = statics(&p);
    let angles = s.rest()[0].axis_angles();
    let toe_in = s.loads[0]
        * (angles.scrub_radius * angles.caster.sin()
            + angles.caster_trail * angles.inclination.sin());
    let fmu = common::load();
    let moment = at_start(&fmu, &[], "steering.kingpin_moment_fl");
    assert!(
        moment < 0.0 && (-moment / toe_in - 1.0).abs() < 0.05,
        "toe-in moment {moment} N m, hand {toe_in} N m"
    );
    // 2. The raised arm's ratio rises (less leverage), the lowered one's falls, by about
    //    Δz (sin σ/L − sin τ/a) of the ratio per metre.
    let per_metre = angles.inclination.sin() / length - angles.caster.sin() / arm;
    let rise = [0, 1].map(|i| (raised.ratio[i] / base.ratio[i] - 1.0) / 0.001);
    assert!(
        rise[0] > 0.0 && rise[1] < 0.0,
        "ratio per metre of height: {rise:?}"
    );
    assert!(
        ((rise[0] - rise[1]) / (2.0 * per_metre) - 1.0).abs() < 0.15,
        "ratio rise {rise:?} per metre vs hand {per_metre}"
    );
    // 3. The lowered side's toe-in moment wins: held straight on a smooth road, the driver holds the
    //    axle against a pull to the left (a negative, clockwise torque) of 2 Δz × that × M / i.
    let z = h.tierod_outer[2];
    let left_up = [
        ("suspension.fl.tierod_outer.z", z + 0.001),
        ("suspension.fr.tierod_outer.z", z - 0.001),
    ];
    let right_up = [
        ("suspension.fl.tierod_outer.z", z - 0.001),
        ("suspension.fr.tierod_outer.z", z + 0.001),
    ];
    let (held, smooth) = pull(&fmu, &left_up, None);
    let holding_hand = -0.002 * per_metre * moment.abs() / base.ratio[0];
    assert!(
        held < 0.0 && (held / holding_hand - 1.0).abs() < 0.15,
        "holding torque {held} N m, hand {holding_hand} N m"
    );
    // 4. Let go, the car drifts towards the raised side, a little with the column's friction and
    //    more without.
    let frictionless = |reals: &[(&str, f64)]| {
        let mut r = reals.to_vec();
        r.push(("steering.friction", 0.0));
        pull(&fmu, &r, None).1
    };
    let smooth_pair = smooth - pull(&fmu, &right_up, None).1;
    let free_pair = frictionless(&left_up) - frictionless(&right_up);
    assert!(
        smooth_pair > 0.0 && free_pair > 2.0 * smooth_pair,
        "smooth road: {smooth_pair} m with friction, {free_pair} m without"
    );
    // On class-C roads, paired (the same road both ways): left raised against right raised.
    let mut pairs = Vec::new();
    for seed in 1..=36 {
        let left = pull(&fmu, &left_up, Some(seed)).1;
        let right = pull(&fmu, &right_up, Some(seed)).1;
        pairs.push(left - right);
    }
    let n = pairs.len() as f64;
    let mean = pairs.iter().sum::<f64>() / n;
    let se = (pairs.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt();
    println!(
        "bump-steer difference {:.4} deg/100 mm (hand {:.4}); toe-in moment {:.2} N m (hand {:.2}); \
         ratio {:.4} %/mm (hand {:.4}); holding torque {:.3} mN m (hand {:.3}); drift over 100 m, \
         left raised less right raised: smooth {:.2} mm, frictionless {:.2} mm, class C {:.1} ± {:.1} mm \
         (n = 36)",
        difference.to_degrees() * 0.1,
        hand.to_degrees() * 0.1,
        -moment,
        toe_in,
        (rise[0] - rise[1]) / 2.0 * 1e-1,
        per_metre * 1e-1,
        held * 1e3,
        holding_hand * 1e3,
        smooth_pair * 1e3,
        free_pair * 1e3,
        mean * 1e3,
        se * 1e3
    );
    assert!(
        mean > se && (mean - free_pair).abs() < 2.0 * se,
        "towards the raised side, as a frictionless column: {mean} m (standard error {se} m), \
         frictionless smooth road {free_pair} m"
    );
}

#[test]
fn a_linkage_that_steers_one_wheel_the_other_way_is_refused_by_name() {
    // The right steering arm mirrored ahead of its ball joint while its rack joint stays behind:
    // the right wheel turns against the left one, and no Ackermann reading is defined.
    let mut p = logan();
    p.front[1].hardpoints.tierod_outer[0] = -p.front[1].hardpoints.tierod_outer[0];
    let e = p.statics().err().map(|e| e.to_string()).unwrap_or_default();
    assert!(
        e.starts_with("suspension.fr: a steering-wheel angle of") && e.contains("the other way"),
        "{e}"
    );
}

#[test]
fn the_figures_docs_logan_md_states_are_the_model_s() {
    // docs/logan.md describes the preset's linkage and its K&C summary in numbers; each is read
    // here from the model, at the precision the text gives it, so the text cannot drift from the
    // preset.
    let p = logan();
    let s = statics(&p);
    let r = references(&p);
    let h = &p.front[0].hardpoints;
    let rod = (0..3)
        .map(|k| (h.tierod_outer[k] - h.tierod_inner[k]).powi(2))
        .sum::<f64>()
        .sqrt();
    let ackermann = |theta: f64| s.steering_kinematics([0.0; 2], theta).ackermann;
    let toe_out = |z: f64| {
        let omega = [r[0].arm(z), r[1].arm(z)];
        -s.steering_kinematics(omega, 0.0).toe[0].to_degrees()
    };
    let e = 1e-4;
    let bump_steer = (toe_out(-e) - toe_out(e)) / (2.0 * e) * 0.1;
    let figures = [
        format!("each tie rod is {:.1} mm long", rod * 1e3),
        format!("{:.0} % on centre", ackermann(0.0)),
        format!(
            "{:.0} % at 270° of steering-wheel angle",
            ackermann(270f64.to_radians())
        ),
        format!("{:.0} % at lock", ackermann(p.steering.lock())),
        format!("{:.1}:1 on centre", s.ratio),
        format!("{:.2}° at 55 mm of rebound", toe_out(-0.055)),
        format!("{:.2}° at 55 mm of bump", toe_out(0.055)),
        format!("{:.2}° at 80 mm of\nrebound", toe_out(-0.08)),
        format!("{:.2}° at 80 mm of bump", toe_out(0.08)),
        format!("{:.3}°/100 mm on centre", bump_steer.abs()),
        format!(
            "Roll steer on centre is {:.4}°/°",
            s.steering_kinematics([0.0; 2], 0.0).roll_steer[0].abs()
        ),
    ];
    // The K&C summary's table, from `kinematics::summary` at the precision the table gives.
    let summary = kingpin::model::kinematics::summary(&p).expect("summary");
    let value = |label: &str| {
        summary
            .iter()
            .find(|f| f.label == label)
            .expect(label)
            .value[0]
    };
    let signed = |v: f64, digits: usize| {
        let text = format!("{:+.*}", digits, v);
        text.replacen('-', "−", 1)
    };
    // (the table's row, the summary's label, the digits, the unit and what follows it)
    let signed_rows = [
        (
            "bump steer (toe-in)",
            "bump steer (toe-in)",
            4,
            "°/100 mm |",
        ),
        (
            "camber change",
            "camber change (bump camber)",
            3,
            "°/100 mm |",
        ),
        ("caster change", "caster change", 3, "°/100 mm |"),
        (
            "kingpin inclination change",
            "kingpin inclination change",
            3,
            "°/100 mm |",
        ),
        (
            "track change at the contact point",
            "track change (contact point, outboard)",
            2,
            "mm/100 mm",
        ),
        (
            "wheel-centre x",
            "wheel-centre x (forward; negative: recession)",
            2,
            "mm/100 mm",
        ),
        (
            "roll-centre height change",
            "roll centre height change",
            1,
            "mm/100 mm |",
        ),
        ("roll steer", "roll steer", 4, "°/° |"),
        (
            "roll camber against the ground",
            "roll camber (against the ground)",
            3,
            "°/°",
        ),
    ];
    let figures = figures
        .into_iter()
        .chain(signed_rows.map(|(row, label, digits, unit)| {
            format!("| {row} | {} {unit}", signed(value(label), digits))
        }))
        .chain([
            format!(
                "| wheel rate, ride rate | {:.2} N/mm, {:.2} N/mm |",
                value("wheel rate (at the contact point)"),
                value("ride rate (wheel rate and tyre in series)")
            ),
            format!(
                "| spring motion ratio | {:.3} |",
                value("spring motion ratio (strut per wheel travel)")
            ),
            format!(
                "| front roll stiffness | {:.0} N m/° |",
                value("front roll stiffness (springs and bar)")
            ),
            format!(
                "| anti-dive, anti-lift | {:.1} %, {} % |",
                value("anti-dive"),
                signed(value("anti-lift (traction)"), 1).trim_start_matches('+')
            ),
        ]);
    let figures: Vec<String> = figures.collect();
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/logan.md"),
    )
    .expect("docs/logan.md");
    let text = text.replace("\n  ", "\n");
    let missing: Vec<&String> = figures
        .iter()
        .filter(|f| !text.contains(f.as_str()))
        .collect();
    assert!(missing.is_empty(), "docs/logan.md does not say {missing:?}");
    // The README's summary of the same linkage, one phrase.
    let readme =
        std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
            .expect("README.md");
    let summary = format!(
        "{:.1}:1 on centre, {:.0} % Ackermann rising to {:.0} % at lock, {:.1} turns lock to lock, and toe-out of {:.2}° at 80 mm of rebound and {:.2}° at 80 mm of bump",
        s.ratio,
        ackermann(0.0),
        ackermann(p.steering.lock()),
        2.0 * p.steering.lock() / std::f64::consts::TAU,
        toe_out(-0.08),
        toe_out(0.08)
    );
    let readme = readme.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        readme.contains(&summary),
        "README.md does not say {summary:?}"
    );
}
