//! The compliance rig (`kingpin::model::compliance_rig`, docs/model.md §3.4) against an independent
//! computation of the same axle: a multibody statics in absolute coordinates. Each arm and each
//! knuckle is a free rigid body (a translation and a rotation vector, turned by its own Rodrigues
//! matrix), the top mount's point and the rack have their own displacements, and every joint is a
//! nonlinear constraint equation with a Lagrange multiplier: the ball joint shared, the arm's turn
//! about its pivot line held (the rig holds the travel), the top mount on the knuckle's strut line,
//! the tie rod at its length, a rigid joint fixed. The bushings, the top mount, the strut spring
//! and the rack mount are energies; the loads are potentials. Newton's method on the Lagrangian's
//! stationarity (finite-difference Jacobian) finds the equilibrium under the static wheel loads and
//! the rig's ±3 kN (±100 N m), and the gradients follow as the rig takes them. It shares nothing with
//! the rig's minimisation over the joints' deflections on the closed-form mechanism but the
//! hardpoints, the rates, the spring's free length and the static loads (the car's statics). The two
//! agree to 1e-4 relative (measured: 1e-9 for forces, 2e-6 to 2e-5 for the aligning moment, whose
//! work the rig takes on sin θ n of the knuckle's turn and this statics on θ n), with the static
//! loads and without them.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use kingpin::model::compliance::{Axle, Bushing, Joints, RigCorner, front_axle};
use kingpin::model::compliance_rig::{self, Test};
use kingpin::model::vehicle::VehicleParams;
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

type V = Vector3<f64>;

/// One corner (corner frame: x forward, y outboard, z up), with its spring and static loads.
struct Corner {
    arm_front: V,
    arm_rear: V,
    ball_joint: V,
    top_mount: V,
    /// The knuckle's point on the strut axis at the foot of the ball joint's perpendicular.
    strut_foot: V,
    /// The strut's unit direction, towards the top mount.
    strut: V,
    tie_rod_outer: V,
    tie_rod_inner: V,
    wheel_centre: V,
    contact: V,
    spin: V,
    joints: Joints,
    /// Rate and free length.
    spring: (f64, f64),
    static_force: V,
    static_moment: V,
}

fn corner(p: &VehicleParams, i: usize, preload: bool) -> Corner {
    let f = &p.front[i];
    assert_eq!(
        f.static_toe, 0.0,
        "the oracle takes the knuckle at its design hardpoints"
    );
    let side = if i == 0 { 1.0 } else { -1.0 };
    let m = |a: [f64; 3]| V::new(a[0], side * a[1], a[2]);
    let h = &f.hardpoints;
    let (s, c) = f.static_camber.sin_cos();
    let spin = V::new(0.0, c, -s);
    let centre = m(h.wheel_center);
    // The disc's lowest point: down the wheel plane from the centre by the radius.
    let down = -(V::z() - spin * spin.z).normalize();
    let strut = (m(h.top_mount) - m(h.strut_lower)).normalize();
    let lower = m(h.strut_lower);
    let foot = lower + strut * (m(h.lca_outer) - lower).dot(&strut);
    let statics = p.statics().unwrap();
    let d = statics.front_dynamics(i);
    let length = (m(h.top_mount) - foot).dot(&strut);
    Corner {
        arm_front: m(h.lca_front),
        arm_rear: m(h.lca_rear),
        ball_joint: m(h.lca_outer),
        top_mount: m(h.top_mount),
        strut_foot: foot,
        strut,
        tie_rod_outer: m(h.tierod_outer),
        tie_rod_inner: m(h.tierod_inner),
        wheel_centre: centre,
        contact: centre + down * (centre.z / c),
        spin,
        joints: f.joints,
        spring: (
            f.strut_stiffness,
            if preload { d.free_length() } else { length },
        ),
        static_force: if preload {
            V::from(d.static_force)
        } else {
            V::zeros()
        },
        static_moment: if preload {
            V::new(0.0, 0.0, d.static_aligning)
        } else {
            V::zeros()
        },
    }
}

