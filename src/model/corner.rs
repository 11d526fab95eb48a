//! The Macpherson front corner as a rigid 3-D mechanism (docs/model.md §1): its bodies, joints and
//! the hardpoints they sit at, and the closure that places every body for one arm rotation Ω and
//! one rack travel s, with the first and second rates the equations of motion need.
//!
//! Corner frame: x forward, y outboard, z up, fixed in the body (the right corner is described in
//! the mirror image of the left). The mechanism:
//!
//! | body | joint | where |
//! |---|---|---|
//! | lower arm | revolute to the body | the line through `arm_front` and `arm_rear` (any direction) |
//! | knuckle with the lower strut | spherical to the arm | `ball_joint` W |
//! | upper strut | spherical to the body; slides along the knuckle's strut axis | `top_mount` F; the axis through `strut_lower` and F at design |
//! | tie rod | spherical at both ends: keeps its length | `tie_rod_outer` T (knuckle), `tie_rod_inner` I (rack) |
//! | rack | prismatic along y | I moves by s |
//!
//! The knuckle has six degrees of freedom and five constraints once Ω and s are given (W on the
//! arm: 3; F on the strut axis: 2; the rod's length: 1 counts as the sixth), so its pose follows in
//! closed form:
//!
//! 1. W turns about the arm axis by Ω (Rodrigues).
//! 2. The strut axis keeps its distance e from W (a knuckle property), so F, on that axis, sits at
//!    τ = √(|F − W|² − e²) along it from the foot of W's perpendicular: τ is the strut's length.
//! 3. The knuckle vector from W to that point of the axis must turn onto F − W: the smallest
//!    rotation that does it, R_a, leaves one freedom, a turn δ about the axis u = (F − W)/|F − W|
//!    (the steering axis), and R = R(u, δ) R_a.
//! 4. The tie rod's length gives δ: with r0 = R_a (T_d − W_d) and d = W − I,
//!    A cos δ + B sin δ = C, A = d·r0 − h (u·d), B = d·(u × r0),
//!    C = (L² − |d|² − |r0|²)/2 − h (u·d), h = u·r0, solved as δ = β + γ,
//!    (cos β, sin β) = (A, B)/ρ, cos γ = C/ρ, the sign of sin γ (the assembly branch) kept from the
//!    design position.
//!
//! The rates come from differentiating the constraints, not the closed form: with ω the knuckle's
//! angular velocity per unit Ω̇ and τ′ the strut's sliding rate, F fixed on the sliding axis gives
//! W′ + ω × q + τ′ d = 0 (q = F − W, d the strut's direction), and the rod's length
//! m·(W′ + ω × r) = 0 (m = T − I, r = T − W). Dotting the first with q gives τ′, its cross product
//! the part of ω normal to q, and the rod the part along u. Differentiating once more gives the
//! angular acceleration α and τ″ from the same two steps. Every knuckle point p then moves at
//! W′ + ω × (p − W) per unit Ω̇ (`Pose::velocity`), which is what the virtual work of every force
//! acting on the knuckle needs.

use serde::{Deserialize, Serialize};

use crate::model::kingpin::{V3, cross, dot, sub};
use crate::model::lanes::{Lane, Pair};

mod pose;

pub use pose::Pose;

/// One front corner's hardpoints at the design position, in its corner frame (m); a [`Pair`] of
/// them holds both front corners'.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct CornerPoints<L = f64> {
    /// A point of the lower arm's pivot axis (the front bushing).
    pub arm_front: [L; 3],
    /// A second point of the pivot axis (the rear bushing).
    pub arm_rear: [L; 3],
    /// Lower ball joint W, between the arm and the knuckle.
    pub ball_joint: [L; 3],
    /// A knuckle point on the strut's axis (the axis runs from it through the top mount).
    pub strut_lower: [L; 3],
    /// Strut top mount F (body): the upper strut's pivot.
    pub top_mount: [L; 3],
    /// Outer tie-rod joint T on the steering arm, with the wheel straight ahead.
    pub tie_rod_outer: [L; 3],
    /// Inner tie-rod joint I on the rack, centred.
    pub tie_rod_inner: [L; 3],
    /// Wheel centre C, with the wheel straight ahead.
    pub wheel_centre: [L; 3],
    /// Loaded wheel radius R_w.
    pub wheel_radius: L,
}

