//! The front corner in the seed's planar symbols (seed Appendix 1, eqs 24–29; docs/model.md §1), and
//! the corner's equations of motion from its Lagrangian (seed eq 31) on the 3-D mechanism of
//! [`crate::model::corner`].
//!
//! The seed describes a Macpherson corner in its front-view plane (y outboard, z up, origin at the
//! control-arm inner pivot O): W the ball joint at the arm's outer end, F the strut top mount, C the
//! wheel centre; λ_A = |OW|, λ_B = |OF|, Φ the angle of OF to the y axis, Ω0 the static arm angle,
//! λ_C = |WC| and κ the fixed angle between WF and WC on the knuckle, plus two side-view offsets
//! (the top mount behind W, the wheel centre ahead of it). [`MacphersonGeometry::points`] turns
//! those into the hardpoints of one configuration of the 3-D corner: the arm turning about the x
//! axis through O and the strut's axis through the ball joint, so the seed's strut length (eq 24,
//! λ² = λ_A² + λ_B² − 2 λ_A λ_B cos(Φ − Ω0 − Ω)) is the mechanism's.

use crate::model::compliance::Joints;
use crate::model::corner::{Corner, CornerPoints, Pose};
use crate::model::kingpin::{V3, sub};
use crate::model::lanes::{Lane, Pair};
use crate::model::tyre::{static_deflection, vertical_load};
use serde::{Deserialize, Serialize};

/// Macpherson geometry in the seed's symbols (metres, radians).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct MacphersonGeometry {
    /// λ_A = |OW|, control arm length.
    pub lambda_a: f64,
    /// λ_B = |OF|, arm pivot to strut top mount.
    pub lambda_b: f64,
    /// Φ, angle of OF to the y axis.
    pub phi: f64,
    /// Ω0, static angle of the arm OW to the y axis.
    pub omega0: f64,
    /// λ_C = |WC|, knuckle lever from the ball joint to the wheel centre.
    pub lambda_c: f64,
    /// κ, angle from the strut line W→F to W→C (fixed on the knuckle).
    pub kappa: f64,
    /// Loaded wheel radius R_w.
    pub wheel_radius: f64,
    /// Side view: how far the strut top mount F sits behind the lower ball joint W, m (sets the
    /// caster).
    pub top_mount_offset: f64,
    /// Side view: how far the wheel centre sits ahead of the lower ball joint W, m (with the caster,
    /// sets the caster trail).
    pub hub_offset: f64,
}

impl MacphersonGeometry {
    /// The seed's symbols from hardpoints O, W, F, C (front view, y outboard, z up) and R_w; no
    /// side-view offsets.
    pub fn from_hardpoints(
        o: [f64; 2],
        w: [f64; 2],
        f: [f64; 2],
        c: [f64; 2],
        wheel_radius: f64,
    ) -> Self {
        let ow = [w[0] - o[0], w[1] - o[1]];
        let of = [f[0] - o[0], f[1] - o[1]];
        let wf = [f[0] - w[0], f[1] - w[1]];
        let wc = [c[0] - w[0], c[1] - w[1]];
        MacphersonGeometry {
            lambda_a: libm::hypot(ow[0], ow[1]),
            lambda_b: libm::hypot(of[0], of[1]),
            phi: libm::atan2(of[1], of[0]),
            omega0: libm::atan2(ow[1], ow[0]),
            lambda_c: libm::hypot(wc[0], wc[1]),
            kappa: libm::atan2(wf[1], wf[0]) - libm::atan2(wc[1], wc[0]),
            wheel_radius,
            top_mount_offset: 0.0,
            hub_offset: 0.0,
        }
    }