fn rodrigues(phi: &V) -> Matrix3<f64> {
    let angle = phi.norm();
    if angle == 0.0 {
        return Matrix3::identity();
    }
    let n = phi / angle;
    let k = Matrix3::new(0.0, -n.z, n.y, n.z, 0.0, -n.x, -n.y, n.x, 0.0);
    Matrix3::identity() + k * angle.sin() + k * k * (1.0 - angle.cos())
}

/// A rigid body's displacement from the design: x ↦ c + R(φ)(x − c) + t about its reference c.
struct Body {
    c: V,
    t: V,
    r: Matrix3<f64>,
    phi: V,
}

impl Body {
    fn of(c: V, q: &[f64]) -> Body {
        let phi = V::new(q[3], q[4], q[5]);
        Body {
            c,
            t: V::new(q[0], q[1], q[2]),
            r: rodrigues(&phi),
            phi,
        }
    }
    fn at(&self, x: &V) -> V {
        self.c + self.r * (x - self.c) + self.t
    }
}

/// Per corner 15 coordinates: arm (t, φ) 0–5, knuckle (t, φ) 6–11, top-mount point 12–14; then the
/// rack's displacement along the vehicle's y (30).
const PER: usize = 15;
const N: usize = 2 * PER + 1;

/// The axle's energy and constraint residuals at the coordinates `q` under the test's load `f`.
fn axle(corners: &[Corner; 2], rack_rate: f64, test: Test, f: f64, q: &[f64]) -> (f64, Vec<f64>) {
    let mut energy = 0.0;
    let mut g = Vec::new();
    let rack = q[N - 1];
    if rack_rate.is_finite() {
        energy += 0.5 * rack_rate * rack * rack;
    } else {
        g.push(rack);
    }
    for (i, c) in corners.iter().enumerate() {
        let side = if i == 0 { 1.0 } else { -1.0 };
        let q = &q[i * PER..(i + 1) * PER];
        let arm = Body::of(c.arm_rear, &q[0..6]);
        let knuckle = Body::of(c.ball_joint, &q[6..12]);
        let top = V::new(q[12], q[13], q[14]);
        let axis = (c.arm_front - c.arm_rear).normalize();
        let spring = |b: &Bushing, d: &V, n: &V| {
            let a = d.dot(n);
            0.5 * (b.radial * (d.norm_squared() - a * a) + b.axial * a * a)
        };
        for (point, bushing) in [
            (c.arm_front, c.joints.lca_front),
            (c.arm_rear, c.joints.lca_rear),
        ] {
            let d = arm.at(&point) - point;
            if bushing.is_rigid() {
                g.extend(d.iter());
            } else {
                energy += spring(&bushing, &d, &axis);
            }
        }
        if c.joints.top_mount.is_rigid() {
            g.extend(top.iter());
        } else {
            energy += spring(&c.joints.top_mount, &top, &c.strut);
        }
        g.push(arm.phi.dot(&axis));
        g.extend((arm.at(&c.ball_joint) - knuckle.at(&c.ball_joint)).iter());
        let mount = c.top_mount + top;
        let foot = knuckle.at(&c.strut_foot);
        let direction = knuckle.r * c.strut;
        let helper = if c.strut.z.abs() < 0.9 {
            V::z()
        } else {
            V::x()
        };
        let n1 = c.strut.cross(&helper).normalize();
        for n in [n1, c.strut.cross(&n1)] {
            g.push((knuckle.r * n).dot(&(mount - foot)));
        }
        let length = (mount - foot).dot(&direction);
        energy += 0.5 * c.spring.0 * (c.spring.1 - length).powi(2);
        let inner = c.tie_rod_inner + V::new(0.0, side * rack, 0.0);
        let rest = (c.tie_rod_outer - c.tie_rod_inner).norm();
        g.push((knuckle.at(&c.tie_rod_outer) - inner).norm() - rest);
        let (mut contact, mut centre, mut moment) = (c.static_force, V::zeros(), c.static_moment);
        match test {
            Test::LateralInPhase => contact.y += side * f,
            Test::LateralOpposed => contact.y += f,
            Test::Braking => contact.x -= f,
            Test::Traction => centre.x += f,
            Test::Aligning => moment.z += side * f,
        }
        energy -= contact.dot(&(knuckle.at(&c.contact) - c.contact))
            + centre.dot(&(knuckle.at(&c.wheel_centre) - c.wheel_centre))
            + moment.dot(&knuckle.phi);
    }
    (energy, g)
}

