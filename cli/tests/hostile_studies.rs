//! `kingpin optimise` on hostile study files: each case breaks one field of a valid study and must be
//! refused before any simulation with exit code 2 and a message naming the field — never a panic, an
//! abort, a hang or a run that "succeeds" on nonsense. Valid edge cases must run.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod limited;

use std::path::{Path, PathBuf};
use std::process::Command;

/// A valid study; each case replaces one piece of it.
fn base() -> String {
    format!(
        r#"fmu = "{}"
seed = 7
[nsga2]
population = 8
generations = 2
crossover_probability = 0.9
crossover_eta = 20
mutation_eta = 20
[sampling]
method = "lhs"
samples = 2
common_random_numbers = "generation"
validation_samples = 2
[[design]]
name = "suspension.fl.static_camber"
min = "0 deg"
max = "3 deg"
[[uncertain]]
name = "vehicle.mass"
normal = {{ mean = 1250, sd = 40 }}
[[load_case]]
name = "step"
manoeuvre = "iso7401_step"
stop_time = 2
step = 0.01
set = {{ "vehicle.speed" = 20 }}
[[objective]]
load_case = "step"
output = "handling.yaw_rate"
reduce = "max_abs"
statistic = "mean"
sense = "min"
[[constraint]]
load_case = "step"
output = "handling.roll_angle"
reduce = "max_abs"
statistic = {{ quantile = 0.9 }}
max = 0.5
"#,
        common::fmu_path().display()
    )
}

/// (what, replace this, by this, a piece of the message); an empty "replace" appends.
type Case = (&'static str, &'static str, String, String);

fn case(what: &'static str, from: &'static str, to: &str, needle: &str) -> Case {
    (what, from, to.to_string(), needle.to_string())
}

/// What a count out of its range is refused with: a number of the field's type is named with its
/// range (`nsga2.population: 0 is not within …`, or `… = 0; …`), one the type cannot hold (a
/// negative or a huge count, a fraction) is quoted from its line.
fn within_or_typed(field: &str, key: &str, bad: &str) -> String {
    match bad.parse::<u64>() {
        Ok(_) => format!("{field}: {bad} "),
        Err(_) => format!("(the line reads: {key} = {bad})"),
    }
}

