//! The FMU adapter: the variable table ([`variables`]) and [`KingpinFmu`], which maps FMU variables
//! onto the plain-Rust model and implements `fmi::export::Model`.

pub mod variables;

use fmi::export::{Model, StepFailure, Store, sub_steps};
use fmi::variables::{DefaultExperiment, EnumerationType, ModelInfo, Unit};
use nalgebra::Vector4;
use serde::{Deserialize, Serialize};

use crate::model::linear_handling::{LinearParams, LinearSystem, lateral_acceleration, system};
use variables::{I, MANOEUVRES, R, integer_variables, real_variables};

/// The model identifier: the FMU's binary is `binaries/linux64/kingpin.so`.
pub const MODEL_IDENTIFIER: &str = "kingpin";

/// The FMU's units: name and SI exponents [kg, m, s, A, K, mol, cd, rad], with display units.
fn units() -> Vec<Unit> {
    let deg = 180.0 / std::f64::consts::PI;
    let u = |name: &str, base: [i32; 8], display: &[(&str, f64)]| Unit {
        name: name.into(),
        base,
        display: display
            .iter()
            .map(|(n, f)| ((*n).to_string(), *f, 0.0))
            .collect(),
    };
    vec![
        u("s", [0, 0, 1, 0, 0, 0, 0, 0], &[]),
        u("m", [0, 1, 0, 0, 0, 0, 0, 0], &[("mm", 1000.0)]),
        u("kg", [1, 0, 0, 0, 0, 0, 0, 0], &[]),
        u("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], &[]),
        u("rad", [0, 0, 0, 0, 0, 0, 0, 1], &[("deg", deg)]),
        u("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], &[("deg/s", deg)]),
        u("m/s", [0, 1, -1, 0, 0, 0, 0, 0], &[("km/h", 3.6)]),
        u(
            "m/s2",
            [0, 1, -2, 0, 0, 0, 0, 0],
            &[("g", 1.0 / crate::model::linear_handling::G)],
        ),
        u("N/m", [1, 0, -2, 0, 0, 0, 0, 0], &[]),
        u("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]),
        u("N/rad", [1, 1, -2, 0, 0, 0, 0, -1], &[("N/deg", 1.0 / deg)]),
        u(
            "N.m/rad",
            [1, 2, -2, 0, 0, 0, 0, -1],
            &[("N.m/deg", 1.0 / deg)],
        ),
        u(
            "rad.s2/m",
            [0, -1, 2, 0, 0, 0, 0, 1],
            &[("deg/g", deg * crate::model::linear_handling::G)],
        ),
    ]
}

/// The full description of the kingpin FMU.
pub fn model_info() -> ModelInfo {
    let mut variables = real_variables();
    variables.extend(integer_variables());
    ModelInfo {
        model_name: "kingpin".into(),
        model_identifier: MODEL_IDENTIFIER.into(),
        description: "Vehicle handling model (seed paper Appendix 4: linear 3-DOF yaw-roll) with Renault Logan I defaults".into(),
        author: "kingpin developers".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: format!("kingpin {}", env!("CARGO_PKG_VERSION")),
        units: units(),
        enumerations: vec![EnumerationType {
            name: "Manoeuvre".into(),
            items: MANOEUVRES.iter().map(|(v, n, d)| ((*n).to_string(), *v, (*d).to_string())).collect(),
        }],
        log_categories: Vec::new(),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 5.0, step_size: 0.01, tolerance: 1e-6 },
        variables,
    }
}

/// Which steering input drives the model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
enum Manoeuvre {
    External,
    StepSteer {
        amplitude: f64,
        start: f64,
        rate: f64,
    },
}

impl Manoeuvre {
    /// Steering-wheel angle at time `t`; `held` is the input value for `External`.
    fn wheel_angle(self, t: f64, held: f64) -> f64 {
        match self {
            Manoeuvre::External => held,
            Manoeuvre::StepSteer {
                amplitude,
                start,
                rate,
            } => {
                let ramp = ((t - start) * rate).clamp(0.0, amplitude.abs());
                ramp.copysign(amplitude)
            }
        }
    }
}

/// Parameters read from the store, plus the system matrices they give.
#[derive(Debug, Clone)]
struct Derived {
    sys: LinearSystem,
    speed: f64,
}

/// The kingpin FMU model: state vector plus the parameters last read from the store.
#[derive(Clone, Serialize, Deserialize)]
pub struct KingpinFmu {
    x: [f64; 4],
    params: Option<LinearParams>,
    manoeuvre: Option<Manoeuvre>,
    ratio: f64,
    dt: f64,
    /// Rebuilt from `params` after deserialization (deterministically, so bit-identical).
    #[serde(skip)]
    derived: Option<Derived>,
}

fn read_params(s: &Store) -> LinearParams {
    let r = |v: R| s.real[v as usize];
    LinearParams {
        mass: r(R::Mass),
        sprung_mass: r(R::SprungMass),
        wheelbase: r(R::Wheelbase),
        cg_to_front: r(R::CgToFront),
        roll_arm: r(R::RollArm),
        yaw_inertia: r(R::YawInertia),
        roll_inertia: r(R::RollInertia),
        roll_yaw_product: r(R::RollYawProduct),
        track_front: r(R::TrackFront),
        track_rear: r(R::TrackRear),
        wheel_rate_front: r(R::WheelRateFront),
        wheel_rate_rear: r(R::WheelRateRear),
        damping_front: r(R::DampingFront),
        damping_rear: r(R::DampingRear),
        arb_front: r(R::ArbFront),
        arb_rear: r(R::ArbRear),
        cornering_front: r(R::CorneringFront),
        cornering_rear: r(R::CorneringRear),
        roll_steer_front: r(R::RollSteerFront),
        roll_steer_rear: r(R::RollSteerRear),
        roll_rate_slip_front: r(R::RollRateSlipFront),
        roll_rate_slip_rear: r(R::RollRateSlipRear),
        camber_thrust_front: r(R::CamberThrustFront),
        camber_thrust_rear: r(R::CamberThrustRear),
        overturning_front: r(R::OverturningFront),
        overturning_rear: r(R::OverturningRear),
    }
}

impl KingpinFmu {
    /// Re-read parameters if any changed (tunable ones take effect at the next communication point).
    fn refresh(&mut self, store: &mut Store) -> Result<(), String> {
        if !store.parameters_changed && self.derived.is_some() {
            return Ok(());
        }
        if store.parameters_changed {
            let params = read_params(store);
            params.check()?;
            let manoeuvre = match store.integer[I::Manoeuvre as usize] {
                1 => Manoeuvre::External,
                _ => Manoeuvre::StepSteer {
                    amplitude: store.real[R::StepAmplitude as usize],
                    start: store.real[R::StepStart as usize],
                    rate: store.real[R::StepRate as usize],
                },
            };
            self.params = Some(params);
            self.manoeuvre = Some(manoeuvre);
            self.ratio = store.real[R::SteeringRatio as usize];
            self.dt = store.real[R::SolverStep as usize];
            store.real[R::UndersteerGradient as usize] = self
                .params
                .as_ref()
                .map_or(0.0, |p| p.understeer_gradient());
            store.real[R::RollStiffness as usize] =
                self.params.as_ref().map_or(0.0, |p| p.roll_stiffness());
            store.parameters_changed = false;
        }
        let params = self.params.as_ref().ok_or("parameters were never read")?;
        let speed = store.real[R::Speed as usize];
        let sys = system(params, speed)
            .ok_or("the mass matrix is singular (check inertias and vehicle.roll_arm)")?;
        self.derived = Some(Derived { sys, speed });
        Ok(())
    }

    fn write_outputs(&self, store: &mut Store, t: f64) {
        let Some(d) = &self.derived else { return };
        let x = Vector4::from(self.x);
        let held = store.real[R::SteeringWheelAngle as usize];
        let wheel = self.manoeuvre.map_or(held, |m| m.wheel_angle(t, held));
        let delta = wheel / self.ratio;
        let out = &mut store.real;
        out[R::YawRate as usize] = x[1];
        out[R::LateralAcceleration as usize] = lateral_acceleration(&d.sys, d.speed, &x, delta);
        out[R::LateralVelocity as usize] = x[0];
        out[R::Sideslip as usize] = x[0].atan2(d.speed);
        out[R::RollAngle as usize] = x[2];
        out[R::RollRate as usize] = x[3];
        out[R::RoadWheelAngle as usize] = delta;
        out[R::AppliedWheelAngle as usize] = wheel;
    }
}

impl Model for KingpinFmu {
    fn info() -> ModelInfo {
        model_info()
    }

    fn new() -> Self {
        KingpinFmu {
            x: [0.0; 4],
            params: None,
            manoeuvre: None,
            ratio: 1.0,
            dt: 0.001,
            derived: None,
        }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), String> {
        store.parameters_changed = true;
        self.refresh(store)?;
        self.x = [0.0; 4];
        self.write_outputs(store, start_time);
        Ok(())
    }

    fn step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), StepFailure> {
        self.refresh(store).map_err(StepFailure::Error)?;
        let (Some(d), Some(manoeuvre)) = (&self.derived, self.manoeuvre) else {
            return Err(StepFailure::Error("the model was not initialized".into()));
        };
        let held = store.real[R::SteeringWheelAngle as usize];
        let ratio = self.ratio;
        let delta = |time: f64| manoeuvre.wheel_angle(time, held) / ratio;
        let mut x = Vector4::from(self.x);
        for (ts, dt) in sub_steps(t, h, self.dt) {
            let next = d.sys.rk4(&x, ts, dt, delta);
            if let Some(reason) = divergence(&next) {
                self.x = x.into();
                self.write_outputs(store, ts);
                return Err(StepFailure::Diverged {
                    last_time: ts,
                    reason,
                });
            }
            x = next;
        }
        self.x = x.into();
        self.write_outputs(store, t + h);
        Ok(())
    }
}

/// Why a state is unphysical for a linear handling model, naming the quantity.
fn divergence(x: &Vector4<f64>) -> Option<String> {
    let names = ["lateral velocity", "yaw rate", "roll angle", "roll rate"];
    if let Some(i) = (0..4).find(|&i| !x[i].is_finite()) {
        return Some(format!("{} is not finite", names[i]));
    }
    if x[2].abs() > 0.5 {
        return Some(format!(
            "roll angle {:.1} deg exceeds 28.6 deg: the body rolled over",
            x[2].to_degrees()
        ));
    }
    if x[1].abs() > 10.0 {
        return Some(format!(
            "yaw rate {:.1} rad/s exceeds 10 rad/s: the vehicle spun",
            x[1]
        ));
    }
    None
}

/// Extra HTML for the FMU's documentation page.
pub const DOCUMENTATION: &str = r#"<h2>Manoeuvres</h2>
<p><code>manoeuvre = 2</code> (step_steer, the default) ramps the steering wheel to
<code>manoeuvre.step.amplitude</code>; <code>manoeuvre = 1</code> (external) reads the input
<code>steering.wheel_angle</code>, held constant over each communication step.</p>
<pre>fmpy simulate kingpin.fmu --start-values manoeuvre 2 manoeuvre.step.amplitude 0.5 --show-plot</pre>
<p>The model diverging (roll over, spin, non-finite state) makes fmi2DoStep return fmi2Discard with a
message naming the quantity and the time.</p>"#;
