//! NSGA-II exactly as Deb, Pratap, Agarwal & Meyarivan (2002) and their reference C code define it
//! (nsga2-robust-notes §1.1): fast non-dominated sort with constrained domination, crowding distance
//! (both ends infinite, normalised by the front's range, divided by the number of objectives), binary
//! tournaments on two shuffled permutations (constrained domination, then crowding, then a coin),
//! bounded SBX (per variable with probability 0.5, children swapped with probability 0.5) and bounded
//! polynomial mutation (v1.1), elitist (μ + λ) survival. Every random number comes from one seeded
//! stream in a fixed order, so a seed gives the same run bit for bit.

use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

use super::problem::{Evaluation, Problem};

/// Algorithm settings (defaults: Deb's real-coded settings).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Population size N (a multiple of 4).
    pub population: usize,
    /// Generations (the initial population counts as the first).
    pub generations: usize,
    /// SBX probability per pair.
    pub crossover_probability: f64,
    /// SBX distribution index η_c.
    pub crossover_eta: f64,
    /// Mutation probability per variable (None: 1/n).
    pub mutation_probability: Option<f64>,
    /// Polynomial mutation distribution index η_m.
    pub mutation_eta: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            population: 100,
            generations: 250,
            crossover_probability: 0.9,
            crossover_eta: 20.0,
            mutation_probability: None,
            mutation_eta: 20.0,
        }
    }
}

/// One member of the population.
#[derive(Debug, Clone, PartialEq)]
pub struct Individual {
    /// Design variables.
    pub x: Vec<f64>,
    /// Its evaluation.
    pub eval: Evaluation,
    /// Non-domination rank (0 = first front).
    pub rank: usize,
    /// Crowding distance within its front.
    pub crowding: f64,
}

/// Constrained domination (Deb 2002 §VI): feasible beats infeasible, less violation beats more, and
/// between feasible designs Pareto dominance.
pub fn dominates(a: &Evaluation, b: &Evaluation) -> bool {
    match (a.violation > 0.0, b.violation > 0.0) {
        (false, true) => true,
        (true, false) => false,
        (true, true) => a.violation < b.violation,
        (false, false) => {
            let mut better = false;
            for (x, y) in a.objectives.iter().zip(&b.objectives) {
                if x > y {
                    return false;
                }
                better |= x < y;
            }
            better
        }
    }
}

