//! `kingpin compare`: simulations against a measured test, the way the model is validated on a car.
//! The measured CSV has `time` and signals named as the FMU's variables, units in brackets
//! (`handling.yaw_rate [deg/s]`, converted with the FMU's display units). Each simulation — a CSV
//! from `kingpin simulate`, or a run of the FMU per `--variant`, driven by the measured table's input
//! columns — is interpolated linearly onto the measured sample times (shifted by `--offset`) where
//! both records overlap. A step or constant-steer test steers every run with the test's measured
//! amplitude, as the test car was steered. Per signal: the RMS error, the peak error and when it
//! occurs, and the RMS error over the measured signal's range; the simulations are ranked by that
//! last figure averaged over the signals. The test's ISO metrics (by `--manoeuvre`) are set side by side, and an overlay
//! plot shows every signal.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use fmi::import::input::InputTable;
use fmi::model_description::ModelDescription;
use serde_json::{Value, json};

use crate::plot::{Axes, Series, Style, panels};
use crate::simulate::{self, Table};

/// Arguments of `kingpin compare`.
#[derive(clap::Args)]
pub struct Args {
    /// The measured test: CSV with `time [s]` and one column per signal, `name [unit]`.
    measured: PathBuf,
    /// A simulated run as CSV (as `kingpin simulate --out` writes it); repeatable.
    #[arg(long = "simulated", value_name = "CSV")]
    simulated: Vec<PathBuf>,
    /// The FMU: its units read the tables, and it runs the variants.
    #[arg(long, default_value = "target/fmu/kingpin.fmu")]
    fmu: PathBuf,
    /// A run of the FMU: `LABEL: NAME=VALUE, NAME=VALUE`, or `LABEL` alone for the FMU as it is;
    /// repeatable. Without --simulated or --variant, one run of the FMU as it is.
    #[arg(long = "variant", value_name = "LABEL: NAME=VALUE, ...")]
    variant: Vec<String>,
    /// The test's manoeuvre: set in every run, and it chooses the ISO metrics.
    #[arg(long)]
    manoeuvre: Option<String>,
    /// Start values for every run, as `kingpin simulate --set` reads them, e.g. `--set
    /// "vehicle.speed=80 km/h"`.
    #[arg(long = "set", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    set: Vec<String>,
    /// Communication step of the runs, s (default: the FMU's DefaultExperiment).
    #[arg(long, allow_negative_numbers = true)]
    step: Option<f64>,
    /// Seconds added to the measured times to put them on the simulation's clock.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    offset: f64,
    /// The signals to compare, comma-separated (default: every measured column the simulations
    /// have, except the inputs that drive them).
    #[arg(long, value_delimiter = ',')]
    signals: Vec<String>,
    /// Output folder: compare.csv (the error table), metrics.json, compare.svg (the overlay).
    #[arg(long, default_value = "target/compare")]
    out: PathBuf,
}

/// How far one simulated signal is from the measured one.
struct SignalError {
    rms: f64,
    peak: f64,
    peak_time: f64,
    /// RMS error over the measured signal's range (max − min).
    relative: f64,
}

/// `y(t)` of a record at `at`, linear between samples; `None` outside the record.
pub fn interpolate(t: &[f64], y: &[f64], at: f64) -> Option<f64> {
    let (first, last) = (*t.first()?, *t.last()?);
    if at < first || at > last {
        return None;
    }
    let i = t.partition_point(|&x| x <= at);
    if i == t.len() {
        return y.last().copied();
    }
    let (t0, t1) = (t[i - 1], t[i]);
    Some(y[i - 1] + (at - t0) / (t1 - t0) * (y[i] - y[i - 1]))
}

