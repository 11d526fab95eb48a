//! One front corner's tie rod (docs/model.md §3.2): the rod joins an inner joint on the rack to an
//! outer joint on the knuckle's steering arm and keeps its length, so the knuckle's rotation δ about
//! the instantaneous steering axis (`kingpin::CornerPose`) follows from the arm rotation Ω and the
//! rack travel s. Toe, bump steer, roll steer, Ackermann and the ratio are all consequences.
//!
//! Corner frame as in `kingpin`: x forward, y outboard, z up, origin at the arm pivot O. With the
//! knuckle at Ω carrying the outer joint to r0 = T0 − W (the design vector T_d − W_d turned by the
//! knuckle's front-view rotation) and the inner joint at I = I_d + s e_y, the length condition
//! |W + R(δ) r0 − I|² = L² with the Rodrigues R reads, for d = W − I, h = u·r0:
//!
//! ```text
//! A cos δ + B sin δ = C,   A = d·r0 − h (u·d),   B = d·(u × r0),
//!                          C = (L² − |d|² − |r0|²)/2 − h (u·d),
//! ```
//!
//! solved in closed form: δ = β + γ with (cos β, sin β) = (A, B)/ρ, ρ = √(A² + B²), cos γ = C/ρ, and
//! the sign of sin γ (the assembly branch) fixed at the design position. The rates follow from
//! differentiating |T − I|² = L²: ∂δ/∂s = m_y/f_δ, ∂δ/∂Ω = −m·∂T/∂Ω|_δ / f_δ, with m = T − I and
//! f_δ = m·(u × (T − W)).

use serde::{Deserialize, Serialize};

use crate::model::kingpin::{CornerPose, V3, cross, dot, sub};
use crate::model::macpherson::CornerKinematics;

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

/// A tie rod ready to solve: its joints, the length the static toe implies and the branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TieRod {
    /// Outer joint less the ball joint at the design position.
    arm: V3,
    inner: V3,
    length2: f64,
    branch: f64,
}

/// The knuckle's rotation and the tie rod at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TieRodState {
    /// (sin δ, cos δ) of the knuckle's rotation about the steering axis.
    pub sin_cos: (f64, f64),
    /// The steering axis' unit direction u at this instant.
    pub axis: V3,
    /// ∂δ/∂s, rad per metre of rack travel (along the corner's outboard y).
    pub rack_rate: f64,
    /// ∂δ/∂Ω, rad per rad of arm rotation.
    pub arm_rate: f64,
    /// The moment about the steering axis per newton of tie-rod tension, m: u·((T − W) × n) with n
    /// the unit vector from the outer joint to the inner one.
    pub lever: f64,
    /// The unit vector n from the outer joint to the inner one.
    pub direction: V3,
    /// False when the rod cannot reach at this instant (beyond its toggle): δ is then the
    /// toggle position.
    pub reached: bool,
}

/// The knuckle point that sits at `arm` from the ball joint at the design position, relative to
/// the ball joint at the pose: turned by the knuckle's front-view rotation (the spin axis'
/// (cos, sin) in y–z).
fn carried(arm: V3, pose: &CornerPose) -> V3 {
    let (c, s) = (pose.spin_axis[1], pose.spin_axis[2]);
    [arm[0], c * arm[1] - s * arm[2], s * arm[1] + c * arm[2]]
}

impl TieRod {
    /// The tie rod of `points` on the knuckle whose design pose is `design`, with the length that
    /// puts the wheel at `toe_in` (rad, toe-in positive: the wheel's front turned inboard) with the
    /// rack centred. Errors say why the linkage cannot be assembled.
    pub fn new(points: &TieRodPoints, design: &CornerPose, toe_in: f64) -> Result<TieRod, String> {
        let w = design.ball_joint;
        let arm = points.outer;
        let u = design.axis();
        // The outer joint's distance from the axis: the steering arm's length.
        let along = dot(arm, u);
        let radial = (dot(arm, arm) - along * along).max(0.0).sqrt();
        if radial < 0.02 {
            return Err(format!(
                "the outer tie-rod joint sits {:.1} mm from the steering axis (at least 20 mm needed for a steering arm)",
                radial * 1e3
            ));
        }
        let delta = rotation_for_heading(design, -toe_in);
        let outer = design.turned_point([0, 1, 2].map(|j| w[j] + arm[j]), delta.sin_cos());
        let rod = sub(outer, points.inner);
        let length2 = dot(rod, rod);
        if length2.sqrt() < 0.05 {
            return Err(format!(
                "the tie rod is {:.1} mm long (at least 50 mm)",
                length2.sqrt() * 1e3
            ));
        }
        let mut rod = TieRod {
            arm,
            inner: points.inner,
            length2,
            branch: 1.0,
        };
        // The branch: the sign of sin γ = sin(δ − β) at the design position.
        let (a, b, _, _) = rod.coefficients(design, u, 0.0);
        let gamma = (delta - b.atan2(a)).sin();
        if gamma.abs() < 1e-3 {
            return Err(
                "the tie rod lies on the steering arm's path at the design position (a toggle): the steering arm cannot turn the wheel".into(),
            );
        }
        rod.branch = gamma.signum();
        Ok(rod)
    }

