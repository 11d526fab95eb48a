//! The coupled suspension–steering–handling model (docs/model.md): one derivative function over one state
//! vector. Body heave, pitch and roll; Macpherson arm rotations front (seed App. 1) and twist-beam
//! wheel travels rear; the driver seat; lateral velocity and yaw rate on the **same** roll as the ride
//! (seed App. 4); path; the steering column in torque control; running ride integrals.
//!
//! State vector `x` (SI units, deviations from static equilibrium where a static value exists):
//!
//! | index | symbol | meaning |
//! |---|---|---|
//! | 0 | z | body heave at the sprung CG (up) |
//! | 1 | θ | pitch (nose down positive, ISO 8855) |
//! | 2 | φ | roll about the roll axis (left side up = right side down positive) |
//! | 3, 4 | Ω_fl, Ω_fr | front control-arm rotation from static (seed Ω) |
//! | 5, 6 | z_rl, z_rr | rear wheel vertical displacement |
//! | 7 | z_seat | seat (driver) vertical displacement |
//! | 8–15 | | the rates of 0–7 |
//! | 16 | v | lateral velocity (vehicle CG, on the roll axis) |
//! | 17 | r | yaw rate |
//! | 18, 19, 20 | X, Y, ψ | path in the ground frame and heading |
//! | 21, 22 | θ_sw, ω_sw | steering-wheel angle and rate (integrated in torque control only) |
//! | 23, 24 | ∫z̈², ∫z̈_seat² | running integrals for the RMS accelerations |
//!
//! Equations: M(q) a = Q(q, q̇) for the accelerations a of coordinates 0–7 and of v, r. The front-corner
//! rows come from the Lagrangian of each corner, T = ½ m_u |ż_i e_z + C′ Ω̇|² + ½ I_u (ψ′Ω̇)²,
//! V = ½ k_s (λ − λ_free)² + m_u g (z_i + C_z) + tyre, D = ½ c_s (λ′Ω̇)² (seed eq 31), with z_i the body
//! point above the corner; the lateral/roll rows are the yaw–roll equations (docs/model.md §4) with
//! the roll restoring moment coming from the suspension forces instead of a lumped K_φ. Tyre loads
//! come from the tyre deflections (lift-off: no pulling force); the kingpin geometry lowers each front
//! contact point by its steer (lift) and gives the weight-returning moment.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::model::ParameterError;
use crate::model::kingpin::{KingpinAxis, SteerGeometry};
use crate::model::linear_handling::G;
use crate::model::macpherson::{CornerDynamics, CornerKinematics, Linkage, MacphersonGeometry};
use crate::model::steering::Steering;
use crate::model::tyre::{self, TyreLateral, TyreModel};

/// Length of the state vector.
pub const STATES: usize = 25;
/// Number of mechanical coordinates (heave … seat); their rates follow at `NQ + i`.
pub const NQ: usize = 8;
const NA: usize = 10;
/// Body heave z.
pub const HEAVE: usize = 0;
/// Body pitch θ.
pub const PITCH: usize = 1;
/// Body roll φ.
pub const ROLL: usize = 2;
/// Front control-arm rotations Ω_fl, Ω_fr (`ARM + i`).
pub const ARM: usize = 3;
/// Rear wheel displacements z_rl, z_rr (`REAR + i`).
pub const REAR: usize = 5;
/// Seat displacement.
pub const SEAT: usize = 7;
/// Index of v in the state vector.
pub const V: usize = 16;
/// Index of r.
pub const R: usize = 17;
/// Path X, Y and heading ψ (`PATH`, `PATH + 1`, `PATH + 2`).
pub const PATH: usize = 18;
/// Index of the steering-wheel angle (its rate follows).
pub const SW: usize = 21;
/// Running integrals ∫z̈² (body) and ∫z̈_seat² (`RMS + 1`).
pub const RMS: usize = 23;

/// Each state's nominal magnitude for the solver's error control (`solver::System::nominal`): the
/// size of a small but relevant motion, so that the tolerance is relative to it near zero.
pub const NOMINAL: [f64; STATES] = [
    1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, // mm and mrad
    1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, // their rates
    1e-2, 1e-3, // v, r
    1.0, 1.0, 1e-3, // X, Y, ψ
    1e-3, 1e-2, // θ_sw, ω_sw
    1e-4, 1e-4, // ride integrals, (m/s²)²·s
];

