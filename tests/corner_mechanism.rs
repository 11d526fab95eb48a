//! The front corner's closed-form mechanism (`kingpin::model::corner`, docs/model.md §1) against an
//! independent numerical solution of the same joints (`kingpin_oracle`: Gauss–Newton on
//! the joints' residuals, continued from the design position), on four cars: the Logan preset, an
//! arm axis inclined 5° in side view (anti-dive), an asymmetric car, and a ball joint 80 mm off the
//! strut's axis with the arm axis inclined in plan and side view. Over ±80 mm of wheel-centre
//! travel, ±4° of roll and the steer range: toe, camber, caster, inclination, scrub, trail, track,
//! recession, the side-view slopes of anti-dive and anti-lift, road-wheel angle and the roll centre agree to 1e-9 (rad, m); the tie rod's force
//! under a known moment about the steering axis agrees with the reference's virtual work to 1e-6.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use kingpin::model::corner::{Corner, CornerPoints, Pose, heading};
use kingpin::model::roll_centre_height;
use kingpin_oracle::{CornerReading, Hardpoints, Reference, roll_centre_of_lines};

type V3 = [f64; 3];

/// One side of a car as both computations take it.
struct Side {
    model: Corner,
    reference: Reference,
}

/// A car: its two sides (each in its own corner frame, y outboard), the half track at the design
/// contact points, and the rack travel either way.
struct Car {
    name: &'static str,
    sides: [Side; 2],
    half_track: f64,
    rack_travel: f64,
}

/// A corner's hardpoints as a plain table, with its static toe-in and camber.
#[derive(Clone, Copy)]
struct Table {
    arm: [V3; 2],
    ball_joint: V3,
    strut_lower: V3,
    top_mount: V3,
    tie_rod_outer: V3,
    tie_rod_inner: V3,
    wheel_centre: V3,
    wheel_radius: f64,
    toe: f64,
    camber: f64,
}

impl Table {
    fn side(&self) -> Side {
        let points = CornerPoints {
            arm_front: self.arm[0],
            arm_rear: self.arm[1],
            ball_joint: self.ball_joint,
            strut_lower: self.strut_lower,
            top_mount: self.top_mount,
            tie_rod_outer: self.tie_rod_outer,
            tie_rod_inner: self.tie_rod_inner,
            wheel_centre: self.wheel_centre,
            wheel_radius: self.wheel_radius,
        };
        // The model's arm coordinate turns about front − rear; the reference's about its second
        // point less its first.
        let h = Hardpoints {
            arm: [self.arm[1], self.arm[0]],
            ball_joint: self.ball_joint,
            strut_lower: self.strut_lower,
            top_mount: self.top_mount,
            tie_rod_outer: self.tie_rod_outer,
            tie_rod_inner: self.tie_rod_inner,
            wheel_centre: self.wheel_centre,
            wheel_radius: self.wheel_radius,
            static_toe: self.toe,
            static_camber: self.camber,
        };
        Side {
            model: Corner::new(&points, self.toe, self.camber).unwrap_or_else(|e| panic!("{e}")),
            reference: Reference::new(&h),
        }
    }

    /// The table with its arm axis turned by `angle` in side view about the ball joint's
    /// transverse plane (front pivot down for a positive angle).
    fn arm_inclined(mut self, angle: f64) -> Table {
        let t = angle.tan();
        for p in &mut self.arm {
            p[2] -= t * (p[0] - self.ball_joint[0]);
        }
        self
    }
}

/// The Logan preset's corners: the model from the FMU's parameters through
/// `FrontCorner::corner_points`, the reference from its own reading of the same hardpoints.
fn logan() -> Car {
    let p = kingpin::fmu::default_vehicle();
    let sides = [(0, 1.0), (1, -1.0)].map(|(i, side)| {
        let c = &p.front[i];
        Side {
            model: Corner::new(&c.corner_points(side), c.static_toe, c.static_camber).unwrap(),
            reference: Reference::new(&Hardpoints::of_front_corner(c, side)),
        }
    });
    Car {
        name: "Logan preset",
        sides,
        half_track: p.track_front() / 2.0,
        rack_travel: p.steering.rack_travel,
    }
}

/// The Logan's left corner as a table (its own points), for the variants.
fn logan_table() -> Table {
    let p = kingpin::fmu::default_vehicle();
    let q = p.front[0].corner_points(1.0);
    Table {
        arm: [q.arm_front, q.arm_rear],
        ball_joint: q.ball_joint,
        strut_lower: q.strut_lower,
        top_mount: q.top_mount,
        tie_rod_outer: q.tie_rod_outer,
        tie_rod_inner: q.tie_rod_inner,
        wheel_centre: q.wheel_centre,
        wheel_radius: q.wheel_radius,
        toe: 0.1f64.to_radians(),
        camber: -0.5f64.to_radians(),
    }
}

