//! Dispatch to MPI ranks (cargo feature `mpi`; rsmpi over the system's MPI library): rank 0 is the
//! NSGA-II master and writes every output; ranks 1… are workers. Rank 0 broadcasts the study text
//! and the FMU's bytes once (so the workers need no shared file system), each worker answers with a
//! hello (its host, pid and whether it could load the FMU), then serves batches of runs on its own
//! FMU instances and threads until told to stop.
//!
//! Dispatch is dynamic self-scheduling (Tang & Yew 1986; see docs/optimiser.md): every worker holds one batch of
//! consecutive tasks and gets the next one as soon as it returns its results, so a slow run delays
//! only its own worker. Results are stored by task index, so `pareto.csv` does not depend on the
//! number of ranks, their speed or the batch size.
//!
//! Messages are little-endian byte strings: a batch is `[id u64][count u32]` then per task
//! `[len u32][len × f64]`; its results are `[id u64][count u32]` then per task `[ok u8][len u32]`
//! and `len` f64 values (ok) or `len` UTF-8 bytes (the failure).

use std::ops::Range;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use mpi::Threading;
use mpi::point_to_point::MatchedReceiveVec;
use mpi::topology::SimpleCommunicator;
use mpi::traits::{Destination, Root, Source};

use crate::Error;
use crate::benchmarks::{Benchmark, BenchmarkProblem};
use crate::dispatch::{Dispatch, Task, TaskResult, Tasks};
use crate::problem::{Evaluation, Problem};
use crate::study::{CompiledStudy, FmuStudy, Study};

const TAG_BATCH: i32 = 1;
const TAG_STOP: i32 = 2;
const TAG_RESULT: i32 = 3;
const TAG_HELLO: i32 = 4;

/// What every worker needs to build its problem, broadcast once by rank 0.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub enum Setup {
    /// Rank 0 could not start (a bad study, say): the workers leave.
    Quit,
    /// A benchmark problem by name.
    Benchmark(String),
    /// A study's text (the FMU's bytes follow in a second broadcast).
    Study {
        /// The study file's text.
        text: String,
        /// How to name it in messages.
        origin: String,
        /// Its input tables, by path (so the workers need no shared file system).
        inputs: std::collections::BTreeMap<String, String>,
    },
    /// Another command's runs (`kingpin calibrate`'s, say), which the worker's [`serve`] is told
    /// how to build (the FMU's bytes follow in a second broadcast).
    Command(CommandSetup),
}

/// What a worker needs to build another command's runs: the command, its input file's text and the
/// files that names, by path.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct CommandSetup {
    /// The command, as the builder given to [`serve`] knows it.
    pub command: String,
    /// Its input file's text.
    pub text: String,
    /// How to name it in messages.
    pub origin: String,
    /// The files it names, by path.
    pub files: std::collections::BTreeMap<String, String>,
}

/// How a worker builds a [`Setup::Command`]'s runs from the setup, the FMU's bytes and its threads.
pub type Build<'a> = &'a dyn Fn(&CommandSetup, &[u8], usize) -> Result<Box<dyn Tasks>, String>;

/// A worker's answer to the setup.
#[derive(serde::Serialize, serde::Deserialize)]
struct Hello {
    host: String,
    pid: u32,
    threads: usize,
    /// Why the worker cannot serve (the FMU does not load on its host, say).
    error: Option<String>,
}

/// A worker rank as rank 0 knows it.
struct Worker {
    rank: i32,
    host: String,
    pid: u32,
    threads: usize,
}

/// Counters for `summary.json` and `scripts/bench-mpi`.
#[derive(Default)]
struct Stats {
    dispatches: u64,
    tasks: u64,
    batches: u64,
    bytes_sent: u64,
    bytes_received: u64,
    /// Wall time inside `Dispatch::run` (sending, waiting and storing).
    dispatch_seconds: f64,
}

/// Rank 0's side: the worker ranks and the dispatch of batches to them.
pub struct Master {
    workers: Vec<Worker>,
    host: String,
    /// Tasks per batch (None: automatic).
    batch: Option<usize>,
    stats: Mutex<Stats>,
    /// Set once a worker is gone: no more messages may be sent, nor MPI finalised.
    lost: AtomicBool,
}

