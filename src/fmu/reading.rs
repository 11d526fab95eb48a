//! What the FMU's variables say, read from the store: the model's description ([`model_info`]:
//! units, variables, enumerations), the vehicle's parameters and the run's settings (manoeuvre,
//! road, solver), and the calculated parameters that follow from the parameters. One table
//! ([`super::variables`]) is the source of both.

use fmi::export::Store;
use fmi::variables::{DefaultExperiment, ModelInfo, Unit};
use serde::{Deserialize, Serialize};

use super::variables::{
    I, R, apply_parameters, enumeration_types, integer_variables, joints, manoeuvre,
    real_variables, road_profile, solver_method, steering_control, tyre_model,
};
use super::{DEFAULT_TOLERANCE, MODEL_IDENTIFIER};
use crate::model::equilibrium;
use crate::model::linear_handling::G;
use crate::model::macpherson::MacphersonGeometry;
use crate::model::manoeuvres::Manoeuvre;
use crate::model::solver::{Method, Pair};
use crate::model::statics::Statics;
use crate::model::tyre::TyreModel;
use crate::model::vehicle::VehicleParams;
use metrics::iso3888::LaneChange;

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
        u("Hz", [0, 0, -1, 0, 0, 0, 0, 0], &[]),
        u("m", [0, 1, 0, 0, 0, 0, 0, 0], &[("mm", 1000.0)]),
        u("kg", [1, 0, 0, 0, 0, 0, 0, 0], &[]),
        u("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], &[]),
        u("N", [1, 1, -2, 0, 0, 0, 0, 0], &[]),
        u("N.m", [1, 2, -2, 0, 0, 0, 0, 0], &[]),
        u("rad", [0, 0, 0, 0, 0, 0, 0, 1], &[("deg", deg)]),
        u("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], &[("deg/s", deg)]),
        u("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1], &[("deg/s2", deg)]),
        u("m/s", [0, 1, -1, 0, 0, 0, 0, 0], &[("km/h", 3.6)]),
        u("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], &[("g", 1.0 / G)]),
        u("N/m", [1, 0, -2, 0, 0, 0, 0, 0], &[("N/mm", 1e-3)]),
        u("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]),
        u("N/rad", [1, 1, -2, 0, 0, 0, 0, -1], &[("N/deg", 1.0 / deg)]),
        u(
            "N.m/rad",
            [1, 2, -2, 0, 0, 0, 0, -1],
            &[("N.m/deg", 1.0 / deg)],
        ),
        u("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1], &[]),
        u("rad.s2/m", [0, -1, 2, 0, 0, 0, 0, 1], &[("deg/g", deg * G)]),
        u(
            "m/rad",
            [0, 1, 0, 0, 0, 0, 0, -1],
            &[("mm/rev", 2000.0 * std::f64::consts::PI)],
        ),
        u(
            "rad/m",
            [0, -1, 0, 0, 0, 0, 0, 1],
            &[("deg/mm", deg / 1000.0)],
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
        description: "Coupled Macpherson suspension, steering-axis, ride and handling vehicle model (Renault Logan I defaults)".into(),
        author: "kingpin developers".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: format!("kingpin {}", env!("CARGO_PKG_VERSION")),
        units: units(),
        enumerations: enumeration_types(),
        log_categories: Vec::new(),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 5.0, step_size: 0.01, tolerance: DEFAULT_TOLERANCE },
        variables,
    }
}

/// How the steering and the road are driven (read from the store with the parameters).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(super) struct Settings {
    pub(super) manoeuvre: Manoeuvre,
    pub(super) torque_control: bool,
    pub(super) road: RoadMode,
    /// The solver as configured (its carried step is in [`KingpinFmu::method`]).
    pub(super) method: Method,
    pub(super) max_steps: u64,
    pub(super) footprint: [f64; 2],
    /// When the ride RMS integrals start, s.
    pub(super) measurement_start: f64,
    /// The tyres' understeer gradient K (rad s²/m), which the preview driver allows for.
    pub(super) understeer: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(super) enum RoadMode {
    Smooth,
    Iso8608,
    External,
}

/// The vehicle as the store's parameters describe it: every parameter row's fields
/// (`variables::apply_parameters`), the tyre law from its enumeration, the nominal tyre loads.
pub(super) fn read_params(s: &Store) -> VehicleParams {
    let mut p = VehicleParams::default();
    apply_parameters(&mut p, &s.real, false);
    p.tyre_model = if s.integer[I::TyreModelSel as usize] == tyre_model::MAGIC_FORMULA {
        TyreModel::MagicFormula
    } else {
        TyreModel::Linear
    };
    p.steering.friction_speed = crate::model::steering::FRICTION_SPEED;
    if s.integer[I::SuspensionJoints as usize] == joints::RIGID {
        for f in &mut p.front {
            f.joints = crate::model::compliance::Joints::RIGID;
        }
        p.steering.rack_mount_rate = f64::INFINITY;
    }
    p.set_nominal_tyre_loads();
    p
}

/// The calculated parameters' values for the parameters `p` and their statics `s`: the static
/// figures, the front track and wheel radii, and the seed's planar symbols of each front corner's
/// hardpoints ([`MacphersonGeometry::of_points`]).
pub(super) fn calculated_parameters(p: &VehicleParams, s: &Statics) -> Vec<(R, f64)> {
    let mut out = vec![
        (R::SprungMass, s.sprung_mass),
        (
            R::FrontWheelRate,
            (s.front_dynamics(0).wheel_rate() + s.front_dynamics(1).wheel_rate()) / 2.0,
        ),
        (R::RollArmOut, s.roll_arm),
        (R::SteeringRatio, s.ratio),
        (R::RollStiffness, p.roll_stiffness_with_tyres()),
        (R::UndersteerGradient, p.understeer_gradient()),
        (R::TrackFront, p.track_front()),
    ];
    let rows = [
        [
            R::LambdaAFl,
            R::LambdaBFl,
            R::PhiFl,
            R::Omega0Fl,
            R::LambdaCFl,
            R::KnuckleAngleFl,
        ],
        [
            R::LambdaAFr,
            R::LambdaBFr,
            R::PhiFr,
            R::Omega0Fr,
            R::LambdaCFr,
            R::KnuckleAngleFr,
        ],
    ];
    let offsets = [
        [R::TopMountFl, R::HubOffsetFl, R::WheelRadiusFl],
        [R::TopMountFr, R::HubOffsetFr, R::WheelRadiusFr],
    ];
    for i in 0..2 {
        let g = MacphersonGeometry::of_points(s.front_dynamics(i).corner.points());
        let values = [g.lambda_a, g.lambda_b, g.phi, g.omega0, g.lambda_c, g.kappa];
        out.extend(rows[i].into_iter().zip(values));
        let wheel = [g.top_mount_offset, g.hub_offset, g.wheel_radius];
        out.extend(offsets[i].into_iter().zip(wheel));
    }
    out
}

/// The default vehicle: the table's start values read as the FMU reads them.
pub fn default_vehicle() -> VehicleParams {
    read_params(&Store::from_start_values(&model_info()))
}

/// The vehicle with the Real parameters `values` (name, value) set over the start values, as the
/// FMU reads them. Errors name a value that is not a Real parameter of the FMU or lies outside its
/// range.
pub fn vehicle_with(values: &[(String, f64)]) -> Result<VehicleParams, String> {
    let info = model_info();
    let mut store = Store::from_start_values(&info);
    for (name, value) in values {
        let variable = info
            .variables
            .iter()
            .find(|v| &v.name == name)
            .ok_or_else(|| format!("{name} is not a variable of the kingpin FMU"))?;
        let fmi::variables::Kind::Real { min, max, .. } = variable.kind else {
            return Err(format!("{name} is not a Real variable"));
        };
        if variable.causality != fmi::variables::Causality::Parameter {
            return Err(format!(
                "{name} is not a parameter (it is {:?})",
                variable.causality
            ));
        }
        let (lo, hi) = (
            min.unwrap_or(f64::NEG_INFINITY),
            max.unwrap_or(f64::INFINITY),
        );
        if !(lo..=hi).contains(value) {
            return Err(format!(
                "{name} = {value} lies outside its range [{lo}, {hi}]"
            ));
        }
        store.real[variable.vr as usize] = *value;
    }
    Ok(read_params(&store))
}

/// ISO 7401 §10–11: unless `manoeuvre.steering_amplitude` is given, the step's and the sine's
/// amplitude is the steering-wheel angle of the steady turn at `vehicle.speed` whose lateral
/// acceleration is the reference one, solved on the full model from [`read_settings`]'s linear
/// estimate; refused, naming both, when the car has no such turn.
pub(super) fn with_reference_amplitude(
    store: &Store,
    p: &VehicleParams,
    s: &Statics,
    manoeuvre: Manoeuvre,
) -> Result<Manoeuvre, String> {
    let r = |v: R| store.real[v as usize];
    let (Manoeuvre::Step { amplitude, .. } | Manoeuvre::Sine { amplitude, .. }) = manoeuvre else {
        return Ok(manoeuvre);
    };
    if r(R::SteeringAmplitude) != 0.0 {
        return Ok(manoeuvre);
    }
    let (u, target) = (r(R::Speed), r(R::TargetLateralAcceleration));
    let (angle, _) = equilibrium::steady_turn(p, s, u, target, amplitude).ok_or_else(|| {
        format!(
            "manoeuvre.target_lateral_acceleration = {target} m/s2 cannot be reached in a steady \
             turn at vehicle.speed = {u} m/s (no steady state: the tyres cannot give it); lower \
             it, or set manoeuvre.steering_amplitude"
        )
    })?;
    Ok(match manoeuvre {
        Manoeuvre::Step { start, rate, .. } => Manoeuvre::Step {
            amplitude: angle,
            start,
            rate,
        },
        Manoeuvre::Sine {
            start, frequency, ..
        } => Manoeuvre::Sine {
            amplitude: angle,
            start,
            frequency,
        },
        other => other,
    })
}

pub(super) fn read_settings(s: &Store) -> Settings {
    let r = |v: R| s.real[v as usize];
    let ratio = r(R::SteeringRatio);
    let l = r(R::Wheelbase);
    let k = read_params(s).understeer_gradient();
    // ISO 7401's amplitude for the reference steady-state a_y at the test speed, from the tyre
    // understeer gradient, unless given directly: the start of `with_reference_amplitude`'s solve.
    let given = r(R::SteeringAmplitude);
    let u = r(R::Speed);
    let for_target = ratio * r(R::TargetLateralAcceleration) * (l + k * u * u) / (u * u);
    let amplitude = if given != 0.0 { given } else { for_target };
    let manoeuvre = match s.integer[I::Manoeuvre as usize] {
        manoeuvre::ISO4138_CONSTANT_RADIUS => Manoeuvre::ConstantRadius {
            radius: r(R::Radius),
            speed: r(R::InitialSpeed),
            accel: r(R::SpeedRamp),
        },
        manoeuvre::ISO4138_CONSTANT_STEER => Manoeuvre::ConstantSteer {
            angle: if given != 0.0 {
                given
            } else {
                ratio * l / r(R::Radius)
            },
            speed: r(R::InitialSpeed),
            accel: r(R::SpeedRamp),
        },
        manoeuvre::ISO7401_STEP => Manoeuvre::Step {
            amplitude,
            start: r(R::StartTime),
            rate: r(R::SteeringRate),
        },
        manoeuvre::ISO7401_SINE => Manoeuvre::Sine {
            amplitude,
            start: r(R::StartTime),
            frequency: r(R::SineFrequency),
        },
        manoeuvre::ISO3888_1_DOUBLE_LANE_CHANGE => Manoeuvre::LaneChange {
            course: LaneChange {
                width: r(R::VehicleWidth),
                offset: r(R::DlcOffset),
                approach: r(R::DlcApproach),
            },
            preview: r(R::DriverPreview),
            gain: r(R::DriverGain),
        },
        manoeuvre::STEERING_RELEASE => Manoeuvre::SteeringRelease {
            angle: r(R::ReleaseAngle),
            release: r(R::ReleaseTime),
            speed: r(R::ReleaseSpeed),
        },
        manoeuvre::STRAIGHT_ROUGH_ROAD => Manoeuvre::StraightRoughRoad,
        manoeuvre::STRAIGHT_PULL => Manoeuvre::StraightPull {
            release: r(R::ReleaseTime),
            speed: u,
        },
        // manoeuvre::EXTERNAL; the setter admits only the declared items.
        _ => Manoeuvre::External,
    };
    let road = match s.integer[I::RoadProfileMode as usize] {
        _ if manoeuvre.forces_rough_road() => RoadMode::Iso8608,
        road_profile::ISO8608 => RoadMode::Iso8608,
        road_profile::EXTERNAL => RoadMode::External,
        _ => RoadMode::Smooth,
    };
    let embedded = |pair| Method::Embedded {
        pair,
        tolerance: s.tolerance.unwrap_or(DEFAULT_TOLERANCE),
        max_step: r(R::SolverMaxStep),
        next: None,
    };
    // The setter admits only the declared items.
    let method = match s.integer[I::SolverMethod as usize] {
        solver_method::RK4 => Method::Rk4 {
            step: r(R::SolverStep),
        },
        solver_method::DOPRI5 => embedded(Pair::Dopri5),
        _ => embedded(Pair::Tsit5),
    };
    Settings {
        manoeuvre,
        torque_control: s.integer[I::SteeringControl as usize] == steering_control::TORQUE,
        road,
        method,
        // The setter admits only values >= 1.
        max_steps: s.integer[I::SolverMaxSteps as usize].max(1) as u64,
        footprint: [r(R::VehicleLength), r(R::VehicleWidth)],
        measurement_start: r(R::MeasurementStart),
        understeer: k,
    }
}