    /// A, B, C of the length condition (module docs) at `pose` (axis `u`), with the rack `rack`
    /// along y, and the knuckle point r0.
    fn coefficients(&self, pose: &CornerPose, u: V3, rack: f64) -> (f64, f64, f64, V3) {
        let r0 = carried(self.arm, pose);
        let inner = [self.inner[0], self.inner[1] + rack, self.inner[2]];
        let d = sub(pose.ball_joint, inner);
        let (h, ud) = (dot(u, r0), dot(u, d));
        let a = dot(d, r0) - h * ud;
        let b = dot(d, cross(u, r0));
        let c = 0.5 * (self.length2 - dot(d, d) - dot(r0, r0)) - h * ud;
        (a, b, c, r0)
    }

    /// The knuckle's rotation about the steering axis at `pose` (the corner's kinematics `k`) with
    /// the inner joint moved `rack` along the corner's y, and its rates.
    pub fn solve(&self, pose: &CornerPose, k: &CornerKinematics, rack: f64) -> TieRodState {
        let (u, inverse_span) = pose.axis_and_span();
        let (a, b, c, r0) = self.coefficients(pose, u, rack);
        let inverse_rho = 1.0 / (a * a + b * b).sqrt();
        let ratio = c * inverse_rho;
        let reached = ratio.abs() <= 1.0;
        let cg = ratio.clamp(-1.0, 1.0);
        let sg = self.branch * (1.0 - cg * cg).sqrt();
        let (cb, sb) = (a * inverse_rho, b * inverse_rho);
        let sin_cos = (sb * cg + cb * sg, cb * cg - sb * sg);
        let w = pose.ball_joint;
        let turned = CornerPose::rotate(u, r0, sin_cos);
        let m = [
            w[0] + turned[0] - self.inner[0],
            w[1] + turned[1] - self.inner[1] - rack,
            w[2] + turned[2] - self.inner[2],
        ];
        let f_delta = dot(m, cross(u, turned));
        // ∂T/∂Ω at fixed δ: the ball joint's motion about O's x axis and the turned r0's.
        let (dw, du) = axis_rates(pose, u, inverse_span);
        let dr0 = [0.0, -k.knuckle_rate * r0[2], k.knuckle_rate * r0[1]];
        let dturned = rotation_rate(u, du, r0, dr0, sin_cos);
        let dt = [dw[0] + dturned[0], dw[1] + dturned[1], dw[2] + dturned[2]];
        let inverse_length = 1.0 / dot(m, m).sqrt();
        let inverse_f = 1.0 / f_delta;
        TieRodState {
            sin_cos,
            axis: u,
            rack_rate: m[1] * inverse_f,
            arm_rate: -dot(m, dt) * inverse_f,
            lever: -f_delta * inverse_length,
            direction: [
                -m[0] * inverse_length,
                -m[1] * inverse_length,
                -m[2] * inverse_length,
            ],
            reached,
        }
    }

    /// The wheel's heading (`heading`) at `pose` with the tie rod in `state`, and its rates with
    /// the arm rotation Ω (rack held) and with the rack travel s: the turned spin axis
    /// e = R(u, δ) e0 and its derivatives, e0 turning with the knuckle in front view and δ with
    /// the tie rod (`TieRodState::arm_rate`, `rack_rate`).
    pub fn heading_rates(
        &self,
        pose: &CornerPose,
        k: &CornerKinematics,
        state: &TieRodState,
    ) -> (f64, f64, f64) {
        let u = state.axis;
        let e0 = pose.spin_axis;
        let e = CornerPose::rotate(u, e0, state.sin_cos);
        let (_, du) = axis_rates(pose, u, pose.axis_and_span().1);
        let de0 = [0.0, -k.knuckle_rate * e0[2], k.knuckle_rate * e0[1]];
        let spin = cross(u, e);
        let de_omega = rotation_rate(u, du, e0, de0, state.sin_cos);
        let de = [0, 1, 2].map(|j| de_omega[j] + spin[j] * state.arm_rate);
        // d atan2(−e_x, e_y) = (e_x de_y − e_y de_x)/(e_x² + e_y²).
        let n = e[0] * e[0] + e[1] * e[1];
        let rate = |d: V3| (e[0] * d[1] - e[1] * d[0]) / n;
        (heading(e), rate(de), rate(spin) * state.rack_rate)
    }
}

/// The ball joint's rate W′ = ∂W/∂Ω (it turns about O's x axis) and the steering axis' rate
/// u′ = (q′ − u (u·q′))/|q| for q = F − W, q′ = −W′ (`inverse` = 1/|q|).
fn axis_rates(pose: &CornerPose, u: V3, inverse: f64) -> (V3, V3) {
    let w = pose.ball_joint;
    let dw = [0.0, -w[2], w[1]];
    let uq = -dot(u, dw);
    (
        dw,
        [
            (-dw[0] - u[0] * uq) * inverse,
            (-dw[1] - u[1] * uq) * inverse,
            (-dw[2] - u[2] * uq) * inverse,
        ],
    )
}