/// Non-dominated sort: the fronts as lists of indices into `evals` (each in index order).
///
/// Efficient non-dominated sort, sequential search (ENS-SS, Zhang et al. 2015): visit the designs in
/// lexicographic order of (violation, objectives) — a design that constrained-dominates another always
/// comes first — and put each into the first front none of whose members dominates it. The fronts are
/// exactly those of Deb's fast non-dominated sort, at a fraction of its O(M N²) cost on typical
/// populations.
pub fn non_dominated_sort(evals: &[&Evaluation]) -> Vec<Vec<usize>> {
    let mut order: Vec<usize> = (0..evals.len()).collect();
    order.sort_by(|&a, &b| {
        let (x, y) = (evals[a], evals[b]);
        let infeasible = |e: &Evaluation| if e.violation > 0.0 { e.violation } else { 0.0 };
        infeasible(x)
            .total_cmp(&infeasible(y))
            .then_with(|| {
                x.objectives
                    .iter()
                    .zip(&y.objectives)
                    .map(|(p, q)| p.total_cmp(q))
                    .find(|o| o.is_ne())
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
            .then(a.cmp(&b))
    });
    let mut fronts: Vec<Vec<usize>> = Vec::new();
    for i in order {
        match fronts
            .iter_mut()
            .find(|front| !front.iter().rev().any(|&j| dominates(evals[j], evals[i])))
        {
            Some(front) => front.push(i),
            None => fronts.push(vec![i]),
        }
    }
    for front in &mut fronts {
        front.sort_unstable();
    }
    fronts
}

/// Deb's fast non-dominated sort (2002 §III-A), kept as the reference the faster sort is tested against.
#[cfg(test)]
fn fast_non_dominated_sort(evals: &[&Evaluation]) -> Vec<Vec<usize>> {
    let n = evals.len();
    let mut dominated_by = vec![0usize; n];
    let mut dominates_list: Vec<Vec<usize>> = vec![Vec::new(); n];
    for p in 0..n {
        for q in (p + 1)..n {
            if dominates(evals[p], evals[q]) {
                dominates_list[p].push(q);
                dominated_by[q] += 1;
            } else if dominates(evals[q], evals[p]) {
                dominates_list[q].push(p);
                dominated_by[p] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| dominated_by[i] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &p in &current {
            for &q in &dominates_list[p] {
                dominated_by[q] -= 1;
                if dominated_by[q] == 0 {
                    next.push(q);
                }
            }
        }
        next.sort_unstable();
        fronts.push(current);
        current = next;
    }
    fronts
}

/// Crowding distances of the members of one front.
pub fn crowding(front: &[&Evaluation]) -> Vec<f64> {
    let n = front.len();
    let m = front.first().map_or(0, |e| e.objectives.len());
    let mut distance = vec![0.0; n];
    if n <= 2 {
        return vec![f64::INFINITY; n];
    }
    let mut order: Vec<usize> = (0..n).collect();
    for k in 0..m {
        order.sort_by(|&a, &b| {
            front[a].objectives[k]
                .total_cmp(&front[b].objectives[k])
                .then(a.cmp(&b))
        });
        let (lo, hi) = (
            front[order[0]].objectives[k],
            front[order[n - 1]].objectives[k],
        );
        distance[order[0]] = f64::INFINITY;
        distance[order[n - 1]] = f64::INFINITY;
        let range = hi - lo;
        if !(range.is_finite() && range > 0.0) {
            continue;
        }
        for i in 1..n - 1 {
            let gap = front[order[i + 1]].objectives[k] - front[order[i - 1]].objectives[k];
            distance[order[i]] += gap / range;
        }
    }
    distance.iter().map(|d| d / m.max(1) as f64).collect()
}

/// An individual with every float as its bit pattern (bit-exact, and JSON cannot hold the infinities
/// of failed designs).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Saved {
    x: Vec<u64>,
    objectives: Vec<u64>,
    violation: u64,
    constraints: Vec<u64>,
    failure: Option<String>,
    rank: usize,
    crowding: u64,
}

impl Saved {
    fn from(i: &Individual) -> Saved {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect();
        Saved {
            x: bits(&i.x),
            objectives: bits(&i.eval.objectives),
            violation: i.eval.violation.to_bits(),
            constraints: bits(&i.eval.constraints),
            failure: i.eval.failure.clone(),
            rank: i.rank,
            crowding: i.crowding.to_bits(),
        }
    }

    fn into_individual(self) -> Individual {
        let floats = |v: Vec<u64>| v.into_iter().map(f64::from_bits).collect();
        Individual {
            x: floats(self.x),
            eval: Evaluation {
                objectives: floats(self.objectives),
                violation: f64::from_bits(self.violation),
                constraints: floats(self.constraints),
                failure: self.failure,
            },
            rank: self.rank,
            crowding: f64::from_bits(self.crowding),
        }
    }
}

/// The state of a run between generations.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Checkpoint {
    /// Generations done.
    pub generation: usize,
    rng: Xoshiro256PlusPlus,
    population: Vec<Saved>,
}

/// The running algorithm: population, generation count and random stream.
pub struct Nsga2 {
    settings: Settings,
    bounds: Vec<(f64, f64)>,
    rng: Xoshiro256PlusPlus,
    /// Current population (ranked, with crowding distances).
    pub population: Vec<Individual>,
    /// Generations done (the initial population is generation 1).
    pub generation: usize,
}

fn rank_and_crowd(population: &mut [Individual]) {
    let evals: Vec<&Evaluation> = population.iter().map(|i| &i.eval).collect();
    let fronts = non_dominated_sort(&evals);
    let mut assigned = vec![(0usize, 0.0f64); population.len()];
    for (rank, front) in fronts.iter().enumerate() {
        let members: Vec<&Evaluation> = front.iter().map(|&i| evals[i]).collect();
        for (&i, d) in front.iter().zip(crowding(&members)) {
            assigned[i] = (rank, d);
        }
    }
    for (ind, (rank, d)) in population.iter_mut().zip(assigned) {
        ind.rank = rank;
        ind.crowding = d;
    }
}

impl Nsga2 {
    /// A random initial population, evaluated and ranked.
    pub fn new(problem: &dyn Problem, settings: Settings, seed: u64) -> Result<Nsga2, String> {
        if settings.population < 4 || settings.population % 4 != 0 {
            return Err(format!(
                "nsga2.population must be a positive multiple of 4 (Deb's tournament takes four at a time), not {}",
                settings.population
            ));
        }
        let bounds = problem.bounds().to_vec();
        if let Some((i, b)) = bounds
            .iter()
            .enumerate()
            .find(|(_, b)| b.0.partial_cmp(&b.1) != Some(std::cmp::Ordering::Less))
        {
            return Err(format!(
                "variable {i}: lower bound {} is not below the upper bound {}",
                b.0, b.1
            ));
        }
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let designs: Vec<Vec<f64>> = (0..settings.population)
            .map(|_| {
                bounds
                    .iter()
                    .map(|&(lo, hi)| lo + (hi - lo) * rng.random::<f64>())
                    .collect()
            })
            .collect();
        let population = evaluate(problem, designs)?;
        let mut algorithm = Nsga2 {
            settings,
            bounds,
            rng,
            population,
            generation: 1,
        };
        rank_and_crowd(&mut algorithm.population);
        Ok(algorithm)
    }

    fn tournament(&mut self, a: usize, b: usize) -> usize {
        let (pa, pb) = (&self.population[a], &self.population[b]);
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
        if self.rng.random::<f64>() <= 0.5 {
            a
        } else {
            b
        }
    }

    fn shuffled(&mut self) -> Vec<usize> {
        let n = self.population.len();
        let mut order: Vec<usize> = (0..n).collect();
        for i in 0..n {
            let j = i + (self.rng.random::<f64>() * (n - i) as f64) as usize;
            order.swap(i, j.min(n - 1));
        }
        order
    }

    /// Bounded SBX of two parents (Deb's `realcross`).
    fn crossover(&mut self, p1: &[f64], p2: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let (mut c1, mut c2) = (p1.to_vec(), p2.to_vec());
        if self.rng.random::<f64>() > self.settings.crossover_probability {
            return (c1, c2);
        }
        let eta = self.settings.crossover_eta;
        for i in 0..p1.len() {
            if self.rng.random::<f64>() > 0.5 || (p1[i] - p2[i]).abs() <= 1e-14 {
                continue;
            }
            let (y1, y2) = (p1[i].min(p2[i]), p1[i].max(p2[i]));
            let (lo, hi) = self.bounds[i];
            let u = self.rng.random::<f64>();
            let spread = |beta: f64| {
                let alpha = 2.0 - beta.powf(-(eta + 1.0));
                if u <= 1.0 / alpha {
                    (u * alpha).powf(1.0 / (eta + 1.0))
                } else {
                    (1.0 / (2.0 - u * alpha)).powf(1.0 / (eta + 1.0))
                }
            };
            let low = 0.5 * ((y1 + y2) - spread(1.0 + 2.0 * (y1 - lo) / (y2 - y1)) * (y2 - y1));
            let high = 0.5 * ((y1 + y2) + spread(1.0 + 2.0 * (hi - y2) / (y2 - y1)) * (y2 - y1));
            let (low, high) = (low.clamp(lo, hi), high.clamp(lo, hi));
            if self.rng.random::<f64>() <= 0.5 {
                c1[i] = high;
                c2[i] = low;
            } else {
                c1[i] = low;
                c2[i] = high;
            }
        }
        (c1, c2)
    }

    /// Bounded polynomial mutation (Deb's `real_mutate_ind`, v1.1).
    fn mutate(&mut self, x: &mut [f64]) {
        let pm = self
            .settings
            .mutation_probability
            .unwrap_or(1.0 / x.len() as f64);
        let eta = self.settings.mutation_eta;
        for (i, value) in x.iter_mut().enumerate() {
            if self.rng.random::<f64>() > pm {
                continue;
            }
            let (lo, hi) = self.bounds[i];
            let y = *value;
            let (d1, d2) = ((y - lo) / (hi - lo), (hi - y) / (hi - lo));
            let u = self.rng.random::<f64>();
            let power = 1.0 / (eta + 1.0);
            let dq = if u <= 0.5 {
                (2.0 * u + (1.0 - 2.0 * u) * (1.0 - d1).powf(eta + 1.0)).powf(power) - 1.0
            } else {
                1.0 - (2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - d2).powf(eta + 1.0)).powf(power)
            };
            *value = (y + dq * (hi - lo)).clamp(lo, hi);
        }
    }

    /// One generation: offspring by tournament, SBX and mutation; survival of the best N of 2N.
    /// On an evaluation error the population is left as it was.
    pub fn step(&mut self, problem: &dyn Problem) -> Result<(), String> {
        let n = self.population.len();
        let mut children = Vec::with_capacity(n);
        for _ in 0..2 {
            let order = self.shuffled();
            for q in order.chunks_exact(4) {
                let a = self.tournament(q[0], q[1]);
                let b = self.tournament(q[2], q[3]);
                let (pa, pb) = (self.population[a].x.clone(), self.population[b].x.clone());
                let (mut c1, mut c2) = self.crossover(&pa, &pb);
                self.mutate(&mut c1);
                self.mutate(&mut c2);
                children.push(c1);
                children.push(c2);
            }
        }
        let offspring = evaluate(problem, children)?;
        let mut combined = std::mem::take(&mut self.population);
        combined.extend(offspring);
        let evals: Vec<&Evaluation> = combined.iter().map(|i| &i.eval).collect();
        let fronts = non_dominated_sort(&evals);
        let mut keep: Vec<(usize, usize, f64)> = Vec::with_capacity(n);
        for (rank, front) in fronts.iter().enumerate() {
            let members: Vec<&Evaluation> = front.iter().map(|&i| evals[i]).collect();
            let distances = crowding(&members);
            let mut ranked: Vec<(usize, usize, f64)> = front
                .iter()
                .zip(distances)
                .map(|(&i, d)| (i, rank, d))
                .collect();
            if keep.len() + ranked.len() > n {
                ranked.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.0.cmp(&b.0)));
                ranked.truncate(n - keep.len());
            }
            keep.extend(ranked);
            if keep.len() == n {
                break;
            }
        }
        let mut slots: Vec<Option<Individual>> = combined.into_iter().map(Some).collect();
        self.population = keep
            .into_iter()
            .filter_map(|(i, rank, crowding)| {
                slots[i].take().map(|ind| Individual {
                    rank,
                    crowding,
                    ..ind
                })
            })
            .collect();
        self.generation += 1;
        Ok(())
    }

    /// Run to the configured number of generations, calling `after` after each one (the initial
    /// population included, unless `skip_first`: a resumed run has reported it already); `after`
    /// returning false stops the run there. An evaluation error stops it before `after`.
    pub fn run(
        &mut self,
        problem: &dyn Problem,
        skip_first: bool,
        mut after: impl FnMut(&Nsga2) -> bool,
    ) -> Result<(), String> {
        if !skip_first && !after(self) {
            return Ok(());
        }
        while self.generation < self.settings.generations {
            self.step(problem)?;
            if !after(self) {
                return Ok(());
            }
        }
        Ok(())
    }

    /// Everything needed to continue this run exactly: the population, the generation and the
    /// random stream's state.
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            generation: self.generation,
            rng: self.rng.clone(),
            population: self.population.iter().map(Saved::from).collect(),
        }
    }

    /// Continue from `checkpoint` (made with the same problem and settings).
    pub fn resume(problem: &dyn Problem, settings: Settings, checkpoint: Checkpoint) -> Nsga2 {
        Nsga2 {
            settings,
            bounds: problem.bounds().to_vec(),
            rng: checkpoint.rng,
            population: checkpoint
                .population
                .into_iter()
                .map(Saved::into_individual)
                .collect(),
            generation: checkpoint.generation,
        }
    }

    /// The feasible first front.
    pub fn front(&self) -> Vec<&Individual> {
        self.population
            .iter()
            .filter(|i| i.rank == 0 && i.eval.violation == 0.0)
            .collect()
    }
}

