//! The FMU adapter: the variable table ([`variables`]) and [`KingpinFmu`], which reads FMU variables
//! into the plain-Rust coupled model (`crate::model::vehicle`), advances it with the chosen solver
//! (`crate::model::solver`) over intervals split at the manoeuvre's events, and writes the outputs
//! back. No physics lives here. What the variables say is read in `reading`, the model as the
//! solver sees it within one step (and the online metrics) is `plant`, and what the outputs say at
//! a communication point is assembled in `output_values`.

mod documentation;
mod output_values;
pub mod outputs;
mod plant;
mod reading;
mod step_plan;
pub mod variables;

use fmi::export::{Model, StepFailure, Store};
use fmi::variables::ModelInfo;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use crate::model::ParameterError;
use crate::model::equilibrium::{self, divergence};
use crate::model::manoeuvres::Manoeuvre;
use crate::model::ride_spectrum;
use crate::model::road::{RoadProfile, class_psd};
use crate::model::solver::{Accepted, Frontier, Method, System};
use crate::model::statics::Statics;
use crate::model::vehicle::{self, Aux, Inputs, STATES, SteerInput, VehicleParams, derivative};
pub use documentation::documentation;
use metrics::iso3888::LaneChange;
use plant::{Peak, Plant, Sample, update_online};
use reading::{
    RoadMode, Settings, calculated_parameters, read_params, read_settings, with_reference_amplitude,
};
pub use reading::{default_vehicle, model_info, vehicle_with};
use variables::{I, R, apply_parameters, real_variables, road_class};

/// The tolerance when fmi2SetupExperiment defines none (the DefaultExperiment's).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// How close (relative to max(1, |t|) s) an event may be to an interval's start or end and still be
/// taken there: the master's clock rounding (an accumulated 2.99999999999998 for 3) must not move an
/// event by a step.
const CLOCK_TOLERANCE: f64 = 1e-9;

/// The model identifier: the FMU's binary is `binaries/linux64/kingpin.so`.
pub const MODEL_IDENTIFIER: &str = "kingpin";

/// Online metrics, updated after every internal step (they need the history, not just the state).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct Online {
    cones_touched: Vec<bool>,
    peak_lateral_acceleration: Peak,
    peak_load_transfer: Peak,
    /// (release time, steering-wheel angle held then).
    released: Option<(f64, f64)>,
    return_time: Option<f64>,
    pull: Pull,
}

/// The straight-pull measures: the torque that held the wheel, the pose at hands-off, and the drift
/// at the 100 m mark.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct Pull {
    holding_torque: f64,
    /// Path x, y and heading at hands-off.
    origin: Option<[f64; 3]>,
    /// (lateral deviation, heading change) frozen at the 100 m mark.
    drift: Option<[f64; 2]>,
}

impl Pull {
    /// Lateral deviation from the hands-off line and heading change since hands-off (zero before).
    fn since_release(&self, x: &SVector<f64, STATES>) -> [f64; 2] {
        let Some([x0, y0, psi0]) = self.origin else {
            return [0.0; 2];
        };
        let (dx, dy) = (x[vehicle::PATH] - x0, x[vehicle::PATH + 1] - y0);
        let (s, c) = libm::sincos(psi0);
        [dy * c - dx * s, x[vehicle::PATH + 2] - psi0]
    }
}

/// Whether the manoeuvre is the straight pull.
fn settings_pull(settings: Option<Settings>) -> bool {
    matches!(
        settings.map(|s| s.manoeuvre),
        Some(Manoeuvre::StraightPull { .. })
    )
}