/// The error of `simulated` against `measured` on the measured samples (times + `offset`) that
/// both cover.
fn signal_error(
    measured: (&[f64], &[f64]),
    simulated: (&[f64], &[f64]),
    offset: f64,
) -> Option<SignalError> {
    let pairs: Vec<(f64, f64)> = measured
        .0
        .iter()
        .zip(measured.1)
        .filter_map(|(&t, &m)| {
            interpolate(simulated.0, simulated.1, t + offset).map(|s| (t + offset, s - m))
        })
        .collect();
    if pairs.len() < 2 {
        return None;
    }
    let rms = (pairs.iter().map(|(_, e)| e * e).sum::<f64>() / pairs.len() as f64).sqrt();
    let (peak_time, peak) = pairs.iter().fold((0.0, 0.0_f64), |(tb, eb), &(t, e)| {
        if e.abs() > eb.abs() { (t, e) } else { (tb, eb) }
    });
    let (lo, hi) = measured
        .1
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    Some(SignalError {
        rms,
        peak,
        peak_time,
        relative: if hi > lo { rms / (hi - lo) } else { f64::NAN },
    })
}

/// A variant's label and start values: `LABEL: a=1, b=2`, `LABEL`, or `a=1, b=2` (labelled by
/// its assignments).
fn parse_variant(text: &str) -> Result<(String, Vec<String>)> {
    let (label, assignments) = match text.split_once(':') {
        Some((label, rest)) => (label.trim().to_string(), rest),
        None if text.contains('=') => (text.trim().to_string(), text),
        None => (text.trim().to_string(), ""),
    };
    if label.is_empty() {
        bail!(
            "--variant \"{text}\": give a label, e.g. \"stiffer: suspension.fl.strut_stiffness=35000\""
        );
    }
    let sets: Vec<String> = assignments
        .split(',')
        .map(str::trim)
        .filter(|a| !a.is_empty())
        .map(str::to_string)
        .collect();
    if let Some(bad) = sets.iter().find(|a| !a.contains('=')) {
        bail!("--variant \"{text}\": \"{bad}\" is not NAME=VALUE");
    }
    Ok((label, sets))
}

/// Numbers of a metrics JSON by their dotted path.
pub fn flatten(prefix: &str, value: &Value, out: &mut Vec<(String, f64)>) {
    match value {
        Value::Object(map) => {
            for (k, v) in map {
                let key = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&key, v, out);
            }
        }
        Value::Number(n) => out.extend(n.as_f64().map(|x| (prefix.to_string(), x))),
        _ => {}
    }
}

/// `--offset` puts the measured test on the simulation's clock, which runs from 0 to `stop`: refused
/// when nothing of the test is left after 0 s, or when the runs to `stop` would exceed the
/// communication steps a run may have (the refusal names the offset, not the step it implies).
fn check_offset(args: &Args, measured: &Table, md: &ModelDescription, stop: f64) -> Result<()> {
    let short = optimise::study::schema::short;
    let first = measured.time.first().copied().unwrap_or(0.0) + args.offset;
    if stop <= 0.0 {
        bail!(
            "--offset {} s puts the measured test at {} … {} s on the simulation's clock, which starts at 0 s: give an offset that leaves part of the test after 0",
            short(args.offset),
            short(first),
            short(stop)
        );
    }
    let step = args
        .step
        .or(md.default_experiment.as_ref().and_then(|d| d.step_size))
        .unwrap_or(stop / 500.0);
    let steps = stop / step;
    let most = optimise::study::limits::STEPS;
    if steps > most {
        bail!(
            "--offset {} s: the runs would last to {} s, {} communication steps of {} s; a run may have at most {}: give an offset of the order of the test's own length ({} s)",
            short(args.offset),
            short(stop),
            short(steps.round()),
            short(step),
            short(most),
            short(
                measured.time.last().copied().unwrap_or(0.0)
                    - measured.time.first().copied().unwrap_or(0.0)
            )
        );
    }
    Ok(())
}

