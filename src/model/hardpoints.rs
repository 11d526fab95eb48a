//! An independent reference for the front-corner kinematics, computed straight from 3-D hardpoints by
//! vector algebra: the ball joint rotated about the arm's pivot axis, the knuckle turned as a rigid
//! body with the strut line, the steering axis as the line W–F and its ground intersection, the
//! instant centre and the roll centre as line intersections. It shares no computation with
//! [`crate::model::macpherson`] or [`crate::model::kingpin`], which use the closed forms; the tests and
//! the validation report compare the two.
//!
//! Corner frame: x forward, y outboard, z up, origin at the arm pivot O (the arm turns about the x
//! axis through O).

use crate::model::macpherson::MacphersonGeometry;

type V3 = [f64; 3];

/// One front corner's hardpoints at the design position (corner frame, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hardpoints {
    /// Lower ball joint W.
    pub ball_joint: V3,
    /// Strut top mount F.
    pub top_mount: V3,
    /// Wheel centre C.
    pub wheel_centre: V3,
    /// Loaded wheel radius.
    pub wheel_radius: f64,
}

/// What a suspension engineer reads off one corner at one arm angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerReading {
    /// Wheel centre.
    pub wheel_centre: V3,
    /// Contact point (the lowest point of the wheel).
    pub contact: V3,
    /// Camber against the body, top outboard positive, rad.
    pub camber: f64,
    /// Kingpin inclination, rad.
    pub inclination: f64,
    /// Caster, rad.
    pub caster: f64,
    /// Scrub radius (contact outboard of the axis' ground point), m.
    pub scrub_radius: f64,
    /// Caster trail (axis' ground point ahead of the contact), m.
    pub caster_trail: f64,
    /// Front-view instant centre (y, z).
    pub instant_centre: [f64; 2],
}

/// Rotation about the x axis by `a` (front view, y towards z positive).
fn turn_x(v: V3, a: f64) -> V3 {
    let (s, c) = a.sin_cos();
    [v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]]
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

/// The signed angle from the upward vertical to the plane vector `v` = (lateral, vertical), positive
/// when `v` leans towards negative lateral: acos of the projection onto the vertical.
fn lean(v: [f64; 2]) -> f64 {
    let n = v[0].hypot(v[1]);
    let angle = (v[1] / n).clamp(-1.0, 1.0).acos();
    if v[0] > 0.0 { -angle } else { angle }
}

impl Hardpoints {
    /// The hardpoints the seed's symbols and the side-view offsets describe: W at λ_A and Ω0 from O,
    /// F at λ_B and Φ, `top_mount_offset` behind W, C at λ_C from W at κ below the strut line,
    /// `hub_offset` ahead of W.
    pub fn from_geometry(g: &MacphersonGeometry) -> Hardpoints {
        let w = [
            0.0,
            g.lambda_a * g.omega0.cos(),
            g.lambda_a * g.omega0.sin(),
        ];
        let f = [
            -g.top_mount_offset,
            g.lambda_b * g.phi.cos(),
            g.lambda_b * g.phi.sin(),
        ];
        let strut = (f[2] - w[2]).atan2(f[1] - w[1]);
        let c = [
            g.hub_offset,
            w[1] + g.lambda_c * (strut - g.kappa).cos(),
            w[2] + g.lambda_c * (strut - g.kappa).sin(),
        ];
        Hardpoints {
            ball_joint: w,
            top_mount: f,
            wheel_centre: c,
            wheel_radius: g.wheel_radius,
        }
    }