/// All parameters of the coupled model (SI units, radians).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Total mass, kg.
    pub mass: f64,
    /// Unsprung mass per front corner, kg.
    pub unsprung_front: f64,
    /// Unsprung mass per rear corner, kg.
    pub unsprung_rear: f64,
    /// Seat + driver mass on the seat spring, kg (part of the sprung mass).
    pub seat_mass: f64,
    /// Wheelbase, m.
    pub wheelbase: f64,
    /// Vehicle CG to front axle, m.
    pub cg_to_front: f64,
    /// Sprung CG height above the roll axis h, m.
    pub roll_arm: f64,
    /// Sprung pitch inertia, kg m².
    pub pitch_inertia: f64,
    /// Sprung roll inertia about its CG I_xs, kg m².
    pub roll_inertia: f64,
    /// Yaw inertia I_z, kg m².
    pub yaw_inertia: f64,
    /// Roll–yaw product I_xz, kg m².
    pub roll_yaw_product: f64,
    /// Front track, m.
    pub track_front: f64,
    /// Rear track, m.
    pub track_rear: f64,
    /// Front knuckle + wheel inertia about the longitudinal axis (camber rotation), kg m².
    pub wheel_roll_inertia: f64,
    /// Macpherson geometry (seed λ_A, λ_B, Φ, Ω0 and the knuckle).
    pub macpherson: MacphersonGeometry,
    /// Strut spring stiffness along the strut, N/m.
    pub strut_stiffness: f64,
    /// Strut damping along the strut, N s/m.
    pub strut_damping: f64,
    /// Front anti-roll bar, N m/rad.
    pub arb_front: f64,
    /// Rear wheel rate per wheel, N/m.
    pub rear_wheel_rate: f64,
    /// Rear damping per wheel, N s/m.
    pub rear_damping: f64,
    /// Rear anti-roll (twist-beam) stiffness, N m/rad.
    pub arb_rear: f64,
    /// Tyre vertical stiffness, N/m.
    pub tyre_stiffness: f64,
    /// Tyre vertical damping, N s/m.
    pub tyre_damping: f64,
    /// Front tyre lateral properties (per tyre).
    pub tyre_front: TyreLateral,
    /// Rear tyre lateral properties (per tyre).
    pub tyre_rear: TyreLateral,
    /// Lateral force law.
    pub tyre_model: TyreModel,
    /// Pneumatic trail, m.
    pub pneumatic_trail: f64,
    /// Overturning coefficients C_T front, rear (seed eq 49), m.
    pub overturning: [f64; 2],
    /// Roll steer C_δφ front, rear (seed eq 46).
    pub roll_steer: [f64; 2],
    /// Roll-rate slip C_β front, rear (seed eq 46), m.
    pub roll_rate_slip: [f64; 2],
    /// Seat position ahead of / left of the sprung CG, m.
    pub seat_position: [f64; 2],
    /// Seat stiffness, N/m.
    pub seat_stiffness: f64,
    /// Seat damping, N s/m.
    pub seat_damping: f64,
    /// Kingpin axis (inclination, caster, trail, scrub, R_w).
    pub kingpin: KingpinAxis,
    /// Steering system.
    pub steering: Steering,
}

/// Values fixed by the parameters: static loads, preloads and positions (computed once).
#[derive(Debug, Clone)]
pub struct Statics {
    /// Static tyre loads fl, fr, rl, rr, N.
    pub loads: [f64; 4],
    /// Sprung mass (incl. seat), kg.
    pub sprung_mass: f64,
    body_mass: f64,
    /// Corner positions (x ahead of the sprung CG, y left), m.
    pub corners: [[f64; 2]; 4],
    body_cg: [f64; 2],
    lambda_free: f64,
    rest: CornerKinematics,
    front: [CornerDynamics; 2],
    linkage: Linkage,
}

/// Where the steering comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SteerInput {
    /// Steering-wheel angle and rate imposed.
    Angle(f64, f64),
    /// Driver torque on the wheel; the column is integrated.
    Torque(f64),
}

/// Inputs held over a sub-step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Forward speed u, m/s.
    pub speed: f64,
    /// Road heights under fl, fr, rl, rr, m.
    pub road: [f64; 4],
    /// Their time rates, m/s.
    pub road_rate: [f64; 4],
    /// Steering.
    pub steer: SteerInput,
}