fn cases() -> Vec<Case> {
    let mut c: Vec<Case> = Vec::new();
    // [nsga2]
    for bad in ["0", "1", "3", "6", "-4", "10004", "4611686018427387904"] {
        c.push(case(
            "population",
            "population = 8",
            &format!("population = {bad}"),
            &within_or_typed("nsga2.population", "population", bad),
        ));
    }
    for bad in ["1e12", "\"eight\"", "8.5"] {
        c.push(case(
            "population type",
            "population = 8",
            &format!("population = {bad}"),
            &format!("(the line reads: population = {bad})"),
        ));
    }
    for bad in ["0", "-1", "100001", "1.5"] {
        c.push(case(
            "generations",
            "generations = 2",
            &format!("generations = {bad}"),
            &within_or_typed("nsga2.generations", "generations", bad),
        ));
    }
    c.push(case(
        "population × generations",
        "population = 8\ngenerations = 2",
        "population = 16\ngenerations = 100000",
        "nsga2: population × generations = 1600000 evaluations; at most",
    ));
    for bad in ["nan", "-0.5", "1.5", "inf", "-inf"] {
        c.push(case(
            "crossover probability",
            "crossover_probability = 0.9",
            &format!("crossover_probability = {bad}"),
            "nsga2.crossover_probability: ",
        ));
    }
    for (field, from) in [
        ("crossover_eta", "crossover_eta = 20"),
        ("mutation_eta", "mutation_eta = 20"),
    ] {
        for bad in ["nan", "-1", "inf", "\"high\""] {
            c.push(case(
                "eta",
                from,
                &format!("{field} = {bad}"),
                &if bad.starts_with('"') {
                    format!("(the line reads: {field} = {bad})")
                } else {
                    format!("nsga2.{field}: ")
                },
            ));
        }
    }
    for bad in [
        "[]",
        "[1.0, 2.0]",
        "[1.0, 2.0, 3.0]",
        "[nan]",
        "[inf]",
        "\"far\"",
    ] {
        c.push(case(
            "reference point",
            "mutation_eta = 20",
            &format!("mutation_eta = 20\nreference_point = {bad}"),
            &if bad.starts_with('"') {
                format!("(the line reads: reference_point = {bad})")
            } else {
                "nsga2.reference_point".to_string()
            },
        ));
    }
    c.push(case(
        "unknown nsga2 field",
        "mutation_eta = 20",
        "mutation_eta = 20\nelitism = true",
        "unknown field `elitism`, expected one of",
    ));
    // [sampling]
    for bad in ["0", "-1", "100001", "2.5"] {
        c.push(case(
            "samples",
            "samples = 2",
            &format!("samples = {bad}"),
            &within_or_typed("sampling.samples", "samples", bad),
        ));
    }
    for bad in ["0", "100001"] {
        c.push(case(
            "validation samples",
            "validation_samples = 2",
            &format!("validation_samples = {bad}"),
            &format!("sampling.validation_samples: {bad} is not within 1 … 100000"),
        ));
    }
    for bad in ["\"lhc\"", "\"\"", "3", "\"LHS\""] {
        c.push(case(
            "method",
            "method = \"lhs\"",
            &format!("method = {bad}"),
            &format!("(the line reads: method = {bad})"),
        ));
    }
    for bad in ["\"always\"", "\"\"", "true"] {
        c.push(case(
            "common random numbers",
            "common_random_numbers = \"generation\"",
            &format!("common_random_numbers = {bad}"),
            &format!("(the line reads: common_random_numbers = {bad})"),
        ));
    }
    c.push(case(
        "FMU runs",
        "population = 8\ngenerations = 2\ncrossover_probability = 0.9\ncrossover_eta = 20\nmutation_eta = 20\n[sampling]\nmethod = \"lhs\"\nsamples = 2",
        "population = 10000\ngenerations = 100\ncrossover_probability = 0.9\ncrossover_eta = 20\nmutation_eta = 20\n[sampling]\nmethod = \"lhs\"\nsamples = 100000",
        "FMU runs",
    ));
    // [[design]]
    let design = "name = \"suspension.fl.static_camber\"\nmin = \"0 deg\"\nmax = \"3 deg\"";
    for (what, to, needle) in [
        (
            "unknown",
            "name = \"suspension.fl.omega\"\nmin = 0\nmax = 1",
            "design[0].name",
        ),
        (
            "output",
            "name = \"handling.yaw_rate\"\nmin = 0\nmax = 1",
            "design[0].name",
        ),
        (
            "time",
            "name = \"time\"\nmin = 0\nmax = 1",
            "design[0].name",
        ),
        (
            "input",
            "name = \"steering.wheel_angle\"\nmin = 0\nmax = 1",
            "design[0].name",
        ),
        (
            "calculated",
            "name = \"vehicle.sprung_mass\"\nmin = 900\nmax = 1000",
            "design[0].name",
        ),
        (
            "integer",
            "name = \"road.seed\"\nmin = 1\nmax = 9",
            "design[0].name",
        ),
        (
            "enumeration",
            "name = \"manoeuvre\"\nmin = 1\nmax = 3",
            "design[0].name",
        ),
        (
            "empty name",
            "name = \"\"\nmin = 0\nmax = 1",
            "design[0].name",
        ),
        (
            "min above max",
            "name = \"suspension.fl.static_camber\"\nmin = \"3 deg\"\nmax = \"0 deg\"",
            "design[0] (suspension.fl.static_camber)",
        ),
        (
            "min equals max",
            "name = \"suspension.fl.static_camber\"\nmin = \"2 deg\"\nmax = \"2 deg\"",
            "design[0] (suspension.fl.static_camber)",
        ),
        (
            "nan",
            "name = \"suspension.fl.static_camber\"\nmin = nan\nmax = 0.1",
            "design[0] (suspension.fl.static_camber).min",
        ),
        (
            "inf",
            "name = \"suspension.fl.static_camber\"\nmin = 0\nmax = inf",
            "design[0] (suspension.fl.static_camber).max",
        ),
        (
            "outside the range",
            "name = \"suspension.fl.static_camber\"\nmin = \"0 deg\"\nmax = \"60 deg\"",
            "outside the variable's range",
        ),
        (
            "below the range",
            "name = \"suspension.fl.static_camber\"\nmin = \"-50 deg\"\nmax = \"0 deg\"",
            "outside the variable's range",
        ),
        (
            "unknown unit",
            "name = \"suspension.fl.static_camber\"\nmin = \"0 furlong\"\nmax = \"1 deg\"",
            "furlong",
        ),
        (
            "unit alone",
            "name = \"suspension.fl.static_camber\"\nmin = \"deg\"\nmax = \"1 deg\"",
            "design[0] (suspension.fl.static_camber).min",
        ),
        (
            "not a number",
            "name = \"suspension.fl.static_camber\"\nmin = \"zero\"\nmax = \"1 deg\"",
            "design[0] (suspension.fl.static_camber).min",
        ),
        (
            "a speed for an angle",
            "name = \"suspension.fl.static_camber\"\nmin = \"0 deg\"\nmax = \"80 km/h\"",
            "design[0] (suspension.fl.static_camber).max: \"km/h\" is not a unit of the variable's dimension: it needs a quantity in rad (deg, rad)",
        ),
        (
            "missing max",
            "name = \"suspension.fl.static_camber\"\nmin = 0",
            "max",
        ),
        (
            "unknown linked parameter",
            "name = \"suspension.fl.static_camber\"\nalso = [\"suspension.fr.omega\"]\nmin = \"0 deg\"\nmax = \"3 deg\"",
            "design[0].also[0]",
        ),
        (
            "linked to itself",
            "name = \"suspension.fl.static_camber\"\nalso = [\"suspension.fl.static_camber\"]\nmin = \"0 deg\"\nmax = \"3 deg\"",
            "listed twice",
        ),
        (
            "linked twice",
            "name = \"suspension.fl.static_camber\"\nalso = [\"suspension.fr.static_camber\", \"suspension.fr.static_camber\"]\nmin = \"0 deg\"\nmax = \"3 deg\"",
            "design[0].also[1] (suspension.fr.static_camber): listed twice",
        ),
        (
            "linked parameter's range: a lateral coordinate linked without its mirror",
            "name = \"suspension.fl.lca_outer.y\"\nalso = [\"suspension.fr.lca_outer.y\"]\nmin = \"670 mm\"\nmax = \"690 mm\"",
            "design[0] (suspension.fl.lca_outer.y).min, for design[0].also[0] (suspension.fr.lca_outer.y): 0.67 m is outside the variable's range",
        ),
        (
            "a mirror on a coordinate that is not lateral",
            "name = \"suspension.fl.top_mount.x\"\nalso_mirror = [\"suspension.fr.top_mount.x\"]\nmin = \"-20 mm\"\nmax = \"0 mm\"",
            "design[0].also_mirror[0] (suspension.fr.top_mount.x): also_mirror negates a lateral coordinate (a name ending in .y)",
        ),
        (
            "a mirror from a coordinate that is not lateral",
            "name = \"suspension.fl.static_camber\"\nalso_mirror = [\"suspension.fr.lca_outer.y\"]\nmin = \"0 deg\"\nmax = \"3 deg\"",
            "design[0].also_mirror[0] (suspension.fr.lca_outer.y): also_mirror negates a lateral coordinate",
        ),
        (
            "mirrored and linked",
            "name = \"suspension.fl.lca_outer.y\"\nalso = [\"suspension.fr.lca_outer.y\"]\nalso_mirror = [\"suspension.fr.lca_outer.y\"]\nmin = \"670 mm\"\nmax = \"690 mm\"",
            "design[0].also_mirror[0] (suspension.fr.lca_outer.y): listed twice",
        ),
        (
            "linked across dimensions",
            "name = \"suspension.fl.strut_damping\"\nalso = [\"vehicle.mass\"]\nmin = 1000\nmax = 2000",
            "design[0].also[0] (vehicle.mass): its unit kg is not of the dimension of suspension.fl.strut_damping's N.s/m",
        ),
        (
            "linked across dimensions on purpose, out of range",
            "name = \"suspension.fl.strut_damping\"\nalso = [\"vehicle.mass\"]\nalso_any_unit = true\nmin = 10\nmax = 2000",
            "design[0] (suspension.fl.strut_damping).min, for design[0].also[0] (vehicle.mass): 10 kg is outside the variable's range [300, 5000] kg",
        ),
        (
            "unknown field",
            "name = \"suspension.fl.static_camber\"\nmin = 0\nmax = 0.1\nstep = 0.01",
            "step",
        ),
    ] {
        c.push(case(what, design, to, needle));
    }
    c.push(case(
        "design listed twice",
        "[[uncertain]]",
        "[[design]]\nname = \"suspension.fl.static_camber\"\nmin = 0\nmax = 0.1\n[[uncertain]]",
        "listed twice",
    ));
    c.push(case("no design", design, "", "design"));
    // [[correlation]]
    let two = "[[uncertain]]\nname = \"suspension.fl.strut_stiffness\"\nnormal = { mean = 29340, sd = 2000 }\n[[uncertain]]\nname = \"suspension.fr.strut_stiffness\"\nnormal = { mean = 29340, sd = 2000 }\n[[uncertain]]";
    for (what, extra, needle) in [
        (
            "correlation of a parameter that is not uncertain",
            "[[correlation]]\nnames = [\"suspension.fl.strut_stiffness\", \"vehicle.width\"]\ncoefficient = 0.5\n",
            "correlation[0].names: \"vehicle.width\" is not an uncertain parameter of the study",
        ),
        (
            "correlation of one",
            "[[correlation]]\nnames = [\"suspension.fl.strut_stiffness\", \"suspension.fr.strut_stiffness\"]\ncoefficient = 1\n",
            "correlation[0].coefficient: 1 is not a correlation coefficient in (-1, 1)",
        ),
        (
            "not positive definite",
            "[[correlation]]\nnames = [\"suspension.fl.strut_stiffness\", \"suspension.fr.strut_stiffness\"]\ncoefficient = 0.9\n[[correlation]]\nnames = [\"suspension.fl.strut_stiffness\", \"vehicle.mass\"]\ncoefficient = 0.9\n[[correlation]]\nnames = [\"suspension.fr.strut_stiffness\", \"vehicle.mass\"]\ncoefficient = -0.9\n",
            "the correlation matrix is not positive definite",
        ),
        (
            "a pair twice",
            "[[correlation]]\nnames = [\"suspension.fl.strut_stiffness\", \"suspension.fr.strut_stiffness\"]\ncoefficient = 0.5\n[[correlation]]\nnames = [\"suspension.fr.strut_stiffness\", \"suspension.fl.strut_stiffness\"]\ncoefficient = 0.5\n",
            "is listed twice",
        ),
    ] {
        c.push(case(
            what,
            "[[uncertain]]",
            &format!("{extra}{two}"),
            needle,
        ));
    }
    // [[uncertain]]
    let uncertain = "name = \"vehicle.mass\"\nnormal = { mean = 1250, sd = 40 }";
    for (what, to, needle) in [
        (
            "negative sd",
            "name = \"vehicle.mass\"\nnormal = { mean = 1250, sd = -40 }",
            "uncertain[0] (vehicle.mass).normal.sd",
        ),
        (
            "a normal law centred outside the range",
            "name = \"vehicle.mass\"\nnormal = { mean = -1250, sd = 40 }",
            "uncertain[0] (vehicle.mass): the law puts 1 of its draws outside the variable's range [300, 5000]",
        ),
        (
            "a uniform law below the range",
            "name = \"vehicle.mass\"\nuniform = { min = 100, max = 200 }",
            "uncertain[0] (vehicle.mass): the law puts 1 of its draws outside",
        ),
        (
            "a normal law reaching past the range",
            "name = \"vehicle.mass\"\nnormal = { mean = 400, sd = 40 }",
            "the law puts 6.2",
        ),
        (
            "a truncated law with nothing in the range",
            "name = \"vehicle.mass\"\nnormal = { mean = -1250, sd = 40 }\ntruncate = true",
            "uncertain[0] (vehicle.mass): truncate = true, but the law has only 0 of its mass within the variable's range [300, 5000]",
        ),
        (
            "truncate on a discrete law",
            "name = \"road.seed\"\ndiscrete_uniform = { min = 1, max = 3 }\ntruncate = true",
            "uncertain[0] (road.seed): truncate = true applies to continuous laws",
        ),
        (
            "truncate not a boolean",
            "name = \"vehicle.mass\"\nnormal = { mean = 1250, sd = 40 }\ntruncate = \"yes\"",
            "expected a boolean",
        ),
        (
            "discrete law on a Real",
            "name = \"vehicle.mass\"\ndiscrete_uniform = { min = 1, max = 3 }",
            "discrete_uniform draws Integer and Enumeration parameters",
        ),
        (
            "discrete law beyond the range",
            "name = \"road.seed\"\ndiscrete_uniform = { min = -3, max = 3 }",
            "uncertain[0] (road.seed).discrete_uniform: [-3, 3] is outside the variable's range",
        ),
        (
            "unknown enumeration item",
            "name = \"road.class\"\ndiscrete_uniform = { items = [\"C\", \"Z\"] }",
            "uncertain[0] (road.class).discrete_uniform.items",
        ),
        (
            "two laws",
            "name = \"road.seed\"\ndiscrete_uniform = { min = 1, max = 3 }\nnormal = { sd = 1 }",
            "give exactly one law",
        ),
        (
            "a unit of another dimension",
            "name = \"vehicle.mass\"\nnormal = { mean = \"8 deg\", sd = 40 }",
            "uncertain[0] (vehicle.mass).normal.mean: \"deg\" is not a unit of the variable's dimension: it needs a quantity in kg",
        ),
        (
            "a length as a lognormal's sd",
            "name = \"vehicle.mass\"\nlognormal = { sd = \"5 mm\" }",
            "uncertain[0] (vehicle.mass).lognormal.sd: \"mm\" is not a unit of the variable's dimension: it needs a dimensionless number",
        ),
        (
            "zero sd",
            "name = \"vehicle.mass\"\nnormal = { mean = 1250, sd = 0 }",
            "normal.sd",
        ),
        (
            "nan sd",
            "name = \"vehicle.mass\"\nnormal = { mean = 1250, sd = nan }",
            "normal.sd",
        ),
        (
            "no sd",
            "name = \"vehicle.mass\"\nnormal = { mean = 1250 }",
            "normal needs sd",
        ),
        (
            "nan mean",
            "name = \"vehicle.mass\"\nnormal = { mean = nan, sd = 4 }",
            "normal.mean",
        ),
        (
            "uniform min > max",
            "name = \"vehicle.mass\"\nuniform = { min = 1300, max = 1200 }",
            "min 1300 is not below max 1200",
        ),
        (
            "uniform only min",
            "name = \"vehicle.mass\"\nuniform = { min = 1300 }",
            "uniform needs",
        ),
        (
            "uniform half width",
            "name = \"vehicle.mass\"\nuniform = { half_width = -5 }",
            "half_width",
        ),
        (
            "truncated min > max",
            "name = \"vehicle.mass\"\ntruncated_normal = { sd = 10, min = 1300, max = 1200 }",
            "min 1300 is not below max 1200",
        ),
        (
            "truncated no bounds",
            "name = \"vehicle.mass\"\ntruncated_normal = { sd = 10 }",
            "truncated_normal needs min",
        ),
        (
            "lognormal negative median",
            "name = \"vehicle.mass\"\nlognormal = { mean = -1250, sd = 0.1 }",
            "positive median",
        ),
        (
            "two laws",
            "name = \"vehicle.mass\"\nnormal = { sd = 4 }\nuniform = { min = 1, max = 2 }",
            "exactly one of",
        ),
        ("no law", "name = \"vehicle.mass\"", "exactly one of"),
        (
            "unknown law",
            "name = \"vehicle.mass\"\nweibull = { sd = 4 }",
            "weibull",
        ),
        (
            "unknown parameter",
            "name = \"vehicle.mas\"\nnormal = { sd = 4 }",
            "uncertain[0].name",
        ),
        (
            "an output",
            "name = \"handling.yaw_rate\"\nnormal = { sd = 4 }",
            "uncertain[0].name",
        ),
        (
            "an integer",
            "name = \"road.seed\"\nnormal = { sd = 4 }",
            "uncertain[0].name",
        ),
        (
            "bad unit",
            "name = \"vehicle.mass\"\nnormal = { mean = \"1250 parsec\", sd = 4 }",
            "parsec",
        ),
    ] {
        c.push(case(what, uncertain, to, needle));
    }
    c.push(case(
        "uncertain listed twice",
        "[[load_case]]",
        "[[uncertain]]\nname = \"vehicle.mass\"\nnormal = { sd = 3 }\n[[load_case]]",
        "listed twice",
    ));
    // [[load_case]]
    for bad in ["0", "-1", "inf", "nan", "1e300", "-inf"] {
        c.push(case(
            "stop time",
            "stop_time = 2",
            &format!("stop_time = {bad}"),
            "load_case[0] (step)",
        ));
    }
    for bad in ["0", "-0.01", "1e-300", "3", "nan", "inf"] {
        c.push(case(
            "step",
            "step = 0.01",
            &format!("step = {bad}"),
            "load_case[0] (step)",
        ));
    }
    c.push(case(
        "run length",
        "step = 0.01",
        "step = 1e-8",
        "communication steps",
    ));
    for bad in ["0", "-1e-6", "1", "nan", "inf", "1e-300", "1e-13"] {
        c.push(case(
            "tolerance",
            "step = 0.01",
            &format!("step = 0.01\ntolerance = {bad}"),
            "load_case[0] (step).tolerance: ",
        ));
    }
    c.push(case(
        "tolerance below the floor",
        "step = 0.01",
        "step = 0.01\ntolerance = 1e-300",
        ".tolerance: 1e-300 is not a number in [1e-12, 1)",
    ));
    for (what, to, needle) in [
        (
            "unknown variable",
            "set = { \"vehicle.sped\" = 20 }",
            "load_case[0].set",
        ),
        (
            "an output",
            "set = { \"handling.yaw_rate\" = 1 }",
            "causality Output",
        ),
        (
            "a calculated parameter",
            "set = { \"vehicle.sprung_mass\" = 1000 }",
            "causality CalculatedParameter",
        ),
        ("time", "set = { \"time\" = 1 }", "causality Independent"),
        (
            "nan",
            "set = { \"vehicle.speed\" = nan }",
            "set.vehicle.speed",
        ),
        (
            "inf",
            "set = { \"vehicle.speed\" = inf }",
            "set.vehicle.speed",
        ),
        (
            "above max",
            "set = { \"vehicle.speed\" = 1e9 }",
            "outside the variable's range",
        ),
        (
            "below min",
            "set = { \"vehicle.mass\" = -3 }",
            "outside the variable's range",
        ),
        (
            "unit above max",
            "set = { \"vehicle.speed\" = \"900 km/h\" }",
            "outside the variable's range",
        ),
        (
            "bad unit",
            "set = { \"vehicle.speed\" = \"20 knots\" }",
            "knots",
        ),
        (
            "a word for a Real",
            "set = { \"vehicle.speed\" = \"fast\" }",
            "set.vehicle.speed",
        ),
        (
            "a boolean",
            "set = { \"vehicle.speed\" = true }",
            "set.vehicle.speed",
        ),
        (
            "an array",
            "set = { \"vehicle.speed\" = [1, 2] }",
            "set.vehicle.speed",
        ),
        (
            "bad enumeration item",
            "set = { \"road.class\" = \"Z\" }",
            "is not one of A, B, C",
        ),
        (
            "bad enumeration code",
            "set = { \"road.class\" = 99 }",
            "is not one of A, B, C",
        ),
        (
            "an integer beyond i32",
            "set = { \"road.seed\" = 99999999999 }",
            "outside the variable's range",
        ),
        (
            "a negative seed",
            "set = { \"road.seed\" = -1 }",
            "outside the variable's range",
        ),
        (
            "a float for an integer",
            "set = { \"road.seed\" = 1.5 }",
            "is not an integer",
        ),
    ] {
        c.push(case(what, "set = { \"vehicle.speed\" = 20 }", to, needle));
    }
    c.push(case(
        "unknown manoeuvre",
        "manoeuvre = \"iso7401_step\"",
        "manoeuvre = \"moose\"",
        "\"moose\" is not one of external, ",
    ));
    c.push(case(
        "empty case name",
        "name = \"step\"",
        "name = \"\"",
        "load_case[0].name",
    ));
    c.push(case(
        "duplicate case",
        "[[objective]]",
        "[[load_case]]\nname = \"step\"\nstop_time = 1\n[[objective]]",
        "names an earlier load case",
    ));
    c.push(case(
        "unknown case field",
        "step = 0.01",
        "step = 0.01\nspeed = 3",
        "unknown field `speed`, expected one of",
    ));
    // [[objective]] and [[constraint]]
    let objective = "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean\"\nsense = \"min\"";
    for (what, to, needle) in [
        (
            "unknown load case",
            "load_case = \"stp\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean\"",
            "objective[0].load_case",
        ),
        (
            "window past the stop time",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nfrom = 1\nto = 5\nstatistic = \"mean\"",
            "objective[0].to: 5 is not a time within the load case's 0 to 2 s",
        ),
        (
            "negative window start",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nfrom = -1\nstatistic = \"mean\"",
            "objective[0].from",
        ),
        (
            "empty window",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nfrom = 1.5\nto = 1\nstatistic = \"mean\"",
            "the window from 1.5 s to 1 s is empty",
        ),
        (
            "unknown output",
            "load_case = \"step\"\noutput = \"handling.yaw\"\nreduce = \"max_abs\"\nstatistic = \"mean\"",
            "objective[0].output",
        ),
        (
            "integer output",
            "load_case = \"step\"\noutput = \"road.seed\"\nreduce = \"max_abs\"\nstatistic = \"mean\"",
            "objective[0].output",
        ),
        (
            "unknown reducer",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"peak\"\nstatistic = \"mean\"",
            "peak",
        ),
        (
            "unknown statistic",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"median\"",
            "median",
        ),
        (
            "quantile above 1",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = { quantile = 1.5 }",
            "quantile",
        ),
        (
            "quantile nan",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = { quantile = nan }",
            "quantile",
        ),
        (
            "two statistics",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = { quantile = 0.5, probability_above = 1 }",
            "statistic",
        ),
        (
            "k nan",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean+nanstd\"",
            "objective[0].statistic",
        ),
        (
            "k inf",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean+infstd\"",
            "objective[0].statistic",
        ),
        (
            "probability nan",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = { probability_above = nan }",
            "objective[0].statistic",
        ),
        (
            "bad sense",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean\"\nsense = \"maximise\"",
            "maximise",
        ),
        (
            "no reference",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"response_time\"\nstatistic = \"mean\"",
            "objective[0].reference",
        ),
        (
            "needless reference",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nreference = \"steering.wheel_angle_applied\"\nstatistic = \"mean\"",
            "objective[0].reference",
        ),
        (
            "tb without sideslip",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"tb\"\nreference = \"steering.wheel_angle_applied\"\nstatistic = \"mean\"",
            "objective[0].sideslip",
        ),
        (
            "needless sideslip",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max\"\nsideslip = \"handling.sideslip\"\nstatistic = \"mean\"",
            "objective[0].sideslip",
        ),
        (
            "unknown sideslip",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"tb\"\nreference = \"steering.wheel_angle_applied\"\nsideslip = \"handling.beta\"\nstatistic = \"mean\"",
            "objective[0].sideslip",
        ),
        (
            "unknown reference",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"overshoot\"\nreference = \"steering.angle\"\nstatistic = \"mean\"",
            "objective[0].reference",
        ),
        (
            "integer reference",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"overshoot\"\nreference = \"road.seed\"\nstatistic = \"mean\"",
            "must be a Real variable",
        ),
        (
            "unknown objective field",
            "load_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean\"\nweight = 2",
            "weight",
        ),
        (
            "missing output",
            "load_case = \"step\"\nreduce = \"max_abs\"\nstatistic = \"mean\"",
            "output",
        ),
    ] {
        c.push(case(what, objective, to, needle));
    }
    c.push(case("no objective", objective, "", "objective"));
    for (what, from, to, needle) in [
        (
            "constraint max nan",
            "max = 0.5",
            "max = nan",
            "constraint[0].max",
        ),
        (
            "constraint max inf",
            "max = 0.5",
            "max = inf",
            "constraint[0].max",
        ),
        (
            "constraint min above max",
            "max = 0.5",
            "max = 0.5\nmin = 0.9",
            "min 0.9 is above max 0.5",
        ),
        (
            "constraint without limits",
            "max = 0.5",
            "",
            "give max, min or both",
        ),
        (
            "constraint unknown case",
            "load_case = \"step\"\noutput = \"handling.roll_angle\"",
            "load_case = \"slalom\"\noutput = \"handling.roll_angle\"",
            "constraint[0].load_case",
        ),
        (
            "constraint unknown output",
            "output = \"handling.roll_angle\"",
            "output = \"handling.roll\"",
            "constraint[0].output",
        ),
        (
            "constraint bad statistic",
            "statistic = { quantile = 0.9 }",
            "statistic = { probability_above = inf }",
            "constraint[0].statistic",
        ),
        (
            "constraint string limit",
            "max = 0.5",
            "max = \"0.5 rad\"",
            "max",
        ),
    ] {
        c.push(case(what, from, to, needle));
    }
    // [[noise]] and sampling.repeats: a variable is the product's or the test's, never both.
    let noise = |law: &str| format!("[[noise]]\nname = \"road.seed\"\n{law}\n");
    for (what, from, to, needle) in [
        (
            "noise also uncertain",
            "",
            "[[noise]]\nname = \"vehicle.mass\"\nnormal = { sd = 10 }\n".to_string(),
            "noise[0] (vehicle.mass): also an [[uncertain]] parameter",
        ),
        (
            "noise on a design variable",
            "",
            "[[noise]]\nname = \"suspension.fl.static_camber\"\nnormal = { sd = \"0.1 deg\" }\n"
                .to_string(),
            "noise[0] (suspension.fl.static_camber): set by design[0]",
        ),
        (
            "noise on an output",
            "",
            "[[noise]]\nname = \"handling.yaw_rate\"\nnormal = { sd = 0.1 }\n".to_string(),
            "noise[0].name: \"handling.yaw_rate\" has causality Output",
        ),
        (
            "noise listed twice",
            "",
            format!(
                "{}{}",
                noise("discrete_uniform = { min = 1, max = 9 }"),
                noise("discrete_uniform = { min = 1, max = 9 }")
            ),
            "noise[1] (road.seed): listed twice",
        ),
        (
            "noise without a law",
            "",
            "[[noise]]\nname = \"tyre.friction\"\n".to_string(),
            "noise[0] (tyre.friction): give exactly one of normal",
        ),
        (
            "noise: a continuous law on an Integer",
            "",
            noise("normal = { sd = 3 }"),
            "noise[0].name: \"road.seed\" is Integer; it must be a Real parameter (discrete_uniform draws Integer",
        ),
        (
            "repeats zero",
            "validation_samples = 2",
            format!("validation_samples = 2\nrepeats = 0\n{}", ""),
            "sampling.repeats: 0 noise draws per sample; give 1 to 64",
        ),
        (
            "repeats beyond the limit",
            "validation_samples = 2",
            "validation_samples = 2\nrepeats = 65".to_string(),
            "sampling.repeats: 65 noise draws per sample; give 1 to 64",
        ),
        (
            "repeats negative",
            "validation_samples = 2",
            "validation_samples = 2\nrepeats = -3".to_string(),
            "repeats",
        ),
        (
            "repeats without noise",
            "validation_samples = 2",
            "validation_samples = 2\nrepeats = 4".to_string(),
            "sampling.repeats: 4 repeats noise draws, but the study has no [[noise]]",
        ),
        (
            "correlation with a noise factor",
            "",
            format!(
                "{}[[correlation]]\nnames = [\"vehicle.mass\", \"road.seed\"]\ncoefficient = 0.5\n",
                noise("discrete_uniform = { min = 1, max = 9 }")
            ),
            "correlation[0].names: \"road.seed\" is not an uncertain parameter",
        ),
    ] {
        c.push((what, from, to, needle.to_string()));
    }
    // The file as a whole.
    c.push(case(
        "unknown top-level field",
        "seed = 7",
        "seed = 7\nthreads = 4",
        "unknown field `threads`, expected one of",
    ));
    c.push(case(
        "negative seed",
        "seed = 7",
        "seed = -7",
        "(the line reads: seed = -7)",
    ));
    c.push(case(
        "seed too large",
        "seed = 7",
        "seed = 99999999999999999999999",
        "(the line reads: seed = 99999999999999999999999)",
    ));
    c.push(case(
        "missing FMU",
        "fmu = \"",
        "fmu = \"/nonexistent/",
        "does not exist",
    ));
    c.push(case(
        "TOML syntax",
        "[nsga2]",
        "[nsga2",
        "line 3, column 7: ",
    ));
    c.push(case(
        "duplicate key",
        "seed = 7",
        "seed = 7\nseed = 8",
        "duplicate key",
    ));
    c
}