    /// The corner with the arm turned up by `omega` from the design position.
    pub fn at(&self, omega: f64) -> CornerReading {
        let w = turn_x(self.ball_joint, omega);
        let f = self.top_mount;
        // The knuckle turns with the strut's front-view direction.
        let before = (f[2] - self.ball_joint[2]).atan2(f[1] - self.ball_joint[1]);
        let after = (f[2] - w[2]).atan2(f[1] - w[1]);
        let turn = after - before;
        let lever = turn_x(
            [
                self.wheel_centre[0] - self.ball_joint[0],
                self.wheel_centre[1] - self.ball_joint[1],
                self.wheel_centre[2] - self.ball_joint[2],
            ],
            turn,
        );
        let c = [self.wheel_centre[0], w[1] + lever[1], w[2] + lever[2]];
        // The wheel plane contains x and the turned vertical; its lowest point is R_w down that.
        let down = turn_x([0.0, 0.0, -1.0], turn);
        let p = [
            c[0],
            c[1] + self.wheel_radius * down[1],
            c[2] + self.wheel_radius * down[2],
        ];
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
        // The axis projected on the front view (y, z) and on the side view (x, z): its lean from
        // the vertical, top inboard (towards −y) and top rearward (towards −x) positive.
        let axis = [f[0] - w[0], f[1] - w[1], f[2] - w[2]];
        // Instant centre: the arm line through O and W, and the normal to the strut at F.
        let strut = [f[1] - w[1], f[2] - w[2]];
        let ic = intersect(
            [0.0, 0.0],
            [w[1], w[2]],
            [f[1], f[2]],
            [-strut[1], strut[0]],
        );
        CornerReading {
            wheel_centre: c,
            contact: p,
            camber: -turn,
            inclination: lean([axis[1], axis[2]]),
            caster: lean([axis[0], axis[2]]),
            scrub_radius: p[1] - ground[1],
            caster_trail: ground[0] - p[0],
            instant_centre: ic,
        }
    }

    /// The arm angle at which the wheel centre has risen by `travel` (bisection on ±0.6 rad).
    pub fn arm_for_travel(&self, travel: f64) -> f64 {
        self.arm_where(|r| r.wheel_centre[2], travel)
    }

    /// The arm angle at which the contact point has risen by `travel` against the body.
    pub fn arm_for_contact_travel(&self, travel: f64) -> f64 {
        self.arm_where(|r| r.contact[2], travel)
    }

    /// The arm angle at which `height` has risen by `travel` from the design position (bisection:
    /// both heights rise with the arm).
    fn arm_where(&self, height: impl Fn(&CornerReading) -> f64, travel: f64) -> f64 {
        let z0 = height(&self.at(0.0));
        let (mut lo, mut hi) = (-0.6, 0.6);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if height(&self.at(mid)) - z0 < travel {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

/// The front roll centre's height above the ground for the left corner at arm angle `left`, the
/// right at `right` (both corners `corner`, mirrored): in the body's front view the lines from each
/// contact point through its instant centre meet at the roll centre, and its height is measured
/// square to the ground line through the two contact points. `pivot` is the arm pivot O in vehicle
/// axes (lateral from the centreline, height above the design ground) for the left side.
pub fn front_roll_centre(corner: &Hardpoints, pivot: [f64; 2], left: f64, right: f64) -> f64 {
    let place = |side: f64, y: f64, z: f64| [side * (pivot[0] + y), pivot[1] + z];
    let line = |side: f64, omega: f64| {
        let r = corner.at(omega);
        let p = place(side, r.contact[1], r.contact[2]);
        let ic = place(side, r.instant_centre[0], r.instant_centre[1]);
        (p, [ic[0] - p[0], ic[1] - p[1]])
    };
    roll_centre_of_lines(line(1.0, left), line(-1.0, right))
}

/// The roll centre's height from the left and right (contact point, line direction) pairs, by
/// this module's own construction: the least-squares meeting point and its distance to its foot on
/// the ground line, upward positive.
pub fn roll_centre_of_lines(left: ([f64; 2], [f64; 2]), right: ([f64; 2], [f64; 2])) -> f64 {
    let ((pl, dl), (pr, dr)) = (left, right);
    let rc = intersect(pl, dl, pr, dr);
    // Its height: the distance to its foot on the ground line through the contact points, upward
    // positive.
    let n = (pl[0] - pr[0]).hypot(pl[1] - pr[1]);
    let g = [(pl[0] - pr[0]) / n, (pl[1] - pr[1]) / n];
    let along = (rc[0] - pr[0]) * g[0] + (rc[1] - pr[1]) * g[1];
    let foot = [pr[0] + along * g[0], pr[1] + along * g[1]];
    let up = rc[1] - foot[1];
    (rc[0] - foot[0]).hypot(up).copysign(up)
}

/// One corner's tie-rod joints at the design position (m): the outer joint on the steering arm
/// relative to the lower ball joint, with the wheel straight ahead; the inner joint on the rack,
/// centred, in the corner frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TieRodJoints {
    /// Outer joint less the ball joint.
    pub outer: V3,
    /// Inner joint.
    pub inner: V3,
}

/// The rotation matrix about the unit axis `u` by `a`: I cos a + (1 − cos a) u uᵀ + sin a [u]×.
fn rotation_matrix(u: V3, a: f64) -> [[f64; 3]; 3] {
    let (s, c) = a.sin_cos();
    let skew = [[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]];
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            let identity = if i == j { 1.0 } else { 0.0 };
            *v = identity * c + (1.0 - c) * u[i] * u[j] + s * skew[i][j];
        }
    }
    r
}