/// Everything the outputs need, computed alongside the derivative.
#[derive(Debug, Clone, Default)]
pub struct Aux {
    /// Tyre vertical loads fl, fr, rl, rr, N.
    pub fz: [f64; 4],
    /// Tyre deflections, m.
    pub tyre_deflection: [f64; 4],
    /// Slip angles, rad.
    pub slip: [f64; 4],
    /// Lateral tyre forces (ISO y), N.
    pub fy: [f64; 4],
    /// Road-wheel angles fl, fr, rad.
    pub delta: [f64; 2],
    /// Front kinematics fl, fr.
    pub front: [Option<CornerKinematics>; 2],
    /// Rear suspension travel (wheel relative to body, up), m.
    pub rear_travel: [f64; 2],
    /// Kingpin moments fl, fr (positive: turns the wheel left), N m.
    pub kingpin_moment: [f64; 2],
    /// Steering-wheel torque needed to hold the wheel, N m.
    pub steering_torque: f64,
    /// Camber from steer fl, fr, rad.
    pub camber_from_steer: [f64; 2],
    /// Geometric lift of the front axle from steer, m.
    pub lift: f64,
    /// Overturning moments front, rear axle (C_T F_y), N m.
    pub overturning: [f64; 2],
    /// Accelerations of coordinates 0..7, then v̇, ṙ.
    pub accel: [f64; NA],
    /// Lateral acceleration of the CG a_y = v̇ + u r, m/s².
    pub lateral_acceleration: f64,
    /// Steering geometry of the last steering-wheel angle (bits), reused while it is unchanged.
    pub steer_cache: Option<(u64, SteerState)>,
}

/// Road-wheel angles and kingpin geometry of both front wheels at one steering-wheel angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerState {
    /// δ_fl, δ_fr.
    pub delta: [f64; 2],
    /// dδ/dθ_sw for fl, fr.
    pub delta_rate: [f64; 2],
    /// Kingpin geometry fl, fr (drop rates with respect to each wheel's own δ).
    pub wheel: [SteerGeometry; 2],
}

impl SteerState {
    fn at(p: &VehicleParams, theta_sw: f64) -> SteerState {
        let (delta, delta_rate) = p.steering.wheel_angles(theta_sw);
        // The right wheel is the mirror of the left: its geometry at δ is the left one's at −δ.
        let left = p.kingpin.steer(delta[0]);
        let mirrored = p.kingpin.steer(-delta[1]);
        let right = SteerGeometry {
            drop: mirrored.drop,
            drop_rate: -mirrored.drop_rate,
            camber: mirrored.camber,
        };
        SteerState {
            delta,
            delta_rate,
            wheel: [left, right],
        }
    }
}

impl VehicleParams {
    /// Static loads, preloads and positions; errors name the offending parameter.
    pub fn statics(&self) -> Result<Statics, ParameterError> {
        self.checked_statics().map_err(ParameterError)
    }

    fn checked_statics(&self) -> Result<Statics, String> {
        let l = self.wheelbase;
        if self.cg_to_front <= 0.0 || self.cg_to_front >= l {
            return Err(format!(
                "vehicle.cg_to_front_axle ({} m) must lie within vehicle.wheelbase ({l} m)",
                self.cg_to_front
            ));
        }
        let sprung = self.mass - 2.0 * self.unsprung_front - 2.0 * self.unsprung_rear;
        let body_mass = sprung - self.seat_mass;
        if body_mass <= 0.1 * self.mass {
            return Err(format!(
                "vehicle.mass ({} kg) leaves no sprung body once the unsprung and seat masses are taken",
                self.mass
            ));
        }
        let b = l - self.cg_to_front;
        let wf = self.mass * G * b / (2.0 * l);
        let wr = self.mass * G * self.cg_to_front / (2.0 * l);
        let a_s = (self.mass * self.cg_to_front - 2.0 * self.unsprung_rear * l) / sprung;
        let (tf, tr) = (self.track_front / 2.0, self.track_rear / 2.0);
        let corners = [[a_s, tf], [a_s, -tf], [a_s - l, tr], [a_s - l, -tr]];
        let body_cg = [
            -self.seat_mass * self.seat_position[0] / body_mass,
            -self.seat_mass * self.seat_position[1] / body_mass,
        ];
        let m = &self.macpherson;
        let gap = m.phi - m.omega0;
        if !(0.05..3.09).contains(&gap.abs()) || m.lambda_a <= 0.0 || m.lambda_b <= 0.0 {
            return Err("suspension.front: the Macpherson triangle (lambda_a, lambda_b, phi, omega0) is degenerate".into());
        }
        let rest = m.at(0.0);
        if rest.strut_length_rate.abs() < 1e-6 || rest.wheel_centre_rate[1] <= 0.0 {
            return Err("suspension.front: this geometry does not move the wheel up when the arm rotates up".into());
        }
        let lambda_free = self.front_corner(wf).free_length();
        let roll_stiffness = 0.5 * self.track_front.powi(2) * self.front_corner(wf).wheel_rate()
            + 0.5 * self.track_rear.powi(2) * self.rear_wheel_rate
            + self.arb_front
            + self.arb_rear;
        if roll_stiffness <= sprung * G * self.roll_arm {
            return Err(format!(
                "roll stiffness {roll_stiffness:.0} N m/rad does not exceed m_s g h = {:.0} N m/rad: the body would fall over",
                sprung * G * self.roll_arm
            ));
        }
        Ok(Statics {
            loads: [wf, wf, wr, wr],
            sprung_mass: sprung,
            body_mass,
            corners,
            body_cg,
            lambda_free,
            rest,
            front: [self.front_corner(wf), self.front_corner(wf)],
            linkage: self.macpherson.linkage(),
        })
    }