/// A B/C-segment corner whose ball joint sits 80 mm off the strut's axis (strut 7.5° inclined in
/// front view, the kingpin axis about 14.5°), its arm axis inclined 3.4° in plan and in side view.
fn offset_strut() -> Table {
    let top = [-0.02, 0.60, 0.78];
    let strut = 7.5f64.to_radians();
    let lower = [top[0] + 0.01, top[1] + 0.45 * strut.tan(), top[2] - 0.45];
    let slope = 3.4f64.to_radians().tan();
    Table {
        arm: [
            [0.10, 0.36 - 0.10 * slope, 0.16 - 0.10 * slope],
            [-0.25, 0.36 + 0.25 * slope, 0.16 + 0.25 * slope],
        ],
        ball_joint: [0.0, 0.765, 0.14],
        strut_lower: lower,
        top_mount: top,
        tie_rod_outer: [-0.135, 0.71, 0.21],
        tie_rod_inner: [-0.15, 0.33, 0.225],
        wheel_centre: [0.005, 0.80, 0.30],
        wheel_radius: 0.30,
        toe: 0.05f64.to_radians(),
        camber: -0.8f64.to_radians(),
    }
}

fn cars() -> Vec<Car> {
    let base = logan_table();
    let inclined = base.arm_inclined(5f64.to_radians());
    let mut right = base;
    right.top_mount[0] -= 0.012;
    right.top_mount[1] += 0.004;
    right.tie_rod_inner[2] += 0.003;
    right.tie_rod_outer[0] += 0.002;
    right.toe = -0.05f64.to_radians();
    right.camber = -0.2f64.to_radians();
    let offset = offset_strut();
    let travel = kingpin::fmu::default_vehicle().steering.rack_travel;
    vec![
        logan(),
        Car {
            name: "5° anti-dive arm",
            sides: [inclined.side(), inclined.side()],
            half_track: 0.75,
            rack_travel: travel,
        },
        Car {
            name: "asymmetric",
            sides: [base.side(), right.side()],
            half_track: 0.75,
            rack_travel: travel,
        },
        Car {
            name: "ball joint 80 mm off the strut",
            sides: [offset.side(), offset.side()],
            half_track: 0.76,
            rack_travel: 0.065,
        },
    ]
}