fn apply(r: &[[f64; 3]; 3], v: V3) -> V3 {
    [0, 1, 2].map(|i| r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2])
}

impl Hardpoints {
    /// The knuckle at arm angle `omega` turned by `delta` about its steering axis W–F: where the
    /// outer tie-rod joint and the wheel's spin axis are.
    fn steered(&self, rod: &TieRodJoints, omega: f64, delta: f64) -> (V3, V3) {
        let w = turn_x(self.ball_joint, omega);
        let f = self.top_mount;
        let before = (f[2] - self.ball_joint[2]).atan2(f[1] - self.ball_joint[1]);
        let after = (f[2] - w[2]).atan2(f[1] - w[1]);
        let turn = after - before;
        let axis = [f[0] - w[0], f[1] - w[1], f[2] - w[2]];
        let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
        let r = rotation_matrix(axis.map(|a| a / n), delta);
        let arm = turn_x(rod.outer, turn);
        let t = apply(&r, arm);
        (
            [w[0] + t[0], w[1] + t[1], w[2] + t[2]],
            apply(&r, turn_x([0.0, 1.0, 0.0], turn)),
        )
    }

    /// The wheel's heading against the body for the spin axis `e`: the angle of the wheel plane's
    /// ground line to x, front outboard positive.
    fn heading_of(e: V3) -> f64 {
        (-e[0]).atan2(e[1])
    }

    /// The tie rod's length that sets the wheel at `toe_in` (front inboard positive) with the
    /// rack centred at the design position (bisection on the rotation for the heading −toe_in).
    pub fn tie_rod_length(&self, rod: &TieRodJoints, toe_in: f64) -> f64 {
        let (mut lo, mut hi) = (-0.5, 0.5);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if Self::heading_of(self.steered(rod, 0.0, mid).1) < -toe_in {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let t = self.steered(rod, 0.0, 0.5 * (lo + hi)).0;
        let d = [
            t[0] - rod.inner[0],
            t[1] - rod.inner[1],
            t[2] - rod.inner[2],
        ];
        (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
    }

    /// The wheel's heading (front outboard positive) with the arm at `omega` and the inner joint
    /// `rack` along y, for a tie rod `length` long: the root of |T(δ) − I| − L nearest to `from`,
    /// found by scanning δ in steps of 0.01 rad and bisecting the bracket. Returns (δ, heading).
    pub fn steer(
        &self,
        rod: &TieRodJoints,
        length: f64,
        omega: f64,
        rack: f64,
        from: f64,
    ) -> (f64, f64) {
        let inner = [rod.inner[0], rod.inner[1] + rack, rod.inner[2]];
        let gap = |d: f64| {
            let t = self.steered(rod, omega, d).0;
            let v = [t[0] - inner[0], t[1] - inner[1], t[2] - inner[2]];
            (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() - length
        };
        let mut best: Option<(f64, f64)> = None;
        for j in -150..150 {
            let (a, b) = (f64::from(j) * 0.01, f64::from(j + 1) * 0.01);
            if gap(a).signum() == gap(b).signum() {
                continue;
            }
            let (mut lo, mut hi) = (a, b);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if gap(mid).signum() == gap(lo).signum() {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let root = 0.5 * (lo + hi);
            if best.is_none_or(|(r, _)| (root - from).abs() < (r - from).abs()) {
                best = Some((root, Self::heading_of(self.steered(rod, omega, root).1)));
            }
        }
        best.unwrap_or((f64::NAN, f64::NAN))
    }
}
