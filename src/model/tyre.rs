//! Tyre forces (docs/model.md §5): the vertical load from the deflection, smoothed at lift-off; the
//! lateral force linear in slip with load-sensitive cornering stiffness by default, or the Magic
//! Formula (Bakker & Pacejka 1989, seed ref 5) with the same small-slip stiffness.

use serde::{Deserialize, Serialize};

/// Width of the tyre's contact onset, m. Over about this much deflection the vertical force fades
/// from the linear spring–damper to zero, as a real tyre's contact patch shrinks progressively; the
/// force is then a smooth function of the state, and lift-off is not a kink that would cost the
/// integrator its order (docs/model.md §8). At a static deflection of 15 mm the law differs from the
/// linear one by e^−15 ≈ 3e-7.
pub const CONTACT_WIDTH: f64 = 1e-3;

/// softplus of width `w`: w ln(1 + e^(x/w)), smooth, → max(x, 0) away from 0.
fn softplus(x: f64, w: f64) -> f64 {
    let r = x / w;
    if r > SATURATED {
        // ln(1 + e^−r) < 1e-16 r: x to the last bit.
        return x;
    }
    w * (r.max(0.0) + (-r.abs()).exp().ln_1p())
}

/// Beyond this many widths a softplus or logistic equals its limit in f64.
const SATURATED: f64 = 37.0;

/// The logistic 1/(1 + e^−r), the softplus's slope.
fn logistic(r: f64) -> f64 {
    if r > SATURATED {
        1.0
    } else {
        1.0 / (1.0 + (-r).exp())
    }
}

/// The inverse of [`softplus`] for y > 0: w ln(e^(y/w) − 1).
fn softplus_inverse(y: f64, w: f64) -> f64 {
    y + w * (-(-y / w).exp()).ln_1p()
}

/// Width of the no-pull limit on the damping, as a fraction of the spring force.
const PULL_WIDTH: f64 = 0.05;

/// Tyre vertical load, N, from the deflection δ (m, positive in compression) and its rate:
/// F = S φ(1 + c σ(δ/ε) δ̇ / S) / φ(1) with the spring S = k s(δ), s the softplus of width
/// ε = [`CONTACT_WIDTH`], σ its slope (the damper acts only in contact) and φ the softplus of width
/// 0.05 (the damper never pulls the tyre onto the road). It is the linear spring–damper k δ + c δ̇
/// in contact, zero in the air, S at rest, and smooth everywhere.
pub fn vertical_load(stiffness: f64, damping: f64, deflection: f64, rate: f64) -> f64 {
    let e = CONTACT_WIDTH;
    let spring = stiffness * softplus(deflection, e);
    if spring <= 0.0 {
        // Far in the air (δ < −0.7 m): the limit of the law.
        return 0.0;
    }
    let contact = logistic(deflection / e);
    spring * softplus(1.0 + damping * contact * rate / spring, PULL_WIDTH)
        / softplus(1.0, PULL_WIDTH)
}

/// The deflection at which the tyre carries `load` (> 0) at rest: the inverse of [`vertical_load`].
pub fn static_deflection(stiffness: f64, load: f64) -> f64 {
    softplus_inverse(load / stiffness, CONTACT_WIDTH)
}

/// How much of a force that needs the tyre on the road (camber thrust) acts at load `fz`: 1 in
/// contact, fading smoothly to 0 in the air.
pub fn in_contact(stiffness: f64, fz: f64) -> f64 {
    // Over the load of a quarter of the contact onset's width.
    let r = fz / (0.25 * stiffness * CONTACT_WIDTH);
    if r > SATURATED { 1.0 } else { -(-r).exp_m1() }
}

/// Which lateral-force law.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum TyreModel {
    /// F_y = C_α(F_z) α.
    #[default]
    Linear,
    /// F_y = D sin(C atan(Bα − E(Bα − atan Bα))), D = μ F_z, B C D = C_α(F_z).
    MagicFormula,
}

