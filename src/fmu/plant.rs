//! The coupled model as the solver sees it within one communication step ([`Plant`]: the inputs
//! of any instant, the road under each wheel, the driver's or the manoeuvre's steering on the
//! piece of the interval being integrated), and the online metrics updated after each accepted
//! internal step (peaks, cones touched, the returnability clock).

use fmi::export::Store;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::reading::{RoadMode, Settings};
use super::variables::R;
use super::{CLOCK_TOLERANCE, Online};
use crate::model::manoeuvres::{DriverView, Manoeuvre};
use crate::model::road::RoadProfile;
use crate::model::solver::{Accepted, System};
use crate::model::statics::Statics;
use crate::model::vehicle::{self, Aux, Inputs, STATES, SteerInput, VehicleParams, derivative};
use metrics::iso3888::{PathPiece, cones_touched};

/// The coupled model as the solver sees it within one communication step: the derivative at
/// `(t, x)` with the inputs of that instant (speed, road under each wheel, steering).
pub(super) struct Plant<'a> {
    pub(super) p: &'a VehicleParams,
    pub(super) s: &'a Statics,
    pub(super) settings: &'a Settings,
    pub(super) store: &'a Store,
    pub(super) road: Option<&'a mut RoadProfile>,
    /// Time and distance travelled at the communication point the step started from.
    pub(super) origin: (f64, f64),
    pub(super) released: bool,
    /// Past `ride.measurement_start`: the ride RMS integrals accumulate.
    pub(super) measuring: bool,
    /// The quantities of the last derivative call.
    pub(super) aux: &'a mut Aux,
    /// The inputs of the last derivative call (with `aux`, what the outputs at its state read).
    pub(super) evaluated: Option<Inputs>,
    /// A time inside the interval being integrated: it picks the piece of a piecewise input
    /// ([`Manoeuvre::steer`]).
    pub(super) inside: f64,
}

impl Plant<'_> {
    /// The inputs at `t` with the vehicle at `x`: the road at the distance travelled by then, the
    /// driver's command for the pose in `x`.
    pub(super) fn inputs(&mut self, t: f64, x: &SVector<f64, STATES>) -> Inputs {
        let input_speed = self.store.real[R::Speed as usize];
        let manoeuvre = self.settings.manoeuvre;
        let u = manoeuvre.speed(t, input_speed);
        let (road, road_rate) = match (self.settings.road, self.road.as_deref_mut()) {
            (RoadMode::Iso8608, Some(road)) => {
                let travelled = self.origin.1 + manoeuvre.distance(self.origin.0, t, input_speed);
                let (z, slope) = road.at(travelled);
                (z, slope.map(|g| g * u))
            }
            (RoadMode::External, _) => (
                [R::RoadZfl, R::RoadZfr, R::RoadZrl, R::RoadZrr]
                    .map(|v| self.store.real[v as usize]),
                [0.0; 4],
            ),
            _ => ([0.0; 4], [0.0; 4]),
        };
        let view = driver_view(x, u, self.p, self.s, self.settings.understeer);
        Inputs {
            speed: u,
            road,
            road_rate,
            steer: steer_input(
                self.settings,
                self.store,
                t,
                self.inside,
                &view,
                self.released,
            ),
            measuring: self.measuring,
        }
    }
}

impl System<STATES> for Plant<'_> {
    fn derivative(&mut self, t: f64, x: &SVector<f64, STATES>) -> SVector<f64, STATES> {
        let inputs = self.inputs(t, x);
        self.evaluated = Some(inputs);
        derivative(self.p, self.s, x, &inputs, self.aux)
    }

    fn nominal(&self) -> SVector<f64, STATES> {
        SVector::from_column_slice(&vehicle::NOMINAL)
    }
}

