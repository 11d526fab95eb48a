//! The front axle's compliant joints (docs/model.md §3.4): the lower arm's two bushings, the strut's
//! top mount and the rack's mounting, and the axle's static equilibrium under loads at the wheels
//! with the body held, as a kinematics-and-compliance rig holds it.
//!
//! Each joint is a linear spring in its own axes: a bushing's axial rate along its axis (the arm's
//! pivot line for the arm's bushings, the strut's design axis for the top mount) and its radial
//! rate across it; the rack mount a rate along y. A joint whose rates are both infinite is rigid.
//! The bushings' torsional rates (about their own axes) are left out: they stiffen the arm's turn
//! about its pivot line, which is the spring's travel, not a compliance.
//!
//! The equilibrium is the minimum of the axle's potential energy over the joints' deflections, with
//! each arm's turn about its pivot line held at the design position (the rig holds the wheel's
//! travel) and the steering wheel held on centre. The coordinates, per corner: the arm's small
//! rigid motion (a translation, and a rotation normal to its pivot line; about the rigid bushing
//! when one is rigid), and the top mount's displacement; for the axle, the rack's. For each value
//! of them the knuckle is placed in closed form on its joints ([`Corner::place`]), so the solution
//! keeps every joint of the mechanism exactly. The energy: the joints' springs, the strut spring
//! ½ k_s (λ_free − τ)², and the loads' potential −F·Δx at the knuckle points they act on (the
//! contact point for the tyre's and the brake's forces, the wheel centre for the drive's) and −M·θ
//! for a moment on the knuckle. Newton's method on its gradient (central differences) with the
//! Hessian at the start finds the minimum; the deflections are millimetres, so it converges in a
//! few steps.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::model::corner::{Corner, Knuckle, lowest_point, rotation};
use crate::model::kingpin::{V3, cross, dot, sub};

/// A rubber joint's rates in its own axes, N/m. Both infinite: a rigid joint.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Bushing {
    /// Rate across the joint's axis.
    pub radial: f64,
    /// Rate along the joint's axis.
    pub axial: f64,
}

impl Bushing {
    /// A rigid joint.
    pub const RIGID: Bushing = Bushing {
        radial: f64::INFINITY,
        axial: f64::INFINITY,
    };

    /// Both rates infinite.
    pub fn is_rigid(&self) -> bool {
        self.radial == f64::INFINITY && self.axial == f64::INFINITY
    }

    /// Each rate positive (infinite for a rigid joint), and a joint either rigid or compliant in
    /// both axes; `name` is the joint's parameter prefix, for the message.
    pub fn check(&self, name: &str) -> Result<(), String> {
        for (rate, axis) in [(self.radial, "radial"), (self.axial, "axial")] {
            if rate.is_nan() || rate <= 0.0 {
                return Err(format!(
                    "{name}.{axis}_rate = {rate} N/m: a rate is positive (inf for a rigid joint; \
                     a zero rate would leave the joint free)"
                ));
            }
        }
        if self.radial.is_infinite() != self.axial.is_infinite() {
            return Err(format!(
                "{name}: radial_rate = {} N/m and axial_rate = {} N/m: a joint is rigid in both \
                 axes (both inf) or compliant in both",
                self.radial, self.axial
            ));
        }
        Ok(())
    }

    /// The force the joint exerts against a deflection `delta` (its axis the unit `axis`):
    /// −(k_r δ + (k_a − k_r)(δ·n) n).
    pub fn force(&self, delta: V3, axis: V3) -> V3 {
        let along = dot(delta, axis) * (self.axial - self.radial);
        [0, 1, 2].map(|i| -(self.radial * delta[i] + along * axis[i]))
    }

    /// The energy stored at the deflection `delta`: ½ (k_r |δ⊥|² + k_a (δ·n)²); none in a rigid
    /// joint, which does not deflect.
    fn energy_if_compliant(&self, delta: V3, axis: V3) -> f64 {
        if self.is_rigid() {
            return 0.0;
        }
        let along = dot(delta, axis);
        0.5 * (self.radial * (dot(delta, delta) - along * along) + self.axial * along * along)
    }
}

