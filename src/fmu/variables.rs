//! The FMU's variable table — declared once. Each row gives the value reference (the enum
//! discriminant), name, causality, variability, start (with its provenance), unit, display unit, range
//! and description; a parameter row names the model fields it feeds (`=> p.macpherson.lambda_a`),
//! an output row the field of [`Outputs`] it is read from (`<= o.tyre.load[0]`).
//! The modelDescription, the documentation page, the GUID, the setters' checks, the parameter reading
//! ([`apply_parameters`]), the defaults and the tunable handling all follow from it; the adapter reads
//! inputs and writes outputs through the same enums.

use fmi::variables::{Causality, EnumerationType, Initial, Kind, Variability, Variable};

use super::outputs::Outputs;
use crate::model::logan::{self, Preset};
use crate::model::vehicle::VehicleParams;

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
    ($( $id:ident: $name:literal, $caus:ident $var:ident, $start:expr, $unit:literal $disp:literal, [$min:expr, $max:expr], $desc:literal
        $(=> $(p $(.$seg:ident $([$idx:literal])?)+),+)? $(<= o $(.$oseg:ident $([$oidx:literal])?)+)?; )*) => {
        /// Real variables; the discriminant is the value reference.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        #[allow(missing_docs)]
        pub enum R { $($id),* }

        /// Every Real variable, in value-reference order.
        pub fn real_variables() -> Vec<Variable> {
            vec![$( real(R::$id as u32, $name, Causality::$caus, Variability::$var, $start, $unit, $disp, $min, $max, $desc) ),*]
        }

        /// Copy every parameter row's value into the model fields it names (`=> p.…`); with
        /// `tunable_only`, only the rows declared tunable (the ones that may change between steps).
        pub fn apply_parameters(params: &mut VehicleParams, real: &[f64], tunable_only: bool) {
            $( $(
                if !tunable_only || Variability::$var == Variability::Tunable {
                    let value = real[R::$id as usize];
                    $( params $(.$seg $([$idx])?)+ = value; )+
                }
            )? )*
        }

        /// The number of Real variables.
        const REALS: usize = [$(R::$id),*].len();

        /// Copy each output row's field of `o` (`<= o.…`) into `real`, the store's Reals by
        /// value reference (a store built from this table has them all; the one length check
        /// leaves the copies without one each).
        pub fn write_outputs(o: &Outputs, real: &mut [f64]) {
            let Some(real) = real.get_mut(..REALS) else {
                return;
            };
            $( $( real[R::$id as usize] = o $(.$oseg $([$oidx])?)+; )? )*
        }

        /// The rows bound to a field of [`Outputs`] (every Output row must be).
        pub fn bound_outputs() -> Vec<R> {
            vec![$( $( { let _ = stringify!($($oseg)+); R::$id }, )? )*]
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
    Variable::real(
        name,
        vr,
        (causality, variability),
        start,
        (min, max),
        (unit, display),
        description,
    )
}

use Start::{None as NoStart, Preset as P, Value as V};
use logan::*;

reals! {
    Time: "time", Independent Continuous, NoStart, "s" "", [-INF, INF], "Simulation time";
    // Inputs
    SteeringWheelAngle: "steering.wheel_angle", Input Continuous, V(0.0), "rad" "deg", [-720.0 * DEG, 720.0 * DEG], "Steering-wheel angle (manoeuvre = external, angle control; the initial angle in torque control); positive turns left";
    SteeringTorque: "steering.torque", Input Continuous, V(0.0), "N.m" "", [-100.0, 100.0], "Driver torque on the steering wheel (steering.control = torque)";
    Speed: "vehicle.speed", Input Continuous, V(80.0 / 3.6), "m/s" "km/h", [1.0, 70.0], "Forward speed u (held constant over each communication step)";
    RoadZfl: "road.z_fl", Input Continuous, V(0.0), "m" "mm", [-0.5, 0.5], "Road height under the front-left wheel (road.profile = external)";
    RoadZfr: "road.z_fr", Input Continuous, V(0.0), "m" "mm", [-0.5, 0.5], "Road height under the front-right wheel (road.profile = external)";
    RoadZrl: "road.z_rl", Input Continuous, V(0.0), "m" "mm", [-0.5, 0.5], "Road height under the rear-left wheel (road.profile = external)";
    RoadZrr: "road.z_rr", Input Continuous, V(0.0), "m" "mm", [-0.5, 0.5], "Road height under the rear-right wheel (road.profile = external)";
    // Vehicle
    Mass: "vehicle.mass", Parameter Fixed, P(MASS), "kg" "", [300.0, 5000.0], "Total mass m" => p.mass;
    Wheelbase: "vehicle.wheelbase", Parameter Fixed, P(WHEELBASE), "m" "", [1.5, 5.0], "Wheelbase L" => p.wheelbase;
    CgToFront: "vehicle.cg_to_front_axle", Parameter Fixed, P(CG_TO_FRONT), "m" "", [0.3, 4.0], "Vehicle CG to front axle a" => p.cg_to_front;
    CgHeight: "vehicle.cg_height", Parameter Fixed, P(CG_HEIGHT), "m" "", [0.2, 2.0], "Vehicle CG height above the ground (the sprung CG's height above the roll axis follows from it and the roll centres)" => p.cg_height;
    PitchInertia: "vehicle.pitch_inertia", Parameter Fixed, P(PITCH_INERTIA), "kg.m2" "", [100.0, 20000.0], "Sprung pitch inertia" => p.pitch_inertia;
    RollInertia: "vehicle.roll_inertia", Parameter Fixed, P(ROLL_INERTIA), "kg.m2" "", [10.0, 5000.0], "Sprung roll inertia about its CG I_xs" => p.roll_inertia;
    YawInertia: "vehicle.yaw_inertia", Parameter Fixed, P(YAW_INERTIA), "kg.m2" "", [100.0, 20000.0], "Yaw inertia I_z" => p.yaw_inertia;
    RollYawProduct: "vehicle.roll_yaw_product", Parameter Fixed, V(0.0), "kg.m2" "", [-1000.0, 1000.0], "Roll-yaw product of inertia I_xz" => p.roll_yaw_product;
    TrackFront: "vehicle.track_front", CalculatedParameter Fixed, NoStart, "m" "", [-INF, INF], "Front track between the contact points with the wheels straight ahead (ISO 8855), from the hardpoints: each wheel_center.y less its height times tan(static camber)";
    TrackRear: "vehicle.track_rear", Parameter Fixed, P(TRACK_REAR), "m" "", [0.8, 2.5], "Rear track" => p.track_rear;
    // Front corners: the seed's planar symbols (Appendix 1), calculated from the hardpoints
    LambdaAFl: "suspension.fl.lambda_a", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-left control-arm length lambda_A = |OW| (seed eq 24), O where the arm's pivot axis crosses the ball joint's transverse plane, from the hardpoints";
    LambdaAFr: "suspension.fr.lambda_a", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-right control-arm length lambda_A = |OW| (seed eq 24), O where the arm's pivot axis crosses the ball joint's transverse plane, from the hardpoints";
    LambdaBFl: "suspension.fl.lambda_b", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-left arm pivot O to strut top mount lambda_B = |OF| in front view (seed eq 24), from the hardpoints";
    LambdaBFr: "suspension.fr.lambda_b", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-right arm pivot O to strut top mount lambda_B = |OF| in front view (seed eq 24), from the hardpoints";
    PhiFl: "suspension.fl.phi", CalculatedParameter Fixed, NoStart, "rad" "deg", [-INF, INF], "Front-left angle Phi of the line OF to the y axis in front view (seed eq 25), from the hardpoints";
    PhiFr: "suspension.fr.phi", CalculatedParameter Fixed, NoStart, "rad" "deg", [-INF, INF], "Front-right angle Phi of the line OF to the y axis in front view (seed eq 25), from the hardpoints";
    Omega0Fl: "suspension.fl.omega0", CalculatedParameter Fixed, NoStart, "rad" "deg", [-INF, INF], "Front-left static control-arm angle Omega0 of OW to the y axis in front view (seed eq 25), from the hardpoints";
    Omega0Fr: "suspension.fr.omega0", CalculatedParameter Fixed, NoStart, "rad" "deg", [-INF, INF], "Front-right static control-arm angle Omega0 of OW to the y axis in front view (seed eq 25), from the hardpoints";
    LambdaCFl: "suspension.fl.lambda_c", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-left knuckle lever lambda_C = |WC| in front view, from the hardpoints";
    LambdaCFr: "suspension.fr.lambda_c", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-right knuckle lever lambda_C = |WC| in front view, from the hardpoints";
    KnuckleAngleFl: "suspension.fl.knuckle_angle", CalculatedParameter Fixed, NoStart, "rad" "deg", [-INF, INF], "Front-left angle kappa from the line WF to WC in front view (seed Appendix 1), from the hardpoints";
    KnuckleAngleFr: "suspension.fr.knuckle_angle", CalculatedParameter Fixed, NoStart, "rad" "deg", [-INF, INF], "Front-right angle kappa from the line WF to WC in front view (seed Appendix 1), from the hardpoints";
    TopMountFl: "suspension.fl.top_mount_offset", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-left strut top mount F behind the lower ball joint W in side view (lca_outer.x - top_mount.x): with the height, the caster";
    TopMountFr: "suspension.fr.top_mount_offset", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-right strut top mount F behind the lower ball joint W in side view (lca_outer.x - top_mount.x): with the height, the caster";
    HubOffsetFl: "suspension.fl.hub_offset", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-left wheel centre ahead of the lower ball joint W in side view (wheel_center.x - lca_outer.x)";
    HubOffsetFr: "suspension.fr.hub_offset", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-right wheel centre ahead of the lower ball joint W in side view (wheel_center.x - lca_outer.x)";
    StrutStiffnessFl: "suspension.fl.strut_stiffness", Parameter Fixed, P(STRUT_STIFFNESS), "N/m" "", [2000.0, 300000.0], "Front-left strut spring stiffness along the strut k_s" => p.front[0].strut_stiffness;
    StrutStiffnessFr: "suspension.fr.strut_stiffness", Parameter Fixed, P(STRUT_STIFFNESS), "N/m" "", [2000.0, 300000.0], "Front-right strut spring stiffness along the strut k_s" => p.front[1].strut_stiffness;
    StrutDampingFl: "suspension.fl.strut_damping", Parameter Fixed, P(STRUT_DAMPING), "N.s/m" "", [0.0, 50000.0], "Front-left strut damping along the strut c_s" => p.front[0].strut_damping;
    StrutDampingFr: "suspension.fr.strut_damping", Parameter Fixed, P(STRUT_DAMPING), "N.s/m" "", [0.0, 50000.0], "Front-right strut damping along the strut c_s" => p.front[1].strut_damping;
    UnsprungFl: "suspension.fl.unsprung_mass", Parameter Fixed, P(UNSPRUNG_FRONT), "kg" "", [5.0, 200.0], "Front-left unsprung mass" => p.front[0].unsprung_mass;
    UnsprungFr: "suspension.fr.unsprung_mass", Parameter Fixed, P(UNSPRUNG_FRONT), "kg" "", [5.0, 200.0], "Front-right unsprung mass" => p.front[1].unsprung_mass;
    // Front axle
    ArbFront: "suspension.front.anti_roll_bar", Parameter Fixed, P(ARB_FRONT), "N.m/rad" "", [0.0, 500000.0], "Front anti-roll bar roll stiffness" => p.arb_front;
    WheelRollInertia: "suspension.front.wheel_roll_inertia", Parameter Fixed, P(WHEEL_ROLL_INERTIA), "kg.m2" "", [0.0, 10.0], "Knuckle + wheel inertia about the longitudinal axis (each front corner)" => p.wheel_roll_inertia;
    StaticToeFl: "suspension.fl.static_toe", Parameter Fixed, V(0.0), "rad" "deg", [-5.0 * DEG, 5.0 * DEG], "Front-left static toe-in with the rack centred (ISO 8855: the wheel's front turned inboard positive); sets the tie-rod length" => p.front[0].static_toe;
    RollRateSlipFront: "suspension.front.roll_rate_slip", Parameter Fixed, V(0.0), "m" "", [-2.0, 2.0], "Front roll-rate slip C_beta_f (seed eq 46)" => p.roll_rate_slip[0];
    // Rear corners and the twist beam (front view: y from the centreline, z from the ground)
    WheelRateRl: "suspension.rl.wheel_rate", Parameter Fixed, P(WHEEL_RATE_REAR), "N/m" "", [1000.0, 500000.0], "Rear-left vertical wheel rate" => p.rear[0].wheel_rate;
    WheelRateRr: "suspension.rr.wheel_rate", Parameter Fixed, P(WHEEL_RATE_REAR), "N/m" "", [1000.0, 500000.0], "Rear-right vertical wheel rate" => p.rear[1].wheel_rate;
    DampingRl: "suspension.rl.damping", Parameter Fixed, P(DAMPING_REAR), "N.s/m" "", [0.0, 50000.0], "Rear-left damping at the wheel" => p.rear[0].damping;
    DampingRr: "suspension.rr.damping", Parameter Fixed, P(DAMPING_REAR), "N.s/m" "", [0.0, 50000.0], "Rear-right damping at the wheel" => p.rear[1].damping;
    UnsprungRl: "suspension.rl.unsprung_mass", Parameter Fixed, P(UNSPRUNG_REAR), "kg" "", [5.0, 200.0], "Rear-left unsprung mass" => p.rear[0].unsprung_mass;
    UnsprungRr: "suspension.rr.unsprung_mass", Parameter Fixed, P(UNSPRUNG_REAR), "kg" "", [5.0, 200.0], "Rear-right unsprung mass" => p.rear[1].unsprung_mass;
    ArbRear: "suspension.rear.anti_roll_bar", Parameter Fixed, P(ARB_REAR), "N.m/rad" "", [0.0, 500000.0], "Rear anti-roll (twist-beam) roll stiffness" => p.arb_rear;
    BeamPivotHeight: "suspension.rear.pivot_height", Parameter Fixed, P(BEAM_PIVOT_HEIGHT), "m" "mm", [0.0, 1.0], "Twist beam: height of the arms' body pivots above the ground" => p.twist_beam.pivot_height;
    BeamPivotLateral: "suspension.rear.pivot_lateral", Parameter Fixed, P(BEAM_PIVOT_LATERAL), "m" "mm", [0.1, 1.2], "Twist beam: lateral distance of each pivot from the centreline" => p.twist_beam.pivot_lateral;
    BeamArmLength: "suspension.rear.arm_length", Parameter Fixed, P(BEAM_ARM_LENGTH), "m" "mm", [0.1, 1.0], "Twist beam: pivots to wheel centres, longitudinal" => p.twist_beam.arm_length;
    BeamOffset: "suspension.rear.beam_offset", Parameter Fixed, P(BEAM_OFFSET), "m" "mm", [0.0, 1.0], "Twist beam: pivots to the beam's shear centre, longitudinal (0: trailing arms; arm_length: rigid axle)" => p.twist_beam.beam_offset;
    BeamShearHeight: "suspension.rear.shear_centre_height", Parameter Fixed, P(BEAM_SHEAR_CENTRE_HEIGHT), "m" "mm", [0.0, 1.0], "Twist beam: height of the beam's shear centre above the ground" => p.twist_beam.shear_centre_height;
    RollSteerRear: "suspension.rear.roll_steer", Parameter Fixed, V(0.0), "" "", [-1.0, 1.0], "Rear roll steer C_dphi_r (seed eq 46): the twist beam's steer per body roll from its bushes and arms (the front's follows from the tie rods)" => p.rear_roll_steer;
    RollRateSlipRear: "suspension.rear.roll_rate_slip", Parameter Fixed, V(0.0), "m" "", [-2.0, 2.0], "Rear roll-rate slip C_beta_r (seed eq 46)" => p.roll_rate_slip[1];
    // Tyres
    TyreStiffnessFl: "tyre.fl.vertical_stiffness", Parameter Fixed, P(TYRE_STIFFNESS), "N/m" "", [20000.0, 2000000.0], "Front-left tyre vertical stiffness k_t" => p.tyre_stiffness[0];
    TyreStiffnessFr: "tyre.fr.vertical_stiffness", Parameter Fixed, P(TYRE_STIFFNESS), "N/m" "", [20000.0, 2000000.0], "Front-right tyre vertical stiffness k_t" => p.tyre_stiffness[1];
    TyreStiffnessRl: "tyre.rl.vertical_stiffness", Parameter Fixed, P(TYRE_STIFFNESS), "N/m" "", [20000.0, 2000000.0], "Rear-left tyre vertical stiffness k_t" => p.tyre_stiffness[2];
    TyreStiffnessRr: "tyre.rr.vertical_stiffness", Parameter Fixed, P(TYRE_STIFFNESS), "N/m" "", [20000.0, 2000000.0], "Rear-right tyre vertical stiffness k_t" => p.tyre_stiffness[3];
    CorneringFl: "tyre.fl.cornering_stiffness", Parameter Fixed, P(CORNERING_FRONT_TYRE), "N/rad" "N/deg", [1000.0, 1000000.0], "Front-left cornering stiffness at the static load" => p.tyres[0].cornering_stiffness;
    CorneringFr: "tyre.fr.cornering_stiffness", Parameter Fixed, P(CORNERING_FRONT_TYRE), "N/rad" "N/deg", [1000.0, 1000000.0], "Front-right cornering stiffness at the static load" => p.tyres[1].cornering_stiffness;
    CorneringRl: "tyre.rl.cornering_stiffness", Parameter Fixed, P(CORNERING_REAR_TYRE), "N/rad" "N/deg", [1000.0, 1000000.0], "Rear-left cornering stiffness at the static load" => p.tyres[2].cornering_stiffness;
    CorneringRr: "tyre.rr.cornering_stiffness", Parameter Fixed, P(CORNERING_REAR_TYRE), "N/rad" "N/deg", [1000.0, 1000000.0], "Rear-right cornering stiffness at the static load" => p.tyres[3].cornering_stiffness;
    RelaxationFl: "tyre.fl.relaxation_length", Parameter Fixed, P(RELAXATION_LENGTH), "m" "mm", [0.0, 2.0], "Front-left lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none" => p.tyres[0].relaxation_length;
    RelaxationFr: "tyre.fr.relaxation_length", Parameter Fixed, P(RELAXATION_LENGTH), "m" "mm", [0.0, 2.0], "Front-right lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none" => p.tyres[1].relaxation_length;
    RelaxationRl: "tyre.rl.relaxation_length", Parameter Fixed, P(RELAXATION_LENGTH), "m" "mm", [0.0, 2.0], "Rear-left lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none" => p.tyres[2].relaxation_length;
    RelaxationRr: "tyre.rr.relaxation_length", Parameter Fixed, P(RELAXATION_LENGTH), "m" "mm", [0.0, 2.0], "Rear-right lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none" => p.tyres[3].relaxation_length;
    TyreDamping: "tyre.vertical_damping", Parameter Fixed, P(TYRE_DAMPING), "N.s/m" "", [0.0, 10000.0], "Tyre vertical damping c_t (every tyre)" => p.tyre_damping;
    WheelRadius: "tyre.rear_wheel_radius", Parameter Fixed, P(WHEEL_RADIUS), "m" "mm", [0.15, 0.6], "Rear loaded wheel radius R_w (the front wheels' follows from suspension.f*.wheel_center.z)" => p.rear_wheel_radius;
    CamberFront: "tyre.front.camber_stiffness", Parameter Fixed, P(CAMBER_STIFFNESS), "N/rad" "N/deg", [0.0, 100000.0], "Front camber stiffness per tyre" => p.tyres[0].camber_stiffness, p.tyres[1].camber_stiffness;
    CamberRear: "tyre.rear.camber_stiffness", Parameter Fixed, P(CAMBER_STIFFNESS), "N/rad" "N/deg", [0.0, 100000.0], "Rear camber stiffness per tyre" => p.tyres[2].camber_stiffness, p.tyres[3].camber_stiffness;
    OverturningFront: "tyre.front.overturning_coefficient", Parameter Fixed, V(0.0), "m" "", [-0.5, 0.5], "Front overturning moment per lateral force C_Tf (seed eq 49)" => p.overturning[0];
    OverturningRear: "tyre.rear.overturning_coefficient", Parameter Fixed, V(0.0), "m" "", [-0.5, 0.5], "Rear overturning moment per lateral force C_Tr (seed eq 49)" => p.overturning[1];
    LoadSensitivity: "tyre.load_sensitivity", Parameter Fixed, P(LOAD_SENSITIVITY), "" "", [-1.0, 1.0], "Cornering stiffness load sensitivity: C = C0 (Fz/Fz0)(1 + e (1 - Fz/Fz0))" => p.tyres[0].load_sensitivity, p.tyres[1].load_sensitivity, p.tyres[2].load_sensitivity, p.tyres[3].load_sensitivity;
    Friction: "tyre.friction", Parameter Fixed, P(FRICTION), "" "", [0.05, 2.0], "Tyre-road friction coefficient: the lateral force's limit mu Fz (the Magic Formula's peak)" => p.tyres[0].friction, p.tyres[1].friction, p.tyres[2].friction, p.tyres[3].friction;
    MfShape: "tyre.mf_shape", Parameter Fixed, P(MF_SHAPE), "" "", [1.0, 2.0], "Magic Formula shape factor C" => p.tyres[0].shape, p.tyres[1].shape, p.tyres[2].shape, p.tyres[3].shape;
    MfCurvature: "tyre.mf_curvature", Parameter Fixed, P(MF_CURVATURE), "" "", [-10.0, 1.0], "Magic Formula curvature factor E" => p.tyres[0].curvature, p.tyres[1].curvature, p.tyres[2].curvature, p.tyres[3].curvature;
    PneumaticTrail: "tyre.pneumatic_trail", Parameter Fixed, P(PNEUMATIC_TRAIL), "m" "mm", [0.0, 0.2], "Pneumatic trail t_p: the aligning moment -t_p Fy, in the kingpin moments and the yaw balance" => p.pneumatic_trail;
    RollingResistance: "tyre.rolling_resistance", Parameter Fixed, P(ROLLING_RESISTANCE), "" "", [0.0, 0.1], "Rolling-resistance coefficient f_r (-f_r Fz at each wheel; the front wheels drive against the sum)" => p.rolling_resistance;
    // Steering
    RackGain: "steering.rack_gain", Parameter Tunable, P(RACK_GAIN), "m/rad" "mm/rev", [0.002, 0.03], "Rack gain c: rack travel per radian of pinion (steering-wheel) angle" => p.steering.rack_gain;
    RackTravel: "steering.rack_travel", Parameter Fixed, P(RACK_TRAVEL), "m" "mm", [0.01, 0.2], "Rack travel from centre to either lock (the linkage must assemble over all of it)" => p.steering.rack_travel;
    SteeringInertia: "steering.inertia", Parameter Fixed, P(STEERING_INERTIA), "kg.m2" "", [0.001, 1.0], "Inertia at the steering wheel (torque control)" => p.steering.inertia;
    SteeringDamping: "steering.damping", Parameter Fixed, P(STEERING_DAMPING), "N.m.s/rad" "", [0.0, 20.0], "Damping at the steering wheel (torque control)" => p.steering.damping;
    SteeringFriction: "steering.friction", Parameter Fixed, P(STEERING_FRICTION), "N.m" "", [0.0, 20.0], "Coulomb friction at the steering wheel, smoothed (torque control)" => p.steering.friction;
    // Seat
    SeatMass: "seat.mass", Parameter Fixed, P(SEAT_MASS), "kg" "", [1.0, 200.0], "Seat + driver mass on the seat spring (part of the sprung mass)" => p.seat_mass;
    SeatStiffness: "seat.stiffness", Parameter Fixed, P(SEAT_STIFFNESS), "N/m" "", [1000.0, 500000.0], "Seat stiffness" => p.seat_stiffness;
    SeatDamping: "seat.damping", Parameter Fixed, P(SEAT_DAMPING), "N.s/m" "", [0.0, 20000.0], "Seat damping" => p.seat_damping;
    SeatX: "seat.x", Parameter Fixed, P(SEAT_X), "m" "", [-3.0, 3.0], "Seat position ahead of the sprung CG" => p.seat_position[0];
    SeatY: "seat.y", Parameter Fixed, P(SEAT_Y), "m" "", [-1.0, 1.0], "Seat position left of the sprung CG" => p.seat_position[1];
    // Manoeuvre and solver
    SteeringAmplitude: "manoeuvre.steering_amplitude", Parameter Fixed, V(0.0), "rad" "deg", [-720.0 * DEG, 720.0 * DEG], "Steering-wheel amplitude of iso7401_step/sine and iso4138_constant_steer; 0 = the steady turn's angle at manoeuvre.target_lateral_acceleration (ISO 7401) or i_s L/R (ISO 4138)";
    TargetLateralAcceleration: "manoeuvre.target_lateral_acceleration", Parameter Fixed, V(4.0), "m/s2" "", [0.1, 12.0], "ISO 7401 reference steady-state lateral acceleration: the automatic amplitude is the steering-wheel angle of the steady turn at vehicle.speed that reaches it (refused at initialisation if none does)";
    StartTime: "manoeuvre.start_time", Parameter Fixed, V(1.0), "s" "", [0.0, 1.0e6], "ISO 7401: time the steering input starts";
    SteeringRate: "manoeuvre.steering_rate", Parameter Fixed, V(400.0 * DEG), "rad/s" "deg/s", [1.0 * DEG, 5000.0 * DEG], "ISO 7401 step: steering-wheel ramp rate (200-500 deg/s)";
    SineFrequency: "manoeuvre.sine_frequency", Parameter Fixed, V(0.5), "Hz" "", [0.05, 5.0], "ISO 7401 sine: frequency of the single period";
    Radius: "manoeuvre.radius", Parameter Fixed, V(100.0), "m" "", [10.0, 1000.0], "ISO 4138 constant radius (and the automatic constant-steer angle)";
    InitialSpeed: "manoeuvre.initial_speed", Parameter Fixed, V(5.0), "m/s" "km/h", [1.0, 70.0], "ISO 4138: speed at the start of the slow speed ramp";
    SpeedRamp: "manoeuvre.speed_ramp", Parameter Fixed, V(0.25), "m/s2" "", [0.0, 2.0], "ISO 4138: speed ramp (quasi-steady: keeps a_y increments small)";
    DlcOffset: "manoeuvre.lane_offset", Parameter Fixed, V(3.5), "m" "", [0.5, 6.0], "ISO 3888-1: lateral offset of lane 3 (centreline to centreline)";
    DlcApproach: "manoeuvre.approach", Parameter Fixed, V(20.0), "m" "", [0.0, 500.0], "ISO 3888-1: distance from the start to the first gate";
    DriverPreview: "manoeuvre.driver_preview", Parameter Fixed, V(0.45), "s" "", [0.1, 3.0], "Preview driver: look-ahead time";
    DriverGain: "manoeuvre.driver_gain", Parameter Fixed, V(1.0), "" "", [0.0, 5.0], "Preview driver: gain on the curvature to the preview point";
    ReleaseAngle: "manoeuvre.release_angle", Parameter Fixed, V(270.0 * DEG), "rad" "deg", [-720.0 * DEG, 720.0 * DEG], "Steering release: steering-wheel angle held before the release";
    ReleaseTime: "manoeuvre.release_time", Parameter Fixed, V(3.0), "s" "", [1.0, 1.0e6], "Steering release: time the wheel is let go";
    ReleaseSpeed: "manoeuvre.release_speed", Parameter Fixed, V(10.0 / 3.6), "m/s" "km/h", [0.5, 30.0], "Steering release: constant low speed";
    VehicleWidth: "vehicle.width", Parameter Fixed, P(WIDTH), "m" "", [1.0, 3.0], "Overall width b (sets the ISO 3888-1 gates)";
    VehicleLength: "vehicle.length", Parameter Fixed, P(LENGTH), "m" "", [2.0, 8.0], "Overall length (footprint for cone hits)";
    SolverStep: "solver.step", Parameter Fixed, V(0.001), "s" "", [1.0e-5, 0.005], "solver.method = rk4: the fixed internal step";
    // Outputs: body and ride
    BodyHeave: "body.heave", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Body heave at the sprung CG from static" <= o.ride.heave;
    BodyPitch: "body.pitch", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Body pitch (nose down positive)" <= o.ride.pitch;
    BodyHeaveAcc: "body.heave_acceleration", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Vertical acceleration of the sprung CG" <= o.ride.acceleration[0];
    BodyPitchAcc: "body.pitch_acceleration", Output Continuous, NoStart, "rad/s2" "", [-INF, INF], "Pitch acceleration" <= o.ride.acceleration[1];
    BodyRollAcc: "body.roll_acceleration", Output Continuous, NoStart, "rad/s2" "", [-INF, INF], "Roll acceleration" <= o.ride.acceleration[2];
    SeatAcc: "seat.acceleration", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Vertical acceleration of the seat (driver)" <= o.ride.seat_acceleration;
    SprungRms: "ride.sprung_accel_rms", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Running RMS of the sprung-mass vertical acceleration since ride.measurement_start" <= o.ride.rms[0];
    SeatRms: "ride.seat_accel_rms", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Running RMS of the seat vertical acceleration since ride.measurement_start" <= o.ride.rms[1];
    // Outputs: tyres
    FzFl: "tyre.fl.vertical_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left wheel load" <= o.tyre.load[0];
    FzFr: "tyre.fr.vertical_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right wheel load" <= o.tyre.load[1];
    FzRl: "tyre.rl.vertical_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Rear-left wheel load" <= o.tyre.load[2];
    FzRr: "tyre.rr.vertical_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Rear-right wheel load" <= o.tyre.load[3];
    DefFl: "tyre.fl.deflection", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left tyre deflection" <= o.tyre.deflection[0];
    DefFr: "tyre.fr.deflection", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right tyre deflection" <= o.tyre.deflection[1];
    DefRl: "tyre.rl.deflection", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Rear-left tyre deflection" <= o.tyre.deflection[2];
    DefRr: "tyre.rr.deflection", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Rear-right tyre deflection" <= o.tyre.deflection[3];
    SlipFl: "tyre.fl.slip_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left slip angle of the wheel (its lateral force follows it through tyre.fl.relaxation_length)" <= o.tyre.slip[0];
    SlipFr: "tyre.fr.slip_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right slip angle of the wheel (its lateral force follows it through tyre.fr.relaxation_length)" <= o.tyre.slip[1];
    SlipRl: "tyre.rl.slip_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Rear-left slip angle of the wheel (its lateral force follows it through tyre.rl.relaxation_length)" <= o.tyre.slip[2];
    SlipRr: "tyre.rr.slip_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Rear-right slip angle of the wheel (its lateral force follows it through tyre.rr.relaxation_length)" <= o.tyre.slip[3];
    FyFl: "tyre.fl.lateral_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left lateral force" <= o.tyre.lateral_force[0];
    FyFr: "tyre.fr.lateral_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right lateral force" <= o.tyre.lateral_force[1];
    FyRl: "tyre.rl.lateral_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Rear-left lateral force" <= o.tyre.lateral_force[2];
    FyRr: "tyre.rr.lateral_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Rear-right lateral force" <= o.tyre.lateral_force[3];
    // Outputs: suspension
    ArmFl: "suspension.fl.arm_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left control-arm rotation Omega" <= o.front.arm[0];
    ArmFr: "suspension.fr.arm_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right control-arm rotation Omega" <= o.front.arm[1];
    StrutFl: "suspension.fl.strut_deflection", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left strut compression from static" <= o.front.strut[0];
    StrutFr: "suspension.fr.strut_deflection", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right strut compression from static" <= o.front.strut[1];
    StrutRateFl: "suspension.fl.strut_rate", Output Continuous, NoStart, "m/s" "", [-INF, INF], "Front-left strut compression rate" <= o.front.strut_rate[0];
    StrutRateFr: "suspension.fr.strut_rate", Output Continuous, NoStart, "m/s" "", [-INF, INF], "Front-right strut compression rate" <= o.front.strut_rate[1];
    TravelFl: "suspension.fl.wheel_travel", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left wheel-centre travel relative to the body (up)" <= o.front.travel[0];
    TravelFr: "suspension.fr.wheel_travel", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right wheel-centre travel relative to the body (up)" <= o.front.travel[1];
    CamberFl: "suspension.fl.camber_change", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left camber change from wheel travel (top outboard positive)" <= o.front.camber[0];
    CamberFr: "suspension.fr.camber_change", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right camber change from wheel travel" <= o.front.camber[1];
    TrackFl: "suspension.fl.track_change", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left contact-point lateral movement (outboard positive)" <= o.front.track[0];
    TrackFr: "suspension.fr.track_change", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right contact-point lateral movement (outboard positive)" <= o.front.track[1];
    MrFl: "suspension.fl.motion_ratio", Output Continuous, NoStart, "" "", [-INF, INF], "Front-left motion ratio (strut compression per wheel travel)" <= o.front.motion_ratio[0];
    MrFr: "suspension.fr.motion_ratio", Output Continuous, NoStart, "" "", [-INF, INF], "Front-right motion ratio" <= o.front.motion_ratio[1];
    TravelRl: "suspension.rl.travel", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Rear-left wheel travel relative to the body (up)" <= o.rear.travel[0];
    TravelRr: "suspension.rr.travel", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Rear-right wheel travel relative to the body (up)" <= o.rear.travel[1];
    // Outputs: steering
    DeltaFl: "steering.road_wheel_angle_fl", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left road-wheel angle: the linkage's (steering.fl.toe's) and the compliance steer" <= o.steering.road_wheel_angle[0];
    DeltaFr: "steering.road_wheel_angle_fr", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right road-wheel angle" <= o.steering.road_wheel_angle[1];
    AppliedWheelAngle: "steering.wheel_angle_applied", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Steering-wheel angle acting (imposed, or integrated in torque control)" <= o.steering.wheel_angle;
    WheelRate: "steering.wheel_rate", Output Continuous, NoStart, "rad/s" "deg/s", [-INF, INF], "Steering-wheel angular rate" <= o.steering.wheel_rate;
    KingpinFl: "steering.kingpin_moment_fl", Output Continuous, NoStart, "N.m" "", [-INF, INF], "Front-left moment about the steering axis of the tyre forces and aligning moment (positive steers left)" <= o.steering.kingpin_moment[0];
    KingpinFr: "steering.kingpin_moment_fr", Output Continuous, NoStart, "N.m" "", [-INF, INF], "Front-right kingpin moment" <= o.steering.kingpin_moment[1];
    WheelTorque: "steering.wheel_torque", Output Continuous, NoStart, "N.m" "", [-INF, INF], "Steering-wheel torque needed to hold the wheels" <= o.steering.wheel_torque;
    CamberSteerFl: "steering.camber_from_steer_fl", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left camber change from steering about the kingpin axis" <= o.steering.camber_from_steer[0];
    CamberSteerFr: "steering.camber_from_steer_fr", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right camber change from steering" <= o.steering.camber_from_steer[1];
    Lift: "vehicle.lift", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-axle lift from steering geometry (mean of the contact drops)" <= o.steering.lift;
    // Outputs: handling
    YawRate: "handling.yaw_rate", Output Continuous, NoStart, "rad/s" "deg/s", [-INF, INF], "Yaw rate r" <= o.handling.yaw_rate;
    LateralAcceleration: "handling.lateral_acceleration", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Lateral acceleration of the CG a_y = dv/dt + u r" <= o.handling.lateral_acceleration;
    LateralVelocity: "handling.lateral_velocity", Output Continuous, NoStart, "m/s" "", [-INF, INF], "Lateral velocity of the CG v" <= o.handling.lateral_velocity;
    Sideslip: "handling.sideslip", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Sideslip angle at the CG beta = atan(v/u)" <= o.handling.sideslip;
    RollAngle: "handling.roll_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Body roll angle (positive: right side down, as in a left turn)" <= o.handling.roll;
    RollRate: "handling.roll_rate", Output Continuous, NoStart, "rad/s" "deg/s", [-INF, INF], "Body roll rate" <= o.handling.roll_rate;
    OverturningFrontOut: "handling.overturning_moment_front", Output Continuous, NoStart, "N.m" "", [-INF, INF], "Front tyres' overturning moment C_Tf F_yf (seed eq 49)" <= o.handling.overturning[0];
    OverturningRearOut: "handling.overturning_moment_rear", Output Continuous, NoStart, "N.m" "", [-INF, INF], "Rear tyres' overturning moment C_Tr F_yr (seed eq 49)" <= o.handling.overturning[1];
    LoadTransferRatio: "handling.load_transfer_ratio", Output Continuous, NoStart, "" "", [-INF, INF], "Lateral load transfer ratio (right - left)/total wheel load" <= o.handling.load_transfer;
    PathX: "path.x", Output Continuous, NoStart, "m" "", [-INF, INF], "CG position x in the ground frame" <= o.handling.path[0];
    PathY: "path.y", Output Continuous, NoStart, "m" "", [-INF, INF], "CG position y in the ground frame" <= o.handling.path[1];
    PathYaw: "path.yaw", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Heading angle" <= o.handling.path[2];
    RoadFl: "road.height_fl", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Road height under the front-left wheel" <= o.handling.road[0];
    RoadFr: "road.height_fr", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Road height under the front-right wheel" <= o.handling.road[1];
    RoadRl: "road.height_rl", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Road height under the rear-left wheel" <= o.handling.road[2];
    RoadRr: "road.height_rr", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Road height under the rear-right wheel" <= o.handling.road[3];
    // Outputs: online metrics
    ConesHit: "dlc.cones_hit", Output Continuous, NoStart, "" "", [-INF, INF], "ISO 3888-1: cones touched by the vehicle footprint so far" <= o.metrics.cones_hit;
    PeakAy: "dlc.peak_lateral_acceleration", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Largest |a_y| so far: read at the integration's steps, and between them at the vertex of the parabola through the samples around each maximum" <= o.metrics.peak_lateral_acceleration;
    PeakLtr: "dlc.peak_load_transfer", Output Continuous, NoStart, "" "", [-INF, INF], "Largest |load transfer ratio| so far, read as dlc.peak_lateral_acceleration is" <= o.metrics.peak_load_transfer;
    ResidualAngle: "release.residual_angle", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Steering release: steering-wheel angle now (after the release)" <= o.metrics.residual_angle;
    ReturnTime: "release.return_time", Output Continuous, NoStart, "s" "", [-INF, INF], "Steering release: time from the release to 10 % of the released angle (-1 until then)" <= o.metrics.return_time;
    // Calculated parameters
    SprungMass: "vehicle.sprung_mass", CalculatedParameter Fixed, NoStart, "kg" "", [-INF, INF], "Sprung mass m - 2 m_uf - 2 m_ur (seat included)";
    FrontWheelRate: "suspension.front.wheel_rate", CalculatedParameter Fixed, NoStart, "N/m" "", [-INF, INF], "Linearised front wheel rate at the contact point";
    RollStiffness: "handling.roll_stiffness", CalculatedParameter Fixed, NoStart, "N.m/rad" "", [-INF, INF], "Roll stiffness: per axle t^2 k_w/2 + bar in series with the tyres";
    UndersteerGradient: "handling.understeer_gradient", CalculatedParameter Fixed, NoStart, "rad.s2/m" "deg/g", [-INF, INF], "Tyre understeer gradient K = m b/(L C_f) - m a/(L C_r) at static loads (road wheel)";
    // Appended rows keep every earlier value reference.
    SolverMaxStep: "solver.max_step", Parameter Fixed, V(0.04), "s" "", [1.0e-4, 0.1], "solver.method = tsit5 or dopri5: the largest internal step (the tolerance is the one the importer gives with the experiment, else the DefaultExperiment's)";
    PathDistance: "path.distance", Output Continuous, NoStart, "m" "", [-INF, INF], "Distance travelled, the integral of the forward speed (the road's coordinate under the front axle)" <= o.handling.distance;
    // Outputs: the steering axis from the hardpoints, relative to the body
    InclinationFl: "steering.fl.kingpin_inclination", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left kingpin inclination: front-view angle of the axis W-F to the vertical, top inboard positive" <= o.front.inclination[0];
    InclinationFr: "steering.fr.kingpin_inclination", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right kingpin inclination: front-view angle of the axis W-F to the vertical, top inboard positive" <= o.front.inclination[1];
    ScrubFl: "steering.fl.scrub_radius", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left scrub radius: the contact point outboard of where the axis meets the ground" <= o.front.scrub[0];
    ScrubFr: "steering.fr.scrub_radius", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right scrub radius: the contact point outboard of where the axis meets the ground" <= o.front.scrub[1];
    CasterFl: "steering.fl.caster", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left caster: side-view angle of the axis to the vertical, top rearward positive" <= o.front.caster[0];
    CasterFr: "steering.fr.caster", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right caster: side-view angle of the axis to the vertical, top rearward positive" <= o.front.caster[1];
    CasterTrailFl: "steering.fl.caster_trail", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left caster trail: how far ahead of the contact point the axis meets the ground" <= o.front.caster_trail[0];
    CasterTrailFr: "steering.fr.caster_trail", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right caster trail: how far ahead of the contact point the axis meets the ground" <= o.front.caster_trail[1];
    // Outputs: roll centres and the twist beam
    RollCentreFront: "suspension.front.roll_centre_height", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front kinematic roll centre above the ground line through the front contact points (from the knuckles' instant centres)" <= o.front.roll_centre;
    RollCentreRear: "suspension.rear.roll_centre_height", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Rear kinematic roll centre above the ground line through the rear contact points (from the twist beam)" <= o.rear.roll_centre;
    CamberRl: "suspension.rl.camber_change", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Rear-left camber change against the body from the twist beam in roll (top outboard positive)" <= o.rear.camber[0];
    CamberRr: "suspension.rr.camber_change", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Rear-right camber change against the body from the twist beam in roll" <= o.rear.camber[1];
    // Outputs: straight-line pull
    HoldingTorque: "pull.holding_torque", Output Continuous, NoStart, "N.m" "", [-INF, INF], "Straight pull: steering-wheel torque that holds the wheel straight (the value at hands-off once released)" <= o.metrics.pull[0];
    LateralDrift: "pull.lateral_drift", Output Continuous, NoStart, "m" "", [-INF, INF], "Straight pull: lateral deviation since hands-off (left positive), held once 100 m are covered" <= o.metrics.pull[1];
    YawDrift: "pull.yaw_drift", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Straight pull: heading change since hands-off (left positive), held once 100 m are covered" <= o.metrics.pull[2];
    SprungWkRms: "ride.sprung_accel_wk_rms", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Running RMS of the ISO 2631-1 Wk-weighted sprung-mass vertical acceleration since ride.measurement_start" <= o.ride.wk_rms[0];
    SeatWkRms: "ride.seat_accel_wk_rms", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Running RMS of the ISO 2631-1 Wk-weighted seat vertical acceleration since ride.measurement_start (the comfort measure for the driver)" <= o.ride.wk_rms[1];
    SprungWk: "ride.sprung_accel_wk", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "ISO 2631-1 Wk-weighted sprung-mass vertical acceleration (its RMS over a window, e.g. past a start-up transient, is the comfort measure)" <= o.ride.wk[0];
    SeatWk: "ride.seat_accel_wk", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "ISO 2631-1 Wk-weighted seat vertical acceleration" <= o.ride.wk[1];
    MeasurementStart: "ride.measurement_start", Parameter Fixed, V(0.0), "s" "", [0.0, 1.0e6], "Start of the ride measurement: the running RMS outputs (ride.*_rms) average from this time on, leaving out a start-up transient (0: from the start)";
    RollArmOut: "vehicle.roll_arm", CalculatedParameter Fixed, NoStart, "m" "", [-INF, INF], "Sprung CG height above the roll axis through the static roll centres, h";
    // Outputs: the stationary ride response, from the linearised model in the frequency domain
    SprungWkRmsSpectral: "ride.sprung_accel_wk_rms_spectral", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Stationary ISO 2631-1 Wk-weighted RMS of the sprung-mass vertical acceleration on the ISO 8608 road of road.class at the current speed: the expectation the running RMS tends to on a long road, from the model linearised about straight running (no road seed; 0 off an ISO 8608 road)" <= o.ride.wk_rms_spectral[0];
    SeatWkRmsSpectral: "ride.seat_accel_wk_rms_spectral", Output Continuous, NoStart, "m/s2" "", [-INF, INF], "Stationary ISO 2631-1 Wk-weighted RMS of the seat vertical acceleration on the ISO 8608 road of road.class at the current speed (the noise-free comfort measure; no road seed; 0 off an ISO 8608 road)" <= o.ride.wk_rms_spectral[1];
    DynamicLoadSpectral: "ride.dynamic_load_spectral", Output Continuous, NoStart, "" "", [-INF, INF], "Largest stationary RMS of a tyre's dynamic load over its static load on that road: the linearised ride outputs hold while it stays below about 0.3 (a wheel lifts off at -1)" <= o.ride.dynamic_load_spectral;
    // Outputs: the rear contact points' scrub
    TrackRl: "suspension.rl.track_change", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Rear-left contact-point lateral movement against the body from the twist beam's scrub in roll (outboard positive)" <= o.rear.track[0];
    TrackRr: "suspension.rr.track_change", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Rear-right contact-point lateral movement against the body (outboard positive)" <= o.rear.track[1];
    // The steering linkage: toe, tie rods and rack
    StaticToeFr: "suspension.fr.static_toe", Parameter Fixed, V(0.0), "rad" "deg", [-5.0 * DEG, 5.0 * DEG], "Front-right static toe-in with the rack centred (ISO 8855: the wheel's front turned inboard positive); sets the tie-rod length" => p.front[1].static_toe;
    TieRodOuterXFl: "suspension.fl.tierod_outer.x", Parameter Fixed, P(TIEROD_OUTER.left(0)), "m" "mm", [-2.0, 2.0], "Front-left outer tie-rod joint T on the steering arm, the wheel straight ahead: x (vehicle axes, ISO 8855)" => p.front[0].hardpoints.tierod_outer[0];
    TieRodOuterYFl: "suspension.fl.tierod_outer.y", Parameter Fixed, P(TIEROD_OUTER.left(1)), "m" "mm", [-0.5, 2.0], "Front-left outer tie-rod joint T on the steering arm, the wheel straight ahead: y (vehicle axes, ISO 8855)" => p.front[0].hardpoints.tierod_outer[1];
    TieRodOuterZFl: "suspension.fl.tierod_outer.z", Parameter Fixed, P(TIEROD_OUTER.left(2)), "m" "mm", [-0.5, 2.0], "Front-left outer tie-rod joint T on the steering arm, the wheel straight ahead: z (vehicle axes, ISO 8855)" => p.front[0].hardpoints.tierod_outer[2];
    TieRodInnerXFl: "suspension.fl.tierod_inner.x", Parameter Fixed, P(TIEROD_INNER.left(0)), "m" "mm", [-2.0, 2.0], "Front-left inner tie-rod joint I on the rack, centred: x (vehicle axes, ISO 8855)" => p.front[0].hardpoints.tierod_inner[0];
    TieRodInnerYFl: "suspension.fl.tierod_inner.y", Parameter Fixed, P(TIEROD_INNER.left(1)), "m" "mm", [-0.5, 2.0], "Front-left inner tie-rod joint I on the rack, centred: y (vehicle axes, ISO 8855)" => p.front[0].hardpoints.tierod_inner[1];
    TieRodInnerZFl: "suspension.fl.tierod_inner.z", Parameter Fixed, P(TIEROD_INNER.left(2)), "m" "mm", [-0.5, 2.0], "Front-left inner tie-rod joint I on the rack, centred: z (vehicle axes, ISO 8855)" => p.front[0].hardpoints.tierod_inner[2];
    TieRodOuterXFr: "suspension.fr.tierod_outer.x", Parameter Fixed, P(TIEROD_OUTER.right(0)), "m" "mm", [-2.0, 2.0], "Front-right outer tie-rod joint T on the steering arm, the wheel straight ahead: x (vehicle axes, ISO 8855)" => p.front[1].hardpoints.tierod_outer[0];
    TieRodOuterYFr: "suspension.fr.tierod_outer.y", Parameter Fixed, P(TIEROD_OUTER.right(1)), "m" "mm", [-2.0, 0.5], "Front-right outer tie-rod joint T on the steering arm, the wheel straight ahead: y (vehicle axes, ISO 8855)" => p.front[1].hardpoints.tierod_outer[1];
    TieRodOuterZFr: "suspension.fr.tierod_outer.z", Parameter Fixed, P(TIEROD_OUTER.right(2)), "m" "mm", [-0.5, 2.0], "Front-right outer tie-rod joint T on the steering arm, the wheel straight ahead: z (vehicle axes, ISO 8855)" => p.front[1].hardpoints.tierod_outer[2];
    TieRodInnerXFr: "suspension.fr.tierod_inner.x", Parameter Fixed, P(TIEROD_INNER.right(0)), "m" "mm", [-2.0, 2.0], "Front-right inner tie-rod joint I on the rack, centred: x (vehicle axes, ISO 8855)" => p.front[1].hardpoints.tierod_inner[0];
    TieRodInnerYFr: "suspension.fr.tierod_inner.y", Parameter Fixed, P(TIEROD_INNER.right(1)), "m" "mm", [-2.0, 0.5], "Front-right inner tie-rod joint I on the rack, centred: y (vehicle axes, ISO 8855)" => p.front[1].hardpoints.tierod_inner[1];
    TieRodInnerZFr: "suspension.fr.tierod_inner.z", Parameter Fixed, P(TIEROD_INNER.right(2)), "m" "mm", [-0.5, 2.0], "Front-right inner tie-rod joint I on the rack, centred: z (vehicle axes, ISO 8855)" => p.front[1].hardpoints.tierod_inner[2];
    SteeringRatio: "steering.ratio", CalculatedParameter Fixed, NoStart, "" "", [-INF, INF], "Overall steering ratio on centre at the design position, from the rack gain and the tie rods: steering-wheel angle over the mean road-wheel angle";
    ToeFl: "steering.fl.toe", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left toe-in: the road-wheel angle against the body, the wheel's front turned inboard positive (ISO 8855), from the tie rod at the current wheel travel and rack travel" <= o.steering.toe[0];
    ToeFr: "steering.fr.toe", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right toe-in (ISO 8855)" <= o.steering.toe[1];
    BumpSteerFl: "steering.fl.bump_steer", Output Continuous, NoStart, "rad/m" "deg/mm", [-INF, INF], "Front-left bump steer: the toe-in's rate with the wheel-centre travel at the current state" <= o.steering.bump_steer[0];
    BumpSteerFr: "steering.fr.bump_steer", Output Continuous, NoStart, "rad/m" "deg/mm", [-INF, INF], "Front-right bump steer: d toe-in / d wheel travel" <= o.steering.bump_steer[1];
    RollSteerFl: "steering.fl.roll_steer", Output Continuous, NoStart, "" "", [-INF, INF], "Front-left roll steer C_dphi: the road-wheel angle's rate with body roll (the wheel travelling -t/2 per radian), from the tie rod (seed eq 46's coefficient)" <= o.steering.roll_steer[0];
    RollSteerFr: "steering.fr.roll_steer", Output Continuous, NoStart, "" "", [-INF, INF], "Front-right roll steer C_dphi (the wheel travelling +t/2 per radian of roll)" <= o.steering.roll_steer[1];
    RatioFl: "steering.fl.ratio", Output Continuous, NoStart, "" "", [-INF, INF], "Front-left instantaneous ratio: d steering-wheel angle / d road-wheel angle" <= o.steering.ratio[0];
    RatioFr: "steering.fr.ratio", Output Continuous, NoStart, "" "", [-INF, INF], "Front-right instantaneous ratio" <= o.steering.ratio[1];
    TieRodForceFl: "steering.fl.tie_rod_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left tie-rod tension holding the kingpin moment" <= o.steering.tie_rod_force[0];
    TieRodForceFr: "steering.fr.tie_rod_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right tie-rod tension" <= o.steering.tie_rod_force[1];
    RackForce: "steering.rack_force", Output Continuous, NoStart, "N" "", [-INF, INF], "Force the pinion applies to the rack to hold it, towards the left" <= o.steering.rack_force;
    BumpSteerDifference: "steering.bump_steer_difference", Output Continuous, NoStart, "rad/m" "deg/mm", [-INF, INF], "Front bump-steer difference, left less right: the axle steer (left positive) per metre of heave is minus half of it" <= o.steering.bump_steer_difference;
    AckermannPct: "steering.ackermann_percentage", Output Continuous, NoStart, "" "", [-INF, INF], "Ackermann percentage at the current steer: 100 (cot d_o - cot d_i) l/w with each wheel's angle from its straight-ahead value (within 5 deg of mean steer on centre, the straight line between its values at -5 and +5 deg at the current travel)" <= o.steering.ackermann;
    // The wheels' static camber (a knuckle or hub property)
    StaticCamberFl: "suspension.fl.static_camber", Parameter Fixed, V(0.0), "rad" "deg", [-5.0 * DEG, 5.0 * DEG], "Front-left static camber at the design position, top outboard positive (ISO 8855); with the static toe it sets the wheel's spin axis on the knuckle" => p.front[0].static_camber;
    StaticCamberFr: "suspension.fr.static_camber", Parameter Fixed, V(0.0), "rad" "deg", [-5.0 * DEG, 5.0 * DEG], "Front-right static camber at the design position, top outboard positive (ISO 8855)" => p.front[1].static_camber;
    // The side-view kinematics of the 3-D corner (SAE J670): recession, anti-dive and anti-lift
    FrontBrakeFraction: "vehicle.front_brake_fraction", Parameter Fixed, P(FRONT_BRAKE_FRACTION), "" "", [0.0, 1.0], "The front axle's share of the braking force, for suspension.f*.anti_dive (the model does not brake)" => p.front_brake_fraction;
    RecessionFl: "suspension.fl.recession", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left wheel-centre movement forward against the design position (negative: recession)" <= o.front.recession[0];
    RecessionFr: "suspension.fr.recession", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right wheel-centre movement forward against the design position (negative: recession)" <= o.front.recession[1];
    AntiDiveFl: "suspension.fl.anti_dive", Output Continuous, NoStart, "" "", [-INF, INF], "Front-left anti-dive, %: the side-view slope of the contact point's path over h/l, times vehicle.front_brake_fraction (brakes at the contact patch)" <= o.front.anti_dive[0];
    AntiDiveFr: "suspension.fr.anti_dive", Output Continuous, NoStart, "" "", [-INF, INF], "Front-right anti-dive, %" <= o.front.anti_dive[1];
    AntiLiftFl: "suspension.fl.anti_lift", Output Continuous, NoStart, "" "", [-INF, INF], "Front-left anti-lift in traction, %: the side-view slope of the wheel centre's path over h/l (front-wheel drive through the wheel centre)" <= o.front.anti_lift[0];
    AntiLiftFr: "suspension.fr.anti_lift", Output Continuous, NoStart, "" "", [-INF, INF], "Front-right anti-lift in traction, %" <= o.front.anti_lift[1];
    // Front hardpoints (vehicle axes, ISO 8855: x forward, y left, z up, origin on the ground under
    // the front axle's centre; Adams Car's names); the tie rods' are with the steering linkage above
    LcaFrontXFl: "suspension.fl.lca_front.x", Parameter Fixed, P(LCA_FRONT.left(0)), "m" "mm", [-2.0, 2.0], "Front-left lower arm's front bushing, a point of its pivot axis: x" => p.front[0].hardpoints.lca_front[0];
    LcaFrontYFl: "suspension.fl.lca_front.y", Parameter Fixed, P(LCA_FRONT.left(1)), "m" "mm", [-0.5, 2.0], "Front-left lower arm's front bushing, a point of its pivot axis: y" => p.front[0].hardpoints.lca_front[1];
    LcaFrontZFl: "suspension.fl.lca_front.z", Parameter Fixed, P(LCA_FRONT.left(2)), "m" "mm", [-0.5, 2.0], "Front-left lower arm's front bushing, a point of its pivot axis: z" => p.front[0].hardpoints.lca_front[2];
    LcaRearXFl: "suspension.fl.lca_rear.x", Parameter Fixed, P(LCA_REAR.left(0)), "m" "mm", [-2.0, 2.0], "Front-left lower arm's rear bushing, a second point of its pivot axis: x" => p.front[0].hardpoints.lca_rear[0];
    LcaRearYFl: "suspension.fl.lca_rear.y", Parameter Fixed, P(LCA_REAR.left(1)), "m" "mm", [-0.5, 2.0], "Front-left lower arm's rear bushing, a second point of its pivot axis: y" => p.front[0].hardpoints.lca_rear[1];
    LcaRearZFl: "suspension.fl.lca_rear.z", Parameter Fixed, P(LCA_REAR.left(2)), "m" "mm", [-0.5, 2.0], "Front-left lower arm's rear bushing, a second point of its pivot axis: z" => p.front[0].hardpoints.lca_rear[2];
    LcaOuterXFl: "suspension.fl.lca_outer.x", Parameter Fixed, P(LCA_OUTER.left(0)), "m" "mm", [-2.0, 2.0], "Front-left lower ball joint W: x" => p.front[0].hardpoints.lca_outer[0];
    LcaOuterYFl: "suspension.fl.lca_outer.y", Parameter Fixed, P(LCA_OUTER.left(1)), "m" "mm", [-0.5, 2.0], "Front-left lower ball joint W: y" => p.front[0].hardpoints.lca_outer[1];
    LcaOuterZFl: "suspension.fl.lca_outer.z", Parameter Fixed, P(LCA_OUTER.left(2)), "m" "mm", [-0.5, 2.0], "Front-left lower ball joint W: z" => p.front[0].hardpoints.lca_outer[2];
    StrutLowerXFl: "suspension.fl.strut_lower.x", Parameter Fixed, P(STRUT_LOWER.left(0)), "m" "mm", [-2.0, 2.0], "Front-left strut axis' point on the knuckle (the axis runs from it through the top mount): x" => p.front[0].hardpoints.strut_lower[0];
    StrutLowerYFl: "suspension.fl.strut_lower.y", Parameter Fixed, P(STRUT_LOWER.left(1)), "m" "mm", [-0.5, 2.0], "Front-left strut axis' point on the knuckle (the axis runs from it through the top mount): y" => p.front[0].hardpoints.strut_lower[1];
    StrutLowerZFl: "suspension.fl.strut_lower.z", Parameter Fixed, P(STRUT_LOWER.left(2)), "m" "mm", [-0.5, 2.0], "Front-left strut axis' point on the knuckle (the axis runs from it through the top mount): z" => p.front[0].hardpoints.strut_lower[2];
    TopMountPointXFl: "suspension.fl.top_mount.x", Parameter Fixed, P(TOP_MOUNT.left(0)), "m" "mm", [-2.0, 2.0], "Front-left strut top mount F: x" => p.front[0].hardpoints.top_mount[0];
    TopMountPointYFl: "suspension.fl.top_mount.y", Parameter Fixed, P(TOP_MOUNT.left(1)), "m" "mm", [-0.5, 2.0], "Front-left strut top mount F: y" => p.front[0].hardpoints.top_mount[1];
    TopMountPointZFl: "suspension.fl.top_mount.z", Parameter Fixed, P(TOP_MOUNT.left(2)), "m" "mm", [-0.5, 2.0], "Front-left strut top mount F: z" => p.front[0].hardpoints.top_mount[2];
    WheelCenterXFl: "suspension.fl.wheel_center.x", Parameter Fixed, P(WHEEL_CENTER.left(0)), "m" "mm", [-2.0, 2.0], "Front-left wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): x" => p.front[0].hardpoints.wheel_center[0];
    WheelCenterYFl: "suspension.fl.wheel_center.y", Parameter Fixed, P(WHEEL_CENTER.left(1)), "m" "mm", [-0.5, 2.0], "Front-left wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): y" => p.front[0].hardpoints.wheel_center[1];
    WheelCenterZFl: "suspension.fl.wheel_center.z", Parameter Fixed, P(WHEEL_CENTER.left(2)), "m" "mm", [-0.5, 2.0], "Front-left wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): z" => p.front[0].hardpoints.wheel_center[2];
    LcaFrontXFr: "suspension.fr.lca_front.x", Parameter Fixed, P(LCA_FRONT.right(0)), "m" "mm", [-2.0, 2.0], "Front-right lower arm's front bushing, a point of its pivot axis: x" => p.front[1].hardpoints.lca_front[0];
    LcaFrontYFr: "suspension.fr.lca_front.y", Parameter Fixed, P(LCA_FRONT.right(1)), "m" "mm", [-2.0, 0.5], "Front-right lower arm's front bushing, a point of its pivot axis: y" => p.front[1].hardpoints.lca_front[1];
    LcaFrontZFr: "suspension.fr.lca_front.z", Parameter Fixed, P(LCA_FRONT.right(2)), "m" "mm", [-0.5, 2.0], "Front-right lower arm's front bushing, a point of its pivot axis: z" => p.front[1].hardpoints.lca_front[2];
    LcaRearXFr: "suspension.fr.lca_rear.x", Parameter Fixed, P(LCA_REAR.right(0)), "m" "mm", [-2.0, 2.0], "Front-right lower arm's rear bushing, a second point of its pivot axis: x" => p.front[1].hardpoints.lca_rear[0];
    LcaRearYFr: "suspension.fr.lca_rear.y", Parameter Fixed, P(LCA_REAR.right(1)), "m" "mm", [-2.0, 0.5], "Front-right lower arm's rear bushing, a second point of its pivot axis: y" => p.front[1].hardpoints.lca_rear[1];
    LcaRearZFr: "suspension.fr.lca_rear.z", Parameter Fixed, P(LCA_REAR.right(2)), "m" "mm", [-0.5, 2.0], "Front-right lower arm's rear bushing, a second point of its pivot axis: z" => p.front[1].hardpoints.lca_rear[2];
    LcaOuterXFr: "suspension.fr.lca_outer.x", Parameter Fixed, P(LCA_OUTER.right(0)), "m" "mm", [-2.0, 2.0], "Front-right lower ball joint W: x" => p.front[1].hardpoints.lca_outer[0];
    LcaOuterYFr: "suspension.fr.lca_outer.y", Parameter Fixed, P(LCA_OUTER.right(1)), "m" "mm", [-2.0, 0.5], "Front-right lower ball joint W: y" => p.front[1].hardpoints.lca_outer[1];
    LcaOuterZFr: "suspension.fr.lca_outer.z", Parameter Fixed, P(LCA_OUTER.right(2)), "m" "mm", [-0.5, 2.0], "Front-right lower ball joint W: z" => p.front[1].hardpoints.lca_outer[2];
    StrutLowerXFr: "suspension.fr.strut_lower.x", Parameter Fixed, P(STRUT_LOWER.right(0)), "m" "mm", [-2.0, 2.0], "Front-right strut axis' point on the knuckle (the axis runs from it through the top mount): x" => p.front[1].hardpoints.strut_lower[0];
    StrutLowerYFr: "suspension.fr.strut_lower.y", Parameter Fixed, P(STRUT_LOWER.right(1)), "m" "mm", [-2.0, 0.5], "Front-right strut axis' point on the knuckle (the axis runs from it through the top mount): y" => p.front[1].hardpoints.strut_lower[1];
    StrutLowerZFr: "suspension.fr.strut_lower.z", Parameter Fixed, P(STRUT_LOWER.right(2)), "m" "mm", [-0.5, 2.0], "Front-right strut axis' point on the knuckle (the axis runs from it through the top mount): z" => p.front[1].hardpoints.strut_lower[2];
    TopMountPointXFr: "suspension.fr.top_mount.x", Parameter Fixed, P(TOP_MOUNT.right(0)), "m" "mm", [-2.0, 2.0], "Front-right strut top mount F: x" => p.front[1].hardpoints.top_mount[0];
    TopMountPointYFr: "suspension.fr.top_mount.y", Parameter Fixed, P(TOP_MOUNT.right(1)), "m" "mm", [-2.0, 0.5], "Front-right strut top mount F: y" => p.front[1].hardpoints.top_mount[1];
    TopMountPointZFr: "suspension.fr.top_mount.z", Parameter Fixed, P(TOP_MOUNT.right(2)), "m" "mm", [-0.5, 2.0], "Front-right strut top mount F: z" => p.front[1].hardpoints.top_mount[2];
    WheelCenterXFr: "suspension.fr.wheel_center.x", Parameter Fixed, P(WHEEL_CENTER.right(0)), "m" "mm", [-2.0, 2.0], "Front-right wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): x" => p.front[1].hardpoints.wheel_center[0];
    WheelCenterYFr: "suspension.fr.wheel_center.y", Parameter Fixed, P(WHEEL_CENTER.right(1)), "m" "mm", [-2.0, 0.5], "Front-right wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): y" => p.front[1].hardpoints.wheel_center[1];
    WheelCenterZFr: "suspension.fr.wheel_center.z", Parameter Fixed, P(WHEEL_CENTER.right(2)), "m" "mm", [-0.5, 2.0], "Front-right wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): z" => p.front[1].hardpoints.wheel_center[2];
    WheelRadiusFl: "suspension.fl.wheel_radius", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-left loaded wheel radius: wheel_center.z over cos(static camber), the wheel's lowest point on the ground at the design position";
    WheelRadiusFr: "suspension.fr.wheel_radius", CalculatedParameter Fixed, NoStart, "m" "mm", [-INF, INF], "Front-right loaded wheel radius: wheel_center.z over cos(static camber), the wheel's lowest point on the ground at the design position";
    LcaFrontRadialFl: "suspension.fl.lca_front_bushing.radial_rate", Parameter Fixed, P(LCA_FRONT_RADIAL), "N/m" "N/mm", [1000.0, INF], "Front-left lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[0].joints.lca_front.radial;
    LcaFrontAxialFl: "suspension.fl.lca_front_bushing.axial_rate", Parameter Fixed, P(LCA_FRONT_AXIAL), "N/m" "N/mm", [1000.0, INF], "Front-left lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[0].joints.lca_front.axial;
    LcaRearRadialFl: "suspension.fl.lca_rear_bushing.radial_rate", Parameter Fixed, P(LCA_REAR_RADIAL), "N/m" "N/mm", [1000.0, INF], "Front-left lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[0].joints.lca_rear.radial;
    LcaRearAxialFl: "suspension.fl.lca_rear_bushing.axial_rate", Parameter Fixed, P(LCA_REAR_AXIAL), "N/m" "N/mm", [1000.0, INF], "Front-left lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[0].joints.lca_rear.axial;
    TopMountBushingRadialFl: "suspension.fl.top_mount_bushing.radial_rate", Parameter Fixed, P(TOP_MOUNT_RADIAL), "N/m" "N/mm", [1000.0, INF], "Front-left strut top mount (at top_mount; axis along the strut's design axis): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[0].joints.top_mount.radial;
    TopMountBushingAxialFl: "suspension.fl.top_mount_bushing.axial_rate", Parameter Fixed, P(TOP_MOUNT_AXIAL), "N/m" "N/mm", [1000.0, INF], "Front-left strut top mount (at top_mount; axis along the strut's design axis): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[0].joints.top_mount.axial;
    LcaFrontRadialFr: "suspension.fr.lca_front_bushing.radial_rate", Parameter Fixed, P(LCA_FRONT_RADIAL), "N/m" "N/mm", [1000.0, INF], "Front-right lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[1].joints.lca_front.radial;
    LcaFrontAxialFr: "suspension.fr.lca_front_bushing.axial_rate", Parameter Fixed, P(LCA_FRONT_AXIAL), "N/m" "N/mm", [1000.0, INF], "Front-right lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[1].joints.lca_front.axial;
    LcaRearRadialFr: "suspension.fr.lca_rear_bushing.radial_rate", Parameter Fixed, P(LCA_REAR_RADIAL), "N/m" "N/mm", [1000.0, INF], "Front-right lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[1].joints.lca_rear.radial;
    LcaRearAxialFr: "suspension.fr.lca_rear_bushing.axial_rate", Parameter Fixed, P(LCA_REAR_AXIAL), "N/m" "N/mm", [1000.0, INF], "Front-right lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[1].joints.lca_rear.axial;
    TopMountBushingRadialFr: "suspension.fr.top_mount_bushing.radial_rate", Parameter Fixed, P(TOP_MOUNT_RADIAL), "N/m" "N/mm", [1000.0, INF], "Front-right strut top mount (at top_mount; axis along the strut's design axis): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[1].joints.top_mount.radial;
    TopMountBushingAxialFr: "suspension.fr.top_mount_bushing.axial_rate", Parameter Fixed, P(TOP_MOUNT_AXIAL), "N/m" "N/mm", [1000.0, INF], "Front-right strut top mount (at top_mount; axis along the strut's design axis): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid)" => p.front[1].joints.top_mount.axial;
    ComplianceSteerFl: "suspension.fl.compliance_steer", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left compliance steer: the road-wheel angle the joints' deflection under the tyre's loads adds to the linkage's (vehicle z, left positive)" <= o.front.compliance_steer[0];
    ComplianceSteerFr: "suspension.fr.compliance_steer", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right compliance steer (vehicle z, left positive)" <= o.front.compliance_steer[1];
    ComplianceCamberFl: "suspension.fl.compliance_camber", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-left compliance camber: the camber the joints' deflection under the tyre's loads adds (top outboard positive)" <= o.front.compliance_camber[0];
    ComplianceCamberFr: "suspension.fr.compliance_camber", Output Continuous, NoStart, "rad" "deg", [-INF, INF], "Front-right compliance camber (top outboard positive)" <= o.front.compliance_camber[1];
    ComplianceCentreXFl: "suspension.fl.compliance_wheel_centre_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left wheel centre's compliant movement along vehicle x (ISO 8855): the joints' deflection under the tyre's loads against the static equilibrium" <= o.compliance.fl.wheel_centre[0];
    ComplianceCentreYFl: "suspension.fl.compliance_wheel_centre_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left wheel centre's compliant movement along vehicle y" <= o.compliance.fl.wheel_centre[1];
    ComplianceCentreZFl: "suspension.fl.compliance_wheel_centre_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left wheel centre's compliant movement along vehicle z" <= o.compliance.fl.wheel_centre[2];
    LcaFrontDeflectionXFl: "suspension.fl.lca_front_bushing.deflection_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left lower arm's front bushing's deflection along vehicle x: where its point on the arm or strut sits against the body's, static load included (0 with suspension.joints = rigid)" <= o.compliance.fl.lca_front.deflection[0];
    LcaFrontDeflectionYFl: "suspension.fl.lca_front_bushing.deflection_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left lower arm's front bushing's deflection along vehicle y" <= o.compliance.fl.lca_front.deflection[1];
    LcaFrontDeflectionZFl: "suspension.fl.lca_front_bushing.deflection_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left lower arm's front bushing's deflection along vehicle z" <= o.compliance.fl.lca_front.deflection[2];
    LcaFrontForceXFl: "suspension.fl.lca_front_bushing.force_x", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left lower arm's front bushing's force on the body along vehicle x: its rates times its deflection in its own axes (0 with suspension.joints = rigid: the kinematic corner carries no joint force)" <= o.compliance.fl.lca_front.force[0];
    LcaFrontForceYFl: "suspension.fl.lca_front_bushing.force_y", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left lower arm's front bushing's force on the body along vehicle y" <= o.compliance.fl.lca_front.force[1];
    LcaFrontForceZFl: "suspension.fl.lca_front_bushing.force_z", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left lower arm's front bushing's force on the body along vehicle z" <= o.compliance.fl.lca_front.force[2];
    LcaRearDeflectionXFl: "suspension.fl.lca_rear_bushing.deflection_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left lower arm's rear bushing's deflection along vehicle x" <= o.compliance.fl.lca_rear.deflection[0];
    LcaRearDeflectionYFl: "suspension.fl.lca_rear_bushing.deflection_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left lower arm's rear bushing's deflection along vehicle y" <= o.compliance.fl.lca_rear.deflection[1];
    LcaRearDeflectionZFl: "suspension.fl.lca_rear_bushing.deflection_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left lower arm's rear bushing's deflection along vehicle z" <= o.compliance.fl.lca_rear.deflection[2];
    LcaRearForceXFl: "suspension.fl.lca_rear_bushing.force_x", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left lower arm's rear bushing's force on the body along vehicle x" <= o.compliance.fl.lca_rear.force[0];
    LcaRearForceYFl: "suspension.fl.lca_rear_bushing.force_y", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left lower arm's rear bushing's force on the body along vehicle y" <= o.compliance.fl.lca_rear.force[1];
    LcaRearForceZFl: "suspension.fl.lca_rear_bushing.force_z", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left lower arm's rear bushing's force on the body along vehicle z" <= o.compliance.fl.lca_rear.force[2];
    TopMountDeflectionXFl: "suspension.fl.top_mount_bushing.deflection_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left strut top mount's deflection along vehicle x" <= o.compliance.fl.top_mount.deflection[0];
    TopMountDeflectionYFl: "suspension.fl.top_mount_bushing.deflection_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left strut top mount's deflection along vehicle y" <= o.compliance.fl.top_mount.deflection[1];
    TopMountDeflectionZFl: "suspension.fl.top_mount_bushing.deflection_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-left strut top mount's deflection along vehicle z" <= o.compliance.fl.top_mount.deflection[2];
    TopMountForceXFl: "suspension.fl.top_mount_bushing.force_x", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left strut top mount's force on the body along vehicle x" <= o.compliance.fl.top_mount.force[0];
    TopMountForceYFl: "suspension.fl.top_mount_bushing.force_y", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left strut top mount's force on the body along vehicle y" <= o.compliance.fl.top_mount.force[1];
    TopMountForceZFl: "suspension.fl.top_mount_bushing.force_z", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-left strut top mount's force on the body along vehicle z" <= o.compliance.fl.top_mount.force[2];
    ComplianceCentreXFr: "suspension.fr.compliance_wheel_centre_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right wheel centre's compliant movement along vehicle x" <= o.compliance.fr.wheel_centre[0];
    ComplianceCentreYFr: "suspension.fr.compliance_wheel_centre_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right wheel centre's compliant movement along vehicle y" <= o.compliance.fr.wheel_centre[1];
    ComplianceCentreZFr: "suspension.fr.compliance_wheel_centre_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right wheel centre's compliant movement along vehicle z" <= o.compliance.fr.wheel_centre[2];
    LcaFrontDeflectionXFr: "suspension.fr.lca_front_bushing.deflection_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right lower arm's front bushing's deflection along vehicle x" <= o.compliance.fr.lca_front.deflection[0];
    LcaFrontDeflectionYFr: "suspension.fr.lca_front_bushing.deflection_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right lower arm's front bushing's deflection along vehicle y" <= o.compliance.fr.lca_front.deflection[1];
    LcaFrontDeflectionZFr: "suspension.fr.lca_front_bushing.deflection_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right lower arm's front bushing's deflection along vehicle z" <= o.compliance.fr.lca_front.deflection[2];
    LcaFrontForceXFr: "suspension.fr.lca_front_bushing.force_x", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right lower arm's front bushing's force on the body along vehicle x" <= o.compliance.fr.lca_front.force[0];
    LcaFrontForceYFr: "suspension.fr.lca_front_bushing.force_y", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right lower arm's front bushing's force on the body along vehicle y" <= o.compliance.fr.lca_front.force[1];
    LcaFrontForceZFr: "suspension.fr.lca_front_bushing.force_z", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right lower arm's front bushing's force on the body along vehicle z" <= o.compliance.fr.lca_front.force[2];
    LcaRearDeflectionXFr: "suspension.fr.lca_rear_bushing.deflection_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right lower arm's rear bushing's deflection along vehicle x" <= o.compliance.fr.lca_rear.deflection[0];
    LcaRearDeflectionYFr: "suspension.fr.lca_rear_bushing.deflection_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right lower arm's rear bushing's deflection along vehicle y" <= o.compliance.fr.lca_rear.deflection[1];
    LcaRearDeflectionZFr: "suspension.fr.lca_rear_bushing.deflection_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right lower arm's rear bushing's deflection along vehicle z" <= o.compliance.fr.lca_rear.deflection[2];
    LcaRearForceXFr: "suspension.fr.lca_rear_bushing.force_x", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right lower arm's rear bushing's force on the body along vehicle x" <= o.compliance.fr.lca_rear.force[0];
    LcaRearForceYFr: "suspension.fr.lca_rear_bushing.force_y", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right lower arm's rear bushing's force on the body along vehicle y" <= o.compliance.fr.lca_rear.force[1];
    LcaRearForceZFr: "suspension.fr.lca_rear_bushing.force_z", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right lower arm's rear bushing's force on the body along vehicle z" <= o.compliance.fr.lca_rear.force[2];
    TopMountDeflectionXFr: "suspension.fr.top_mount_bushing.deflection_x", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right strut top mount's deflection along vehicle x" <= o.compliance.fr.top_mount.deflection[0];
    TopMountDeflectionYFr: "suspension.fr.top_mount_bushing.deflection_y", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right strut top mount's deflection along vehicle y" <= o.compliance.fr.top_mount.deflection[1];
    TopMountDeflectionZFr: "suspension.fr.top_mount_bushing.deflection_z", Output Continuous, NoStart, "m" "mm", [-INF, INF], "Front-right strut top mount's deflection along vehicle z" <= o.compliance.fr.top_mount.deflection[2];
    TopMountForceXFr: "suspension.fr.top_mount_bushing.force_x", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right strut top mount's force on the body along vehicle x" <= o.compliance.fr.top_mount.force[0];
    TopMountForceYFr: "suspension.fr.top_mount_bushing.force_y", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right strut top mount's force on the body along vehicle y" <= o.compliance.fr.top_mount.force[1];
    TopMountForceZFr: "suspension.fr.top_mount_bushing.force_z", Output Continuous, NoStart, "N" "", [-INF, INF], "Front-right strut top mount's force on the body along vehicle z" <= o.compliance.fr.top_mount.force[2];
    RackMountDeflection: "steering.rack_mount.deflection", Output Continuous, NoStart, "m" "mm", [-INF, INF], "The rack housing's displacement on the subframe along vehicle y, left positive (0 with suspension.joints = rigid)" <= o.compliance.rack_deflection;
    RackMountForce: "steering.rack_mount.force", Output Continuous, NoStart, "N" "", [-INF, INF], "The rack mounting's force on the body along vehicle y: its rate times the displacement" <= o.compliance.rack_force;
    RackMountRate: "steering.rack_mount_rate", Parameter Fixed, P(RACK_MOUNT_RATE), "N/m" "N/mm", [1000.0, INF], "Lateral rate of the rack housing's mounting on the subframe; suspension.joints = rigid makes it rigid (in kingpin kinematics, inf)" => p.steering.rack_mount_rate;
}

macro_rules! integers {
    ($( $id:ident: $name:literal, $kind:expr, $desc:literal; )*) => {
        /// Integer and Enumeration variables; the discriminant is the value reference.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        #[allow(missing_docs)]
        pub enum I { $($id),* }

        /// Every Integer/Enumeration variable, in value-reference order.
        pub fn integer_variables() -> Vec<Variable> {
            vec![$( Variable {
                name: $name.into(),
                vr: I::$id as u32,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                initial: Some(Initial::Exact),
                kind: $kind,
                description: $desc.into(),
            } ),*]
        }
    };
}

fn enumeration(declared: &str, start: i32) -> Kind {
    Kind::Enumeration {
        declared_type: declared.into(),
        start: Some(start),
    }
}

integers! {
    Manoeuvre: "manoeuvre", enumeration("Manoeuvre", manoeuvre::ISO7401_STEP), "Which manoeuvre drives the steering, speed and road";
    SteeringControl: "steering.control", enumeration("SteeringControl", steering_control::ANGLE), "Steering-wheel angle imposed, or driver torque with the column integrated";
    RoadProfileMode: "road.profile", enumeration("RoadProfile", road_profile::SMOOTH), "Road under the wheels";
    RoadClass: "road.class", enumeration("RoadClass", road_class::C), "ISO 8608 road class (road.profile = iso8608)";
    RoadSeed: "road.seed", Kind::Integer { start: Some(1), min: Some(0), max: None }, "Seed of the ISO 8608 road generator";
    TyreModelSel: "tyre.model", enumeration("TyreModel", tyre_model::MAGIC_FORMULA), "Lateral tyre force law";
    SolverMethod: "solver.method", enumeration("Solver", solver_method::TSIT5), "Internal integration method";
    SuspensionJoints: "suspension.joints", enumeration("Joints", joints::COMPLIANT), "The front axle's body-side joints: compliant at their rates, or all rigid (the kinematic corner)";
    SolverMaxSteps: "solver.max_steps", Kind::Integer { start: Some(1_000_000), min: Some(1), max: None }, "Most internal steps (tried, rejected ones included) one communication step (DoStep) may take; a step that needs more returns an Error status";
}

macro_rules! enumerations {
    ($( $module:ident $type_name:literal { $( $item:ident = $value:literal: $name:literal, $desc:expr; )* } )*) => {
        $(
            #[doc = concat!("Item values of the `", $type_name, "` enumeration.")]
            #[allow(missing_docs)]
            pub mod $module {
                $( pub const $item: i32 = $value; )*
            }
        )*

        /// Every Enumeration type with its items (name, value, description).
        pub fn enumeration_types() -> Vec<EnumerationType> {
            vec![$( EnumerationType {
                name: $type_name.into(),
                items: vec![$( ($name.to_string(), $value, $desc.to_string()) ),*],
            } ),*]
        }
    };
}

// Each item's value is written beside it: reordering items cannot miswire one. A manoeuvre's
// description ends with its default stop time, which `kingpin simulate --manoeuvre` reads.
enumerations! {
    manoeuvre "Manoeuvre" {
        EXTERNAL = 1: "external", "Steering from the input steering.wheel_angle (or steering.torque); speed from vehicle.speed; default stop time 10 s";
        ISO4138_CONSTANT_RADIUS = 2: "iso4138_constant_radius", "ISO 4138 constant radius: preview driver on a left circle of manoeuvre.radius, slow speed ramp; default stop time 90 s";
        ISO4138_CONSTANT_STEER = 3: "iso4138_constant_steer", "ISO 4138 constant steering-wheel angle, slow speed ramp; default stop time 80 s";
        ISO7401_STEP = 4: "iso7401_step", "ISO 7401 step steer at vehicle.speed (t0 at 50 % of the ramp); default stop time 6 s";
        ISO7401_SINE = 5: "iso7401_sine", "ISO 7401 one period of a sine at manoeuvre.sine_frequency; default stop time 5 s";
        ISO3888_1_DOUBLE_LANE_CHANGE = 6: "iso3888_1_double_lane_change", "ISO 3888-1 double lane change with the preview driver; cones counted; default stop time 9 s";
        STEERING_RELEASE = 7: "steering_release", "Returnability: hold manoeuvre.release_angle at low speed, release at manoeuvre.release_time; default stop time 8 s";
        STRAIGHT_ROUGH_ROAD = 8: "straight_rough_road", "Straight ahead on the ISO 8608 road of road.class; default stop time 10 s";
        STRAIGHT_PULL = 9: "straight_pull", "Straight pull: constant vehicle.speed (its start value), the wheel held straight until manoeuvre.release_time, then hands off; holding torque and the drift over the next 100 m; default stop time 9 s";
    }
    steering_control "SteeringControl" {
        ANGLE = 1: "angle", "The steering-wheel angle is imposed";
        TORQUE = 2: "torque", "The driver torque steering.torque acts on the column (inertia, damping, friction)";
    }
    road_profile "RoadProfile" {
        SMOOTH = 1: "smooth", "Flat road";
        ISO8608 = 2: "iso8608", "ISO 8608 random road of class road.class, seed road.seed; left and right tracks coherent in their long waves, rear wheels on the front tracks";
        EXTERNAL = 3: "external", "Heights from the inputs road.z_fl ... road.z_rr";
    }
    road_class "RoadClass" {
        A = 1: "A", "Gd(n0) = 16e-6 m3";
        B = 2: "B", "Gd(n0) = 64e-6 m3";
        C = 3: "C", "Gd(n0) = 256e-6 m3";
        D = 4: "D", "Gd(n0) = 1024e-6 m3";
        E = 5: "E", "Gd(n0) = 4096e-6 m3";
        F = 6: "F", "Gd(n0) = 16384e-6 m3";
        G = 7: "G", "Gd(n0) = 65536e-6 m3";
        H = 8: "H", "Gd(n0) = 262144e-6 m3";
    }
    solver_method "Solver" {
        DOPRI5 = 1: "dopri5", "Dormand-Prince 5(4) with error control at the experiment's tolerance, steps up to solver.max_step";
        RK4 = 2: "rk4", "Classical Runge-Kutta at the fixed step solver.step";
        TSIT5 = 3: "tsit5", "Tsitouras 5(4) with error control at the experiment's tolerance, steps up to solver.max_step (fewer steps than dopri5 at a tolerance)";
    }
    joints "Joints" {
        COMPLIANT = 1: "compliant", "The arm bushings, top mounts and rack mount at their rates: compliance steer and camber under the tyres' loads";
        RIGID = 2: "rigid", "Every front joint rigid, whatever its rates: the kinematic corner";
    }
    tyre_model "TyreModel" {
        LINEAR = 1: "linear", "Linear in slip with load-sensitive cornering stiffness up to half the friction limit mu Fz, saturating at it";
        MAGIC_FORMULA = 2: "magic_formula", "Magic Formula (Bakker & Pacejka 1989) with the same small-slip stiffness, peak mu Fz";
    }
}