/// The kingpin FMU model: the coupled model's state plus what it was last read with.
#[derive(Clone, Serialize, Deserialize)]
pub struct KingpinFmu {
    x: Vec<f64>,
    params: Option<VehicleParams>,
    settings: Option<Settings>,
    road: Option<RoadProfile>,
    /// The solver with the step it proposed last.
    method: Method,
    /// Distance travelled at the current communication point, m.
    distance: f64,
    online: Online,
    start_time: f64,
    /// Rebuilt from `params` after deserialization (deterministically, so bit-identical).
    #[serde(skip)]
    statics: Option<Statics>,
    /// Scratch for the derivative; carries the steering-geometry cache between steps. Only a cache:
    /// every value in it is recomputed from the state when its key differs.
    #[serde(skip)]
    scratch: Aux,
    /// Where the integration stands (at or past the current communication point, with ẋ there
    /// and its last step), valid while the inputs equal `frontier_inputs`.
    // Boxed: it is handed from step to step, and its dense step is a few kB.
    frontier: Option<Box<Frontier<STATES>>>,
    frontier_inputs: Vec<f64>,
    /// The online metrics' sample at the frontier when it has passed the communication point.
    ahead: Option<Sample>,
    /// The stationary ride outputs (sprung-mass and seat Wk RMS, dynamic load) at the speed (bits)
    /// they were computed for. Only a cache: recomputed, to the same bits, whenever the speed or
    /// the parameters differ.
    #[serde(skip)]
    spectrum: Option<(u64, [f64; 3])>,
    /// The lane change's cones for the course they were laid out for (the hit test runs after
    /// every internal step). Only a cache.
    #[serde(skip)]
    cones: Option<(LaneChange, Vec<[f64; 2]>)>,
}

/// The value references of the input variables (from the table, found once).
fn input_refs() -> &'static [usize] {
    static INPUTS: std::sync::OnceLock<Vec<usize>> = std::sync::OnceLock::new();
    INPUTS.get_or_init(|| {
        real_variables()
            .iter()
            .filter(|v| v.causality == fmi::variables::Causality::Input)
            .map(|v| v.vr as usize)
            .collect()
    })
}

impl KingpinFmu {
    /// Re-read parameters when any changed (tunable ones take effect at the next communication point).
    fn refresh(&mut self, store: &mut Store) -> Result<(), ParameterError> {
        if store.parameters_changed || self.params.is_none() {
            let params = match self.params.take() {
                // Only tunable parameters can change after initialization: the rest stay
                // bit-identical.
                Some(mut old) => {
                    apply_parameters(&mut old, &store.real, true);
                    old
                }
                None => read_params(store),
            };
            let statics = params.statics()?;
            for (r, value) in calculated_parameters(&params, &statics) {
                store.real[r as usize] = value;
            }
            self.params = Some(params);
            self.statics = Some(statics);
            // The steering cache is keyed on the wheel angle only: new parameters invalidate it,
            // and the stationary ride response.
            self.scratch = Aux::default();
            self.spectrum = None;
            if self.settings.is_none() {
                self.settings = Some(read_settings(store));
            }
            store.parameters_changed = false;
        } else if self.statics.is_none() {
            self.statics = self
                .params
                .as_ref()
                .map(VehicleParams::statics)
                .transpose()?;
        }
        Ok(())
    }

    /// Evaluate the model at the current state and time `t` and write the outputs.
    fn evaluate_and_write(&mut self, store: &mut Store, t: f64) {
        let (Some(p), Some(s)) = (&self.params, &self.statics) else {
            return;
        };
        let Some(settings) = self.settings else {
            return;
        };
        let x = SVector::<f64, STATES>::from_column_slice(&self.x);
        let mut aux = Aux::default();
        let mut plant = Plant {
            p,
            s,
            settings: &settings,
            store,
            road: self.road.as_mut(),
            origin: (t, self.distance),
            released: self.online.released.is_some(),
            measuring: t + CLOCK_TOLERANCE * t.abs().max(1.0) >= settings.measurement_start,
            aux: &mut aux,
            evaluated: None,
            inside: t,
        };
        plant.derivative(t, &x);
        let inputs = plant.evaluated.unwrap_or_else(|| plant.inputs(t, &x));
        self.update_spectrum(store, inputs.speed);
        self.write_outputs(store, t, &aux, &inputs);
    }