fn evaluate(problem: &dyn Problem, designs: Vec<Vec<f64>>) -> Result<Vec<Individual>, String> {
    let evals = problem.evaluate(&designs)?;
    Ok(designs
        .into_iter()
        .zip(evals)
        .map(|(x, mut eval)| {
            if eval.failure.is_some() || eval.objectives.iter().any(|v| !v.is_finite()) {
                // A failed or non-finite evaluation is infeasible, never optimal.
                eval.violation = f64::INFINITY;
                eval.objectives.iter_mut().for_each(|v| *v = f64::INFINITY);
            }
            Individual {
                x,
                eval,
                rank: 0,
                crowding: 0.0,
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(o: &[f64], v: f64) -> Evaluation {
        Evaluation {
            objectives: o.to_vec(),
            violation: v,
            constraints: Vec::new(),
            failure: None,
        }
    }

    #[test]
    fn constrained_domination_and_fronts() {
        assert!(dominates(&e(&[1.0, 1.0], 0.0), &e(&[1.0, 2.0], 0.0)));
        assert!(!dominates(&e(&[1.0, 2.0], 0.0), &e(&[2.0, 1.0], 0.0)));
        assert!(
            dominates(&e(&[9.0, 9.0], 0.0), &e(&[0.0, 0.0], 0.1)),
            "feasible beats infeasible"
        );
        assert!(
            dominates(&e(&[9.0, 9.0], 0.1), &e(&[0.0, 0.0], 0.2)),
            "less violation wins"
        );
        let pts = [
            e(&[1.0, 4.0], 0.0),
            e(&[2.0, 2.0], 0.0),
            e(&[4.0, 1.0], 0.0),
            e(&[3.0, 3.0], 0.0),
            e(&[5.0, 5.0], 0.0),
        ];
        let refs: Vec<&Evaluation> = pts.iter().collect();
        assert_eq!(
            non_dominated_sort(&refs),
            vec![vec![0, 1, 2], vec![3], vec![4]]
        );
        let c = crowding(&refs[..3]);
        assert!(c[0].is_infinite() && c[2].is_infinite());
        // Middle point: (4 − 1)/3 + (4 − 1)/3, divided by 2 objectives = 1.
        assert!((c[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn efficient_sort_equals_deb_fast_sort() {
        use rand::{RngExt, SeedableRng};
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
        for m in [2, 3] {
            for _ in 0..50 {
                let evals: Vec<Evaluation> = (0..60)
                    .map(|_| {
                        // Coarse values give ties and duplicates; some designs infeasible.
                        let o = (0..m)
                            .map(|_| (rng.random::<f64>() * 6.0).floor())
                            .collect::<Vec<_>>();
                        let v = if rng.random::<f64>() < 0.2 {
                            (rng.random::<f64>() * 3.0).floor()
                        } else {
                            0.0
                        };
                        e(&o, v)
                    })
                    .collect();
                let refs: Vec<&Evaluation> = evals.iter().collect();
                assert_eq!(non_dominated_sort(&refs), fast_non_dominated_sort(&refs));
            }
        }
    }

    #[test]
    fn operators_stay_in_bounds_and_runs_repeat_bit_for_bit() {
        let problem = super::super::benchmarks::Benchmark::Zdt4.problem();
        let settings = Settings {
            population: 20,
            generations: 15,
            ..Settings::default()
        };
        let run = |seed| {
            let mut a = Nsga2::new(&problem, settings, seed).unwrap_or_else(|e| panic!("{e}"));
            a.run(&problem, false, |_| true).unwrap();
            a.population
                .iter()
                .flat_map(|i| i.x.clone())
                .map(f64::to_bits)
                .collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
        let mut a = Nsga2::new(&problem, settings, 1).unwrap_or_else(|e| panic!("{e}"));
        a.run(&problem, false, |alg| {
            for ind in &alg.population {
                for (v, (lo, hi)) in ind.x.iter().zip(problem.bounds()) {
                    assert!(v >= lo && v <= hi);
                }
            }
            true
        })
        .unwrap();
        assert!(
            Nsga2::new(
                &problem,
                Settings {
                    population: 10,
                    ..settings
                },
                1
            )
            .is_err()
        );
    }
}