/// Run the comparison and write what it found.
pub fn run(args: &Args) -> Result<()> {
    if !args.offset.is_finite() {
        bail!("--offset {}: give a finite number of seconds", args.offset);
    }
    let fmu = crate::load_fmu(&args.fmu, "")?;
    let md = fmu.model_description();
    let measured = Table::read_csv(&args.measured, md)?;
    let inputs = InputTable::inputs_of(
        &simulate::read_text(&args.measured)?,
        &args.measured.display().to_string(),
        md,
    )?
    .map(|table| table.shifted(args.offset));
    let simulations = simulations(args, &fmu, &measured, inputs.as_ref())?;
    let signals = signals(args, &measured, &simulations, inputs.as_ref())?;
    std::fs::create_dir_all(&args.out).with_context(|| format!("{}", args.out.display()))?;
    let unit_of = |name: &str| unit(&measured, name);

    say!(
        "kingpin compare: {} ({} samples, {} s to {} s, offset {} s), {} signals, {} simulations",
        args.measured.display(),
        measured.time.len(),
        measured.time.first().copied().unwrap_or(0.0),
        measured.time.last().copied().unwrap_or(0.0),
        args.offset,
        signals.len(),
        simulations.len()
    )?;
    let scores = errors(args, &measured, &simulations, &signals)?;
    let ranking = ranking(&scores, &simulations)?;
    metrics(args, &measured, &simulations, &ranking)?;
    overlay(
        &args.out.join("compare.svg"),
        &measured,
        &simulations,
        &signals,
        args.offset,
        unit_of,
    )?;
    say!("wrote {}", args.out.display())?;
    Ok(())
}

/// The unit of the measured column `name` ("1" when it has none).
fn unit<'a>(measured: &'a Table, name: &str) -> &'a str {
    measured
        .names
        .iter()
        .position(|n| n == name)
        .map_or("1", |i| measured.units[i].as_str())
}

/// The simulations to compare: the `--simulated` tables as given, then each `--variant` (or one
/// plain simulation when there is neither) run over the measured record with its inputs.
fn simulations(
    args: &Args,
    fmu: &fmi::import::Fmu,
    measured: &Table,
    inputs: Option<&InputTable>,
) -> Result<Vec<(String, Table)>> {
    let md = fmu.model_description();
    let variants = args
        .variant
        .iter()
        .map(|v| parse_variant(v))
        .collect::<Result<Vec<_>>>()?;
    let mut simulations: Vec<(String, Table)> = Vec::new();
    for path in &args.simulated {
        let label = path.file_stem().map_or_else(
            || path.display().to_string(),
            |s| s.to_string_lossy().into(),
        );
        simulations.push((label, Table::read_csv(path, md)?));
    }
    let runs = if variants.is_empty() && simulations.is_empty() {
        vec![("simulation".to_string(), Vec::new())]
    } else {
        variants
    };
    let labels: Vec<&String> = simulations
        .iter()
        .map(|(l, _)| l)
        .chain(runs.iter().map(|(l, _)| l))
        .collect();
    if let Some(label) = labels
        .iter()
        .enumerate()
        .find_map(|(i, l)| labels[..i].contains(l).then_some(l))
    {
        bail!("two simulations are labelled \"{label}\": give each its own label");
    }
    let stop = measured.time.last().copied().unwrap_or(0.0) + args.offset;
    check_offset(args, measured, md, stop)?;
    let steered = measured_amplitude(args, measured, &runs);
    for (label, sets) in runs {
        let mut set = steered
            .iter()
            .cloned()
            .chain(args.set.clone())
            .collect::<Vec<_>>();
        set.extend(sets);
        let run = simulate::Args {
            fmu: args.fmu.clone(),
            manoeuvre: args.manoeuvre.clone(),
            set,
            stop_time: Some(stop),
            step: args.step,
            ..simulate::Args::default()
        };
        let table = simulate::simulate_with(&run, fmu, inputs)
            .with_context(|| format!("simulating {label}"))?;
        simulations.push((label, table));
    }
    Ok(simulations)
}