    /// The stationary ride outputs at `speed` on the ISO 8608 road of `road.class`, once per speed
    /// and parameter set (docs/model.md §6.1): 0 on other roads, NaN where the linearisation
    /// gives no answer.
    fn update_spectrum(&mut self, store: &Store, speed: f64) {
        if self.spectrum.is_some_and(|(key, _)| key == speed.to_bits()) {
            return;
        }
        let on_road = self.settings.is_some_and(|s| s.road == RoadMode::Iso8608);
        let values = match (&self.params, &self.statics) {
            (Some(p), Some(s)) if on_road => {
                let class =
                    (store.integer[I::RoadClass as usize] - road_class::A).clamp(0, 7) as u32;
                ride_spectrum::stationary(p, s, speed, class_psd(class))
                    .map_or([f64::NAN; 3], |r| {
                        [r.sprung_wk_rms, r.seat_wk_rms, r.dynamic_load]
                    })
            }
            _ => [0.0; 3],
        };
        self.spectrum = Some((speed.to_bits(), values));
    }

    /// Write every output at time `t` from the current state, `aux` and `inputs` evaluated there.
    fn write_outputs(&self, store: &mut Store, t: f64, aux: &Aux, inputs: &Inputs) {
        if let Some(o) = self.outputs(t, aux, inputs) {
            variables::write_outputs(&o, &mut store.real);
        }
    }
}

impl Model for KingpinFmu {
    fn info() -> ModelInfo {
        model_info()
    }

    fn new() -> Self {
        KingpinFmu {
            x: vec![0.0; STATES],
            params: None,
            settings: None,
            road: None,
            method: Method::Rk4 { step: 1e-3 },
            distance: 0.0,
            online: Online::default(),
            start_time: 0.0,
            statics: None,
            scratch: Aux::default(),
            frontier: None,
            frontier_inputs: Vec::new(),
            ahead: None,
            spectrum: None,
            cones: None,
        }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), String> {
        store.parameters_changed = true;
        self.params = None;
        self.settings = None;
        self.refresh(store).map_err(|e| e.to_string())?;
        let mut settings = read_settings(store);
        if let (Some(p), Some(s)) = (&self.params, &self.statics) {
            settings.manoeuvre = with_reference_amplitude(store, p, s, settings.manoeuvre)?;
        }
        self.settings = Some(settings);
        self.x = vec![0.0; STATES];
        if settings.torque_control {
            self.x[vehicle::SW] = store.real[R::SteeringWheelAngle as usize];
        }
        self.road = match settings.road {
            RoadMode::Iso8608 => {
                // Classes A…H are the consecutive codes from road_class::A: the PSD index k of 16·4^k.
                let class =
                    (store.integer[I::RoadClass as usize] - road_class::A).clamp(0, 7) as u32;
                let seed = store.integer[I::RoadSeed as usize].max(0) as u64;
                Some(RoadProfile::new(
                    class_psd(class),
                    seed,
                    store.real[R::Wheelbase as usize],
                ))
            }
            _ => None,
        };
        // The car starts at rest in equilibrium on the road under its wheels.
        let road = match (&mut self.road, settings.road) {
            (Some(road), _) => road.at(0.0).0,
            (None, RoadMode::External) => {
                [R::RoadZfl, R::RoadZfr, R::RoadZrl, R::RoadZrr].map(|v| store.real[v as usize])
            }
            _ => [0.0; 4],
        };
        if let (Some(p), Some(s)) = (&self.params, &self.statics) {
            let cannot = |why: &str| {
                format!(
                    "no static equilibrium on the road heights {road:?} m at the start (fl, fr, rl, rr): {why}"
                )
            };
            let rest = equilibrium::equilibrium(p, s, road)
                .ok_or_else(|| cannot("the car cannot stand there"))?;
            let mut aux = Aux::default();
            let inputs = Inputs {
                speed: 1.0,
                road,
                road_rate: [0.0; 4],
                steer: SteerInput::Angle(0.0, 0.0),
                measuring: true,
            };
            derivative(p, s, &rest, &inputs, &mut aux);
            if let Some(reason) = divergence(&rest, &aux) {
                return Err(cannot(&reason));
            }
            self.x[..vehicle::NQ].copy_from_slice(&rest.as_slice()[..vehicle::NQ]);
            self.x[vehicle::LAG..].copy_from_slice(&rest.as_slice()[vehicle::LAG..]);
        }
        self.method = settings.method;
        self.frontier = None;
        self.ahead = None;
        self.distance = 0.0;
        self.online = Online::default();
        self.start_time = start_time;
        self.remember_inputs(store);
        self.evaluate_and_write(store, start_time);
        Ok(())
    }

