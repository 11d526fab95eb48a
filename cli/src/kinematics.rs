//! `kingpin kinematics`: the front axle's kinematics-and-compliance analysis of the kingpin car with
//! `--set` parameters, against the baseline (the `--vehicle` file's car, else the FMU's start
//! values): the kinematic half (`kingpin::model::kinematics`) as one CSV and one SVG of rig curves,
//! the compliance half (`kingpin::model::compliance_rig`) through `kinematics_compliance`.

use std::path::PathBuf;

use anyhow::{Context, Result, anyhow};
use kingpin::model::kinematics::{Reading, Rig, Sweep, Test, analyse, summary};
use optimise::study::start_value::SetValue;

use crate::{kinematics_compliance, rig_files};

/// `kingpin kinematics` arguments.
#[derive(clap::Args)]
pub struct Args {
    /// A Real parameter of the kingpin FMU, NAME=VALUE (repeatable): a number in the variable's
    /// unit or a quantity with a unit as study files write it, e.g.
    /// `--set "suspension.fl.tierod_outer.z=267 mm"`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// A vehicle file (TOML of the FMU's parameters by name, read as `--set` reads them): the baseline car,
    /// design's before `--set`.
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// Output folder for kinematics.csv and kinematics.svg.
    #[arg(long, default_value = "target/kinematics")]
    pub out: PathBuf,
    /// The parallel-travel sweep, MIN:MAX:STEP in mm of wheel-centre travel (default -80:80:5).
    #[arg(long, value_name = "MIN:MAX:STEP", allow_hyphen_values = true)]
    pub travel: Option<String>,
    /// The roll sweep, MIN:MAX:STEP in degrees of body roll (default -4:4:0.25).
    #[arg(long, value_name = "MIN:MAX:STEP", allow_hyphen_values = true)]
    pub roll: Option<String>,
    /// The steering sweep, MIN:MAX:STEP in degrees of steering-wheel angle, within the lock
    /// (default: lock to lock in 41 points).
    #[arg(long, value_name = "MIN:MAX:STEP", allow_hyphen_values = true)]
    pub steer: Option<String>,
}

/// A sweep `MIN:MAX:STEP` given as `option` in `unit` (`factor` display units per SI unit); the
/// rig checks its range.
fn sweep(option: &str, text: &str, unit: &str, factor: f64) -> Result<Sweep> {
    let parts: Vec<&str> = text.split(':').collect();
    let numbers: Vec<f64> = parts
        .iter()
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| anyhow!("{option} {text}: MIN:MAX:STEP, three numbers in {unit}"))?;
    let [min, max, step] = numbers[..] else {
        return Err(anyhow!(
            "{option} {text}: MIN:MAX:STEP, three numbers in {unit}"
        ));
    };
    let sweep = Sweep {
        min: min / factor,
        max: max / factor,
        step: step / factor,
    };
    sweep.check(&format!("{option} {text}"), unit, factor)?;
    Ok(sweep)
}

