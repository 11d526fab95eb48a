//! Macpherson front-corner kinematics in the front-view plane (seed Appendix 1, eqs 24–29; docs/model.md §1).
//!
//! Points, in a corner frame with y outboard and z up, origin at the control-arm inner pivot O (body):
//! W the ball joint at the arm's outer end, F the strut top mount (body), C the wheel centre, P the
//! contact point. The generalised coordinate is the arm rotation Ω from its static angle Ω0.
//!
//! - λ_A = |OW|, λ_B = |OF|, Φ the angle of OF to the y axis, Ω0 the static arm angle;
//! - strut length by the law of cosines in triangle OWF (seed eq 24): λ² = λ_A² + λ_B² − 2 λ_A λ_B cos(Φ − Ω0 − Ω),
//!   its rate λ̇ = −λ_A λ_B sin(Φ − Ω0 − Ω) Ω̇ / λ (eq 28);
//! - the knuckle is rigid with the strut: its angle ψ is the direction of W→F, and the wheel centre sits
//!   at C = W + λ_C (cos(ψ − κ), sin(ψ − κ)) with λ_C = |WC| the knuckle lever and κ the fixed angle
//!   between WF and WC. The seed's eq 29 (z_g = λ_C (sin(Ω + Ω0) − sin Ω0) for a point on the arm) is the
//!   first-order form of this; the exact knuckle form is used so that camber and track follow.
//!
//! Camber change is −(ψ − ψ0) (the knuckle turning anticlockwise in this view tilts the wheel top
//! inboard); P = C + R_w (sin(ψ − ψ0), −cos(ψ − ψ0)).

use crate::model::kingpin::CornerPose;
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

/// Positions and first derivatives with respect to Ω of one corner at arm rotation Ω.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CornerKinematics {
    /// Strut length λ (|WF|).
    pub strut_length: f64,
    /// dλ/dΩ.
    pub strut_length_rate: f64,
    /// dψ/dΩ.
    pub knuckle_rate: f64,
    /// Wheel centre (y, z) in the corner frame.
    pub wheel_centre: [f64; 2],
    /// d(wheel centre)/dΩ.
    pub wheel_centre_rate: [f64; 2],
    /// Contact point (y, z).
    pub contact: [f64; 2],
    /// d(contact)/dΩ.
    pub contact_rate: [f64; 2],
    /// d²(wheel centre)/dΩ².
    pub wheel_centre_curvature: [f64; 2],
    /// d²ψ/dΩ².
    pub knuckle_curvature: f64,
    /// Ball joint W (y, z).
    pub ball_joint: [f64; 2],
    /// (cos, sin) of the knuckle rotation ψ − ψ0: the wheel's spin axis in front view.
    pub spin_direction: [f64; 2],
}

impl CornerKinematics {
    /// Knuckle angle change ψ − ψ0 (the front-view camber change from travel is its negative). The
    /// knuckle turns far less than 90° (cos > 0): atan of the ratio, cheaper than atan2. Not on the
    /// hot path: the derivative takes the wheel's camber from its turned spin axis.
    pub fn knuckle_rotation(&self) -> f64 {
        let [c, s] = self.spin_direction;
        (s / c).atan()
    }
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
            lambda_a: ow[0].hypot(ow[1]),
            lambda_b: of[0].hypot(of[1]),
            phi: of[1].atan2(of[0]),
            omega0: ow[1].atan2(ow[0]),
            lambda_c: wc[0].hypot(wc[1]),
            kappa: wf[1].atan2(wf[0]) - wc[1].atan2(wc[0]),
            wheel_radius,
            top_mount_offset: 0.0,
            hub_offset: 0.0,
        }
    }

    /// The geometry with its fixed trigonometry evaluated, for repeated [`Linkage::at`] calls.
    pub fn linkage(&self) -> Linkage {
        let f = [
            self.lambda_b * self.phi.cos(),
            self.lambda_b * self.phi.sin(),
        ];
        let (sa, ca) = self.omega0.sin_cos();
        let d = [f[0] - self.lambda_a * ca, f[1] - self.lambda_a * sa];
        let l = d[0].hypot(d[1]);
        let (sk, ck) = self.kappa.sin_cos();
        Linkage {
            g: *self,
            top: f,
            rest_direction: [d[0] / l, d[1] / l],
            kappa: [ck, sk],
        }
    }

    /// Kinematics at arm rotation `omega` (see [`Linkage::at`]).
    pub fn at(&self, omega: f64) -> CornerKinematics {
        self.linkage().at(omega)
    }

    /// Motion ratio −dλ/dz_C: strut compression per unit of wheel-centre rise.
    pub fn motion_ratio(&self, k: &CornerKinematics) -> f64 {
        -k.strut_length_rate / k.wheel_centre_rate[1]
    }
}