/// The stationarity of the Lagrangian E + λ·g: ∇E + Jᵀλ and g, by central differences.
fn residual(corners: &[Corner; 2], rack_rate: f64, test: Test, f: f64, y: &[f64]) -> DVector<f64> {
    let (q, lambda) = y.split_at(N);
    let h = 1e-6;
    let mut x = q.to_vec();
    let mut out = DVector::zeros(y.len());
    for j in 0..N {
        x[j] = q[j] + h;
        let (eu, gu) = axle(corners, rack_rate, test, f, &x);
        x[j] = q[j] - h;
        let (ed, gd) = axle(corners, rack_rate, test, f, &x);
        x[j] = q[j];
        let dg: f64 = (0..lambda.len()).map(|k| lambda[k] * (gu[k] - gd[k])).sum();
        out[j] = (eu - ed + dg) / (2.0 * h);
    }
    let (_, g) = axle(corners, rack_rate, test, f, q);
    for (k, v) in g.iter().enumerate() {
        out[N + k] = *v;
    }
    out
}

/// The equilibrium's knuckle poses under the test's load `f`.
fn equilibrium(corners: &[Corner; 2], rack_rate: f64, test: Test, f: f64) -> [Body; 2] {
    let q = coordinates(corners, rack_rate, test, f);
    [0, 1].map(|i| Body::of(corners[i].ball_joint, &q[i * PER + 6..i * PER + 12]))
}

/// The equilibrium's coordinates under the test's load `f`.
fn coordinates(corners: &[Corner; 2], rack_rate: f64, test: Test, f: f64) -> Vec<f64> {
    let m = axle(corners, rack_rate, test, f, &[0.0; N]).1.len();
    let mut y = vec![0.0; N + m];
    for _ in 0..30 {
        let r = residual(corners, rack_rate, test, f, &y);
        let h = 1e-5;
        let mut jac = DMatrix::zeros(N + m, N + m);
        let mut x = y.clone();
        for j in 0..N + m {
            // The multipliers are forces: a step in newtons of the same relative size.
            let step = if j < N { h } else { 1.0 };
            x[j] = y[j] + step;
            let up = residual(corners, rack_rate, test, f, &x);
            x[j] = y[j] - step;
            let down = residual(corners, rack_rate, test, f, &x);
            x[j] = y[j];
            jac.set_column(j, &((up - down) / (2.0 * step)));
        }
        let dy = jac
            .lu()
            .solve(&r)
            .expect("the multibody statics is singular");
        for (v, d) in y.iter_mut().zip(dy.iter()) {
            *v -= d;
        }
        if dy.rows(0, N).amax() < 1e-11 {
            break;
        }
    }
    y.truncate(N);
    y
}