    /// The 3-D hardpoints these symbols describe, with the tie-rod joints `tie_rod` (corner frame,
    /// origin at O): W at λ_A and Ω0 from O, F at λ_B and Φ and `top_mount_offset` behind W, C at
    /// λ_C from W at κ below the strut's front-view line and `hub_offset` ahead of W; the arm turns
    /// about the x axis through O and the strut's axis runs through W.
    pub fn points(&self, tie_rod: &TieRodPoints) -> CornerPoints {
        let w = [
            0.0,
            self.lambda_a * libm::cos(self.omega0),
            self.lambda_a * libm::sin(self.omega0),
        ];
        let f = [
            -self.top_mount_offset,
            self.lambda_b * libm::cos(self.phi),
            self.lambda_b * libm::sin(self.phi),
        ];
        let strut = libm::atan2(f[2] - w[2], f[1] - w[1]);
        let c = [
            self.hub_offset,
            w[1] + self.lambda_c * libm::cos(strut - self.kappa),
            w[2] + self.lambda_c * libm::sin(strut - self.kappa),
        ];
        CornerPoints {
            arm_front: [0.15, 0.0, 0.0],
            arm_rear: [-0.15, 0.0, 0.0],
            ball_joint: w,
            strut_lower: w,
            top_mount: f,
            tie_rod_outer: [
                w[0] + tie_rod.outer[0],
                w[1] + tie_rod.outer[1],
                w[2] + tie_rod.outer[2],
            ],
            tie_rod_inner: tie_rod.inner,
            wheel_centre: c,
            wheel_radius: self.wheel_radius,
        }
    }
}

/// One front corner's hardpoints at the design position in vehicle axes (ISO 8855: x forward, y
/// left, z up; origin on the ground under the centre of the front axle), m, named as Adams Car names
/// them. The right corner's points have negative y; the mechanism solves each corner in its own
/// frame, y outboard ([`FrontCorner::corner_points`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct FrontHardpoints {
    /// The lower arm's front bushing: a point of its pivot axis.
    pub lca_front: V3,
    /// The lower arm's rear bushing: a second point of its pivot axis.
    pub lca_rear: V3,
    /// The lower ball joint W (the arm's outer point).
    pub lca_outer: V3,
    /// A knuckle point on the strut's axis.
    pub strut_lower: V3,
    /// The strut's top mount F.
    pub top_mount: V3,
    /// The outer tie-rod joint T, the wheel straight ahead.
    pub tierod_outer: V3,
    /// The inner tie-rod joint I, the rack centred.
    pub tierod_inner: V3,
    /// The wheel centre C, the wheel straight ahead.
    pub wheel_center: V3,
}

/// One front (Macpherson) corner's own parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct FrontCorner {
    /// Hardpoints (vehicle axes).
    pub hardpoints: FrontHardpoints,
    /// Strut spring stiffness along the strut, N/m.
    pub strut_stiffness: f64,
    /// Strut damping along the strut, N s/m.
    pub strut_damping: f64,
    /// Unsprung mass (knuckle, wheel, half the arm), kg.
    pub unsprung_mass: f64,
    /// Static toe-in with the rack centred, rad: sets the tie-rod length.
    pub static_toe: f64,
    /// Static camber at the design position (before the static toe turns the wheel), top outboard
    /// positive, rad.
    pub static_camber: f64,
    /// The body-side joints' rates (the compliance rig, `crate::model::compliance`).
    pub joints: Joints,
}

impl FrontCorner {
    /// The loaded wheel radius the hardpoints imply: the wheel's lowest point is on the ground
    /// (z = 0) at the design position, R_w = z_C / cos γ with γ the static camber.
    pub fn wheel_radius(&self) -> f64 {
        self.hardpoints.wheel_center[2] / libm::cos(self.static_camber)
    }

    /// The contact point's distance outboard of the car's centre plane at the design position with
    /// the wheel straight ahead (half this axle's track, ISO 8855): y_C − z_C tan γ, `side` +1 for
    /// the left corner, −1 for the right.
    pub fn half_track(&self, side: f64) -> f64 {
        let c = self.hardpoints.wheel_center;
        side * c[1] - c[2] * libm::tan(self.static_camber)
    }

    /// The mechanism's hardpoints in the corner's own frame (x forward, y outboard, z up, origin on
    /// the ground under the axle's centre): the left corner's as they are, the right corner's
    /// mirrored in the centre plane (`side` −1).
    pub fn corner_points(&self, side: f64) -> CornerPoints {
        let h = &self.hardpoints;
        let m = |p: V3| [p[0], side * p[1], p[2]];
        CornerPoints {
            arm_front: m(h.lca_front),
            arm_rear: m(h.lca_rear),
            ball_joint: m(h.lca_outer),
            strut_lower: m(h.strut_lower),
            top_mount: m(h.top_mount),
            tie_rod_outer: m(h.tierod_outer),
            tie_rod_inner: m(h.tierod_inner),
            wheel_centre: m(h.wheel_center),
            wheel_radius: self.wheel_radius(),
        }
    }
}

