//! The `fmi` crate's own tiny test model (as the Reference FMUs have Dahlquist and BouncingBall): a
//! mass on a spring and damper, m ẍ + c ẋ + k x = F(t), whose closed-form response checks the export
//! layer, the importer and the optimiser without the vehicle model.
//!
//! F(t) is chosen by the `excitation` Enumeration: `free` (no force, released from
//! `initial_position`), `step` (`step_force` from `step_time` on) or `input` (the `force` input, held
//! over each communication step); `hang` never returns from fmi2DoStep once `step_time` is reached,
//! to test an importer's watchdog. RK4 sub-steps of at most 1 ms, the step time hit exactly; |x| above
//! 1000 m or a non-finite state is a divergence (fmi2Discard), which negative damping provokes.
//!
//! [`fmu`] builds this crate's cdylib with cargo and packages it as `oscillator.fmu`, for tests.

use std::path::PathBuf;

use fmi::export::{Model, StepFailure, Store, sub_steps};
use fmi::variables::{
    Causality, DefaultExperiment, EnumerationType, Initial, Kind, ModelInfo, Unit, Variability,
    Variable,
};
use serde::{Deserialize, Serialize};

/// The Real variables; the discriminant is the value reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum R {
    Time,
    Mass,
    Stiffness,
    Damping,
    InitialPosition,
    StepForce,
    StepTime,
    Force,
    Position,
    Velocity,
    Acceleration,
    AppliedForce,
    TransmittedForce,
}

/// Value reference of the `excitation` Enumeration (Integer space).
pub const EXCITATION: u32 = 0;
/// `excitation` items.
pub const FREE: i32 = 1;
/// A force step.
pub const STEP: i32 = 2;
/// The `force` input.
pub const INPUT: i32 = 3;
/// Never return from fmi2DoStep once the step time is reached (to test importers' watchdogs).
pub const HANG: i32 = 4;

fn real(
    vr: R,
    name: &str,
    (causality, variability): (Causality, Variability),
    start: Option<f64>,
    (min, max): (f64, f64),
    unit: &str,
    description: &str,
) -> Variable {
    Variable::real(
        name,
        vr as u32,
        (causality, variability),
        start,
        (min, max),
        (unit, ""),
        description.into(),
    )
}

