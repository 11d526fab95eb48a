//! The residuals of a calibration at a parameter point: each test run through the FMU as `kingpin
//! compare` runs it, each rig table against `kingpin kinematics`' curves of the same car, and the
//! priors, each divided by its noise sd (or multiplied by its weight). A batch of points runs as
//! the optimiser's runs do (`optimise::dispatch`), one task per (point, test) on the worker
//! threads, the results in task order, so the numbers do not depend on the thread count.

use std::ops::Range;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Result, anyhow};
use fmi::import::Fmu;
use optimise::dispatch::{Dispatch, Task, TaskResult, Tasks, run_local};
use optimise::least_squares::Residuals;

use super::check::{Checked, Test};
use crate::simulate::{self, Table};

/// The calibration's model: the study, the loaded FMU and where its runs execute.
pub struct Model {
    /// The checked study.
    pub study: Checked,
    /// The FMU the tests run on.
    pub fmu: Fmu,
    /// Worker threads.
    pub threads: usize,
    /// Where the runs execute: None on this process's threads, else MPI worker ranks, say.
    pub dispatch: Option<Arc<dyn Dispatch>>,
    /// FMU runs of the fit so far.
    pub runs: AtomicUsize,
}

impl Model {
    /// The model of `study` on `fmu`, its runs on `threads` of this process.
    pub fn new(study: Checked, fmu: Fmu, threads: usize) -> Model {
        Model {
            study,
            fmu,
            threads,
            dispatch: None,
            runs: AtomicUsize::new(0),
        }
    }

    /// The `--set` assignments of a run at `x`: the vehicle file's, the test's, then the
    /// parameters' (each value's shortest exact decimal).
    fn assignments(&self, test: &Test, x: &[f64]) -> Vec<String> {
        let mut set = self.study.vehicle.clone();
        set.extend(test.set.iter().cloned());
        for (p, value) in self.study.parameters.iter().zip(x) {
            set.extend(p.variables.iter().map(|v| format!("{v}={value}")));
        }
        set
    }

    /// One run of `test` at `x`: every Real output at every communication point.
    pub fn simulate(&self, test: &Test, x: &[f64]) -> Result<Table> {
        let args = simulate::Args {
            fmu: self.study.fmu.clone().into(),
            manoeuvre: test.manoeuvre.clone(),
            set: self.assignments(test, x),
            stop_time: Some(test.stop),
            step: test.step,
            tolerance: Some(self.study.fit.tolerance),
            quiet: true,
            ..simulate::Args::default()
        };
        simulate::simulate_with(&args, &self.fmu, test.inputs.as_ref())
    }

    /// The residuals of `test`'s signals in the run `table`.
    fn test_residuals(test: &Test, table: &Table, out: &mut Vec<f64>) -> Result<()> {
        for s in &test.signals {
            let y = table
                .column(&s.name)
                .ok_or_else(|| anyhow!("test {}: the run has no output {}", test.name, s.name))?;
            for &(t, measured) in &s.samples {
                let simulated =
                    crate::compare::interpolate(&table.time, &y, t).ok_or_else(|| {
                        anyhow!(
                            "test {}: the run ended before t = {t} s (its last point is {} s)",
                            test.name,
                            table.time.last().copied().unwrap_or(0.0)
                        )
                    })?;
                out.push(s.scale * (simulated - measured));
            }
        }
        Ok(())
    }

    /// The residuals of every rig table at `x`: the rig's analysis of the car with the vehicle
    /// file's and the parameters' values.
    fn rig_residuals(&self, x: &[f64], out: &mut Vec<f64>) -> Result<()> {
        if self.study.rigs.is_empty() {
            return Ok(());
        }
        let readings = super::rig::readings(&self.study, x)?;
        for rig in &self.study.rigs {
            super::rig::residuals(rig, &readings, out)?;
        }
        Ok(())
    }

    /// The priors' residuals at `x`.
    fn prior_residuals(&self, x: &[f64], out: &mut Vec<f64>) {
        for (p, value) in self.study.parameters.iter().zip(x) {
            if let Some((mean, sd)) = p.prior {
                out.push((value - mean) / sd);
            }
        }
    }
}

/// One run of the calibration, as the optimiser's dispatch executes it: the task is the test's
/// index followed by the parameter point, the result that test's residuals.
impl Tasks for Model {
    fn slots(&self) -> usize {
        self.threads
    }

    fn run_task(&self, _slot: usize, task: &[f64]) -> TaskResult {
        let (index, x) = task.split_first().ok_or("an empty task")?;
        let test = self
            .study
            .tests
            .get(*index as usize)
            .ok_or_else(|| format!("no test {index}"))?;
        let table = self
            .simulate(test, x)
            .map_err(|e| format!("test {}: {e:#}", test.name))?;
        let mut r = Vec::new();
        Self::test_residuals(test, &table, &mut r).map_err(|e| format!("{e:#}"))?;
        Ok(r)
    }
}

impl Residuals for Model {
    type Error = anyhow::Error;

    fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>> {
        // Every (point, test) run on the worker threads or ranks, the results in that order.
        let tests = self.study.tests.len();
        let list: Vec<Task> = points
            .iter()
            .flat_map(|x| {
                (0..tests)
                    .map(move |k| std::iter::once(k as f64).chain(x.iter().copied()).collect())
            })
            .collect();
        let describe = |r: Range<usize>| {
            let name = |k: usize| {
                let test = self
                    .study
                    .tests
                    .get(k % tests.max(1))
                    .map_or("", |t| &t.name);
                format!("test {test} at point {} of the batch", k / tests.max(1) + 1)
            };
            match r.len() {
                1 => name(r.start),
                _ => format!("{} to {}", name(r.start), name(r.end.saturating_sub(1))),
            }
        };
        self.runs.fetch_add(list.len(), Ordering::Relaxed);
        let results = match &self.dispatch {
            Some(d) => d.run(self, &list, &describe)?,
            None => run_local(self, &list),
        };
        let mut runs = results.into_iter();
        let mut out = Vec::with_capacity(points.len());
        for x in points {
            let mut r = Vec::new();
            for _ in &self.study.tests {
                match runs.next() {
                    Some(Ok(residuals)) => r.extend(residuals),
                    Some(Err(e)) => return Err(anyhow!(e)),
                    None => return Err(anyhow!("a run of the batch returned nothing")),
                }
            }
            self.rig_residuals(x, &mut r)?;
            self.prior_residuals(x, &mut r);
            out.push(r);
        }
        Ok(out)
    }
}
