//! The front wheels' compliance steer and camber in the equations of motion (docs/model.md §3.4):
//! the joints are massless, so at every instant the wheels stand where the tyres' loads put them
//! through the axle's compliance matrix about the static equilibrium
//! ([`crate::model::wheel_compliance::WheelCompliance`]). The tyre's lateral force depends on the slip
//! the compliance steer changes, so the two front lateral forces and the wheels' compliance steer
//! and camber are solved together at each derivative call: Newton's method on
//! F_y,i = F_tyre,i(α_i + δ_c,i(F_y), γ_i + γ_c,i(F_y)), the Jacobian from the matrix and the
//! tyre's slope, to 1e-10 of the force. With every joint rigid there is no matrix and nothing to
//! solve.

use crate::model::statics::knuckle_force;
use crate::model::wheel_compliance::WheelCompliance;

/// Newton steps at most (two or three are needed: the loop's gain is a few per cent; one when the
/// tyres answer to their lagged slips).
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

/// The solved front wheels fl, fr.
pub struct Solved {
    /// Compliance steer (vehicle z, left positive), rad.
    pub steer: [f64; 2],
    /// Compliance camber (top outboard positive), rad.
    pub camber: [f64; 2],
    /// The tyres' lateral forces (ISO y) at the slip and inclination with the compliance, N.
    pub force: [f64; 2],
    /// The loads on the knuckles at that force, as [`WheelCompliance::response`] takes them.
    pub loads: [[f64; 4]; 2],
}

/// The front wheels' compliance steer and camber under their tyres' loads, and the lateral forces
/// that load them. `lateral(i, α, γ, F_z)` is the tyre's lateral force (ISO y) of wheel `i` and its
/// slope in α, linear in γ with the slope ±`camber_stiffness` (N/rad, the left wheel's positive);
/// `trail` the pneumatic trail, m; `lagged` when both tyres answer to their lagged slips, so that
/// their forces do not depend on the compliance steer. All NaN when the loop has no equilibrium.
pub fn solve(
    c: &WheelCompliance,
    wheels: &[Wheel; 2],
    trail: f64,
    camber_stiffness: [f64; 2],
    lagged: bool,
    lateral: impl Fn(usize, f64, f64, f64) -> (f64, f64),
) -> Solved {
    const SIDE: [f64; 2] = [1.0, -1.0];
    // The wheels' (steer, camber) for lateral forces `fy`: the tyre's whole force at the contact
    // point and its aligning moment −t_p F_y, in each corner frame (the right one mirrored).
    let loads = |fy: [f64; 2]| {
        [0, 1].map(|i| {
            let w = &wheels[i];
            let f = knuckle_force(w.heading, w.fx, SIDE[i] * fy[i], w.fz);
            [f[0], f[1], f[2], -trail * SIDE[i] * fy[i]]
        })
    };
    let response = |fy: [f64; 2]| {
        let r = c.response(&loads(fy));
        [SIDE[0] * r[0].0, SIDE[1] * r[1].0, r[0].1, r[1].1]
    };
    // The response is linear in F_y: (steer fl, steer fr, camber fl, camber fr) = base + Σ_k
    // rate_k F_y,k, its rates the matrix's columns of corner k on the loads one newton of F_y,k
    // adds there (`knuckle_force` is linear; the aligning moment −t_p F_y).
    let base = response([0.0; 2]);
    let rate = [0, 1].map(|k| {
        let w = &wheels[k];
        let f = knuckle_force(w.heading, 0.0, SIDE[k], 0.0);
        let unit = [f[0], f[1], f[2], -trail * SIDE[k]];
        let [steer_fl, steer_fr, camber_fl, camber_fr] = c.response_rates(k, &unit);
        [SIDE[0] * steer_fl, SIDE[1] * steer_fr, camber_fl, camber_fr]
    });
    let at = |fy: [f64; 2]| [0, 1, 2, 3].map(|m| base[m] + rate[0][m] * fy[0] + rate[1][m] * fy[1]);
    // Newton's method on r(F_y) = F_tyre(α + δ_c(F_y), γ + γ_c(F_y)) − F_y from F_y = 0, with the
    // Jacobian I − ∂F_tyre/∂F_y from the tyre's slope at each iterate (its camber thrust is linear;
    // the right wheel's acts the other way). The F_y after the last step is the solution.
    let mut fy = [0.0; 2];
    let mut last = [f64::INFINITY; 2];
    let unsolved = Solved {
        steer: [f64::NAN; 2],
        camber: [f64::NAN; 2],
        force: [f64::NAN; 2],
        loads: [[f64::NAN; 4]; 2],
    };
    for _ in 0..MAX_ITERATIONS {
        let d = at(fy);
        let tyre = [0, 1].map(|i| {
            let w = &wheels[i];
            lateral(i, w.alpha + d[i], w.gamma + d[2 + i], w.fz)
        });
        let mut j = [[0.0; 2]; 2];
        for (i, row) in j.iter_mut().enumerate() {
            for (k, v) in row.iter_mut().enumerate() {
                let slope = tyre[i].1 * rate[k][i] + SIDE[i] * camber_stiffness[i] * rate[k][2 + i];
                *v = f64::from(u8::from(i == k)) - slope;
            }
        }
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        // A loop gain of one or more (bushings so soft that the steer they allow takes more force
        // than the tyre gives): no equilibrium; NaN, which the divergence check reports.
        if !(det.is_finite() && det > 1e-3) {
            return unsolved;
        }
        let r = [tyre[0].0 - fy[0], tyre[1].0 - fy[1]];
        let step = [
            (j[1][1] * r[0] - j[0][1] * r[1]) / det,
            (j[0][0] * r[1] - j[1][0] * r[0]) / det,
        ];
        fy = [fy[0] + step[0], fy[1] + step[1]];
        // Solved when the step, or the one Newton's quadratic convergence predicts next
        // (|s_k|³/|s_k−1|², once the steps shrink), is below the tolerance: that saves the
        // iteration that would only confirm it.
        let solved = (0..2).all(|i| {
            let (s, bound) = (step[i].abs(), TOLERANCE * (1.0 + fy[i].abs()));
            s <= bound
                || (last[i].is_finite()
                    && s <= 0.5 * last[i]
                    && s * s * s <= bound * last[i] * last[i])
        });
        last = step.map(f64::abs);
        // Tyres that answer to their lagged slips make the residual linear in F_y (the camber
        // thrust is): the first Newton step is then the solution. (A zero slope alone does not say
        // so: a saturated tyre may leave saturation as the compliance steers it.)
        if solved || lagged {
            let d = at(fy);
            return Solved {
                steer: [d[0], d[1]],
                camber: [d[2], d[3]],
                force: fy,
                loads: loads(fy),
            };
        }
    }
    unsolved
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
