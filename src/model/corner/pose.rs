//! A solved pose of the corner ([`Pose`]): where its bodies are at one arm rotation and rack
//! travel, with their rates, and what is read off it (point velocities, the steering axis' angles
//! and offsets, the tie rod's lever, the virtual work of the tyre's force).

use super::{CornerPoints, Lane, M3, Pair, add, apply, camber, heading, scale};
use crate::model::kingpin::{AxisAngles, V3, cross, dot, sub};

/// The corner's bodies at one arm rotation Ω and rack travel s, with their rates.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pose<L: Lane = f64> {
    /// The arm rotation Ω this pose is at, rad.
    pub arm: L,
    /// The rack travel s this pose is at (the inner joint's, along y), m.
    pub rack: L,
    /// Ball joint W.
    pub ball_joint: [L; 3],
    /// Top mount F.
    pub top_mount: [L; 3],
    /// The knuckle's rotation from the design hardpoints (rows).
    pub(super) rotation: M3<L>,
    /// Unit steering axis u = (F − W)/|F − W|.
    pub axis: [L; 3],
    /// Unit strut direction d, towards the top mount.
    pub strut_direction: [L; 3],
    /// Strut length τ: from the foot of the ball joint's perpendicular to F, along the strut.
    pub strut_length: L,
    /// dτ/dΩ.
    pub strut_length_rate: L,
    /// Wheel centre C.
    pub wheel_centre: [L; 3],
    /// Unit spin axis e, outboard.
    pub spin: [L; 3],
    /// Contact point P: the lowest point of the wheel disc.
    pub contact: [L; 3],
    /// Outer tie-rod joint T.
    pub tie_rod_outer: [L; 3],
    /// Inner tie-rod joint I (with the rack's travel).
    pub tie_rod_inner: [L; 3],
    /// W′ = dW/dΩ.
    pub(super) ball_joint_rate: [L; 3],
    /// W″.
    pub(super) ball_joint_curvature: [L; 3],
    /// ω: the knuckle's angular velocity per unit Ω̇ (rack held).
    pub angular_rate: [L; 3],
    /// α = dω/dΩ.
    pub angular_curvature: [L; 3],
    /// The knuckle's angular velocity per unit ṡ of the rack (arm held): along u.
    pub rack_angular_rate: [L; 3],
    /// False when the tie rod cannot reach (beyond its toggle): the knuckle is then at the toggle.
    pub reached: L::Mask,
}

impl Pose<Pair> {
    /// Each corner's pose, left then right.
    #[inline(always)]
    pub fn split(&self) -> [Pose; 2] {
        [self.lane(0), self.lane(1)]
    }

    /// The corner of lane `i` (0 left, 1 right).
    #[inline(always)]
    fn lane(&self, i: usize) -> Pose {
        let v = |v: [Pair; 3]| Pair::lane3(v, i);
        Pose {
            arm: self.arm.lanes()[i],
            rack: self.rack.lanes()[i],
            ball_joint: v(self.ball_joint),
            top_mount: v(self.top_mount),
            rotation: self.rotation.map(v),
            axis: v(self.axis),
            strut_direction: v(self.strut_direction),
            strut_length: self.strut_length.lanes()[i],
            strut_length_rate: self.strut_length_rate.lanes()[i],
            wheel_centre: v(self.wheel_centre),
            spin: v(self.spin),
            contact: v(self.contact),
            tie_rod_outer: v(self.tie_rod_outer),
            tie_rod_inner: v(self.tie_rod_inner),
            ball_joint_rate: v(self.ball_joint_rate),
            ball_joint_curvature: v(self.ball_joint_curvature),
            angular_rate: v(self.angular_rate),
            angular_curvature: v(self.angular_curvature),
            rack_angular_rate: v(self.rack_angular_rate),
            reached: self.reached[i],
        }
    }
}

/// The knuckle's point velocities and the loads' work and moments, for one corner or both at once.
impl<L: Lane> Pose<L> {
    /// The velocity per unit Ω̇ (rack held) of the knuckle point now at `point`: W′ + ω × (p − W).
    #[inline(always)]
    pub fn velocity(&self, point: [L; 3]) -> [L; 3] {
        add(
            self.ball_joint_rate,
            cross(self.angular_rate, sub(point, self.ball_joint)),
        )
    }