/// Steer (vehicle z, left positive) and camber per unit load of `test`, and the wheel centres'
/// x and y (left positive), each [fl, fr], between the sweep's ends.
fn multibody(p: &VehicleParams, preload: bool, test: Test) -> ([f64; 2], [f64; 2], [[f64; 2]; 2]) {
    let corners = [corner(p, 0, preload), corner(p, 1, preload)];
    let range = test.range();
    let at = |f: f64| equilibrium(&corners, p.steering.rack_mount_rate, test, f);
    let (a, b) = (at(-range), at(range));
    let side = [1.0, -1.0];
    let spin = |k: &Body, c: &Corner| k.r * c.spin;
    let heading = |e: V| (-e.x / e.y).atan();
    let camber = |e: V| -e.z.asin();
    let per = |x: f64, y: f64| (y - x) / (2.0 * range);
    (
        [0, 1].map(|i| {
            side[i]
                * per(
                    heading(spin(&a[i], &corners[i])),
                    heading(spin(&b[i], &corners[i])),
                )
        }),
        [0, 1].map(|i| {
            per(
                camber(spin(&a[i], &corners[i])),
                camber(spin(&b[i], &corners[i])),
            )
        }),
        [0, 1].map(|i| {
            let (ca, cb) = (
                a[i].at(&corners[i].wheel_centre),
                b[i].at(&corners[i].wheel_centre),
            );
            [per(ca.x, cb.x), side[i] * per(ca.y, cb.y)]
        }),
    )
}

/// The rig's own gradients: with the static loads, as `kingpin kinematics` reports them
/// (`compliance_rig::analyse`), or on an axle without them (the spring at its design length).
fn rig(p: &VehicleParams, preload: bool, test: Test) -> ([f64; 2], [f64; 2], [[f64; 2]; 2]) {
    if preload {
        let all = compliance_rig::gradients(&compliance_rig::analyse(p, 3).unwrap());
        let r = all.iter().find(|r| r.test == test).unwrap();
        return (r.steer, r.camber, r.centre.map(|c| [c[0], c[1]]));
    }
    let s = p.statics().unwrap();
    let corners = [0, 1].map(|i| {
        let d = s.front_dynamics(i);
        RigCorner {
            corner: d.corner,
            joints: p.front[i].joints,
            spring: (d.strut_stiffness, d.corner.solve(0.0, 0.0).strut_length),
        }
    });
    let axle = Axle::new(corners, p.steering.rack_mount_rate).unwrap();
    let range = test.range();
    let at = |f: f64| {
        let loads = [0, 1].map(|i| test.loads(i, f));
        axle.solve(loads).unwrap().0
    };
    let (a, b) = (at(-range), at(range));
    let heading = |e: [f64; 3]| (-e[0] / e[1]).atan();
    let side = [1.0, -1.0];
    let per = |x: f64, y: f64| (y - x) / (2.0 * range);
    (
        [0, 1].map(|i| side[i] * per(heading(a[i].spin), heading(b[i].spin))),
        [0, 1].map(|i| per(-a[i].spin[2].asin(), -b[i].spin[2].asin())),
        [0, 1].map(|i| {
            let (ca, cb) = (a[i].wheel_centre, b[i].wheel_centre);
            [per(ca[0], cb[0]), side[i] * per(ca[1], cb[1])]
        }),
    )
}

/// The largest relative difference over `pairs`, each against the larger of its pair's size and
/// `floor` (a gradient that is nearly zero is compared against the test's scale).
fn worst(pairs: &[(f64, f64)], floor: f64) -> f64 {
    pairs
        .iter()
        .map(|&(a, b)| (a - b).abs() / a.abs().max(b.abs()).max(floor))
        .fold(0.0, f64::max)
}

/// Every gradient of every test, the rig's against the multibody statics', with and without the
/// static loads: the worst relative difference.
fn check(name: &str, p: &VehicleParams) {
    for preload in [true, false] {
        for test in Test::ALL {
            let ours = rig(p, preload, test);
            let theirs = multibody(p, preload, test);
            // Floors: a thousandth of a degree and a thousandth of a millimetre per kN (per 100 N m).
            let per = if test == Test::Aligning { 100.0 } else { 1e3 };
            let (angle, length) = (1e-3f64.to_radians() / per, 1e-6 / per);
            let angles: Vec<(f64, f64)> = (0..2)
                .flat_map(|i| [(ours.0[i], theirs.0[i]), (ours.1[i], theirs.1[i])])
                .collect();
            let lengths: Vec<(f64, f64)> = (0..2)
                .flat_map(|i| (0..2).map(move |k| (ours.2[i][k], theirs.2[i][k])))
                .collect();
            let (a, l) = (worst(&angles, angle), worst(&lengths, length));
            assert!(
                a < 1e-4 && l < 1e-4,
                "{name}, {} (static loads: {preload}): the rig's steer and camber gradients {:?} {:?} \
                 against {:?} {:?}, wheel centre {:?} against {:?}",
                test.name(),
                ours.0,
                ours.1,
                theirs.0,
                theirs.1,
                ours.2,
                theirs.2
            );
        }
    }
}