fn refuse_one(dir: &Path, k: usize, (what, from, to, needle): &Case, text: &str) {
    let study = if from.is_empty() {
        format!("{text}{to}\n")
    } else {
        assert!(
            text.contains(from),
            "case {what}: the base study has no {from:?}"
        );
        text.replacen(from, to, 1)
    };
    let file = dir.join(format!("case{k}.toml"));
    std::fs::write(&file, &study).unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&file)
        .arg("--out")
        .arg(dir.join(format!("out{k}")));
    let out = within(cmd, limited::SECONDS)
        .unwrap_or_else(|| panic!("case {k} ({what}) ran for {} s", limited::SECONDS));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "case {k} ({what}): {err}");
    assert!(
        err.contains(needle),
        "case {k} ({what}): {needle:?} not in {err}"
    );
    assert!(!err.contains("panicked"), "case {k} ({what}): {err}");
    assert!(
        !dir.join(format!("out{k}")).join("checkpoint.json").exists(),
        "case {k} ({what}) ran"
    );
}

/// Run `cmd` under the limits and check it is refused: exit code 2 with `needle` in its message,
/// which is returned.
fn refused_command(cmd: Command, what: &str, needle: &str) -> String {
    let out = within(cmd, limited::SECONDS)
        .unwrap_or_else(|| panic!("{what}: not refused within {} s", limited::SECONDS));
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{what}: {err}");
    assert!(err.contains(needle), "{what}: {needle:?} not in {err}");
    err
}

