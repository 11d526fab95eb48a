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
//! | 39–42 | α′_fl … α′_rr | the tyres' lagged slip angles from their static values (relaxation length) |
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
use crate::model::corner::{Pose, camber};
use crate::model::ground_forces;
use crate::model::lanes::Pair;
use crate::model::linear_handling::G;
use crate::model::macpherson::{FrontCorner, RowState, rows_of};
use crate::model::statics::{Statics, wheel_heading};
use crate::model::steering::Steering;
use crate::model::twist_beam::TwistBeam;
use crate::model::tyre::{self, TyreLateral, TyreModel};

/// Length of the state vector.
pub const STATES: usize = 43;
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
/// The tyres' lagged slip angles fl, fr, rl, rr (`LAG + i`), from the slip each has at rest
/// (`Statics::rest_slip`): the slip their lateral force answers to (docs/model.md §5).
pub const LAG: usize = WK_RMS + 2;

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
    1e-4, 1e-4, 1e-4, 1e-4, // lagged slips, 0.1 mrad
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
    /// Both front corners' poses as a pair, fl and fr in its lanes (none before the first
    /// evaluation): the derivative reads them two-wide, and only the outputs split them into the
    /// corners' own ([`Aux::front_poses`]). A pose is 57 numbers; splitting it at every
    /// derivative call took 2 % of the lane change's instructions.
    pub front: Option<Pose<Pair>>,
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

impl Aux {
    /// The front corners' own poses fl, fr, split from the pair the derivative left.
    pub fn front_poses(&self) -> Option<[Pose; 2]> {
        self.front.as_ref().map(Pose::split)
    }
}

/// What one evaluation reads: the car, what its parameters fix, the state and the inputs.
pub(crate) struct At<'a> {
    pub p: &'a VehicleParams,
    pub s: &'a Statics,
    pub x: &'a SVector<f64, STATES>,
    pub inp: &'a Inputs,
}

/// The equations of motion M a = Q as they are assembled, over the NA accelerations.
pub(crate) struct Equations {
    pub m: SMatrix<f64, NA, NA>,
    pub q: SVector<f64, NA>,
}

/// The levers of a body point at (x, y) from the CG: heave, pitch (nose down) and roll.
pub(crate) fn lever(c: [f64; 2]) -> [f64; 3] {
    [1.0, -c[0], c[1]]
}

/// The body point's vertical displacement (`base` = 0) or velocity (`base` = NQ) from its levers.
pub(crate) fn body_point(x: &SVector<f64, STATES>, g: &[f64; 3], base: usize) -> f64 {
    g[0] * x[base] + g[1] * x[base + 1] + g[2] * x[base + 2]
}

/// The rates of the path X, Y and heading ψ (`PATH`…) at the state `x` and forward speed `u`: the
/// body's velocity (u, v) turned into the ground's axes, and the yaw rate.
pub fn path_rate(x: &SVector<f64, STATES>, u: f64) -> [f64; 3] {
    let (sin_psi, cos_psi) = libm::sincos(x[PATH + 2]);
    [
        u * cos_psi - x[V] * sin_psi,
        u * sin_psi + x[V] * cos_psi,
        x[R],
    ]
}

/// ẋ at state `x` with inputs `inp`; `aux` receives the quantities the outputs need. The rows are
/// assembled part by part: the body, the front corners, the rear corners, the seat, the tyres'
/// forces at the ground and their slips' lag (`ground_forces`), then the steering's loads and the
/// state's rates.
pub fn derivative(
    p: &VehicleParams,
    s: &Statics,
    x: &SVector<f64, STATES>,
    inp: &Inputs,
    aux: &mut Aux,
) -> SVector<f64, STATES> {
    let at = At { p, s, x, inp };
    let mut eq = Equations {
        m: SMatrix::zeros(),
        q: SVector::zeros(),
    };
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
    body(&at, &mut eq);
    let rack_rate = if at_stop { 0.0 } else { s.rack * omega_sw };
    let heading = front_corners(&at, rack, rack_rate, &mut eq, aux);
    let rear_rel_rate = rear_corners(&at, &mut eq, aux);
    seat(&at, &mut eq);
    let lag_rate = ground_forces::tyres(&at, heading, rack_rate, rear_rel_rate, &mut eq, aux);
    let reflected = ground_forces::steering_loads(&at, heading, at_stop, &mut eq, aux);
    let mut dx = rates(&at, &eq, omega_sw, reflected, aux);
    dx.fixed_rows_mut::<4>(LAG).copy_from_slice(&lag_rate);
    dx
}