/// One front corner's compliant joints.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Joints {
    /// The lower arm's front bushing (at `lca_front`), axis along the arm's pivot line.
    pub lca_front: Bushing,
    /// The lower arm's rear bushing (at `lca_rear`), axis along the arm's pivot line.
    pub lca_rear: Bushing,
    /// The strut's top mount (at `top_mount`), axis along the strut's design axis.
    pub top_mount: Bushing,
}

impl Joints {
    /// Every joint rigid.
    pub const RIGID: Joints = Joints {
        lca_front: Bushing::RIGID,
        lca_rear: Bushing::RIGID,
        top_mount: Bushing::RIGID,
    };

    /// Every joint rigid.
    pub fn is_rigid(&self) -> bool {
        self.lca_front.is_rigid() && self.lca_rear.is_rigid() && self.top_mount.is_rigid()
    }

    /// Each joint's rates (`Bushing::check`); `corner` is the parameter prefix, e.g.
    /// `suspension.fl`.
    pub fn check(&self, corner: &str) -> Result<(), String> {
        self.lca_front
            .check(&format!("{corner}.lca_front_bushing"))?;
        self.lca_rear.check(&format!("{corner}.lca_rear_bushing"))?;
        self.top_mount.check(&format!("{corner}.top_mount_bushing"))
    }
}

/// Loads on one knuckle, in its corner frame (x forward, y outboard, z up), N and N m.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Loads {
    /// Force at the contact point (the tyre's, and a brake's, whose caliper is on the knuckle).
    pub contact: V3,
    /// Force at the wheel centre (a drive shaft's, whose torque the body reacts).
    pub wheel_centre: V3,
    /// Moment on the knuckle (the tyre's aligning and overturning moments).
    pub moment: V3,
}

/// One corner on the rig.
#[derive(Debug, Clone, Copy)]
pub struct RigCorner {
    /// The mechanism.
    pub corner: Corner,
    /// Its compliant joints.
    pub joints: Joints,
    /// The strut spring's rate (N/m) and free length (m).
    pub spring: (f64, f64),
}

/// One corner in equilibrium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deflected {
    /// The knuckle.
    pub knuckle: Knuckle,
    /// The wheel's spin axis (unit, outboard).
    pub spin: V3,
    /// Wheel centre.
    pub wheel_centre: V3,
    /// Contact point (the wheel's lowest point).
    pub contact: V3,
    /// Deflections of the arm's front and rear bushings and of the top mount (the body-side joint's
    /// point on the arm or the strut less where the hardpoint puts it), m.
    pub deflection: [V3; 3],
    /// The force each of them exerts on the arm or the strut, N.
    pub force: [V3; 3],
}

/// Which coordinates a corner has.
#[derive(Debug, Clone, Copy)]
struct Layout {
    /// The centre of the arm's small rotation: the rigid bushing's point if one is, else the rear.
    origin: V3,
    translation: bool,
    rotation: bool,
    top: bool,
    /// Two unit vectors normal to the arm's pivot line.
    arm_normals: [V3; 2],
    /// The arm's pivot line (unit) and the strut's design axis (unit).
    arm_axis: V3,
    strut_axis: V3,
    /// Two unit vectors normal to the strut's design axis.
    strut_normals: [V3; 2],
}

impl Layout {
    fn of(c: &RigCorner) -> Layout {
        let p = c.corner.points();
        let arm_axis = unit(sub(p.arm_front, p.arm_rear));
        let strut_axis = unit(sub(p.top_mount, p.strut_lower));
        let (front, rear) = (c.joints.lca_front.is_rigid(), c.joints.lca_rear.is_rigid());
        Layout {
            origin: if front && !rear {
                p.arm_front
            } else {
                p.arm_rear
            },
            translation: !front && !rear,
            rotation: !(front && rear),
            top: !c.joints.top_mount.is_rigid(),
            arm_normals: normals(arm_axis),
            arm_axis,
            strut_axis,
            strut_normals: normals(strut_axis),
        }
    }