impl CornerPoints<Pair> {
    /// The left corner's points in the first lane, the right's in the second.
    fn pair(l: &CornerPoints, r: &CornerPoints) -> CornerPoints<Pair> {
        CornerPoints {
            arm_front: Pair::zip3(l.arm_front, r.arm_front),
            arm_rear: Pair::zip3(l.arm_rear, r.arm_rear),
            ball_joint: Pair::zip3(l.ball_joint, r.ball_joint),
            strut_lower: Pair::zip3(l.strut_lower, r.strut_lower),
            top_mount: Pair::zip3(l.top_mount, r.top_mount),
            tie_rod_outer: Pair::zip3(l.tie_rod_outer, r.tie_rod_outer),
            tie_rod_inner: Pair::zip3(l.tie_rod_inner, r.tie_rod_inner),
            wheel_centre: Pair::zip3(l.wheel_centre, r.wheel_centre),
            wheel_radius: Pair::new([l.wheel_radius, r.wheel_radius]),
        }
    }
}

type M3<L = f64> = [[L; 3]; 3];

fn add<L: Lane>(a: [L; 3], b: [L; 3]) -> [L; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale<L: Lane>(a: [L; 3], k: L) -> [L; 3] {
    [a[0] * k, a[1] * k, a[2] * k]
}

fn apply<L: Lane>(r: &M3<L>, v: [L; 3]) -> [L; 3] {
    [
        r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
        r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
        r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2],
    ]
}

fn multiply<L: Lane>(a: &M3<L>, b: &M3<L>) -> M3<L> {
    let mut m = [[L::default(); 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    m
}

/// The rotation about the unit axis `u` by the angle whose (sin, cos) is given:
/// I cos δ + (1 − cos δ) u uᵀ + sin δ \[u\]× (Rodrigues).
pub fn rotation<L: Lane>(u: [L; 3], (s, c): (L, L)) -> M3<L> {
    let k = L::splat(1.0) - c;
    [
        [
            c + k * u[0] * u[0],
            k * u[0] * u[1] - s * u[2],
            k * u[0] * u[2] + s * u[1],
        ],
        [
            k * u[1] * u[0] + s * u[2],
            c + k * u[1] * u[1],
            k * u[1] * u[2] - s * u[0],
        ],
        [
            k * u[2] * u[0] - s * u[1],
            k * u[2] * u[1] + s * u[0],
            c + k * u[2] * u[2],
        ],
    ]
}

/// The smallest rotation taking the unit vector `a` onto the unit vector `b`:
/// c I + [v]× + v vᵀ/(1 + c) with v = a × b, c = a·b (a and b less than 180° apart).
fn alignment<L: Lane>(a: [L; 3], b: [L; 3]) -> M3<L> {
    let v = cross(a, b);
    let c = dot(a, b);
    let one = L::splat(1.0);
    let k = one / (one + c);
    [
        [
            c + k * v[0] * v[0],
            k * v[0] * v[1] - v[2],
            k * v[0] * v[2] + v[1],
        ],
        [
            k * v[1] * v[0] + v[2],
            c + k * v[1] * v[1],
            k * v[1] * v[2] - v[0],
        ],
        [
            k * v[2] * v[0] - v[1],
            k * v[2] * v[1] + v[0],
            c + k * v[2] * v[2],
        ],
    ]
}

fn unit(v: V3) -> V3 {
    scale(v, 1.0 / dot(v, v).sqrt())
}

/// The lowest point of the wheel disc of centre `c`, unit spin axis `e` and radius `r`: where it
/// meets a flat road.
pub fn lowest_point<L: Lane>(c: [L; 3], e: [L; 3], r: L) -> [L; 3] {
    let one = L::splat(1.0);
    let s = (one - e[2] * e[2]).at_least(1e-300).sqrt();
    let k = r / s;
    [
        c[0] + k * e[2] * e[0],
        c[1] + k * e[2] * e[1],
        c[2] + k * (e[2] * e[2] - one),
    ]
}

/// The wheel's heading against the body from its spin axis e (corner frame): the angle of the wheel
/// plane's line on the ground to x, atan(−e_x/e_y), positive with the wheel's front turned
/// outboard (ISO 8855's steer angle for the left wheel; the mirror image for the right). The
/// heading stays within ±90° (e_y > 0; `Corner::new` refuses a linkage that turns a wheel further).
pub fn heading(spin: V3) -> f64 {
    libm::atan(-spin[0] / spin[1])
}

/// A wheel alone, without the pose's rates ([`Corner::wheels_at`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Wheel<L = f64> {
    /// The spin axis (unit, outboard).
    pub spin: [L; 3],
    /// The contact point on a flat road.
    pub contact: [L; 3],
}

impl Wheel {
    /// Its camber against the corner frame's y–z plane, top outboard positive: −asin e_z.
    pub fn camber(&self) -> f64 {
        camber(self.spin)
    }
}

/// The wheel's camber from its spin axis e (corner frame): the spin axis' inclination to the
/// y–z plane, −asin e_z, top outboard positive (ISO 8855).
pub fn camber(spin: V3) -> f64 {
    -libm::asin(spin[2])
}

/// A corner ready to solve: its hardpoints and the quantities the design position fixes; as
/// `Corner<Pair>`, both front corners, solved together ([`Corner::solve_pair`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner<L = f64> {
    points: CornerPoints<L>,
    /// Unit direction of the arm's pivot axis.
    arm_axis: [L; 3],
    /// The foot of the ball joint's perpendicular on the strut axis, at design (a knuckle point).
    strut_foot: [L; 3],
    /// Unit direction of the strut axis at design, towards the top mount.
    strut_direction: [L; 3],
    /// The ball joint's squared distance from the strut axis, e².
    offset2: L,
    /// The wheel's spin axis at design before the static toe (static camber only).
    spin: [L; 3],
    /// The tie rod's squared length, from the static toe.
    length2: L,
    /// The sign of sin γ at the design position (module docs, step 4).
    branch: L,
}

