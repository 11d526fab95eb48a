//! `kingpin optimise`'s reducers and inputs end to end: a reducer reads only its window, TB is the
//! yaw-rate peak time times the steady sideslip and its spread does not follow the communication
//! step, the ISO 4138 gradient reducer reads the roll gradient, a load case follows its input
//! table, and the sensitivity table and chart are written.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod optimise_run;

use common::{SMALL_STUDY as SMALL, study};
use optimise_run::{evaluation_columns, run, succeeded};

#[test]
fn a_reducer_reads_only_its_window() {
    // The same output over the whole step run and over the half second before the steering moves
    // (the step starts at 1 s): the window sees only the car running straight.
    let text = study(&format!(
        "{SMALL}\n[[objective]]\nload_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean\"\n[[objective]]\nload_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nfrom = 0.25\nto = 0.75\nstatistic = \"mean\"\n"
    ));
    let (code, log, out) = run("window", &text, &["--generations", "1"]);
    assert_eq!(code, Some(0), "{log}");
    let rows = evaluation_columns(
        &out,
        &[
            "min step: handling.yaw_rate max_abs mean (rad/s)",
            "min step: handling.yaw_rate max_abs [0.25 s, 0.75 s] mean (rad/s)",
        ],
    );
    assert!(!rows.is_empty(), "no evaluated designs");
    for row in rows {
        assert!(row[0] > 0.05, "the step turns the car: {row:?}");
        assert!(row[1].abs() < 1e-9, "straight before the step: {row:?}");
    }
}

#[test]
fn the_tb_reducer_is_the_yaw_peak_time_times_the_steady_sideslip() {
    // One sample per design, so each statistic is the run's own value: TB must equal the ISO 7401
    // peak response time of the yaw rate times the sideslip's mean over the last second, in degrees,
    // both read by other reducers of the same run.
    let text = study(&format!(
        "{}\n[[objective]]\nload_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"tb\"\nreference = \"steering.wheel_angle_applied\"\nsideslip = \"handling.sideslip\"\nstatistic = \"mean\"\n[[objective]]\nload_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"peak_time\"\nreference = \"steering.wheel_angle_applied\"\nstatistic = \"mean\"\n[[objective]]\nload_case = \"step\"\noutput = \"handling.sideslip\"\nreduce = \"mean\"\nfrom = 1.5\nstatistic = \"mean\"\n",
        SMALL.replace("samples = 3", "samples = 1")
    ));
    let (code, log, out) = run("tb", &text, &["--generations", "1"]);
    assert_eq!(code, Some(0), "{log}");
    let rows = evaluation_columns(
        &out,
        &[
            "min step: handling.yaw_rate tb mean (s.deg)",
            "min step: handling.yaw_rate peak_time mean (s)",
            "min step: handling.sideslip mean [1.5 s, stop] mean (rad)",
        ],
    );
    assert!(!rows.is_empty());
    for row in rows {
        let (tb, peak, beta) = (row[0], row[1], row[2]);
        let expected = peak * beta.to_degrees().abs();
        assert!(tb > 0.0, "{row:?}");
        assert!(
            (tb - expected).abs() < 1e-9 * expected,
            "{tb} vs {expected}"
        );
    }
}

#[test]
fn the_default_study_s_tb_spread_does_not_depend_on_the_communication_step() {
    // The default study's first generation (8 designs sharing 16 samples) with its step load case
    // read at 10 ms and at 1 ms: each design's TB mean and sd agree to 0.1 % and 1 %, where the sd's
    // own sampling error is about 18 %. With TB read at the sampled peak the sds differed by up to
    // 65 % (the grid's 5 ms on a spread of about 2 ms).
    let default = include_str!("../src/default_study.toml")
        .replace(
            "fmu = \"target/fmu/kingpin.fmu\"",
            &format!("fmu = \"{}\"", common::fmu_path().display()),
        )
        .replace("population = 32", "population = 8")
        .replace("samples = 8\n", "samples = 16\n");
    let fine = default.replace(
        "manoeuvre = \"iso7401_step\"\nstop_time = 3\n",
        "manoeuvre = \"iso7401_step\"\nstop_time = 3\nstep = 0.001\n",
    );
    assert_ne!(
        fine, default,
        "the step load case is where the test expects it"
    );
    let tb = "min step: handling.yaw_rate tb mean+3std (s.deg): sample";
    let columns = [format!("{tb} mean"), format!("{tb} sd")];
    let labels: Vec<&str> = columns.iter().map(String::as_str).collect();
    let runs: Vec<Vec<Vec<f64>>> = [("tb10ms", &default), ("tb1ms", &fine)]
        .into_iter()
        .map(|(name, text)| {
            let (code, log, out) = run(name, text, &["--generations", "1"]);
            assert_eq!(code, Some(0), "{log}");
            evaluation_columns(&out, &labels)
        })
        .collect();
    assert_eq!(runs[0].len(), 8);
    for (coarse, fine) in runs[0].iter().zip(&runs[1]) {
        assert!(fine[1] > 0.0, "{fine:?}");
        assert!(
            (coarse[0] / fine[0] - 1.0).abs() < 1e-3,
            "mean {coarse:?} vs {fine:?}"
        );
        assert!(
            (coarse[1] / fine[1] - 1.0).abs() < 1e-2,
            "sd {coarse:?} vs {fine:?}"
        );
    }
}