/// A [`MacphersonGeometry`] with its fixed points and angles evaluated once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linkage {
    g: MacphersonGeometry,
    top: [f64; 2],
    rest_direction: [f64; 2],
    kappa: [f64; 2],
}

impl Linkage {
    /// Kinematics at arm rotation `omega` (closed form, with first and second derivatives).
    ///
    /// With d = F − W (so d′ = −W′, d″ = W because W″ = −W): ψ′ = (d × d′)/λ²,
    /// ψ″ = (d × d″)/λ² − 2 ψ′ (d·d′)/λ², and for C = W + λ_C e(ψ − κ), with e the unit vector and n its
    /// normal, C′ = W′ + λ_C ψ′ n, C″ = −W + λ_C (ψ″ n − ψ′² e).
    pub fn at(&self, omega: f64) -> CornerKinematics {
        let g = &self.g;
        let (sa, ca) = (g.omega0 + omega).sin_cos();
        let w = [g.lambda_a * ca, g.lambda_a * sa];
        let dw = [-w[1], w[0]];
        let d = [self.top[0] - w[0], self.top[1] - w[1]];
        let dd = [-dw[0], -dw[1]];
        let l2 = d[0] * d[0] + d[1] * d[1];
        let lambda = l2.sqrt();
        // Seed eq 28: dλ/dΩ = −λ_A λ_B sin(Φ − Ω0 − Ω)/λ, here as (d·d′)/λ.
        let dot = d[0] * dd[0] + d[1] * dd[1];
        let dlambda = dot / lambda;
        let dpsi = (d[0] * dd[1] - d[1] * dd[0]) / l2;
        let ddpsi = (d[0] * w[1] - d[1] * w[0]) / l2 - 2.0 * dpsi * dot / l2;
        // Directions of the strut and of the knuckle lever, without an atan2 on the hot path.
        let (cpsi, spsi) = (d[0] / lambda, d[1] / lambda);
        let [ck, sk] = self.kappa;
        let e = [cpsi * ck + spsi * sk, spsi * ck - cpsi * sk];
        let n = [-e[1], e[0]];
        let centre = [w[0] + g.lambda_c * e[0], w[1] + g.lambda_c * e[1]];
        let dcentre = [
            dw[0] + g.lambda_c * dpsi * n[0],
            dw[1] + g.lambda_c * dpsi * n[1],
        ];
        let ddcentre = [
            -w[0] + g.lambda_c * (ddpsi * n[0] - dpsi * dpsi * e[0]),
            -w[1] + g.lambda_c * (ddpsi * n[1] - dpsi * dpsi * e[1]),
        ];
        // Knuckle rotation from static: the angle from the static to the current strut direction.
        let [c0, s0] = self.rest_direction;
        let (sr, cr) = (spsi * c0 - cpsi * s0, cpsi * c0 + spsi * s0);
        let r = g.wheel_radius;
        CornerKinematics {
            strut_length: lambda,
            strut_length_rate: dlambda,
            knuckle_rate: dpsi,
            wheel_centre: centre,
            wheel_centre_rate: dcentre,
            contact: [centre[0] + r * sr, centre[1] - r * cr],
            contact_rate: [dcentre[0] + r * dpsi * cr, dcentre[1] + r * dpsi * sr],
            wheel_centre_curvature: ddcentre,
            knuckle_curvature: ddpsi,
            ball_joint: w,
            spin_direction: [cr, sr],
        }
    }

