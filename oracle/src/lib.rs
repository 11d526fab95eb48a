//! An independent reference for the front corner, kept out of the FMU (only the tests and the
//! validation report use it): the rigid 3-D Macpherson corner placed by solving
//! its constraint equations numerically, and what a suspension rig reads off it by construction.
//!
//! The knuckle's orientation is found by Gauss–Newton iteration on the residuals of its joints
//! (the top mount on the knuckle's strut axis, the tie rod at its length) with a finite-difference
//! Jacobian, continued in small steps from the design position so that it stays on the branch the
//! car is built in; the ball joint is turned about the arm's pivot axis by a rotation matrix built
//! element by element. Angles are projected leans, ground points come from bisection along the
//! axis, velocities from central differences of the knuckle's material points, instant centres and
//! the roll centre from least-squares line intersections. It shares no computation with
//! [`kingpin::model::corner`], which solves the same mechanism in closed form; the tests and the
//! validation report compare the two.
//!
//! Corner frame: x forward, y outboard, z up (the right corner is the mirror image of the left).

use kingpin::model::macpherson::FrontCorner;

type V3 = [f64; 3];
type M3 = [[f64; 3]; 3];

/// One front corner's hardpoints at the design position (corner frame, m), with its static toe-in
/// and camber (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hardpoints {
    /// Two points a, b of the arm's pivot axis; the arm turns positive about b − a.
    pub arm: [V3; 2],
    /// Lower ball joint W.
    pub ball_joint: V3,
    /// A knuckle point on the strut's axis.
    pub strut_lower: V3,
    /// Strut top mount F.
    pub top_mount: V3,
    /// Outer tie-rod joint, the wheel straight ahead.
    pub tie_rod_outer: V3,
    /// Inner tie-rod joint, the rack centred.
    pub tie_rod_inner: V3,
    /// Wheel centre, the wheel straight ahead.
    pub wheel_centre: V3,
    /// Loaded wheel radius.
    pub wheel_radius: f64,
    /// Static toe-in, rad.
    pub static_toe: f64,
    /// Static camber, top outboard positive, rad.
    pub static_camber: f64,
}

/// What a suspension engineer reads off one corner at one arm angle and rack travel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerReading {
    /// Ball joint.
    pub ball_joint: V3,
    /// Wheel centre.
    pub wheel_centre: V3,
    /// Contact point (the lowest point of the wheel).
    pub contact: V3,
    /// The wheel's spin axis.
    pub spin: V3,
    /// Outer tie-rod joint.
    pub tie_rod_outer: V3,
    /// Toe-in (the wheel's front turned inboard positive), rad.
    pub toe: f64,
    /// Camber against the body, top outboard positive, rad.
    pub camber: f64,
    /// Kingpin inclination, rad.
    pub inclination: f64,
    /// Caster, rad.
    pub caster: f64,
    /// Scrub radius (contact outboard of the axis' ground point, along the wheel's axle), m.
    pub scrub_radius: f64,
    /// Caster trail (the axis' ground point ahead of the contact, along the wheel's heading), m.
    pub caster_trail: f64,
    /// The velocity of the knuckle's material point at the contact point, per unit of arm
    /// rotation (rack held).
    pub contact_velocity: V3,
    /// The wheel centre's velocity per unit of arm rotation (rack held).
    pub wheel_centre_velocity: V3,
    /// The strut's length: from the knuckle's strut point to the top mount, m.
    pub strut_length: f64,
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn norm(a: V3) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn apply(r: &M3, v: V3) -> V3 {
    [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
}

fn transpose(r: &M3) -> M3 {
    [0, 1, 2].map(|i| [r[0][i], r[1][i], r[2][i]])
}

fn product(a: &M3, b: &M3) -> M3 {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The rotation matrix about the axis `v` (any length) by `angle`, element by element:
/// I cos a + (1 − cos a) n nᵀ + sin a [n]×.
fn turn(v: V3, angle: f64) -> M3 {
    let length = norm(v);
    if length == 0.0 {
        return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    }
    let n = v.map(|c| c / length);
    let (s, c) = angle.sin_cos();
    let skew = [[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]];
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let identity = if i == j { 1.0 } else { 0.0 };
            identity * c + (1.0 - c) * n[i] * n[j] + s * skew[i][j]
        })
    })
}

