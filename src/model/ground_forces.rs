//! The tyres' forces on the coupled model (docs/model.md §4, §3.4, §5): each contact patch's slip
//! and inclination and the lag of the slip its force answers to, the front wheels' compliance
//! steer solved with their lateral forces, the forces in vehicle axes with the yaw, roll and
//! jacking moments they make, and the loads the front knuckles pass to the tie rods, the rack and
//! the steering wheel. Rows of
//! [`crate::model::vehicle::derivative`].

use crate::model::compliance_steer;
use crate::model::lanes::Pair;
use crate::model::statics::knuckle_force;
use crate::model::tyre;
use crate::model::vehicle::{ARM, At, Equations, LAG, NQ, R, ROLL, V, VehicleParams, lever};

/// The tyres' forces at the ground and their rows (seed eqs 46–50): slip angles, tyre forces,
/// yaw moment, overturning moments and the jacking forces; `heading` the front wheels' in their corner
/// frames (sin, cos), `rack_rate` the rack's at the left corner, `rear_rel_rate` the rear wheels'
/// travel rates against the body. Returns the rates of the lagged slips (`vehicle::LAG`).
pub(crate) fn tyres(
    at: &At<'_>,
    heading: [(f64, f64); 2],
    rack_rate: f64,
    rear_rel_rate: [f64; 2],
    eq: &mut Equations,
    aux: &mut crate::model::vehicle::Aux,
) -> [f64; 4] {
    let (p, s, x) = (at.p, at.s, at.x);
    let q = &mut eq.q;
    let u = at.inp.speed;
    let arm = arms(p);
    let drive = p.rolling_resistance * aux.fz.iter().sum::<f64>() / 2.0;
    let mut yaw_moment = 0.0;
    let mut lateral = 0.0;
    let mut force_y = [0.0; 4];
    let mut lag_rate = [0.0; 4];
    aux.overturning = [0.0; 2];
    let fx_of = |i: usize, fz: f64| if i < 2 { drive } else { 0.0 } - p.rolling_resistance * fz;
    let slips = slips(at, rack_rate, rear_rel_rate, aux);
    // With a relaxation length the force answers to the lagged slip α′ (a state), not to the
    // wheel's: the force no longer depends on the compliance steer at this instant (slope 0 in α).
    let lagged = [0, 1, 2, 3]
        .map(|i| (p.tyres[i].relaxation_length > 0.0).then(|| s.rest_slip[i] + x[LAG + i]));
    let lateral_at = |i: usize, alpha: f64, gamma: f64, fz: f64| match lagged[i] {
        Some(lag) => (tyre_lateral_force(p, i, lag, gamma, fz), 0.0),
        None => tyre_lateral(p, i, alpha, gamma, fz),
    };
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
                lagged[0].is_some() && lagged[1].is_some(),
                lateral_at,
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
                turn = Some(libm::sincos(c.steer[i]));
                c.force[i]
            }
            _ => lateral_at(i, alpha, gamma, aux.fz[i]).0,
        };
        // First-order lag over the distance rolled (Pacejka 2006, ch. 7): dα′/dt = (u/σ)(α − α′).
        if let Some(lag) = lagged[i] {
            lag_rate[i] = u / p.tyres[i].relaxation_length * (alpha - lag);
        }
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
    let rear_jack = s.rear_roll_rates.0 * (force_y[2] + force_y[3]) / 2.0;
    q[5] += rear_jack;
    q[6] -= rear_jack;
    let (g_l, g_r) = (lever(s.corners[2]), lever(s.corners[3]));
    for a in 0..3 {
        q[a] -= rear_jack * (g_l[a] - g_r[a]);
    }
    q[8] += lateral - p.mass * u * x[R];
    q[9] += yaw_moment;
    lag_rate
}

/// Each wheel's x from the CG (front positive): the lever of its lateral force in yaw.
fn arms(p: &VehicleParams) -> [f64; 4] {
    [
        p.cg_to_front,
        p.cg_to_front,
        p.cg_to_front - p.wheelbase,
        p.cg_to_front - p.wheelbase,
    ]
}

