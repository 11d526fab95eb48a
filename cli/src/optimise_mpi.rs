//! `kingpin optimise … --mpi` on every rank: rank 0 reads the study and the FMU, broadcasts them, and
//! runs NSGA-II with its runs dispatched to the worker ranks; the other ranks serve. A rank that has
//! lost a peer leaves without MPI_Finalize, which would wait for the dead rank.

use std::path::Path;
use std::sync::Arc;

use anyhow::{Result, anyhow, bail};

/// A line on standard error that cannot fail (the process is about to leave anyway).
macro_rules! complain {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}
use optimise::mpi::{self, Communicator, Farmed, Master, Setup};

use crate::optimise::{Args, load_study, parse_benchmark, run_benchmark, run_here, study_fmu};

/// Rank 0: what to broadcast for `args`, with the FMU's bytes.
fn setup(args: &Args) -> Result<(Setup, Vec<u8>)> {
    if let Some(name) = args.problem.as_deref() {
        parse_benchmark(name)?;
        return Ok((Setup::Benchmark(name.to_string()), Vec::new()));
    }
    let (study, text, origin) = load_study(args)?;
    let path = study_fmu(&study);
    let fmu = fmi::files::read(
        Path::new(path),
        "an FMU archive",
        fmi::import::MAX_ARCHIVE_BYTES,
    )
    .map_err(|e| anyhow!("fmu: {e}; build it with scripts/build-fmu, or set fmu in the study"))?;
    let inputs = study.inputs.clone();
    Ok((
        Setup::Study {
            text,
            origin,
            inputs,
        },
        fmu,
    ))
}

/// The command on every rank.
pub fn run(args: &Args) -> Result<()> {
    let Some(universe) = mpi::initialize() else {
        bail!("MPI was initialised already");
    };
    let world = universe.world();
    optimise::interrupt::install();
    let threads = args.threads.unwrap_or(1);
    if world.rank() != 0 {
        if let Err(e) = mpi::serve(&world, threads) {
            // Rank 0 may be gone: leave without MPI_Finalize, which would wait for it.
            complain!("kingpin: rank {}: {e:#}", world.rank());
            std::process::exit(2);
        }
        return Ok(());
    }
    if world.size() == 1 {
        say!("--mpi with a single rank: there are no workers, so the runs execute here")?;
        return run_here(args, None);
    }
    let (setup, fmu) = match setup(args) {
        Ok(s) => s,
        Err(e) => {
            mpi::broadcast(&world, &Setup::Quit, &[])?;
            return Err(e);
        }
    };
    mpi::broadcast(&world, &setup, &fmu)?;
    let master = match Master::connect(&world, args.mpi_batch) {
        Ok(m) => Arc::new(m),
        Err(e) if optimise::interrupt::received().is_some() => {
            // A rank died while starting: MPI_Finalize would wait for it.
            complain!("kingpin: error: {e}");
            std::process::exit(2);
        }
        Err(e) => return Err(e.into()),
    };
    let result = match &setup {
        Setup::Benchmark(name) => {
            let kind = parse_benchmark(name)?;
            let problem = Farmed {
                problem: kind.problem(),
                master: &master,
            };
            run_benchmark(args, kind, &problem, &|| master.report_json())
        }
        _ => run_here(args, Some(master.clone())),
    };
    if master.lost() {
        // A worker is gone: MPI_Finalize would wait for it. mpirun is ending the job anyway.
        if let Err(e) = &result {
            complain!("kingpin: error: {e:#}");
        }
        std::process::exit(2);
    }
    mpi::stop_workers(&world);
    result
}