#[test]
fn a_load_case_is_driven_by_its_input_table() {
    // A measured steering input (in degrees) drives the external manoeuvre: the angle the FMU
    // applies is the table's, converted to radians, and the car turns.
    let dir = std::env::temp_dir().join(format!("kingpin-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let table = dir.join("steer.csv");
    std::fs::write(
        &table,
        "time [s],steering.wheel_angle [deg]\n0,0\n0.5,0\n1.0,30\n2.0,30\n",
    )
    .expect("table");
    let case = format!(
        "[[load_case]]\nname = \"measured\"\nmanoeuvre = \"external\"\nstop_time = 2\ninput = \"{}\"\n",
        table.display()
    );
    let objectives = "[[objective]]\nload_case = \"measured\"\noutput = \"steering.wheel_angle_applied\"\nreduce = \"max\"\nstatistic = \"mean\"\n[[objective]]\nload_case = \"measured\"\noutput = \"handling.yaw_rate\"\nreduce = \"final\"\nstatistic = \"mean\"\n";
    let design = SMALL.split("[[load_case]]").next().expect("head");
    let text = study(&format!("{design}{case}{objectives}"));
    let (code, log, out) = run("input", &text, &["--generations", "1"]);
    assert_eq!(code, Some(0), "{log}");
    let rows = evaluation_columns(
        &out,
        &[
            "min measured: steering.wheel_angle_applied max mean (rad)",
            "min measured: handling.yaw_rate final mean (rad/s)",
        ],
    );
    assert!(!rows.is_empty(), "no evaluated designs");
    for row in rows {
        assert!((row[0] - 30f64.to_radians()).abs() < 1e-12, "{row:?}");
        assert!(row[1] > 0.02, "the car turns left: {row:?}");
    }
    // A table that is missing, or names a parameter, is refused before any run.
    for (bad, says) in [
        (
            format!("{}", dir.join("none.csv").display()),
            "cannot be read",
        ),
        (
            format!("{}", dir.join("mass.csv").display()),
            "only Real inputs",
        ),
    ] {
        std::fs::write(dir.join("mass.csv"), "time,vehicle.mass\n0,1300\n").expect("table");
        let text = text.replace(&table.display().to_string(), &bad);
        let (code, log, _) = run("input-bad", &text, &[]);
        assert_eq!(code, Some(2), "{log}");
        assert!(
            log.contains("load_case[0] (measured).input") && log.contains(says),
            "{log}"
        );
    }
}

#[test]
fn sensitivity_writes_the_table_and_the_chart() {
    let dir = std::env::temp_dir().join(format!("kingpin-sens-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    std::fs::write(dir.join("study.toml"), study(SMALL)).expect("study");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .arg("sensitivity")
        .arg(dir.join("study.toml"))
        .args(["--samples", "24", "--sobol", "16", "--out"])
        .arg(dir.join("out"))
        .output()
        .expect("run");
    succeeded(&out);
    let table = std::fs::read_to_string(dir.join("out/sensitivity.csv")).expect("csv");
    assert!(
        table.lines().next().is_some_and(|h| h.contains("R2")
            && h.contains("intercept")
            && h.contains("vehicle.mass")),
        "{table}"
    );
    assert_eq!(
        table.lines().count(),
        1 + 9 * 3,
        "SRC, SRRC, coefficients, S1 and ST with their intervals for each of the three outputs"
    );
    // Every index is a number with an ordered interval.
    let rows: Vec<Vec<String>> = table
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    for measure in ["S1", "ST"] {
        let find = |m: String| {
            rows.iter()
                .filter(|r| r[1] == m)
                .map(|r| {
                    r[4..]
                        .iter()
                        .map(|v| v.parse::<f64>().unwrap())
                        .collect::<Vec<_>>()
                })
                .collect::<Vec<_>>()
        };
        let (v, lo, hi) = (
            find(measure.into()),
            find(format!("{measure} low")),
            find(format!("{measure} high")),
        );
        assert_eq!(v.len(), 3);
        for ((v, lo), hi) in v.iter().zip(&lo).zip(&hi) {
            for j in 0..v.len() {
                assert!(
                    v[j].is_finite() && lo[j] <= hi[j],
                    "{measure}: {v:?} {lo:?} {hi:?}"
                );
            }
        }
    }
    assert!(
        dir.join("out/sensitivity.svg")
            .metadata()
            .is_ok_and(|m| m.len() > 500)
    );
}

#[test]
fn the_gradient_reducer_reads_the_iso_4138_roll_gradient() {
    // Constant steering-wheel angle with the slow ISO 4138 speed ramp: between 10 s and 20 s the
    // car corners at 0.6 to 1 m/s², in the linear range, where the roll gradient is about
    // 6.6 deg/g (the validation report's roll-centre oracle: 0.0117 rad/(m/s²)).
    let text = study(
        r#"
[nsga2]
population = 4
generations = 1
[sampling]
samples = 2
validation_samples = 2
[[design]]
name = "suspension.fl.strut_damping"
also = ["suspension.fr.strut_damping"]
min = 1500
max = 5000
[[load_case]]
name = "circle"
manoeuvre = "iso4138_constant_steer"
stop_time = 20
[[objective]]
load_case = "circle"
output = "handling.roll_angle"
reduce = "gradient"
reference = "handling.lateral_acceleration"
from = 10
to = 20
statistic = "mean"
"#,
    );
    let (code, log, out) = run("gradient", &text, &[]);
    assert_eq!(code, Some(0), "{log}");
    let label = "min circle: handling.roll_angle gradient [10 s, 20 s] mean (rad per m/s2)";
    for row in evaluation_columns(&out, &[label]) {
        let g = row[0];
        assert!(
            (g / 0.0117 - 1.0).abs() < 0.1,
            "roll gradient {g} rad/(m/s²)"
        );
    }
}
