//! `--mpi` on every rank, for `kingpin optimise` and `kingpin calibrate`: rank 0 reads the command's
//! input and the FMU, broadcasts them and leads the command with its runs dispatched to the worker
//! ranks; the other ranks build the same runs from the broadcast and serve them. A rank that has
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
use optimise::dispatch::Tasks;
use optimise::mpi::{self, CommandSetup, Communicator, Farmed, Master, Setup};

use crate::optimise::{Args, load_study, parse_benchmark, run_benchmark, run_here, study_fmu};

/// The FMU archive's bytes, to broadcast.
pub fn fmu_bytes(path: &str) -> Result<Vec<u8>> {
    fmi::files::read(
        Path::new(path),
        "an FMU archive",
        fmi::import::MAX_ARCHIVE_BYTES,
    )
    .map_err(|e| anyhow!("fmu: {e}; build it with scripts/build-fmu, or set fmu in the study"))
}

/// Run a command on every rank. On rank 0, `prepare` checks the input and says what the workers
/// build (with the FMU's bytes and what the lead needs), then `lead` runs the command with the
/// worker ranks (None with a single rank: the runs execute here). The other ranks serve.
pub fn on_ranks<P>(
    threads: usize,
    batch: Option<usize>,
    prepare: impl FnOnce() -> Result<(Setup, Vec<u8>, P)>,
    lead: impl FnOnce(Option<Arc<Master>>, &Setup, P) -> Result<()>,
) -> Result<()> {
    let Some(universe) = mpi::initialize() else {
        bail!("MPI was initialised already");
    };
    let world = universe.world();
    optimise::interrupt::install();
    if world.rank() != 0 {
        if let Err(e) = mpi::serve(&world, threads, &build) {
            // Rank 0 may be gone: leave without MPI_Finalize, which would wait for it.
            complain!("kingpin: rank {}: {e:#}", world.rank());
            std::process::exit(2);
        }
        return Ok(());
    }
    let (setup, fmu, prepared) = match prepare() {
        Ok(s) => s,
        Err(e) => {
            if world.size() > 1 {
                mpi::broadcast(&world, &Setup::Quit, &[])?;
            }
            return Err(e);
        }
    };
    if world.size() == 1 {
        say!("--mpi with a single rank: there are no workers, so the runs execute here")?;
        return lead(None, &setup, prepared);
    }
    mpi::broadcast(&world, &setup, &fmu)?;
    let master = match Master::connect(&world, batch) {
        Ok(m) => Arc::new(m),
        Err(e) if optimise::interrupt::received().is_some() => {
            // A rank died while starting: MPI_Finalize would wait for it.
            complain!("kingpin: error: {e}");
            std::process::exit(2);
        }
        Err(e) => return Err(e.into()),
    };
    let result = lead(Some(master.clone()), &setup, prepared);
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

/// A worker's runs of another command than `optimise`, built from rank 0's setup.
fn build(setup: &CommandSetup, fmu: &[u8], threads: usize) -> Result<Box<dyn Tasks>, String> {
    match setup.command.as_str() {
        crate::calibrate::COMMAND => crate::calibrate::worker(setup, fmu, threads)
            .map(|model| Box::new(model) as Box<dyn Tasks>)
            .map_err(|e| format!("{e:#}")),
        other => Err(format!(
            "rank 0 sent the runs of {other}, a command this kingpin does not know"
        )),
    }
}

/// `kingpin optimise … --mpi`: NSGA-II on rank 0, the runs on the workers.
pub fn optimise(args: &Args) -> Result<()> {
    let prepare = || {
        if let Some(name) = args.problem.as_deref() {
            parse_benchmark(name)?;
            return Ok((Setup::Benchmark(name.to_string()), Vec::new(), ()));
        }
        let (study, text, origin) = load_study(args)?;
        let fmu = fmu_bytes(study_fmu(&study))?;
        let inputs = study.inputs.clone();
        Ok((
            Setup::Study {
                text,
                origin,
                inputs,
            },
            fmu,
            (),
        ))
    };
    on_ranks(
        args.threads.unwrap_or(1),
        args.mpi_batch,
        prepare,
        |master, setup, ()| match (master, setup) {
            (Some(master), Setup::Benchmark(name)) => {
                let kind = parse_benchmark(name)?;
                let problem = Farmed {
                    problem: kind.problem(),
                    master: &master,
                };
                run_benchmark(args, kind, &problem, &|| master.report_json())
            }
            (Some(master), _) => run_here(args, Some(master)),
            (None, _) => run_here(args, None),
        },
    )
}

/// `kingpin calibrate … --mpi`: the fit on rank 0, the test runs on the workers. Each worker
/// checks the broadcast study against the broadcast files, as rank 0 did.
pub fn calibrate(args: &crate::calibrate::Args) -> Result<()> {
    let prepare = || {
        let prepared = crate::calibrate::prepare(args)?;
        let fmu = fmu_bytes(&prepared.model.study.fmu)?;
        let setup = Setup::Command(CommandSetup {
            command: crate::calibrate::COMMAND.to_string(),
            text: prepared.text.clone(),
            origin: args.study.display().to_string(),
            files: prepared.files.clone(),
        });
        Ok((setup, fmu, prepared))
    };
    on_ranks(
        args.threads.unwrap_or(1),
        args.mpi_batch,
        prepare,
        |master, _, mut prepared| {
            prepared.model.dispatch = master.map(|m| m as Arc<dyn optimise::dispatch::Dispatch>);
            crate::calibrate::lead(args, prepared)
        },
    )
}