    /// The front corner's dynamic description under static load `load`.
    pub fn front_corner(&self, load: f64) -> CornerDynamics {
        CornerDynamics {
            geometry: self.macpherson,
            strut_stiffness: self.strut_stiffness,
            strut_damping: self.strut_damping,
            unsprung_mass: self.unsprung_front,
            wheel_roll_inertia: self.wheel_roll_inertia,
            tyre_stiffness: self.tyre_stiffness,
            tyre_damping: self.tyre_damping,
            static_load: load,
        }
    }

    /// Use the static loads as the tyres' nominal loads (the cornering stiffness parameters are at the
    /// static load).
    pub fn set_nominal_tyre_loads(&mut self) {
        self.tyre_front.nominal_load = self.front_static_load();
        self.tyre_rear.nominal_load = self.mass * G * self.cg_to_front / (2.0 * self.wheelbase);
    }

    /// Tyre understeer gradient K = m b/(L C_f) − m a/(L C_r) at the static loads, axle stiffness
    /// C = 2 × per-tyre (road wheel), rad/(m/s²). Camber, roll steer and the steering axis are left
    /// out: this is the closed form the manoeuvres' automatic amplitudes and driver use.
    pub fn understeer_gradient(&self) -> f64 {
        let (l, a) = (self.wheelbase, self.cg_to_front);
        self.mass * (l - a) / (l * 2.0 * self.tyre_front.cornering_stiffness)
            - self.mass * a / (l * 2.0 * self.tyre_rear.cornering_stiffness)
    }

    /// Static load of each front tyre, N.
    pub fn front_static_load(&self) -> f64 {
        self.mass * G * (self.wheelbase - self.cg_to_front) / (2.0 * self.wheelbase)
    }

    /// The linearised roll stiffness per axle (½ t² wheel rate + bar) in series with the tyres' roll
    /// stiffness ½ t² k_t, summed over both axles: what the coupled model shows in steady roll.
    pub fn roll_stiffness_with_tyres(&self) -> f64 {
        let kf = 0.5
            * self.track_front.powi(2)
            * self.front_corner(self.front_static_load()).wheel_rate()
            + self.arb_front;
        let kr = 0.5 * self.track_rear.powi(2) * self.rear_wheel_rate + self.arb_rear;
        let tf = 0.5 * self.track_front.powi(2) * self.tyre_stiffness;
        let tr = 0.5 * self.track_rear.powi(2) * self.tyre_stiffness;
        kf * tf / (kf + tf) + kr * tr / (kr + tr)
    }
}