    fn step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), StepFailure> {
        let reread = store.parameters_changed;
        self.refresh(store)
            .map_err(|e| StepFailure::Error(e.to_string()))?;
        let (Some(p), Some(s), Some(settings)) = (&self.params, &self.statics, self.settings)
        else {
            return Err(StepFailure::Error("the model was not initialized".into()));
        };
        step_plan::check_budget(&self.method, &settings, h)?;
        let end = t + h;
        let eps = CLOCK_TOLERANCE * t.abs().max(1.0);
        let (cuts, inner) = step_plan::cuts(&settings, t, end, eps);
        let events = settings.manoeuvre.events();
        let input_speed = store.real[R::Speed as usize];
        let same_inputs = self.same_inputs(store);
        let x_t = SVector::<f64, STATES>::from_column_slice(&self.x);
        let unchanged = !reread && same_inputs;
        let (mut frontier, mut ahead) = resume(
            &mut self.frontier,
            &mut self.ahead,
            (t, x_t),
            eps,
            unchanged,
        );
        let cones = lane_cones(&mut self.cones, &settings.manoeuvre);
        let stops = step_plan::Stops::of(&settings);
        let mut online = std::mem::take(&mut self.online);
        let mut method = self.method;
        let mut budget = settings.max_steps;
        let origin = (t, self.distance);
        let mut plant = Plant {
            p,
            s,
            settings: &settings,
            store,
            road: self.road.as_mut(),
            origin,
            released: online.released.is_some(),
            measuring: t + eps >= settings.measurement_start,
            aux: &mut self.scratch,
            evaluated: None,
            inside: 0.5 * (t + cuts[0]),
        };
        let mut reported = (t, x_t);
        let mut from = t;
        let mut failure = None;
        for &to in &cuts[..=inner] {
            // Steering release: from now on the column is integrated, starting where it was held.
            // The release is an event, so the integration stands on it.
            if let (None, Some(at)) = (online.released, settings.manoeuvre.release_time())
                && at <= from + eps
            {
                let x = release(&mut plant, &mut online, from, at, reported.1);
                *frontier = Frontier::at(from, x);
                reported = (from, x);
                ahead = None;
            }
            new_piece(&mut plant, &mut frontier, &events, (from, to), eps);
            let stop = stops.of_interval(from, to, end, same_inputs, eps);
            // The rest of the step that had passed the last communication point, once it ends.
            if frontier.t <= to + eps {
                if let Some(sample) = ahead.take() {
                    let end_of = (frontier.t, frontier.x);
                    watch(
                        &mut online,
                        &settings,
                        cones,
                        &mut reported,
                        end_of,
                        &sample,
                        input_speed,
                    );
                }
            }
            // When the derivative was last evaluated, and so what `plant.aux` holds.
            let mut evaluated = f64::NAN;
            let mut advanced = Ok(());
            if frontier.t < to - eps {
                advanced = method.advance(
                    &mut plant,
                    &mut frontier,
                    to,
                    stop,
                    &mut budget,
                    |plant, step| {
                        if let Some(reason) = divergence(step.x1, plant.aux) {
                            return Err((step.t0, reason));
                        }
                        evaluated = step.t1;
                        let sample = Sample::at_step_end(plant.aux);
                        if step.t1 <= to + eps {
                            update_online(
                                &mut online,
                                &settings,
                                cones,
                                &step,
                                &sample,
                                input_speed,
                            );
                            reported = (step.t1, *step.x1);
                        } else {
                            ahead = Some(sample);
                        }
                        let travelled =
                            origin.1 + settings.manoeuvre.distance(t, step.t1, input_speed);
                        if let Some(road) = plant.road.as_deref_mut() {
                            road.passed(travelled);
                        }
                        Ok(())
                    },
                );
            }
            match advanced {
                Ok(()) => {
                    if frontier.t > to + eps {
                        // The last step passed `to`: the state there from its continuous
                        // extension, and the quantities there for the outputs and the metrics.
                        let x = frontier.state_at(to, eps).unwrap_or(frontier.x);
                        plant.derivative(to, &x);
                        let sample = Sample::inside_step(plant.aux);
                        watch(
                            &mut online,
                            &settings,
                            cones,
                            &mut reported,
                            (to, x),
                            &sample,
                            input_speed,
                        );
                    } else if (evaluated - frontier.t).abs() > eps || evaluated.is_nan() {
                        // The integration stood at `to` already: its quantities there anew.
                        plant.derivative(to, &reported.1);
                    }
                    from = to;
                }
                Err(f) => {
                    failure = Some(step_plan::step_failure(f, end));
                    break;
                }
            }
        }
        // After a completed step the last derivative call was at (end, x): its quantities are the
        // outputs'. After a failure the state is the last accepted one.
        let x = failure.as_ref().map_or(reported.1, |_| frontier.x);
        let at_end = failure
            .is_none()
            .then(|| plant.evaluated.unwrap_or_else(|| plant.inputs(end, &x)));
        self.online = online;
        self.method = method;
        self.x.copy_from_slice(x.as_slice());
        let reached = match &failure {
            Some(StepFailure::Diverged { last_time, .. }) => *last_time,
            Some(StepFailure::Error(_)) => t,
            None => end,
        };
        self.distance = origin.1 + settings.manoeuvre.distance(t, reached, input_speed);
        match at_end {
            Some(inputs) => self.keep_and_write(store, frontier, ahead, end, &inputs),
            None => self.evaluate_and_write(store, reached),
        }
        failure.map_or(Ok(()), Err)
    }
}