impl Corner {
    /// The corner of `points` built with the static toe-in `toe_in` (rad, the wheel's front turned
    /// inboard positive) and the static camber `camber` (rad, top outboard positive) at the design
    /// position with the rack centred; the tie rod's length is what that toe implies. Errors name
    /// what cannot be assembled.
    pub fn new(points: &CornerPoints, toe_in: f64, camber: f64) -> Result<Corner, String> {
        let p = points;
        let arm = sub(p.arm_front, p.arm_rear);
        if dot(arm, arm).sqrt() < 0.01 {
            return Err(format!(
                "the arm's two pivot points are {:.1} mm apart (at least 10 mm to define its axis)",
                dot(arm, arm).sqrt() * 1e3
            ));
        }
        let arm_axis = unit(arm);
        let radius = cross(arm_axis, sub(p.ball_joint, p.arm_rear));
        if dot(radius, radius).sqrt() < 0.05 {
            return Err(format!(
                "the ball joint sits {:.1} mm from the arm's pivot axis (at least 50 mm for an arm)",
                dot(radius, radius).sqrt() * 1e3
            ));
        }
        let strut = sub(p.top_mount, p.strut_lower);
        if dot(strut, strut).sqrt() < 0.05 {
            return Err(format!(
                "the strut's lower point is {:.1} mm from the top mount (at least 50 mm)",
                dot(strut, strut).sqrt() * 1e3
            ));
        }
        let strut_direction = unit(strut);
        let along = dot(sub(p.ball_joint, p.strut_lower), strut_direction);
        let strut_foot = add(p.strut_lower, scale(strut_direction, along));
        let offset = sub(p.ball_joint, strut_foot);
        let offset2 = dot(offset, offset);
        let q = sub(p.top_mount, p.ball_joint);
        if q[2] < 0.05 {
            return Err(format!(
                "the top mount sits {:.1} mm above the ball joint (at least 50 mm)",
                q[2] * 1e3
            ));
        }
        if offset2.sqrt() > 0.5 * dot(q, q).sqrt() {
            return Err(format!(
                "the ball joint sits {:.1} mm off the strut's axis, more than half its {:.1} mm to the top mount",
                offset2.sqrt() * 1e3,
                dot(q, q).sqrt() * 1e3
            ));
        }
        let (sc, cc) = libm::sincos(camber);
        let mut corner = Corner {
            points: *p,
            arm_axis,
            strut_foot,
            strut_direction,
            offset2,
            spin: [0.0, cc, -sc],
            length2: 0.0,
            branch: 1.0,
        };
        let u = unit(q);
        let arm_end = sub(p.tie_rod_outer, p.ball_joint);
        let along = dot(arm_end, u);
        let radial = (dot(arm_end, arm_end) - along * along).max(0.0).sqrt();
        if radial < 0.02 {
            return Err(format!(
                "the outer tie-rod joint sits {:.1} mm from the steering axis (at least 20 mm needed for a steering arm)",
                radial * 1e3
            ));
        }
        let delta = corner.rotation_for_heading(u, -toe_in);
        let outer = add(
            p.ball_joint,
            apply(&rotation(u, libm::sincos(delta)), arm_end),
        );
        let rod = sub(outer, p.tie_rod_inner);
        corner.length2 = dot(rod, rod);
        if corner.length2.sqrt() < 0.05 {
            return Err(format!(
                "the tie rod is {:.1} mm long (at least 50 mm)",
                corner.length2.sqrt() * 1e3
            ));
        }
        // The branch: the sign of sin γ = sin(δ − β) at the design position, where R_a = I.
        let d = sub(p.ball_joint, p.tie_rod_inner);
        let (a, b, _) = corner.rod_coefficients(u, arm_end, d);
        let gamma = libm::sin(delta - libm::atan2(b, a));
        if gamma.abs() < 1e-3 {
            return Err(
                "the tie rod lies on the steering arm's path at the design position (a toggle): the steering arm cannot turn the wheel".into(),
            );
        }
        corner.branch = gamma.signum();
        Ok(corner)
    }

