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

/// The intersection of the lines p + s d and q + t e in a plane.
pub fn intersect(p: [f64; 2], d: [f64; 2], q: [f64; 2], e: [f64; 2]) -> [f64; 2] {
    let det = d[0] * e[1] - d[1] * e[0];
    let s = ((q[0] - p[0]) * e[1] - (q[1] - p[1]) * e[0]) / det;
    [p[0] + s * d[0], p[1] + s * d[1]]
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
        // The axis W → F reaches the contact point's height at W + s (F − W).
        let s = (p[2] - w[2]) / (f[2] - w[2]);
        let ground = [w[0] + s * (f[0] - w[0]), w[1] + s * (f[1] - w[1])];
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
            inclination: ((w[1] - f[1]) / (f[2] - w[2])).atan(),
            caster: ((w[0] - f[0]) / (f[2] - w[2])).atan(),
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
    let (pl, dl) = line(1.0, left);
    let (pr, dr) = line(-1.0, right);
    let rc = intersect(pl, dl, pr, dr);
    let g = [pl[0] - pr[0], pl[1] - pr[1]];
    ((rc[1] - pr[1]) * g[0] - (rc[0] - pr[0]) * g[1]) / g[0].hypot(g[1])
}
