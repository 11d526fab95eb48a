//! Binary tournament selection (Deb et al. 2002 §III-C): the constrained-dominating design wins, then
//! the larger crowding distance, then a fair coin. Deb's code runs the tournaments over two shuffled
//! permutations of the population, four designs at a time.

use rand::RngExt;

use super::Rng;
use crate::nsga2::Individual;
use crate::sorting::dominates;

/// The winner of the tournament between members `a` and `b` of `population`.
pub fn tournament(population: &[Individual], a: usize, b: usize, rng: &mut Rng) -> usize {
    let (pa, pb) = (&population[a], &population[b]);
    if dominates(&pa.eval, &pb.eval) {
        return a;
    }
    if dominates(&pb.eval, &pa.eval) {
        return b;
    }
    if pa.crowding > pb.crowding {
        return a;
    }
    if pb.crowding > pa.crowding {
        return b;
    }
    if rng.random::<f64>() <= 0.5 { a } else { b }
}

/// A random permutation of `0..n` (Deb's `shuffle`: each position swapped with a later one).
pub fn permutation(n: usize, rng: &mut Rng) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    for i in 0..n {
        let j = i + (rng.random::<f64>() * (n - i) as f64) as usize;
        order.swap(i, j.min(n - 1));
    }
    order
}
