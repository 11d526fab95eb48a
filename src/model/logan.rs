//! The default vehicle: Renault Logan I (2004–2012), in one place. Every value says whether it is
//! published or an engineering estimate, and where it comes from (`docs/logan.md`). None of these is the seed paper's own value: its parameter table is not available.

/// Where a preset value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// Published for the Logan I; the text names the source.
    Published(&'static str),
    /// An engineering estimate consistent with B-segment FWD practice; the text says how.
    Estimated(&'static str),
}

impl Source {
    /// "published: …" or "estimated: …", for descriptions.
    pub fn label(self) -> String {
        match self {
            Source::Published(s) => format!("published: {s}"),
            Source::Estimated(s) => format!("estimated: {s}"),
        }
    }
}

/// A preset value with its provenance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preset {
    /// Value in SI units.
    pub value: f64,
    /// Provenance.
    pub source: Source,
}

const fn published(value: f64, s: &'static str) -> Preset {
    Preset {
        value,
        source: Source::Published(s),
    }
}
const fn estimated(value: f64, s: &'static str) -> Preset {
    Preset {
        value,
        source: Source::Estimated(s),
    }
}

/// Test mass (curb + driver + instrumentation), kg.
pub const MASS: Preset = estimated(1250.0, "curb 1090-1165 kg plus driver and kit");
/// Sprung mass, kg.
pub const SPRUNG_MASS: Preset = estimated(1110.0, "test mass less ~35 kg unsprung per corner");
/// Wheelbase, m.
pub const WHEELBASE: Preset = published(
    2.630,
    "saloon wheelbase 2630 mm (Wikipedia, Renault Logan; Za Rulem 2011/04)",
);
/// CG to front axle, m (61 % static load on the front axle).
pub const CG_TO_FRONT: Preset = estimated(1.026, "61 % front static load");
/// CG height above ground, m.
pub const CG_HEIGHT: Preset = estimated(0.55, "0.52-0.57 m for the class");
/// Sprung-mass CG height above the roll axis, m.
pub const ROLL_ARM: Preset = estimated(0.45, "class value for a B-segment saloon");
/// Yaw inertia, kg m².
pub const YAW_INERTIA: Preset = estimated(2000.0, "about m·a·b");
/// Sprung-mass roll inertia about its CG, kg m².
pub const ROLL_INERTIA: Preset = estimated(400.0, "class value for a B-segment saloon");
/// Overall width, m.
pub const WIDTH: Preset = published(
    1.740,
    "4288 x 1740 x 1534 mm (Wikipedia, Renault Logan; Za Rulem 2011/04)",
);
/// Overall length, m.
pub const LENGTH: Preset = published(
    4.288,
    "4288 x 1740 x 1534 mm (Wikipedia, Renault Logan; Za Rulem 2011/04)",
);
/// Front track, m.
pub const TRACK_FRONT: Preset = published(
    1.466,
    "14-inch wheels, the commonly quoted figure (Za Rulem 2011/04 gives 1481/1470 mm on 15-inch)",
);
/// Rear track, m.
pub const TRACK_REAR: Preset = published(
    1.456,
    "14-inch wheels, the commonly quoted figure (Za Rulem 2011/04 gives 1481/1470 mm on 15-inch)",
);
/// Front wheel rate per wheel, N/m.
pub const WHEEL_RATE_FRONT: Preset = estimated(25_600.0, "1.3 Hz front ride frequency");
/// Rear wheel rate per wheel, N/m.
pub const WHEEL_RATE_REAR: Preset = estimated(21_000.0, "1.5 Hz rear ride frequency");
/// Front damping per wheel (at the wheel), N s/m.
pub const DAMPING_FRONT: Preset = estimated(1770.0, "damping ratio 0.3 on the front quarter");
/// Rear damping per wheel (at the wheel), N s/m.
pub const DAMPING_REAR: Preset = estimated(1280.0, "damping ratio 0.3 on the rear quarter");
/// Front anti-roll bar roll stiffness, N m/rad.
pub const ARB_FRONT: Preset = estimated(
    12_000.0,
    "24.5 mm bar (published diameter, auto55.be), stiffness estimated",
);
/// Rear anti-roll bar roll stiffness, N m/rad (the twist beam's own roll stiffness).
pub const ARB_REAR: Preset = estimated(
    0.0,
    "twist-beam roll stiffness folded into the rear wheel rate",
);
/// Front axle cornering stiffness (both tyres), N/rad.
pub const CORNERING_FRONT: Preset = estimated(90_000.0, "effective axle value incl. compliance");
/// Rear axle cornering stiffness (both tyres), N/rad.
pub const CORNERING_REAR: Preset = estimated(95_000.0, "effective axle value incl. compliance");
/// Overall steering ratio.
pub const STEERING_RATIO: Preset =
    estimated(17.0, "16-18:1 for rack-and-pinion steering of the class");

