//! The optimiser (DESIGN §5): NSGA-II ([`nsga2`]) over a [`problem::Problem`], the benchmark problems
//! ([`benchmarks`]) and exact hypervolume ([`hypervolume`]). Separate pieces as in pymoo: problem,
//! algorithm, operators, indicators.

pub mod benchmarks;
pub mod hypervolume;
pub mod nsga2;
pub mod problem;
pub mod run;
