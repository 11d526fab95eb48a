//! One FMU run of a study's load case: reset, the case's, the design's and the uncertain sample's
//! start values, initialisation, the simulation on the case's grid with its input table, and the
//! histories of the signals its terms read, each reduced over its window to the term's value.

use std::time::Instant;

use fmi::import::Instance;
use fmi::import::input::InputTable;
use fmi::import::simulation::{self, Grid, Hooks, SimulationError};

use super::compile::CompiledStudy;
use super::reducers::Signals;
use super::start_value::SetValue;

/// Collects the histories of the outputs a run's terms read, and stops the run on a signal or past
/// its wall-clock limit.
struct Recorder<'a> {
    input: Option<&'a InputTable>,
    vrs: &'a [u32],
    values: Vec<f64>,
    time: Vec<f64>,
    history: Vec<Vec<f64>>,
    started: Instant,
    limit: f64,
}

impl Hooks for Recorder<'_> {
    fn before_step(&mut self, inst: &mut Instance, t: f64) -> Result<(), SimulationError> {
        if let Some(table) = self.input {
            inst.set_real(table.value_references(), &table.at(t))?;
        }
        Ok(())
    }

    fn sample(&mut self, inst: &mut Instance, _k: u64, t: f64) -> Result<(), SimulationError> {
        if let Some(signal) = crate::interrupt::received() {
            return Err(SimulationError::Hook(format!("stopped by {signal}")));
        }
        let elapsed = self.started.elapsed().as_secs_f64();
        if elapsed > self.limit {
            return Err(SimulationError::Hook(format!(
                "the run took longer than its wall-clock limit of {} s (time_limit) and was stopped at t = {t} s",
                self.limit
            )));
        }
        inst.get_real(self.vrs, &mut self.values)?;
        self.time.push(t);
        for (h, v) in self.history.iter_mut().zip(&self.values) {
            h.push(*v);
        }
        Ok(())
    }
}

/// One FMU run of study `s`: the reduced value of every term of the case, or why it failed.
pub(super) fn run_case(
    s: &CompiledStudy,
    inst: &mut Instance,
    design: &[f64],
    u: &[f64],
    case: usize,
) -> Result<Vec<(usize, f64)>, String> {
    record_case(s, inst, design, Some(u), case, None, &[]).map(|run| run.values)
}

/// A load case's run as recorded.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseRun {
    /// Communication times, s.
    pub time: Vec<f64>,
    /// The signals the case's terms read (their outputs, then reference and sideslip signals),
    /// then the extra ones asked for: value reference and history.
    pub signals: Vec<(u32, Vec<f64>)>,
    /// (term index, reduced value) of each of the case's terms.
    pub values: Vec<(usize, f64)>,
}