    /// The knuckle's 3-D points at `k` (corner frame x forward, y outboard, z up, origin O): the
    /// front view is the planar linkage; in side view W and the wheel centre keep their offsets and
    /// F, fixed in the body, sits `top_mount_offset` behind W's plane. (The knuckle's small side-view
    /// turn as the caster changes with travel is not carried to the wheel centre.)
    pub fn pose(&self, k: &CornerKinematics) -> CornerPose {
        let [c, s] = k.spin_direction;
        CornerPose {
            ball_joint: [0.0, k.ball_joint[0], k.ball_joint[1]],
            top_mount: [-self.g.top_mount_offset, self.top[0], self.top[1]],
            wheel_centre: [self.g.hub_offset, k.wheel_centre[0], k.wheel_centre[1]],
            spin_axis: [0.0, c, s],
            wheel_radius: self.g.wheel_radius,
        }
    }

    /// The knuckle's front-view instant centre relative to the body at `k`: where the arm line O–W
    /// meets the line through F normal to the strut (the knuckle slides along the strut at F).
    pub fn instant_centre(&self, k: &CornerKinematics) -> [f64; 2] {
        let (w, f) = (k.ball_joint, self.top);
        let d = [f[0] - w[0], f[1] - w[1]];
        // s W with (s W − F)·d = 0.
        let s = (f[0] * d[0] + f[1] * d[1]) / (w[0] * d[0] + w[1] * d[1]);
        [s * w[0], s * w[1]]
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
            v[0] * a.cos() - v[1] * a.sin(),
            v[0] * a.sin() + v[1] * a.cos(),
        ]
    };
    let r = rotate([w0[0] - o[0], w0[1] - o[1]], omega);
    let w = [o[0] + r[0], o[1] + r[1]];
    let before = [f[0] - w0[0], f[1] - w0[1]];
    let after = [f[0] - w[0], f[1] - w[1]];
    let turn = (before[0] * after[1] - before[1] * after[0])
        .atan2(before[0] * after[0] + before[1] * after[1]);
    let k = rotate([c0[0] - w0[0], c0[1] - w0[1]], turn);
    (after[0].hypot(after[1]), [w[0] + k[0], w[1] + k[1]], -turn)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hurel et al. (2013) planar McPherson hardpoints, docs/model.md §1.
    const O: [f64; 2] = [0.0, 0.0];
    const W: [f64; 2] = [0.2490, -0.0608];
    const F: [f64; 2] = [0.1074, 0.5825];
    const C: [f64; 2] = [0.3721, 0.0275];

    #[test]
    fn closed_form_equals_vector_computation_from_hurel_hardpoints() {
        let g = MacphersonGeometry::from_hardpoints(O, W, F, C, 0.29);
        assert!((g.lambda_a - 0.2563).abs() < 5e-4 && (g.omega0.to_degrees() + 13.72).abs() < 0.01);
        assert!((g.lambda_b - 0.592).abs() < 1e-3 && (g.phi.to_degrees() - 79.55).abs() < 0.05);
        assert!((g.kappa.to_degrees() - 66.8).abs() < 0.05);
        for i in -40..=40 {
            let omega = f64::from(i) * 0.005;
            let k = g.at(omega);
            let (len, centre, camber) = from_hardpoints_by_vectors(O, W, F, C, omega);
            assert!(
                (k.strut_length - len).abs() < 1e-9,
                "strut length at {omega}"
            );
            assert!(
                (k.wheel_centre[0] - centre[0]).abs() < 1e-9
                    && (k.wheel_centre[1] - centre[1]).abs() < 1e-9
            );
            assert!(
                (-k.knuckle_rotation() - camber).abs() < 1e-9,
                "camber at {omega}"
            );
        }
        // Static values of Hurel's hardpoints (docs/model.md §1): strut 0.6587 m, dz_C/dΩ 0.270 m/rad, motion ratio 0.852.
        let k = g.at(0.0);
        assert!((k.strut_length - 0.6587).abs() < 2e-4);
        assert!((k.wheel_centre_rate[1] - 0.270).abs() < 2e-3);
        assert!((g.motion_ratio(&k) - 0.852).abs() < 3e-3);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let g = MacphersonGeometry::from_hardpoints(O, W, F, C, 0.29);
        let e = 1e-6;
        for omega in [-0.15, 0.0, 0.12] {
            let (a, b, k) = (g.at(omega + e), g.at(omega - e), g.at(omega));
            let fd = |x: f64, y: f64| (x - y) / (2.0 * e);
            assert!((k.strut_length_rate - fd(a.strut_length, b.strut_length)).abs() < 1e-8);
            assert!((k.knuckle_rate - fd(a.knuckle_rotation(), b.knuckle_rotation())).abs() < 1e-8);
            assert!((k.knuckle_curvature - fd(a.knuckle_rate, b.knuckle_rate)).abs() < 1e-7);
            for j in 0..2 {
                assert!(
                    (k.wheel_centre_rate[j] - fd(a.wheel_centre[j], b.wheel_centre[j])).abs()
                        < 1e-8
                );
                assert!((k.contact_rate[j] - fd(a.contact[j], b.contact[j])).abs() < 1e-8);
                assert!(
                    (k.wheel_centre_curvature[j]
                        - fd(a.wheel_centre_rate[j], b.wheel_centre_rate[j]))
                    .abs()
                        < 1e-7
                );
            }
        }
    }
}