/// The body's rows: its inertia (about the sprung CG; roll about the roll axis through the roll
/// centres), the lateral/yaw coupling and its weight. The unsprung masses turn with the body in
/// roll at their wheel-centre height: their lateral inertia reaches the roll equation on the lever
/// r_w − h_ra.
fn body(at: &At<'_>, eq: &mut Equations) {
    let (p, s, x) = (at.p, at.s, at.x);
    let (m, q) = (&mut eq.m, &mut eq.q);
    let u = at.inp.speed;
    let phi = x[ROLL];
    let roll_lever = s.sprung_mass * s.roll_arm + s.unsprung_roll_lever;
    for (a, row) in s.body_block.iter().enumerate() {
        for (b, v) in row.iter().enumerate() {
            m[(a, b)] = *v;
        }
    }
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
    q[2] += roll_lever * (G * libm::sin(phi) + u * x[R]);
}

/// The body rows' block of the mass matrix (heave, pitch, roll; [`body`]'s inertia) with the front
/// wheels' unsprung masses on their levers, which the state does not change: worked out once, with
/// [`Statics`].
pub(crate) fn body_block(p: &VehicleParams, s: &Statics) -> [[f64; 3]; 3] {
    let mut m = [[0.0; 3]; 3];
    m[0][0] = s.body_mass;
    m[1][1] = p.pitch_inertia;
    m[2][2] = p.roll_inertia + s.sprung_mass * s.roll_arm.powi(2) + s.unsprung_roll_inertia;
    for i in 0..2 {
        let g = lever(s.corners[i]);
        for a in 0..3 {
            for b in 0..3 {
                m[a][b] += p.front[i].unsprung_mass * g[a] * g[b];
            }
        }
    }
    m
}

/// The front corners' rows: the Macpherson rows (Lagrangian, `macpherson::CornerDynamics::rows`)
/// on the 3-D mechanism, the inner tie-rod joints moving with the rack (`rack`, `rack_rate` at the
/// left corner: outboard on the left, inboard on the right), and the front anti-roll bar. Returns
/// each wheel's heading in its own corner frame as (sin, cos).
fn front_corners(
    at: &At<'_>,
    rack: f64,
    rack_rate: f64,
    eq: &mut Equations,
    aux: &mut Aux,
) -> [(f64, f64); 2] {
    let (p, s, x, inp) = (at.p, at.s, at.x, at.inp);
    let (m, q) = (&mut eq.m, &mut eq.q);
    let mut travel = [0.0; 2];
    let mut jz = [0.0; 2];
    let mut heading = [(0.0, 1.0); 2];
    let g = [0, 1].map(|i| lever(s.corners[i]));
    // Both corners at once; the right corner's frame is the mirror image: its rack travel is −s.
    let pair = &*aux
        .front
        .insert(s.front_pair.solve_pair([x[ARM], x[ARM + 1]], [rack, -rack]));
    let both = |f: &dyn Fn(usize) -> f64| Pair::new([f(0), f(1)]);
    let rows = rows_of(
        &s.front_rows,
        pair,
        &RowState {
            lambda_free: Pair::new(s.lambda_free),
            rest_contact: both(&|i| s.rest[i].contact[2]),
            omega_rate: Pair::new([x[NQ + ARM], x[NQ + ARM + 1]]),
            rack_rate: Pair::new([rack_rate, -rack_rate]),
            body: (
                both(&|i| body_point(x, &g[i], 0)),
                both(&|i| body_point(x, &g[i], NQ)),
            ),
            road: (both(&|i| inp.road[i]), both(&|i| inp.road_rate[i])),
        },
    )
    .split();
    let contact_rate = pair.velocity(pair.contact);
    for i in 0..2 {
        let (g, rows) = (g[i], rows[i]);
        let spin = Pair::lane3(pair.spin, i);
        for a in 0..3 {
            m[(a, 3 + i)] += rows.coupling * g[a];
            m[(3 + i, a)] += rows.coupling * g[a];
            q[a] += (rows.body_force + rows.tyre_load) * g[a];
        }
        m[(3 + i, 3 + i)] = rows.arm_mass;
        q[3 + i] += rows.arm_force;
        // The bar acts on the contact-point travel, so that it adds exactly its K to the roll stiffness.
        travel[i] = pair.contact[2].lanes()[i] - s.rest[i].contact[2];
        jz[i] = contact_rate[2].lanes()[i];
        aux.fz[i] = rows.tyre_load;
        aux.tyre_deflection[i] = rows.tyre_deflection;
        aux.camber[i] = camber(spin);
        heading[i] = wheel_heading(spin);
    }
    // Road-wheel angles in vehicle axes (left positive; the right corner's frame is the mirror),
    // as (sin, cos): the angles themselves are only read at the outputs.
    aux.heading = [heading[0], (-heading[1].0, heading[1].1)];
    // Front anti-roll bar: V = ½ K ((s_l − s_r)/t)².
    let bar = p.arb_front * (travel[0] - travel[1]) / s.track.powi(2);
    q[3] -= bar * jz[0];
    q[4] += bar * jz[1];
    heading
}

