//! The fixed-step co-simulation loop every importer writes: communication points at `start + k·h`
//! (computed from k, never accumulated, so the grid is the one FMPy uses), the last step shortened to
//! end exactly at the stop time, inputs set before each step and outputs sampled after it. A step the
//! FMU discards ends the run with its last successful time and its log.

use super::{ImportError, Instance, StepOutcome};

/// The communication grid of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Start time, s.
    pub start: f64,
    /// Stop time, s (> start).
    pub stop: f64,
    /// Communication step, s (> 0).
    pub step: f64,
}

impl Grid {
    /// The number of steps: the last one may be shorter, none is shorter than 1e-9 of a step.
    pub fn steps(&self) -> u64 {
        ((self.stop - self.start) / self.step - 1e-9).ceil() as u64
    }

    /// Communication point k (0 = start, `steps()` = stop).
    pub fn time(&self, k: u64) -> f64 {
        (self.start + k as f64 * self.step).min(self.stop)
    }
}

/// Why a run ended early.
#[derive(Debug, thiserror::Error)]
pub enum SimulationError {
    /// An FMI call failed.
    #[error(transparent)]
    Fmi(#[from] ImportError),
    /// The FMU discarded a step (fmi2Discard): it cannot go on from there.
    #[error("the FMU stopped at t = {time} s: {}", .messages.join("; "))]
    Discarded {
        /// The last time the FMU reached.
        time: f64,
        /// What it logged.
        messages: Vec<String>,
    },
    /// The caller's input or sampling hook refused to go on.
    #[error("{0}")]
    Hook(String),
}

/// What the caller does around each step.
pub trait Hooks {
    /// Before the step from `t` (set inputs here). The default does nothing.
    fn before_step(&mut self, _instance: &mut Instance, _t: f64) -> Result<(), SimulationError> {
        Ok(())
    }
    /// At communication point `k` (time `t`), once at the start and after every step (read
    /// outputs here).
    fn sample(&mut self, instance: &mut Instance, k: u64, t: f64) -> Result<(), SimulationError>;
}

/// Step an initialised instance over `grid`, calling `hooks` around each step.
pub fn run(
    instance: &mut Instance,
    grid: &Grid,
    hooks: &mut dyn Hooks,
) -> Result<(), SimulationError> {
    hooks.sample(instance, 0, grid.start)?;
    for k in 0..grid.steps() {
        let t = grid.start + k as f64 * grid.step;
        let h = grid.time(k + 1) - t;
        hooks.before_step(instance, t)?;
        match instance.do_step(t, h)? {
            StepOutcome::Completed => {}
            StepOutcome::Discarded {
                last_successful_time,
            } => {
                return Err(SimulationError::Discarded {
                    time: last_successful_time,
                    messages: instance.take_log().into_iter().map(|m| m.message).collect(),
                });
            }
        }
        hooks.sample(instance, k + 1, grid.time(k + 1))?;
    }
    Ok(())
}