/// Unsprung mass per front corner, kg.
pub const UNSPRUNG_FRONT: Preset = estimated(37.0, "35-40 kg per front corner");
/// Unsprung mass per rear corner, kg.
pub const UNSPRUNG_REAR: Preset = estimated(32.0, "30-35 kg per rear corner");
/// Seat cushion + seated driver mass on the seat spring, kg.
pub const SEAT_MASS: Preset = estimated(
    60.0,
    "driver's trunk and cushion carried by the seat spring",
);
/// Seat position ahead of the sprung CG, m.
pub const SEAT_X: Preset = estimated(
    0.10,
    "front seat just ahead of the CG of a B-segment saloon",
);
/// Seat position left of the sprung CG, m (left-hand drive).
pub const SEAT_Y: Preset = estimated(0.35, "left-hand-drive driver seat");
/// Seat stiffness, N/m.
pub const SEAT_STIFFNESS: Preset = estimated(38_000.0, "4 Hz seat mode with 60 kg");
/// Seat damping, N s/m.
pub const SEAT_DAMPING: Preset = estimated(900.0, "damping ratio 0.3 of the seat mode");
/// Sprung pitch inertia, kg m².
pub const PITCH_INERTIA: Preset = estimated(1700.0, "pitch radius of gyration about 1.2 m");
/// Knuckle + wheel inertia about the longitudinal axis, kg m².
pub const WHEEL_ROLL_INERTIA: Preset =
    estimated(0.4, "15 kg wheel and tyre about a diameter, plus knuckle");
/// Loaded wheel radius, m.
pub const WHEEL_RADIUS: Preset = estimated(0.295, "185/65 R15 loaded (0.311 m unloaded)");

/// Macpherson λ_A = |OW|, m (Hurel et al. 2013 planar geometry, used as the Logan front geometry).
pub const LAMBDA_A: Preset = estimated(0.256_316, "Hurel et al. 2013 hardpoints O, W");
/// Macpherson λ_B = |OF|, m.
pub const LAMBDA_B: Preset = estimated(0.592_318, "Hurel et al. 2013 hardpoints O, F");
/// Macpherson Φ, angle of OF to the y axis, rad.
pub const PHI: Preset = estimated(1.388_466, "Hurel et al. 2013 hardpoints: 79.55 deg");
/// Macpherson Ω0, static arm angle, rad.
pub const OMEGA0: Preset = estimated(-0.239_490, "Hurel et al. 2013 hardpoints: -13.72 deg");
/// Knuckle lever λ_C = |WC|, m.
pub const LAMBDA_C: Preset = estimated(0.151_494, "Hurel et al. 2013 hardpoints W, C");
/// Knuckle angle κ between WF and WC, rad.
pub const KNUCKLE_ANGLE: Preset = estimated(1.165_212, "Hurel et al. 2013 hardpoints: 66.76 deg");
/// Strut spring stiffness along the strut, N/m.
pub const STRUT_STIFFNESS: Preset = estimated(
    35_300.0,
    "25.6 kN/m wheel rate over motion ratio 0.852 squared",
);
/// Strut damping along the strut, N s/m.
pub const STRUT_DAMPING: Preset = estimated(
    2_440.0,
    "1770 N s/m at the wheel over motion ratio 0.852 squared",
);
/// Tyre vertical stiffness, N/m.
pub const TYRE_STIFFNESS: Preset = estimated(200_000.0, "180-220 kN/m for 185/65 R15");
/// Tyre vertical damping, N s/m.
pub const TYRE_DAMPING: Preset =
    estimated(150.0, "small tyre damping, typical for passenger tyres");
