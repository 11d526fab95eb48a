//! A kinematics-and-compliance (K&C) analysis of the front axle (docs/model.md §3.3), as a suspension
//! rig runs it with the body held: parallel wheel travel (±80 mm by default), opposite wheel travel
//! for body roll (±4°), and a steering sweep (lock to lock) at the design position, each over a
//! [`Rig`] range the user may set. Each point gives what a chassis engineer reads off the rig: toe,
//! camber against the body and against the ground, the steering axis' caster, inclination, scrub
//! and trail, the contact points' track change, the roll centres' heights and the front one's
//! lateral position, the wheel rate and the roll stiffness with the anti-roll bar's share, bump
//! steer, roll steer, the ratio and the Ackermann percentage and error.

use crate::model::ParameterError;
use crate::model::corner::{Corner, Pose};
use crate::model::kingpin::dot;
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

/// One test's sweep: from `min` up to `max` in steps of `step` (the test's input unit, see
/// [`Test`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sweep {
    /// First point.
    pub min: f64,
    /// Last point (reached when `max − min` is a whole number of steps).
    pub max: f64,
    /// Step between points, > 0.
    pub step: f64,
}

/// Most points one sweep may have: a rig curve needs tens; this bounds the work a typo can ask for.
pub const MOST_POINTS: usize = 2001;

impl Sweep {
    /// The sweep's points.
    pub fn points(&self) -> Vec<f64> {
        let n = ((self.max - self.min) / self.step * (1.0 + 1e-12)).floor() as usize;
        (0..=n).map(|k| self.min + k as f64 * self.step).collect()
    }

    /// Finite, `min ≤ max`, a positive step and at most [`MOST_POINTS`] points; `name` and `unit`
    /// (with its factor from SI) are for the message.
    pub fn check(&self, name: &str, unit: &str, factor: f64) -> Result<(), ParameterError> {
        let show = |v: f64| format!("{} {unit}", v * factor);
        let fail = |what: String| {
            Err(ParameterError(format!(
                "{name}: min {}, max {}, step {}: {what}",
                show(self.min),
                show(self.max),
                show(self.step)
            )))
        };
        if !(self.min.is_finite() && self.max.is_finite() && self.step.is_finite()) {
            return fail("each is a finite number".into());
        }
        if self.min > self.max {
            return fail("min is at most max".into());
        }
        if self.step <= 0.0 {
            return fail("the step is positive".into());
        }
        let n = (self.max - self.min) / self.step;
        if n + 1.0 > MOST_POINTS as f64 {
            return fail(format!(
                "{:.0} points; a sweep has at most {MOST_POINTS}",
                n.floor() + 1.0
            ));
        }
        Ok(())
    }
}

/// The rig's three sweeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rig {
    /// Wheel-centre travel, m.
    pub travel: Sweep,
    /// Body roll, rad.
    pub roll: Sweep,
    /// Steering-wheel angle, rad; `None`: lock to lock in 41 points.
    pub steer: Option<Sweep>,
}