/// Wait for a message from `source` (any rank if None) with `tag` (any if None). It polls: busy
/// for the first millisecond, for a quick answer (a round trip is a few µs; with only 100 µs of
/// spinning most answers here fell into the sleep), then with sleeps growing to 0.5 ms, so that a
/// waiting rank leaves its core to the FMU runs (MPI's own blocking receive spins) and still
/// notices a termination signal.
fn wait(
    world: &SimpleCommunicator,
    source: Option<i32>,
    tag: Option<i32>,
    on_signal: &dyn Fn(&str) -> String,
) -> Result<(Vec<u8>, i32, i32), String> {
    let started = Instant::now();
    let mut pause = Duration::from_micros(20);
    loop {
        let probe = match (source, tag) {
            (Some(r), Some(t)) => world.process_at_rank(r).immediate_matched_probe_with_tag(t),
            (Some(r), None) => world.process_at_rank(r).immediate_matched_probe(),
            (None, Some(t)) => world.any_process().immediate_matched_probe_with_tag(t),
            (None, None) => world.any_process().immediate_matched_probe(),
        };
        if let Some(matched) = probe {
            let (bytes, status) = matched.matched_receive_vec::<u8>();
            return Ok((bytes, status.source_rank(), status.tag()));
        }
        if let Some(signal) = crate::interrupt::received() {
            return Err(on_signal(signal));
        }
        if started.elapsed() < Duration::from_millis(1) {
            std::hint::spin_loop();
        } else {
            std::thread::sleep(pause);
            pause = (pause * 2).min(Duration::from_micros(500));
        }
    }
}

fn put_u32(buf: &mut Vec<u8>, n: usize) {
    buf.extend_from_slice(&(n as u32).to_le_bytes());
}

fn encode_batch(id: u64, tasks: &[Task]) -> Vec<u8> {
    let mut buf = id.to_le_bytes().to_vec();
    put_u32(&mut buf, tasks.len());
    for task in tasks {
        put_u32(&mut buf, task.len());
        task.iter()
            .for_each(|x| buf.extend_from_slice(&x.to_le_bytes()));
    }
    buf
}

fn encode_results(id: u64, results: &[TaskResult]) -> Vec<u8> {
    let mut buf = id.to_le_bytes().to_vec();
    put_u32(&mut buf, results.len());
    for r in results {
        match r {
            Ok(values) => {
                buf.push(1);
                put_u32(&mut buf, values.len());
                values
                    .iter()
                    .for_each(|x| buf.extend_from_slice(&x.to_le_bytes()));
            }
            Err(why) => {
                buf.push(0);
                put_u32(&mut buf, why.len());
                buf.extend_from_slice(why.as_bytes());
            }
        }
    }
    buf
}

/// Reads what `encode_*` wrote; every read is bounds-checked.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if n > self.0.len() {
            return Err(format!(
                "a truncated message ({} bytes short)",
                n - self.0.len()
            ));
        }
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        Ok(head)
    }

    fn u64(&mut self) -> Result<u64, String> {
        let mut b = [0u8; 8];
        b.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(b))
    }

    fn u32(&mut self) -> Result<usize, String> {
        let mut b = [0u8; 4];
        b.copy_from_slice(self.take(4)?);
        Ok(u32::from_le_bytes(b) as usize)
    }

    fn f64s(&mut self, n: usize) -> Result<Vec<f64>, String> {
        Ok(self
            .take(n.saturating_mul(8))?
            .chunks_exact(8)
            .map(|c| {
                let mut b = [0u8; 8];
                b.copy_from_slice(c);
                f64::from_le_bytes(b)
            })
            .collect())
    }
}