impl KingpinFmu {
    /// Whether the inputs in `store` are, bit for bit, those the kept frontier was computed with.
    fn same_inputs(&self, store: &Store) -> bool {
        self.frontier_inputs.len() == input_refs().len()
            && (input_refs().iter().zip(&self.frontier_inputs))
                .all(|(&i, seen)| store.real[i].to_bits() == seen.to_bits())
    }

    /// The inputs in `store`, as the state was computed with them: the first step, and every step
    /// after one whose frontier was kept, then knows whether they changed (`same_inputs`). At the
    /// start they have not unless the importer changed them, so the first steps too may pass the
    /// communication point, and the solution does not depend on where the first one falls.
    fn remember_inputs(&mut self, store: &Store) {
        self.frontier_inputs.clear();
        (self.frontier_inputs).extend(input_refs().iter().map(|&i| store.real[i]));
    }

    /// After a completed step: the frontier and its sample kept for the next step with the inputs
    /// they were computed with, and the outputs at `end` written.
    fn keep_and_write(
        &mut self,
        store: &mut Store,
        frontier: Box<Frontier<STATES>>,
        ahead: Option<Sample>,
        end: f64,
        inputs: &Inputs,
    ) {
        self.frontier = Some(frontier);
        self.ahead = ahead;
        self.remember_inputs(store);
        self.update_spectrum(store, inputs.speed);
        self.write_outputs(store, end, &self.scratch, inputs);
    }
}

/// Where the step from `t` (state `x_t`) starts: the adaptive solver's last step (`frontier`, with
/// the metrics' sample there, `ahead`) may have passed t, and the integration continues from where
/// it stands while nothing it was computed with has changed (`unchanged`), so where the
/// communication points fall does not change the solution (docs/model.md §8); else afresh from
/// (t, x_t).
fn resume(
    frontier: &mut Option<Box<Frontier<STATES>>>,
    ahead: &mut Option<Sample>,
    (t, x_t): (f64, SVector<f64, STATES>),
    eps: f64,
    unchanged: bool,
) -> (Box<Frontier<STATES>>, Option<Sample>) {
    let kept = frontier.take().filter(|f| unchanged && f.knows(t, eps));
    let ahead = kept.as_ref().and(ahead.take());
    (
        kept.unwrap_or_else(|| Box::new(Frontier::at(t, x_t))),
        ahead,
    )
}

