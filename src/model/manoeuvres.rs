//! The built-in manoeuvres (docs/manoeuvres.md): what each one does to the steering, the speed and the road.
//!
//! Closed-loop manoeuvres use a single-point preview driver ("pure pursuit"): it looks L_p = T_p · u
//! ahead along the heading, measures the lateral error e of that point from the reference path, and
//! asks for the curvature κ = gain · 2 e / L_p² of the arc that reaches a point on the path (which
//! already includes the path's own curvature: a point on a curve lies ½ κ L_p² off the tangent). Like
//! a driver who knows the car, it steers the road wheels by δ = (L + K u²) κ, K the car's understeer
//! gradient, so that the steady response matches. The driver is continuous: its command is a function of
//! the vehicle's pose at every instant (every stage of the integrator), so it does not depend on the
//! integration step. Defaults: preview 0.6 s on the ISO 4138 circle, 0.45 s (`manoeuvre.driver_preview`) in
//! the lane change; gain 1.

use serde::{Deserialize, Serialize};

use metrics::iso3888::LaneChange;

/// A manoeuvre and its settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Manoeuvre {
    /// Steering-wheel angle (or torque) from the inputs, speed from `vehicle.speed`.
    External,
    /// ISO 4138 constant radius: circle of `radius` to the left, speed ramped from `speed` at `accel`.
    ConstantRadius {
        /// Circle radius, m.
        radius: f64,
        /// Initial speed, m/s.
        speed: f64,
        /// Speed ramp, m/s².
        accel: f64,
    },
    /// ISO 4138 constant steering-wheel angle, speed ramped from `speed` at `accel`.
    ConstantSteer {
        /// Steering-wheel angle, rad (reached by a 1 s ramp).
        angle: f64,
        /// Initial speed, m/s.
        speed: f64,
        /// Speed ramp, m/s².
        accel: f64,
    },
    /// ISO 7401 step: ramp to `amplitude` at `rate` from `start`.
    Step {
        /// Final steering-wheel angle, rad.
        amplitude: f64,
        /// Ramp start, s.
        start: f64,
        /// Ramp rate, rad/s.
        rate: f64,
    },
    /// ISO 7401 one period of a sine of `frequency` from `start`.
    Sine {
        /// Amplitude, rad.
        amplitude: f64,
        /// Start, s.
        start: f64,
        /// Frequency, Hz.
        frequency: f64,
    },
    /// ISO 3888-1 double lane change with the preview driver.
    LaneChange {
        /// The course.
        course: LaneChange,
        /// Preview time, s.
        preview: f64,
        /// Driver gain.
        gain: f64,
    },
    /// Returnability: ramp to `angle` over 1 s, hold, release the wheel at `release`.
    SteeringRelease {
        /// Held steering-wheel angle, rad.
        angle: f64,
        /// Release time, s.
        release: f64,
        /// Speed, m/s.
        speed: f64,
    },
    /// Straight ahead on an ISO 8608 road.
    StraightRoughRoad,
    /// Straight-line pull: constant `speed`, the wheel held straight (angle control at zero) until
    /// `release`, then hands off; the drift is measured over the next 100 m.
    StraightPull {
        /// Hands-off time, s.
        release: f64,
        /// Speed, m/s.
        speed: f64,
    },
}

/// How far the straight pull's drift is measured after hands-off, m.
pub const PULL_DISTANCE: f64 = 100.0;

/// What the driver sees: the pose now, and what it knows of the car.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriverView {
    /// Path position x, y (m) and heading (rad).
    pub pose: [f64; 3],
    /// Forward speed, m/s.
    pub speed: f64,
    /// Wheelbase, m.
    pub wheelbase: f64,
    /// Steering ratio.
    pub ratio: f64,
    /// The driver's idea of the understeer gradient K, rad/(m/s²).
    pub understeer: f64,
}

/// A ramp from 0 at `start` to `to` at `rate`, at `t`, on the piece (before, on or after the ramp)
/// that holds at `inside`.
fn ramp(t: f64, inside: f64, start: f64, rate: f64, to: f64) -> (f64, f64) {
    let x = (inside - start) * rate;
    if x <= 0.0 {
        (0.0, 0.0)
    } else if x >= to.abs() {
        (to, 0.0)
    } else {
        (((t - start) * rate).copysign(to), rate.copysign(to))
    }
}

impl Manoeuvre {
    /// Forward speed at `t`, given the `vehicle.speed` input.
    pub fn speed(&self, t: f64, input: f64) -> f64 {
        match *self {
            Manoeuvre::ConstantRadius { speed, accel, .. }
            | Manoeuvre::ConstantSteer { speed, accel, .. } => speed + accel * t.max(0.0),
            Manoeuvre::SteeringRelease { speed, .. } | Manoeuvre::StraightPull { speed, .. } => {
                speed
            }
            _ => input,
        }
    }

    /// Whether the manoeuvre needs the ISO 8608 road regardless of `road.profile`.
    pub fn forces_rough_road(&self) -> bool {
        matches!(self, Manoeuvre::StraightRoughRoad)
    }

