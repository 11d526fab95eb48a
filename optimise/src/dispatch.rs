//! Where the independent runs of a generation execute. A problem describes each run as a [`Task`] (a
//! vector of numbers) that its [`Tasks`] implementation can execute on a local slot (one FMU instance
//! per slot); a [`Dispatch`] decides where the tasks run: on this process's threads ([`Threads`]) or,
//! with the `mpi` feature, on worker ranks (`crate::mpi::Master`). Results come back in task order
//! whatever ran them, so the outcome does not depend on the number of threads or ranks.

use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};

/// One run, encoded as numbers (the problem decides the layout).
pub type Task = Vec<f64>;

/// What a run produced (encoded as numbers), or why it failed. A failure is a property of the design
/// (a diverging simulation, say), recorded and carried on with.
pub type TaskResult = Result<Vec<f64>, String>;

/// A problem's runs, executable on a local slot.
pub trait Tasks: Sync {
    /// Number of local slots (FMU instances); each is used by one thread at a time.
    fn slots(&self) -> usize;
    /// Execute `task` on `slot` (< `slots()`).
    fn run_task(&self, slot: usize, task: &[f64]) -> TaskResult;
    /// Execute `list` here, results in task order. The default runs one scoped thread per slot
    /// ([`run_local`]); a problem whose runs can hang overrides it.
    fn run_list(&self, list: &[Task]) -> Vec<TaskResult> {
        run_local(self, list)
    }
}

/// Runs a list of tasks somewhere and returns their results in order. An `Err` means the execution
/// itself broke (a worker rank died, say), not a run: the optimisation must stop.
pub trait Dispatch: Send + Sync {
    /// Run `list` with `tasks` (used where the work is done locally). `describe` names the design(s)
    /// behind a range of tasks for error messages.
    fn run(
        &self,
        tasks: &dyn Tasks,
        list: &[Task],
        describe: &dyn Fn(Range<usize>) -> String,
    ) -> Result<Vec<TaskResult>, crate::Error>;
    /// What executed the runs, for `summary.json`.
    fn report(&self) -> serde_json::Value;
}

/// This process's threads, one per slot.
pub struct Threads;

/// Run `list` on one thread per slot of `tasks`. Each thread takes the next task not yet taken, so
/// the threads finish together however the run times differ; which slot ran a task does not change
/// its result (every run starts from `fmi2Reset`).
pub fn run_local<T: Tasks + ?Sized>(tasks: &T, list: &[Task]) -> Vec<TaskResult> {
    let slots = tasks.slots().max(1);
    if slots == 1 || list.len() <= 1 {
        return list.iter().map(|t| tasks.run_task(0, t)).collect();
    }
    let next = AtomicUsize::new(0);
    let mut results: Vec<Option<TaskResult>> = (0..list.len()).map(|_| None).collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..slots.min(list.len()))
            .map(|w| {
                let next = &next;
                scope.spawn(move || {
                    std::iter::from_fn(|| {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        (k < list.len()).then(|| (k, tasks.run_task(w, &list[k])))
                    })
                    .collect::<Vec<_>>()
                })
            })
            .collect();
        for handle in handles {
            // A worker thread that panicked leaves its slots empty: reported per task below.
            if let Ok(done) = handle.join() {
                for (k, r) in done {
                    results[k] = Some(r);
                }
            }
        }
    });
    results
        .into_iter()
        .map(|r| r.unwrap_or_else(|| Err("the worker thread running it failed".into())))
        .collect()
}

impl Dispatch for Threads {
    fn run(
        &self,
        tasks: &dyn Tasks,
        list: &[Task],
        _describe: &dyn Fn(Range<usize>) -> String,
    ) -> Result<Vec<TaskResult>, crate::Error> {
        Ok(tasks.run_list(list))
    }

    fn report(&self) -> serde_json::Value {
        serde_json::json!({"kind": "threads"})
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Squares on three slots: every result in its task's place, every slot used, none twice at once.
    #[derive(Default)]
    struct Squares {
        busy: [std::sync::Mutex<()>; 3],
    }

    impl Tasks for Squares {
        fn slots(&self) -> usize {
            3
        }
        fn run_task(&self, slot: usize, task: &[f64]) -> TaskResult {
            let _only_user = self.busy[slot].try_lock().unwrap();
            std::thread::sleep(std::time::Duration::from_micros(200));
            if task[0] < 0.0 {
                return Err(format!("negative {}", task[0]));
            }
            Ok(vec![task[0] * task[0], slot as f64])
        }
    }

    #[test]
    fn local_results_come_back_in_task_order() {
        let list: Vec<Task> = (0..60).map(|k| vec![k as f64 - 1.0]).collect();
        let results = run_local(&Squares::default(), &list);
        assert_eq!(results[0], Err("negative -1".into()));
        let mut used = [false; 3];
        for (k, r) in results.iter().enumerate().skip(1) {
            let v = r.as_ref().unwrap();
            assert_eq!(v[0], (k as f64 - 1.0).powi(2));
            used[v[1] as usize] = true;
        }
        assert_eq!(used, [true; 3]);
    }
}
