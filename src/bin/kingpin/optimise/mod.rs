//! The optimiser (DESIGN §5): NSGA-II ([`nsga2`]) over a [`problem::Problem`], the benchmark problems
//! ([`benchmarks`]) and exact hypervolume ([`hypervolume`]). Separate pieces as in pymoo: problem,
//! algorithm, operators, indicators.

pub mod benchmarks;
pub mod farm;
pub mod fmu_study;
pub mod hypervolume;
pub mod interrupt;
#[cfg(feature = "mpi")]
pub mod mpi;
pub mod nsga2;
pub mod problem;
pub mod run;
pub mod sampling;
pub mod statistics;
pub mod study;
pub mod study_run;
pub mod units;
