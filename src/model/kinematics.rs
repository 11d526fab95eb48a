//! A kinematics-and-compliance (K&C) analysis of the front axle (docs/model.md §3.3), as a suspension
//! rig runs it with the body held: parallel wheel travel ±80 mm, opposite wheel travel for ±4° of
//! body roll, and a steering sweep from lock to lock at the design position. Each point gives what a
//! chassis engineer reads off the rig: toe, camber, the steering axis' caster, inclination, scrub
//! and trail, the contact points' track change, the roll-centre heights, the wheel rate, bump steer,
//! roll steer, the ratio and the Ackermann percentage and error.

use crate::model::ParameterError;
use crate::model::corner::{Corner, Pose};
use crate::model::statics::Statics;
use crate::model::vehicle::VehicleParams;

/// The three rig tests.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Test {
    /// Both wheels up together: the input is the wheel-centre travel, m.
    ParallelTravel,
    /// Left wheel down and right wheel up, as the body rolls right side down: the input is the
    /// roll angle, rad (each contact point moves t/2 sin φ against the body).
    Roll,
    /// The steering wheel turned at the design position: the input is its angle, rad.
    Steer,
}

impl Test {
    /// The name used in files.
    pub fn name(self) -> &'static str {
        match self {
            Test::ParallelTravel => "parallel_travel",
            Test::Roll => "roll",
            Test::Steer => "steer",
        }
    }
}

/// One rig position and its readings; pairs are front-left, front-right.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reading {
    /// Which test.
    pub test: Test,
    /// The test's input (m, rad or rad, see [`Test`]).
    pub input: f64,
    /// Wheel-centre travel against the body (up), m.
    pub travel: [f64; 2],
    /// Toe-in (ISO 8855), rad.
    pub toe: [f64; 2],
    /// Camber against the body, top outboard positive, rad.
    pub camber: [f64; 2],
    /// Caster, rad.
    pub caster: [f64; 2],
    /// Kingpin inclination, rad.
    pub inclination: [f64; 2],
    /// Scrub radius, m.
    pub scrub: [f64; 2],
    /// Caster trail, m.
    pub trail: [f64; 2],
    /// Contact point's lateral movement against the design position (outboard), m.
    pub track: [f64; 2],
    /// Wheel centre's movement forward against the design position (negative: recession), m.
    pub recession: [f64; 2],
    /// Anti-dive, % (brakes at the contact patch, `vehicle.front_brake_fraction` on the front).
    pub anti_dive: [f64; 2],
    /// Anti-lift in traction, % (front-wheel drive through the wheel centre).
    pub anti_lift: [f64; 2],
    /// Front kinematic roll-centre height, m.
    pub roll_centre_front: f64,
    /// Rear kinematic roll-centre height (the twist beam at the same travel or roll), m.
    pub roll_centre_rear: f64,
    /// Vertical wheel rate at the contact point, N/m (spring and preload through the linkage).
    pub wheel_rate: [f64; 2],
    /// Bump steer, rad/m.
    pub bump_steer: [f64; 2],
    /// Roll steer, rad/rad.
    pub roll_steer: [f64; 2],
    /// Instantaneous ratio, steering-wheel over road-wheel angle.
    pub ratio: [f64; 2],
    /// Ackermann percentage.
    pub ackermann: f64,
    /// Ackermann error of the outer wheel, rad.
    pub ackermann_error: f64,
}

/// The arm rotation at which `height` of the corner's pose (rack centred) has risen by `rise`
/// from the design position (Newton's method on the closed form, with the height's own rate).
fn arm_for(corner: &Corner, rise: f64, height: impl Fn(&Pose) -> (f64, f64)) -> f64 {
    let base = height(&corner.solve(0.0, 0.0)).0;
    let mut omega = 0.0;
    for _ in 0..40 {
        let (z, rate) = height(&corner.solve(omega, 0.0));
        let step = (z - base - rise) / rate;
        omega -= step;
        if step.abs() < 1e-15 {
            break;
        }
    }
    omega
}

/// The full K&C analysis of `p`: 33 points of parallel travel (−80 … +80 mm), 33 of roll (−4° …
/// +4°) and 41 of steer (lock to lock).
pub fn analyse(p: &VehicleParams) -> Result<Vec<Reading>, ParameterError> {
    let s = p.statics()?;
    let corner = [0, 1].map(|i| s.front_dynamics(i).corner);
    let mut out = Vec::new();
    for j in -16..=16 {
        let z = f64::from(j) * 0.005;
        let omega = [0, 1].map(|i| {
            arm_for(&corner[i], z, |k| {
                (k.wheel_centre[2], k.velocity(k.wheel_centre)[2])
            })
        });
        out.push(reading(p, &s, Test::ParallelTravel, z, omega, 0.0));
    }
    for j in -16..=16 {
        let phi = (f64::from(j) * 0.25).to_radians();
        // Roll φ about the centre plane lifts each contact point by its distance from it.
        let rise = [0, 1].map(|i| s.corners[i][1] * phi.sin());
        let contact = |k: &Pose| (k.contact[2], k.velocity(k.contact)[2]);
        let omega = [
            arm_for(&corner[0], -rise[0], contact),
            arm_for(&corner[1], -rise[1], contact),
        ];
        out.push(reading(p, &s, Test::Roll, phi, omega, 0.0));
    }
    let lock = p.steering.lock();
    for j in -20..=20 {
        let theta = lock * f64::from(j) / 20.0;
        out.push(reading(p, &s, Test::Steer, theta, [0.0; 2], theta));
    }
    Ok(out)
}

fn reading(
    p: &VehicleParams,
    s: &Statics,
    test: Test,
    input: f64,
    omega: [f64; 2],
    theta: f64,
) -> Reading {
    let k = [0, 1].map(|i| s.front_wheel(i, omega[i], theta));
    let rest = s.rest();
    let steer = s.steering_kinematics_at(&k, theta);
    let angles = k.map(|k| k.axis_angles());
    let mut r = Reading {
        test,
        input,
        travel: [0, 1].map(|i| k[i].wheel_centre[2] - rest[i].wheel_centre[2]),
        toe: steer.toe,
        camber: k.map(|k| k.camber()),
        caster: angles.map(|a| a.caster),
        inclination: angles.map(|a| a.inclination),
        scrub: angles.map(|a| a.scrub_radius),
        trail: angles.map(|a| a.caster_trail),
        track: [0, 1].map(|i| k[i].contact[1] - rest[i].contact[1]),
        recession: [0, 1].map(|i| k[i].wheel_centre[0] - rest[i].wheel_centre[0]),
        anti_dive: k.map(|k| s.anti_pitch(&k).0),
        anti_lift: k.map(|k| s.anti_pitch(&k).1),
        roll_centre_front: s.front_roll_centre(&k),
        roll_centre_rear: 0.0,
        wheel_rate: [0, 1].map(|i| s.front_dynamics(i).wheel_rate_at(omega[i])),
        bump_steer: steer.bump_steer,
        roll_steer: steer.roll_steer,
        ratio: steer.ratio,
        ackermann: steer.ackermann,
        ackermann_error: steer.ackermann_error,
    };
    // The rear axle at the same travels (parallel) or roll.
    let rear_travel = match test {
        Test::ParallelTravel => [input; 2],
        Test::Roll => {
            let z = p.track_rear / 2.0 * input.sin();
            [-z, z]
        }
        Test::Steer => [0.0; 2],
    };
    r.roll_centre_rear = p
        .twist_beam
        .roll_centre_at(p.track_rear / 2.0, p.rear_wheel_radius, rear_travel)
        .unwrap_or(s.roll_centres[1]);
    r
}