/// Front cornering stiffness per tyre, N/rad.
pub const CORNERING_FRONT_TYRE: Preset =
    estimated(45_000.0, "half the 90 kN/rad effective axle value");
/// Rear cornering stiffness per tyre, N/rad.
pub const CORNERING_REAR_TYRE: Preset =
    estimated(47_500.0, "half the 95 kN/rad effective axle value");
/// Load sensitivity of the cornering stiffness.
pub const LOAD_SENSITIVITY: Preset =
    estimated(0.3, "degressive cornering stiffness of passenger tyres");
/// Camber stiffness per tyre, N/rad.
pub const CAMBER_STIFFNESS: Preset =
    estimated(3_000.0, "about a fifteenth of the cornering stiffness");
/// Tyre-road friction coefficient (dry asphalt).
pub const FRICTION: Preset = estimated(1.0, "dry asphalt");
/// Magic Formula shape factor C for lateral force.
pub const MF_SHAPE: Preset = estimated(
    1.3,
    "the usual lateral-force shape factor, Bakker & Pacejka 1989",
);
/// Magic Formula curvature factor E.
pub const MF_CURVATURE: Preset = estimated(-0.5, "moderate fall-off beyond the peak");
/// Pneumatic trail, m.
pub const PNEUMATIC_TRAIL: Preset = estimated(0.03, "20-40 mm at small slip");
/// Kingpin inclination, rad.
pub const KINGPIN_INCLINATION: Preset =
    estimated(0.218_166, "12.5 deg, within 12-13 deg for the class");
/// Caster angle, rad.
pub const CASTER: Preset = estimated(0.034_907, "2 deg, within 1.5-2.5 deg for the class");
/// Caster trail at the ground, m.
pub const CASTER_TRAIL: Preset = estimated(0.018, "15-25 mm");
/// Scrub radius, m.
pub const SCRUB_RADIUS: Preset = estimated(0.008, "small positive scrub (<= 10 mm)");
/// Ackermann fraction.
pub const ACKERMANN: Preset = estimated(0.6, "partial Ackermann, common on passenger cars");
/// Steering inertia at the wheel, kg m².
pub const STEERING_INERTIA: Preset = estimated(
    0.05,
    "wheel + column 0.04 kg m² plus reflected rack and road wheels",
);
/// Steering damping at the wheel, N m s/rad.
pub const STEERING_DAMPING: Preset = estimated(0.2, "column damping");
/// Steering Coulomb friction at the wheel, N m.
pub const STEERING_FRICTION: Preset =
    estimated(1.2, "rack friction ~150 N at a 7 mm pinion radius");

/// The linear 3-DOF oracle's parameters for the Logan preset (axle cornering stiffnesses, no roll
/// steer, camber thrust or overturning terms).
pub fn linear_handling() -> crate::model::linear_handling::LinearParams {
    crate::model::linear_handling::LinearParams {
        mass: MASS.value,
        sprung_mass: SPRUNG_MASS.value,
        wheelbase: WHEELBASE.value,
        cg_to_front: CG_TO_FRONT.value,
        roll_arm: ROLL_ARM.value,
        yaw_inertia: YAW_INERTIA.value,
        roll_inertia: ROLL_INERTIA.value,
        roll_yaw_product: 0.0,
        track_front: TRACK_FRONT.value,
        track_rear: TRACK_REAR.value,
        wheel_rate_front: WHEEL_RATE_FRONT.value,
        wheel_rate_rear: WHEEL_RATE_REAR.value,
        damping_front: DAMPING_FRONT.value,
        damping_rear: DAMPING_REAR.value,
        arb_front: ARB_FRONT.value,
        arb_rear: ARB_REAR.value,
        cornering_front: CORNERING_FRONT.value,
        cornering_rear: CORNERING_REAR.value,
        roll_steer_front: 0.0,
        roll_steer_rear: 0.0,
        roll_rate_slip_front: 0.0,
        roll_rate_slip_rear: 0.0,
        camber_thrust_front: 0.0,
        camber_thrust_rear: 0.0,
        overturning_front: 0.0,
        overturning_rear: 0.0,
    }
}
