//! The seed's Macpherson quarter car (Appendix 1, eqs 30–32): sprung-mass heave z_s and arm rotation Ω,
//! built from the same corner rows as the full vehicle. Used for the energy and natural-frequency
//! checks of docs/model.md.

use nalgebra::{Matrix2, Vector2};

use crate::model::corner::Pose;
use crate::model::macpherson::{CornerDynamics, RowState};
use crate::model::vehicle::VehicleParams;

/// Standard gravity, m/s².
const G: f64 = 9.80665;

/// A quarter car: the corner plus its share of the sprung mass.
#[derive(Debug, Clone, Copy)]
pub struct QuarterCar {
    /// The corner (its `static_load` must be (m_s + m_u) g).
    pub corner: CornerDynamics,
    /// Quarter sprung mass, kg.
    pub sprung_mass: f64,
}

/// State [z_s, Ω, ż_s, Ω̇].
pub type QuarterState = [f64; 4];

impl QuarterCar {
    /// The front corner of `vehicle` with its share of the sprung mass; `damped = false` turns the strut
    /// and tyre damping off (for the energy check). The tyre carries its load only (no drive, no
    /// lateral force): the seed's vertical quarter car.
    pub fn front_of(
        vehicle: &VehicleParams,
        damped: bool,
    ) -> Result<QuarterCar, crate::model::ParameterError> {
        let load = vehicle.front_static_load();
        let mut corner = vehicle.front_corner(0, load)?;
        corner.static_force = [0.0, 0.0, load];
        corner.static_aligning = 0.0;
        if !damped {
            corner.strut_damping = 0.0;
            corner.tyre_damping = 0.0;
        }
        Ok(QuarterCar {
            corner,
            sprung_mass: load / G - vehicle.front[0].unsprung_mass,
        })
    }

    fn rest(&self) -> (f64, Pose) {
        (
            self.corner.free_length(),
            self.corner.corner.solve(0.0, 0.0),
        )
    }

    /// [ż_s, Ω̇, z̈_s, Ω̈] with the road at height `road` (rate `road_rate`).
    pub fn derivative(&self, x: &QuarterState, road: f64, road_rate: f64) -> QuarterState {
        let (free, rest) = self.rest();
        let k = self.corner.corner.solve(x[1], 0.0);
        let at = RowState {
            lambda_free: free,
            rest_contact: rest.contact[2],
            omega_rate: x[3],
            rack_rate: 0.0,
            body: (x[0], x[2]),
            road: (road, road_rate),
        };
        let rows = self.corner.rows(&k, &at);
        let mu = self.corner.unsprung_mass;
        let m = Matrix2::new(
            self.sprung_mass + mu,
            rows.coupling,
            rows.coupling,
            rows.arm_mass,
        );
        let q = Vector2::new(
            rows.body_force + rows.tyre_load - self.sprung_mass * G,
            rows.arm_force + k.arm_work([0.0, 0.0, rows.tyre_load], 0.0),
        );
        let a = m
            .lu()
            .solve(&q)
            .unwrap_or_else(|| Vector2::repeat(f64::NAN));
        [x[2], x[3], a[0], a[1]]
    }

    /// Total mechanical energy T + V relative to static equilibrium, J (tyre damping must be zero
    /// and the tyre in contact for it to be conserved).
    pub fn energy(&self, x: &QuarterState) -> f64 {
        let (free, rest) = self.rest();
        let c = &self.corner;
        let k = c.corner.solve(x[1], 0.0);
        let j = k.velocity(k.wheel_centre);
        let v = [j[0] * x[3], j[1] * x[3], x[2] + j[2] * x[3]];
        let kinetic = 0.5 * self.sprung_mass * x[2] * x[2]
            + 0.5 * c.unsprung_mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            + 0.5 * c.wheel_roll_inertia * (k.angular_rate[0] * x[3]).powi(2);
        let deflection = crate::model::tyre::static_deflection(c.tyre_stiffness, c.static_load)
            - (x[0] + k.contact[2] - rest.contact[2]);
        let potential = 0.5 * c.strut_stiffness * (k.strut_length - free).powi(2)
            + c.unsprung_mass * G * (x[0] + k.wheel_centre[2] - rest.wheel_centre[2])
            + self.sprung_mass * G * x[0]
            + 0.5 * c.tyre_stiffness * deflection.max(0.0).powi(2);
        kinetic + potential
    }

    /// The two linearised natural frequencies (body, wheel hop), Hz: the 2-DOF sprung mass / wheel
    /// mass system with the linearised wheel rate k_w and effective unsprung mass at the contact point.
    pub fn linear_frequencies(&self) -> (f64, f64) {
        let (ms, mu, kw, kt) = (
            self.sprung_mass,
            self.corner.effective_unsprung_mass(),
            self.corner.wheel_rate(),
            self.corner.tyre_stiffness,
        );
        // det(K − ω² M) = 0 for M = diag(m_s, m_u), K = [[k_w, −k_w], [−k_w, k_w + k_t]].
        let a = ms * mu;
        let b = -(kw * mu + (kw + kt) * ms);
        let c = kw * kt;
        let disc = (b * b - 4.0 * a * c).sqrt();
        let tau = 2.0 * std::f64::consts::PI;
        (
            ((-b - disc) / (2.0 * a)).sqrt() / tau,
            ((-b + disc) / (2.0 * a)).sqrt() / tau,
        )
    }
}

/// RK4 step of the quarter car on a flat road.
pub fn rk4(car: &QuarterCar, x: &QuarterState, dt: f64) -> QuarterState {
    let mut f = |_: f64, x: &nalgebra::Vector4<f64>| {
        nalgebra::Vector4::from(car.derivative(&(*x).into(), 0.0, 0.0))
    };
    crate::model::solver::rk4(&mut f, 0.0, &nalgebra::Vector4::from(*x), dt).into()
}