/// What the preview driver sees.
fn driver_view(
    x: &SVector<f64, STATES>,
    u: f64,
    p: &VehicleParams,
    s: &Statics,
    understeer: f64,
) -> DriverView {
    DriverView {
        pose: [x[vehicle::PATH], x[vehicle::PATH + 1], x[vehicle::PATH + 2]],
        speed: u,
        wheelbase: p.wheelbase,
        ratio: s.ratio,
        understeer,
    }
}

/// The steering input at `t`: the manoeuvre's angle, or the free column in torque control or after a
/// release (driven by the `steering.torque` input, 0 by default).
fn steer_input(
    settings: &Settings,
    store: &Store,
    t: f64,
    inside: f64,
    view: &DriverView,
    released: bool,
) -> SteerInput {
    let torque = SteerInput::Torque(store.real[R::SteeringTorque as usize]);
    if settings.torque_control || released {
        return torque;
    }
    let (a, rate) =
        settings
            .manoeuvre
            .steer(t, inside, store.real[R::SteeringWheelAngle as usize], view);
    SteerInput::Angle(a, rate)
}

/// The running peak of a signal read at the integration's step ends, and between them at the
/// vertex of the parabola through the three samples around each local maximum: the largest sample
/// alone is second order in the step (2.3e-4 low on the lane change's lateral acceleration at the
/// default tolerance), the vertex higher order.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct Peak {
    /// The peak so far.
    pub(super) value: f64,
    /// The last two samples, (t, value).
    recent: [Option<(f64, f64)>; 2],
}

impl Peak {
    /// The sample `v` at `t` (after the ones before it).
    pub(super) fn add(&mut self, t: f64, v: f64) {
        self.value = self.value.max(v);
        if let [Some((t0, v0)), Some((t1, v1))] = self.recent
            && v1 >= v0
            && v1 >= v
            && t0 < t1
            && t1 < t
        {
            // Newton's form about t1: p(s) = v1 + b (s − t1) + a (s − t1)², a the second divided
            // difference, b = p′(t1); the vertex at t1 − b/(2a) holds v1 − b²/(4a).
            let d0 = (v1 - v0) / (t1 - t0);
            let a = ((v - v1) / (t - t1) - d0) / (t - t0);
            let b = d0 + a * (t1 - t0);
            let vertex = t1 - b / (2.0 * a);
            if a < 0.0 && (t0..=t).contains(&vertex) {
                self.value = self.value.max(v1 - b * b / (4.0 * a));
            }
        }
        self.recent = [self.recent[1], Some((t, v))];
    }
}

/// What the online metrics read of the derivative's quantities at a piece's end.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(super) struct Sample {
    lateral_acceleration: f64,
    fz: [f64; 4],
    /// At the end of an integration step rather than at a communication point inside one.
    step_end: bool,
}

impl Sample {
    /// The quantities at the end of an integration step.
    pub(super) fn at_step_end(aux: &Aux) -> Sample {
        Sample {
            lateral_acceleration: aux.lateral_acceleration,
            fz: aux.fz,
            step_end: true,
        }
    }

    /// The quantities at a communication point inside an integration step.
    pub(super) fn inside_step(aux: &Aux) -> Sample {
        Sample {
            step_end: false,
            ..Sample::at_step_end(aux)
        }
    }
}