impl Default for Rig {
    /// ±80 mm in 5 mm steps, ±4° in 0.25° steps, lock to lock in 41 points.
    fn default() -> Rig {
        Rig {
            travel: Sweep {
                min: -0.08,
                max: 0.08,
                step: 0.005,
            },
            roll: Sweep {
                min: -4f64.to_radians(),
                max: 4f64.to_radians(),
                step: 0.25f64.to_radians(),
            },
            steer: None,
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
    /// Camber against the body (the static camber included), top outboard positive, rad.
    pub camber: [f64; 2],
    /// Camber against the ground, top outboard positive, rad: in the roll test the spin axis'
    /// inclination against the ground's normal seen from the rolled body, −asin(e·n) with
    /// n = (0, ±sin φ, cos φ) in the corner's axes (φ > 0 rolls the right side down, so to first
    /// order the left wheel's ground camber is γ − φ and the right's γ + φ); `camber` in the others.
    pub camber_ground: [f64; 2],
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
    /// Front kinematic roll-centre height above the ground line, m.
    pub roll_centre_front: f64,
    /// Front kinematic roll centre's position along the ground line from the contact points'
    /// midpoint, left positive, m: its lateral migration in roll.
    pub roll_centre_lateral: f64,
    /// Rear kinematic roll-centre height (the twist beam at the same travel or roll), m.
    pub roll_centre_rear: f64,
    /// Vertical wheel rate at the contact point, N/m (spring and preload through the linkage).
    pub wheel_rate: [f64; 2],
    /// The spring's motion ratio: the strut's compression per unit of wheel-centre travel.
    pub motion_ratio: [f64; 2],
    /// Front roll stiffness at this position, N m/rad: the springs' Σ k_i y_i² (the wheel rates at
    /// the contact points, y_i each contact point's distance from the centre plane, which is its
    /// lever in roll) plus the anti-roll bar's rate.
    pub roll_stiffness: f64,
    /// The front anti-roll bar's roll stiffness, N m/rad (its share of `roll_stiffness`).
    pub bar_roll_stiffness: f64,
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
/// from the design position (Newton's method on the closed form, with the height's own rate); NaN
/// where the corner cannot get there (no convergence, or a joint out of reach).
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
    let k = corner.solve(omega, 0.0);
    if k.reached && (height(&k).0 - base - rise).abs() < 1e-9 {
        omega
    } else {
        f64::NAN
    }
}

/// The full K&C analysis of `p` on `rig`: parallel travel, roll and steer, each over its sweep.
/// A sweep the rig cannot run (see [`Sweep::check`], a steer past the lock, a travel the corner
/// cannot reach) is refused by name.
pub fn analyse(p: &VehicleParams, rig: &Rig) -> Result<Vec<Reading>, ParameterError> {
    rig.travel.check("the rig's travel", "mm", 1e3)?;
    rig.roll.check("the rig's roll", "deg", 1f64.to_degrees())?;
    let lock = p.steering.lock();
    let steer = rig.steer.unwrap_or(Sweep {
        min: -lock,
        max: lock,
        step: lock / 20.0,
    });
    steer.check("the rig's steer", "deg", 1f64.to_degrees())?;
    if steer.min < -lock * (1.0 + 1e-12) || steer.max > lock * (1.0 + 1e-12) {
        return Err(ParameterError(format!(
            "the rig's steer: min {} deg, max {} deg: the steering wheel turns ±{} deg to the lock",
            steer.min.to_degrees(),
            steer.max.to_degrees(),
            lock.to_degrees()
        )));
    }
    let s = p.statics()?;
    let corner = [0, 1].map(|i| s.front_dynamics(i).corner);
    let reached = |omega: [f64; 2], what: &str, value: String| {
        if omega.iter().all(|w| w.is_finite()) {
            Ok(omega)
        } else {
            Err(ParameterError(format!(
                "the rig's {what}: the corner cannot reach {value}"
            )))
        }
    };
    let mut out = Vec::new();
    for z in rig.travel.points() {
        let omega = [0, 1].map(|i| {
            arm_for(&corner[i], z, |k| {
                (k.wheel_centre[2], k.velocity(k.wheel_centre)[2])
            })
        });
        let omega = reached(omega, "travel", format!("{} mm", z * 1e3))?;
        out.push(reading(p, &s, Test::ParallelTravel, z, omega, 0.0));
    }
    for phi in rig.roll.points() {
        // Roll φ about the centre plane lifts each contact point by its distance from it.
        let rise = [0, 1].map(|i| s.corners[i][1] * libm::sin(phi));
        let contact = |k: &Pose| (k.contact[2], k.velocity(k.contact)[2]);
        let omega = [
            arm_for(&corner[0], -rise[0], contact),
            arm_for(&corner[1], -rise[1], contact),
        ];
        let omega = reached(omega, "roll", format!("{} deg", phi.to_degrees()))?;
        out.push(reading(p, &s, Test::Roll, phi, omega, 0.0));
    }
    for theta in steer.points() {
        out.push(reading(p, &s, Test::Steer, theta, [0.0; 2], theta));
    }
    Ok(out)
}

/// One figure of a rig report for one car: here a slope of the parallel-travel or roll curve at
/// the design position, or a reading there ([`summary`]); the compliance rig's gradients are
/// figures too.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// What rig reports call it.
    pub label: &'static str,
    /// Its display unit, e.g. `deg/100 mm`.
    pub unit: String,
    /// Front-left and front-right, in `unit` (one value twice for an axle's figure).
    pub value: [f64; 2],
}

/// Half the span of the summary's central differences: wheel-centre travel, m.
const TRAVEL_SPAN: f64 = 1e-4;
/// Half the span of the summary's central differences: body roll, rad (0.01°).
const ROLL_SPAN: f64 = 0.01 * std::f64::consts::PI / 180.0;

/// What a rig report's first page gives of the design position (rack centred, body level): the
/// gradients of the parallel-travel curves against the wheel-centre travel (bump steer, camber,
/// caster and inclination change, the contact point's track change, the wheel centre's x, the roll
/// centre's height change) and of the roll curves against the roll angle (roll steer, the camber
/// against the ground), each the slope there (SAE J670, ISO 8855:2011: the rate of the angle or
/// displacement with the travel or roll), and the readings there (wheel rate, and in series with
/// the tyre the ride rate; the spring's motion ratio; roll centre, anti-dive and anti-lift, ratio,
/// Ackermann, roll stiffness). Bump and roll steer and the motion ratio are the readings' own
/// rates; the other slopes are central differences over ±0.1 mm of travel and ±0.01° of roll.
/// Their error is the curve's third derivative times h²/6: on the preset below 3e-7 of the display
/// unit (°/100 mm, mm/100 mm), 8e-6 mm/100 mm for the roll centre's height.
pub fn summary(p: &VehicleParams) -> Result<Vec<Figure>, ParameterError> {
    let rig = Rig {
        travel: Sweep {
            min: -TRAVEL_SPAN,
            max: TRAVEL_SPAN,
            step: TRAVEL_SPAN,
        },
        roll: Sweep {
            min: -ROLL_SPAN,
            max: ROLL_SPAN,
            step: ROLL_SPAN,
        },
        steer: Some(Sweep {
            min: 0.0,
            max: 0.0,
            step: 1.0,
        }),
    };
    let r = analyse(p, &rig)?;
    let [down, design, up, minus, _, plus, ..] = r.as_slice() else {
        return Err(ParameterError(
            "the rig's summary: three travel and three roll points expected".into(),
        ));
    };
    let deg = 1f64.to_degrees();
    // Per 100 mm of each wheel's own travel, in `scale` display units per SI unit.
    let bump = |q: fn(&Reading) -> [f64; 2], scale: f64| {
        [0, 1].map(|i| scale * 0.1 * (q(up)[i] - q(down)[i]) / (up.travel[i] - down.travel[i]))
    };
    let axle = |v: f64| [v, v];
    let in_roll = |q: fn(&Reading) -> [f64; 2]| {
        [0, 1].map(|i| (q(plus)[i] - q(minus)[i]) / (plus.input - minus.input))
    };
    let rc = |r: &Reading| [r.roll_centre_front; 2];
    Ok(vec![
        Figure {
            label: "bump steer (toe-in)",
            unit: "deg/100 mm".into(),
            value: design.bump_steer.map(|v| v * deg * 0.1),
        },
        Figure {
            label: "camber change (bump camber)",
            unit: "deg/100 mm".into(),
            value: bump(|r| r.camber, deg),
        },
        Figure {
            label: "caster change",
            unit: "deg/100 mm".into(),
            value: bump(|r| r.caster, deg),
        },
        Figure {
            label: "kingpin inclination change",
            unit: "deg/100 mm".into(),
            value: bump(|r| r.inclination, deg),
        },
        Figure {
            label: "track change (contact point, outboard)",
            unit: "mm/100 mm".into(),
            value: bump(|r| r.track, 1e3),
        },
        Figure {
            label: "wheel-centre x (forward; negative: recession)",
            unit: "mm/100 mm".into(),
            value: bump(|r| r.recession, 1e3),
        },
        Figure {
            label: "roll centre height change",
            unit: "mm/100 mm".into(),
            value: bump(rc, 1e3),
        },
        Figure {
            label: "roll steer",
            unit: "deg/deg".into(),
            value: design.roll_steer,
        },
        Figure {
            label: "roll camber (against the ground)",
            unit: "deg/deg".into(),
            value: in_roll(|r| r.camber_ground),
        },
        Figure {
            label: "wheel rate (at the contact point)",
            unit: "N/mm".into(),
            value: design.wheel_rate.map(|v| v * 1e-3),
        },
        Figure {
            label: "ride rate (wheel rate and tyre in series)",
            unit: "N/mm".into(),
            value: [0, 1].map(|i| {
                let (wheel, tyre) = (design.wheel_rate[i], p.tyre_stiffness[i]);
                1e-3 * wheel * tyre / (wheel + tyre)
            }),
        },
        Figure {
            label: "spring motion ratio (strut per wheel travel)",
            unit: "1".into(),
            value: design.motion_ratio,
        },
        Figure {
            label: "front roll centre height",
            unit: "mm".into(),
            value: axle(design.roll_centre_front * 1e3),
        },
        Figure {
            label: "front roll stiffness (springs and bar)",
            unit: "N m/deg".into(),
            value: axle(design.roll_stiffness / deg),
        },
        Figure {
            label: "anti-dive",
            unit: "%".into(),
            value: design.anti_dive,
        },
        Figure {
            label: "anti-lift (traction)",
            unit: "%".into(),
            value: design.anti_lift,
        },
        Figure {
            label: "steering ratio on centre",
            unit: "1".into(),
            value: design.ratio,
        },
        Figure {
            label: "Ackermann on centre",
            unit: "%".into(),
            value: axle(design.ackermann),
        },
    ])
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
    let camber = k.map(|k| k.camber());
    let roll = if test == Test::Roll { input } else { 0.0 };
    let (roll_centre_lateral, roll_centre_front) = s.front_roll_centre(&k);
    let wheel_rate = [0, 1].map(|i| s.front_dynamics(i).wheel_rate_at(omega[i]));
    let mut r = Reading {
        test,
        input,
        travel: [0, 1].map(|i| k[i].wheel_centre[2] - rest[i].wheel_centre[2]),
        toe: steer.toe,
        camber,
        camber_ground: [0, 1].map(|i| {
            let side = if i == 0 { 1.0 } else { -1.0 };
            -libm::asin(dot(
                k[i].spin,
                [0.0, side * libm::sin(roll), libm::cos(roll)],
            ))
        }),
        caster: angles.map(|a| a.caster),
        inclination: angles.map(|a| a.inclination),
        scrub: angles.map(|a| a.scrub_radius),
        trail: angles.map(|a| a.caster_trail),
        track: [0, 1].map(|i| k[i].contact[1] - rest[i].contact[1]),
        recession: [0, 1].map(|i| k[i].wheel_centre[0] - rest[i].wheel_centre[0]),
        anti_dive: k.map(|k| s.anti_pitch(&k).0),
        anti_lift: k.map(|k| s.anti_pitch(&k).1),
        roll_centre_front,
        roll_centre_lateral,
        roll_centre_rear: 0.0,
        wheel_rate,
        motion_ratio: k.map(|k| -k.strut_length_rate / k.velocity(k.wheel_centre)[2]),
        roll_stiffness: (0..2)
            .map(|i| wheel_rate[i] * s.corners[i][1].powi(2))
            .sum::<f64>()
            + p.arb_front,
        bar_roll_stiffness: p.arb_front,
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
            let z = p.track_rear / 2.0 * libm::sin(input);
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

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Vector3};

    fn preset() -> (VehicleParams, Vec<Reading>) {
        let p = crate::fmu::default_vehicle();
        let r = analyse(&p, &Rig::default()).unwrap_or_else(|e| panic!("{e}"));
        (p, r)
    }

    /// Camber against the ground recomputed another way: the wheel's spin axis rotated with the
    /// body's roll into the ground's axes (nalgebra's rotation about x, y mirrored for the right
    /// corner), its inclination there; and within 1e-5 rad of the first-order γ ∓ φ.
    #[test]
    fn camber_against_the_ground_is_the_spin_axis_rolled_into_the_ground_s_axes() {
        let (p, readings) = preset();
        let s = p.statics().unwrap_or_else(|e| panic!("{e}"));
        let mut checked = 0;
        for r in readings.iter().filter(|r| r.test == Test::Roll) {
            let phi = r.input;
            for i in 0..2 {
                let corner = s.front_dynamics(i).corner;
                let rise = s.corners[i][1] * libm::sin(phi);
                let omega = arm_for(&corner, -rise, |k| (k.contact[2], k.velocity(k.contact)[2]));
                let k = corner.solve(omega, 0.0);
                let side = if i == 0 { 1.0 } else { -1.0 };
                let spin = Vector3::new(k.spin[0], side * k.spin[1], k.spin[2]);
                let rolled = Rotation3::from_axis_angle(&Vector3::x_axis(), phi) * spin;
                let ground = -libm::asin(rolled[2]);
                assert!(
                    (r.camber_ground[i] - ground).abs() < 1e-12,
                    "{phi} rad, corner {i}: {} against {ground}",
                    r.camber_ground[i]
                );
                let first_order = r.camber[i] - side * phi;
                assert!((r.camber_ground[i] - first_order).abs() < 1e-5);
                checked += 1;
            }
        }
        assert_eq!(checked, 66);
    }

    /// The roll centre's lateral position: 0 on the symmetric preset at rest, antisymmetric in
    /// roll; and the front roll stiffness at rest equals ½ t² k_w + K_bar from the statics'
    /// wheel rate, the bar's share being K_bar over it.
    #[test]
    fn the_roll_centre_migrates_antisymmetrically_and_the_roll_stiffness_sums_springs_and_bar() {
        let (p, readings) = preset();
        let roll: Vec<&Reading> = readings.iter().filter(|r| r.test == Test::Roll).collect();
        let n = roll.len();
        assert!(roll[n / 2].input.abs() < 1e-15 && roll[n / 2].roll_centre_lateral.abs() < 1e-9);
        for j in 0..n {
            let (a, b) = (roll[j], roll[n - 1 - j]);
            assert!((a.roll_centre_lateral + b.roll_centre_lateral).abs() < 1e-9);
            assert!((a.roll_centre_front - b.roll_centre_front).abs() < 1e-9);
        }
        // Migration is large against the height's change: the lines through the instant centres
        // cross at a shallow angle (a Macpherson's well-known trait).
        assert!(roll[n - 1].roll_centre_lateral.abs() > 0.05);
        let s = p.statics().unwrap_or_else(|e| panic!("{e}"));
        let rest = roll[n / 2];
        let t = s.corners[0][1] - s.corners[1][1];
        let k_w = s.front_dynamics(0).wheel_rate();
        let expected = 0.5 * t * t * k_w + p.arb_front;
        assert!(
            (rest.roll_stiffness - expected).abs() < 1e-6 * expected,
            "{} against {expected}",
            rest.roll_stiffness
        );
        assert_eq!(rest.bar_roll_stiffness, p.arb_front);
    }

    #[test]
    fn a_sweep_the_rig_cannot_run_is_refused_by_name() {
        let p = crate::fmu::default_vehicle();
        let bad = |rig: Rig, says: &str| {
            let e = analyse(&p, &rig).err().map(|e| e.0).unwrap_or_default();
            assert!(e.contains(says), "{e}");
        };
        let mut rig = Rig::default();
        rig.travel.step = 0.0;
        bad(
            rig,
            "the rig's travel: min -80 mm, max 80 mm, step 0 mm: the step is positive",
        );
        let mut rig = Rig::default();
        rig.roll.min = f64::NAN;
        bad(rig, "the rig's roll");
        let rig = Rig {
            steer: Some(Sweep {
                min: -20.0,
                max: 20.0,
                step: 1.0,
            }),
            ..Rig::default()
        };
        bad(rig, "to the lock");
        let mut rig = Rig::default();
        rig.travel.min = -0.9;
        bad(rig, "the corner cannot reach -900 mm");
        assert_eq!(
            Sweep {
                min: -0.08,
                max: 0.08,
                step: 0.005
            }
            .points()
            .len(),
            33
        );
    }
}
