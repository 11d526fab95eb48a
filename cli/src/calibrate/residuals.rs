//! The residuals of a calibration at a parameter point: each test run through the FMU as `kingpin
//! compare` runs it, each rig table against `kingpin kinematics`' curves of the same car, and the
//! priors, each divided by its noise sd (or multiplied by its weight). A batch of points runs on
//! the worker threads, one run per (point, test), collected by index, so the numbers do not depend
//! on the thread count.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Result, anyhow};
use fmi::import::Fmu;
use optimise::least_squares::Residuals;

use super::study::{Checked, Rig, Test};
use crate::simulate::{self, Table};

/// The calibration's model: the study, the loaded FMU and the threads it may use.
pub struct Model<'a> {
    /// The checked study.
    pub study: &'a Checked,
    /// The FMU the tests run on.
    pub fmu: &'a Fmu,
    /// Worker threads.
    pub threads: usize,
    /// FMU runs so far.
    pub runs: AtomicUsize,
}

impl Model<'_> {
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
        self.runs.fetch_add(1, Ordering::Relaxed);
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
        simulate::simulate_with(&args, self.fmu, test.inputs.as_ref())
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

    /// The residuals of every rig table at `x`: the kinematic analysis of the car with the
    /// vehicle file's and the parameters' values.
    fn rig_residuals(&self, x: &[f64], out: &mut Vec<f64>) -> Result<()> {
        if self.study.rigs.is_empty() {
            return Ok(());
        }
        let readings = rig_readings(self.study, x)?;
        for rig in &self.study.rigs {
            rig_residuals(rig, &readings, out)?;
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

/// The kinematic rig's readings of the car at `x`.
pub fn rig_readings(
    study: &Checked,
    x: &[f64],
) -> Result<Vec<kingpin::model::kinematics::Reading>> {
    let md = fmi::model_description::from_info(&kingpin::fmu::model_info(), "");
    let mut values = Vec::new();
    for a in &study.vehicle {
        if let (name, optimise::study::start_value::SetValue::Real(_, v)) =
            optimise::study::start_value::assignment(&md, a, "vehicle")?
        {
            values.push((name, v));
        }
    }
    for (p, &value) in study.parameters.iter().zip(x) {
        values.extend(p.variables.iter().map(|v| (v.clone(), value)));
    }
    let car = kingpin::fmu::vehicle_with(&values).map_err(|e| anyhow!("rig: {e}"))?;
    kingpin::model::kinematics::analyse(&car).map_err(|e| anyhow!("rig: {e}"))
}

/// One rig table's residuals against the readings: each measured row against the rig's curve for
/// its test, linear between the rig's points (5 mm, 0.25°, lock/20 apart).
pub fn rig_residuals(
    rig: &Rig,
    readings: &[kingpin::model::kinematics::Reading],
    out: &mut Vec<f64>,
) -> Result<()> {
    for s in &rig.signals {
        let f = crate::kinematics::column(&s.name)
            .ok_or_else(|| anyhow!("rig {}: no column {}", rig.name, s.name))?;
        for &(test, input, measured) in &s.rows {
            let curve: Vec<(f64, f64)> = readings
                .iter()
                .filter(|r| r.test == test)
                .map(|r| (crate::kinematics::input_value(r), f(r)))
                .collect();
            let (xs, ys): (Vec<f64>, Vec<f64>) = curve.into_iter().unzip();
            let model = crate::compare::interpolate(&xs, &ys, input).ok_or_else(|| {
                anyhow!(
                    "rig {}: {} input {input} is outside the rig's range [{}, {}] ({})",
                    rig.name,
                    test.name(),
                    xs.first().copied().unwrap_or(0.0),
                    xs.last().copied().unwrap_or(0.0),
                    crate::kinematics::input_label(test)
                )
            })?;
            out.push(s.scale * (model - measured));
        }
    }
    Ok(())
}

impl Residuals for Model<'_> {
    type Error = anyhow::Error;

    fn evaluate(&self, points: &[Vec<f64>]) -> Result<Vec<Vec<f64>>> {
        let tests = self.study.tests.len();
        let jobs = points.len() * tests;
        let tables: Vec<Mutex<Option<Result<Table>>>> =
            (0..jobs).map(|_| Mutex::new(None)).collect();
        let next = AtomicUsize::new(0);
        std::thread::scope(|scope| {
            for _ in 0..self.threads.min(jobs) {
                scope.spawn(|| {
                    loop {
                        let job = next.fetch_add(1, Ordering::Relaxed);
                        if job >= jobs {
                            break;
                        }
                        let run =
                            self.simulate(&self.study.tests[job % tests], &points[job / tests]);
                        let failed = run.is_err();
                        if let Ok(mut slot) = tables[job].lock() {
                            *slot = Some(run);
                        }
                        if failed {
                            // The batch fails as a whole: leave the rest of its runs.
                            next.store(jobs, Ordering::Relaxed);
                        }
                    }
                });
            }
        });
        let mut tables = tables.into_iter().map(|m| {
            m.into_inner()
                .map_err(|_| anyhow!("a worker thread panicked"))
        });
        let mut out = Vec::with_capacity(points.len());
        for x in points {
            let mut r = Vec::new();
            for test in &self.study.tests {
                let table = match tables.next() {
                    Some(Ok(Some(Ok(table)))) => table,
                    Some(Ok(Some(Err(e)))) => {
                        return Err(e.context(format!("test {}", test.name)));
                    }
                    Some(Err(e)) => return Err(e),
                    // A run left after another failed: the failure is reported where it is.
                    _ => continue,
                };
                Self::test_residuals(test, &table, &mut r)?;
            }
            self.rig_residuals(x, &mut r)?;
            self.prior_residuals(x, &mut r);
            out.push(r);
        }
        if out.iter().any(|r| r.len() != self.study.residual_count()) {
            // Only reachable when a run failed and the others were left: find that failure.
            return Err(anyhow!("a run of the batch failed"));
        }
        Ok(out)
    }
}