    /// d²/dΩ² of the knuckle point now at `point`: W″ + α × r + ω × (ω × r), r = p − W.
    #[inline(always)]
    pub fn acceleration(&self, point: [L; 3]) -> [L; 3] {
        let r = sub(point, self.ball_joint);
        let w = self.angular_rate;
        add(
            add(self.ball_joint_curvature, cross(self.angular_curvature, r)),
            cross(w, cross(w, r)),
        )
    }

    /// The velocity per unit ṡ of the rack (arm held) of the knuckle point now at `point`.
    #[inline(always)]
    pub fn rack_velocity(&self, point: [L; 3]) -> [L; 3] {
        cross(self.rack_angular_rate, sub(point, self.ball_joint))
    }

    /// The tie rod's lever: the moment about the steering axis per newton of its tension,
    /// u·((T − W) × n), and n, the unit vector from the outer joint to the inner one.
    #[inline(always)]
    pub fn tie_rod(&self) -> (L, [L; 3]) {
        let rod = sub(self.tie_rod_inner, self.tie_rod_outer);
        let n = scale(rod, L::splat(1.0) / dot(rod, rod).sqrt());
        (
            dot(
                self.axis,
                cross(sub(self.tie_rod_outer, self.ball_joint), n),
            ),
            n,
        )
    }

    /// The moment about the steering axis (positive turns the wheel towards +δ about u) of a force
    /// `force` at the contact point and a moment `aligning` about the vertical:
    /// u · ((P − W) × F) + u_z M_z.
    #[inline(always)]
    pub fn axis_moment(&self, force: [L; 3], aligning: L) -> L {
        dot(self.axis, cross(sub(self.contact, self.ball_joint), force)) + self.axis[2] * aligning
    }

    /// The generalised force on Ω (rack held) of a force `force` on the knuckle at the contact
    /// point and a moment `aligning` about the vertical: their virtual work F·v_P + M_z ω_z.
    #[inline(always)]
    pub fn arm_work(&self, force: [L; 3], aligning: L) -> L {
        dot(force, self.velocity(self.contact)) + aligning * self.angular_rate[2]
    }
}

impl Pose {
    /// The knuckle point that sits at `design` in the design hardpoints, where it is now.
    pub fn carry(&self, design: V3, points: &CornerPoints) -> V3 {
        add(
            self.ball_joint,
            apply(&self.rotation, sub(design, points.ball_joint)),
        )
    }

    /// The wheel's heading (`heading`) and its rates with the arm rotation Ω (rack held) and with
    /// the rack travel s (arm held): the spin axis turns at ω × e.
    pub fn heading_rates(&self) -> (f64, f64, f64) {
        let e = self.spin;
        let n = e[0] * e[0] + e[1] * e[1];
        // d atan2(−e_x, e_y) = (e_x de_y − e_y de_x)/(e_x² + e_y²).
        let rate = |d: V3| (e[0] * d[1] - e[1] * d[0]) / n;
        (
            heading(e),
            rate(cross(self.angular_rate, e)),
            rate(cross(self.rack_angular_rate, e)),
        )
    }

    /// The wheel's camber against the corner frame's y–z plane, top outboard positive: −asin e_z.
    pub fn camber(&self) -> f64 {
        camber(self.spin)
    }

    /// The steering axis' angles and its offsets at the ground (SAE J670: kingpin inclination and
    /// caster against the body's axes; scrub radius and caster trail from the contact point to
    /// where the axis meets the ground plane through it, along the wheel's lateral and forward
    /// ground directions).
    pub fn axis_angles(&self) -> AxisAngles {
        let (w, f, p) = (self.ball_joint, self.top_mount, self.contact);
        let height = f[2] - w[2];
        let s = (p[2] - w[2]) / height;
        let ground = [w[0] + s * (f[0] - w[0]), w[1] + s * (f[1] - w[1])];
        let e = self.spin;
        let n = 1.0 / (e[0] * e[0] + e[1] * e[1]).sqrt();
        let (lateral, forward) = ([e[0] * n, e[1] * n], [e[1] * n, -e[0] * n]);
        let offset = [p[0] - ground[0], p[1] - ground[1]];
        AxisAngles {
            // The top mount sits above the ball joint (height > 0): atan of the ratio.
            inclination: libm::atan((w[1] - f[1]) / height),
            caster: libm::atan((w[0] - f[0]) / height),
            scrub_radius: offset[0] * lateral[0] + offset[1] * lateral[1],
            caster_trail: -(offset[0] * forward[0] + offset[1] * forward[1]),
        }
    }
}
