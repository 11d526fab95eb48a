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
//! | 25–30, 31–36 | | ISO 2631-1 Wk filter states of the sprung-mass and seat accelerations |
//! | 37, 38 | ∫(Wk z̈)², ∫(Wk z̈_seat)² | running integrals for the weighted RMS |
//!
//! Equations: M(q) a = Q(q, q̇) for the accelerations a of coordinates 0–7 and of v, r. The front-corner
//! rows come from the Lagrangian of each corner on its 3-D mechanism (`macpherson::CornerDynamics::rows`,
//! seed eq 31), every tyre force working at the steered contact point; the lateral/roll rows are the
//! yaw–roll equations (docs/model.md §4) with the roll restoring moment coming from the suspension
//! forces instead of a lumped K_φ. Tyre loads come from the tyre deflections (lift-off: no pulling
//! force). What the parameters fix once (static loads, preloads, rest poses, the roll axis) is in
//! [`crate::model::statics`].

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::model::comfort;
use crate::model::compliance_steer;
use crate::model::corner::Pose;
use crate::model::linear_handling::G;
use crate::model::macpherson::FrontCorner;
use crate::model::statics::{Statics, knuckle_force, wheel_heading};
use crate::model::steering::Steering;
use crate::model::twist_beam::TwistBeam;
use crate::model::tyre::{self, TyreLateral, TyreModel};

/// Length of the state vector.
pub const STATES: usize = 39;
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
/// Wk filter states of the sprung-mass acceleration (`comfort::STATES` of them), then the seat's.
pub const WK: usize = 25;
/// Running integrals of the Wk-weighted accelerations, sprung mass and seat (`WK_RMS + 1`).
pub const WK_RMS: usize = WK + 2 * comfort::STATES;

/// Each state's nominal magnitude for the solver's error control (`solver::System::nominal`): the
/// size of a small but relevant motion, so that the tolerance is relative to it near zero.
pub const NOMINAL: [f64; STATES] = [
    1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, // mm and mrad
    1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2, // their rates
    1e-2, 1e-3, // v, r
    1.0, 1.0, 1e-3, // X, Y, ψ
    1e-3, 1e-2, // θ_sw, ω_sw
    1e-4, 1e-4, // ride integrals, (m/s²)²·s
    // The Wk filter feeds only its own output and is left out of the error control (its 12.5 Hz
    // sections would otherwise set the step of every manoeuvre): it is as accurate as the steps the
    // vehicle's states need, about 1 ms on a rough road, where it is read.
    1e9, 1e9, 1e9, 1e9, 1e9, 1e9, // Wk filter, sprung mass
    1e9, 1e9, 1e9, 1e9, 1e9, 1e9, // Wk filter, seat
    1e9, 1e9, // weighted ride integrals
];

/// One rear (twist-beam) corner's own parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RearCorner {
    /// Vertical wheel rate, N/m.
    pub wheel_rate: f64,
    /// Damping at the wheel, N s/m.
    pub damping: f64,
    /// Unsprung mass, kg.
    pub unsprung_mass: f64,
}