    fn len(&self) -> usize {
        3 * usize::from(self.translation)
            + 2 * usize::from(self.rotation)
            + 3 * usize::from(self.top)
    }
}

fn unit(v: V3) -> V3 {
    let n = dot(v, v).sqrt();
    [v[0] / n, v[1] / n, v[2] / n]
}

/// Two unit vectors normal to the unit `a` and to each other.
fn normals(a: V3) -> [V3; 2] {
    let helper = if a[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let e1 = unit(cross(a, helper));
    [e1, cross(a, e1)]
}

fn combine(terms: &[(f64, V3)]) -> V3 {
    let mut v = [0.0; 3];
    for (k, e) in terms {
        for i in 0..3 {
            v[i] += k * e[i];
        }
    }
    v
}

/// A corner with no joint deflected.
#[derive(Debug, Clone, Copy)]
struct Rest {
    knuckle: Knuckle,
    contact: V3,
    wheel_centre: V3,
    tie_rod_inner: V3,
}

/// The front axle on the rig: both corners, sharing the rack, whose mounting has the rate
/// `rack_rate` along y (N/m, infinite when rigid).
#[derive(Debug, Clone, Copy)]
pub struct Axle {
    corners: [RigCorner; 2],
    layouts: [Layout; 2],
    rack_rate: f64,
    rest: [Rest; 2],
}

impl Axle {
    /// The axle of the two corners (left, right; each in its own corner frame) and the rack mount's
    /// rate. Errors name what cannot be assembled or a rate that is not allowed.
    pub fn new(corners: [RigCorner; 2], rack_rate: f64) -> Result<Axle, String> {
        if rack_rate.is_nan() || rack_rate <= 0.0 {
            return Err(format!(
                "steering.rack_mount_rate = {rack_rate} N/m: a rate is positive (inf for a rigid mount)"
            ));
        }
        let rest = corners.map(|c| {
            let k = c.corner.solve(0.0, 0.0);
            Rest {
                knuckle: c.corner.place(k.ball_joint, k.top_mount, k.tie_rod_inner),
                contact: k.contact,
                wheel_centre: k.wheel_centre,
                tie_rod_inner: k.tie_rod_inner,
            }
        });
        if rest.iter().any(|r| !r.knuckle.reached) {
            return Err("the tie rod cannot reach its knuckle at the design position".into());
        }
        Ok(Axle {
            corners,
            layouts: corners.map(|c| Layout::of(&c)),
            rack_rate,
            rest,
        })
    }

    fn rack_free(&self) -> bool {
        self.rack_rate.is_finite()
    }

    fn len(&self) -> usize {
        self.layouts[0].len() + self.layouts[1].len() + usize::from(self.rack_free())
    }

    /// Corner `i` with its coordinates `z` and the rack displaced by `rack` along the vehicle's y:
    /// the corner, and its stored energy less the loads' work.
    fn corner_at(&self, i: usize, z: &[f64], rack: f64, loads: &Loads) -> (Deflected, f64) {
        let (c, l, rest) = (&self.corners[i], &self.layouts[i], &self.rest[i]);
        let p = c.corner.points();
        let mut z = z.iter().copied();
        let mut take = |on: bool| if on { z.next().unwrap_or(0.0) } else { 0.0 };
        let t = [
            take(l.translation),
            take(l.translation),
            take(l.translation),
        ];
        let (r1, r2) = (take(l.rotation), take(l.rotation));
        let top = [take(l.top), take(l.top), take(l.top)];
        // The arm's small rigid motion: x ↦ O + t + R(θ)(x − O), θ normal to the pivot line.
        let theta = combine(&[(r1, l.arm_normals[0]), (r2, l.arm_normals[1])]);
        let angle = dot(theta, theta).sqrt();
        let turn = if angle > 0.0 {
            rotation(theta.map(|v| v / angle), libm::sincos(angle))
        } else {
            rotation([1.0, 0.0, 0.0], (0.0, 1.0))
        };
        let moved = |x: V3| {
            let r = sub(x, l.origin);
            [0, 1, 2].map(|k| l.origin[k] + t[k] + dot(turn[k], r))
        };
        let front = sub(moved(p.arm_front), p.arm_front);
        let rear = sub(moved(p.arm_rear), p.arm_rear);
        let mount = combine(&[
            (top[0], l.strut_normals[0]),
            (top[1], l.strut_normals[1]),
            (top[2], l.strut_axis),
        ]);
        // The right corner's frame is the mirror image: the rack's +y is its inboard.
        let side = if i == 0 { 1.0 } else { -1.0 };
        let r = rest.tie_rod_inner;
        let inner = [r[0], r[1] + side * rack, r[2]];
        let w = moved(rest.knuckle.ball_joint);
        let knuckle = c
            .corner
            .place(w, combine(&[(1.0, p.top_mount), (1.0, mount)]), inner);
        let spin = c.corner.spin(&knuckle);
        let centre = knuckle.carry_from(&rest.knuckle, rest.wheel_centre);
        let material_contact = knuckle.carry_from(&rest.knuckle, rest.contact);
        let turned = knuckle.rotation_from(&rest.knuckle);
        let j = &c.joints;
        let free = if c.spring.0.is_finite() {
            c.spring.1 - knuckle.strut_length
        } else {
            0.0
        };
        let stored = j.lca_front.energy_if_compliant(front, l.arm_axis)
            + j.lca_rear.energy_if_compliant(rear, l.arm_axis)
            + j.top_mount.energy_if_compliant(mount, l.strut_axis)
            + 0.5 * c.spring.0 * free * free;
        let work = dot(loads.contact, sub(material_contact, rest.contact))
            + dot(loads.wheel_centre, sub(centre, rest.wheel_centre))
            + dot(loads.moment, turned);
        let force = |b: &Bushing, d: V3, axis: V3| {
            if b.is_rigid() {
                [0.0; 3]
            } else {
                b.force(d, axis)
            }
        };
        let deflected = Deflected {
            knuckle,
            spin,
            wheel_centre: centre,
            contact: lowest_point(centre, spin, p.wheel_radius),
            deflection: [front, rear, mount],
            force: [
                force(&j.lca_front, front, l.arm_axis),
                force(&j.lca_rear, rear, l.arm_axis),
                force(&j.top_mount, mount, l.strut_axis),
            ],
        };
        (deflected, stored - work)
    }

    /// Both corners and the rack's displacement at the coordinates `z`.
    fn at(&self, z: &[f64], loads: &[Loads; 2]) -> ([Deflected; 2], f64) {
        let n0 = self.layouts[0].len();
        let n1 = self.layouts[1].len();
        let rack = if self.rack_free() { z[n0 + n1] } else { 0.0 };
        let (left, _) = self.corner_at(0, &z[..n0], rack, &loads[0]);
        let (right, _) = self.corner_at(1, &z[n0..n0 + n1], rack, &loads[1]);
        ([left, right], rack)
    }

    /// The coordinates of the equilibrium under `loads`.
    fn equilibrium(&self, loads: &[Loads; 2]) -> Result<Vec<f64>, String> {
        let n = self.len();
        let mut z = vec![0.0; n];
        if n == 0 {
            return Ok(z);
        }
        let hessian = self.hessian(&z, loads);
        let Some(factor) = hessian.cholesky() else {
            return Err("the compliant axle has no stable equilibrium (its stiffness is not positive definite)".into());
        };
        for _ in 0..MAX_ITERATIONS {
            let step = factor.solve(&self.gradient(&z, loads));
            for (v, d) in z.iter_mut().zip(step.iter()) {
                *v -= d;
            }
            if !step.iter().all(|d| d.is_finite()) {
                break;
            }
            if step.amax() < CONVERGED {
                return Ok(z);
            }
        }
        Err(format!(
            "the compliant axle found no equilibrium in {MAX_ITERATIONS} steps under the loads {loads:?}"
        ))
    }

    /// The axle in equilibrium under `loads` (left, right, each in its corner frame): both corners
    /// and the rack's displacement along y (m, left positive).
    pub fn solve(&self, loads: [Loads; 2]) -> Result<([Deflected; 2], f64), String> {
        let z = self.equilibrium(&loads)?;
        let (corners, rack) = self.at(&z, &loads);
        if corners.iter().any(|c| !c.knuckle.reached) {
            return Err(format!(
                "under the loads {loads:?} the joints deflect so far that a tie rod cannot reach its knuckle"
            ));
        }
        Ok((corners, rack))
    }

    /// The axle's response to small changes of the loads about its equilibrium under `loads`: the
    /// compliance matrix ∂(readings)/∂(loads) = J_r H⁻¹ J_wᵀ, with H the energy's Hessian there
    /// (the joints' stiffness and the loads' own geometric stiffness) and J_w, J_r the rates of the
    /// points the loads work on and of the readings with the joints' deflections.
    pub fn linearised(&self, loads: [Loads; 2]) -> Result<Linearised, String> {
        let z = self.equilibrium(&loads)?;
        let n = z.len();
        let mut matrix = DMatrix::zeros(READINGS, LOADS);
        let mut joints = DMatrix::zeros(JOINT_READINGS, LOADS);
        if n > 0 {
            let Some(factor) = self.hessian(&z, &loads).cholesky() else {
                return Err("the compliant axle has no stable equilibrium (its stiffness is not positive definite)".into());
            };
            let (mut work, mut read) = (DMatrix::zeros(LOADS, n), DMatrix::zeros(READINGS, n));
            let mut deflect = DMatrix::zeros(JOINT_READINGS, n);
            let mut x = z.clone();
            for k in 0..n {
                x[k] = z[k] + GRADIENT_STEP;
                let (wu, ru, ju) = self.coordinates(&x, &loads);
                x[k] = z[k] - GRADIENT_STEP;
                let (wd, rd, jd) = self.coordinates(&x, &loads);
                x[k] = z[k];
                for i in 0..LOADS {
                    work[(i, k)] = (wu[i] - wd[i]) / (2.0 * GRADIENT_STEP);
                }
                for i in 0..READINGS {
                    read[(i, k)] = (ru[i] - rd[i]) / (2.0 * GRADIENT_STEP);
                }
                for i in 0..JOINT_READINGS {
                    deflect[(i, k)] = (ju[i] - jd[i]) / (2.0 * GRADIENT_STEP);
                }
            }
            let response = factor.solve(&work.transpose());
            matrix = &read * &response;
            joints = deflect * response;
        }
        Ok(Linearised {
            matrix,
            joints,
            rest: self.coordinates(&z, &loads).2,
        })
    }

    /// Each corner's compliant joints with their axes: the arm's front and rear bushings (the
    /// arm's pivot line) and the top mount (the strut's design axis); and the rack mount's rate.
    pub fn joints(&self) -> ([[(Bushing, V3); 3]; 2], f64) {
        let each = |i: usize| {
            let (j, l) = (&self.corners[i].joints, &self.layouts[i]);
            [
                (j.lca_front, l.arm_axis),
                (j.lca_rear, l.arm_axis),
                (j.top_mount, l.strut_axis),
            ]
        };
        ([each(0), each(1)], self.rack_rate)
    }

    /// At the coordinates `z`: what the loads work on (per corner the contact point, the knuckle's
    /// turn and the wheel centre, in that order), the readings (per corner the wheel's heading,
    /// its camber and the wheel centre) and the joints' deflections ([`JOINT_READINGS`]).
    fn coordinates(
        &self,
        z: &[f64],
        loads: &[Loads; 2],
    ) -> ([f64; LOADS], [f64; READINGS], [f64; JOINT_READINGS]) {
        let (corners, rack) = self.at(z, loads);
        let (mut work, mut read) = ([0.0; LOADS], [0.0; READINGS]);
        let mut joints = [0.0; JOINT_READINGS];
        joints[JOINT_READINGS - 1] = rack;
        for (i, c) in corners.iter().enumerate() {
            for (j, d) in c.deflection.iter().enumerate() {
                joints[9 * i + 3 * j..9 * i + 3 * j + 3].copy_from_slice(d);
            }
            let rest = &self.rest[i];
            let w = [
                c.knuckle.carry_from(&rest.knuckle, rest.contact),
                c.knuckle.rotation_from(&rest.knuckle),
                c.wheel_centre,
            ];
            for (j, v) in w.iter().enumerate() {
                work[i * 9 + 3 * j..i * 9 + 3 * j + 3].copy_from_slice(v);
            }
            read[i * 5] = crate::model::corner::heading(c.spin);
            read[i * 5 + 1] = crate::model::corner::camber(c.spin);
            read[i * 5 + 2..i * 5 + 5].copy_from_slice(&c.wheel_centre);
        }
        (work, read, joints)
    }

    /// Corner `i`'s share of the energy at its local coordinates `y` (its own, then the rack's when
    /// the rack is free): the axle's energy is the two shares and the rack mount's.
    fn share(&self, i: usize, y: &[f64], loads: &[Loads; 2]) -> f64 {
        let n = self.layouts[i].len();
        let rack = if self.rack_free() { y[n] } else { 0.0 };
        self.corner_at(i, &y[..n], rack, &loads[i]).1
    }

    /// The global indices of corner `i`'s local coordinates.
    fn indices(&self, i: usize) -> Vec<usize> {
        let (n0, n1) = (self.layouts[0].len(), self.layouts[1].len());
        let own = if i == 0 { 0..n0 } else { n0..n0 + n1 };
        own.chain(self.rack_free().then_some(n0 + n1)).collect()
    }

    /// ∂E/∂z by central differences, corner by corner (each share depends on its own coordinates
    /// and the rack's only).
    fn gradient(&self, z: &[f64], loads: &[Loads; 2]) -> DVector<f64> {
        let mut g = DVector::zeros(z.len());
        for i in 0..2 {
            let index = self.indices(i);
            let mut y: Vec<f64> = index.iter().map(|&k| z[k]).collect();
            for (a, &k) in index.iter().enumerate() {
                let v = y[a];
                y[a] = v + GRADIENT_STEP;
                let up = self.share(i, &y, loads);
                y[a] = v - GRADIENT_STEP;
                let down = self.share(i, &y, loads);
                y[a] = v;
                g[k] += (up - down) / (2.0 * GRADIENT_STEP);
            }
        }
        if self.rack_free() {
            let r = z.len() - 1;
            g[r] += self.rack_rate * z[r];
        }
        g
    }

    /// ∂²E/∂z² by second differences of each share, assembled: (E(+a) − 2E + E(−a))/h² on the
    /// diagonal and (E(+a+b) − E(+a−b) − E(−a+b) + E(−a−b))/4h² off it, 2m² + 1 share evaluations
    /// for m coordinates (differencing the difference gradient took 4m²).
    fn hessian(&self, z: &[f64], loads: &[Loads; 2]) -> DMatrix<f64> {
        let n = z.len();
        let mut h = DMatrix::zeros(n, n);
        let step = HESSIAN_STEP;
        for i in 0..2 {
            let index = self.indices(i);
            let m = index.len();
            let y0: Vec<f64> = index.iter().map(|&k| z[k]).collect();
            let mut y = y0.clone();
            let mut at = |moves: &[(usize, f64)]| {
                for &(a, d) in moves {
                    y[a] = y0[a] + d;
                }
                let e = self.share(i, &y, loads);
                for &(a, _) in moves {
                    y[a] = y0[a];
                }
                e
            };
            let centre = at(&[]);
            for a in 0..m {
                let second = at(&[(a, step)]) - 2.0 * centre + at(&[(a, -step)]);
                h[(index[a], index[a])] += second / (step * step);
                for b in 0..a {
                    let mixed = at(&[(a, step), (b, step)])
                        - at(&[(a, step), (b, -step)])
                        - at(&[(a, -step), (b, step)])
                        + at(&[(a, -step), (b, -step)]);
                    let v = mixed / (4.0 * step * step);
                    h[(index[a], index[b])] += v;
                    h[(index[b], index[a])] += v;
                }
            }
        }
        if self.rack_free() {
            h[(n - 1, n - 1)] += self.rack_rate;
        }
        h
    }
}

/// Loads of the linearised axle: per corner (left, then right; corner frames) the force at the
/// contact point (x, y, z), the moment on the knuckle (x, y, z) and the force at the wheel centre
/// (x, y, z).
pub const LOADS: usize = 18;
/// Readings of the linearised axle: per corner the wheel's heading (`corner::heading`), its camber
/// (top outboard positive) and the wheel centre (x, y, z), corner frames.
pub const READINGS: usize = 10;

/// Joint readings of the linearised axle: per corner (left, then right; corner frames) the
/// deflections of the arm's front bushing, its rear bushing and the top mount (x, y, z each), then
/// the rack's displacement along the vehicle's y.
pub const JOINT_READINGS: usize = 19;

/// The axle's compliance matrix about an equilibrium ([`Axle::linearised`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Linearised {
    /// ∂(reading)/∂(load), [`READINGS`] × [`LOADS`] (rad/N, rad/(N m), m/N, m/(N m)).
    pub matrix: DMatrix<f64>,
    /// ∂(joint reading)/∂(load), [`JOINT_READINGS`] × [`LOADS`] (m/N, m/(N m)).
    pub joints: DMatrix<f64>,
    /// The joint readings at the equilibrium itself, m.
    pub rest: [f64; JOINT_READINGS],
}

