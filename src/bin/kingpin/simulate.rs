//! `kingpin simulate`: run an FMU through `fmi::import` with start values, an optional input table, and
//! fixed communication steps, and write every output to CSV (units in the header).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use fmi::import::{Fmu, Instance, StepOutcome};
use fmi::model_description::{ModelDescription, VariableType};
use fmi::variables::Causality;

/// Arguments of `kingpin simulate`.
#[derive(clap::Args)]
pub struct Args {
    /// The FMU to simulate.
    #[arg(default_value = "target/fmu/kingpin.fmu")]
    fmu: PathBuf,
    /// Start values, e.g. `--set vehicle.speed=25 --set manoeuvre=external`.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Input table: CSV with a `time` column and one column per input (linearly interpolated).
    #[arg(long)]
    input: Option<PathBuf>,
    /// Start time in s (default: the FMU's DefaultExperiment).
    #[arg(long)]
    start_time: Option<f64>,
    /// Stop time in s (default: the FMU's DefaultExperiment).
    #[arg(long)]
    stop_time: Option<f64>,
    /// Communication step in s (default: the FMU's DefaultExperiment).
    #[arg(long)]
    step: Option<f64>,
    /// Output CSV (default: standard output).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// A value for `--set`, converted to the variable's type.
enum Start {
    Real(u32, f64),
    Integer(u32, i32),
    Boolean(u32, bool),
    Text(u32, String),
}

fn parse_start(md: &ModelDescription, inst: &Instance, assignment: &str) -> Result<Start> {
    let (name, value) = assignment
        .split_once('=')
        .with_context(|| format!("--set {assignment}: expected NAME=VALUE"))?;
    let (vr, ty) = inst.lookup(name.trim())?;
    let value = value.trim();
    let bad = |what: &str| anyhow::anyhow!("--set {name}: \"{value}\" is not {what}");
    Ok(match ty {
        VariableType::Real => Start::Real(vr, value.parse().map_err(|_| bad("a number"))?),
        VariableType::Integer => Start::Integer(vr, value.parse().map_err(|_| bad("an integer"))?),
        VariableType::Boolean => Start::Boolean(vr, matches!(value, "true" | "1")),
        VariableType::String => Start::Text(vr, value.to_string()),
        VariableType::Enumeration => {
            if let Ok(i) = value.parse() {
                return Ok(Start::Integer(vr, i));
            }
            let declared = md
                .variable(name.trim())
                .and_then(|v| v.enumeration.as_ref())
                .map(|e| e.declared_type.clone());
            let items = md
                .type_definitions
                .iter()
                .flat_map(|t| &t.simple_types)
                .filter(|t| Some(&t.name) == declared.as_ref())
                .filter_map(|t| t.enumeration.as_ref())
                .flat_map(|e| &e.items)
                .collect::<Vec<_>>();
            match items.iter().find(|i| i.name == value) {
                Some(item) => Start::Integer(vr, item.value),
                None => {
                    let names: Vec<&str> = items.iter().map(|i| i.name.as_str()).collect();
                    bail!(
                        "--set {name}: \"{value}\" is not one of {}",
                        names.join(", ")
                    )
                }
            }
        }
    })
}

fn apply(inst: &mut Instance, start: &Start) -> Result<()> {
    match start {
        Start::Real(vr, v) => inst.set_real(&[*vr], &[*v])?,
        Start::Integer(vr, v) => inst.set_integer(&[*vr], &[*v])?,
        Start::Boolean(vr, v) => inst.set_boolean(&[*vr], &[*v])?,
        Start::Text(vr, v) => inst.set_string(&[*vr], &[v.as_str()])?,
    }
    Ok(())
}

/// A time table of Real inputs, linearly interpolated and held beyond its ends.
struct InputTable {
    vrs: Vec<u32>,
    times: Vec<f64>,
    rows: Vec<Vec<f64>>,
}

impl InputTable {
    fn read(path: &PathBuf, inst: &Instance) -> Result<InputTable> {
        let mut reader =
            csv::Reader::from_path(path).with_context(|| format!("{}", path.display()))?;
        let headers = reader.headers()?.clone();
        if headers.get(0).map(|h| h.trim()) != Some("time") {
            bail!("{}: the first column must be named time", path.display());
        }
        let mut vrs = Vec::new();
        for h in headers.iter().skip(1) {
            let name = h.split(" [").next().unwrap_or(h).trim();
            match inst.lookup(name)? {
                (vr, VariableType::Real) => vrs.push(vr),
                (_, t) => bail!(
                    "{}: input {name} is {t:?}; only Real inputs can be tabulated",
                    path.display()
                ),
            }
        }
        let (mut times, mut rows) = (Vec::new(), Vec::new());
        for (line, record) in reader.records().enumerate() {
            let record = record?;
            let values: Vec<f64> = record
                .iter()
                .map(|v| v.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .with_context(|| {
                    format!(
                        "{}: row {} has a value that is not a number",
                        path.display(),
                        line + 2
                    )
                })?;
            times.push(values[0]);
            rows.push(values[1..].to_vec());
        }
        if times.is_empty() || times.windows(2).any(|w| w[1] < w[0]) {
            bail!(
                "{}: needs at least one row and non-decreasing times",
                path.display()
            );
        }
        Ok(InputTable { vrs, times, rows })
    }

    fn at(&self, t: f64) -> Vec<f64> {
        let n = self.times.len();
        if t <= self.times[0] {
            return self.rows[0].clone();
        }
        if t >= self.times[n - 1] {
            return self.rows[n - 1].clone();
        }
        let i = self.times.partition_point(|&x| x <= t) - 1;
        let (t0, t1) = (self.times[i], self.times[i + 1]);
        if t == t0 || t1 == t0 {
            return self.rows[i].clone();
        }
        let w = (t - t0) / (t1 - t0);
        self.rows[i]
            .iter()
            .zip(&self.rows[i + 1])
            .map(|(a, b)| a + w * (b - a))
            .collect()
    }
}

/// Run the simulation.
pub fn run(args: &Args) -> Result<()> {
    let fmu =
        Fmu::load(&args.fmu).with_context(|| format!("cannot load {}", args.fmu.display()))?;
    let md = fmu.model_description().clone();
    let de = md.default_experiment.clone().unwrap_or_default();
    let start = args.start_time.or(de.start_time).unwrap_or(0.0);
    let stop = args.stop_time.or(de.stop_time).unwrap_or(start + 1.0);
    let step = args.step.or(de.step_size).unwrap_or((stop - start) / 500.0);
    if !(step.is_finite() && step > 0.0 && stop.is_finite() && stop > start) {
        bail!(
            "need stop time > start time and a positive step (got start {start}, stop {stop}, step {step})"
        );
    }
    let mut inst = fmu.instantiate("kingpin-simulate", false)?;
    let starts: Vec<Start> = args
        .set
        .iter()
        .map(|a| parse_start(&md, &inst, a))
        .collect::<Result<_>>()?;
    let inputs = args
        .input
        .as_ref()
        .map(|p| InputTable::read(p, &inst))
        .transpose()?;
    let outputs: Vec<(u32, String)> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Output && v.variable_type() == Some(VariableType::Real)
        })
        .map(|v| {
            let unit = v
                .real
                .as_ref()
                .and_then(|r| r.unit.clone())
                .unwrap_or_else(|| "1".into());
            (v.value_reference, format!("{} [{unit}]", v.name))
        })
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|o| o.0).collect();

    inst.setup_experiment(start, Some(stop))?;
    for s in &starts {
        apply(&mut inst, s)?;
    }
    inst.enter_initialization_mode()?;
    if let Some(table) = &inputs {
        inst.set_real(&table.vrs, &table.at(start))?;
    }
    inst.exit_initialization_mode()?;

    let sink: Box<dyn std::io::Write> = match &args.out {
        Some(p) => Box::new(std::fs::File::create(p).with_context(|| format!("{}", p.display()))?),
        None => Box::new(std::io::stdout()),
    };
    let mut csv = csv::Writer::from_writer(sink);
    let mut header = vec!["time [s]".to_string()];
    header.extend(outputs.iter().map(|o| o.1.clone()));
    csv.write_record(&header)?;
    let mut values = vec![0.0; vrs.len()];
    let record =
        |csv: &mut csv::Writer<Box<dyn std::io::Write>>, t: f64, values: &[f64]| -> Result<()> {
            let mut row = vec![format!("{t}")];
            row.extend(values.iter().map(|v| format!("{v:e}")));
            csv.write_record(&row)?;
            Ok(())
        };
    inst.get_real(&vrs, &mut values)?;
    record(&mut csv, start, &values)?;
    // Communication points as start + n·h: no accumulated rounding, the same grid FMPy uses.
    let n = ((stop - start) / step - 1e-9).ceil() as u64;
    for k in 0..n {
        let t = start + k as f64 * step;
        let h = (start + (k + 1) as f64 * step).min(stop) - t;
        if let Some(table) = &inputs {
            inst.set_real(&table.vrs, &table.at(t))?;
        }
        match inst.do_step(t, h)? {
            StepOutcome::Completed => {}
            StepOutcome::Discarded {
                last_successful_time,
            } => {
                let why: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
                csv.flush()?;
                bail!(
                    "the FMU stopped at t = {last_successful_time} s: {}",
                    why.join("; ")
                );
            }
        }
        inst.get_real(&vrs, &mut values)?;
        record(&mut csv, t + h, &values)?;
    }
    csv.flush()?;
    inst.terminate()?;
    Ok(())
}