/// The rig's sweeps from the arguments, the defaults where none is given.
pub fn rig(args: &Args) -> Result<Rig> {
    let mut rig = Rig::default();
    if let Some(t) = &args.travel {
        rig.travel = sweep("--travel", t, "mm", 1e3)?;
    }
    if let Some(t) = &args.roll {
        rig.roll = sweep("--roll", t, "deg", DEG)?;
    }
    if let Some(t) = &args.steer {
        rig.steer = Some(sweep("--steer", t, "deg", DEG)?);
    }
    Ok(rig)
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// One column of the table: its header (with the unit) and how to read it off a reading.
type Column = rig_files::Column<Reading>;

/// Every quantity, in display units; one list for the CSV and the plots.
pub const COLUMNS: &[Column] = &[
    ("travel_fl [mm]", |r| r.travel[0] * 1e3),
    ("travel_fr [mm]", |r| r.travel[1] * 1e3),
    ("toe_fl [deg]", |r| r.toe[0] * DEG),
    ("toe_fr [deg]", |r| r.toe[1] * DEG),
    ("camber_fl [deg]", |r| r.camber[0] * DEG),
    ("camber_fr [deg]", |r| r.camber[1] * DEG),
    ("camber_ground_fl [deg]", |r| r.camber_ground[0] * DEG),
    ("camber_ground_fr [deg]", |r| r.camber_ground[1] * DEG),
    ("caster_fl [deg]", |r| r.caster[0] * DEG),
    ("caster_fr [deg]", |r| r.caster[1] * DEG),
    ("inclination_fl [deg]", |r| r.inclination[0] * DEG),
    ("inclination_fr [deg]", |r| r.inclination[1] * DEG),
    ("scrub_fl [mm]", |r| r.scrub[0] * 1e3),
    ("scrub_fr [mm]", |r| r.scrub[1] * 1e3),
    ("trail_fl [mm]", |r| r.trail[0] * 1e3),
    ("trail_fr [mm]", |r| r.trail[1] * 1e3),
    ("track_change_fl [mm]", |r| r.track[0] * 1e3),
    ("track_change_fr [mm]", |r| r.track[1] * 1e3),
    ("recession_fl [mm]", |r| r.recession[0] * 1e3),
    ("recession_fr [mm]", |r| r.recession[1] * 1e3),
    ("anti_dive_fl [%]", |r| r.anti_dive[0]),
    ("anti_dive_fr [%]", |r| r.anti_dive[1]),
    ("anti_lift_fl [%]", |r| r.anti_lift[0]),
    ("anti_lift_fr [%]", |r| r.anti_lift[1]),
    ("roll_centre_front [mm]", |r| r.roll_centre_front * 1e3),
    ("roll_centre_rear [mm]", |r| r.roll_centre_rear * 1e3),
    ("roll_centre_lateral_front [mm]", |r| {
        r.roll_centre_lateral * 1e3
    }),
    ("roll_stiffness_front_total [N m/deg]", |r| {
        r.roll_stiffness / DEG
    }),
    ("roll_stiffness_front_bar [N m/deg]", |r| {
        r.bar_roll_stiffness / DEG
    }),
    ("roll_stiffness_front_bar_share [%]", |r| {
        100.0 * r.bar_roll_stiffness / r.roll_stiffness
    }),
    ("wheel_rate_fl [N/mm]", |r| r.wheel_rate[0] * 1e-3),
    ("wheel_rate_fr [N/mm]", |r| r.wheel_rate[1] * 1e-3),
    ("motion_ratio_fl", |r| r.motion_ratio[0]),
    ("motion_ratio_fr", |r| r.motion_ratio[1]),
    ("bump_steer_fl [deg/100mm]", |r| r.bump_steer[0] * DEG * 0.1),
    ("bump_steer_fr [deg/100mm]", |r| r.bump_steer[1] * DEG * 0.1),
    ("roll_steer_fl [deg/deg]", |r| r.roll_steer[0]),
    ("roll_steer_fr [deg/deg]", |r| r.roll_steer[1]),
    ("ratio_fl", |r| r.ratio[0]),
    ("ratio_fr", |r| r.ratio[1]),
    ("ackermann [%]", |r| r.ackermann),
    ("ackermann_error [deg]", |r| r.ackermann_error * DEG),
];

/// The test's input in display units, with its label.
fn input(r: &Reading) -> (f64, &'static str) {
    (input_value(r), input_label(r.test))
}

/// The reading's input in display units.
pub fn input_value(r: &Reading) -> f64 {
    match r.test {
        Test::ParallelTravel => r.input * 1e3,
        Test::Roll | Test::Steer => r.input * DEG,
    }
}

/// The label (with unit) of a test's input.
pub fn input_label(test: Test) -> &'static str {
    match test {
        Test::ParallelTravel => "wheel travel [mm]",
        Test::Roll => "body roll [deg]",
        Test::Steer => "steering-wheel angle [deg]",
    }
}

/// The column called `name`.
pub fn column(name: &str) -> Option<fn(&Reading) -> f64> {
    COLUMNS.iter().find(|c| c.0 == name).map(|c| c.1)
}

