//! The seed's linear 3-DOF yaw–roll handling model (Appendix 4, eqs 46–55), in ISO 8855 axes.
//!
//! States (SI, radians):
//!
//! | index | symbol | meaning |
//! |---|---|---|
//! | 0 | v | lateral velocity of the CG, m/s (sideslip β = atan(v/u)) |
//! | 1 | r | yaw rate, rad/s |
//! | 2 | φ | body roll angle, rad (positive: right side down, i.e. in a left turn) |
//! | 3 | p | roll rate, rad/s |
//!
//! Axle lateral forces, seed eq 46 split per axle (δ road-wheel angle, u forward speed):
//! F_yf = C_αf (δ − (v + a r)/u + C_βf p/u + C_δφf φ) − C_φf φ,
//! F_yr = C_αr (  − (v − b r)/u + C_βr p/u + C_δφr φ) − C_φr φ.
//! Equations of motion (the standard yaw–roll form, docs/model.md §4; the seed's eqs 46–48 give the
//! force and moment sums but omit the inertial coupling):
//! m (v̇ + u r) − m_s h ṗ = F_yf + F_yr,
//! I_z ṙ − I_xz ṗ = a F_yf − b F_yr,
//! (I_xs + m_s h²) ṗ − I_xz ṙ − m_s h (v̇ + u r) = (m_s g h − K_φ) φ − C_φ p + C_Tf F_yf + C_Tr F_yr,
//! where C_T·F_y is the tyre overturning moment of seed eq 49. The seed's eq 52 (k_φ = w (k_f + k_r)) is
//! dimensionally wrong; the roll stiffness used here is the physical one, ½ t² k per axle for wheel
//! rate k per wheel, plus the anti-roll bars; roll damping likewise ½ t² c per axle.

use crate::model::ParameterError;
use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Standard gravity, m/s² (ISO 80000-3).
pub const G: f64 = 9.80665;

/// Parameters of the linear model (SI units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearParams {
    /// Total mass m, kg.
    pub mass: f64,
    /// Sprung mass m_s, kg.
    pub sprung_mass: f64,
    /// Wheelbase L = a + b, m.
    pub wheelbase: f64,
    /// CG to front axle a, m.
    pub cg_to_front: f64,
    /// Sprung CG height above the roll axis h, m.
    pub roll_arm: f64,
    /// Yaw inertia I_z, kg m².
    pub yaw_inertia: f64,
    /// Sprung roll inertia about its CG I_xs, kg m².
    pub roll_inertia: f64,
    /// Roll–yaw product of inertia I_xz, kg m².
    pub roll_yaw_product: f64,
    /// Front track, m.
    pub track_front: f64,
    /// Rear track, m.
    pub track_rear: f64,
    /// Front wheel rate per wheel, N/m.
    pub wheel_rate_front: f64,
    /// Rear wheel rate per wheel, N/m.
    pub wheel_rate_rear: f64,
    /// Front damping per wheel, N s/m.
    pub damping_front: f64,
    /// Rear damping per wheel, N s/m.
    pub damping_rear: f64,
    /// Front anti-roll bar, N m/rad.
    pub arb_front: f64,
    /// Rear anti-roll bar, N m/rad.
    pub arb_rear: f64,
    /// Front axle cornering stiffness C_αf, N/rad.
    pub cornering_front: f64,
    /// Rear axle cornering stiffness C_αr, N/rad.
    pub cornering_rear: f64,
    /// Front roll steer C_δφf, rad/rad.
    pub roll_steer_front: f64,
    /// Rear roll steer C_δφr, rad/rad.
    pub roll_steer_rear: f64,
    /// Front roll-rate slip coefficient C_βf, m.
    pub roll_rate_slip_front: f64,
    /// Rear roll-rate slip coefficient C_βr, m.
    pub roll_rate_slip_rear: f64,
    /// Front camber-thrust coefficient C_φf (axle force per rad of roll), N/rad.
    pub camber_thrust_front: f64,
    /// Rear camber-thrust coefficient C_φr, N/rad.
    pub camber_thrust_rear: f64,
    /// Front overturning coefficient C_Tf (M_x = C_T F_y, seed eq 49), m.
    pub overturning_front: f64,
    /// Rear overturning coefficient C_Tr, m.
    pub overturning_rear: f64,
}

impl LinearParams {
    /// CG to rear axle b, m.
    pub fn cg_to_rear(&self) -> f64 {
        self.wheelbase - self.cg_to_front
    }

    /// Total roll stiffness K_φ = ½ t_f² k_f + ½ t_r² k_r + bars, N m/rad.
    pub fn roll_stiffness(&self) -> f64 {
        0.5 * self.track_front.powi(2) * self.wheel_rate_front
            + 0.5 * self.track_rear.powi(2) * self.wheel_rate_rear
            + self.arb_front
            + self.arb_rear
    }

    /// Total roll damping C_φ = ½ t_f² c_f + ½ t_r² c_r, N m s/rad.
    pub fn roll_damping(&self) -> f64 {
        0.5 * self.track_front.powi(2) * self.damping_front
            + 0.5 * self.track_rear.powi(2) * self.damping_rear
    }

    /// Understeer gradient K = m b/(L C_f) − m a/(L C_r), rad/(m/s²) (road-wheel angle; no roll
    /// steer or camber terms).
    pub fn understeer_gradient(&self) -> f64 {
        let l = self.wheelbase;
        self.mass * self.cg_to_rear() / (l * self.cornering_front)
            - self.mass * self.cg_to_front / (l * self.cornering_rear)
    }

    /// Steady-state roll gradient m_s h/(K_φ − m_s g h), rad/(m/s²).
    pub fn roll_gradient(&self) -> f64 {
        let msh = self.sprung_mass * self.roll_arm;
        msh / (self.roll_stiffness() - msh * G)
    }

