//! `kingpin sensitivity STUDY.toml`: the library's regression sensitivities (SRC, SRRC with R²) of
//! every objective and constraint output, printed as a table and written as `sensitivity.csv` and a
//! bar chart `sensitivity.svg`.

use std::path::PathBuf;

use anyhow::{Context, Result, anyhow};
use fmi::import::Fmu;
use optimise::study::{CompiledStudy, FmuStudy};

use crate::optimise::{read_study, study_fmu};

/// Arguments of `kingpin sensitivity`.
#[derive(clap::Args)]
pub struct Args {
    /// Study file (TOML); without it, the embedded default study.
    study: Option<PathBuf>,
    /// Latin-hypercube samples.
    #[arg(long, default_value_t = 128)]
    samples: usize,
    /// Worker threads (default: all cores).
    #[arg(long)]
    threads: Option<usize>,
    /// Output folder (sensitivity.csv, sensitivity.svg).
    #[arg(long, default_value = "target/sensitivity")]
    out: PathBuf,
}

/// The command.
pub fn run(args: &Args) -> Result<()> {
    crate::check_threads(args.threads)?;
    let most = optimise::study::schema::limits::SAMPLES;
    if !(4..=most).contains(&args.samples) {
        anyhow::bail!("--samples {}: give 4 to {most}", args.samples);
    }
    let (study, _, origin) = read_study(args.study.as_deref())?;
    let path = study_fmu(&study);
    let fmu = Fmu::load(std::path::Path::new(path))
        .with_context(|| format!("cannot load {path} (build it with scripts/build-fmu)"))?;
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let compiled = CompiledStudy::new(&study, fmu.model_description())
        .map_err(|e| anyhow!("{origin}: {e}"))?;
    let problem = FmuStudy::new(compiled, &fmu, threads)?;
    say!(
        "kingpin sensitivity: {origin}, {} Latin-hypercube samples of {} design and {} uncertain inputs, seed {}",
        args.samples,
        study.design.len(),
        study.uncertain.len(),
        study.seed
    )?;
    let result = optimise::sensitivity::analyse(&study, &problem, args.samples)?;
    let inputs = &result.inputs;
    std::fs::create_dir_all(&args.out)?;
    let mut csv = csv::Writer::from_path(args.out.join("sensitivity.csv"))?;
    let mut header = vec![
        "output".to_string(),
        "measure".to_string(),
        "R2".to_string(),
    ];
    header.extend(inputs.iter().cloned());
    csv.write_record(&header)?;
    let mut bars = Vec::new();
    for o in &result.outputs {
        let (label, r2, rr2) = (&o.label, o.r2, o.rank_r2);
        say!(
            "\n{label}\n  {:<44} {:>8} {:>8}   (R² {r2:.3}, rank R² {rr2:.3})",
            "input",
            "SRC",
            "SRRC"
        )?;
        for (j, name) in inputs.iter().enumerate() {
            say!("  {name:<44} {:>8.3} {:>8.3}", o.src[j], o.srrc[j])?;
        }
        for (measure, c, r) in [("SRC", &o.src, r2), ("SRRC", &o.srrc, rr2)] {
            let mut record = vec![label.clone(), measure.to_string(), format!("{r:.6}")];
            record.extend(c.iter().map(|v| format!("{v:.6}")));
            csv.write_record(&record)?;
        }
        bars.push((format!("{label} (R² {r2:.2})"), o.src.clone()));
    }
    csv.flush()?;
    crate::plot::bar_chart(
        &args.out.join("sensitivity.svg"),
        "Standardized regression coefficients",
        "SRC",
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