    /// The hardpoints the corner was built from.
    pub fn points(&self) -> &CornerPoints {
        &self.points
    }

    /// The turn δ about the design axis `u` that gives the design wheel the heading `target`
    /// (Newton's method; the heading is monotonic in δ within ±80°).
    fn rotation_for_heading(&self, u: V3, target: f64) -> f64 {
        let at = |d: f64| heading(apply(&rotation(u, libm::sincos(d)), self.spin));
        let mut d = target;
        for _ in 0..50 {
            let e = 1e-7;
            let slope = (at(d + e) - at(d - e)) / (2.0 * e);
            let step = (at(d) - target) / slope;
            d -= step;
            if step.abs() < 1e-15 {
                break;
            }
        }
        d
    }
}

/// The closure, for one corner (`f64`) or both front corners at once ([`Pair`]).
impl<L: Lane> Corner<L> {
    /// A, B, C of the rod's length condition (module docs, step 4) for the axis `u`, the knuckle
    /// vector `r0` from W to the outer joint before the turn about u, and d = W − I.
    fn rod_coefficients(&self, u: [L; 3], r0: [L; 3], d: [L; 3]) -> (L, L, L) {
        let (h, ud) = (dot(u, r0), dot(u, d));
        (
            dot(d, r0) - h * ud,
            dot(d, cross(u, r0)),
            L::splat(0.5) * (self.length2 - dot(d, d) - dot(r0, r0)) - h * ud,
        )
    }

    /// Step 1 of the module docs: the ball joint with the arm turned `omega` about its pivot axis.
    #[inline(always)]
    fn ball_joint_at(&self, omega: L) -> [L; 3] {
        let p = &self.points;
        add(
            p.arm_rear,
            apply(
                &rotation(self.arm_axis, omega.sincos()),
                sub(p.ball_joint, p.arm_rear),
            ),
        )
    }

    /// The pose at arm rotation `omega` (rad, about the pivot axis from the design position) with
    /// the inner tie-rod joint moved `rack` along y (m).
    pub fn solve(&self, omega: L, rack: L) -> Pose<L> {
        let mut pose = Pose::default();
        self.solve_into(omega, rack, &mut pose);
        pose
    }