/// `NAME=VALUE` assignments given as `field` (`--set`, a vehicle file), read as every command reads
/// them (units, close matches, ranges), for the Real parameters the rig's car is built from.
fn parse(set: &[String], field: &str) -> Result<Vec<(String, f64)>> {
    let md = fmi::model_description::from_info(&kingpin::fmu::model_info(), "");
    let mut values = Vec::new();
    for a in set {
        let (name, value) = optimise::study::start_value::assignment(&md, a, field)?;
        let input = md
            .variable(&name)
            .is_some_and(|v| v.causality == fmi::variables::Causality::Input);
        match value {
            // An input (the speed, the steering wheel) drives a run; the quasi-static rig has none.
            _ if input => eprintln!("{field} {name}: an input, which the rig does not read"),
            SetValue::Real(_, v) => values.push((name, v)),
            _ => {
                return Err(anyhow!(
                    "{field} {name}: the rig reads Real parameters; {name} is {}",
                    md.variable(&name).map_or("not one", |v| v.type_name())
                ));
            }
        }
    }
    Ok(values)
}

/// Run the analysis for the design and the baseline and write the files.
pub fn run(args: &Args) -> Result<()> {
    let car = match &args.vehicle {
        Some(path) => {
            let assignments: Vec<String> = crate::vehicle_file::read(path)?
                .iter()
                .map(|(name, value)| format!("{name}={}", crate::vehicle_file::assignment(value)))
                .collect();
            parse(&assignments, &format!("--vehicle {}:", path.display()))?
        }
        None => Vec::new(),
    };
    let baseline = match &args.vehicle {
        Some(path) => kingpin::fmu::vehicle_with(&car)
            .map_err(|e| anyhow!("--vehicle {}: {e}", path.display()))?,
        None => kingpin::fmu::default_vehicle(),
    };
    let mut values = car;
    values.extend(parse(&args.set, "--set")?);
    let design_car = kingpin::fmu::vehicle_with(&values).map_err(|e| anyhow!("--set {e}"))?;
    let rig = rig(args)?;
    let design = analyse(&design_car, &rig).map_err(|e| anyhow!("the design: {e}"))?;
    let base = analyse(&baseline, &rig).map_err(|e| anyhow!("the baseline: {e}"))?;
    let design_c = kinematics_compliance::Car::of(&design_car)
        .map_err(|e| anyhow!("the design's compliance: {e}"))?;
    let base_c = kinematics_compliance::Car::of(&baseline)
        .map_err(|e| anyhow!("the baseline's compliance: {e}"))?;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    rig_files::write_csv(&args.out.join("kinematics.csv"), COLUMNS, &design, &base)?;
    rig_files::write_svg(
        &args.out.join("kinematics.svg"),
        CHARTS,
        COLUMNS,
        &design,
        &base,
    )?;
    let kinematic = rig_files::write_figures(
        &args.out.join("kinematics_summary.csv"),
        ("kinematics at the design position", "figure"),
        &summary(&design_car).map_err(|e| anyhow!("the design's summary: {e}"))?,
        &summary(&baseline).map_err(|e| anyhow!("the baseline's summary: {e}"))?,
    )?;
    let compliance = kinematics_compliance::write(&args.out, &design_c, &base_c)?;
    let named = args.vehicle.as_ref().map_or_else(
        || "the FMU's start values".to_string(),
        |p| p.display().to_string(),
    );
    say!(
        "{kinematic}\n{compliance}wrote kinematics.csv, kinematics_summary.csv, kinematics.svg, \
         compliance.csv, compliance_gradients.csv, compliance_matrix.csv and compliance.svg in {} \
         (baseline: {named})",
        args.out.display()
    )
}