/// Run `cmd` to its end with at most 512 MiB of data, or kill it after `seconds` (None): a refusal
/// must come before any run.
fn within(mut cmd: Command, seconds: u64) -> Option<std::process::Output> {
    limited::limit(&mut cmd);
    let mut child = cmd
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn kingpin");
    let start = std::time::Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed().as_secs() >= seconds {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    Some(child.wait_with_output().expect("output"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-hostile-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_hostile_study_is_refused_before_any_simulation_naming_the_field() {
    let dir = scratch("studies");
    let text = base();
    let all = cases();
    assert!(all.len() >= 150, "only {} cases", all.len());
    eprintln!("{} hostile studies", all.len());
    // Two at a time: each process loads the FMU.
    std::thread::scope(|s| {
        for half in [0, 1] {
            let (dir, text, all) = (&dir, &text, &all);
            s.spawn(move || {
                for (k, c) in all.iter().enumerate().filter(|(k, _)| k % 2 == half) {
                    refuse_one(dir, k, c, text);
                }
            });
        }
    });
}

#[test]
fn valid_edge_cases_run() {
    let dir = scratch("edges");
    let edges = [
        base()
            .replace("population = 8", "population = 4")
            .replace("generations = 2", "generations = 1")
            .replace("samples = 2", "samples = 1")
            .replace("validation_samples = 2", "validation_samples = 1"),
        base()
            .replace("crossover_probability = 0.9", "crossover_probability = 0")
            .replace("mutation_eta = 20", "mutation_eta = 0"),
        base().replace("step = 0.01", "step = 2"),
        // A law reaching past its variable's range, drawn within it.
        base().replace(
            "name = \"vehicle.mass\"\nnormal = { mean = 1250, sd = 40 }",
            "name = \"vehicle.mass\"\nnormal = { mean = 400, sd = 80 }\ntruncate = true",
        ),
        // The most noise draws allowed, on a single sample.
        format!(
            "{}[[noise]]\nname = \"road.seed\"\ndiscrete_uniform = {{ min = 1, max = 9 }}\n",
            base()
                .replace("samples = 2", "samples = 1")
                .replace(
                    "validation_samples = 1",
                    "validation_samples = 1\nrepeats = 64"
                )
                .replace("population = 8", "population = 4")
                .replace("generations = 2", "generations = 1")
                .replace(
                    "validation_samples = 2",
                    "validation_samples = 1\nrepeats = 64"
                )
        ),
    ];
    for (k, study) in edges.iter().enumerate() {
        let file = dir.join(format!("edge{k}.toml"));
        std::fs::write(&file, study).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_kingpin"))
            .arg("optimise")
            .arg(&file)
            .arg("--out")
            .arg(dir.join(format!("out{k}")))
            .output()
            .expect("run kingpin");
        assert!(
            out.status.success(),
            "edge case {k}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn hostile_command_lines_are_refused_with_exit_code_2() {
    let dir = scratch("cli");
    let file = dir.join("study.toml");
    std::fs::write(&file, base()).unwrap();
    for (args, needle) in [
        (vec!["--threads", "0"], "--threads 0"),
        (
            vec!["--threads", "-1"],
            "'-1' for '--threads <THREADS>': -1 is negative",
        ),
        (
            vec!["--seed", "-1"],
            "'-1' for '--seed <SEED>': -1 is negative",
        ),
        (vec!["--population", "-8"], "-8 is negative"),
        (vec!["--seed", "1e3"], "\"1e3\" is not a whole number"),
        (vec!["--threads", "100000"], "--threads 100000"),
        (vec!["--population", "6"], "nsga2.population"),
        (vec!["--generations", "0"], "nsga2.generations"),
        (vec!["--budget", "huge"], "--budget huge"),
        (
            vec!["--mpi-batch", "0", "--mpi"],
            "--mpi-batch 0: give at least 1 run",
        ),
    ] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.arg("optimise")
            .arg(&file)
            .arg("--out")
            .arg(dir.join("out"))
            .args(&args);
        refused_command(cmd, &format!("{args:?}"), needle);
    }
    for (args, needle) in [
        (vec!["--step", "1e-300"], "communication steps"),
        (
            vec!["--tolerance", "0"],
            "--tolerance 0 is not a number in [1e-12, 1)",
        ),
        (
            vec!["--tolerance", "nan"],
            "--tolerance NaN is not a number in [1e-12, 1)",
        ),
        (
            vec!["--tolerance", "2"],
            "--tolerance 2 is not a number in [1e-12, 1)",
        ),
        (
            vec!["--tolerance", "1e-300"],
            "--tolerance 1e-300 is not a number in [1e-12, 1)",
        ),
        (vec!["--step", "nan"], "positive step"),
        (vec!["--stop-time", "inf"], "finite times"),
        (
            vec!["--step", "-1"],
            "a positive step (got start 0, stop 5, step -1)",
        ),
    ] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.arg("simulate").arg(common::fmu_path()).args(&args);
        refused_command(cmd, &format!("{args:?}"), needle);
    }
    // compare: an offset that leaves nothing of the test after 0 s, or needs 10^302 steps, is
    // blamed on --offset in short numbers.
    let measured = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/examples/measured-step.csv");
    for (args, needle) in [
        (
            vec!["--offset", "1e300"],
            "--offset 1e300 s: the runs would last to 1e300 s, 1e302 communication steps",
        ),
        (
            vec!["--offset", "-1e300"],
            "--offset -1e300 s puts the measured test at -1e300 … -1e300 s",
        ),
        (
            vec!["--offset", "nan"],
            "--offset NaN: give a finite number",
        ),
        (
            vec!["--step", "-1"],
            "a positive step (got start 0, stop 6, step -1)",
        ),
    ] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.arg("compare")
            .arg(&measured)
            .arg("--fmu")
            .arg(common::fmu_path())
            .arg("--out")
            .arg(dir.join("compare"))
            .args(&args);
        let err = refused_command(cmd, &format!("{args:?}"), needle);
        assert!(err.len() < 400, "{args:?}: a {} byte message", err.len());
    }
    // A TMPDIR that does not exist is an error, not created with its parents.
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .args(["--stop-time", "0.1"])
        .env("TMPDIR", "/nonexistent/kingpin-tmp");
    let out = within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("cannot unpack the FMU into /nonexistent/kingpin-tmp/"),
        "{err}"
    );
    assert!(!Path::new("/nonexistent").exists());
    // A negative number is a value, not an option.
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate").arg(common::fmu_path()).args([
        "--set",
        "vehicle.speed=-1",
        "--stop-time",
        "0.1",
    ]);
    let out = within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(
            "--set vehicle.speed: -1 m/s is outside the variable's range [1, 70] m/s (-3.6 km/h; the range is [3.6, 252] km/h)"
        ),
        "{err}"
    );
}