impl MacphersonGeometry {
    /// The seed's symbols read off a corner's hardpoints (corner frame) in its front view: O is
    /// where the arm's pivot axis crosses the ball joint's transverse plane, W, F and C are
    /// projected onto that plane, the strut line is W→F (the steering axis), and the side-view
    /// offsets are the top mount's and the wheel centre's x from W. For a corner built by
    /// [`MacphersonGeometry::points`] it returns the symbols it was built from.
    pub fn of_points(p: &CornerPoints) -> MacphersonGeometry {
        let axis = sub(p.arm_front, p.arm_rear);
        let t = if axis[0].abs() > 1e-12 {
            (p.ball_joint[0] - p.arm_rear[0]) / axis[0]
        } else {
            0.0
        };
        let o = [p.arm_rear[1] + t * axis[1], p.arm_rear[2] + t * axis[2]];
        let front = |q: V3| [q[1], q[2]];
        let mut g = MacphersonGeometry::from_hardpoints(
            o,
            front(p.ball_joint),
            front(p.top_mount),
            front(p.wheel_centre),
            p.wheel_radius,
        );
        g.top_mount_offset = p.ball_joint[0] - p.top_mount[0];
        g.hub_offset = p.wheel_centre[0] - p.ball_joint[0];
        g
    }
}

/// One corner's tie-rod joints at the design position (corner frame axes, m).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TieRodPoints {
    /// Outer joint T on the steering arm, relative to the lower ball joint W, with the wheel
    /// straight ahead against the body: a point of the knuckle, so it moves with it when the arm's
    /// static angle or length changes.
    pub outer: V3,
    /// Inner joint I on the rack, centred (fixed in the body, origin at the arm pivot O).
    pub inner: V3,
}

impl TieRodPoints {
    /// A tie rod parallel to the arm: its inner joint on the arm's pivot axis 140 mm behind O and
    /// its outer joint as far behind W, so with the arm turning about x it keeps its length with
    /// the wheel straight ahead at every arm angle (a corner that moves as the planar linkage).
    pub fn parallel_to_the_arm() -> TieRodPoints {
        TieRodPoints {
            outer: [-0.14, 0.0, 0.0],
            inner: [-0.14, 0.0, 0.0],
        }
    }
}

/// The same kinematics by direct vector computation from hardpoints: rotate W about O by Ω, take the
/// new strut line through F, rotate the knuckle (and C with it) by the change of that line's angle.
/// Returns (strut length, wheel-centre (y, z), camber change). Used as an independent check.
pub fn from_hardpoints_by_vectors(
    o: [f64; 2],
    w0: [f64; 2],
    f: [f64; 2],
    c0: [f64; 2],
    omega: f64,
) -> (f64, [f64; 2], f64) {
    let rotate = |v: [f64; 2], a: f64| {
        [
            v[0] * libm::cos(a) - v[1] * libm::sin(a),
            v[0] * libm::sin(a) + v[1] * libm::cos(a),
        ]
    };
    let r = rotate([w0[0] - o[0], w0[1] - o[1]], omega);
    let w = [o[0] + r[0], o[1] + r[1]];
    let before = [f[0] - w0[0], f[1] - w0[1]];
    let after = [f[0] - w[0], f[1] - w[1]];
    let turn = (before[0] * after[1] - before[1] * after[0])
        .atan2(before[0] * after[0] + before[1] * after[1]);
    let k = rotate([c0[0] - w0[0], c0[1] - w0[1]], turn);
    (
        libm::hypot(after[0], after[1]),
        [w[0] + k[0], w[1] + k[1]],
        -turn,
    )
}

