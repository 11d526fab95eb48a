//! How one communication step is planned and how a failed integration is reported: the budget
//! check before any work, the cuts at the manoeuvre's events and the measurement start (no
//! internal step straddles a kink of the inputs, docs/model.md §8), the next event a step may
//! not pass, and the solver's failures as FMI step failures.

use fmi::export::StepFailure;

use crate::model::solver::{Failure, Method};

use super::reading::Settings;

/// The step of `h` s refused before any work when it needs more internal steps than
/// `solver.max_steps` allows, naming the bound and the step that sets it.
pub(super) fn check_budget(
    method: &Method,
    settings: &Settings,
    h: f64,
) -> Result<(), StepFailure> {
    let least = method.least_steps(h);
    if least > settings.max_steps as f64 {
        let (what, step) = match *method {
            Method::Rk4 { step } => ("solver.step", step),
            Method::Embedded { max_step, .. } => ("solver.max_step", max_step),
        };
        return Err(StepFailure::Error(format!(
            "a communication step of {h} s needs at least {least:.3e} internal steps of \
             {what} = {step} s; solver.max_steps allows {}",
            settings.max_steps
        )));
    }
    Ok(())
}

/// The intervals of the step from `t` to `end`: the events strictly inside it (beyond the clock's
/// tolerance `eps` of either end), sorted, then `end`. Returns the cuts and how many are events.
pub(super) fn cuts(settings: &Settings, t: f64, end: f64, eps: f64) -> ([f64; 5], usize) {
    let mut cuts = [end; 5];
    let mut inner = 0;
    let events = settings.manoeuvre.events();
    for e in events.into_iter().chain([settings.measurement_start]) {
        if e > t + eps && e < end - eps {
            cuts[inner] = e;
            inner += 1;
        }
    }
    cuts[..inner].sort_by(f64::total_cmp);
    (cuts, inner)
}

/// The instants no internal step may pass: the manoeuvre's events and the measurement start.
pub(super) struct Stops(Vec<f64>);

impl Stops {
    /// The stops of `settings`' manoeuvre.
    pub(super) fn of(settings: &Settings) -> Stops {
        Stops(
            settings
                .manoeuvre
                .events()
                .into_iter()
                .chain([settings.measurement_start])
                .filter(|e| e.is_finite())
                .collect(),
        )
    }

    /// Where the steps of the interval `from`..`to` of a step ending at `end` must stop: on the
    /// next event at the latest (no step straddles a kink of the inputs), an event within the
    /// clock's tolerance `eps` of `to` taken at `to`, as the cuts take it. On the step's last
    /// interval the steps may pass `to` up to the next event; but inputs that changed at this
    /// communication point (`same_inputs` false) will likely change at the next, so the steps
    /// then land on it rather than integrate past it in vain.
    pub(super) fn of_interval(
        &self,
        from: f64,
        to: f64,
        end: f64,
        same_inputs: bool,
        eps: f64,
    ) -> f64 {
        let next = self
            .0
            .iter()
            .copied()
            .filter(|&e| e > from + eps)
            .fold(f64::INFINITY, f64::min);
        match next {
            _ if to < end - eps || !same_inputs => to,
            e if e <= to + eps => to,
            e => e,
        }
    }
}

/// The solver's failure as the step's: a divergence (a refused step, or a step fallen to the
/// clock's resolution) discards, a used-up budget is an error saying how far it got of `end`.
pub(super) fn step_failure(failure: Failure<(f64, String)>, end: f64) -> StepFailure {
    match failure {
        Failure::Stopped((last_time, reason)) => StepFailure::Diverged { last_time, reason },
        Failure::Underflow { at } => StepFailure::Diverged {
            last_time: at,
            reason: "the solver's step fell to the clock's resolution: the state is changing \
                     without bound"
                .into(),
        },
        Failure::Budget { steps, at } => StepFailure::Error(format!(
            "the solver took solver.max_steps = {steps} internal steps and reached only t = {at} s \
             of {end} s (raise solver.max_steps or solver.max_step, or loosen the tolerance)"
        )),
    }
}
