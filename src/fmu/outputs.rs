//! The FMU's outputs as one typed value: every output row of the variable table names the field it
//! is read from (`<= o.tyre.load[2]`), as parameter rows name the model fields they feed, so the
//! adapter computes this struct once per communication point and the table's generated
//! `write_outputs` copies it into the store. No list of value references is kept by hand.
//! Corner arrays are fl, fr, rl, rr (tyres, road) or fl, fr (front) or rl, rr (rear).

use serde::{Deserialize, Serialize};

/// Body and ride.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Ride {
    /// Body heave at the sprung CG from static, m.
    pub heave: f64,
    /// Pitch, rad.
    pub pitch: f64,
    /// Heave, pitch and roll accelerations.
    pub acceleration: [f64; 3],
    /// Seat vertical acceleration, m/s².
    pub seat_acceleration: f64,
    /// Running RMS of the sprung-mass and seat accelerations since the measurement start.
    pub rms: [f64; 2],
    /// The same of the Wk-weighted accelerations.
    pub wk_rms: [f64; 2],
    /// The Wk-weighted accelerations themselves.
    pub wk: [f64; 2],
    /// Stationary Wk RMS on the ISO 8608 road (sprung mass, seat), from the linearisation.
    pub wk_rms_spectral: [f64; 2],
    /// Largest stationary dynamic-load RMS over the static load.
    pub dynamic_load_spectral: f64,
}

/// Tyres fl, fr, rl, rr.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Tyres {
    /// Vertical loads, N.
    pub load: [f64; 4],
    /// Deflections, m.
    pub deflection: [f64; 4],
    /// Slip angles, rad.
    pub slip: [f64; 4],
    /// Lateral forces, N.
    pub lateral_force: [f64; 4],
}

/// Front (Macpherson) corners fl, fr, relative to the body.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Front {
    /// Control-arm rotation Ω, rad.
    pub arm: [f64; 2],
    /// Strut compression from static, m.
    pub strut: [f64; 2],
    /// Strut compression rate, m/s.
    pub strut_rate: [f64; 2],
    /// Wheel-centre travel (up), m.
    pub travel: [f64; 2],
    /// Camber change, rad.
    pub camber: [f64; 2],
    /// Contact-point lateral movement, m.
    pub track: [f64; 2],
    /// Wheel-centre recession: its movement forward against the design position, m.
    pub recession: [f64; 2],
    /// Anti-dive, %.
    pub anti_dive: [f64; 2],
    /// Anti-lift, %.
    pub anti_lift: [f64; 2],
    /// Motion ratio.
    pub motion_ratio: [f64; 2],
    /// Kingpin inclination, rad.
    pub inclination: [f64; 2],
    /// Scrub radius, m.
    pub scrub: [f64; 2],
    /// Caster, rad.
    pub caster: [f64; 2],
    /// Caster trail, m.
    pub caster_trail: [f64; 2],
    /// Front roll-centre height, m.
    pub roll_centre: f64,
    /// Compliance steer (vehicle z, left positive), rad.
    pub compliance_steer: [f64; 2],
    /// Compliance camber (top outboard positive), rad.
    pub compliance_camber: [f64; 2],
}

/// One compliant joint, vehicle axes (ISO 8855: x forward, y left, z up).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    /// Its point on the arm or the strut against the body's, m.
    pub deflection: [f64; 3],
    /// The force it passes to the body, N.
    pub force: [f64; 3],
}

/// One front corner's compliant parts, vehicle axes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct CornerCompliance {
    /// The wheel centre's movement from its static position under the change of the tyre's loads, m.
    pub wheel_centre: [f64; 3],
    /// The lower arm's front bushing.
    pub lca_front: Joint,
    /// The lower arm's rear bushing.
    pub lca_rear: Joint,
    /// The strut's top mount.
    pub top_mount: Joint,
}