/// The plant set for the interval `from`..`to`; where it begins a new piece of the inputs, the
/// last derivative belonged to the piece before it and is not reused: at an event, and at the
/// measurement start (the ride integrals run from there).
fn new_piece(
    plant: &mut Plant<'_>,
    frontier: &mut Frontier<STATES>,
    events: &[f64],
    (from, to): (f64, f64),
    eps: f64,
) {
    plant.inside = 0.5 * (from + to);
    if events.iter().any(|e| (e - from).abs() <= eps) {
        frontier.fsal = None;
    }
    let measuring = from + eps >= plant.settings.measurement_start;
    if measuring != plant.measuring {
        plant.measuring = measuring;
        frontier.fsal = None;
    }
}

/// The online metrics shown the solution's piece from `reported` to `to` (time, state) with its
/// `sample` there; `reported` moves to `to`. They see the solution in pieces that end at internal
/// steps' ends and at communication points: `reported` is where they stand, and the step keeps
/// their sample at the frontier (`ahead`) when that has passed the communication point; `speed`
/// is the forward-speed input.
fn watch(
    online: &mut Online,
    settings: &Settings,
    cones: &[[f64; 2]],
    reported: &mut (f64, SVector<f64, STATES>),
    to: (f64, SVector<f64, STATES>),
    sample: &Sample,
    speed: f64,
) {
    let piece = Accepted {
        t0: reported.0,
        x0: &reported.1,
        t1: to.0,
        x1: &to.1,
    };
    update_online(online, settings, cones, &piece, sample, speed);
    *reported = to;
}

/// The lane change's cones, laid once per course (`laid` keeps them between steps); none for the
/// other manoeuvres.
fn lane_cones<'a>(
    laid: &'a mut Option<(LaneChange, Vec<[f64; 2]>)>,
    manoeuvre: &Manoeuvre,
) -> &'a [[f64; 2]] {
    match *manoeuvre {
        Manoeuvre::LaneChange { course, .. } => {
            if laid.as_ref().is_none_or(|(c, _)| *c != course) {
                *laid = Some((course, course.cones()));
            }
            laid.as_ref().map_or(&[], |(_, c)| c.as_slice())
        }
        _ => &[],
    }
}

/// The steering release at `at`, with the integration standing at `from` in state `x`: from now
/// on the column is integrated, starting where it was held. Records the torque that held the
/// wheel (the steering torque at the release state) and the pose at hands-off; returns the state
/// with the column's angle and rate set.
fn release(
    plant: &mut Plant<'_>,
    online: &mut Online,
    from: f64,
    at: f64,
    mut x: SVector<f64, STATES>,
) -> SVector<f64, STATES> {
    let held = match plant.inputs(from, &x).steer {
        SteerInput::Angle(a, _) => a,
        SteerInput::Torque(_) => x[vehicle::SW],
    };
    plant.derivative(from, &x);
    online.pull.holding_torque = plant.aux.steering_torque;
    online.pull.origin = Some([x[vehicle::PATH], x[vehicle::PATH + 1], x[vehicle::PATH + 2]]);
    x[vehicle::SW] = held;
    x[vehicle::SW + 1] = 0.0;
    online.released = Some((at, held));
    plant.released = true;
    x
}

#[cfg(test)]
mod tests {
    use fmi::variables::{Causality, Kind};

    use super::outputs::Outputs;
    use super::variables::{manoeuvre, solver_method};
    use super::*;
    use crate::model::logan;