/// A measured step or constant-steer test has one steering input: unless a run sets
/// `manoeuvre.steering_amplitude`, every run is steered with the test's, the mean of its
/// `steering.wheel_angle_applied` over the plateau (the samples within 10 % of the largest), rather
/// than each car with its own steady-turn angle for the target lateral acceleration. Says so.
fn measured_amplitude(
    args: &Args,
    measured: &Table,
    runs: &[(String, Vec<String>)],
) -> Option<String> {
    const AMPLITUDE: &str = "manoeuvre.steering_amplitude";
    let plateau = matches!(
        args.manoeuvre.as_deref(),
        Some("iso7401_step" | "iso4138_constant_steer")
    );
    let sets = args.set.iter().chain(runs.iter().flat_map(|(_, s)| s));
    let given = sets
        .filter_map(|s| s.split_once('='))
        .any(|(name, _)| name.trim() == AMPLITUDE);
    let angle = measured.column("steering.wheel_angle_applied")?;
    if !plateau || given || runs.is_empty() {
        return None;
    }
    let largest = angle.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
    let held: Vec<f64> = angle
        .iter()
        .copied()
        .filter(|a| a.abs() >= 0.9 * largest)
        .collect();
    let n = held.len() as f64;
    let amplitude = held.iter().sum::<f64>() / n.max(1.0);
    if !(amplitude.is_finite() && amplitude != 0.0) {
        return None;
    }
    let spread = held.iter().map(|a| (a - amplitude).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    println!(
        "every run steered with the test's amplitude, {:.3} ± {:.3} deg: the mean of \
         steering.wheel_angle_applied over its plateau and its standard error ({} samples); \
         --set {AMPLITUDE}=… overrides it",
        amplitude.to_degrees(),
        (spread / n).sqrt().to_degrees(),
        held.len()
    );
    Some(format!("{AMPLITUDE}={amplitude}"))
}

/// The signals compared: `--signals`, each checked to be in the measured table and in every
/// simulation, or else every measured column the simulations have that is not an input.
fn signals(
    args: &Args,
    measured: &Table,
    simulations: &[(String, Table)],
    inputs: Option<&InputTable>,
) -> Result<Vec<String>> {
    let driven: Vec<&String> = inputs.iter().flat_map(|t| t.names()).collect();
    let signals: Vec<String> = if args.signals.is_empty() {
        measured
            .names
            .iter()
            .filter(|n| !driven.contains(n))
            .filter(|n| simulations.iter().all(|(_, s)| s.names.contains(n)))
            .cloned()
            .collect()
    } else {
        for s in &args.signals {
            if !measured.names.contains(s) {
                bail!(
                    "--signals {s}: the measured table has no such column (it has {})",
                    measured.names.join(", ")
                );
            }
            if let Some((label, _)) = simulations.iter().find(|(_, t)| !t.names.contains(s)) {
                bail!("--signals {s}: the simulation {label} has no such signal");
            }
        }
        args.signals.clone()
    };
    if signals.is_empty() {
        bail!(
            "{}: no measured column is a signal of the simulations (columns: {})",
            args.measured.display(),
            measured.names.join(", ")
        );
    }
    Ok(signals)
}

/// Each signal's error in each simulation, printed and written to `compare.csv`; returns each
/// simulation's RMS errors over the signal's range.
fn errors(
    args: &Args,
    measured: &Table,
    simulations: &[(String, Table)],
    signals: &[String],
) -> Result<Vec<Vec<f64>>> {
    let unit_of = |name: &str| unit(measured, name);
    say!(
        "{:<36} {:<8} {:<24} {:>12} {:>12} {:>9} {:>10}",
        "signal",
        "unit",
        "simulation",
        "RMS error",
        "peak error",
        "at (s)",
        "RMS/range"
    )?;
    let mut csv = csv::Writer::from_path(args.out.join("compare.csv"))
        .with_context(|| format!("{}", args.out.join("compare.csv").display()))?;
    csv.write_record([
        "simulation",
        "signal",
        "unit",
        "rms_error",
        "peak_error",
        "peak_error_time",
        "rms_error_over_range",
    ])?;
    let mut scores = vec![Vec::new(); simulations.len()];
    for signal in signals {
        let m = measured.column(signal).unwrap_or_default();
        for (k, (label, table)) in simulations.iter().enumerate() {
            let s = table.column(signal).unwrap_or_default();
            let Some(e) = signal_error((&measured.time, &m), (&table.time, &s), args.offset) else {
                bail!("{label}: its record does not overlap the measured one in time");
            };
            scores[k].push(e.relative);
            say!(
                "{:<36} {:<8} {:<24} {:>12.4e} {:>12.4e} {:>9.3} {:>9.2} %",
                signal,
                unit_of(signal),
                label,
                e.rms,
                e.peak,
                e.peak_time,
                100.0 * e.relative
            )?;
            csv.write_record([
                label.as_str(),
                signal,
                unit_of(signal),
                &e.rms.to_string(),
                &e.peak.to_string(),
                &e.peak_time.to_string(),
                &e.relative.to_string(),
            ])?;
        }
    }
    csv.flush()?;
    Ok(scores)
}

/// The simulations ranked by their mean RMS error over range, best first, printed.
fn ranking<'a>(
    scores: &[Vec<f64>],
    simulations: &'a [(String, Table)],
) -> Result<Vec<(f64, &'a str)>> {
    let mut ranking: Vec<(f64, &str)> = scores
        .iter()
        .zip(simulations)
        .map(|(s, (label, _))| {
            let finite: Vec<f64> = s.iter().copied().filter(|v| v.is_finite()).collect();
            (
                finite.iter().sum::<f64>() / finite.len().max(1) as f64,
                label.as_str(),
            )
        })
        .collect();
    ranking.sort_by(|a, b| a.0.total_cmp(&b.0));
    let ranked: Vec<String> = ranking
        .iter()
        .map(|(score, label)| format!("{label} ({:.2} %)", 100.0 * score))
        .collect();
    say!(
        "best match: {} — mean RMS error over range, best first: {}",
        ranking.first().map_or("", |r| r.1),
        ranked.join(", ")
    )?;

    Ok(ranking)
}

