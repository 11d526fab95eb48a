//! Tyre forces (docs/model.md §5): the vertical load from the deflection, smoothed at lift-off; the
//! lateral force from the Magic Formula (Bakker & Pacejka 1989, seed ref 5) by default, or linear in
//! slip with load-sensitive cornering stiffness up to half the friction limit and saturating at it.
//! Both have the same small-slip stiffness and never exceed μ F_z.

use serde::{Deserialize, Serialize};

/// Width of the tyre's contact onset, m. Over this much deflection, centred on zero, the vertical
/// force fades from the linear spring–damper to zero, as a real tyre's contact patch shrinks
/// progressively; the force is then a smooth (C⁵) function of the state, and lift-off is not a kink
/// that would cost the integrator its order (docs/model.md §8). Beyond ε/2 of deflection the law is
/// the linear one exactly.
pub const CONTACT_WIDTH: f64 = 4e-3;

/// The smooth step 0 → 1 over u ∈ [0, 1] with its first four derivatives zero at both ends:
/// 126u⁵ − 420u⁶ + 540u⁷ − 315u⁸ + 70u⁹.
fn smooth_step(u: f64) -> f64 {
    if u <= 0.0 {
        0.0
    } else if u >= 1.0 {
        1.0
    } else {
        u.powi(5) * (126.0 + u * (-420.0 + u * (540.0 + u * (-315.0 + u * 70.0))))
    }
}

/// The smooth ramp whose slope is [`smooth_step`] centred on 0: 0 for u ≤ −½, u for u ≥ ½, and
/// ∫ of the step between (a polynomial, C⁵ at the joins).
fn smooth_ramp(u: f64) -> f64 {
    let v = u + 0.5;
    if v <= 0.0 {
        0.0
    } else if v >= 1.0 {
        u
    } else {
        v.powi(6) * (21.0 + v * (-60.0 + v * (67.5 + v * (-35.0 + v * 7.0))))
    }
}

/// Width of the no-pull limit on the damping, as a fraction of the spring force.
const PULL_WIDTH: f64 = 0.1;

/// Tyre vertical load, N, from the deflection δ (m, positive in compression) and its rate:
/// F = S φ(1 + c σ δ̇ / S) with the spring S = k ε r(δ/ε), r the smooth ramp, ε =
/// [`CONTACT_WIDTH`]; σ = the smooth step at δ/ε + ½ (the damper acts only in contact); and
/// φ(y) = w r(y/w), w = 0.1 (the damper never pulls the tyre onto the road). It is k δ + c δ̇ exactly
/// in contact (δ ≥ ε/2, the damper pulling less than 95 % of the spring), zero in the air (δ ≤ −ε/2).
pub fn vertical_load(stiffness: f64, damping: f64, deflection: f64, rate: f64) -> f64 {
    let e = CONTACT_WIDTH;
    let spring = stiffness * e * smooth_ramp(deflection / e);
    if spring <= 0.0 {
        return 0.0;
    }
    let contact = smooth_step(deflection / e + 0.5);
    let y = 1.0 + damping * contact * rate / spring;
    spring * PULL_WIDTH * smooth_ramp(y / PULL_WIDTH)
}

/// The deflection at which the tyre carries `load` (> 0) at rest: the inverse of [`vertical_load`]
/// (load/k whenever that is past the onset, as at every static load of a car).
pub fn static_deflection(stiffness: f64, load: f64) -> f64 {
    let e = CONTACT_WIDTH;
    let linear = load / stiffness;
    if linear >= 0.5 * e {
        return linear;
    }
    // Within the onset the ramp is monotonic: bisect it.
    let (mut lo, mut hi) = (-0.5 * e, 0.5 * e);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if stiffness * e * smooth_ramp(mid / e) < load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// How much of a force that needs the tyre on the road (camber thrust) acts at load `fz`: 1 from
/// the load of the contact onset's width (k ε) up, fading smoothly to 0 in the air.
pub fn in_contact(stiffness: f64, fz: f64) -> f64 {
    smooth_step(fz / (stiffness * CONTACT_WIDTH))
}

/// Which lateral-force law.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum TyreModel {
    /// F_y = D sat(C_α(F_z) α / D), D = μ F_z: linear up to D/2, then [`saturate`] to D.
    Linear,
    /// F_y = D sin(C atan(Bα − E(Bα − atan Bα))), D = μ F_z, B C D = C_α(F_z).
    #[default]
    MagicFormula,
}

