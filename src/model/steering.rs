//! Steering system (docs/model.md §3): steering-wheel angle → rack → left/right road-wheel angles with an
//! Ackermann percentage, and the torque-controlled column used by the release test.
//!
//! With mean road-wheel angle δ = θ_sw / i_s and k = P·w/2 (P the Ackermann fraction, w the track,
//! l the wheelbase): tan δ_L = l tan δ/(l − k tan δ), tan δ_R = l tan δ/(l + k tan δ). Then
//! cot δ_R − cot δ_L = 2k/l = P w/l, so P = 1 is exact Ackermann (cot δ_o − cot δ_i = w/l) and P = 0
//! parallel steer.

use serde::{Deserialize, Serialize};

/// Speed scale of the Coulomb-friction smoothing tanh(ω/ω_s), rad/s: small against steering rates of
/// interest, large enough to keep the column equation smooth for a fixed-step integrator.
pub const FRICTION_SPEED: f64 = 0.02;

/// Steering parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Steering {
    /// Overall ratio i_s (steering-wheel angle / mean road-wheel angle).
    pub ratio: f64,
    /// Ackermann fraction P (1 = 100 %).
    pub ackermann: f64,
    /// Front track w, m.
    pub track: f64,
    /// Wheelbase l, m.
    pub wheelbase: f64,
    /// Inertia at the steering wheel (wheel, column, rack and road wheels reflected), kg m².
    pub inertia: f64,
    /// Viscous damping at the steering wheel, N m s/rad.
    pub damping: f64,
    /// Coulomb friction at the steering wheel, N m (smoothed by tanh over `friction_speed`).
    pub friction: f64,
    /// Speed scale of the friction smoothing, rad/s.
    pub friction_speed: f64,
}

impl Steering {
    /// Road-wheel angles (left, right) and their derivatives with respect to θ_sw.
    pub fn wheel_angles(&self, theta_sw: f64) -> ([f64; 2], [f64; 2]) {
        let d = theta_sw / self.ratio;
        let t = d.tan();
        let dt = 1.0 / (d.cos().powi(2) * self.ratio);
        let (l, k) = (self.wheelbase, 0.5 * self.ackermann * self.track);
        let side = |sign: f64| {
            let den = l - sign * k * t;
            let tan_w = l * t / den;
            // d tan_w / d t = l² / den²; d δ_w = d tan_w / (1 + tan_w²).
            let rate = l * l / (den * den) * dt / (1.0 + tan_w * tan_w);
            (tan_w.atan(), rate)
        };
        let (left, dl) = side(1.0);
        let (right, dr) = side(-1.0);
        ([left, right], [dl, dr])
    }

    /// Column acceleration in torque control: driver torque plus the kingpin moments reflected to the
    /// wheel, less damping and smoothed Coulomb friction.
    pub fn acceleration(&self, driver_torque: f64, reflected_kingpin: f64, rate: f64) -> f64 {
        (driver_torque + reflected_kingpin
            - self.damping * rate
            - self.friction * (rate / self.friction_speed).tanh())
            / self.inertia
    }
}

#[cfg(test)]
mod tests {
    use super::Steering;

    fn logan(ackermann: f64) -> Steering {
        Steering {
            ratio: 17.0,
            ackermann,
            track: 1.466,
            wheelbase: 2.63,
            inertia: 0.05,
            damping: 0.1,
            friction: 1.0,
            friction_speed: 0.01,
        }
    }

    #[test]
    fn ackermann_percentage_sets_cot_difference() {
        for p in [0.0, 0.5, 1.0] {
            let s = logan(p);
            for sw in [0.5f64, -1.2, 3.0] {
                let ([l, r], [dl, dr]) = s.wheel_angles(sw);
                let diff = 1.0 / r.tan() - 1.0 / l.tan();
                assert!((diff - p * 1.466 / 2.63).abs() < 1e-12, "P = {p}, θ = {sw}");
                let e = 1e-6;
                let (a, b) = (s.wheel_angles(sw + e).0, s.wheel_angles(sw - e).0);
                assert!(
                    (dl - (a[0] - b[0]) / (2.0 * e)).abs() < 1e-8
                        && (dr - (a[1] - b[1]) / (2.0 * e)).abs() < 1e-8
                );
            }
        }
        // Left turn: the left wheel is inner and steers more.
        let ([l, r], _) = logan(1.0).wheel_angles(1.0);
        assert!(l > r && r > 0.0);
        assert_eq!(logan(1.0).wheel_angles(0.0).0, [0.0, 0.0]);
    }
}