/// The test's metrics of the measured record and of each simulation, printed side by side and
/// written with the ranking to `metrics.json`.
fn metrics(
    args: &Args,
    measured: &Table,
    simulations: &[(String, Table)],
    ranking: &[(f64, &str)],
) -> Result<()> {
    let metrics_of = |table: &Table| {
        crate::manoeuvre_report::test_metrics(args.manoeuvre.as_deref(), table)
            .unwrap_or_else(|e| json!({ "unavailable": e.to_string() }))
    };
    let measured_metrics = metrics_of(measured);
    let simulated_metrics: Vec<Value> = simulations.iter().map(|(_, t)| metrics_of(t)).collect();
    let mut rows = Vec::new();
    flatten("", &measured_metrics, &mut rows);
    if !rows.is_empty() {
        say!(
            "{} metrics, measured then each simulation:",
            args.manoeuvre.as_deref().unwrap_or("test")
        )?;
        let flat: Vec<Vec<(String, f64)>> = simulated_metrics
            .iter()
            .map(|m| {
                let mut out = Vec::new();
                flatten("", m, &mut out);
                out
            })
            .collect();
        for (key, value) in &rows {
            let others: Vec<String> = flat
                .iter()
                .map(|f| {
                    f.iter()
                        .find(|(k, _)| k == key)
                        .map_or("-".into(), |(_, v)| format!("{v:.5}"))
                })
                .collect();
            say!("  {key:<34} {value:>12.5} | {}", others.join(" | "))?;
        }
    }
    let report = json!({
        "measured": measured_metrics,
        "simulations": simulations
            .iter()
            .zip(&simulated_metrics)
            .map(|((label, _), m)| (label.clone(), m.clone()))
            .collect::<serde_json::Map<_, _>>(),
        "ranking": ranking.iter().map(|(s, l)| json!({"simulation": l, "rms_error_over_range": s})).collect::<Vec<_>>(),
    });
    let path = args.out.join("metrics.json");
    std::fs::write(&path, serde_json::to_string_pretty(&report)?)
        .with_context(|| format!("{}", path.display()))?;
    Ok(())
}