/// The rear corners' rows: wheel travel against the body, tyre; the twist beam's camber and
/// lateral scrub follow the roll part of the travel, ρ = ±(s_l − s_r)/2. Returns the wheels'
/// travel rates against the body.
fn rear_corners(at: &At<'_>, eq: &mut Equations, aux: &mut Aux) -> [f64; 2] {
    let (p, s, x, inp) = (at.p, at.s, at.x, at.inp);
    let (m, q) = (&mut eq.m, &mut eq.q);
    let rear_rel = [
        x[REAR] - body_point(x, &lever(s.corners[2]), 0),
        x[REAR + 1] - body_point(x, &lever(s.corners[3]), 0),
    ];
    let rear_rel_rate = [
        x[NQ + REAR] - body_point(x, &lever(s.corners[2]), NQ),
        x[NQ + REAR + 1] - body_point(x, &lever(s.corners[3]), NQ),
    ];
    let rear_roll = (rear_rel[0] - rear_rel[1]) / 2.0;
    let (_, rear_camber) = s.rear_roll_rates;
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
    rear_rel_rate
}

/// The seat's row: the seat on its cushion, reacting on the body.
fn seat(at: &At<'_>, eq: &mut Equations) {
    let (p, x) = (at.p, at.x);
    let (m, q) = (&mut eq.m, &mut eq.q);
    let gs = lever(p.seat_position);
    m[(7, 7)] = p.seat_mass;
    let cushion = p.seat_mass * G
        + p.seat_stiffness * (body_point(x, &gs, 0) - x[SEAT])
        + p.seat_damping * (body_point(x, &gs, NQ) - x[NQ + SEAT]);
    q[7] += cushion - p.seat_mass * G;
    for a in 0..3 {
        q[a] -= cushion * gs[a];
    }
}

/// The state's rates from the accelerations M⁻¹Q: the coordinates', the path's, the free steering
/// column's (`reflected` the torque the rack passes back), the ride integrals' and the Wk filters'.
fn rates(
    at: &At<'_>,
    eq: &Equations,
    omega_sw: f64,
    reflected: f64,
    aux: &mut Aux,
) -> SVector<f64, STATES> {
    let (p, x, inp) = (at.p, at.x, at.inp);
    let u = inp.speed;
    let a = solve_arrow(&eq.m, &eq.q);
    let mut dx = SVector::<f64, STATES>::zeros();
    for k in 0..NQ {
        dx[k] = x[NQ + k];
        dx[NQ + k] = a[k];
    }
    dx[V] = a[8];
    dx[R] = a[9];
    dx.fixed_rows_mut::<3>(PATH)
        .copy_from_slice(&path_rate(x, u));
    if let SteerInput::Torque(t) = inp.steer {
        dx[SW] = omega_sw;
        dx[SW + 1] = p.steering.acceleration(t, reflected, omega_sw);
    }
    let on = if inp.measuring { 1.0 } else { 0.0 };
    dx[RMS] = on * a[0] * a[0];
    dx[RMS + 1] = on * a[7] * a[7];
    // The body's and the seat's Wk filters side by side, one in each lane.
    const N: usize = comfort::STATES;
    let q = std::array::from_fn(|j| Pair::new([x[WK + j], x[WK + N + j]]));
    let (dq, weighted) = comfort::wk(&q, Pair::new([a[0], a[7]]));
    for (j, rate) in dq.iter().enumerate() {
        [dx[WK + j], dx[WK + N + j]] = rate.lanes();
    }
    for (k, weighted) in weighted.lanes().into_iter().enumerate() {
        dx[WK_RMS + k] = on * weighted * weighted;
        aux.weighted[k] = weighted;
    }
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
        let q = SVector::<f64, NA>::from_fn(|i, _| libm::sin(i as f64 + 1.0));
        let lu = m.lu().solve(&q).unwrap_or_else(|| panic!("singular"));
        let arrow = solve_arrow(&m, &q);
        assert!((lu - arrow).norm() < 1e-12, "{lu} vs {arrow}");
    }
}