    /// [`Corner::solve`] into `pose`, where the model keeps it: a returned pose is copied on its
    /// way there (57 numbers, twice per evaluation of the model).
    #[inline(always)]
    pub fn solve_into(&self, omega: L, rack: L, pose: &mut Pose<L>) {
        let p = &self.points;
        let a = self.arm_axis;
        let w = self.ball_joint_at(omega);
        let dw = cross(a, sub(w, p.arm_rear));
        let ddw = cross(a, dw);
        let inner = [
            p.tie_rod_inner[0],
            p.tie_rod_inner[1] + rack,
            p.tie_rod_inner[2],
        ];
        let knuckle = self.place(w, p.top_mount, inner);
        let (q, inverse_l, u, tau, r) = (
            knuckle.strut,
            knuckle.inverse_length,
            knuckle.axis,
            knuckle.strut_length,
            knuckle.rotation,
        );
        let centre = knuckle.carry(p.wheel_centre, p);
        let spin = apply(&r, self.spin);
        let outer = knuckle.carry(p.tie_rod_outer, p);
        let d = apply(&r, self.strut_direction);
        // First rates, from the differentiated constraints (module docs).
        let dq = dot(d, q);
        let dtau = -dot(dw, q) / dq;
        let g = scale(add(dw, scale(d, dtau)), L::splat(-1.0));
        let normal = scale(cross(q, g), inverse_l * inverse_l);
        let arm_end = sub(outer, w);
        let m = sub(outer, inner);
        let f = dot(m, cross(u, arm_end));
        let mu = -(dot(m, dw) + dot(m, cross(normal, arm_end))) / f;
        let omega_rate = add(normal, scale(u, mu));
        // Second rates, the same two steps on the differentiated equations.
        let h = add(
            sub(ddw, cross(omega_rate, dw)),
            scale(cross(omega_rate, d), dtau),
        );
        let ddtau = -dot(q, h) / dq;
        let g2 = scale(add(h, scale(d, ddtau)), L::splat(-1.0));
        let normal2 = scale(cross(q, g2), inverse_l * inverse_l);
        let v_outer = add(dw, cross(omega_rate, arm_end));
        let a_outer = add(
            add(ddw, cross(normal2, arm_end)),
            cross(omega_rate, cross(omega_rate, arm_end)),
        );
        let mu2 = -(dot(v_outer, v_outer) + dot(m, a_outer)) / f;
        *pose = Pose {
            arm: omega,
            rack,
            ball_joint: w,
            top_mount: p.top_mount,
            rotation: r,
            axis: u,
            strut_direction: d,
            strut_length: tau,
            strut_length_rate: dtau,
            wheel_centre: centre,
            spin,
            contact: lowest_point(centre, spin, p.wheel_radius),
            tie_rod_outer: outer,
            tie_rod_inner: inner,
            ball_joint_rate: dw,
            ball_joint_curvature: ddw,
            angular_rate: omega_rate,
            angular_curvature: add(normal2, scale(u, mu2)),
            rack_angular_rate: scale(u, m[1] / f),
            reached: knuckle.reached,
        };
    }

    /// The knuckle placed on its joints (steps 2–4 of the module docs) with the ball joint at `w`,
    /// the top mount at `top` and the inner tie-rod joint at `inner`: the closure [`Corner::solve`]
    /// uses with the body's joints where the hardpoints put them, and the compliant corner
    /// (`crate::model::compliance`) with them deflected.
    // Inlined into `solve` on the hot path: as a call it cost 2.6 % more instructions on the lane
    // change (callgrind, benches/fmi_overhead).
    #[inline(always)]
    pub fn place(&self, w: [L; 3], top: [L; 3], inner: [L; 3]) -> Knuckle<L> {
        let a = self.align(w, top);
        let (turn, reached) = self.rod_turn(a.ball_joint, a.axis, a.arm_end, inner);
        Knuckle {
            ball_joint: w,
            strut: a.strut,
            inverse_length: a.inverse_length,
            axis: a.axis,
            strut_length: a.strut_length,
            rotation: multiply(&rotation(a.axis, turn), &a.aligned),
            reached,
        }
    }

    /// Steps 2–3 of the module docs: the strut's length and the knuckle turned so that its strut
    /// axis passes through the top mount, before the turn about the steering axis.
    #[inline(always)]
    fn align(&self, w: [L; 3], top: [L; 3]) -> Aligned<L> {
        let p = &self.points;
        // 2. The strut's length.
        let q = sub(top, w);
        let l2 = dot(q, q);
        let inverse_l = L::splat(1.0) / l2.sqrt();
        let tau = (l2 - self.offset2).at_least(0.0).sqrt();
        // 3. The knuckle turned so that its strut axis passes through F.
        let along = sub(
            add(self.strut_foot, scale(self.strut_direction, tau)),
            p.ball_joint,
        );
        let u = scale(q, inverse_l);
        let aligned = alignment(scale(along, inverse_l), u);
        Aligned {
            ball_joint: w,
            strut: q,
            inverse_length: inverse_l,
            axis: u,
            strut_length: tau,
            aligned,
            arm_end: apply(&aligned, sub(p.tie_rod_outer, p.ball_joint)),
        }
    }