/// One panel per signal: the measured samples as points, each simulation as a line.
pub fn overlay<'a>(
    path: &Path,
    measured: &Table,
    simulations: &[(String, Table)],
    signals: &[String],
    offset: f64,
    unit_of: impl Fn(&str) -> &'a str,
) -> Result<()> {
    // At most about 2000 points per series keep the SVG small.
    let thin = |n: usize| (n / 2000).max(1);
    let charts: Vec<(String, String, Vec<Series>)> = signals
        .iter()
        .map(|signal| {
            let m = measured.column(signal).unwrap_or_default();
            let mut series = vec![Series {
                name: "measured".into(),
                points: measured
                    .time
                    .iter()
                    .zip(&m)
                    .step_by(thin(m.len()))
                    .map(|(&t, &v)| (t + offset, v))
                    .collect(),
                style: Style::Points,
            }];
            for (label, table) in simulations {
                let s = table.column(signal).unwrap_or_default();
                series.push(Series {
                    name: label.clone(),
                    points: table
                        .time
                        .iter()
                        .zip(&s)
                        .step_by(thin(s.len()))
                        .map(|(&t, &v)| (t, v))
                        .collect(),
                    style: Style::Line,
                });
            }
            (
                signal.clone(),
                format!("{signal} ({})", unit_of(signal)),
                series,
            )
        })
        .collect();
    let axes: Vec<Axes> = charts
        .iter()
        .map(|(title, y, _)| Axes {
            title,
            x: "time (s)",
            y,
            log_x: false,
            log_y: false,
        })
        .collect();
    let panels_in: Vec<(&Axes, &[Series])> = axes
        .iter()
        .zip(&charts)
        .map(|(a, (_, _, s))| (a, s.as_slice()))
        .collect();
    panels(path, &panels_in, 1, (760, 260))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_of_a_shifted_line() {
        // Simulated y = t on a fine grid, measured y = t − 0.1 on a coarse one: the error is 0.1
        // everywhere; with the offset that undoes a clock shift, zero.
        let fine: Vec<f64> = (0..=1000).map(|k| k as f64 * 1e-3).collect();
        let coarse: Vec<f64> = (0..=10).map(|k| k as f64 * 0.1).collect();
        let measured: Vec<f64> = coarse.iter().map(|t| t - 0.1).collect();
        let e = signal_error((&coarse, &measured), (&fine, &fine), 0.0)
            .unwrap_or_else(|| panic!("overlap"));
        assert!((e.rms - 0.1).abs() < 1e-12 && (e.peak - 0.1).abs() < 1e-12);
        assert!((e.relative - 0.1).abs() < 1e-12);
        let shifted: Vec<f64> = coarse.iter().map(|t| t + 0.1).collect();
        let e = signal_error((&coarse, &coarse), (&fine, &fine), 0.0);
        assert!(e.is_some_and(|e| e.rms < 1e-12));
        let e = signal_error((&shifted[..9], &shifted[..9]), (&fine, &fine), -0.1)
            .unwrap_or_else(|| panic!("overlap"));
        assert!((e.rms - 0.1).abs() < 1e-12, "{}", e.rms);
        assert!(signal_error((&coarse, &coarse), (&[5.0, 6.0], &[0.0, 0.0]), 0.0).is_none());
    }

    #[test]
    fn variants_parse() {
        let ok = |t: &str| parse_variant(t).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(ok("nominal"), ("nominal".into(), vec![]));
        assert_eq!(
            ok("soft: a=1, b=2"),
            ("soft".into(), vec!["a=1".into(), "b=2".into()])
        );
        assert_eq!(ok("a=1"), ("a=1".into(), vec!["a=1".into()]));
        assert!(parse_variant(": a=1").is_err());
        assert!(parse_variant("x: a").is_err());
    }
}