    /// The release instant of a [`Manoeuvre::SteeringRelease`]: from then on the column is free.
    pub fn release_time(&self) -> Option<f64> {
        match *self {
            Manoeuvre::SteeringRelease { release, .. }
            | Manoeuvre::StraightPull { release, .. } => Some(release),
            _ => None,
        }
    }

    /// The instants where the imposed steering or the speed has a kink or a jump (ramp and sine
    /// starts and ends, the release, the straight pull's 100 m mark), NaN where a manoeuvre has
    /// fewer: the integrator's intervals are
    /// split there, so that no step straddles one and each event happens at its own time whatever
    /// the step.
    pub fn events(&self) -> [f64; 3] {
        const NONE: f64 = f64::NAN;
        match *self {
            Manoeuvre::Step {
                amplitude,
                start,
                rate,
            } => [start, start + amplitude.abs() / rate, NONE],
            Manoeuvre::Sine {
                start, frequency, ..
            } => [start, start + 1.0 / frequency, NONE],
            Manoeuvre::ConstantSteer { .. } => [0.0, 1.0, NONE],
            Manoeuvre::SteeringRelease { release, .. } => [0.0, 1.0, release],
            Manoeuvre::StraightPull { release, speed } => {
                [release, release + PULL_DISTANCE / speed, NONE]
            }
            Manoeuvre::ConstantRadius { .. } => [0.0, NONE, NONE],
            Manoeuvre::External | Manoeuvre::LaneChange { .. } | Manoeuvre::StraightRoughRoad => {
                [NONE; 3]
            }
        }
    }

    /// Distance travelled from `t0` to `t1` (≥ `t0`), given the `vehicle.speed` input held over the
    /// interval: exact, as the speed is linear in time between events.
    pub fn distance(&self, t0: f64, t1: f64, input: f64) -> f64 {
        0.5 * (self.speed(t0, input) + self.speed(t1, input)) * (t1 - t0)
    }

    /// Steering-wheel angle and rate at `t`; `held` is the steering-wheel input, `view` what the
    /// driver sees now. After the [`Manoeuvre::release_time`] the FMU integrates the free column
    /// instead.
    ///
    /// `inside` is a time inside the interval being integrated (between two [`Manoeuvre::events`]):
    /// the piece of a piecewise input is the one that holds there, so a solver stage at the
    /// interval's end sees the interval's own rate, not the one that starts at the event (RK4
    /// weights that stage; a ramp's rate jumps there).
    pub fn steer(&self, t: f64, inside: f64, held: f64, view: &DriverView) -> (f64, f64) {
        match *self {
            Manoeuvre::External => (held, 0.0),
            Manoeuvre::StraightRoughRoad | Manoeuvre::StraightPull { .. } => (0.0, 0.0),
            Manoeuvre::Step {
                amplitude,
                start,
                rate,
            } => ramp(t, inside, start, rate, amplitude),
            Manoeuvre::ConstantSteer { angle, .. } | Manoeuvre::SteeringRelease { angle, .. } => {
                // Reached by a 1 s ramp (held before a release).
                ramp(t, inside, 0.0, angle.abs(), angle)
            }
            Manoeuvre::Sine {
                amplitude,
                start,
                frequency,
            } => {
                let w = 2.0 * std::f64::consts::PI * frequency;
                let s = t - start;
                if inside <= start || inside >= start + 1.0 / frequency {
                    (0.0, 0.0)
                } else {
                    (
                        amplitude * libm::sin(w * s),
                        amplitude * w * libm::cos(w * s),
                    )
                }
            }
            Manoeuvre::ConstantRadius { radius, .. } => {
                // Circle to the left through the origin, centre (0, R); error positive when the
                // preview point is outside the circle.
                let p = preview_point(view, 0.6);
                let error = libm::hypot(p[0], p[1] - radius) - radius;
                (pursuit(view, error, 0.6, 1.0), 0.0)
            }
            Manoeuvre::LaneChange {
                course,
                preview,
                gain,
            } => {
                let p = preview_point(view, preview);
                let error = course.reference(p[0]) - p[1];
                (pursuit(view, error, preview, gain), 0.0)
            }
        }
    }
}

fn preview_point(view: &DriverView, preview: f64) -> [f64; 2] {
    let lp = (view.speed * preview).max(2.0);
    let [x, y, psi] = view.pose;
    let (sin, cos) = libm::sincos(psi);
    [x + lp * cos, y + lp * sin]
}

/// Steering-wheel angle of the preview driver: δ = (L + K u²) · gain · 2 e / L_p².
fn pursuit(view: &DriverView, error: f64, preview: f64, gain: f64) -> f64 {
    let lp = (view.speed * preview).max(2.0);
    let kappa = gain * 2.0 * error / (lp * lp);
    let delta = (view.wheelbase + view.understeer * view.speed * view.speed)
        .max(0.1 * view.wheelbase)
        * kappa;
    (delta * view.ratio).clamp(-12.0, 12.0)
}