/// The front axle of two corners' dynamics with their joints and the rack mount's rate, and the
/// static loads: the tyre's static force and aligning moment at each contact point.
pub fn front_axle(
    front: &[crate::model::macpherson::CornerDynamics; 2],
    joints: [Joints; 2],
    rack_rate: f64,
) -> Result<(Axle, [Loads; 2]), String> {
    let corners = [0, 1].map(|i| RigCorner {
        corner: front[i].corner,
        joints: joints[i],
        spring: (front[i].strut_stiffness, front[i].free_length()),
    });
    let statics = [0, 1].map(|i| Loads {
        contact: front[i].static_force,
        wheel_centre: [0.0; 3],
        moment: [0.0, 0.0, front[i].static_aligning],
    });
    Ok((Axle::new(corners, rack_rate)?, statics))
}

/// The Newton step (m, rad) at which the equilibrium is found: a thousandth of a micrometre, far
/// below the deflections (tenths of a millimetre and up) and above the gradient's rounding (the
/// positions' rounding, ~1e-16 m, times the loads, over the difference step).
const CONVERGED: f64 = 1e-10;
/// Newton steps before the solve gives up (it needs 3–6).
const MAX_ITERATIONS: usize = 50;
/// Step of the gradient's differences, m or rad.
const GRADIENT_STEP: f64 = 1e-6;
/// Step of the Hessian's second differences, m or rad: their rounding, ε |E| / h² with |E| a few
/// hundred joules (the strut spring's preload energy), is ~1e-3 N/m against joint rates of 1e5 N/m
/// and up, and their truncation (h/ℓ)² with ℓ the corner's lengths (0.1–0.5 m) is ~1e-8.
const HESSIAN_STEP: f64 = 1e-5;

#[cfg(test)]
mod tests;