/// One Macpherson corner's dynamic parameters (strut, unsprung mass, tyre) on its mechanism, and
/// its static loads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerDynamics {
    /// The mechanism.
    pub corner: Corner,
    /// Strut spring stiffness along the strut, N/m.
    pub strut_stiffness: f64,
    /// Strut damping along the strut, N s/m.
    pub strut_damping: f64,
    /// Unsprung mass (knuckle, wheel, half the arm) at the wheel centre, kg.
    pub unsprung_mass: f64,
    /// Knuckle + wheel inertia about the longitudinal axis, kg m².
    pub wheel_roll_inertia: f64,
    /// Tyre vertical stiffness, N/m.
    pub tyre_stiffness: f64,
    /// Tyre vertical damping, N s/m.
    pub tyre_damping: f64,
    /// Static tyre load at Ω = 0, N.
    pub static_load: f64,
    /// The tyre's whole force on the knuckle at the design position (corner frame, N): the static
    /// load, and what static toe, camber and the drive add along the ground.
    pub static_force: V3,
    /// The tyre's aligning moment about the vertical at the design position, N m.
    pub static_aligning: f64,
}

/// The corner's rows of M a = Q (from its Lagrangian) at one instant; as `CornerRows<Pair>`, both
/// front corners'.
#[derive(Debug, Clone, Copy)]
pub struct CornerRows<L = f64> {
    /// M[arm, arm] = m_u |C′|² + I_u ω_x².
    pub arm_mass: L,
    /// M[body point, arm] = m_u C′_z.
    pub coupling: L,
    /// Q_arm without the tyre: strut, gravity and velocity-squared terms (the tyre's work is
    /// `Pose::arm_work` of its force, added once its lateral force is known).
    pub arm_force: L,
    /// Force on the body point without the tyre (unsprung weight, velocity-squared term); M[body,
    /// body] gets m_u.
    pub body_force: L,
    /// Tyre vertical load, N.
    pub tyre_load: L,
    /// Tyre deflection, m.
    pub tyre_deflection: L,
}

impl CornerRows<Pair> {
    /// Each corner's rows, left then right.
    pub fn split(&self) -> [CornerRows; 2] {
        [0, 1].map(|i| CornerRows {
            arm_mass: self.arm_mass.lane(i),
            coupling: self.coupling.lane(i),
            arm_force: self.arm_force.lane(i),
            body_force: self.body_force.lane(i),
            tyre_load: self.tyre_load.lane(i),
            tyre_deflection: self.tyre_deflection.lane(i),
        })
    }
}

/// The constants of a corner's rows ([`CornerDynamics::rows`]), for one corner or, as
/// `RowConstants<Pair>`, both front corners at once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowConstants<L> {
    strut_stiffness: L,
    strut_damping: L,
    unsprung_mass: L,
    wheel_roll_inertia: L,
    tyre_stiffness: L,
    tyre_damping: L,
    /// The tyre's deflection under its static load.
    static_deflection: L,
}

impl RowConstants<Pair> {
    /// Both front corners' constants, the left in the first lane.
    pub fn pair(l: &CornerDynamics, r: &CornerDynamics) -> RowConstants<Pair> {
        let [a, b] = [l.row_constants(), r.row_constants()];
        let zip = |f: fn(&RowConstants<f64>) -> f64| Pair::new([f(&a), f(&b)]);
        RowConstants {
            strut_stiffness: zip(|c| c.strut_stiffness),
            strut_damping: zip(|c| c.strut_damping),
            unsprung_mass: zip(|c| c.unsprung_mass),
            wheel_roll_inertia: zip(|c| c.wheel_roll_inertia),
            tyre_stiffness: zip(|c| c.tyre_stiffness),
            tyre_damping: zip(|c| c.tyre_damping),
            static_deflection: zip(|c| c.static_deflection),
        }
    }
}

/// The state a corner's rows are taken at, beside its pose (the arguments of
/// [`CornerDynamics::rows`]).
#[derive(Debug, Clone, Copy)]
pub struct RowState<L> {
    /// The strut's free length.
    pub lambda_free: L,
    /// The contact point's height at the design position.
    pub rest_contact: L,
    /// Ω̇.
    pub omega_rate: L,
    /// The rack's rate ṡ.
    pub rack_rate: L,
    /// The body point's height and rate, from static.
    pub body: (L, L),
    /// The road's height and rate under the tyre.
    pub road: (L, L),
}