/// ∂/∂Ω of R(u, δ) v at fixed δ (`sin_cos`), for u and v with rates `du`, `dv`: from
/// R v = v cos δ + (1 − cos δ)(u·v) u + sin δ u × v.
fn rotation_rate(u: V3, du: V3, v: V3, dv: V3, (s, c): (f64, f64)) -> V3 {
    let h = dot(u, v);
    let dh = dot(du, v) + dot(u, dv);
    let x1 = cross(du, v);
    let x2 = cross(u, dv);
    let k = 1.0 - c;
    [
        dv[0] * c + k * (dh * u[0] + h * du[0]) + s * (x1[0] + x2[0]),
        dv[1] * c + k * (dh * u[1] + h * du[1]) + s * (x1[1] + x2[1]),
        dv[2] * c + k * (dh * u[2] + h * du[2]) + s * (x1[2] + x2[2]),
    ]
}

/// The wheel's heading against the body from its spin axis e (corner frame): the angle of the wheel
/// plane's line on the ground to x, atan(−e_x/e_y), positive with the wheel's front turned
/// outboard (ISO 8855's steer angle for the left wheel; the mirror image for the right). The
/// heading stays within ±90° (e_y > 0; `TieRod::new` refuses a linkage that turns a wheel further).
pub fn heading(spin: V3) -> f64 {
    (-spin[0] / spin[1]).atan()
}

/// The rotation δ about the steering axis that gives the wheel of `pose` the heading `target`
/// (Newton's method; the heading is monotonic in δ within ±80°).
fn rotation_for_heading(pose: &CornerPose, target: f64) -> f64 {
    let at = |d: f64| heading(CornerPose::rotate(pose.axis(), pose.spin_axis, d.sin_cos()));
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::default_vehicle;

    /// ∂δ/∂s, ∂δ/∂Ω and the heading's rates equal central differences of the closed-form solution.
    #[test]
    fn the_rates_are_the_derivatives_of_the_solution() {
        let p = default_vehicle();
        let g = p.front[0].geometry;
        let linkage = g.linkage();
        let rest = linkage.pose(&g.at(0.0));
        let rod = TieRod::new(&p.front[0].tie_rod, &rest, 0.002).unwrap_or_else(|e| panic!("{e}"));
        let at = |omega: f64, rack: f64| {
            let k = g.at(omega);
            let pose = linkage.pose(&k);
            let state = rod.solve(&pose, &k, rack);
            (state, rod.heading_rates(&pose, &k, &state))
        };
        let angle = |s: &TieRodState| s.sin_cos.0.atan2(s.sin_cos.1);
        for (omega, rack) in [(0.0, 0.0), (0.15, 0.03), (-0.2, -0.05)] {
            let (state, (_, h_arm, h_rack)) = at(omega, rack);
            assert!(state.reached);
            let e = 1e-6;
            let d_rack =
                (angle(&at(omega, rack + e).0) - angle(&at(omega, rack - e).0)) / (2.0 * e);
            let d_arm = (angle(&at(omega + e, rack).0) - angle(&at(omega - e, rack).0)) / (2.0 * e);
            assert!(
                (state.rack_rate - d_rack).abs() < 1e-6 * d_rack.abs(),
                "{} vs {d_rack}",
                state.rack_rate
            );
            assert!(
                (state.arm_rate - d_arm).abs() < 1e-7,
                "{} vs {d_arm}",
                state.arm_rate
            );
            let heading = |o: f64, r: f64| at(o, r).1.0;
            let fd_rack = (heading(omega, rack + e) - heading(omega, rack - e)) / (2.0 * e);
            let fd_arm = (heading(omega + e, rack) - heading(omega - e, rack)) / (2.0 * e);
            assert!(
                (h_rack - fd_rack).abs() < 1e-6 * fd_rack.abs(),
                "{h_rack} vs {fd_rack}"
            );
            assert!((h_arm - fd_arm).abs() < 1e-7, "{h_arm} vs {fd_arm}");
        }
    }

    /// The tension that holds a moment M about the axis does the same virtual work on the rack:
    /// t n·e_y ds = −M dδ, so lever · ∂δ/∂s = n_y.
    #[test]
    fn the_tie_rod_lever_and_the_rack_rate_agree_by_virtual_work() {
        let p = default_vehicle();
        let g = p.front[0].geometry;
        let linkage = g.linkage();
        let rest = linkage.pose(&g.at(0.0));
        let rod = TieRod::new(&p.front[0].tie_rod, &rest, 0.0).unwrap_or_else(|e| panic!("{e}"));
        for (omega, rack) in [(0.0, 0.0), (0.1, -0.04), (-0.1, 0.06)] {
            let k = g.at(omega);
            let s = rod.solve(&linkage.pose(&k), &k, rack);
            assert!((s.lever * s.rack_rate - s.direction[1]).abs() < 1e-12);
        }
    }
}
