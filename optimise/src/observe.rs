//! Side effects attached to the generation loop, not written into it (as argmin's observers and
//! pymoo's callbacks): [`crate::nsga2::Nsga2::run`] calls each [`Observer`] in order after every
//! generation. Here are the hypervolume history and the interrupt check; the study run adds its
//! checkpoint, and a front end its progress display through [`Progress`].

use crate::Error;
use crate::hypervolume::hypervolume;
use crate::nsga2::Nsga2;

/// Whether the run goes on after this generation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Stop after this generation.
    Stop,
}

/// Called after every generation.
pub trait Observer {
    /// Look at the algorithm after its latest generation. An error stops the run at once.
    fn observe(&mut self, algorithm: &Nsga2) -> Result<Control, Error>;
}

impl<F: FnMut(&Nsga2) -> Result<Control, Error>> Observer for F {
    fn observe(&mut self, algorithm: &Nsga2) -> Result<Control, Error> {
        self(algorithm)
    }
}

/// The objective vectors of the feasible first front.
pub fn front_objectives(algorithm: &Nsga2) -> Vec<Vec<f64>> {
    algorithm
        .front()
        .iter()
        .map(|i| i.eval.objectives.clone())
        .collect()
}

/// The hypervolume of the feasible front after every generation. The reference point is given, or
/// fixed after the first generation with a feasible design at 10 % of each objective's range beyond
/// that front's worst value (so the history is comparable from generation to generation).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct HypervolumeHistory {
    /// The reference point (None until fixed).
    pub reference: Option<Vec<f64>>,
    /// Hypervolume after each generation (0 before the reference is fixed).
    pub history: Vec<f64>,
}

impl HypervolumeHistory {
    /// A history at `reference` (None: fixed from the first feasible front).
    pub fn new(reference: Option<Vec<f64>>) -> HypervolumeHistory {
        HypervolumeHistory {
            reference,
            history: Vec::new(),
        }
    }

    /// The latest hypervolume.
    pub fn last(&self) -> f64 {
        self.history.last().copied().unwrap_or(0.0)
    }

    /// Record the hypervolume of `front`.
    pub fn record(&mut self, front: &[Vec<f64>]) -> f64 {
        if self.reference.is_none() && !front.is_empty() {
            let m = front[0].len();
            self.reference = Some(
                (0..m)
                    .map(|k| {
                        let (lo, hi) = front
                            .iter()
                            .map(|f| f[k])
                            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                                (a.min(v), b.max(v))
                            });
                        hi + 0.1 * (hi - lo).max(hi.abs() * 0.1).max(1e-9)
                    })
                    .collect(),
            );
        }
        let hv = self
            .reference
            .as_ref()
            .map_or(0.0, |r| hypervolume(front, r));
        self.history.push(hv);
        hv
    }
}

impl Observer for HypervolumeHistory {
    fn observe(&mut self, algorithm: &Nsga2) -> Result<Control, Error> {
        self.record(&front_objectives(algorithm));
        Ok(Control::Continue)
    }
}

/// Stops the run after the generation in which SIGINT or SIGTERM arrived (see
/// [`crate::interrupt`]); install the handler first.
#[derive(Debug, Clone, Copy, Default)]
pub struct Interrupt;

impl Observer for Interrupt {
    fn observe(&mut self, _algorithm: &Nsga2) -> Result<Control, Error> {
        Ok(match crate::interrupt::received() {
            Some(_) => Control::Stop,
            None => Control::Continue,
        })
    }
}

/// A progress display for a study run (a front end's progress bar).
pub trait Progress {
    /// `generation` of `of` is done: its hypervolume and the size of its feasible front.
    fn generation(&mut self, generation: usize, of: usize, hypervolume: f64, front: usize);
    /// The run continues from a checkpoint after `generation`.
    fn resumed(&mut self, _generation: usize) {}
    /// The run is over (stopped or finished).
    fn finish(&mut self) {}
}

/// No progress display.
impl Progress for () {
    fn generation(&mut self, _: usize, _: usize, _: f64, _: usize) {}
}