/// The oscillator's description.
pub fn model_info() -> ModelInfo {
    use Causality::{Independent, Input, Output, Parameter};
    use Variability::{Continuous, Fixed, Tunable};
    let inf = f64::INFINITY;
    let unit = |name: &str, base: [i32; 8]| Unit {
        name: name.into(),
        base,
        display: Vec::new(),
    };
    let mut variables = vec![
        real(
            R::Time,
            "time",
            (Independent, Continuous),
            None,
            (-inf, inf),
            "s",
            "Simulation time",
        ),
        real(
            R::Mass,
            "mass",
            (Parameter, Tunable),
            Some(1.0),
            (1e-3, 1e4),
            "kg",
            "Mass m",
        ),
        real(
            R::Stiffness,
            "stiffness",
            (Parameter, Fixed),
            Some(100.0),
            (0.0, 1e8),
            "N/m",
            "Spring stiffness k",
        ),
        real(
            R::Damping,
            "damping",
            (Parameter, Fixed),
            Some(2.0),
            (-1e3, 1e6),
            "N.s/m",
            "Damping c (negative: unstable)",
        ),
        real(
            R::InitialPosition,
            "initial_position",
            (Parameter, Fixed),
            Some(1.0),
            (-10.0, 10.0),
            "m",
            "Position x(0) (velocity 0)",
        ),
        real(
            R::StepForce,
            "step_force",
            (Parameter, Fixed),
            Some(10.0),
            (-1e6, 1e6),
            "N",
            "Force of the step excitation",
        ),
        real(
            R::StepTime,
            "step_time",
            (Parameter, Fixed),
            Some(0.5),
            (0.0, 1e6),
            "s",
            "When the step force starts",
        ),
        real(
            R::Force,
            "force",
            (Input, Continuous),
            Some(0.0),
            (-1e6, 1e6),
            "N",
            "External force (excitation = input)",
        ),
        real(
            R::Position,
            "position",
            (Output, Continuous),
            None,
            (-inf, inf),
            "m",
            "Position x",
        ),
        real(
            R::Velocity,
            "velocity",
            (Output, Continuous),
            None,
            (-inf, inf),
            "m/s",
            "Velocity",
        ),
        real(
            R::Acceleration,
            "acceleration",
            (Output, Continuous),
            None,
            (-inf, inf),
            "m/s2",
            "Acceleration",
        ),
        real(
            R::AppliedForce,
            "applied_force",
            (Output, Continuous),
            None,
            (-inf, inf),
            "N",
            "The excitation force F(t)",
        ),
        real(
            R::TransmittedForce,
            "transmitted_force",
            (Output, Continuous),
            None,
            (-inf, inf),
            "N",
            "Force into the ground k x + c v",
        ),
    ];
    variables.push(Variable {
        name: "excitation".into(),
        vr: EXCITATION,
        causality: Parameter,
        variability: Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Enumeration {
            declared_type: "Excitation".into(),
            start: Some(FREE),
        },
        description: "What drives the mass".into(),
    });
    ModelInfo {
        model_name: "oscillator".into(),
        model_identifier: "oscillator".into(),
        description: "Mass-spring-damper test model of the fmi crate".into(),
        author: "kingpin developers".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: format!("fmi-oscillator {}", env!("CARGO_PKG_VERSION")),
        units: vec![
            unit("s", [0, 0, 1, 0, 0, 0, 0, 0]),
            unit("kg", [1, 0, 0, 0, 0, 0, 0, 0]),
            unit("m", [0, 1, 0, 0, 0, 0, 0, 0]),
            unit("m/s", [0, 1, -1, 0, 0, 0, 0, 0]),
            unit("m/s2", [0, 1, -2, 0, 0, 0, 0, 0]),
            unit("N", [1, 1, -2, 0, 0, 0, 0, 0]),
            unit("N/m", [1, 0, -2, 0, 0, 0, 0, 0]),
            unit("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0]),
        ],
        enumerations: vec![EnumerationType {
            name: "Excitation".into(),
            items: vec![
                ("free".into(), FREE, "Released from initial_position".into()),
                ("step".into(), STEP, "step_force from step_time on".into()),
                ("input".into(), INPUT, "The force input".into()),
                (
                    "hang".into(),
                    HANG,
                    "Never returns from fmi2DoStep once step_time is reached (for testing watchdogs)"
                        .into(),
                ),
            ],
        }],
        log_categories: Vec::new(),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 3.0,
            step_size: 0.01,
            tolerance: 1e-6,
        },
        variables,
    }
}

/// The oscillator: position and velocity.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Oscillator {
    x: [f64; 2],
}

/// Internal step, s.
const DT: f64 = 1e-3;

fn force(store: &Store, t: f64) -> f64 {
    let r = |v: R| store.real[v as usize];
    match store.integer[EXCITATION as usize] {
        STEP if t >= r(R::StepTime) => r(R::StepForce),
        INPUT => r(R::Force),
        _ => 0.0,
    }
}

fn acceleration(store: &Store, f: f64, x: [f64; 2]) -> f64 {
    let r = |v: R| store.real[v as usize];
    (f - r(R::Damping) * x[1] - r(R::Stiffness) * x[0]) / r(R::Mass)
}

impl Oscillator {
    fn write_outputs(&self, store: &mut Store, t: f64) {
        let [x, v] = self.x;
        let (k, c) = (
            store.real[R::Stiffness as usize],
            store.real[R::Damping as usize],
        );
        let f = force(store, t);
        let a = acceleration(store, f, self.x);
        let out = &mut store.real;
        out[R::Position as usize] = x;
        out[R::Velocity as usize] = v;
        out[R::Acceleration as usize] = a;
        out[R::AppliedForce as usize] = f;
        out[R::TransmittedForce as usize] = k * x + c * v;
    }