    /// Step 4: the turn about the steering axis `u` through the ball joint `w`, as (sin, cos), that
    /// keeps the tie rod's length to the inner joint at `inner` for the outer joint at `w + arm_end`
    /// before the turn, and whether the rod reaches (at its toggle otherwise). From a knuckle that
    /// has already turned, it gives the turn from there: turning `arm_end` about u shifts β alone.
    #[inline(always)]
    fn rod_turn(&self, w: [L; 3], u: [L; 3], arm_end: [L; 3], inner: [L; 3]) -> ((L, L), L::Mask) {
        let (ca, cb, cc) = self.rod_coefficients(u, arm_end, sub(w, inner));
        let one = L::splat(1.0);
        let inverse_rho = one / (ca * ca + cb * cb).sqrt();
        let ratio = cc * inverse_rho;
        let cg = ratio.clamp_unit();
        let sg = self.branch * (one - cg * cg).sqrt();
        let (cbeta, sbeta) = (ca * inverse_rho, cb * inverse_rho);
        (
            (sbeta * cg + cbeta * sg, cbeta * cg - sbeta * sg),
            ratio.within_unit(),
        )
    }

    /// The wheel of a knuckle with its ball joint at `w`, steering axis `u`, outer tie-rod joint at
    /// `w + arm_end`, spin axis `spin` and wheel centre at `w + centre`, turned about u to each rack
    /// travel of `racks`.
    #[inline(always)]
    fn turned<const N: usize>(
        &self,
        w: [L; 3],
        u: [L; 3],
        arm_end: [L; 3],
        spin: [L; 3],
        centre: [L; 3],
        racks: [L; N],
    ) -> [Wheel<L>; N] {
        let p = &self.points;
        racks.map(|rack| {
            let inner = [
                p.tie_rod_inner[0],
                p.tie_rod_inner[1] + rack,
                p.tie_rod_inner[2],
            ];
            let turn = rotation(u, self.rod_turn(w, u, arm_end, inner).0);
            let spin = apply(&turn, spin);
            Wheel {
                spin,
                contact: lowest_point(add(w, apply(&turn, centre)), spin, p.wheel_radius),
            }
        })
    }
}

impl Corner<Pair> {
    /// Both front corners, the left in the first lane and the right in the second.
    pub fn pair(l: &Corner, r: &Corner) -> Corner<Pair> {
        let zip = |a: f64, b: f64| Pair::new([a, b]);
        Corner {
            points: CornerPoints::pair(&l.points, &r.points),
            arm_axis: Pair::zip3(l.arm_axis, r.arm_axis),
            strut_foot: Pair::zip3(l.strut_foot, r.strut_foot),
            strut_direction: Pair::zip3(l.strut_direction, r.strut_direction),
            offset2: zip(l.offset2, r.offset2),
            spin: Pair::zip3(l.spin, r.spin),
            length2: zip(l.length2, r.length2),
            branch: zip(l.branch, r.branch),
        }
    }

    /// Both corners' [`Corner::solve`] at once, each corner's arm rotation and rack travel (in
    /// its own frame) given: the same operations, two-wide, so the pair's lanes
    /// ([`Pose::split`]) equal the corners' own solutions bit for bit.
    #[inline(always)]
    pub fn solve_pair(&self, omega: [f64; 2], rack: [f64; 2]) -> Pose<Pair> {
        let mut pair = Pose::default();
        self.solve_into(Pair::new(omega), Pair::new(rack), &mut pair);
        pair
    }