/// One Macpherson corner's dynamic parameters (strut, unsprung mass, tyre) and its static preload.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct CornerDynamics {
    /// Geometry.
    pub geometry: MacphersonGeometry,
    /// Strut spring stiffness along the strut, N/m.
    pub strut_stiffness: f64,
    /// Strut damping along the strut, N s/m.
    pub strut_damping: f64,
    /// Unsprung mass (knuckle, wheel, half the arm), kg.
    pub unsprung_mass: f64,
    /// Knuckle + wheel inertia about the longitudinal axis, kg m².
    pub wheel_roll_inertia: f64,
    /// Tyre vertical stiffness, N/m.
    pub tyre_stiffness: f64,
    /// Tyre vertical damping, N s/m.
    pub tyre_damping: f64,
    /// Static tyre load at Ω = 0, N.
    pub static_load: f64,
}

/// The corner's rows of M a = Q (from its Lagrangian) at one instant.
#[derive(Debug, Clone, Copy)]
pub struct CornerRows {
    /// Kinematics at the current Ω.
    pub kinematics: CornerKinematics,
    /// M[arm, arm] = m_u |C′|² + I_u ψ′².
    pub arm_mass: f64,
    /// M[body point, arm] = m_u C′_z.
    pub coupling: f64,
    /// Q_arm: strut, gravity, tyre and velocity-squared terms.
    pub arm_force: f64,
    /// Force on the body point (tyre, unsprung weight, velocity-squared term); M[body, body] gets m_u.
    pub body_force: f64,
    /// Tyre vertical load, N.
    pub tyre_load: f64,
    /// Tyre deflection, m.
    pub tyre_deflection: f64,
}

/// Standard gravity, m/s².
const GRAVITY: f64 = 9.80665;

impl CornerDynamics {
    /// Free strut length that puts the corner in equilibrium at Ω = 0 under its static load.
    pub fn free_length(&self) -> f64 {
        let k = self.geometry.at(0.0);
        k.strut_length
            + (self.unsprung_mass * GRAVITY * k.wheel_centre_rate[1]
                - self.static_load * k.contact_rate[1])
                / (self.strut_stiffness * k.strut_length_rate)
    }