/// The friction limit of the linear tyre: s for |s| ≤ ½, 1 for |s| ≥ 3/2 (sign kept), and between
/// them ½ + h(|s| − ½) with h(t) = t − t³ + t⁴/2, the quartic that joins both with matching value,
/// slope and curvature (h′ = (1 − t)²(1 + 2t) ≥ 0: monotonic).
pub fn saturate(s: f64) -> f64 {
    let a = s.abs();
    let v = if a <= 0.5 {
        a
    } else if a >= 1.5 {
        1.0
    } else {
        let t = a - 0.5;
        0.5 + t * (1.0 + t * t * (-1.0 + 0.5 * t))
    };
    v.copysign(s)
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
    /// Lateral relaxation length σ, m: the slip the force answers to lags the wheel's slip α by
    /// dα′/dt = (u/σ)(α − α′), the carcass's first-order lag over distance rolled (Pacejka, Tyre
    /// and Vehicle Dynamics, 2nd ed. 2006, ch. 7). 0: the force follows the slip at once.
    pub relaxation_length: f64,
}

impl TyreLateral {
    /// Cornering stiffness at load `fz`, N/rad (never negative).
    pub fn stiffness(&self, fz: f64) -> f64 {
        let r = fz.max(0.0) / self.nominal_load;
        (self.cornering_stiffness * r * (1.0 + self.load_sensitivity * (1.0 - r))).max(0.0)
    }

    /// Lateral force at slip angle `alpha` (rad, force positive for positive slip) and load `fz`.
    pub fn force(&self, model: TyreModel, alpha: f64, fz: f64) -> f64 {
        self.evaluate(model, alpha, fz, false).0
    }

    /// The lateral force and its slope ∂F_y/∂α at `alpha` and `fz`, N and N/rad: the slope in
    /// closed form, for the Newton solve of the compliance steer (docs/model.md §3.4).
    pub fn force_and_slope(&self, model: TyreModel, alpha: f64, fz: f64) -> (f64, f64) {
        self.evaluate(model, alpha, fz, true)
    }

    /// The force, and its slope when `slope` (else 0): a tyre that answers to its lagged slip
    /// needs no slope, and the Magic Formula's then takes a sine, not a sine and a cosine.
    #[inline(always)]
    fn evaluate(&self, model: TyreModel, alpha: f64, fz: f64, slope: bool) -> (f64, f64) {
        if fz <= 0.0 {
            return (0.0, 0.0);
        }
        let c_alpha = self.stiffness(fz);
        let d = self.friction * fz;
        match model {
            TyreModel::Linear => {
                let s = c_alpha * alpha / d;
                let rate = if slope {
                    c_alpha * saturate_slope(s)
                } else {
                    0.0
                };
                (d * saturate(s), rate)
            }
            TyreModel::MagicFormula => {
                // F = D sin(C φ), φ = atan u, u = x − E(x − atan x), x = Bα:
                // ∂F/∂α = D C cos(C φ) B (1 − E + E/(1 + x²)) / (1 + u²).
                let (c, e) = (self.shape, self.curvature);
                let b = c_alpha / (c * d);
                let x = b * alpha;
                let u = x - e * (x - libm::atan(x));
                if !slope {
                    return (d * libm::sin(c * libm::atan(u)), 0.0);
                }
                let (sin, cos) = libm::sincos(c * libm::atan(u));
                let du = b * (1.0 - e + e / (1.0 + x * x));
                (d * sin, d * c * cos * du / (1.0 + u * u))
            }
        }
    }
}