    /// Both corners' wheels at the arm rotations of the solved `poses`, each knuckle turned on from
    /// where it stands (without aligning it on the strut again) to each of its rack travels
    /// `racks` (in its own frame): [`Corner::wheels_at`] for two corners at once.
    pub fn wheels_from<const N: usize>(
        &self,
        poses: &[Pose; 2],
        racks: [[f64; N]; 2],
    ) -> [[Wheel; N]; 2] {
        let zip3 = |v: fn(&Pose) -> V3| Pair::zip3(v(&poses[0]), v(&poses[1]));
        let w = zip3(|k| k.ball_joint);
        let (arm_end, centre) = (
            sub(zip3(|k| k.tie_rod_outer), w),
            sub(zip3(|k| k.wheel_centre), w),
        );
        let racks = std::array::from_fn(|n| Pair::new([racks[0][n], racks[1][n]]));
        let wheels = self.turned(
            w,
            zip3(|k| k.axis),
            arm_end,
            zip3(|k| k.spin),
            centre,
            racks,
        );
        [0, 1].map(|i| {
            wheels.map(|wheel| Wheel {
                spin: Pair::lane3(wheel.spin, i),
                contact: Pair::lane3(wheel.contact, i),
            })
        })
    }
}

impl Corner {
    /// The wheel alone (spin axis and contact point) at arm rotation `omega` for each rack travel
    /// of `racks`: the poses' `spin` and `contact` without their rates, the knuckle aligned on the
    /// strut once for all of them (only the turn about the steering axis depends on the rack).
    pub fn wheels_at<const N: usize>(&self, omega: f64, racks: [f64; N]) -> [Wheel; N] {
        let p = &self.points;
        let w = self.ball_joint_at(omega);
        let a = self.align(w, p.top_mount);
        let spin = apply(&a.aligned, self.spin);
        let centre = apply(&a.aligned, sub(p.wheel_centre, p.ball_joint));
        self.turned(w, a.axis, a.arm_end, spin, centre, racks)
    }

    /// The wheel's spin axis (unit, outboard) of a placed knuckle.
    pub fn spin(&self, knuckle: &Knuckle) -> V3 {
        apply(&knuckle.rotation, self.spin)
    }
}

/// The knuckle aligned on its strut, before the turn about the steering axis ([`Corner::align`]).
#[derive(Debug, Clone, Copy)]
struct Aligned<L> {
    ball_joint: [L; 3],
    strut: [L; 3],
    inverse_length: L,
    axis: [L; 3],
    strut_length: L,
    aligned: M3<L>,
    /// The outer tie-rod joint less the ball joint, aligned.
    arm_end: [L; 3],
}

/// The knuckle placed on its joints ([`Corner::place`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Knuckle<L: Lane = f64> {
    /// Ball joint W.
    pub ball_joint: [L; 3],
    /// F − W.
    strut: [L; 3],
    /// 1/|F − W|.
    inverse_length: L,
    /// Unit steering axis (F − W)/|F − W|.
    pub axis: [L; 3],
    /// Strut length τ (module docs, step 2).
    pub strut_length: L,
    /// The knuckle's rotation from the design hardpoints.
    rotation: M3<L>,
    /// False when the tie rod cannot reach (the knuckle is then at the toggle).
    pub reached: L::Mask,
}

impl<L: Lane> Knuckle<L> {
    /// Where the knuckle point that sits at `design` in the design hardpoints `points` is now.
    #[inline(always)]
    pub fn carry(&self, design: [L; 3], points: &CornerPoints<L>) -> [L; 3] {
        add(
            self.ball_joint,
            apply(&self.rotation, sub(design, points.ball_joint)),
        )
    }
}

impl Knuckle {
    /// The rotation taking the knuckle from `from` to here, R Rₒᵀ.
    fn turn(&self, from: &Knuckle) -> M3 {
        let mut m = [[0.0; 3]; 3];
        for (i, row) in m.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = (0..3)
                    .map(|k| self.rotation[i][k] * from.rotation[j][k])
                    .sum();
            }
        }
        m
    }

    /// Where the knuckle point that was at `point` with the knuckle at `from` is now.
    pub fn carry_from(&self, from: &Knuckle, point: V3) -> V3 {
        add(
            self.ball_joint,
            apply(&self.turn(from), sub(point, from.ball_joint)),
        )
    }

    /// The knuckle's rotation from `from` as a vector: sin θ n of the turn R Rₒᵀ by θ about n (its
    /// skew part), the small rotation a moment does work on.
    pub fn rotation_from(&self, from: &Knuckle) -> V3 {
        let m = self.turn(from);
        [
            0.5 * (m[2][1] - m[1][2]),
            0.5 * (m[0][2] - m[2][0]),
            0.5 * (m[1][0] - m[0][1]),
        ]
    }
}

#[cfg(test)]
mod tests;