/// The rows of [`CornerDynamics::rows`], for one corner or both at once (docs there).
#[inline(always)]
pub fn rows_of<L: Lane>(c: &RowConstants<L>, k: &Pose<L>, at: &RowState<L>) -> CornerRows<L> {
    let (j, cc) = (k.velocity(k.wheel_centre), k.acceleration(k.wheel_centre));
    let (w, alpha) = (k.angular_rate, k.angular_curvature);
    let (omega_rate, (body, body_rate), (road, road_rate)) = (at.omega_rate, at.body, at.road);
    let mu = c.unsprung_mass;
    let contact = body + k.contact[2] - at.rest_contact;
    let deflection = c.static_deflection + road - contact;
    let rate = road_rate
        - body_rate
        - k.velocity(k.contact)[2] * omega_rate
        - k.rack_velocity(k.contact)[2] * at.rack_rate;
    let load = L::from_lanes(|i| {
        vertical_load(
            c.tyre_stiffness.lane(i),
            c.tyre_damping.lane(i),
            deflection.lane(i),
            rate.lane(i),
        )
    });
    let strut = c.strut_stiffness * (at.lambda_free - k.strut_length)
        - c.strut_damping * k.strut_length_rate * omega_rate;
    let w2 = omega_rate * omega_rate;
    let g = L::splat(GRAVITY);
    CornerRows {
        arm_mass: mu * (j[0] * j[0] + j[1] * j[1] + j[2] * j[2])
            + c.wheel_roll_inertia * w[0] * w[0],
        coupling: mu * j[2],
        arm_force: strut * k.strut_length_rate
            - mu * g * j[2]
            - (mu * (j[0] * cc[0] + j[1] * cc[1] + j[2] * cc[2])
                + c.wheel_roll_inertia * w[0] * alpha[0])
                * w2,
        body_force: -mu * g - mu * cc[2] * w2,
        tyre_load: load,
        tyre_deflection: deflection,
    }
}

/// Standard gravity, m/s².
const GRAVITY: f64 = 9.80665;

impl CornerDynamics {
    /// Free strut length that puts the corner in equilibrium at Ω = 0 under its static forces: the
    /// strut's preload balances the unsprung weight and the tyre's virtual work on the arm.
    pub fn free_length(&self) -> f64 {
        let k = self.corner.solve(0.0, 0.0);
        let work = k.arm_work(self.static_force, self.static_aligning);
        k.strut_length
            + (self.unsprung_mass * GRAVITY * k.velocity(k.wheel_centre)[2] - work)
                / (self.strut_stiffness * k.strut_length_rate)
    }

    /// Rows at the corner's pose `k` and the state `at`: the arm rate Ω̇ and the rack's rate ṡ, the
    /// body point's height and rate (from static), the road height and rate under the tyre, and
    /// the contact point's height at the design position.
    ///
    /// With T = ½ m_u |ż_b e_z + C′ Ω̇|² + ½ I_u (ω_x Ω̇)², V = ½ k_s (τ − τ_free)² + m_u g (z_b + C_z)
    /// \+ tyre, D = ½ c_s (τ′ Ω̇)² (seed eq 31, τ the strut's length, ′ = ∂/∂Ω with the rack held),
    /// Lagrange's equations give
    ///
    /// ```text
    /// m_u C′_z z̈_b + (m_u |C′|² + I_u ω_x²) Ω̈ = k_s (τ_free − τ) τ′ − c_s τ′² Ω̇ − m_u g C′_z + Q_tyre
    ///                                          − (m_u C′·C″ + I_u ω_x α_x) Ω̇²
    /// m_u z̈_b + m_u C′_z Ω̈ = F_z − m_u g − m_u C″_z Ω̇²   (the corner's share of the body equations)
    /// ```
    ///
    /// with Q_tyre the tyre force's virtual work at the steered contact point (`Pose::arm_work`).
    /// The rack's motion moves the contact point (its rate reaches the tyre's damping) but its
    /// inertia is the steering column's: the wheel's turn about its axis adds nothing to T here.
    pub fn rows(&self, k: &Pose, at: &RowState<f64>) -> CornerRows {
        rows_of(&self.row_constants(), k, at)
    }