/// ẋ at state `x` with inputs `inp`; `aux` receives the quantities the outputs need.
pub fn derivative(
    p: &VehicleParams,
    s: &Statics,
    x: &SVector<f64, STATES>,
    inp: &Inputs,
    aux: &mut Aux,
) -> SVector<f64, STATES> {
    let u = inp.speed;
    let (phi, roll_rate) = (x[ROLL], x[NQ + ROLL]);
    let mut m = SMatrix::<f64, NA, NA>::zeros();
    let mut q = SVector::<f64, NA>::zeros();

    // Steering: road-wheel angles and the kingpin geometry.
    let (theta_sw, omega_sw) = match inp.steer {
        SteerInput::Angle(a, rate) => (a, rate),
        SteerInput::Torque(_) => (x[SW], x[SW + 1]),
    };
    let steer = match aux.steer_cache {
        Some((key, geometry)) if key == theta_sw.to_bits() => geometry,
        _ => {
            let geometry = SteerState::at(p, theta_sw);
            aux.steer_cache = Some((theta_sw.to_bits(), geometry));
            geometry
        }
    };
    let ([dl, dr], [dl_d, dr_d]) = (steer.delta, steer.delta_rate);
    aux.delta = steer.delta;
    let kp_drop = [steer.wheel[0].drop, steer.wheel[1].drop];
    let kp_rate = [steer.wheel[0].drop_rate, steer.wheel[1].drop_rate];
    aux.camber_from_steer = [steer.wheel[0].camber, steer.wheel[1].camber];
    aux.lift = -(kp_drop[0] + kp_drop[1]) / 2.0;

    // Body inertia (about the sprung CG; roll about the roll axis) and the lateral/yaw coupling.
    m[(0, 0)] = s.body_mass;
    m[(1, 1)] = p.pitch_inertia;
    m[(2, 2)] = p.roll_inertia + s.sprung_mass * p.roll_arm.powi(2);
    m[(8, 8)] = p.mass;
    m[(8, 2)] = -s.sprung_mass * p.roll_arm;
    m[(2, 8)] = m[(8, 2)];
    m[(9, 9)] = p.yaw_inertia;
    m[(9, 2)] = -p.roll_yaw_product;
    m[(2, 9)] = m[(9, 2)];
    let body_weight = [
        -s.body_mass * G,
        s.body_mass * G * s.body_cg[0],
        -s.body_mass * G * s.body_cg[1],
    ];
    for k in 0..3 {
        q[k] += body_weight[k];
    }
    q[2] += s.sprung_mass * G * p.roll_arm * phi.sin() + s.sprung_mass * p.roll_arm * u * x[R];

    let lever = |c: [f64; 2]| [1.0, -c[0], c[1]];
    let body_point =
        |g: &[f64; 3], base: usize| g[0] * x[base] + g[1] * x[base + 1] + g[2] * x[base + 2];

    // Front corners: the Macpherson rows (Lagrangian, `macpherson::CornerDynamics::rows`).
    let mut travel = [0.0; 2];
    let mut jz = [0.0; 2];
    for i in 0..2 {
        let g = lever(s.corners[i]);
        let rows = s.front[i].rows(
            &s.linkage,
            s.lambda_free,
            &s.rest,
            x[ARM + i],
            x[NQ + ARM + i],
            body_point(&g, 0),
            body_point(&g, NQ),
            inp.road[i],
            inp.road_rate[i],
            kp_drop[i],
        );
        for a in 0..3 {
            for b in 0..3 {
                m[(a, b)] += p.unsprung_front * g[a] * g[b];
            }
            m[(a, 3 + i)] += rows.coupling * g[a];
            m[(3 + i, a)] += rows.coupling * g[a];
            q[a] += rows.body_force * g[a];
        }
        m[(3 + i, 3 + i)] = rows.arm_mass;
        q[3 + i] += rows.arm_force;
        let k = rows.kinematics;
        // The bar acts on the contact-point travel, so that it adds exactly its K to the roll stiffness.
        travel[i] = k.contact[1] - s.rest.contact[1];
        jz[i] = k.contact_rate[1];
        aux.fz[i] = rows.tyre_load;
        aux.tyre_deflection[i] = rows.tyre_deflection;
        aux.front[i] = Some(k);
    }
    // Front anti-roll bar: V = ½ K ((s_l − s_r)/t)².
    let bar = p.arb_front * (travel[0] - travel[1]) / p.track_front.powi(2);
    q[3] -= bar * jz[0];
    q[4] += bar * jz[1];

    // Rear corners: wheel travel against the body, tyre.
    let rear_rel = [
        x[REAR] - body_point(&lever(s.corners[2]), 0),
        x[REAR + 1] - body_point(&lever(s.corners[3]), 0),
    ];
    let rear_bar = p.arb_rear * (rear_rel[0] - rear_rel[1]) / p.track_rear.powi(2);
    for i in 0..2 {
        let c = 2 + i;
        let g = lever(s.corners[c]);
        m[(5 + i, 5 + i)] = p.unsprung_rear;
        let rel_d = x[NQ + REAR + i] - body_point(&g, NQ);
        let bar_force = if i == 0 { rear_bar } else { -rear_bar };
        let spring = s.loads[c] - p.unsprung_rear * G
            + p.rear_wheel_rate * rear_rel[i]
            + p.rear_damping * rel_d
            + bar_force;
        let deflection =
            tyre::static_deflection(p.tyre_stiffness, s.loads[c]) + inp.road[c] - x[REAR + i];
        let fz = tyre::vertical_load(
            p.tyre_stiffness,
            p.tyre_damping,
            deflection,
            inp.road_rate[c] - x[NQ + REAR + i],
        );
        q[5 + i] += fz - p.unsprung_rear * G - spring;
        for a in 0..3 {
            q[a] += spring * g[a];
        }
        aux.fz[c] = fz;
        aux.tyre_deflection[c] = deflection;
        aux.rear_travel[i] = rear_rel[i];
    }

    // Seat on its cushion.
    let gs = lever(p.seat_position);
    m[(7, 7)] = p.seat_mass;
    let cushion = p.seat_mass * G
        + p.seat_stiffness * (body_point(&gs, 0) - x[SEAT])
        + p.seat_damping * (body_point(&gs, NQ) - x[NQ + SEAT]);
    q[7] += cushion - p.seat_mass * G;
    for a in 0..3 {
        q[a] -= cushion * gs[a];
    }

    // Handling: slip angles, lateral forces, yaw moment, overturning moments (seed eqs 46–50).
    let arm = [
        p.cg_to_front,
        p.cg_to_front,
        p.cg_to_front - p.wheelbase,
        p.cg_to_front - p.wheelbase,
    ];
    let steer = [dl, dr, 0.0, 0.0];
    let camber_susp = [
        aux.front[0].map_or(0.0, |k| -k.knuckle_rotation) + aux.camber_from_steer[0],
        aux.front[1].map_or(0.0, |k| -k.knuckle_rotation) + aux.camber_from_steer[1],
        0.0,
        0.0,
    ];
    let mut yaw_moment = 0.0;
    let mut lateral = 0.0;
    aux.overturning = [0.0; 2];
    for i in 0..4 {
        let axle = i / 2;
        let tyre = if axle == 0 {
            &p.tyre_front
        } else {
            &p.tyre_rear
        };
        let alpha = steer[i] + p.roll_steer[axle] * phi + p.roll_rate_slip[axle] * roll_rate / u
            - (x[V] + arm[i] * x[R]) / u;
        // Inclination to the road: body roll (left up) leans both wheel tops to the right.
        let left = i % 2 == 0;
        let gamma = if left {
            camber_susp[i] - phi
        } else {
            camber_susp[i] + phi
        };
        let camber_force = if left {
            tyre.camber_stiffness * gamma
        } else {
            -tyre.camber_stiffness * gamma
        };
        let fy = tyre.force(p.tyre_model, alpha, aux.fz[i])
            + camber_force * tyre::in_contact(p.tyre_stiffness, aux.fz[i]);
        let (sd, cd) = steer[i].sin_cos();
        lateral += fy * cd;
        yaw_moment += arm[i] * fy * cd + s.corners[i][1] * fy * sd;
        aux.overturning[axle] += p.overturning[axle] * fy;
        aux.slip[i] = alpha;
        aux.fy[i] = fy;
    }
    q[2] += aux.overturning[0] + aux.overturning[1];
    q[8] += lateral - p.mass * u * x[R];
    q[9] += yaw_moment;

    // Kingpin moments: weight-returning F_z dz/dδ, lateral force × (caster + pneumatic trail).
    let trail = p.kingpin.caster_trail + p.pneumatic_trail;
    aux.kingpin_moment = [0, 1].map(|i| aux.fz[i] * kp_rate[i] - aux.fy[i] * trail);
    let reflected = aux.kingpin_moment[0] * dl_d + aux.kingpin_moment[1] * dr_d;
    aux.steering_torque = -reflected;

    let a = solve_arrow(&m, &q);
    let mut dx = SVector::<f64, STATES>::zeros();
    for k in 0..NQ {
        dx[k] = x[NQ + k];
        dx[NQ + k] = a[k];
    }
    dx[V] = a[8];
    dx[R] = a[9];
    let psi = x[PATH + 2];
    dx[PATH] = u * psi.cos() - x[V] * psi.sin();
    dx[PATH + 1] = u * psi.sin() + x[V] * psi.cos();
    dx[PATH + 2] = x[R];
    if let SteerInput::Torque(t) = inp.steer {
        dx[SW] = omega_sw;
        dx[SW + 1] = p.steering.acceleration(t, reflected, omega_sw);
    }
    dx[RMS] = a[0] * a[0];
    dx[RMS + 1] = a[7] * a[7];
    aux.accel.copy_from_slice(a.as_slice());
    aux.lateral_acceleration = a[8] + u * x[R];
    dx
}