/// d[`saturate`]/ds: 1 to ½, h′(|s| − ½) = (1 − t)²(1 + 2t) to 3/2, then 0.
fn saturate_slope(s: f64) -> f64 {
    let a = s.abs();
    if a <= 0.5 {
        1.0
    } else if a >= 1.5 {
        0.0
    } else {
        let t = a - 0.5;
        (1.0 - t) * (1.0 - t) * (1.0 + 2.0 * t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form slope against a central difference of the force, for both laws, through the
    /// linear range, the knee and past the peak.
    #[test]
    fn the_slope_is_the_derivative_of_the_force() {
        let t = TyreLateral {
            cornering_stiffness: 45_000.0,
            nominal_load: 3700.0,
            load_sensitivity: 0.4,
            friction: 0.9,
            shape: 1.3,
            curvature: -0.5,
            camber_stiffness: 0.0,
            relaxation_length: 0.0,
        };
        for model in [TyreModel::Linear, TyreModel::MagicFormula] {
            for fz in [1500.0, 3700.0, 5200.0] {
                for alpha in [-0.2, -0.05, -0.03, -0.01, 0.0, 0.004, 0.02, 0.06, 0.3] {
                    let (_, slope) = t.force_and_slope(model, alpha, fz);
                    let h = 1e-6;
                    let numeric =
                        (t.force(model, alpha + h, fz) - t.force(model, alpha - h, fz)) / (2.0 * h);
                    assert!(
                        (slope - numeric).abs() <= 1e-6 * t.stiffness(fz),
                        "{model:?}, {fz} N, {alpha} rad: {slope} against {numeric}"
                    );
                }
            }
            assert_eq!(t.force_and_slope(model, 0.1, 0.0), (0.0, 0.0));
        }
    }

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
            relaxation_length: 0.0,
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
    fn the_linear_tyre_is_linear_to_half_the_limit_and_saturates_at_it() {
        let t = TyreLateral {
            cornering_stiffness: 45_000.0,
            nominal_load: 3700.0,
            load_sensitivity: 0.0,
            friction: 0.9,
            shape: 1.3,
            curvature: -0.5,
            camber_stiffness: 0.0,
            relaxation_length: 0.0,
        };
        let d = 0.9 * 3700.0;
        // Exactly linear while |C α| ≤ D/2.
        let alpha = 0.5 * d / 45_000.0;
        assert_eq!(t.force(TyreModel::Linear, alpha, 3700.0), 45_000.0 * alpha);
        assert_eq!(
            t.force(TyreModel::Linear, -alpha, 3700.0),
            -45_000.0 * alpha
        );
        // A 30° slip (the 29 kN) gives μ F_z, and the force never falls with slip.
        assert_eq!(t.force(TyreModel::Linear, 0.52, 3700.0), d);
        let mut last = 0.0;
        for i in 0..=300 {
            let f = t.force(TyreModel::Linear, f64::from(i) * 1e-3, 3700.0);
            assert!(f >= last && f <= d, "{i}");
            last = f;
        }
        // Value, slope and curvature continuous at both joins.
        for x in [0.5, 1.5] {
            let h = 1e-5;
            let (l, m, r) = (saturate(x - h), saturate(x), saturate(x + h));
            assert!((r - l).abs() < 2.1 * h);
            assert!(((r - m) - (m - l)).abs() < 1e-9, "{x}");
        }
    }

    #[test]
    fn the_vertical_law_is_the_spring_damper_in_contact_and_zero_in_the_air() {
        let (k, c) = (200_000.0, 100.0);
        for load in [50.0, 500.0, 3000.0, 8000.0] {
            let d = static_deflection(k, load);
            assert!(
                (vertical_load(k, c, d, 0.0) - load).abs() < 1e-9 * load,
                "{load}"
            );
        }
        // In contact it is the linear law to the last bit.
        let d = static_deflection(k, 3000.0);
        assert_eq!(d, 3000.0 / k);
        assert_eq!(vertical_load(k, c, d + 1e-3, 0.2), k * (d + 1e-3) + c * 0.2);
        // In the air: nothing, however fast the wheel comes down, and never a pull.
        assert_eq!(vertical_load(k, c, -2.1e-3, 1.0), 0.0);
        assert!(vertical_load(k, c, 0.005, -50.0) >= 0.0);
        assert!(vertical_load(k, c, 0.005, -50.0) < 1e-9);
        assert!(vertical_load(k, c, 0.0, 0.0) > 0.0);
        // The ramp and the step are smooth at their joins: value and slope continuous.
        for u in [-0.5, 0.5] {
            let h = 1e-7;
            assert!(
                (smooth_ramp(u + h) - smooth_ramp(u - h) - (smooth_step(u + 0.5) * 2.0 * h)).abs()
                    < 1e-12
            );
        }
        let slope = |f: fn(f64) -> f64, u: f64| (f(u + 1e-6) - f(u - 1e-6)) / 2e-6;
        assert!((slope(smooth_ramp, 0.5 - 1e-3) - 1.0).abs() < 1e-6);
        assert!(
            slope(smooth_step, 1e-3).abs() < 1e-6 && slope(smooth_step, 1.0 - 1e-3).abs() < 1e-6
        );
        assert_eq!(in_contact(k, 3000.0), 1.0);
        assert_eq!(in_contact(k, 0.0), 0.0);
    }
}