/// Each joint's deflection (its point on the arm or the strut against the body's) and the rack's
/// displacement under the static loads and each test's full load, the rig's equilibrium
/// (`Axle::solve`, which the FMU's joint outputs are linearised from) against the multibody
/// statics': to 1e-4 of the largest deflection (measured: 4e-10 of it, 5e-6 under the aligning
/// moment, whose work the two take on sin θ n and θ n).
fn check_deflections(name: &str, p: &VehicleParams) {
    let corners = [corner(p, 0, true), corner(p, 1, true)];
    let s = p.statics().unwrap();
    let front = [*s.front_dynamics(0), *s.front_dynamics(1)];
    let joints = [p.front[0].joints, p.front[1].joints];
    let (axle, statics) = front_axle(&front, joints, p.steering.rack_mount_rate).unwrap();
    for test in Test::ALL {
        let f = test.range();
        let q = coordinates(&corners, p.steering.rack_mount_rate, test, f);
        let loads = [0, 1].map(|i| {
            let t = test.loads(i, f);
            let add = |a: [f64; 3], b: [f64; 3]| [0, 1, 2].map(|k| a[k] + b[k]);
            kingpin::model::compliance::Loads {
                contact: add(statics[i].contact, t.contact),
                wheel_centre: add(statics[i].wheel_centre, t.wheel_centre),
                moment: add(statics[i].moment, t.moment),
            }
        });
        let (ours, rack) = axle.solve(loads).unwrap();
        let mut pairs = vec![(rack, q[N - 1])];
        for (i, c) in corners.iter().enumerate() {
            let arm = Body::of(c.arm_rear, &q[i * PER..i * PER + 6]);
            let theirs = [
                arm.at(&c.arm_front) - c.arm_front,
                arm.at(&c.arm_rear) - c.arm_rear,
                V::new(q[i * PER + 12], q[i * PER + 13], q[i * PER + 14]),
            ];
            for (j, t) in theirs.iter().enumerate() {
                pairs.extend((0..3).map(|k| (ours[i].deflection[j][k], t[k])));
            }
        }
        let largest = pairs.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
        let off = pairs.iter().map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(
            largest > 1e-4 && off < 1e-4 * largest,
            "{name}, {}: the rig's deflections differ from the multibody's by {off:e} m of \
             {largest:e} m: {pairs:?}",
            test.name()
        );
    }
}

#[test]
fn the_presets_compliance_gradients_equal_a_multibody_statics() {
    check("preset", &kingpin::fmu::default_vehicle());
}

#[test]
fn the_presets_joints_deflect_as_in_a_multibody_statics() {
    check_deflections("preset", &kingpin::fmu::default_vehicle());
}

#[test]
fn another_bushing_set_with_a_rigid_front_bushing_equals_a_multibody_statics() {
    let mut p = kingpin::fmu::default_vehicle();
    for f in &mut p.front {
        f.joints = Joints {
            lca_front: Bushing::RIGID,
            lca_rear: Bushing {
                radial: 1.2e6,
                axial: 0.3e6,
            },
            top_mount: Bushing {
                radial: 0.8e6,
                axial: 2.5e6,
            },
        };
    }
    p.front[1].joints.lca_rear.radial = 2.0e6;
    p.steering.rack_mount_rate = 3.0e6;
    check("soft rear bushing", &p);
    check_deflections("soft rear bushing", &p);
}