fn decode_batch(bytes: &[u8]) -> Result<(u64, Vec<Task>), String> {
    let mut r = Reader(bytes);
    let id = r.u64()?;
    let n = r.u32()?;
    let tasks = (0..n)
        .map(|_| {
            let len = r.u32()?;
            r.f64s(len)
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok((id, tasks))
}

fn decode_results(bytes: &[u8]) -> Result<(u64, Vec<TaskResult>), String> {
    let mut r = Reader(bytes);
    let id = r.u64()?;
    let n = r.u32()?;
    let results = (0..n)
        .map(|_| {
            let ok = r.take(1)?[0] == 1;
            let len = r.u32()?;
            Ok(if ok {
                Ok(r.f64s(len)?)
            } else {
                Err(String::from_utf8_lossy(r.take(len)?).into_owned())
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    Ok((id, results))
}

fn host() -> String {
    mpi::environment::processor_name().unwrap_or_else(|_| "an unnamed host".into())
}

impl Master {
    /// Greet the workers (after [`broadcast`]): collect every worker's hello; if one cannot serve,
    /// stop them all and say which and why.
    pub fn connect(world: &SimpleCommunicator, batch: Option<usize>) -> Result<Master, Error> {
        Master::greet(world, batch)
            .inspect_err(|_| {
                if crate::interrupt::received().is_none() {
                    stop_workers(world);
                }
            })
            .map_err(Error::Execution)
    }

    fn greet(world: &SimpleCommunicator, batch: Option<usize>) -> Result<Master, String> {
        let mut hellos: Vec<Option<Hello>> = (1..world.size()).map(|_| None).collect();
        while hellos.iter().any(Option::is_none) {
            let (bytes, rank, _) = wait(world, None, Some(TAG_HELLO), &|signal| {
                format!("stopped by {signal} while the workers were starting")
            })?;
            let hello: Hello = serde_json::from_slice(&bytes)
                .map_err(|e| format!("rank {rank} sent a garbled hello: {e}"))?;
            if let Some(slot) = hellos.get_mut((rank - 1) as usize) {
                *slot = Some(hello);
            }
        }
        let workers: Vec<Worker> = hellos
            .into_iter()
            .flatten()
            .enumerate()
            .map(|(i, h)| (i as i32 + 1, h))
            .map(|(rank, h)| {
                if let Some(e) = h.error {
                    return Err(format!("rank {rank} (pid {} on {}): {e}", h.pid, h.host));
                }
                Ok(Worker {
                    rank,
                    host: h.host,
                    pid: h.pid,
                    threads: h.threads,
                })
            })
            .collect::<Result<_, String>>()?;
        Ok(Master {
            workers,
            host: host(),
            batch,
            stats: Mutex::new(Stats::default()),
            lost: AtomicBool::new(false),
        })
    }

    /// Whether a worker was lost (then MPI must not be finalised: it would wait for it).
    /// Whether a worker is gone (then neither messages nor MPI_Finalize may follow).
    pub fn lost(&self) -> bool {
        self.lost.load(Ordering::SeqCst)
    }

    /// Whether `worker`'s process is known to be gone: only a worker on this host can be checked.
    fn gone(&self, worker: &Worker) -> bool {
        // SAFETY: kill with signal 0 only checks that the process exists.
        worker.host == self.host && unsafe { libc::kill(worker.pid as libc::pid_t, 0) } != 0
    }

    /// The error for a run stopped by `signal` while `in_flight` batches were out.
    fn stopped(
        &self,
        signal: &str,
        in_flight: &[Option<(u64, Range<usize>)>],
        describe: &dyn Fn(Range<usize>) -> String,
    ) -> String {
        self.lost.store(true, Ordering::SeqCst);
        let running = |w: &Worker, r: &Range<usize>| {
            format!(
                "rank {} (pid {} on {}) was running {}",
                w.rank,
                w.pid,
                w.host,
                describe(r.clone())
            )
        };
        let out: Vec<(&Worker, &Range<usize>)> = self
            .workers
            .iter()
            .zip(in_flight)
            .filter_map(|(w, f)| f.as_ref().map(|(_, r)| (w, r)))
            .collect();
        let dead: Vec<String> = out
            .iter()
            .filter(|(w, _)| self.gone(w))
            .map(|(w, r)| running(w, r).replacen("was running", "died while running", 1))
            .collect();
        if !dead.is_empty() {
            return format!("{}; the MPI job was stopped", dead.join("; "));
        }
        let busy: Vec<String> = out.iter().map(|(w, r)| running(w, r)).collect();
        format!(
            "the MPI job was stopped by {signal} (a rank died, or the job was cancelled) while {}",
            if busy.is_empty() {
                "no runs were out".to_string()
            } else {
                busy.join("; ")
            }
        )
    }

    fn send(&self, world: &SimpleCommunicator, worker: &Worker, id: u64, tasks: &[Task]) {
        let bytes = encode_batch(id, tasks);
        world
            .process_at_rank(worker.rank)
            .send_with_tag(&bytes[..], TAG_BATCH);
        if let Ok(mut s) = self.stats.lock() {
            s.batches += 1;
            s.bytes_sent += bytes.len() as u64;
        }
    }
}

/// Tell every worker to leave.
/// Tell every worker to leave.
pub fn stop_workers(world: &SimpleCommunicator) {
    for rank in 1..world.size() {
        world
            .process_at_rank(rank)
            .send_with_tag(&[0u8][..], TAG_STOP);
    }
}

impl Dispatch for Master {
    fn run(
        &self,
        tasks: &dyn Tasks,
        list: &[Task],
        describe: &dyn Fn(Range<usize>) -> String,
    ) -> Result<Vec<TaskResult>, Error> {
        self.run_batches(tasks, list, describe)
            .map_err(Error::Execution)
    }

    fn report(&self) -> serde_json::Value {
        self.report_json()
    }
}

impl Master {
    /// Run `list` on the workers, batch by batch; `Err` names the lost rank and what it ran.
    fn run_batches(
        &self,
        _tasks: &dyn Tasks,
        list: &[Task],
        describe: &dyn Fn(Range<usize>) -> String,
    ) -> Result<Vec<TaskResult>, String> {
        let started = Instant::now();
        if self.lost() {
            return Err("a worker rank was lost earlier".into());
        }
        let world = SimpleCommunicator::world();
        let workers = self.workers.len().max(1);
        let threads = self.workers.iter().map(|w| w.threads).max().unwrap_or(1);
        // About 16 batches per worker: enough for the dynamic balance, few enough messages.
        let size = self
            .batch
            .unwrap_or_else(|| list.len().div_ceil(16 * workers).max(threads))
            .max(1);
        let batches: Vec<Range<usize>> = (0..list.len())
            .step_by(size)
            .map(|s| s..(s + size).min(list.len()))
            .collect();
        let mut results: Vec<Option<TaskResult>> = (0..list.len()).map(|_| None).collect();
        let mut in_flight: Vec<Option<(u64, Range<usize>)>> = vec![None; self.workers.len()];
        let mut next = 0;
        for (w, worker) in self.workers.iter().enumerate() {
            if let Some(range) = batches.get(next) {
                self.send(&world, worker, next as u64, &list[range.clone()]);
                in_flight[w] = Some((next as u64, range.clone()));
                next += 1;
            }
        }
        let mut received = 0u64;
        for _ in 0..batches.len() {
            let (bytes, rank, _) = wait(&world, None, Some(TAG_RESULT), &|signal| {
                self.stopped(signal, &in_flight, describe)
            })?;
            received += bytes.len() as u64;
            let w = (rank - 1) as usize;
            let Some((id, range)) = in_flight.get_mut(w).and_then(Option::take) else {
                return Err(format!("rank {rank} sent results it was not asked for"));
            };
            let worker = &self.workers[w];
            let (got, done) = decode_results(&bytes)
                .map_err(|e| format!("rank {rank} on {}: {e}", worker.host))?;
            if got != id || done.len() != range.len() {
                return Err(format!(
                    "rank {rank} on {} answered batch {got} with {} results; batch {id} has {}",
                    worker.host,
                    done.len(),
                    range.len()
                ));
            }
            for (k, r) in range.clone().zip(done) {
                if let Err(why) = &r {
                    eprintln!(
                        "kingpin: rank {rank} (pid {} on {}): {} failed: {why}",
                        worker.pid,
                        worker.host,
                        describe(k..k + 1)
                    );
                }
                results[k] = Some(r);
            }
            if let Some(range) = batches.get(next) {
                self.send(&world, worker, next as u64, &list[range.clone()]);
                in_flight[w] = Some((next as u64, range.clone()));
                next += 1;
            }
        }
        if let Ok(mut s) = self.stats.lock() {
            s.dispatches += 1;
            s.tasks += list.len() as u64;
            s.bytes_received += received;
            s.dispatch_seconds += started.elapsed().as_secs_f64();
        }
        results
            .into_iter()
            .enumerate()
            .map(|(k, r)| r.ok_or_else(|| format!("no result for {}", describe(k..k + 1))))
            .collect()
    }

    /// What executed the runs, for `summary.json`.
    pub fn report_json(&self) -> serde_json::Value {
        let s = self.stats.lock().map(|s| {
            serde_json::json!({"dispatches": s.dispatches, "runs": s.tasks, "batches": s.batches,
                "bytes_sent": s.bytes_sent, "bytes_received": s.bytes_received,
                "dispatch_seconds": s.dispatch_seconds})
        });
        let threads: usize = self.workers.iter().map(|w| w.threads).sum();
        serde_json::json!({
            "kind": "mpi",
            "summary": format!("MPI: {} worker ranks with {threads} FMU instances in all", self.workers.len()),
            "ranks": self.workers.len() + 1,
            "workers": self.workers.iter().map(|w| serde_json::json!({"rank": w.rank, "host": w.host, "threads": w.threads})).collect::<Vec<_>>(),
            "batch": self.batch,
            "master_cpu_seconds": cpu_seconds(),
            "stats": s.unwrap_or_default(),
        })
    }
}

/// CPU time (user + system) of this process: rank 0's own load, whatever the wall time.
fn cpu_seconds() -> f64 {
    // SAFETY: getrusage fills the zeroed struct it is given.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut usage) } != 0 {
        return f64::NAN;
    }
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(usage.ru_utime) + t(usage.ru_stime)
}

/// A benchmark problem's designs as tasks: the task is the design, the result its objectives.
impl Tasks for BenchmarkProblem {
    fn slots(&self) -> usize {
        1
    }

    fn run_task(&self, _slot: usize, task: &[f64]) -> TaskResult {
        self.evaluate(&[task.to_vec()])
            .map_err(|e| e.to_string())?
            .pop()
            .map(|e| e.objectives)
            .ok_or_else(|| "no evaluation".into())
    }
}

/// A benchmark problem whose designs are evaluated on the worker ranks.
pub struct Farmed<'a> {
    /// The problem.
    pub problem: BenchmarkProblem,
    /// The ranks.
    pub master: &'a Master,
}

impl Problem for Farmed<'_> {
    fn name(&self) -> &str {
        self.problem.name()
    }

    fn bounds(&self) -> &[(f64, f64)] {
        self.problem.bounds()
    }

    fn objectives(&self) -> usize {
        self.problem.objectives()
    }

    fn evaluate(&self, designs: &[Vec<f64>]) -> Result<Vec<Evaluation>, Error> {
        let describe = |r: Range<usize>| match r.len() {
            1 => format!("design {}", r.start),
            _ => format!("designs {}–{}", r.start, r.end.saturating_sub(1)),
        };
        Ok(self
            .master
            .run(&self.problem, designs, &describe)?
            .into_iter()
            .map(|r| match r {
                Ok(objectives) => Evaluation::feasible(objectives),
                Err(e) => Evaluation {
                    objectives: vec![f64::INFINITY; self.objectives()],
                    violation: f64::INFINITY,
                    constraints: Vec::new(),
                    failure: Some(e),
                    moments: Vec::new(),
                },
            })
            .collect())
    }
}

/// Rank 0: send `setup` and the FMU's bytes to every worker.
pub fn broadcast(world: &SimpleCommunicator, setup: &Setup, fmu: &[u8]) -> Result<(), Error> {
    let json = serde_json::to_vec(setup)?;
    let mut lengths = [json.len() as u64, fmu.len() as u64];
    let root = world.process_at_rank(0);
    root.broadcast_into(&mut lengths[..]);
    root.broadcast_into(&mut json.clone()[..]);
    if !fmu.is_empty() {
        root.broadcast_into(&mut fmu.to_vec()[..]);
    }
    Ok(())
}

fn receive_setup(world: &SimpleCommunicator) -> Result<(Setup, Vec<u8>), Error> {
    let root = world.process_at_rank(0);
    let mut lengths = [0u64; 2];
    root.broadcast_into(&mut lengths[..]);
    let mut json = vec![0u8; lengths[0] as usize];
    root.broadcast_into(&mut json[..]);
    let mut fmu = vec![0u8; lengths[1] as usize];
    if !fmu.is_empty() {
        root.broadcast_into(&mut fmu[..]);
    }
    Ok((serde_json::from_slice(&json)?, fmu))
}

/// A worker rank: build the problem from the setup (a [`Setup::Command`] with `build`), say hello,
/// serve batches on `threads` FMU instances until told to stop.
pub fn serve(world: &SimpleCommunicator, threads: usize, build: Build) -> Result<(), Error> {
    let (setup, fmu_bytes) = receive_setup(world)?;
    let built: Result<Box<dyn Tasks>, String> = match setup {
        Setup::Quit => return Ok(()),
        Setup::Command(command) => build(&command, &fmu_bytes, threads),
        Setup::Benchmark(name) => Benchmark::parse(&name)
            .map(|b| Box::new(b.problem()) as Box<dyn Tasks>)
            .ok_or_else(|| format!("unknown benchmark {name}")),
        Setup::Study {
            text,
            origin,
            inputs,
        } => (|| {
            let mut study = Study::parse(&text, &origin).map_err(|e| e.to_string())?;
            study.inputs = inputs;
            let fmu =
                fmi::import::Fmu::from_bytes(&fmu_bytes, &format!("kingpin-rank{}", world.rank()))
                    .map_err(|e| {
                        let name = study.fmu.as_deref().unwrap_or("of the study");
                        format!("cannot load the FMU {name} here: {e}")
                    })?;
            let compiled = CompiledStudy::new(&study, fmu.model_description())
                .map_err(|e| format!("{origin}: {e}"))?;
            let problem = FmuStudy::new(compiled, &fmu, threads).map_err(|e| e.to_string())?;
            // The instances keep the library loaded; the unpacked files go with `fmu`.
            Ok(Box::new(Loaded {
                study: problem,
                _fmu: fmu,
            }) as Box<dyn Tasks>)
        })(),
    };
    let hello = Hello {
        host: host(),
        pid: std::process::id(),
        threads,
        error: built.as_ref().err().cloned(),
    };
    world
        .process_at_rank(0)
        .send_with_tag(&serde_json::to_vec(&hello)?[..], TAG_HELLO);
    let tasks = built.ok();
    loop {
        let (bytes, _, tag) = wait(world, Some(0), None, &|signal| {
            format!("stopped by {signal}")
        })
        .map_err(Error::Execution)?;
        if tag == TAG_STOP {
            return Ok(());
        }
        let Some(tasks) = &tasks else {
            return Err(Error::Execution(format!(
                "rank {}: asked to run without a problem",
                world.rank()
            )));
        };
        let (id, list) = decode_batch(&bytes)
            .map_err(|e| Error::Execution(format!("rank {}: {e}", world.rank())))?;
        let results = tasks.run_list(&list);
        world
            .process_at_rank(0)
            .send_with_tag(&encode_results(id, &results)[..], TAG_RESULT);
    }
}

/// A worker's study with the FMU it was built from (its unpacked files live as long as the study).
struct Loaded {
    study: FmuStudy,
    _fmu: fmi::import::Fmu,
}

impl Tasks for Loaded {
    fn slots(&self) -> usize {
        self.study.slots()
    }
    fn run_task(&self, slot: usize, task: &[f64]) -> TaskResult {
        self.study.run_task(slot, task)
    }
    fn run_list(&self, list: &[Task]) -> Vec<TaskResult> {
        self.study.run_list(list)
    }
}

/// Initialise MPI for this process (funneled: only the main thread calls MPI). None: it was
/// initialised already.
pub fn initialize() -> Option<mpi::environment::Universe> {
    mpi::initialize_with_threading(Threading::Funneled).map(|(universe, _)| universe)
}

pub use mpi::topology::SimpleCommunicator as World;
pub use mpi::traits::Communicator;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn batches_and_results_survive_the_wire_bit_for_bit() {
        let tasks = vec![vec![1.0, f64::MIN_POSITIVE, -0.0], vec![], vec![f64::NAN]];
        let (id, back) = decode_batch(&encode_batch(7, &tasks)).unwrap();
        assert_eq!(id, 7);
        let bits = |v: &[Task]| -> Vec<Vec<u64>> {
            v.iter()
                .map(|t| t.iter().map(|x| x.to_bits()).collect())
                .collect()
        };
        assert_eq!(bits(&back), bits(&tasks));
        let results: Vec<TaskResult> = vec![Ok(vec![2.5, f64::INFINITY]), Err("diverged ✗".into())];
        let (id, back) = decode_results(&encode_results(9, &results)).unwrap();
        assert_eq!((id, back), (9, results));
        let bytes = encode_results(9, &[Ok(vec![1.0; 4])]);
        assert!(decode_results(&bytes[..bytes.len() - 1]).is_err());
    }
}