    #[test]
    fn every_output_row_reads_its_own_field_and_every_field_is_read() {
        // Number every leaf of an Outputs 1, 2, 3, … through its serde form, write it, and read
        // the store back: each Output row must carry a different leaf, and all leaves appear.
        fn number(v: &mut serde_json::Value, next: &mut f64) {
            match v {
                serde_json::Value::Number(_) => {
                    *next += 1.0;
                    *v = serde_json::json!(*next);
                }
                serde_json::Value::Array(a) => a.iter_mut().for_each(|x| number(x, next)),
                serde_json::Value::Object(o) => o.values_mut().for_each(|x| number(x, next)),
                _ => {}
            }
        }
        let mut value = serde_json::to_value(Outputs::default()).unwrap_or_default();
        let mut leaves = 0.0;
        number(&mut value, &mut leaves);
        let o: Outputs = serde_json::from_value(value).unwrap_or_else(|e| panic!("{e}"));
        let variables = real_variables();
        let mut real = vec![0.0; variables.len()];
        variables::write_outputs(&o, &mut real);
        let outputs: Vec<&fmi::variables::Variable> = variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .collect();
        let bound: Vec<u32> = variables::bound_outputs()
            .iter()
            .map(|r| *r as u32)
            .collect();
        for v in &outputs {
            assert!(
                bound.contains(&v.vr),
                "{} reads no field of Outputs",
                v.name
            );
        }
        assert_eq!(bound.len(), outputs.len(), "only Output rows are bound");
        let mut seen: Vec<f64> = outputs.iter().map(|v| real[v.vr as usize]).collect();
        seen.sort_by(f64::total_cmp);
        let every: Vec<f64> = (1..=leaves as usize).map(|k| k as f64).collect();
        assert_eq!(seen, every, "each row its own field, each field a row");
    }

    /// A valid value of a parameter other than `v` within `[min, max]`.
    fn other(v: f64, min: Option<f64>, max: Option<f64>) -> f64 {
        let (lo, hi) = (min.unwrap_or(f64::MIN), max.unwrap_or(f64::MAX));
        let up = if v == 0.0 { 0.01 } else { v * 1.1 };
        if up <= hi && up >= lo {
            up
        } else {
            v - 0.1 * (v - lo)
        }
    }

    /// Every Real parameter of the table reaches the model: changing it alone changes the vehicle
    /// parameters, or the settings of at least one manoeuvre with one of the solvers, as the FMU
    /// reads them.
    #[test]
    fn every_parameter_row_reaches_the_model() {
        let info = model_info();
        let base = Store::from_start_values(&info);
        let read = |s: &Store| {
            let p = read_params(s);
            // The calculated on-centre ratio, as `refresh` writes it before the settings are read.
            let mut s = s.clone();
            s.real[R::SteeringRatio as usize] = p.statics().map_or(f64::NAN, |st| st.ratio);
            let s = &s;
            let mut settings = Vec::new();
            for solver in [
                solver_method::TSIT5,
                solver_method::DOPRI5,
                solver_method::RK4,
            ] {
                for m in manoeuvre::EXTERNAL..=manoeuvre::STRAIGHT_ROUGH_ROAD {
                    let mut s = s.clone();
                    s.integer[I::Manoeuvre as usize] = m;
                    s.integer[I::SolverMethod as usize] = solver;
                    settings.push(read_settings(&s));
                }
            }
            (p, settings)
        };
        let reference = read(&base);
        let mut checked = 0;
        for v in &info.variables {
            let Kind::Real {
                start, min, max, ..
            } = &v.kind
            else {
                continue;
            };
            if v.causality != Causality::Parameter {
                continue;
            }
            let mut s = base.clone();
            let value = start.unwrap_or(0.0);
            s.real[v.vr as usize] = other(value, *min, *max);
            assert_ne!(read(&s), reference, "{} does not reach the model", v.name);
            checked += 1;
        }
        assert!(checked >= 75, "{checked} parameters");
    }

    /// The default vehicle is the table's start values, and its tyres carry their static loads.
    #[test]
    fn the_default_vehicle_is_the_table_s_start_values() {
        let p = default_vehicle();
        assert_eq!(p.mass, logan::MASS.value);
        assert_eq!(p.front[0].hardpoints.lca_outer, logan::LCA_OUTER.at);
        let mirror = logan::TIEROD_INNER.at;
        assert_eq!(
            p.front[1].hardpoints.tierod_inner,
            [mirror[0], -mirror[1], mirror[2]]
        );
        assert_eq!(p.rear_wheel_radius, logan::WHEEL_RADIUS.value);
        assert!((p.track_front() - logan::TRACK_FRONT.value).abs() < 1e-12);
        assert!(p.tyres[1].nominal_load > 2000.0 && p.tyres[3].nominal_load > 1000.0);
    }
}
