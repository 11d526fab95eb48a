//! `kingpin sensitivity STUDY.toml`: the library's sensitivities of every objective and constraint
//! output — first-order and total Sobol' indices with bootstrap intervals, the regression's
//! coefficients in the inputs' units with its intercept, SRC and SRRC with R² — printed as a table
//! and written as `sensitivity.csv` and a bar chart `sensitivity.svg`.

use std::path::PathBuf;

use anyhow::{Result, anyhow};
use optimise::study::{CompiledStudy, FmuStudy};

use crate::optimise::{read_study, study_fmu};

/// Arguments of `kingpin sensitivity`.
#[derive(clap::Args)]
pub struct Args {
    /// Study file (TOML); without it, the embedded default study.
    study: Option<PathBuf>,
    /// Latin-hypercube samples for the regression.
    #[arg(long, default_value_t = 128, value_parser = crate::whole::<usize>, allow_negative_numbers = true)]
    samples: usize,
    /// Base sample size N of Saltelli's design for the Sobol' indices: N (k + 2) samples for k
    /// inputs; 0 skips them.
    #[arg(long, default_value_t = 128, value_parser = crate::whole::<usize>, allow_negative_numbers = true)]
    sobol: usize,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = crate::whole::<usize>, allow_negative_numbers = true)]
    threads: Option<usize>,
    /// Output folder (sensitivity.csv, sensitivity.svg).
    #[arg(long, default_value = "target/sensitivity")]
    out: PathBuf,
}

/// The command.
pub fn run(args: &Args) -> Result<()> {
    let threads = crate::check_threads(args.threads)?;
    let most = optimise::study::schema::limits::SAMPLES;
    if !(4..=most).contains(&args.samples) {
        anyhow::bail!("--samples {}: give 4 to {most}", args.samples);
    }
    if args.sobol != 0 && !(16..=most).contains(&args.sobol) {
        anyhow::bail!("--sobol {}: give 0 (none) or 16 to {most}", args.sobol);
    }
    let (study, _, origin) = read_study(args.study.as_deref())?;
    let path = study_fmu(&study);
    let fmu = crate::load_fmu(
        std::path::Path::new(path),
        " (build it with scripts/build-fmu)",
    )?;
    let compiled = CompiledStudy::new(&study, fmu.model_description())
        .map_err(|e| anyhow!("{origin}: {e}"))?;
    let problem = FmuStudy::new(compiled, &fmu, threads)?;
    let k = study.design.len() + study.uncertain.len() + study.noise.len();
    say!(
        "kingpin sensitivity: {origin}, {} Latin-hypercube samples and {} Saltelli samples (N = {}) of {} design, {} uncertain and {} noise inputs, seed {}",
        args.samples,
        args.sobol * (k + 2),
        args.sobol,
        study.design.len(),
        study.uncertain.len(),
        study.noise.len(),
        study.seed
    )?;
    let result = optimise::sensitivity::analyse(&study, &problem, args.samples, args.sobol)?;
    let inputs = &result.inputs;
    std::fs::create_dir_all(&args.out)?;
    let mut csv = csv::Writer::from_path(args.out.join("sensitivity.csv"))?;
    let mut header = vec![
        "output".to_string(),
        "measure".to_string(),
        "R2".to_string(),
        "intercept".to_string(),
    ];
    header.extend(inputs.iter().cloned());
    csv.write_record(&header)?;
    let mut bars = Vec::new();
    for o in &result.outputs {
        let (label, r2, rr2) = (&o.label, o.r2, o.rank_r2);
        say!(
            "\n{label}\n  {:<44} {:>21} {:>21} {:>12} {:>8} {:>8}   (R² {r2:.3}, rank R² {rr2:.3}; intercept {:.6e})",
            "input",
            "S1 [95 % interval]",
            "ST [95 % interval]",
            "coefficient",
            "SRC",
            "SRRC",
            o.intercept
        )?;
        let interval = |e: &optimise::sensitivity::Estimate| {
            format!("{:.3} [{:.3}, {:.3}]", e.value, e.low, e.high)
        };
        for (j, name) in inputs.iter().enumerate() {
            let (s1, st) = o
                .sobol
                .as_ref()
                .map_or((String::from("-"), String::from("-")), |s| {
                    (interval(&s.first[j]), interval(&s.total[j]))
                });
            say!(
                "  {name:<44} {s1:>21} {st:>21} {:>12.4e} {:>8.3} {:>8.3}",
                o.coefficients[j],
                o.src[j],
                o.srrc[j]
            )?;
        }
        let mut rows: Vec<(String, Vec<f64>, String, String)> = vec![
            (
                "SRC".into(),
                o.src.clone(),
                format!("{r2:.6}"),
                String::new(),
            ),
            (
                "SRRC".into(),
                o.srrc.clone(),
                format!("{rr2:.6}"),
                String::new(),
            ),
            (
                "coefficient (SI units)".into(),
                o.coefficients.clone(),
                format!("{r2:.6}"),
                format!("{:e}", o.intercept),
            ),
        ];
        if let Some(s) = &o.sobol {
            let pick = |v: &[optimise::sensitivity::Estimate],
                        f: fn(&optimise::sensitivity::Estimate) -> f64| {
                v.iter().map(f).collect::<Vec<f64>>()
            };
            for (name, v) in [("S1", &s.first), ("ST", &s.total)] {
                rows.push((
                    name.into(),
                    pick(v, |e| e.value),
                    String::new(),
                    String::new(),
                ));
                rows.push((
                    format!("{name} low"),
                    pick(v, |e| e.low),
                    String::new(),
                    String::new(),
                ));
                rows.push((
                    format!("{name} high"),
                    pick(v, |e| e.high),
                    String::new(),
                    String::new(),
                ));
            }
        }
        for (measure, c, r, intercept) in rows {
            let mut record = vec![label.clone(), measure, r, intercept];
            record.extend(c.iter().map(|v| format!("{v:e}")));
            csv.write_record(&record)?;
        }
        bars.push((format!("{label} (R² {r2:.2})"), o.src.clone()));
    }
    csv.flush()?;
    crate::plot::bar_chart(
        &args.out.join("sensitivity.svg"),
        "Standardized regression coefficients",
        "SRC (1: output sd per input sd)",
        inputs,
        &bars,
    )?;
    say!(
        "\n{} samples used ({} failed runs left out); wrote {}",
        result.used,
        result.failed,
        args.out.display()
    )?;
    Ok(())
}
