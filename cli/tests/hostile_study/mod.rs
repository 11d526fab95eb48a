//! The hostile-study table: a valid study file and the cases that each break one field of it,
//! with a piece of the message that must name the field, its value and what is allowed. Shared by
//! the study and the command-line refusal tests.
#![allow(dead_code)]

/// A valid study; each case replaces one piece of it.
pub fn base() -> String {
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
        crate::common::fmu_path().display()
    )
}

/// (what, replace this, by this, a piece of the message); an empty "replace" appends.
pub type Case = (&'static str, &'static str, String, String);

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

pub fn cases() -> Vec<Case> {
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
