//! The FMU's variable table — declared once. Each row gives the value reference (the enum
//! discriminant), name, causality, variability, start, unit, display unit, range and description; the
//! modelDescription, the documentation page, the GUID and the setters' checks are generated from it,
//! and the adapter reads values through the same enums.

use fmi::variables::{Causality, Initial, Kind, Variability, Variable};

use crate::model::logan::{self, Preset};

/// A start value: plain, or from the Logan preset (its provenance goes into the description).
pub enum Start {
    /// No start (outputs, calculated parameters, time).
    None,
    /// A literal value.
    Value(f64),
    /// A preset value with its source.
    Preset(Preset),
}

macro_rules! reals {
    ($( $id:ident: $name:literal, $caus:ident $var:ident, $start:expr, $unit:literal $disp:literal, [$min:expr, $max:expr], $desc:literal; )*) => {
        /// Real variables; the discriminant is the value reference.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        #[allow(missing_docs)]
        pub enum R { $($id),* }

        /// Every Real variable, in value-reference order.
        pub fn real_variables() -> Vec<Variable> {
            vec![$( real(R::$id as u32, $name, Causality::$caus, Variability::$var, $start, $unit, $disp, $min, $max, $desc) ),*]
        }
    };
}

const INF: f64 = f64::INFINITY;
const DEG: f64 = std::f64::consts::PI / 180.0;

#[allow(clippy::too_many_arguments)]
fn real(
    vr: u32,
    name: &str,
    causality: Causality,
    variability: Variability,
    start: Start,
    unit: &str,
    display: &str,
    min: f64,
    max: f64,
    desc: &str,
) -> Variable {
    let (start, description) = match start {
        Start::None => (None, desc.to_string()),
        Start::Value(v) => (Some(v), desc.to_string()),
        Start::Preset(p) => (Some(p.value), format!("{desc} [{}]", p.source.label())),
    };
    let initial = match causality {
        Causality::Parameter => Some(Initial::Exact),
        Causality::Output | Causality::CalculatedParameter => Some(Initial::Calculated),
        _ => None,
    };
    let opt = |s: &str| (!s.is_empty()).then(|| s.to_string());
    Variable {
        name: name.to_string(),
        vr,
        causality,
        variability,
        initial,
        kind: Kind::Real {
            start,
            min: min.is_finite().then_some(min),
            max: max.is_finite().then_some(max),
            unit: opt(unit),
            display_unit: opt(display),
        },
        description,
    }
}

use Start::{None as NoStart, Preset as P, Value as V};