/// Solve M a = Q for this model's mass matrix, which has an arrow shape: the arm rows (3, 4) and the
/// lateral and yaw rows (8, 9) couple only to the body rows (0–2); the rear wheels and the seat (5–7)
/// are diagonal. Eliminating them leaves a 3×3 Schur complement for the body (far cheaper than a
/// 10×10 LU on the hot path; `solve_arrow_matches_lu` checks it).
fn solve_arrow(m: &SMatrix<f64, NA, NA>, q: &SVector<f64, NA>) -> SVector<f64, NA> {
    const COUPLED: [usize; 4] = [3, 4, 8, 9];
    let mut schur = m.fixed_view::<3, 3>(0, 0).into_owned();
    let mut rhs = q.fixed_rows::<3>(0).into_owned();
    for &k in &COUPLED {
        let d = m[(k, k)];
        for i in 0..3 {
            rhs[i] -= m[(i, k)] * q[k] / d;
            for j in 0..3 {
                schur[(i, j)] -= m[(i, k)] * m[(k, j)] / d;
            }
        }
    }
    // nalgebra inverts 3×3 matrices in closed form; the Schur complement of a mass matrix is SPD.
    let body = schur
        .try_inverse()
        .map_or_else(|| nalgebra::Vector3::repeat(f64::NAN), |inv| inv * rhs);
    let mut a = SVector::<f64, NA>::zeros();
    a.fixed_rows_mut::<3>(0).copy_from(&body);
    for &k in &COUPLED {
        let coupling: f64 = (0..3).map(|j| m[(k, j)] * body[j]).sum();
        a[k] = (q[k] - coupling) / m[(k, k)];
    }
    for k in 5..8 {
        a[k] = q[k] / m[(k, k)];
    }
    a
}