    /// One RK4 step of `[x, v]` by `h` under the constant force `force` (F(t) is piecewise
    /// constant: the pieces end where it jumps).
    fn rk4(store: &Store, force: f64, x: [f64; 2], h: f64) -> [f64; 2] {
        let f = |x: [f64; 2]| [x[1], acceleration(store, force, x)];
        let add = |x: [f64; 2], k: [f64; 2], s: f64| [x[0] + s * k[0], x[1] + s * k[1]];
        let k1 = f(x);
        let k2 = f(add(x, k1, h / 2.0));
        let k3 = f(add(x, k2, h / 2.0));
        let k4 = f(add(x, k3, h));
        [
            x[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            x[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
        ]
    }
}

impl Model for Oscillator {
    fn info() -> ModelInfo {
        model_info()
    }

    fn new() -> Self {
        Oscillator::default()
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), String> {
        self.x = [store.real[R::InitialPosition as usize], 0.0];
        store.parameters_changed = false;
        self.write_outputs(store, start_time);
        Ok(())
    }

    fn step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), StepFailure> {
        store.parameters_changed = false;
        let step_time = store.real[R::StepTime as usize];
        if store.integer[EXCITATION as usize] == HANG && t + h >= step_time {
            // An FMU stuck in an endless loop, as importers meet them.
            loop {
                std::thread::sleep(std::time::Duration::from_secs(1));
            }
        }
        for (ts, dt) in sub_steps(t, h, DT) {
            // The force step is a discontinuity: integrate up to it and from it, never across.
            let pieces = if ts < step_time && step_time < ts + dt {
                vec![(ts, step_time - ts), (step_time, ts + dt - step_time)]
            } else {
                vec![(ts, dt)]
            };
            for (s, d) in pieces {
                let next = Oscillator::rk4(store, force(store, s), self.x, d);
                if !next.iter().all(|v| v.is_finite()) || next[0].abs() > 1e3 {
                    self.write_outputs(store, s);
                    return Err(StepFailure::Diverged {
                        last_time: s,
                        reason: format!("position {} m left ±1000 m at t = {s} s", next[0]),
                    });
                }
                self.x = next;
            }
        }
        self.write_outputs(store, t + h);
        Ok(())
    }
}

fmi::export_fmu!(crate::Oscillator);

/// Build this crate's cdylib with cargo (release when the caller is a release build) and package
/// it as `target/<profile>/test-fmu/<pid>/oscillator.fmu`, once per process (test binaries and
/// doctests run in parallel processes, each with its own copy); returns the `.fmu`'s path.
pub fn fmu() -> Result<PathBuf, String> {
    static FMU: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    FMU.get_or_init(build_and_package).clone()
}

fn build_and_package() -> Result<PathBuf, String> {
    let release = !cfg!(debug_assertions);
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../target")));
    let profile = if release { "release" } else { "debug" };
    let mut build =
        std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    build
        .args(["build", "--quiet", "-p", "fmi-oscillator", "--lib"])
        .current_dir(env!("CARGO_MANIFEST_DIR"));
    if release {
        build.arg("--release");
    }
    let status = build
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build -p fmi-oscillator failed ({status})"));
    }
    let dir = target.join(profile);
    let out = dir
        .join("test-fmu")
        .join(std::process::id().to_string())
        .join("oscillator.fmu");
    fmi::package::package(
        &model_info(),
        &dir.join("liboscillator.so"),
        "",
        &out,
        fmi::FmiVersion::V2,
        None,
    )
    .map_err(|e| e.to_string())?;
    let three = out.with_file_name("oscillator-fmi3.fmu");
    fmi::package::package(
        &model_info(),
        &dir.join("liboscillator.so"),
        "",
        &three,
        fmi::FmiVersion::V3,
        None,
    )
    .map_err(|e| e.to_string())?;
    Ok(out)
}

/// The same library packaged as an FMI 3.0 FMU, `oscillator-fmi3.fmu` beside [`fmu`]'s.
pub fn fmu3() -> Result<PathBuf, String> {
    fmu().map(|p| p.with_file_name("oscillator-fmi3.fmu"))
}
