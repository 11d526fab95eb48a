//! Tyre lateral force (docs/model.md §5): linear in slip with load-sensitive cornering stiffness by default,
//! or the Magic Formula (Bakker & Pacejka 1989, seed ref 5) with the same small-slip stiffness.

use serde::{Deserialize, Serialize};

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
}