/// The state after `seconds` at constant `inputs` from static equilibrium (RK4 at 1 ms), with the
/// quantities there: the steady state the steady-state checks read.
pub fn settle(
    p: &VehicleParams,
    s: &Statics,
    inputs: &Inputs,
    seconds: f64,
) -> (SVector<f64, STATES>, Aux) {
    const DT: f64 = 1e-3;
    let mut aux = Aux::default();
    let mut f = |_: f64, x: &SVector<f64, STATES>| derivative(p, s, x, inputs, &mut aux);
    let mut x = SVector::zeros();
    for k in 0..(seconds / DT).round() as usize {
        x = crate::model::solver::rk4(&mut f, k as f64 * DT, &x, DT);
    }
    derivative(p, s, &x, inputs, &mut aux);
    (x, aux)
}

/// The static equilibrium on road heights `road` (fl, fr, rl, rr): the body, arm, rear-wheel and
/// seat positions at which every acceleration vanishes with the car at rest and the wheel straight,
/// by Newton's method with a finite-difference Jacobian from the plane through the four heights. On
/// a flat road it is the zero state. `None` if it does not converge (a road the car cannot stand
/// on).
pub fn equilibrium(p: &VehicleParams, s: &Statics, road: [f64; 4]) -> Option<SVector<f64, STATES>> {
    let mut x = SVector::<f64, STATES>::zeros();
    if road == [0.0; 4] {
        return Some(x);
    }
    let inputs = Inputs {
        speed: 1.0,
        road,
        road_rate: [0.0; 4],
        steer: SteerInput::Angle(0.0, 0.0),
    };
    // Start from the plane through the heights: heave at the CG, pitch nose down, roll left up.
    let (front, rear) = ((road[0] + road[1]) / 2.0, (road[2] + road[3]) / 2.0);
    let pitch = (rear - front) / p.wheelbase;
    let roll = ((road[0] - road[1]) / p.track_front + (road[2] - road[3]) / p.track_rear) / 2.0;
    x[HEAVE] = front + (rear - front) * p.cg_to_front / p.wheelbase;
    x[PITCH] = pitch;
    x[ROLL] = roll;
    for i in 0..2 {
        let c = s.corners[2 + i];
        x[REAR + i] = x[HEAVE] - c[0] * pitch + c[1] * roll;
    }
    let seat = p.seat_position;
    x[SEAT] = x[HEAVE] - seat[0] * pitch + seat[1] * roll;
    let mut aux = Aux::default();
    let mut residual = |x: &SVector<f64, STATES>| {
        derivative(p, s, x, &inputs, &mut aux);
        SVector::<f64, NQ>::from_fn(|i, _| aux.accel[i])
    };
    let mut r = residual(&x);
    for _ in 0..50 {
        if !r.iter().all(|v| v.is_finite()) {
            return None;
        }
        if r.norm() < 1e-10 {
            return Some(x);
        }
        let mut jacobian = SMatrix::<f64, NQ, NQ>::zeros();
        for j in 0..NQ {
            let h = 1e-7;
            let mut xh = x;
            xh[j] += h;
            jacobian.set_column(j, &((residual(&xh) - r) / h));
        }
        let dq = jacobian.lu().solve(&(-r))?;
        // Backtrack until the residual falls (the linkage is nonlinear far from the start).
        let mut alpha = 1.0;
        loop {
            let mut trial = x;
            for j in 0..NQ {
                trial[j] += alpha * dq[j];
            }
            let rt = residual(&trial);
            if rt.norm() < r.norm() || alpha < 1e-6 {
                x = trial;
                r = rt;
                break;
            }
            alpha *= 0.5;
        }
    }
    None
}