/// The model's figures and the reference's, side by side: toe, camber, caster, inclination, scrub,
/// trail, track (contact y), recession (wheel-centre x), contact height, and the side-view slopes
/// of the contact point's and the wheel centre's paths that anti-dive and anti-lift are made of.
fn figures(pose: &Pose, r: &CornerReading) -> [(&'static str, f64, f64); 11] {
    let a = pose.axis_angles();
    let slope = |v: V3| v[0] / v[2];
    [
        ("toe", -heading(pose.spin), r.toe),
        ("camber", pose.camber(), r.camber),
        ("caster", a.caster, r.caster),
        ("inclination", a.inclination, r.inclination),
        ("scrub", a.scrub_radius, r.scrub_radius),
        ("trail", a.caster_trail, r.caster_trail),
        ("track", pose.contact[1], r.contact[1]),
        ("recession", pose.wheel_centre[0], r.wheel_centre[0]),
        ("contact height", pose.contact[2], r.contact[2]),
        (
            "anti-dive slope",
            slope(pose.velocity(pose.contact)),
            slope(r.contact_velocity),
        ),
        (
            "anti-lift slope",
            slope(pose.velocity(pose.wheel_centre)),
            slope(r.wheel_centre_velocity),
        ),
    ]
}

/// The roll-centre height of the model's poses and of the reference's readings, each by its own
/// construction; each corner frame sits so that its design contact point is at the half track on
/// the ground.
fn roll_centres(car: &Car, poses: &[Pose; 2], readings: &[CornerReading; 2]) -> (f64, f64) {
    let pivot = [0, 1].map(|i| {
        let c = car.sides[i].model.solve(0.0, 0.0).contact;
        [car.half_track - c[1], -c[2]]
    });
    let side = [1.0, -1.0];
    let model = [0, 1].map(|i| {
        let (p, v) = (poses[i].contact, poses[i].velocity(poses[i].contact));
        (
            [side[i] * (pivot[i][0] + p[1]), pivot[i][1] + p[2]],
            [-side[i] * v[2], v[1]],
        )
    });
    let reference = [0, 1].map(|i| {
        let (p, v) = (readings[i].contact, readings[i].contact_velocity);
        (
            [side[i] * (pivot[i][0] + p[1]), pivot[i][1] + p[2]],
            [-side[i] * v[2], v[1]],
        )
    });
    (
        roll_centre_height(model[0], model[1]),
        roll_centre_of_lines(reference[0], reference[1]),
    )
}

#[test]
fn the_closed_form_corner_equals_the_numerical_one_on_four_cars() {
    let mut compared = 0;
    for car in cars() {
        let mut worst = (0.0f64, String::new());
        let mut check = |what: String, model: f64, reference: f64| {
            let d = (model - reference).abs();
            assert!(d.is_finite(), "{}: {what} not finite", car.name);
            if d > worst.0 {
                worst = (d, what);
            }
        };
        // Travel with the rack at five positions, and roll with it centred: the arm angles for
        // each wheel centre's travel and each contact point's roll travel, from the reference.
        let mut states = Vec::new();
        for mm in [-80.0, -40.0, 0.0, 40.0, 80.0] {
            let arms = car
                .sides
                .each_ref()
                .map(|s| s.reference.arm_for_travel(mm * 1e-3));
            for k in [-1.0, -0.5, 0.0, 0.5, 1.0] {
                states.push((format!("{mm} mm, rack {k}"), arms, k * car.rack_travel));
            }
        }
        for deg in [-4.0f64, -2.0, 2.0, 4.0] {
            let lift = car.half_track * deg.to_radians().sin();
            let arms = [
                car.sides[0].reference.arm_for_contact_travel(-lift),
                car.sides[1].reference.arm_for_contact_travel(lift),
            ];
            states.push((format!("roll {deg}°"), arms, 0.0));
        }
        for (label, arms, rack) in states {
            // The right corner's inner joint moves inboard (−s in its frame) as the rack goes left.
            let racks = [rack, -rack];
            let poses = [0, 1].map(|i| car.sides[i].model.solve(arms[i], racks[i]));
            let readings = [0, 1].map(|i| car.sides[i].reference.at(arms[i], racks[i]));
            for i in 0..2 {
                assert!(poses[i].reached, "{}: {label}", car.name);
                for (name, m, r) in figures(&poses[i], &readings[i]) {
                    check(format!("{label}, side {i}, {name}"), m, r);
                    compared += 1;
                }
            }
            let (m, r) = roll_centres(&car, &poses, &readings);
            check(format!("{label}, roll centre"), m, r);
        }
        println!(
            "{}: worst difference {:.2e} ({})",
            car.name, worst.0, worst.1
        );
        assert!(
            worst.0 < 1e-9,
            "{}: {} differs by {:e}",
            car.name,
            worst.1,
            worst.0
        );
    }
    assert!(compared > 4 * 29 * 2 * 11 - 1, "{compared}");
}

#[test]
fn the_offset_strut_car_is_the_one_described() {
    let t = offset_strut();
    let d = unit(sub(t.top_mount, t.strut_lower));
    let w = sub(t.ball_joint, t.strut_lower);
    let off = sub(w, scale(d, dot(w, d)));
    let offset = dot(off, off).sqrt();
    assert!((offset - 0.080).abs() < 1e-3, "{offset}");
    let strut = (-d[1] / d[2]).atan().to_degrees();
    assert!((strut - 7.5).abs() < 0.01, "{strut}");
    let a = t.side().model.solve(0.0, 0.0).axis_angles();
    let kpi = a.inclination.to_degrees();
    assert!((14.0..15.0).contains(&kpi), "{kpi}");
}

#[test]
fn the_tie_rod_force_under_a_known_axis_moment_equals_the_virtual_work_of_the_reference() {
    let moment = 25.0;
    for car in cars() {
        for (i, side) in car.sides.iter().enumerate() {
            for (arm, rack) in [(0.0, 0.0), (0.1, 0.02), (-0.08, -0.03)] {
                let pose = side.model.solve(arm, rack);
                // The model: the rod's tension that holds the moment, and the force along y that
                // holds the rack against the rod's pull −t n.
                let (lever, n) = pose.tie_rod();
                let tension = -moment / lever;
                let rack_force = tension * n[1];
                // The reference: with the arm held the knuckle turns about the fixed steering
                // axis; the rack force that holds the moment does the same virtual work,
                // F ds + M dδ = 0, with dδ/ds from central differences of the spin axis.
                let h = 1e-6;
                let (ahead, behind) = (
                    side.reference.at(arm, rack + h),
                    side.reference.at(arm, rack - h),
                );
                let here = side.reference.at(arm, rack);
                let u = unit(sub(pose.top_mount, here.ball_joint));
                let rate = turn_rate(u, [behind.spin, here.spin, ahead.spin], h);
                let reference = -moment * rate;
                assert!(
                    (rack_force - reference).abs() < 1e-6 * reference.abs(),
                    "{}, side {i}, arm {arm}, rack {rack}: {rack_force} against {reference}",
                    car.name
                );
                // And the rod's direction from the reference's joints.
                let rod = sub(pose.tie_rod_inner, here.tie_rod_outer);
                let along = rod[1] / dot(rod, rod).sqrt();
                assert!((along - n[1]).abs() < 1e-9, "{along} {}", n[1]);
            }
        }
    }
}

/// The wheel's rate of turn about the axis `u` from its spin axis a step `h` behind, at and a step
/// ahead (central differences): the part of the spin axis across `u` turns at u·(e₋ × e₊)/(2h|e⊥|²).
fn turn_rate(u: V3, [behind, here, ahead]: [V3; 3], h: f64) -> f64 {
    let across = sub(here, scale(u, dot(u, here)));
    dot(u, cross(behind, ahead)) / dot(across, across) / (2.0 * h)
}

/// The FMU's steering forces as the derivative reports them (`steering.{fl,fr}.tie_rod_force`,
/// `steering.rack_force`, `steering.wheel_torque`) hold the kingpin moments it reports by virtual
/// work, with the knuckles' turns per unit of rack and of steering-wheel angle from central
/// differences of the corners' poses (not the closed-form rates the model uses): each rod's pull
/// along the rack F_i = −M_i dδ_i/ds_i, the rack force Σ F_i, the wheel torque −Σ M_i dδ_i/dθ. On the
/// preset in a steady left turn at 20 m/s with the arms off their design position.
#[test]
fn the_fmu_s_tie_rod_rack_and_wheel_forces_hold_its_kingpin_moments_by_virtual_work() {
    use kingpin::model::vehicle::{self, Aux, Inputs, STATES, SteerInput};
    let p = kingpin::fmu::default_vehicle();
    let s = p.statics().unwrap();
    for (theta, arms) in [
        (0.6f64, [0.03, -0.02]),
        (-1.2, [-0.05, 0.04]),
        (2.5, [0.0, 0.0]),
    ] {
        let mut x = nalgebra::SVector::<f64, STATES>::zeros();
        x[vehicle::ARM] = arms[0];
        x[vehicle::ARM + 1] = arms[1];
        x[vehicle::V] = -0.4;
        x[vehicle::R] = 0.25;
        for i in 0..4 {
            x[vehicle::LAG + i] = 0.02 * theta.signum();
        }
        let inputs = Inputs {
            speed: 20.0,
            road: [0.0; 4],
            road_rate: [0.0; 4],
            steer: SteerInput::Angle(theta, 0.0),
            measuring: false,
        };
        let mut aux = Aux::default();
        vehicle::derivative(&p, &s, &x, &inputs, &mut aux);
        let h = 1e-6;
        let mut rack_force = 0.0;
        let mut torque = 0.0;
        for (i, arm) in arms.into_iter().enumerate() {
            let side = if i == 0 { 1.0 } else { -1.0 };
            // The moment about the axis in the corner's own frame (the right one mirrored).
            let local = side * aux.kingpin_moment[i];
            assert!(
                local.abs() > 1.0,
                "theta {theta}, corner {i}: no moment ({local} N m)"
            );
            let at = |t: f64| s.front_wheel(i, arm, t);
            let here = at(theta);
            let u = unit(sub(here.top_mount, here.ball_joint));
            let per_theta = turn_rate(u, [at(theta - h).spin, here.spin, at(theta + h).spin], h);
            // The corner's rack travel per steering-wheel angle, in its own frame.
            let per_rack = per_theta / (side * s.rack);
            let pull = -local * per_rack;
            let rod = sub(here.tie_rod_inner, here.tie_rod_outer);
            let along = rod[1] / dot(rod, rod).sqrt();
            let held = aux.tie_rod_force[i] * along;
            assert!(
                (held - pull).abs() < 1e-6 * pull.abs(),
                "theta {theta}, corner {i}: the rod holds {held} N along the rack, virtual work {pull} N"
            );
            rack_force += side * pull;
            torque -= local * per_theta;
        }
        assert!(
            (aux.rack_force - rack_force).abs() < 1e-6 * rack_force.abs(),
            "theta {theta}: rack force {} N, virtual work {rack_force} N",
            aux.rack_force
        );
        assert!(
            (aux.steering_torque - torque).abs() < 1e-6 * torque.abs(),
            "theta {theta}: wheel torque {} N m, virtual work {torque} N m",
            aux.steering_torque
        );
    }
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn scale(a: V3, k: f64) -> V3 {
    a.map(|x| x * k)
}

fn unit(a: V3) -> V3 {
    scale(a, 1.0 / dot(a, a).sqrt())
}
