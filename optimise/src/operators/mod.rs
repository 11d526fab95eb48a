//! NSGA-II's variation operators as separate units, each drawing from the run's one random stream in
//! a fixed order (so a seed repeats a run bit for bit): binary [`tournament`] selection, bounded
//! simulated binary crossover ([`sbx`]) and bounded polynomial [`mutation`], as in Deb's reference
//! code (nsga2-r v1.1). [`crate::nsga2`] composes them.

pub mod mutation;
pub mod sbx;
pub mod tournament;

/// The random stream every operator draws from.
pub type Rng = rand_xoshiro::Xoshiro256PlusPlus;