/// The rotation vector `phi` as a matrix (its direction the axis, its length the angle).
fn exponential(phi: V3) -> M3 {
    turn(phi, norm(phi))
}

/// The signed angle from the upward vertical to the plane vector `v` = (horizontal, vertical),
/// positive when `v` leans towards the negative horizontal: acos of the projection on the vertical.
fn lean(v: [f64; 2]) -> f64 {
    let n = v[0].hypot(v[1]);
    let angle = (v[1] / n).clamp(-1.0, 1.0).acos();
    if v[0] > 0.0 { -angle } else { angle }
}

/// The point of a plane nearest to both lines p + s d and q + t e in the least-squares sense (their
/// intersection when they cross): X solves Σ (I − n̂ n̂ᵀ)(X − point) = 0 over the lines, with n̂
/// each line's unit direction, a 2 × 2 system solved by Cramer's rule.
pub fn intersect(p: [f64; 2], d: [f64; 2], q: [f64; 2], e: [f64; 2]) -> [f64; 2] {
    let mut a = [[0.0; 2]; 2];
    let mut b = [0.0; 2];
    for (point, dir) in [(p, d), (q, e)] {
        let n = dir[0].hypot(dir[1]);
        let u = [dir[0] / n, dir[1] / n];
        for i in 0..2 {
            for j in 0..2 {
                let projector = if i == j { 1.0 } else { 0.0 } - u[i] * u[j];
                a[i][j] += projector;
                b[i] += projector * point[j];
            }
        }
    }
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [
        (b[0] * a[1][1] - a[0][1] * b[1]) / det,
        (a[0][0] * b[1] - b[0] * a[1][0]) / det,
    ]
}

/// The roll centre's height from the left and right (contact point, line direction) pairs, by
/// this module's own construction: the least-squares meeting point and its distance to its foot on
/// the ground line, upward positive.
pub fn roll_centre_of_lines(left: ([f64; 2], [f64; 2]), right: ([f64; 2], [f64; 2])) -> f64 {
    let ((pl, dl), (pr, dr)) = (left, right);
    let rc = intersect(pl, dl, pr, dr);
    let n = (pl[0] - pr[0]).hypot(pl[1] - pr[1]);
    let g = [(pl[0] - pr[0]) / n, (pl[1] - pr[1]) / n];
    let along = (rc[0] - pr[0]) * g[0] + (rc[1] - pr[1]) * g[1];
    let foot = [pr[0] + along * g[0], pr[1] + along * g[1]];
    let up = rc[1] - foot[1];
    (rc[0] - foot[0]).hypot(up).copysign(up)
}

impl Hardpoints {
    /// The hardpoints of front corner `c` of a parameter set in its corner frame, with its static
    /// toe and camber: the right corner (`side` −1) mirrored, the wheel radius where the wheel's
    /// lowest point touches z = 0 (the hardpoints' ground).
    pub fn of_front_corner(c: &FrontCorner, side: f64) -> Hardpoints {
        let h = &c.hardpoints;
        let m = |p: V3| [p[0], side * p[1], p[2]];
        Hardpoints {
            arm: [m(h.lca_rear), m(h.lca_front)],
            ball_joint: m(h.lca_outer),
            strut_lower: m(h.strut_lower),
            top_mount: m(h.top_mount),
            tie_rod_outer: m(h.tierod_outer),
            tie_rod_inner: m(h.tierod_inner),
            wheel_centre: m(h.wheel_center),
            // The disc's lowest point is R cos γ below its centre.
            wheel_radius: h.wheel_center[2] / c.static_camber.cos(),
            static_toe: c.static_toe,
            static_camber: c.static_camber,
        }
    }
}

/// A corner assembled at its design position: the tie rod's length and the knuckle's design
/// orientation found, ready to be moved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    h: Hardpoints,
    spin: V3,
    design: M3,
    length: f64,
}

/// The wheel's heading from its spin axis, front outboard positive.
fn heading_of(e: V3) -> f64 {
    (-e[0]).atan2(e[1])
}