    /// The constants [`CornerDynamics::rows`] reads.
    pub fn row_constants(&self) -> RowConstants<f64> {
        RowConstants {
            strut_stiffness: self.strut_stiffness,
            strut_damping: self.strut_damping,
            unsprung_mass: self.unsprung_mass,
            wheel_roll_inertia: self.wheel_roll_inertia,
            tyre_stiffness: self.tyre_stiffness,
            tyre_damping: self.tyre_damping,
            static_deflection: static_deflection(self.tyre_stiffness, self.static_load),
        }
    }

    /// Motion ratio −dτ/dz_C at `k`: strut compression per unit of wheel-centre rise.
    pub fn motion_ratio(k: &Pose) -> f64 {
        -k.strut_length_rate / k.velocity(k.wheel_centre)[2]
    }

    /// Linearised vertical wheel rate at the contact point, N/m: the arm's stiffness about Ω = 0 with
    /// the static tyre forces held (spring, preload acting through the changing geometry, gravity),
    /// divided by (dz_P/dΩ)².
    pub fn wheel_rate(&self) -> f64 {
        self.wheel_rate_at(0.0)
    }

    /// [`CornerDynamics::wheel_rate`] about the arm rotation `omega`, N/m: the local stiffness
    /// against the contact point's travel there (the static forces held, the rack centred).
    pub fn wheel_rate_at(&self, omega: f64) -> f64 {
        let free = self.free_length();
        let q = |om: f64| {
            let k = self.corner.solve(om, 0.0);
            self.strut_stiffness * (free - k.strut_length) * k.strut_length_rate
                - self.unsprung_mass * GRAVITY * k.velocity(k.wheel_centre)[2]
                + k.arm_work(self.static_force, self.static_aligning)
        };
        let e = 1e-6;
        let stiffness = -(q(omega + e) - q(omega - e)) / (2.0 * e);
        let k = self.corner.solve(omega, 0.0);
        stiffness / k.velocity(k.contact)[2].powi(2)
    }

