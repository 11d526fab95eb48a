//! `optimise` — robust multi-objective optimisation over any FMI 2.0 or 3.0 Co-Simulation FMU. It
//! reaches a model only through the FMI C API of a loaded `.fmu` (via the `fmi` crate) and knows no
//! vehicle.
//!
//! The pieces, as in pymoo, are separate units:
//! - [`problem`]: what NSGA-II optimises ([`problem::Problem`], [`problem::Evaluation`]);
//! - [`nsga2`]: the algorithm (Deb et al. 2002), composed of [`sorting`] (constrained non-dominated
//!   sort, crowding) and [`operators`] (tournament, SBX, polynomial mutation);
//! - [`observe`]: side effects attached to the generation loop (progress, hypervolume history,
//!   checkpoint, interrupt);
//! - [`checkpoint`]: the one codec for a run's saved state;
//! - [`hypervolume`], [`benchmarks`] (ZDT, DTLZ2) and [`sampling`] (MC, LHS, scrambled Sobol');
//! - [`least_squares`]: bounded nonlinear least squares and its estimate's uncertainty (the fit
//!   behind `kingpin calibrate`);
//! - [`lock`]: the advisory lock on an output folder;
//! - [`dispatch`]: where a generation's runs execute (threads; MPI ranks behind the `mpi` feature);
//! - [`study`]: the robust study over an FMU — schema, compile, runner, reducers, statistics, run
//!   and report;
//! - [`sensitivity`]: regression sensitivities of a study's outputs.
//!
//! Optimising ZDT1 through the library:
//!
//! ```
//! use optimise::benchmarks::Benchmark;
//! use optimise::hypervolume::hypervolume;
//! use optimise::nsga2::{Nsga2, Settings};
//!
//! let problem = Benchmark::Zdt1.problem();
//! let settings = Settings { population: 100, generations: 200, ..Settings::default() };
//! let mut algorithm = Nsga2::new(&problem, settings, 7)?;
//! algorithm.run(&problem, false, &mut [])?;
//! let front: Vec<Vec<f64>> = algorithm.front().iter().map(|i| i.eval.objectives.clone()).collect();
//! let hv = hypervolume(&front, &[1.1, 1.1]);
//! // The true front's hypervolume at (1.1, 1.1) is 1.21 − 1/3 ≈ 0.8767; 200 generations get close.
//! assert!(hv > 0.85 && hv <= Benchmark::Zdt1.true_hypervolume(), "{hv}");
//! # Ok::<(), optimise::Error>(())
//! ```
//!
//! A robust study on an FMU is a TOML text compiled against the FMU's modelDescription; see
//! [`study`] for an example that runs one.

pub mod benchmarks;
pub mod bootstrap;
pub mod checkpoint;
pub mod dispatch;
mod error;
pub mod hypervolume;
pub mod interrupt;
pub mod least_squares;
pub mod lock;
#[cfg(feature = "mpi")]
pub mod mpi;
pub mod nsga2;
pub mod observe;
pub mod operators;
pub mod problem;
pub mod sampling;
pub mod sensitivity;
pub mod sorting;
pub mod study;

pub use error::Error;