/// Lateral tyre parameters of one tyre.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TyreLateral {
    /// Cornering stiffness at the nominal load, N/rad.
    pub cornering_stiffness: f64,
    /// Nominal (static) load F_z0, N.
    pub nominal_load: f64,
    /// Load sensitivity ε: C_α = C_α0 (F_z/F_z0)(1 + ε (1 − F_z/F_z0)); 0 is load-proportional.
    pub load_sensitivity: f64,
    /// Friction coefficient μ (Magic Formula peak D = μ F_z).
    pub friction: f64,
    /// Magic Formula shape factor C.
    pub shape: f64,
    /// Magic Formula curvature factor E.
    pub curvature: f64,
    /// Camber stiffness, N/rad (force toward the side the wheel top leans to).
    pub camber_stiffness: f64,
}

impl TyreLateral {
    /// Cornering stiffness at load `fz`, N/rad (never negative).
    pub fn stiffness(&self, fz: f64) -> f64 {
        let r = fz.max(0.0) / self.nominal_load;
        (self.cornering_stiffness * r * (1.0 + self.load_sensitivity * (1.0 - r))).max(0.0)
    }

    /// Lateral force at slip angle `alpha` (rad, force positive for positive slip) and load `fz`.
    pub fn force(&self, model: TyreModel, alpha: f64, fz: f64) -> f64 {
        if fz <= 0.0 {
            return 0.0;
        }
        let c_alpha = self.stiffness(fz);
        match model {
            TyreModel::Linear => c_alpha * alpha,
            TyreModel::MagicFormula => {
                let d = self.friction * fz;
                let b = c_alpha / (self.shape * d);
                let x = b * alpha;
                d * (self.shape * (x - self.curvature * (x - x.atan())).atan()).sin()
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magic_formula_matches_the_linear_tyre_at_small_slip() {
        let t = TyreLateral {
            cornering_stiffness: 45_000.0,
            nominal_load: 3700.0,
            load_sensitivity: 0.4,
            friction: 1.0,
            shape: 1.3,
            curvature: -0.5,
            camber_stiffness: 0.0,
        };
        for fz in [2500.0, 3700.0, 5000.0] {
            for alpha in [1e-4, 5e-4, 2e-3] {
                let lin = t.force(TyreModel::Linear, alpha, fz);
                let mf = t.force(TyreModel::MagicFormula, alpha, fz);
                assert!(
                    (mf / lin - 1.0).abs() < 0.01,
                    "{fz} N, {alpha} rad: {mf} vs {lin}"
                );
            }
            // Saturates at μ F_z.
            assert!(t.force(TyreModel::MagicFormula, 0.3, fz) <= fz * 1.0 + 1e-9);
        }
        assert_eq!(t.stiffness(3700.0), 45_000.0);
        assert!(
            t.stiffness(5000.0) < 45_000.0 * 5000.0 / 3700.0,
            "degressive with load"
        );
    }

    #[test]
    fn the_vertical_law_is_the_spring_damper_in_contact_and_zero_in_the_air() {
        let (k, c) = (200_000.0, 100.0);
        for load in [500.0, 3000.0, 8000.0] {
            let d = static_deflection(k, load);
            assert!(
                (vertical_load(k, c, d, 0.0) - load).abs() < 1e-9 * load,
                "{load}"
            );
            if load >= 3000.0 {
                // Far from the onset it is the linear law.
                assert!((d - load / k).abs() < 1e-9, "{d} vs {}", load / k);
                let f = vertical_load(k, c, d + 1e-3, 0.2);
                assert!((f - (load + k * 1e-3 + c * 0.2)).abs() < 1e-3, "{f}");
            }
        }
        // In the air: nothing, however fast the wheel comes down, and never a pull.
        assert!(vertical_load(k, c, -0.02, 1.0) < 1e-5);
        assert!(vertical_load(k, c, 0.005, -50.0) >= 0.0);
        // Smooth across the onset: the slope has no jump at 0.
        let slope = |d: f64| {
            (vertical_load(k, c, d + 1e-7, 0.0) - vertical_load(k, c, d - 1e-7, 0.0)) / 2e-7
        };
        assert!((slope(1e-6) - slope(-1e-6)).abs() < 1e-3 * k);
        assert!((in_contact(k, 3000.0) - 1.0).abs() < 1e-6 && in_contact(k, 0.0) == 0.0);
    }
}
