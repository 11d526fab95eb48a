//! The front wheels' compliance steer and camber in the equations of motion (docs/model.md §3.4):
//! the joints are massless, so at every instant the wheels stand where the tyres' loads put them
//! through the axle's compliance matrix about the static equilibrium
//! ([`crate::model::compliance::WheelCompliance`]). The tyre's lateral force depends on the slip
//! the compliance steer changes, so the two front lateral forces and the wheels' compliance steer
//! and camber are solved together at each derivative call: Newton's method on
//! F_y,i = F_tyre,i(α_i + δ_c,i(F_y), γ_i + γ_c,i(F_y)), the Jacobian from the matrix and the
//! tyre's slope, to 1e-10 of the force. With every joint rigid there is no matrix and nothing to
//! solve.

use crate::model::compliance::WheelCompliance;
use crate::model::statics::knuckle_force;

/// Newton steps at most (two or three are needed: the loop's gain is a few per cent).
const MAX_ITERATIONS: usize = 12;
/// The last Newton step at which the forces are taken as solved, relative: 1e-10 of the force,
/// ten thousand times below the integration's tolerance.
const TOLERANCE: f64 = 1e-10;

/// What the solve needs of one front wheel: its kinematic slip and inclination, its loads, and
/// its heading in the corner frame as (sin, cos).
pub struct Wheel {
    /// Slip angle without the compliance steer, rad.
    pub alpha: f64,
    /// Inclination to the road without the compliance camber, rad.
    pub gamma: f64,
    /// Longitudinal force (wheel axes), N.
    pub fx: f64,
    /// Vertical load, N.
    pub fz: f64,
    /// The wheel's heading in its corner frame, (sin, cos).
    pub heading: (f64, f64),
}

/// The compliance steer (vehicle z, left positive) and the compliance camber (top outboard
/// positive) of the front wheels fl, fr under their tyres' loads, rad. `lateral(i, α, γ, F_z)` is
/// the tyre's lateral force (ISO y) of wheel `i`, linear in γ with the slope ±`camber_stiffness`
/// (N/rad, the left wheel's positive); `trail` the pneumatic trail, m.
pub fn solve(
    c: &WheelCompliance,
    wheels: &[Wheel; 2],
    trail: f64,
    camber_stiffness: [f64; 2],
    lateral: impl Fn(usize, f64, f64, f64) -> f64,
) -> ([f64; 2], [f64; 2]) {
    const SIDE: [f64; 2] = [1.0, -1.0];
    // The wheels' (steer, camber) for lateral forces `fy`: the tyre's whole force at the contact
    // point and its aligning moment −t_p F_y, in each corner frame (the right one mirrored).
    let response = |fy: [f64; 2]| {
        let loads = [0, 1].map(|i| {
            let w = &wheels[i];
            let f = knuckle_force(w.heading, w.fx, SIDE[i] * fy[i], w.fz);
            [f[0], f[1], f[2], -trail * SIDE[i] * fy[i]]
        });
        let r = c.response(&loads);
        [SIDE[0] * r[0].0, SIDE[1] * r[1].0, r[0].1, r[1].1]
    };
    // The response is linear in F_y: its value at zero and its rates, from three evaluations;
    // (steer fl, steer fr, camber fl, camber fr) = base + Σ_k rate_k F_y,k.
    let base = response([0.0; 2]);
    let rate = [[1.0, 0.0], [0.0, 1.0]].map(|e| {
        let r = response(e);
        [0, 1, 2, 3].map(|m| r[m] - base[m])
    });
    let at = |fy: [f64; 2]| [0, 1, 2, 3].map(|m| base[m] + rate[0][m] * fy[0] + rate[1][m] * fy[1]);
    let force = |fy: [f64; 2]| {
        let d = at(fy);
        [0, 1].map(|i| {
            let w = &wheels[i];
            lateral(i, w.alpha + d[i], w.gamma + d[2 + i], w.fz)
        })
    };
    let mut fy = [0, 1].map(|i| lateral(i, wheels[i].alpha, wheels[i].gamma, wheels[i].fz));
    // The tyre's slope in slip by a forward difference at the kinematic slip; in inclination its
    // camber stiffness (the camber thrust is linear; the right wheel's acts the other way).
    let h = 1e-7;
    let slope = [0, 1].map(|i| {
        let w = &wheels[i];
        (
            (lateral(i, w.alpha + h, w.gamma, w.fz) - fy[i]) / h,
            SIDE[i] * camber_stiffness[i],
        )
    });
    // J = I − ∂F_tyre/∂F_y.
    let mut j = [[0.0; 2]; 2];
    for (i, row) in j.iter_mut().enumerate() {
        for (k, v) in row.iter_mut().enumerate() {
            let d = slope[i].0 * rate[k][i] + slope[i].1 * rate[k][2 + i];
            *v = f64::from(u8::from(i == k)) - d;
        }
    }
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    // A loop gain of one or more (bushings so soft that the steer they allow takes more force
    // than the tyre gives): no equilibrium; NaN, which the divergence check reports.
    if !(det.is_finite() && det > 1e-3) {
        return ([f64::NAN; 2], [f64::NAN; 2]);
    }
    for _ in 0..MAX_ITERATIONS {
        let f = force(fy);
        let r = [f[0] - fy[0], f[1] - fy[1]];
        let step = [
            (j[1][1] * r[0] - j[0][1] * r[1]) / det,
            (j[0][0] * r[1] - j[1][0] * r[0]) / det,
        ];
        fy = [fy[0] + step[0], fy[1] + step[1]];
        if step
            .iter()
            .zip(&fy)
            .all(|(s, f)| s.abs() <= TOLERANCE * (1.0 + f.abs()))
        {
            break;
        }
    }
    let d = at(fy);
    ([d[0], d[1]], [d[2], d[3]])
}

#[cfg(test)]
mod tests {
    use crate::fmu::default_vehicle;
    use crate::model::logan;

    /// The front tyre's own cornering stiffness with the axle's compliance steer and camber in the
    /// loop is the preset's effective axle value: F = C_t (α + K F) + C_γ K_γ F, so
    /// C_eff = C_t / (1 − C_t K − C_γ K_γ).
    #[test]
    fn the_tyres_own_cornering_stiffness_with_the_compliance_is_the_effective_one() {
        let p = default_vehicle();
        let s = p.statics().unwrap_or_else(|e| panic!("{e:?}"));
        let c = s
            .compliance()
            .unwrap_or_else(|| panic!("the preset's joints are compliant"));
        let (k, k_gamma) = c.in_phase_gains(p.pneumatic_trail);
        let tyre = p.tyres[0].cornering_stiffness;
        let effective = tyre / (1.0 - tyre * k - p.tyres[0].camber_stiffness * k_gamma);
        let axle = logan::CORNERING_FRONT.value / 2.0;
        assert!(
            (effective / axle - 1.0).abs() < 1e-3,
            "tyre {tyre} N/rad gives {effective} N/rad with the compliance, the axle value is {axle}"
        );
    }
}