    /// Rows at the corner's kinematics `k` (at arm rotation Ω, from `self.geometry.linkage()`), the
    /// arm rate Ω̇, the body point's height and rate (from static), the road height and rate under the
    /// tyre, and the steer drop of the contact point; `rest` is the kinematics at Ω = 0.
    ///
    /// With T = ½ m_u |ż_b e_z + C′ Ω̇|² + ½ I_u (ψ′ Ω̇)², V = ½ k_s (λ − λ_free)² + m_u g (z_b + C_z)
    /// \+ tyre, D = ½ c_s (λ′ Ω̇)² (seed eq 31), Lagrange's equations give
    ///
    /// ```text
    /// m_u C′_z z̈_b + (m_u |C′|² + I_u ψ′²) Ω̈ = k_s (λ_free − λ) λ′ − c_s λ′² Ω̇ − m_u g C′_z + F_t P′_z
    ///                                          − (m_u C′·C″ + I_u ψ′ψ″) Ω̇²
    /// m_u z̈_b + m_u C′_z Ω̈ = F_t − m_u g − m_u C″_z Ω̇²   (the corner's share of the body equations)
    /// ```
    ///
    /// The lateral tyre force's work on Ω (the jacking force) is added by the vehicle, which knows it.
    #[allow(clippy::too_many_arguments)]
    pub fn rows(
        &self,
        k: CornerKinematics,
        lambda_free: f64,
        rest: &CornerKinematics,
        omega_rate: f64,
        body: f64,
        body_rate: f64,
        road: f64,
        road_rate: f64,
        drop: f64,
    ) -> CornerRows {
        let (cc, psi_cc) = (k.wheel_centre_curvature, k.knuckle_curvature);
        let j = k.wheel_centre_rate;
        let mu = self.unsprung_mass;
        let contact = body + (k.contact[1] - rest.contact[1]) + drop;
        let deflection = static_deflection(self.tyre_stiffness, self.static_load) + road - contact;
        let rate = road_rate - body_rate - k.contact_rate[1] * omega_rate;
        let load = vertical_load(self.tyre_stiffness, self.tyre_damping, deflection, rate);
        let strut = self.strut_stiffness * (lambda_free - k.strut_length)
            - self.strut_damping * k.strut_length_rate * omega_rate;
        let w2 = omega_rate * omega_rate;
        CornerRows {
            kinematics: k,
            arm_mass: mu * (j[0] * j[0] + j[1] * j[1])
                + self.wheel_roll_inertia * k.knuckle_rate.powi(2),
            coupling: mu * j[1],
            arm_force: strut * k.strut_length_rate - mu * GRAVITY * j[1] + load * k.contact_rate[1]
                - (mu * (j[0] * cc[0] + j[1] * cc[1])
                    + self.wheel_roll_inertia * k.knuckle_rate * psi_cc)
                    * w2,
            body_force: load - mu * GRAVITY - mu * cc[1] * w2,
            tyre_load: load,
            tyre_deflection: deflection,
        }
    }

    /// Linearised vertical wheel rate at the contact point, N/m: the arm's stiffness about Ω = 0 with
    /// the static tyre load held (spring, preload acting through the changing geometry, gravity),
    /// divided by (dz_P/dΩ)².
    pub fn wheel_rate(&self) -> f64 {
        self.wheel_rate_at(0.0)
    }

    /// [`CornerDynamics::wheel_rate`] about the arm rotation `omega`, N/m: the local stiffness
    /// against the contact point's travel there (the static load held).
    pub fn wheel_rate_at(&self, omega: f64) -> f64 {
        let free = self.free_length();
        let q = |om: f64| {
            let k = self.geometry.at(om);
            self.strut_stiffness * (free - k.strut_length) * k.strut_length_rate
                - self.unsprung_mass * GRAVITY * k.wheel_centre_rate[1]
                + self.static_load * k.contact_rate[1]
        };
        let e = 1e-6;
        let stiffness = -(q(omega + e) - q(omega - e)) / (2.0 * e);
        stiffness / self.geometry.at(omega).contact_rate[1].powi(2)
    }

    /// Linearised unsprung mass seen at the contact point, kg: (m_u |C′|² + I_u ψ′²)/(dz_P/dΩ)².
    pub fn effective_unsprung_mass(&self) -> f64 {
        let k = self.geometry.at(0.0);
        let j = k.wheel_centre_rate;
        (self.unsprung_mass * (j[0] * j[0] + j[1] * j[1])
            + self.wheel_roll_inertia * k.knuckle_rate.powi(2))
            / k.contact_rate[1].powi(2)
    }
}