    /// Linearised unsprung mass seen at the contact point, kg: (m_u |C′|² + I_u ω_x²)/(dz_P/dΩ)².
    pub fn effective_unsprung_mass(&self) -> f64 {
        let k = self.corner.solve(0.0, 0.0);
        let j = k.velocity(k.wheel_centre);
        (self.unsprung_mass * (j[0] * j[0] + j[1] * j[1] + j[2] * j[2])
            + self.wheel_roll_inertia * k.angular_rate[0].powi(2))
            / k.velocity(k.contact)[2].powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hurel et al. (2013) planar McPherson hardpoints, docs/model.md §1.
    const O: [f64; 2] = [0.0, 0.0];
    const W: [f64; 2] = [0.2490, -0.0608];
    const F: [f64; 2] = [0.1074, 0.5825];
    const C: [f64; 2] = [0.3721, 0.0275];

    /// Hurel's corner as a 3-D mechanism with a tie rod parallel to the arm, so that it moves as
    /// the planar linkage does.
    fn hurel() -> (MacphersonGeometry, Corner) {
        let g = MacphersonGeometry::from_hardpoints(O, W, F, C, 0.29);
        let rod = TieRodPoints::parallel_to_the_arm();
        let corner = Corner::new(&g.points(&rod), 0.0, 0.0).unwrap_or_else(|e| panic!("{e}"));
        (g, corner)
    }

    #[test]
    fn the_mechanism_equals_the_vector_computation_and_eq_24_on_hurel_hardpoints() {
        let (g, corner) = hurel();
        assert!((g.lambda_a - 0.2563).abs() < 5e-4 && (g.omega0.to_degrees() + 13.72).abs() < 0.01);
        assert!((g.lambda_b - 0.592).abs() < 1e-3 && (g.phi.to_degrees() - 79.55).abs() < 0.05);
        assert!((g.kappa.to_degrees() - 66.8).abs() < 0.05);
        for i in -40..=40 {
            let omega = f64::from(i) * 0.005;
            let k = corner.solve(omega, 0.0);
            let (len, centre, camber) = from_hardpoints_by_vectors(O, W, F, C, omega);
            // Seed eq 24, the law of cosines in triangle OWF.
            let eq24 = (g.lambda_a.powi(2) + g.lambda_b.powi(2)
                - 2.0 * g.lambda_a * g.lambda_b * libm::cos(g.phi - g.omega0 - omega))
            .sqrt();
            assert!(
                (k.strut_length - len).abs() < 1e-9 && (k.strut_length - eq24).abs() < 1e-9,
                "strut length at {omega}"
            );
            assert!(
                k.wheel_centre[0].abs() < 1e-12
                    && (k.wheel_centre[1] - centre[0]).abs() < 1e-9
                    && (k.wheel_centre[2] - centre[1]).abs() < 1e-9
            );
            assert!((k.camber() - camber).abs() < 1e-9, "camber at {omega}");
            assert!(k.spin[0].abs() < 1e-12, "the wheel steers at {omega}");
        }
        // The static rates on Hurel's hardpoints against central differences of the vector
        // computation: dz_C/dΩ (0.270 m/rad) and the motion ratio, the strut's shortening per
        // wheel-centre rise (0.852); the strut itself is |F − W| = 0.6587 m.
        let k = corner.solve(0.0, 0.0);
        let h = 1e-6;
        let (ahead, behind) = (
            from_hardpoints_by_vectors(O, W, F, C, h),
            from_hardpoints_by_vectors(O, W, F, C, -h),
        );
        let rise = (ahead.1[1] - behind.1[1]) / (2.0 * h);
        let ratio = -(ahead.0 - behind.0) / (ahead.1[1] - behind.1[1]);
        assert!(
            (k.velocity(k.wheel_centre)[2] - rise).abs() < 1e-8,
            "{rise}"
        );
        assert!(
            (CornerDynamics::motion_ratio(&k) - ratio).abs() < 1e-8,
            "{ratio}"
        );
        assert!((rise - 0.270).abs() < 5e-4 && (ratio - 0.852).abs() < 5e-4);
        assert!((k.strut_length - 0.6587).abs() < 5e-5);
    }

    /// Both front corners' rows taken at once are each corner's own, bit for bit, with different
    /// masses, rates and states on the two sides, the right tyre lifting off in one of them.
    #[test]
    fn the_pairs_rows_are_each_corners_own() {
        let mut p = crate::fmu::default_vehicle();
        p.front[1].unsprung_mass += 3.0;
        p.front[1].strut_stiffness *= 1.2;
        p.front[1].strut_damping *= 0.7;
        p.front[1].hardpoints.lca_outer[2] += 0.004;
        let s = p.statics().unwrap_or_else(|e| panic!("{e}"));
        let pair = Corner::pair(&s.front[0].corner, &s.front[1].corner);
        let constants = RowConstants::pair(&s.front[0], &s.front[1]);
        for (omega, rack, rates, lift) in [
            ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], 0.0),
            ([0.05, -0.08], [0.01, -0.01], [0.7, -1.3], 0.0),
            ([-0.1, 0.02], [-0.02, 0.02], [-2.0, 0.4], 0.2),
        ] {
            let poses = pair.solve_pair(omega, rack);
            let at = |i: usize| RowState {
                lambda_free: s.front[i].free_length(),
                rest_contact: s.rest[i].contact[2],
                omega_rate: rates[i],
                rack_rate: [0.03, -0.03][i],
                body: ([0.002, 0.001 + lift][i], [-0.1, 0.05][i]),
                road: ([0.0, -0.004][i], [0.0, 0.3][i]),
            };
            let both = |f: &dyn Fn(&RowState<f64>) -> f64| Pair::new([f(&at(0)), f(&at(1))]);
            let paired = rows_of(
                &constants,
                &poses,
                &RowState {
                    lambda_free: both(&|a| a.lambda_free),
                    rest_contact: both(&|a| a.rest_contact),
                    omega_rate: both(&|a| a.omega_rate),
                    rack_rate: both(&|a| a.rack_rate),
                    body: (both(&|a| a.body.0), both(&|a| a.body.1)),
                    road: (both(&|a| a.road.0), both(&|a| a.road.1)),
                },
            )
            .split();
            let alone = poses.split();
            for i in 0..2 {
                let single = s.front[i].rows(&alone[i], &at(i));
                assert_eq!(
                    format!("{:?}", paired[i]),
                    format!("{single:?}"),
                    "corner {i}"
                );
            }
            if lift > 0.0 {
                assert_eq!(paired[1].tyre_load, 0.0, "the right tyre is off the road");
            }
        }
    }
}
