//! The optimisation problem seen by NSGA-II: bounded real variables in, objectives (minimised) and a
//! constraint violation out. The FMU study and the benchmark problems are implementations.

/// The result of evaluating one design.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Objective values (minimised).
    pub objectives: Vec<f64>,
    /// Total constraint violation, ≥ 0 (0 = feasible).
    pub violation: f64,
    /// The statistic of each constraint (for the reports; NSGA-II uses only `violation`).
    pub constraints: Vec<f64>,
    /// Why the evaluation failed (the design is then infeasible), if it did.
    pub failure: Option<String>,
    /// The moments of each robust term behind the statistics, in term order: the sample mean and
    /// standard deviation (mean, sd, mean, sd, …), with noise factors followed by the product and
    /// noise sd (four a term); empty for a problem without samples.
    pub moments: Vec<f64>,
}

impl Evaluation {
    /// A feasible evaluation.
    pub fn feasible(objectives: Vec<f64>) -> Evaluation {
        Evaluation {
            objectives,
            violation: 0.0,
            constraints: Vec::new(),
            failure: None,
            moments: Vec::new(),
        }
    }
}

/// A multi-objective problem.
pub trait Problem: Sync {
    /// Name for reports.
    fn name(&self) -> &str;
    /// Lower and upper bound of each variable.
    fn bounds(&self) -> &[(f64, f64)];
    /// Number of objectives.
    fn objectives(&self) -> usize;
    /// Evaluate a batch of designs (one result per design, in order). A design that fails is an
    /// `Evaluation` with its `failure`; `Err` means the evaluation machinery itself broke (a worker
    /// rank died, say) and the run must stop.
    fn evaluate(&self, designs: &[Vec<f64>]) -> Result<Vec<Evaluation>, crate::Error>;
}
