//! What a model implements to become an FMU: the [`Model`] trait, the [`Store`] of variable values it
//! reads its parameters and inputs from and writes its outputs to, and the fixed-sub-step helper.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::variables::{Kind, ModelInfo};

/// The current value of every variable, one array per base type, indexed by value reference.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Store {
    /// Real values.
    pub real: Vec<f64>,
    /// Integer and Enumeration values.
    pub integer: Vec<i32>,
    /// Boolean values.
    pub boolean: Vec<bool>,
    /// String values.
    pub string: Vec<String>,
    /// Set by any successful `fmi2Set*` of a parameter; the model clears it when it has re-read them.
    pub parameters_changed: bool,
    /// The tolerance given to `fmi2SetupExperiment` (`None`: not defined; the model then uses its
    /// DefaultExperiment's).
    pub tolerance: Option<f64>,
}

impl Store {
    /// The start values of the table (0, false or "" where a variable has none).
    pub fn from_start_values(info: &ModelInfo) -> Store {
        let mut store = Store {
            real: Vec::new(),
            integer: Vec::new(),
            boolean: Vec::new(),
            string: Vec::new(),
            parameters_changed: true,
            tolerance: None,
        };
        for v in &info.variables {
            match &v.kind {
                Kind::Real { start, .. } => store.real.push(start.unwrap_or(0.0)),
                Kind::Integer { start, .. } | Kind::Enumeration { start, .. } => {
                    store.integer.push(start.unwrap_or(0))
                }
                Kind::Boolean { start } => store.boolean.push(start.unwrap_or(false)),
                Kind::String { start } => store.string.push(start.clone().unwrap_or_default()),
            }
        }
        store
    }
}

/// Why a step did not complete.
#[derive(Debug, Clone, PartialEq)]
pub enum StepFailure {
    /// The model diverged (NaN, unphysical state): `fmi2Discard`. The model stays at `last_time`, its
    /// last good state, and `reason` says what diverged.
    Diverged {
        /// Time of the last good sub-step.
        last_time: f64,
        /// What went wrong, naming the quantity.
        reason: String,
    },
    /// An unrecoverable error: `fmi2Error`.
    Error(String),
}

/// A model that the export layer can wrap as an FMI 2.0 Co-Simulation FMU.
///
/// The model is plain data (`Clone` for `fmi2GetFMUstate`, serde for `fmi2SerializeFMUstate`); it
/// must hold no pointers and no shared mutable state, so that instances in different threads are
/// independent.
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// Identity, units, types and the variable table. Called once per instance.
    fn info() -> ModelInfo;

    /// A fresh model, as after `fmi2Instantiate` or `fmi2Reset`.
    fn new() -> Self;

    /// Called by `fmi2ExitInitializationMode`: read parameters and inputs, set the initial state, and
    /// write every output and calculated parameter into the store. Errors name the offending variable.
    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), String>;

    /// Advance from `t` to `t + h` exactly, reading inputs and tunable parameters from the store and
    /// writing the outputs at `t + h`.
    fn step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), StepFailure>;
}

/// The internal sub-steps that cover `[t, t + h]` with a fixed step `dt`: each sub-step starts at
/// `t + k·dt` (no accumulated sum), the last is shortened to land exactly on `t + h`. A last piece
/// shorter than 1e-9·dt is merged into the previous sub-step so that rounding never yields a
/// zero-length step.
pub fn sub_steps(t: f64, h: f64, dt: f64) -> impl Iterator<Item = (f64, f64)> {
    let end = t + h;
    let exact = h / dt;
    let mut n = exact.floor();
    if exact - n > 1e-9 {
        n += 1.0;
    }
    let n = (n.max(1.0)) as u64;
    (0..n).map(move |k| {
        let start = t + k as f64 * dt;
        let stop = if k + 1 == n {
            end
        } else {
            t + (k + 1) as f64 * dt
        };
        (start, stop - start)
    })
}

#[cfg(test)]
mod tests {
    use super::sub_steps;

    #[test]
    fn sub_steps_land_exactly_on_the_end() {
        for &(t, h, dt) in &[
            (0.0, 0.01, 0.001),
            (1.3, 0.0105, 0.001),
            (0.0, 0.0004, 0.001),
            (5.0, 1.0, 0.3),
        ] {
            let steps: Vec<_> = sub_steps(t, h, dt).collect();
            let (last_t, last_h) = steps[steps.len() - 1];
            assert_eq!(last_t + last_h, t + h);
            assert!(
                steps
                    .iter()
                    .all(|&(_, s)| s > 0.0 && s <= dt * (1.0 + 1e-9))
            );
            let total: f64 = steps.iter().map(|s| s.1).sum();
            assert!((total - h).abs() < 1e-12);
        }
        assert_eq!(sub_steps(0.0, 0.01, 0.001).count(), 10);
        assert_eq!(sub_steps(0.0, 0.0105, 0.001).count(), 11);
    }
}