    /// Natural frequency (rad/s) and damping ratio of the 2-DOF bicycle model at speed `u`, in closed
    /// form (docs/model.md §4): ω_n² = C_f C_r L²/(m I_z u²) + (b C_r − a C_f)/I_z,
    /// 2 ζ ω_n = (C_f + C_r)/(m u) + (a² C_f + b² C_r)/(I_z u). The oracle for the yaw modes.
    pub fn bicycle_modes(&self, u: f64) -> (f64, f64) {
        let (m, iz, a, b) = (
            self.mass,
            self.yaw_inertia,
            self.cg_to_front,
            self.cg_to_rear(),
        );
        let (cf, cr) = (self.cornering_front, self.cornering_rear);
        let wn =
            (cf * cr * self.wheelbase.powi(2) / (m * iz * u * u) + (b * cr - a * cf) / iz).sqrt();
        let two_zeta_wn = (cf + cr) / (m * u) + (a * a * cf + b * b * cr) / (iz * u);
        (wn, two_zeta_wn / (2.0 * wn))
    }

    /// Physical consistency: every problem names the parameter.
    pub fn check(&self) -> Result<(), ParameterError> {
        self.consistency().map_err(ParameterError)
    }

    fn consistency(&self) -> Result<(), String> {
        if self.cg_to_front >= self.wheelbase {
            return Err(format!(
                "vehicle.cg_to_front_axle ({} m) must be shorter than vehicle.wheelbase ({} m)",
                self.cg_to_front, self.wheelbase
            ));
        }
        if self.sprung_mass > self.mass {
            return Err(format!(
                "vehicle.sprung_mass ({} kg) exceeds vehicle.mass ({} kg)",
                self.sprung_mass, self.mass
            ));
        }
        if self.roll_stiffness() <= self.sprung_mass * G * self.roll_arm {
            return Err(format!(
                "roll stiffness {:.0} N m/rad does not exceed m_s g h = {:.0} N m/rad: the body would fall over",
                self.roll_stiffness(),
                self.sprung_mass * G * self.roll_arm
            ));
        }
        Ok(())
    }
}

/// ẋ = A x + B δ at forward speed u.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSystem {
    /// State matrix.
    pub a: Matrix4<f64>,
    /// Input (road-wheel angle) column.
    pub b: Vector4<f64>,
}

/// Axle lateral forces (F_yf, F_yr) per seed eq 46.
pub fn axle_forces(p: &LinearParams, u: f64, x: &Vector4<f64>, delta: f64) -> (f64, f64) {
    let (v, r, phi, roll_rate) = (x[0], x[1], x[2], x[3]);
    let a = p.cg_to_front;
    let b = p.cg_to_rear();
    let fyf = p.cornering_front
        * (delta - (v + a * r) / u
            + p.roll_rate_slip_front * roll_rate / u
            + p.roll_steer_front * phi)
        - p.camber_thrust_front * phi;
    let fyr = p.cornering_rear
        * (-(v - b * r) / u + p.roll_rate_slip_rear * roll_rate / u + p.roll_steer_rear * phi)
        - p.camber_thrust_rear * phi;
    (fyf, fyr)
}

/// The state-space form at speed `u` (> 0); `None` if the mass matrix is singular.
pub fn system(p: &LinearParams, u: f64) -> Option<LinearSystem> {
    let msh = p.sprung_mass * p.roll_arm;
    let mass = Matrix3::new(
        p.mass,
        0.0,
        -msh,
        0.0,
        p.yaw_inertia,
        -p.roll_yaw_product,
        -msh,
        -p.roll_yaw_product,
        p.roll_inertia + msh * p.roll_arm,
    );
    let inv = mass.try_inverse()?;
    // Generalised forces are linear in (x, δ): build their columns by unit perturbation.
    let forces = |x: &Vector4<f64>, delta: f64| -> Vector3<f64> {
        let (fyf, fyr) = axle_forces(p, u, x, delta);
        Vector3::new(
            fyf + fyr - p.mass * u * x[1],
            p.cg_to_front * fyf - p.cg_to_rear() * fyr,
            msh * u * x[1] + (msh * G - p.roll_stiffness()) * x[2] - p.roll_damping() * x[3]
                + p.overturning_front * fyf
                + p.overturning_rear * fyr,
        )
    };
    let mut a = Matrix4::zeros();
    for j in 0..4 {
        let mut e = Vector4::zeros();
        e[j] = 1.0;
        let acc = inv * forces(&e, 0.0);
        a[(0, j)] = acc[0];
        a[(1, j)] = acc[1];
        a[(3, j)] = acc[2];
    }
    a[(2, 3)] = 1.0;
    let acc = inv * forces(&Vector4::zeros(), 1.0);
    let b = Vector4::new(acc[0], acc[1], 0.0, acc[2]);
    Some(LinearSystem { a, b })
}

impl LinearSystem {
    /// ẋ.
    pub fn derivative(&self, x: &Vector4<f64>, delta: f64) -> Vector4<f64> {
        self.a * x + self.b * delta
    }

    /// Steady state for a constant road-wheel angle: x = −A⁻¹ B δ.
    pub fn steady_state(&self, delta: f64) -> Option<Vector4<f64>> {
        self.a.try_inverse().map(|inv| -(inv * self.b) * delta)
    }
}

/// Lateral acceleration of the CG a_y = v̇ + u r, m/s².
pub fn lateral_acceleration(sys: &LinearSystem, u: f64, x: &Vector4<f64>, delta: f64) -> f64 {
    sys.derivative(x, delta)[0] + u * x[1]
}