/// Why a state is unphysical, naming the quantity; `None` when it is fine.
pub fn divergence(x: &SVector<f64, STATES>, aux: &Aux) -> Option<String> {
    const NAMES: [&str; STATES] = [
        "body heave",
        "pitch",
        "roll",
        "front-left arm angle",
        "front-right arm angle",
        "rear-left wheel travel",
        "rear-right wheel travel",
        "seat travel",
        "heave rate",
        "pitch rate",
        "roll rate",
        "front-left arm rate",
        "front-right arm rate",
        "rear-left wheel rate",
        "rear-right wheel rate",
        "seat rate",
        "lateral velocity",
        "yaw rate",
        "x",
        "y",
        "heading",
        "steering-wheel angle",
        "steering-wheel rate",
        "ride integral",
        "seat integral",
    ];
    if let Some(i) = (0..STATES).find(|&i| !x[i].is_finite()) {
        return Some(format!("{} is not finite", NAMES[i]));
    }
    if let Some(i) = (0..4).find(|&i| aux.tyre_deflection[i] > 0.15) {
        let corner = ["front-left", "front-right", "rear-left", "rear-right"][i];
        return Some(format!(
            "the {corner} wheel is {:.0} mm into the ground",
            aux.tyre_deflection[i] * 1000.0
        ));
    }
    if x[ROLL].abs() > 0.5 {
        return Some(format!(
            "roll angle {:.1} deg: the body rolled over",
            x[ROLL].to_degrees()
        ));
    }
    if x[ARM].abs().max(x[ARM + 1].abs()) > 0.6 {
        return Some(
            "a front control arm rotated beyond ±34 deg: outside the linkage's range".into(),
        );
    }
    if x[R].abs() > 10.0 {
        return Some(format!("yaw rate {:.1} rad/s: the vehicle spun", x[R]));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_arrow_matches_lu() {
        // A symmetric matrix with this model's sparsity: body block, arms/lateral/yaw coupled to it,
        // rear wheels and seat diagonal.
        let coupled = [3, 4, 8, 9];
        let m = SMatrix::<f64, NA, NA>::from_fn(|i, j| {
            if i == j {
                2.0 + i as f64
            } else if (i < 3 && (j < 3 || coupled.contains(&j))) || (j < 3 && coupled.contains(&i))
            {
                0.3 / (1.0 + (i + j) as f64)
            } else {
                0.0
            }
        });
        let q = SVector::<f64, NA>::from_fn(|i, _| (i as f64 + 1.0).sin());
        let lu = m.lu().solve(&q).unwrap_or_else(|| panic!("singular"));
        let arrow = solve_arrow(&m, &q);
        assert!((lu - arrow).norm() < 1e-12, "{lu} vs {arrow}");
    }
}