reals! {
    Time: "time", Independent Continuous, NoStart, "s" "", [-INF, INF], "Simulation time";
    SteeringWheelAngle: "steering.wheel_angle", Input Continuous, V(0.0), "rad" "deg", [-720.0 * DEG, 720.0 * DEG], "Steering-wheel angle input (manoeuvre = external); positive turns left";
    Speed: "vehicle.speed", Parameter Tunable, V(80.0 / 3.6), "m/s" "km/h", [1.0, 70.0], "Constant forward speed u";
    Mass: "vehicle.mass", Parameter Fixed, P(logan::MASS), "kg" "", [300.0, 5000.0], "Total mass m";
    SprungMass: "vehicle.sprung_mass", Parameter Fixed, P(logan::SPRUNG_MASS), "kg" "", [200.0, 5000.0], "Sprung mass m_s";
    Wheelbase: "vehicle.wheelbase", Parameter Fixed, P(logan::WHEELBASE), "m" "", [1.5, 5.0], "Wheelbase L";
    CgToFront: "vehicle.cg_to_front_axle", Parameter Fixed, P(logan::CG_TO_FRONT), "m" "", [0.3, 4.0], "CG to front axle a";
    RollArm: "vehicle.roll_arm", Parameter Fixed, P(logan::ROLL_ARM), "m" "", [0.0, 1.5], "Sprung CG height above the roll axis h";
    YawInertia: "vehicle.yaw_inertia", Parameter Fixed, P(logan::YAW_INERTIA), "kg.m2" "", [100.0, 20000.0], "Yaw moment of inertia I_z";
    RollInertia: "vehicle.roll_inertia", Parameter Fixed, P(logan::ROLL_INERTIA), "kg.m2" "", [10.0, 5000.0], "Sprung roll inertia about its CG I_xs";
    RollYawProduct: "vehicle.roll_yaw_product", Parameter Fixed, V(0.0), "kg.m2" "", [-1000.0, 1000.0], "Roll-yaw product of inertia I_xz";
    TrackFront: "vehicle.track_front", Parameter Fixed, P(logan::TRACK_FRONT), "m" "", [0.8, 2.5], "Front track";
    TrackRear: "vehicle.track_rear", Parameter Fixed, P(logan::TRACK_REAR), "m" "", [0.8, 2.5], "Rear track";
    WheelRateFront: "suspension.front.wheel_rate", Parameter Fixed, P(logan::WHEEL_RATE_FRONT), "N/m" "", [1000.0, 500000.0], "Front vertical wheel rate per wheel";
    WheelRateRear: "suspension.rear.wheel_rate", Parameter Fixed, P(logan::WHEEL_RATE_REAR), "N/m" "", [1000.0, 500000.0], "Rear vertical wheel rate per wheel";
    DampingFront: "suspension.front.damping", Parameter Fixed, P(logan::DAMPING_FRONT), "N.s/m" "", [0.0, 50000.0], "Front damping per wheel, at the wheel";
    DampingRear: "suspension.rear.damping", Parameter Fixed, P(logan::DAMPING_REAR), "N.s/m" "", [0.0, 50000.0], "Rear damping per wheel, at the wheel";
    ArbFront: "suspension.front.anti_roll_bar", Parameter Fixed, P(logan::ARB_FRONT), "N.m/rad" "", [0.0, 500000.0], "Front anti-roll bar roll stiffness";
    ArbRear: "suspension.rear.anti_roll_bar", Parameter Fixed, P(logan::ARB_REAR), "N.m/rad" "", [0.0, 500000.0], "Rear anti-roll bar roll stiffness";
    CorneringFront: "tyre.front.cornering_stiffness", Parameter Fixed, P(logan::CORNERING_FRONT), "N/rad" "", [1000.0, 1000000.0], "Front axle cornering stiffness C_af (both tyres)";
    CorneringRear: "tyre.rear.cornering_stiffness", Parameter Fixed, P(logan::CORNERING_REAR), "N/rad" "", [1000.0, 1000000.0], "Rear axle cornering stiffness C_ar (both tyres)";
    RollSteerFront: "suspension.front.roll_steer", Parameter Fixed, V(0.0), "" "", [-1.0, 1.0], "Front roll steer C_dphi_f (road-wheel angle per roll angle; seed eq 46)";
    RollSteerRear: "suspension.rear.roll_steer", Parameter Fixed, V(0.0), "" "", [-1.0, 1.0], "Rear roll steer C_dphi_r";
    RollRateSlipFront: "suspension.front.roll_rate_slip", Parameter Fixed, V(0.0), "m" "", [-2.0, 2.0], "Front roll-rate slip coefficient C_beta_f (seed eq 46)";
    RollRateSlipRear: "suspension.rear.roll_rate_slip", Parameter Fixed, V(0.0), "m" "", [-2.0, 2.0], "Rear roll-rate slip coefficient C_beta_r";
    CamberThrustFront: "tyre.front.camber_thrust", Parameter Fixed, V(0.0), "N/rad" "", [-1000000.0, 1000000.0], "Front camber thrust per roll angle C_phi_f (seed eq 46)";
    CamberThrustRear: "tyre.rear.camber_thrust", Parameter Fixed, V(0.0), "N/rad" "", [-1000000.0, 1000000.0], "Rear camber thrust per roll angle C_phi_r";
    OverturningFront: "tyre.front.overturning_coefficient", Parameter Fixed, V(0.0), "m" "", [-1.0, 1.0], "Front tyre overturning moment per lateral force C_Tf (seed eq 49)";
    OverturningRear: "tyre.rear.overturning_coefficient", Parameter Fixed, V(0.0), "m" "", [-1.0, 1.0], "Rear tyre overturning moment per lateral force C_Tr";
    SteeringRatio: "steering.ratio", Parameter Tunable, P(logan::STEERING_RATIO), "" "", [5.0, 40.0], "Overall steering ratio (steering-wheel angle / road-wheel angle)";
    StepAmplitude: "manoeuvre.step.amplitude", Parameter Fixed, V(30.0 * DEG), "rad" "deg", [-720.0 * DEG, 720.0 * DEG], "Step steer: final steering-wheel angle";
    StepStart: "manoeuvre.step.start_time", Parameter Fixed, V(1.0), "s" "", [0.0, 1.0e6], "Step steer: time the ramp starts";
    StepRate: "manoeuvre.step.rate", Parameter Fixed, V(400.0 * DEG), "rad/s" "deg/s", [1.0 * DEG, 5000.0 * DEG], "Step steer: steering-wheel ramp rate (ISO 7401: 200-500 deg/s)";
    SolverStep: "solver.step", Parameter Fixed, V(0.001), "s" "", [1.0e-5, 0.01], "Fixed internal integration step (RK4)";
    YawRate: "handling.yaw_rate", Output Continuous, NoStart, "rad/s" "deg/s", [-INF, INF], "Yaw rate r";
    LateralAcceleration: "handling.lateral_acceleration", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Lateral acceleration of the CG a_y = dv/dt + u r";
    LateralVelocity: "handling.lateral_velocity", Output Continuous, NoStart, "m/s" "", [-INF, INF], "Lateral velocity of the CG v";
    Sideslip: "handling.sideslip", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Sideslip angle at the CG beta = atan(v/u)";
    RollAngle: "handling.roll_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Body roll angle phi (positive: right side down)";
    RollRate: "handling.roll_rate", Output Continuous, NoStart, "rad/s" "deg/s", [-INF, INF], "Body roll rate p";
    RoadWheelAngle: "steering.road_wheel_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Road-wheel angle delta = steering-wheel angle / ratio";
    AppliedWheelAngle: "steering.wheel_angle_applied", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Steering-wheel angle the manoeuvre applied";
    UndersteerGradient: "handling.understeer_gradient", CalculatedParameter Fixed, NoStart, "rad.s2/m" "", [-INF, INF], "Understeer gradient K = m b/(L C_af) - m a/(L C_ar) (road wheel)";
    RollStiffness: "handling.roll_stiffness", CalculatedParameter Fixed, NoStart, "N.m/rad" "", [-INF, INF], "Total roll stiffness K_phi = t_f^2 k_f/2 + t_r^2 k_r/2 + bars";
}

/// Integer and Enumeration variables; the discriminant is the value reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum I {
    /// The manoeuvre selector.
    Manoeuvre,
}

/// Manoeuvre items (value, name, description).
pub const MANOEUVRES: [(i32, &str, &str); 2] = [
    (
        1,
        "external",
        "Steering-wheel angle from the input steering.wheel_angle",
    ),
    (
        2,
        "step_steer",
        "Ramp to manoeuvre.step.amplitude at manoeuvre.step.rate from manoeuvre.step.start_time",
    ),
];

/// Every Integer/Enumeration variable.
pub fn integer_variables() -> Vec<Variable> {
    vec![Variable {
        name: "manoeuvre".into(),
        vr: I::Manoeuvre as u32,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Enumeration {
            declared_type: "Manoeuvre".into(),
            start: Some(2),
        },
        description: "Which manoeuvre drives the steering".into(),
    }]
}