/// The front axle's compliant parts (docs/model.md §3.4).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Compliance {
    /// Front left.
    pub fl: CornerCompliance,
    /// Front right.
    pub fr: CornerCompliance,
    /// The rack housing's displacement along y (left positive), m.
    pub rack_deflection: f64,
    /// The rack mounting's force on the body along y, N.
    pub rack_force: f64,
}

/// Rear (twist-beam) corners rl, rr.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Rear {
    /// Wheel travel against the body (up), m.
    pub travel: [f64; 2],
    /// Camber change in roll, rad.
    pub camber: [f64; 2],
    /// Contact-point lateral movement (outboard positive), m.
    pub track: [f64; 2],
    /// Rear roll-centre height, m.
    pub roll_centre: f64,
}

/// Steering.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Steering {
    /// Road-wheel angles fl, fr, rad.
    pub road_wheel_angle: [f64; 2],
    /// Steering-wheel angle acting, rad.
    pub wheel_angle: f64,
    /// Steering-wheel rate, rad/s.
    pub wheel_rate: f64,
    /// Kingpin moments fl, fr, N m.
    pub kingpin_moment: [f64; 2],
    /// Steering-wheel torque to hold the wheels, N m.
    pub wheel_torque: f64,
    /// Camber from steer fl, fr, rad.
    pub camber_from_steer: [f64; 2],
    /// Front-axle lift from the steering geometry, m.
    pub lift: f64,
    /// Toe-in fl, fr, rad.
    pub toe: [f64; 2],
    /// Bump steer fl, fr, rad/m.
    pub bump_steer: [f64; 2],
    /// Bump steer fl less fr, rad/m.
    pub bump_steer_difference: f64,
    /// Roll steer fl, fr, rad/rad.
    pub roll_steer: [f64; 2],
    /// Instantaneous ratio fl, fr.
    pub ratio: [f64; 2],
    /// Tie-rod tension fl, fr, N.
    pub tie_rod_force: [f64; 2],
    /// Force on the rack from the pinion, towards the left, N.
    pub rack_force: f64,
    /// Ackermann percentage.
    pub ackermann: f64,
}

/// Handling and path.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Handling {
    /// Yaw rate, rad/s.
    pub yaw_rate: f64,
    /// Lateral acceleration, m/s².
    pub lateral_acceleration: f64,
    /// Lateral velocity, m/s.
    pub lateral_velocity: f64,
    /// Sideslip at the CG, rad.
    pub sideslip: f64,
    /// Roll angle, rad.
    pub roll: f64,
    /// Roll rate, rad/s.
    pub roll_rate: f64,
    /// Overturning moments front, rear, N m.
    pub overturning: [f64; 2],
    /// Lateral load transfer ratio.
    pub load_transfer: f64,
    /// Path x, y (m) and heading (rad).
    pub path: [f64; 3],
    /// Distance travelled, m.
    pub distance: f64,
    /// Road heights under fl, fr, rl, rr, m.
    pub road: [f64; 4],
}

/// The online test metrics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// ISO 3888-1 cones touched so far.
    pub cones_hit: f64,
    /// Largest |a_y| so far, m/s².
    pub peak_lateral_acceleration: f64,
    /// Largest |load transfer ratio| so far.
    pub peak_load_transfer: f64,
    /// Steering release: the steering-wheel angle now, rad (0 before the release).
    pub residual_angle: f64,
    /// Steering release: time to 10 % of the released angle, s (−1 until then).
    pub return_time: f64,
    /// Straight pull: holding torque (N m), lateral drift (m), heading drift (rad).
    pub pull: [f64; 3],
}

/// Every output of the FMU.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// Body and ride.
    pub ride: Ride,
    /// Tyres.
    pub tyre: Tyres,
    /// Front corners.
    pub front: Front,
    /// Rear corners.
    pub rear: Rear,
    /// Steering.
    pub steering: Steering,
    /// Handling and path.
    pub handling: Handling,
    /// Online metrics.
    pub metrics: Metrics,
    /// The front axle's compliant parts.
    pub compliance: Compliance,
}