#[test]
fn a_full_standard_output_or_a_closed_pipe_ends_without_a_panic() {
    let dir = scratch("stdout");
    let args = |out: &str| {
        vec![
            "optimise".to_string(),
            "--problem".into(),
            "zdt1".into(),
            "--generations".into(),
            "3".into(),
            "--population".into(),
            "8".into(),
            "--out".into(),
            dir.join(out).display().to_string(),
        ]
    };
    let full = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args("full"))
        .stdout(std::fs::File::create("/dev/full").expect("/dev/full"))
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&full.stderr);
    assert_eq!(full.status.code(), Some(2), "{err}");
    assert!(
        err.contains("cannot write to standard output: No space left on device"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    // A pipe whose reader is gone before kingpin starts (as `kingpin … | head -c0`).
    let mut fds = [0; 2];
    // SAFETY: pipe(2) fills the two descriptors; the read end is closed at once, and the write end
    // becomes the child's standard output (owned by the Stdio from here on).
    let stdout = unsafe {
        assert_eq!(libc::pipe(fds.as_mut_ptr()), 0);
        libc::close(fds[0]);
        <std::process::Stdio as std::os::fd::FromRawFd>::from_raw_fd(fds[1])
    };
    let out = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args("pipe"))
        .stdout(stdout)
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "a closed pipe must not look like success"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn huge_names_bad_input_tables_and_absurd_sample_counts_are_refused_briefly() {
    let dir = scratch("huge");
    // A 3 MB variable name (within the 4 MiB a study file may have): refused, with a short message.
    let name = "x".repeat(3 << 20);
    let file = dir.join("huge.toml");
    std::fs::write(
        &file,
        base().replace(
            "name = \"suspension.fl.static_camber\"",
            &format!("name = \"{name}\""),
        ),
    )
    .unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&file)
        .arg("--out")
        .arg(dir.join("out"));
    let out = within(cmd, limited::SECONDS).expect("a huge name must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}", &err[..err.len().min(300)]);
    assert!(
        err.contains("design[0].name"),
        "{}",
        &err[..err.len().min(300)]
    );
    assert!(err.len() < 2000, "a {} byte message", err.len());
    // Through simulate --set (an argument may hold at most 128 KiB).
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .arg("--set")
        .arg(format!("{}=1", &name[..100_000]));
    let out = within(cmd, limited::SECONDS).expect("a huge --set name must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err.len() < 2000 && err.contains("the FMU has no variable \"xxx"),
        "{}",
        &err[..err.len().min(300)]
    );
    // A 100 000-character dotted key: the parser's reason (its recursion limit) is kept whole and
    // the quoted line is cut.
    let dotted = dir.join("dotted.toml");
    std::fs::write(
        &dotted,
        format!("{}\n{} = [1, 2\n", base(), vec!["a"; 50_000].join(".")),
    )
    .unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&dotted)
        .arg("--out")
        .arg(dir.join("dotted-out"));
    let out = within(cmd, limited::SECONDS).expect("a long dotted key must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}", &err[..err.len().min(300)]);
    assert!(
        err.len() < 1000
            && err.contains("max recursion depth met")
            && err.contains("the line reads: a.a.a"),
        "{}",
        &err[..err.len().min(400)]
    );
    // A 1 MB quantity string: refused at once, its echo cut to 200 characters with its length.
    let huge = dir.join("huge-unit.toml");
    std::fs::write(
        &huge,
        base().replacen(
            "min = \"0 deg\"",
            &format!("min = \"{} deg\"", "1".repeat(1_000_000)),
            1,
        ),
    )
    .unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&huge)
        .arg("--out")
        .arg(dir.join("huge-out"));
    let out = within(cmd, limited::SECONDS).expect("a 1 MB quantity must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}", &err[..err.len().min(300)]);
    assert!(
        err.len() < 1000 && err.contains("(1000004 characters)"),
        "{}",
        &err[..err.len().min(400)]
    );
    // NaN in an input table's time column.
    let table = dir.join("input.csv");
    std::fs::write(&table, "time,steering.wheel_angle\n0,0\nnan,0.1\n1,0.2\n").unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .args(["--set", "manoeuvre=external", "--input"])
        .arg(&table);
    let out = within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("row 3") && err.contains("finite"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // An input table asking for 100 rad of steering: refused before any step, naming the cell.
    std::fs::write(&table, "time,steering.wheel_angle\n0,0\n1,100\n").unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .args(["--set", "manoeuvre=external", "--input"])
        .arg(&table);
    let out = within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(
            "row 3, column \"steering.wheel_angle\": 100 rad is outside the input's range"
        ),
        "{err}"
    );
    // sensitivity --samples beyond what it can hold.
    for samples in ["1e12", "1000000000000", "2"] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.args(["sensitivity", "--samples", samples]);
        let out = within(cmd, limited::SECONDS).expect("a refusal within 10 s");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--samples {samples}: {err}");
        assert!(err.contains("samples"), "{err}");
    }
}
