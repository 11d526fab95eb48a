//! The default vehicle: Renault Logan I (2004–2012), in one place. Every value says whether it is
//! published or an engineering estimate, and where it comes from (`shared/reference/vehicle-notes.md`
//! §2). None of these is the seed paper's own value: its parameter table is not available.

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
pub const MASS: Preset = estimated(
    1250.0,
    "curb 1090-1165 kg plus driver and kit, vehicle-notes §2",
);
/// Sprung mass, kg.
pub const SPRUNG_MASS: Preset = estimated(
    1110.0,
    "test mass less ~35 kg unsprung per corner, vehicle-notes §2",
);
/// Wheelbase, m.
pub const WHEELBASE: Preset = published(2.630, "saloon wheelbase 2630 mm, vehicle-notes §2");
/// CG to front axle, m (61 % static load on the front axle).
pub const CG_TO_FRONT: Preset = estimated(1.026, "61 % front static load, vehicle-notes §2");
/// CG height above ground, m.
pub const CG_HEIGHT: Preset = estimated(0.55, "0.52-0.57 m for the class, vehicle-notes §2");
/// Sprung-mass CG height above the roll axis, m.
pub const ROLL_ARM: Preset = estimated(0.45, "vehicle-notes §2");
/// Yaw inertia, kg m².
pub const YAW_INERTIA: Preset = estimated(2000.0, "about m·a·b, vehicle-notes §2");
/// Sprung-mass roll inertia about its CG, kg m².
pub const ROLL_INERTIA: Preset = estimated(400.0, "vehicle-notes §2");
/// Front track, m.
pub const TRACK_FRONT: Preset = published(1.466, "14-inch wheels, DESIGN §3.5 / vehicle-notes §2");
/// Rear track, m.
pub const TRACK_REAR: Preset = published(1.456, "14-inch wheels, DESIGN §3.5 / vehicle-notes §2");
/// Front wheel rate per wheel, N/m.
pub const WHEEL_RATE_FRONT: Preset =
    estimated(25_600.0, "1.3 Hz front ride frequency, vehicle-notes §2");
/// Rear wheel rate per wheel, N/m.
pub const WHEEL_RATE_REAR: Preset =
    estimated(21_000.0, "1.5 Hz rear ride frequency, vehicle-notes §2");
/// Front damping per wheel (at the wheel), N s/m.
pub const DAMPING_FRONT: Preset = estimated(
    1770.0,
    "damping ratio 0.3 on the front quarter, vehicle-notes §2",
);
/// Rear damping per wheel (at the wheel), N s/m.
pub const DAMPING_REAR: Preset = estimated(
    1280.0,
    "damping ratio 0.3 on the rear quarter, vehicle-notes §2",
);
/// Front anti-roll bar roll stiffness, N m/rad.
pub const ARB_FRONT: Preset = estimated(
    12_000.0,
    "24.5 mm bar (published diameter), stiffness estimated",
);
/// Rear anti-roll bar roll stiffness, N m/rad (the twist beam's own roll stiffness).
pub const ARB_REAR: Preset = estimated(
    0.0,
    "twist-beam roll stiffness folded into the rear wheel rate",
);
/// Front axle cornering stiffness (both tyres), N/rad.
pub const CORNERING_FRONT: Preset = estimated(
    90_000.0,
    "effective axle value incl. compliance, vehicle-notes §2",
);
/// Rear axle cornering stiffness (both tyres), N/rad.
pub const CORNERING_REAR: Preset = estimated(
    95_000.0,
    "effective axle value incl. compliance, vehicle-notes §2",
);
/// Overall steering ratio.
pub const STEERING_RATIO: Preset = estimated(17.0, "16-18:1 rack and pinion, DESIGN §3.5");