impl Reference {
    /// Assemble `h`: the design knuckle turned about its steering axis W–F until the wheel has the
    /// static toe (bisection), and the tie rod as long as that puts it.
    pub fn new(h: &Hardpoints) -> Reference {
        let c = h.static_camber;
        let spin = [0.0, c.cos(), -c.sin()];
        let axis = sub(h.top_mount, h.ball_joint);
        let (mut lo, mut hi) = (-0.5, 0.5);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if heading_of(apply(&turn(axis, mid), spin)) < -h.static_toe {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let design = turn(axis, 0.5 * (lo + hi));
        let outer = apply(&design, sub(h.tie_rod_outer, h.ball_joint));
        let rod = sub(
            [0, 1, 2].map(|j| h.ball_joint[j] + outer[j]),
            h.tie_rod_inner,
        );
        Reference {
            h: *h,
            spin,
            design,
            length: norm(rod),
        }
    }

    /// The ball joint with the arm turned by `omega` about its pivot axis.
    fn ball_joint(&self, omega: f64) -> V3 {
        let [a, b] = self.h.arm;
        let r = apply(&turn(sub(b, a), omega), sub(self.h.ball_joint, a));
        [a[0] + r[0], a[1] + r[1], a[2] + r[2]]
    }

    /// Where the knuckle point `point` (design hardpoints) is with the knuckle at `r`, W at `w`.
    fn place(&self, r: &M3, w: V3, point: V3) -> V3 {
        let v = apply(r, sub(point, self.h.ball_joint));
        [w[0] + v[0], w[1] + v[1], w[2] + v[2]]
    }

    /// The joints' residuals with the knuckle at `r`, W at `w` and the rack at `rack`: the top
    /// mount's offset from the strut axis (three components of a two-dimensional error) and the
    /// tie rod's length error.
    fn residual(&self, r: &M3, w: V3, rack: f64) -> [f64; 4] {
        let h = &self.h;
        let s = self.place(r, w, h.strut_lower);
        let d0 = sub(h.top_mount, h.strut_lower);
        let d = apply(r, d0).map(|c| c / norm(d0));
        let v = sub(h.top_mount, s);
        let along = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
        let t = self.place(r, w, h.tie_rod_outer);
        let inner = [
            h.tie_rod_inner[0],
            h.tie_rod_inner[1] + rack,
            h.tie_rod_inner[2],
        ];
        [
            v[0] - along * d[0],
            v[1] - along * d[1],
            v[2] - along * d[2],
            norm(sub(t, inner)) - self.length,
        ]
    }

    /// Gauss–Newton from the orientation `r` for the arm at `omega` and the rack at `rack`.
    fn converge(&self, mut r: M3, omega: f64, rack: f64) -> M3 {
        let w = self.ball_joint(omega);
        for _ in 0..60 {
            let f = self.residual(&r, w, rack);
            if f.iter().map(|v| v * v).sum::<f64>().sqrt() < 1e-15 {
                break;
            }
            let h = 1e-7;
            let mut jacobian = nalgebra::Matrix4x3::<f64>::zeros();
            for j in 0..3 {
                let mut phi = [0.0; 3];
                phi[j] = h;
                let fj = self.residual(&product(&exponential(phi), &r), w, rack);
                for i in 0..4 {
                    jacobian[(i, j)] = (fj[i] - f[i]) / h;
                }
            }
            let normal = jacobian.transpose() * jacobian;
            let rhs = -(jacobian.transpose() * nalgebra::Vector4::from(f));
            let Some(step) = normal.lu().solve(&rhs) else {
                break;
            };
            r = product(&exponential([step[0], step[1], step[2]]), &r);
        }
        r
    }

    /// The knuckle's orientation at arm `omega` and rack `rack`, continued from the design
    /// position: 30 steps in the arm angle with the rack centred, then 30 in the rack.
    fn orientation(&self, omega: f64, rack: f64) -> M3 {
        let mut r = self.design;
        for j in 1..=30 {
            r = self.converge(r, omega * f64::from(j) / 30.0, 0.0);
        }
        for j in 1..=30 {
            r = self.converge(r, omega, rack * f64::from(j) / 30.0);
        }
        r
    }

    /// The corner with the arm turned up by `omega` and the rack moved `rack` along y.
    pub fn at(&self, omega: f64, rack: f64) -> CornerReading {
        let h = &self.h;
        let r = self.orientation(omega, rack);
        let w = self.ball_joint(omega);
        let f = h.top_mount;
        let c = self.place(&r, w, h.wheel_centre);
        let e = apply(&r, self.spin);
        // The lowest point: R_w down the wheel plane from the centre.
        let down = [e[2] * e[0], e[2] * e[1], e[2] * e[2] - 1.0];
        let n = norm(down);
        let p = [0, 1, 2].map(|j| c[j] + h.wheel_radius * down[j] / n);
        // Where the axis W → F reaches the contact point's height: bisection along the line.
        let (mut lo, mut hi) = (-10.0, 10.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if w[2] + mid * (f[2] - w[2]) < p[2] {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let s = 0.5 * (lo + hi);
        let ground = [w[0] + s * (f[0] - w[0]), w[1] + s * (f[1] - w[1])];
        let ground_axle = e[0].hypot(e[1]);
        let (lateral, forward) = (
            [e[0] / ground_axle, e[1] / ground_axle],
            [e[1] / ground_axle, -e[0] / ground_axle],
        );
        let offset = [p[0] - ground[0], p[1] - ground[1]];
        let axis = sub(f, w);
        // The knuckle's material point at the contact, moved with the arm by ±δΩ.
        let material = apply(&transpose(&r), sub(p, w));
        let material = [0, 1, 2].map(|j| h.ball_joint[j] + material[j]);
        let moved = |d: f64, point: V3| {
            let rd = self.converge(r, omega + d, rack);
            self.place(&rd, self.ball_joint(omega + d), point)
        };
        let step = 1e-6;
        let (ahead, behind) = (moved(step, material), moved(-step, material));
        let centre = (moved(step, h.wheel_centre), moved(-step, h.wheel_centre));
        let strut = self.place(&r, w, h.strut_lower);
        CornerReading {
            ball_joint: w,
            wheel_centre: c,
            contact: p,
            spin: e,
            tie_rod_outer: self.place(&r, w, h.tie_rod_outer),
            toe: -heading_of(e),
            camber: -e[2].asin(),
            inclination: lean([axis[1], axis[2]]),
            caster: lean([axis[0], axis[2]]),
            scrub_radius: offset[0] * lateral[0] + offset[1] * lateral[1],
            caster_trail: -(offset[0] * forward[0] + offset[1] * forward[1]),
            contact_velocity: [0, 1, 2].map(|j| (ahead[j] - behind[j]) / (2.0 * step)),
            wheel_centre_velocity: [0, 1, 2].map(|j| (centre.0[j] - centre.1[j]) / (2.0 * step)),
            strut_length: norm(sub(f, strut)),
        }
    }

    /// The arm angle at which the wheel centre has risen by `travel` (rack centred).
    pub fn arm_for_travel(&self, travel: f64) -> f64 {
        self.arm_where(|r| r.wheel_centre[2], travel)
    }

    /// The arm angle at which the contact point has risen by `travel` (rack centred).
    pub fn arm_for_contact_travel(&self, travel: f64) -> f64 {
        self.arm_where(|r| r.contact[2], travel)
    }

    /// The arm angle at which `height` has risen by `travel` from the design position (bisection:
    /// both heights rise with the arm).
    fn arm_where(&self, height: impl Fn(&CornerReading) -> f64, travel: f64) -> f64 {
        let z0 = height(&self.at(0.0, 0.0));
        let (mut lo, mut hi) = (-0.6, 0.6);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if height(&self.at(mid, 0.0)) - z0 < travel {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// The front roll centre's height above the ground with the left corner's reading `left` and the
/// right's `right` (each in its own corner frame; the right mirrored): in the body's front view
/// each contact point moves square to the line from it through its instant centre, and the two
/// lines meet at the roll centre; its height is measured square to the ground line through the two
/// contact points. Both corner frames have their origin at the vehicle's, on the design ground.
pub fn front_roll_centre(left: &CornerReading, right: &CornerReading) -> f64 {
    let line = |r: &CornerReading, side: f64| {
        let p = [side * r.contact[1], r.contact[2]];
        let v = r.contact_velocity;
        (p, [-side * v[2], v[1]])
    };
    roll_centre_of_lines(line(left, 1.0), line(right, -1.0))
}