/// The rig curves: each chart one quantity against one test's input, the design's front-left and
/// front-right lines (or one quantity, the second name empty) against the baseline's.
pub const CHARTS: &[(Test, &str, &str, &str)] = &[
    (
        Test::ParallelTravel,
        "Toe in parallel travel (bump steer)",
        "toe_fl [deg]",
        "toe_fr [deg]",
    ),
    (
        Test::ParallelTravel,
        "Camber in parallel travel",
        "camber_fl [deg]",
        "camber_fr [deg]",
    ),
    (
        Test::ParallelTravel,
        "Track change in parallel travel",
        "track_change_fl [mm]",
        "track_change_fr [mm]",
    ),
    (
        Test::ParallelTravel,
        "Wheel-centre recession in parallel travel (forward positive)",
        "recession_fl [mm]",
        "recession_fr [mm]",
    ),
    (
        Test::ParallelTravel,
        "Anti-dive in parallel travel",
        "anti_dive_fl [%]",
        "anti_dive_fr [%]",
    ),
    (
        Test::ParallelTravel,
        "Caster in parallel travel",
        "caster_fl [deg]",
        "caster_fr [deg]",
    ),
    (
        Test::ParallelTravel,
        "Kingpin inclination in parallel travel",
        "inclination_fl [deg]",
        "inclination_fr [deg]",
    ),
    (
        Test::ParallelTravel,
        "Scrub radius in parallel travel",
        "scrub_fl [mm]",
        "scrub_fr [mm]",
    ),
    (
        Test::ParallelTravel,
        "Caster trail in parallel travel",
        "trail_fl [mm]",
        "trail_fr [mm]",
    ),
    (
        Test::ParallelTravel,
        "Wheel rate in parallel travel",
        "wheel_rate_fl [N/mm]",
        "wheel_rate_fr [N/mm]",
    ),
    (
        Test::ParallelTravel,
        "Spring motion ratio in parallel travel",
        "motion_ratio_fl",
        "motion_ratio_fr",
    ),
    (
        Test::ParallelTravel,
        "Roll-centre heights in parallel travel",
        "roll_centre_front [mm]",
        "roll_centre_rear [mm]",
    ),
    (
        Test::Roll,
        "Toe in roll (roll steer)",
        "toe_fl [deg]",
        "toe_fr [deg]",
    ),
    (
        Test::Roll,
        "Camber in roll, against the body",
        "camber_fl [deg]",
        "camber_fr [deg]",
    ),
    (
        Test::Roll,
        "Camber in roll, against the ground",
        "camber_ground_fl [deg]",
        "camber_ground_fr [deg]",
    ),
    (
        Test::Roll,
        "Roll-centre heights in roll",
        "roll_centre_front [mm]",
        "roll_centre_rear [mm]",
    ),
    (
        Test::Roll,
        "Front roll centre's lateral migration in roll (left positive)",
        "roll_centre_lateral_front [mm]",
        "",
    ),
    (
        Test::Roll,
        "Front roll stiffness and the anti-roll bar's part",
        "roll_stiffness_front_total [N m/deg]",
        "roll_stiffness_front_bar [N m/deg]",
    ),
    (
        Test::Steer,
        "Ackermann percentage over the steer range",
        "ackermann [%]",
        "",
    ),
    (
        Test::Steer,
        "Ackermann error of the outer wheel",
        "ackermann_error [deg]",
        "",
    ),
    (
        Test::Steer,
        "Overall ratio over the steer range",
        "ratio_fl",
        "ratio_fr",
    ),
    (
        Test::Steer,
        "Camber from steer",
        "camber_fl [deg]",
        "camber_fr [deg]",
    ),
    (
        Test::Steer,
        "Caster against steer",
        "caster_fl [deg]",
        "caster_fr [deg]",
    ),
    (
        Test::Steer,
        "Kingpin inclination against steer",
        "inclination_fl [deg]",
        "inclination_fr [deg]",
    ),
    (
        Test::Steer,
        "Scrub radius against steer",
        "scrub_fl [mm]",
        "scrub_fr [mm]",
    ),
];

impl rig_files::RigReading for Reading {
    type Test = Test;
    fn test(&self) -> Test {
        self.test
    }
    fn test_name(&self) -> &'static str {
        self.test.name()
    }
    fn input(&self) -> (f64, &'static str) {
        input(self)
    }
}