/// One FMU run of load case `case` of study `s` for `design`, keeping the histories: `u` is the
/// uncertain sample (None: the FMU's own values of the uncertain parameters, the nominal car, with
/// tolerances on design variables at the design), `step` replaces the case's communication step
/// (a report samples a case that the study runs in one step), and `extra` are further signals to
/// record after the terms' own.
pub fn record_case(
    s: &CompiledStudy,
    inst: &mut Instance,
    design: &[f64],
    u: Option<&[f64]>,
    case: usize,
    step: Option<f64>,
    extra: &[u32],
) -> Result<CaseRun, String> {
    let c = &s.cases[case];
    inst.reset().map_err(|e| e.to_string())?;
    inst.setup_experiment(Some(c.tolerance), 0.0, Some(c.stop))
        .map_err(|e| e.to_string())?;
    for set in &c.sets {
        match set {
            SetValue::Real(vr, v) => inst.set_real(&[*vr], &[*v]),
            SetValue::Integer(vr, v) => inst.set_integer(&[*vr], &[*v]),
            SetValue::Boolean(vr, v) => inst.set_boolean(&[*vr], &[*v]),
            SetValue::Text(vr, v) => inst.set_string(&[*vr], &[v.as_str()]),
        }
        .map_err(|e| format!("load case {}: {e}", c.name))?;
    }
    inst.set_real(&s.design_vrs, design)
        .map_err(|e| e.to_string())?;
    for &(vr, i, sign) in &s.linked_vrs {
        inst.set_real(&[vr], &[sign * design[i]])
            .map_err(|e| e.to_string())?;
    }
    let sample = u.map(|u| s.uncertain_values(design, u)).unwrap_or_default();
    for (p, (vr, v)) in s.uncertain.iter().zip(sample) {
        if p.integer {
            inst.set_integer(&[vr], &[v as i32])
        } else {
            inst.set_real(&[vr], &[v])
        }
        .map_err(|e| format!("an uncertain sample was rejected: {e}"))?;
    }
    inst.enter_initialization_mode()
        .map_err(|e| e.to_string())?;
    if let Some(table) = &c.input {
        inst.set_real(table.value_references(), &table.at(0.0))
            .map_err(|e| format!("load case {}: input table: {e}", c.name))?;
    }
    inst.exit_initialization_mode().map_err(|e| e.to_string())?;
    let terms: Vec<usize> = (0..s.terms.len())
        .filter(|&k| s.terms[k].case == case)
        .collect();
    // The outputs of the case's terms, then their other signals.
    let mut vrs: Vec<u32> = terms.iter().map(|&k| s.terms[k].output).collect();
    for &k in &terms {
        for r in [s.terms[k].reference, s.terms[k].sideslip]
            .into_iter()
            .flatten()
        {
            if !vrs.contains(&r) {
                vrs.push(r);
            }
        }
    }
    for &r in extra {
        if !vrs.contains(&r) {
            vrs.push(r);
        }
    }
    let mut recorder = Recorder {
        input: c.input.as_ref(),
        vrs: &vrs,
        values: vec![0.0; vrs.len()],
        time: Vec::new(),
        history: vec![Vec::new(); vrs.len()],
        started: Instant::now(),
        limit: c.time_limit,
    };
    let grid = Grid {
        start: 0.0,
        stop: c.stop,
        step: step.unwrap_or(c.step),
    };
    simulation::run(inst, &grid, &mut recorder).map_err(|e| match e {
        SimulationError::Discarded { time, messages } => format!(
            "load case {} stopped at t = {time} s: {}",
            c.name,
            messages.join("; ")
        ),
        other => other.to_string(),
    })?;
    let column = |vr: u32| {
        vrs.iter()
            .position(|&v| v == vr)
            .map(|i| recorder.history[i].as_slice())
    };
    let values = terms
        .iter()
        .enumerate()
        .map(|(j, &k)| {
            let term = &s.terms[k];
            let (lo, hi) = within(&recorder.time, term.window);
            let signal = |vr: Option<u32>| vr.and_then(column).map(|r| &r[lo..hi]);
            let signals = Signals {
                reference: signal(term.reference),
                sideslip: signal(term.sideslip),
            };
            term.reduce
                .apply(
                    &recorder.time[lo..hi],
                    &recorder.history[j][lo..hi],
                    signals,
                )
                .map(|v| (k, v))
                .map_err(|e| format!("{}: {e}", term.label))
        })
        .collect::<Result<_, _>>()?;
    Ok(CaseRun {
        time: recorder.time,
        signals: vrs.iter().copied().zip(recorder.history).collect(),
        values,
    })
}

/// The index range of the samples of `time` within `window` (all without one). The communication
/// points are exact on the grid; a boundary within a clock tick of one takes it.
fn within(time: &[f64], window: Option<(f64, f64)>) -> (usize, usize) {
    window.map_or((0, time.len()), |(a, b)| {
        let tick = 1e-9 * b.abs().max(1.0);
        let lo = time.partition_point(|&t| t < a - tick);
        let hi = time.partition_point(|&t| t <= b + tick);
        (lo, hi.max(lo))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_window_keeps_the_samples_between_its_ends() {
        // 0, 0.01, …, 3 s as a master accumulates it (not exactly on the decimal grid).
        let mut time = vec![0.0];
        for _ in 0..300 {
            time.push(time[time.len() - 1] + 0.01);
        }
        assert_eq!(within(&time, None), (0, 301));
        let (lo, hi) = within(&time, Some((1.0, 3.0)));
        assert_eq!((lo, hi), (100, 301), "{} … {}", time[lo], time[hi - 1]);
        assert_eq!(
            within(&time, Some((0.5, 0.5))).1 - within(&time, Some((0.5, 0.5))).0,
            1
        );
        assert_eq!(within(&time, Some((5.0, 6.0))), (301, 301));
    }
}