/// The online metrics after one piece of the solution (`step`, with `aux` the sample at its end;
/// `speed` the forward-speed input the manoeuvre may follow).
pub(super) fn update_online(
    online: &mut Online,
    settings: &Settings,
    cones: &[[f64; 2]],
    step: &Accepted<'_, STATES>,
    aux: &Sample,
    speed: f64,
) {
    let x = step.x1;
    // The peaks are read at the integration's steps, which do not depend on where the
    // communication points fall, so that they do not either.
    if aux.step_end {
        online
            .peak_lateral_acceleration
            .add(step.t1, aux.lateral_acceleration.abs());
        let total: f64 = aux.fz.iter().sum();
        if total > 0.0 {
            let ltr = (2.0 * (aux.fz[1] + aux.fz[3]) - total) / total;
            online.peak_load_transfer.add(step.t1, ltr.abs());
        }
    }
    if !cones.is_empty() {
        online.cones_touched.resize(cones.len(), false);
        let [length, width] = settings.footprint;
        // The footprint swept over the whole piece, not only where it ends: a touch between two
        // steps' ends counts too, so the count does not depend on the steps.
        let pose = |x: &SVector<f64, STATES>| [0, 1, 2].map(|k| x[vehicle::PATH + k]);
        let rate = |t: f64, x: &SVector<f64, STATES>| {
            vehicle::path_rate(x, settings.manoeuvre.speed(t, speed))
        };
        let piece = PathPiece {
            duration: step.t1 - step.t0,
            pose: [pose(step.x0), pose(x)],
            rate: [rate(step.t0, step.x0), rate(step.t1, x)],
        };
        for i in cones_touched(cones, &piece, length, width) {
            online.cones_touched[i] = true;
        }
    }
    if let (Manoeuvre::StraightPull { .. }, None) = (settings.manoeuvre, online.pull.drift) {
        let mark = settings.manoeuvre.events()[1];
        if step.t1 >= mark - CLOCK_TOLERANCE * mark.abs().max(1.0) {
            online.pull.drift = Some(online.pull.since_release(x));
        }
    }
    if let (Some((at, angle)), None) = (online.released, online.return_time) {
        let threshold = 0.1 * angle.abs();
        if x[vehicle::SW].abs() <= threshold {
            online.return_time = Some(return_crossing(step, threshold) - at);
        }
    }
}

/// When |θ_sw| first falls to `threshold` within the step: the cubic Hermite interpolant of θ_sw
/// from its values and rates (the column's own states) at both ends, fourth-order accurate like the
/// integration, bisected.
fn return_crossing(step: &Accepted<'_, STATES>, threshold: f64) -> f64 {
    let (t0, t1) = (step.t0, step.t1);
    let h = t1 - t0;
    let (a0, w0) = (step.x0[vehicle::SW], step.x0[vehicle::SW + 1]);
    let (a1, w1) = (step.x1[vehicle::SW], step.x1[vehicle::SW + 1]);
    let theta = |tau: f64| {
        let r = (tau - t0) / h;
        let (r2, r3) = (r * r, r * r * r);
        (2.0 * r3 - 3.0 * r2 + 1.0) * a0
            + (r3 - 2.0 * r2 + r) * h * w0
            + (-2.0 * r3 + 3.0 * r2) * a1
            + (r3 - r2) * h * w1
    };
    if theta(t0).abs() <= threshold {
        return t0;
    }
    let (mut lo, mut hi) = (t0, t1);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if theta(mid).abs() <= threshold {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::Peak;

    /// cos(t − 0.013) read at uneven steps of 40–60 ms around its maximum: the largest sample is
    /// 8e-5 low, the parabola's vertex 5e-8; at even 12 ms steps 1.4e-5 and 4e-10.
    #[test]
    fn the_peak_between_samples_is_far_closer_than_the_largest_sample() {
        let signal = |t: f64| libm::cos(t - 0.013);
        let read = |times: &[f64]| {
            let mut peak = Peak::default();
            let mut sampled: f64 = 0.0;
            for &t in times {
                peak.add(t, signal(t));
                sampled = sampled.max(signal(t));
            }
            (1.0 - sampled, (peak.value - 1.0).abs())
        };
        let (sampled, parabola) = read(&[-0.21, -0.16, -0.11, -0.05, 0.0, 0.06, 0.1, 0.15]);
        assert!(sampled > 5e-5 && parabola < 1e-6, "{sampled} {parabola}");
        let even: Vec<f64> = (0..=30).map(|k| -0.21 + 0.0121 * f64::from(k)).collect();
        let (sampled, parabola) = read(&even);
        assert!(sampled > 1e-5 && parabola < 1e-8, "{sampled} {parabola}");
    }
}