/// Each tyre's slip angle and inclination to the road (fl, fr, rl, rr), rad.
fn slips(
    at: &At<'_>,
    rack_rate: f64,
    rear_rel_rate: [f64; 2],
    aux: &crate::model::vehicle::Aux,
) -> [(f64, f64); 4] {
    let (p, s, x) = (at.p, at.s, at.x);
    let u = at.inp.speed;
    let (phi, roll_rate) = (x[ROLL], x[NQ + ROLL]);
    // The contact points move with the body laterally at v + h_ra φ̇ (they sit h_ra below the roll
    // axis), and against the body by the suspension's scrub, ∂P_y/∂(travel) × the travel rate (the
    // same lateral motion the jacking forces below do work on). A contact patch at (x_i, y_i) thus
    // moves at (u − y_i r, v + h_ra φ̇ + x_i r + scrub_i), and its slip is the full kinematic one,
    // δ_i − atan of that velocity's direction (seed eq 46 is its small-angle form), with each
    // wheel's own forward speed, which sets the Ackermann geometry at tight radii. On this hot path
    // it is one atan of tan(δ_i − β_i) = (tan δ_i − tan β_i)/(1 + tan δ_i tan β_i), not atan2: the
    // forward speed is positive and |δ_i − β_i| < 90°.
    let arm = arms(p);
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
    let ground_v = x[V] + s.roll_axis_height * roll_rate;
    // The contact patches' lateral velocity against the body (ISO y): front, the knuckle's material
    // point at the contact moving with the arm and with the rack (the right corner's frame is
    // mirrored, its rack coordinate −s); rear, the twist beam's scrub per unit of roll travel
    // times the roll travel's rate.
    let rear_scrub = s.rear_roll_rates.0;
    let rear_scrub_rate = rear_scrub * (rear_rel_rate[0] - rear_rel_rate[1]) / 2.0;
    let front_scrub = aux.front.as_ref().map_or([0.0; 2], |k| {
        let (arm, rack) = (k.velocity(k.contact)[1], k.rack_velocity(k.contact)[1]);
        [(0, 1.0), (1, -1.0)].map(|(i, side)| {
            side * (arm.lanes()[i] * x[NQ + ARM + i]) + rack.lanes()[i] * rack_rate
        })
    });
    let scrub_rate = [
        front_scrub[0],
        front_scrub[1],
        rear_scrub_rate,
        rear_scrub_rate,
    ];
    let slip_and_inclination = |i: usize| {
        let axle = i / 2;
        let direction = (ground_v + arm[i] * x[R] + scrub_rate[i]) / (u - s.corners[i][1] * x[R]);
        let t = steer_tangent[i];
        let alpha = libm::atan((t - direction) / (1.0 + t * direction))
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
    [0, 1, 2, 3].map(slip_and_inclination)
}

/// The tyre's whole force at the steered contact point and its aligning moment on each knuckle,
/// through the tie rods to the rack and the pinion (`at_stop`: the rack on its stop holds them).
/// Returns the torque the rack reflects to the steering column.
pub(crate) fn steering_loads(
    at: &At<'_>,
    heading: [(f64, f64); 2],
    at_stop: bool,
    eq: &mut Equations,
    aux: &mut crate::model::vehicle::Aux,
) -> f64 {
    let (p, s) = (at.p, at.s);
    let q = &mut eq.q;
    // The tyre's whole force at the steered contact point and its aligning moment, on each knuckle:
    // their virtual work on the arm (the vertical load's, the jacking force's, and through the steer
    // the tie rod imposes as the arm moves, the kingpin moment's), and their moment about the
    // instantaneous steering axis (seed eqs 40–45 in 3-D), which the tie rod holds (tension t with
    // t·lever + M = 0). The rods' pulls on the rack along the vehicle's y are what the pinion
    // holds, and through it the steering wheel (virtual work: the torque is the rack force times
    // the rack travel per radian). In the mirrored right corner frame y and the sense of turning
    // flip.
    aux.rack_force = 0.0;
    if let Some(k) = aux.front.as_ref() {
        // Both corners at once (each lane its corner's, in its own frame).
        const SIDE: [f64; 2] = [1.0, -1.0];
        let fy = [0, 1].map(|i| SIDE[i] * aux.fy[i]);
        let force = [0, 1].map(|i| knuckle_force(heading[i], aux.fx[i], fy[i], aux.fz[i]));
        let force = [0, 1, 2].map(|c| Pair::new([force[0][c], force[1][c]]));
        let aligning = Pair::new(fy.map(|f| -p.pneumatic_trail * f));
        let work = k.arm_work(force, aligning).lanes();
        let local = k.axis_moment(force, aligning);
        let (lever, n) = k.tie_rod();
        let tension = (-local / lever).lanes();
        let (local, n) = (local.lanes(), n[1].lanes());
        for i in 0..2 {
            q[3 + i] += work[i];
            aux.kingpin_moment[i] = SIDE[i] * local[i];
            aux.tie_rod_force[i] = tension[i];
            aux.rack_force += SIDE[i] * tension[i] * n[i];
        }
    }
    let through_pinion = if at_stop { 0.0 } else { s.rack };
    aux.steering_torque = aux.rack_force * through_pinion;
    -aux.rack_force * through_pinion
}

/// Tyre `i`'s lateral force (ISO y of its wheel) at the slip `alpha` and the inclination to the
/// road `gamma` (top outboard positive on the left wheel's side convention of the corner) under the
/// load `fz`: the tyre law's force plus the camber thrust, both gone when the wheel leaves the road;
/// and its slope in `alpha`, N/rad.
pub(crate) fn tyre_lateral(
    p: &VehicleParams,
    i: usize,
    alpha: f64,
    gamma: f64,
    fz: f64,
) -> (f64, f64) {
    let (force, slope) = p.tyres[i].force_and_slope(p.tyre_model, alpha, fz);
    (force + camber_thrust(p, i, gamma, fz), slope)
}

/// [`tyre_lateral`]'s force alone.
fn tyre_lateral_force(p: &VehicleParams, i: usize, alpha: f64, gamma: f64, fz: f64) -> f64 {
    p.tyres[i].force(p.tyre_model, alpha, fz) + camber_thrust(p, i, gamma, fz)
}

/// Tyre `i`'s camber thrust at the inclination `gamma` under the load `fz` (gone in the air).
fn camber_thrust(p: &VehicleParams, i: usize, gamma: f64, fz: f64) -> f64 {
    let tyre = &p.tyres[i];
    let thrust = if i % 2 == 0 {
        tyre.camber_stiffness * gamma
    } else {
        -tyre.camber_stiffness * gamma
    };
    thrust * tyre::in_contact(p.tyre_stiffness[i], fz)
}