/// All parameters of the coupled model (SI units, radians). Corner arrays are fl, fr (front) and
/// rl, rr (rear); tyre arrays fl, fr, rl, rr.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Total mass, kg.
    pub mass: f64,
    /// Seat + driver mass on the seat spring, kg (part of the sprung mass).
    pub seat_mass: f64,
    /// Wheelbase, m.
    pub wheelbase: f64,
    /// Vehicle CG to front axle, m.
    pub cg_to_front: f64,
    /// Vehicle CG height above the ground, m.
    pub cg_height: f64,
    /// Sprung pitch inertia, kg m².
    pub pitch_inertia: f64,
    /// Sprung roll inertia about its CG I_xs, kg m².
    pub roll_inertia: f64,
    /// Yaw inertia I_z, kg m².
    pub yaw_inertia: f64,
    /// Roll–yaw product I_xz, kg m².
    pub roll_yaw_product: f64,
    /// Rear track, m.
    pub track_rear: f64,
    /// Front knuckle + wheel inertia about the longitudinal axis (camber rotation), kg m².
    pub wheel_roll_inertia: f64,
    /// Front corners fl, fr.
    pub front: [FrontCorner; 2],
    /// Front anti-roll bar, N m/rad.
    pub arb_front: f64,
    /// Rear corners rl, rr.
    pub rear: [RearCorner; 2],
    /// Rear anti-roll (twist-beam) stiffness, N m/rad.
    pub arb_rear: f64,
    /// Rear twist-beam geometry.
    pub twist_beam: TwistBeam,
    /// Rear loaded wheel radius, m.
    pub rear_wheel_radius: f64,
    /// Tyre vertical stiffness fl, fr, rl, rr, N/m.
    pub tyre_stiffness: [f64; 4],
    /// Tyre vertical damping, N s/m.
    pub tyre_damping: f64,
    /// Tyre lateral properties fl, fr, rl, rr.
    pub tyres: [TyreLateral; 4],
    /// Lateral force law.
    pub tyre_model: TyreModel,
    /// Pneumatic trail, m: the lateral force acts this far behind the contact point, which is the
    /// aligning moment M_z = −t_p F_y.
    pub pneumatic_trail: f64,
    /// Rolling-resistance coefficient f_r: a force −f_r F_z at each wheel, the front wheels' drive
    /// force balancing the sum (constant speed, front-wheel drive, open differential).
    pub rolling_resistance: f64,
    /// The front axle's share of the braking force (for the anti-dive percentage only: the model
    /// does not brake).
    pub front_brake_fraction: f64,
    /// Overturning coefficients C_T front, rear (seed eq 49), m.
    pub overturning: [f64; 2],
    /// Rear roll steer C_δφ (seed eq 46): the twist beam's steer per roll angle from its bushes'
    /// compliance and the arms' geometry (the front's follows from the tie rods).
    pub rear_roll_steer: f64,
    /// Roll-rate slip C_β front, rear (seed eq 46), m.
    pub roll_rate_slip: [f64; 2],
    /// Seat position ahead of / left of the sprung CG, m.
    pub seat_position: [f64; 2],
    /// Seat stiffness, N/m.
    pub seat_stiffness: f64,
    /// Seat damping, N s/m.
    pub seat_damping: f64,
    /// Steering system.
    pub steering: Steering,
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
    /// Whether the ride RMS integrals accumulate (past the measurement start).
    pub measuring: bool,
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
    /// Lateral tyre forces (in the wheel plane's ground line, ISO y), N.
    pub fy: [f64; 4],
    /// Longitudinal tyre forces (drive less rolling resistance), N.
    pub fx: [f64; 4],
    /// Road-wheel angles fl, fr as (sin, cos), vehicle axes (left positive).
    pub heading: [(f64, f64); 2],
    /// Front corners' poses fl, fr.
    pub front: [Option<Pose>; 2],
    /// Rear suspension travel (wheel relative to body, up), m.
    pub rear_travel: [f64; 2],
    /// Rear camber against the body rl, rr (top outboard), rad.
    pub rear_camber: [f64; 2],
    /// Kingpin moments fl, fr (positive: turns the wheel left), N m.
    pub kingpin_moment: [f64; 2],
    /// Steering-wheel torque needed to hold the wheel, N m.
    pub steering_torque: f64,
    /// Camber change of the front wheels against the body from travel and steer, fl, fr, rad.
    pub camber: [f64; 2],
    /// Overturning moments front, rear axle (C_T F_y), N m.
    pub overturning: [f64; 2],
    /// Accelerations of coordinates 0..7, then v̇, ṙ.
    pub accel: [f64; NA],
    /// Lateral acceleration of the CG a_y = v̇ + u r, m/s².
    pub lateral_acceleration: f64,
    /// ISO 2631-1 Wk-weighted vertical accelerations of the sprung mass and the seat, m/s².
    pub weighted: [f64; 2],
    /// Tie-rod tension fl, fr, N.
    pub tie_rod_force: [f64; 2],
    /// Force the pinion applies to the rack to hold it, towards the left, N.
    pub rack_force: f64,
    /// The front wheels' compliance steer (vehicle z, left positive) fl, fr, rad.
    pub compliance_steer: [f64; 2],
    /// The front wheels' compliance camber (top outboard positive) fl, fr, rad.
    pub compliance_camber: [f64; 2],
    /// The loads on the front knuckles the compliance answers to (`compliance_steer::Solved`).
    pub knuckle_loads: [[f64; 4]; 2],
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

    // Steering: road-wheel angles.
    let (theta_sw, omega_sw) = match inp.steer {
        SteerInput::Angle(a, rate) => (a, rate),
        SteerInput::Torque(_) => (x[SW], x[SW + 1]),
    };
    // The rack stops at its travel: beyond lock the steering wheel turns the wheels no further and
    // the end stop, not the driver, holds them.
    let free_rack = s.rack * theta_sw;
    let travel = p.steering.rack_travel;
    let rack = free_rack.clamp(-travel, travel);
    let at_stop = rack != free_rack;

    // Body inertia (about the sprung CG; roll about the roll axis through the roll centres) and the
    // lateral/yaw coupling. The unsprung masses turn with the body in roll at their wheel-centre
    // height: their lateral inertia reaches the roll equation on the lever r_w − h_ra.
    let roll_lever = s.sprung_mass * s.roll_arm + s.unsprung_roll_lever;
    m[(0, 0)] = s.body_mass;
    m[(1, 1)] = p.pitch_inertia;
    m[(2, 2)] = p.roll_inertia + s.sprung_mass * s.roll_arm.powi(2) + s.unsprung_roll_inertia;
    m[(8, 8)] = p.mass;
    m[(8, 2)] = -roll_lever;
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
    q[2] += roll_lever * (G * phi.sin() + u * x[R]);

    let lever = |c: [f64; 2]| [1.0, -c[0], c[1]];
    let body_point =
        |g: &[f64; 3], base: usize| g[0] * x[base] + g[1] * x[base + 1] + g[2] * x[base + 2];

    // Front corners: the Macpherson rows (Lagrangian, `macpherson::CornerDynamics::rows`) on the
    // 3-D mechanism, the inner tie-rod joints moving with the rack: outboard on the left, inboard
    // on the right.
    let rack_rate = if at_stop { 0.0 } else { s.rack * omega_sw };
    let mut travel = [0.0; 2];
    let mut jz = [0.0; 2];
    let mut heading = [(0.0, 1.0); 2];
    for i in 0..2 {
        let g = lever(s.corners[i]);
        let side = if i == 0 { 1.0 } else { -1.0 };
        let k = s.front[i].corner.solve(x[ARM + i], side * rack);
        let rows = s.front[i].rows(
            &k,
            s.lambda_free[i],
            s.rest[i].contact[2],
            x[NQ + ARM + i],
            side * rack_rate,
            body_point(&g, 0),
            body_point(&g, NQ),
            inp.road[i],
            inp.road_rate[i],
        );
        for a in 0..3 {
            for b in 0..3 {
                m[(a, b)] += p.front[i].unsprung_mass * g[a] * g[b];
            }
            m[(a, 3 + i)] += rows.coupling * g[a];
            m[(3 + i, a)] += rows.coupling * g[a];
            q[a] += (rows.body_force + rows.tyre_load) * g[a];
        }
        m[(3 + i, 3 + i)] = rows.arm_mass;
        q[3 + i] += rows.arm_force;
        // The bar acts on the contact-point travel, so that it adds exactly its K to the roll stiffness.
        travel[i] = k.contact[2] - s.rest[i].contact[2];
        jz[i] = k.velocity(k.contact)[2];
        aux.fz[i] = rows.tyre_load;
        aux.tyre_deflection[i] = rows.tyre_deflection;
        aux.camber[i] = k.camber();
        heading[i] = wheel_heading(k.spin);
        aux.front[i] = Some(k);
    }
    // Road-wheel angles in vehicle axes (left positive; the right corner's frame is the mirror),
    // as (sin, cos): the angles themselves are only read at the outputs.
    aux.heading = [heading[0], (-heading[1].0, heading[1].1)];
    // Front anti-roll bar: V = ½ K ((s_l − s_r)/t)².
    let bar = p.arb_front * (travel[0] - travel[1]) / s.track.powi(2);
    q[3] -= bar * jz[0];
    q[4] += bar * jz[1];

    // Rear corners: wheel travel against the body, tyre; the twist beam's camber and lateral scrub
    // follow the roll part of the travel, ρ = ±(s_l − s_r)/2.
    let rear_rel = [
        x[REAR] - body_point(&lever(s.corners[2]), 0),
        x[REAR + 1] - body_point(&lever(s.corners[3]), 0),
    ];
    let rear_rel_rate = [
        x[NQ + REAR] - body_point(&lever(s.corners[2]), NQ),
        x[NQ + REAR + 1] - body_point(&lever(s.corners[3]), NQ),
    ];
    let rear_roll = (rear_rel[0] - rear_rel[1]) / 2.0;
    let (rear_scrub, rear_camber) = s.rear_roll_rates;
    aux.rear_camber = [rear_camber * rear_roll, -rear_camber * rear_roll];
    let rear_bar = p.arb_rear * (rear_rel[0] - rear_rel[1]) / p.track_rear.powi(2);
    for i in 0..2 {
        let c = 2 + i;
        let g = lever(s.corners[c]);
        let corner = &p.rear[i];
        m[(5 + i, 5 + i)] = corner.unsprung_mass;
        let rel_d = rear_rel_rate[i];
        let bar_force = if i == 0 { rear_bar } else { -rear_bar };
        let spring = s.loads[c] - corner.unsprung_mass * G
            + corner.wheel_rate * rear_rel[i]
            + corner.damping * rel_d
            + bar_force;
        let deflection =
            tyre::static_deflection(p.tyre_stiffness[c], s.loads[c]) + inp.road[c] - x[REAR + i];
        let fz = tyre::vertical_load(
            p.tyre_stiffness[c],
            p.tyre_damping,
            deflection,
            inp.road_rate[c] - x[NQ + REAR + i],
        );
        q[5 + i] += fz - corner.unsprung_mass * G - spring;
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

    // Handling: slip angles, tyre forces, yaw moment, overturning moments (seed eqs 46–50). The
    // contact points move with the body laterally at v + h_ra φ̇ (they sit h_ra below the roll
    // axis), and against the body by the suspension's scrub, ∂P_y/∂(travel) × the travel rate (the
    // same lateral motion the jacking forces below do work on). A contact patch at (x_i, y_i) thus
    // moves at (u − y_i r, v + h_ra φ̇ + x_i r + scrub_i), and its slip is the full kinematic one,
    // δ_i − atan of that velocity's direction (seed eq 46 is its small-angle form), with each
    // wheel's own forward speed, which sets the Ackermann geometry at tight radii. On this hot path
    // it is one atan of tan(δ_i − β_i) = (tan δ_i − tan β_i)/(1 + tan δ_i tan β_i), not atan2: the
    // forward speed is positive and |δ_i − β_i| < 90°.
    let arm = [
        p.cg_to_front,
        p.cg_to_front,
        p.cg_to_front - p.wheelbase,
        p.cg_to_front - p.wheelbase,
    ];
    let steer_tangent = [
        aux.heading[0].0 / aux.heading[0].1,
        aux.heading[1].0 / aux.heading[1].1,
        0.0,
        0.0,
    ];
    let camber_susp = [
        aux.camber[0],
        aux.camber[1],
        aux.rear_camber[0],
        aux.rear_camber[1],
    ];
    let drive = p.rolling_resistance * aux.fz.iter().sum::<f64>() / 2.0;
    let ground_v = x[V] + s.roll_axis_height * roll_rate;
    // The contact patches' lateral velocity against the body (ISO y): front, the knuckle's material
    // point at the contact moving with the arm and with the rack (the right corner's frame is
    // mirrored, its rack coordinate −s); rear, the twist beam's scrub per unit of roll travel
    // times the roll travel's rate.
    let rear_scrub_rate = rear_scrub * (rear_rel_rate[0] - rear_rel_rate[1]) / 2.0;
    let front_scrub = |k: &Pose, arm_rate: f64, side: f64| {
        side * (k.velocity(k.contact)[1] * arm_rate) + k.rack_velocity(k.contact)[1] * rack_rate
    };
    let scrub_rate = [
        aux.front[0].map_or(0.0, |k| front_scrub(&k, x[NQ + ARM], 1.0)),
        aux.front[1].map_or(0.0, |k| front_scrub(&k, x[NQ + ARM + 1], -1.0)),
        rear_scrub_rate,
        rear_scrub_rate,
    ];
    let mut yaw_moment = 0.0;
    let mut lateral = 0.0;
    let mut force_y = [0.0; 4];
    aux.overturning = [0.0; 2];
    let fx_of = |i: usize, fz: f64| if i < 2 { drive } else { 0.0 } - p.rolling_resistance * fz;
    let slip_and_inclination = |i: usize| {
        let axle = i / 2;
        let direction = (ground_v + arm[i] * x[R] + scrub_rate[i]) / (u - s.corners[i][1] * x[R]);
        let t = steer_tangent[i];
        let alpha = ((t - direction) / (1.0 + t * direction)).atan()
            + if axle == 1 {
                p.rear_roll_steer * phi
            } else {
                0.0
            }
            + p.roll_rate_slip[axle] * roll_rate / u;
        // Inclination to the road: body roll (left up) leans both wheel tops to the right.
        let gamma = if i % 2 == 0 {
            camber_susp[i] - phi
        } else {
            camber_susp[i] + phi
        };
        (alpha, gamma)
    };
    let slips = [0, 1, 2, 3].map(slip_and_inclination);
    // The front wheels' compliance steer and camber under their tyres' loads (§3.4).
    let solved = match &s.compliance {
        Some(c) => {
            let wheels = [0, 1].map(|i| {
                let (alpha, gamma) = slips[i];
                compliance_steer::Wheel {
                    alpha,
                    gamma,
                    fx: fx_of(i, aux.fz[i]),
                    fz: aux.fz[i],
                    heading: heading[i],
                }
            });
            let camber = [0, 1].map(|i| {
                p.tyres[i].camber_stiffness * tyre::in_contact(p.tyre_stiffness[i], aux.fz[i])
            });
            Some(compliance_steer::solve(
                c,
                &wheels,
                p.pneumatic_trail,
                camber,
                |i, a, g, fz| tyre_lateral(p, i, a, g, fz),
            ))
        }
        None => None,
    };
    aux.compliance_steer = solved.as_ref().map_or([0.0; 2], |c| c.steer);
    aux.compliance_camber = solved.as_ref().map_or([0.0; 2], |c| c.camber);
    aux.knuckle_loads = solved.as_ref().map_or([[0.0; 4]; 2], |c| c.loads);
    for i in 0..4 {
        let axle = i / 2;
        let (mut alpha, gamma) = slips[i];
        let mut turn = None;
        let fy = match (&solved, axle) {
            // The compliance solve's forces are the tyres' at the slip and inclination with the
            // compliance steer and camber.
            (Some(c), 0) => {
                alpha += c.steer[i];
                turn = Some(c.steer[i].sin_cos());
                c.force[i]
            }
            _ => tyre_lateral(p, i, alpha, gamma, aux.fz[i]).0,
        };
        let fx = fx_of(i, aux.fz[i]);
        // The road-wheel angles' sines and cosines are the steering cache's (the right corner's
        // is of −δ_fr), turned by the compliance steer; the rear wheels are straight.
        let (sd, cd) = match (axle, turn) {
            (0, None) => aux.heading[i],
            (0, Some((s_c, c_c))) => {
                let (sd, cd) = aux.heading[i];
                (sd * c_c + cd * s_c, cd * c_c - sd * s_c)
            }
            _ => (0.0, 1.0),
        };
        // The wheel's forces in vehicle axes; the aligning moment −t_p F_y acts in yaw.
        let (fx_v, fy_v) = (fx * cd - fy * sd, fx * sd + fy * cd);
        lateral += fy_v;
        yaw_moment += arm[i] * fy_v - s.corners[i][1] * fx_v - p.pneumatic_trail * fy;
        aux.overturning[axle] += p.overturning[axle] * fy;
        aux.slip[i] = alpha;
        aux.fy[i] = fy;
        aux.fx[i] = fx;
        force_y[i] = fy_v;
    }
    q[2] += aux.overturning[0] + aux.overturning[1];
    // The lateral forces at the ground: on the roll axis h_ra above them (the corner turning with
    // the body), and on each suspension's own motion (the jacking forces that carry the geometric
    // load transfer): front, in the tyre's work on the arm below; rear, the roll travel's scrub,
    // acting on both wheels and, through their travel, on the body.
    q[2] += s.roll_axis_height * force_y.iter().sum::<f64>();
    let rear_jack = rear_scrub * (force_y[2] + force_y[3]) / 2.0;
    q[5] += rear_jack;
    q[6] -= rear_jack;
    let (g_l, g_r) = (lever(s.corners[2]), lever(s.corners[3]));
    for a in 0..3 {
        q[a] -= rear_jack * (g_l[a] - g_r[a]);
    }
    q[8] += lateral - p.mass * u * x[R];
    q[9] += yaw_moment;

    // The tyre's whole force at the steered contact point and its aligning moment, on each knuckle:
    // their virtual work on the arm (the vertical load's, the jacking force's, and through the steer
    // the tie rod imposes as the arm moves, the kingpin moment's), and their moment about the
    // instantaneous steering axis (seed eqs 40–45 in 3-D), which the tie rod holds (tension t with
    // t·lever + M = 0). The rods' pulls on the rack along the vehicle's y are what the pinion
    // holds, and through it the steering wheel (virtual work: the torque is the rack force times
    // the rack travel per radian). In the mirrored right corner frame y and the sense of turning
    // flip.
    aux.rack_force = 0.0;
    for i in 0..2 {
        let Some(k) = &aux.front[i] else {
            continue;
        };
        let side = if i == 0 { 1.0 } else { -1.0 };
        let fy = side * aux.fy[i];
        let force = knuckle_force(heading[i], aux.fx[i], fy, aux.fz[i]);
        let aligning = -p.pneumatic_trail * fy;
        q[3 + i] += k.arm_work(force, aligning);
        let local = k.axis_moment(force, aligning);
        aux.kingpin_moment[i] = side * local;
        let (lever, n) = k.tie_rod();
        let tension = -local / lever;
        aux.tie_rod_force[i] = tension;
        aux.rack_force += side * tension * n[1];
    }
    let through_pinion = if at_stop { 0.0 } else { s.rack };
    let reflected = -aux.rack_force * through_pinion;
    aux.steering_torque = aux.rack_force * through_pinion;

    let a = solve_arrow(&m, &q);
    let mut dx = SVector::<f64, STATES>::zeros();
    for k in 0..NQ {
        dx[k] = x[NQ + k];
        dx[NQ + k] = a[k];
    }
    dx[V] = a[8];
    dx[R] = a[9];
    let psi = x[PATH + 2];
    let (sin_psi, cos_psi) = psi.sin_cos();
    dx[PATH] = u * cos_psi - x[V] * sin_psi;
    dx[PATH + 1] = u * sin_psi + x[V] * cos_psi;
    dx[PATH + 2] = x[R];
    if let SteerInput::Torque(t) = inp.steer {
        dx[SW] = omega_sw;
        dx[SW + 1] = p.steering.acceleration(t, reflected, omega_sw);
    }
    let on = if inp.measuring { 1.0 } else { 0.0 };
    dx[RMS] = on * a[0] * a[0];
    dx[RMS + 1] = on * a[7] * a[7];
    for (k, acceleration) in [a[0], a[7]].into_iter().enumerate() {
        let at = WK + k * comfort::STATES;
        let (dq, weighted) = comfort::wk(&x.as_slice()[at..at + comfort::STATES], acceleration);
        dx.as_mut_slice()[at..at + comfort::STATES].copy_from_slice(&dq);
        dx[WK_RMS + k] = on * weighted * weighted;
        aux.weighted[k] = weighted;
    }
    aux.accel.copy_from_slice(a.as_slice());
    aux.lateral_acceleration = a[8] + u * x[R];
    dx
}

/// Tyre `i`'s lateral force (ISO y of its wheel) at the slip `alpha` and the inclination to the
/// road `gamma` (top outboard positive on the left wheel's side convention of the corner) under the
/// load `fz`: the tyre law's force plus the camber thrust, both gone when the wheel leaves the road;
/// and its slope in `alpha`, N/rad.
fn tyre_lateral(p: &VehicleParams, i: usize, alpha: f64, gamma: f64, fz: f64) -> (f64, f64) {
    let tyre = &p.tyres[i];
    let camber_force = if i % 2 == 0 {
        tyre.camber_stiffness * gamma
    } else {
        -tyre.camber_stiffness * gamma
    };
    let (force, slope) = tyre.force_and_slope(p.tyre_model, alpha, fz);
    (
        force + camber_force * tyre::in_contact(p.tyre_stiffness[i], fz),
        slope,
    )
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
