//! NSGA-II exactly as Deb, Pratap, Agarwal & Meyarivan (2002) and their reference C code define it
//! (docs/optimiser.md): fast non-dominated sort with constrained domination, crowding distance
//! (both ends infinite, normalised by the front's range, divided by the number of objectives), binary
//! tournaments on two shuffled permutations (constrained domination, then crowding, then a coin),
//! bounded SBX (per variable with probability 0.5, children swapped with probability 0.5) and bounded
//! polynomial mutation (v1.1), elitist (μ + λ) survival. Every random number comes from one seeded
//! stream in a fixed order, so a seed gives the same run bit for bit.

use rand::{RngExt, SeedableRng};

use crate::Error;
use crate::checkpoint::{AlgorithmState, SavedIndividual};
use crate::observe::{Control, Observer};
use crate::operators::Rng;
use crate::operators::mutation::PolynomialMutation;
use crate::operators::sbx::Sbx;
use crate::operators::tournament::{permutation, tournament};
use crate::problem::{Evaluation, Problem};
use crate::sorting::{crowding, non_dominated_sort};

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
    /// Re-estimate the surviving parents in every generation together with the offspring (one
    /// batch, so on the same samples under common random numbers), so that survival compares every
    /// candidate on today's samples and no parent keeps a lucky estimate from the generation that
    /// first sampled it (the optimiser's curse of noisy elitism). Twice the evaluations per
    /// generation; off for deterministic problems, where it would change nothing.
    pub reestimate_parents: bool,
}

/// The largest population and number of generations a run may have.
pub const MAX_POPULATION: usize = 10_000;
/// See [`MAX_POPULATION`].
pub const MAX_GENERATIONS: usize = 100_000;

impl Settings {
    /// Every setting within what the algorithm allows; the message names the setting, its value and
    /// the allowed range.
    pub fn check(&self) -> Result<(), Error> {
        let fail = |m: String| Err(Error::Settings(m));
        if self.population < 4 || self.population % 4 != 0 || self.population > MAX_POPULATION {
            return fail(format!(
                "population: {} is not a multiple of 4 from 4 to {MAX_POPULATION} (Deb's tournament takes four at a time)",
                self.population
            ));
        }
        if !(1..=MAX_GENERATIONS).contains(&self.generations) {
            return fail(format!(
                "generations: {} is not within 1 … {MAX_GENERATIONS} (the initial population is generation 1)",
                self.generations
            ));
        }
        let probability = |name: &str, p: f64| {
            if p.is_finite() && (0.0..=1.0).contains(&p) {
                Ok(())
            } else {
                fail(format!("{name}: {p} is not a probability in [0, 1]"))
            }
        };
        probability("crossover_probability", self.crossover_probability)?;
        if let Some(p) = self.mutation_probability {
            probability("mutation_probability", p)?;
        }
        for (name, eta) in [
            ("crossover_eta", self.crossover_eta),
            ("mutation_eta", self.mutation_eta),
        ] {
            if !(eta.is_finite() && eta >= 0.0) {
                return fail(format!("{name}: {eta} is not a distribution index ≥ 0"));
            }
        }
        Ok(())
    }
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
            reestimate_parents: false,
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

/// The running algorithm: population, generation count and random stream.
pub struct Nsga2 {
    settings: Settings,
    bounds: Vec<(f64, f64)>,
    rng: Rng,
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
    pub fn new(problem: &dyn Problem, settings: Settings, seed: u64) -> Result<Nsga2, Error> {
        settings.check()?;
        let bounds = problem.bounds().to_vec();
        if let Some((i, b)) = bounds
            .iter()
            .enumerate()
            .find(|(_, b)| b.0.partial_cmp(&b.1) != Some(std::cmp::Ordering::Less))
        {
            return Err(Error::Settings(format!(
                "variable {i}: lower bound {} is not below the upper bound {}",
                b.0, b.1
            )));
        }
        let mut rng = Rng::seed_from_u64(seed);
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

    fn sbx(&self) -> Sbx {
        Sbx {
            probability: self.settings.crossover_probability,
            eta: self.settings.crossover_eta,
        }
    }

    fn mutation(&self) -> PolynomialMutation {
        PolynomialMutation {
            probability: self.settings.mutation_probability,
            eta: self.settings.mutation_eta,
        }
    }

    /// One generation: offspring by tournament, SBX and mutation; survival of the best N of 2N.
    /// On an evaluation error the population is left as it was.
    pub fn step(&mut self, problem: &dyn Problem) -> Result<(), Error> {
        let n = self.population.len();
        let mut children = Vec::with_capacity(n);
        let (sbx, mutation) = (self.sbx(), self.mutation());
        for _ in 0..2 {
            let order = permutation(n, &mut self.rng);
            for q in order.chunks_exact(4) {
                let a = tournament(&self.population, q[0], q[1], &mut self.rng);
                let b = tournament(&self.population, q[2], q[3], &mut self.rng);
                let (pa, pb) = (&self.population[a].x, &self.population[b].x);
                let (mut c1, mut c2) = sbx.cross(pa, pb, &self.bounds, &mut self.rng);
                mutation.mutate(&mut c1, &self.bounds, &mut self.rng);
                mutation.mutate(&mut c2, &self.bounds, &mut self.rng);
                children.push(c1);
                children.push(c2);
            }
        }
        let combined = if self.settings.reestimate_parents {
            let mut designs: Vec<Vec<f64>> = self.population.iter().map(|i| i.x.clone()).collect();
            designs.extend(children);
            let combined = evaluate(problem, designs)?;
            self.population.clear();
            combined
        } else {
            let offspring = evaluate(problem, children)?;
            let mut combined = std::mem::take(&mut self.population);
            combined.extend(offspring);
            combined
        };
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

    /// Run to the configured number of generations, calling the `observers` in order after each one
    /// (the initial population included, unless `skip_first`: a resumed run has reported it
    /// already). An observer answering [`Control::Stop`] stops the run after that generation (the
    /// later observers still see it); an observer's error, or an evaluation error, stops it at once.
    pub fn run(
        &mut self,
        problem: &dyn Problem,
        skip_first: bool,
        observers: &mut [&mut dyn Observer],
    ) -> Result<(), Error> {
        if !skip_first && self.notify(observers)? == Control::Stop {
            return Ok(());
        }
        while self.generation < self.settings.generations {
            self.step(problem)?;
            if self.notify(observers)? == Control::Stop {
                return Ok(());
            }
        }
        Ok(())
    }

    fn notify(&self, observers: &mut [&mut dyn Observer]) -> Result<Control, Error> {
        let mut control = Control::Continue;
        for observer in observers.iter_mut() {
            if observer.observe(self)? == Control::Stop {
                control = Control::Stop;
            }
        }
        Ok(control)
    }

    /// Everything needed to continue this run exactly: the population, the generation and the
    /// random stream's state.
    pub fn checkpoint(&self) -> AlgorithmState {
        AlgorithmState {
            generation: self.generation,
            rng: self.rng.clone(),
            population: self.population.iter().map(SavedIndividual::from).collect(),
        }
    }

    /// Continue from `checkpoint` (made with the same problem and settings).
    pub fn resume(problem: &dyn Problem, settings: Settings, checkpoint: AlgorithmState) -> Nsga2 {
        Nsga2 {
            settings,
            bounds: problem.bounds().to_vec(),
            rng: checkpoint.rng,
            population: checkpoint
                .population
                .into_iter()
                .map(SavedIndividual::into_individual)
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

fn evaluate(problem: &dyn Problem, designs: Vec<Vec<f64>>) -> Result<Vec<Individual>, Error> {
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

    #[test]
    fn operators_stay_in_bounds_and_runs_repeat_bit_for_bit() {
        let problem = crate::benchmarks::Benchmark::Zdt4.problem();
        let settings = Settings {
            population: 20,
            generations: 15,
            ..Settings::default()
        };
        let run = |seed| {
            let mut a = Nsga2::new(&problem, settings, seed).unwrap_or_else(|e| panic!("{e}"));
            a.run(&problem, false, &mut []).unwrap();
            a.population
                .iter()
                .flat_map(|i| i.x.clone())
                .map(f64::to_bits)
                .collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
        let mut a = Nsga2::new(&problem, settings, 1).unwrap_or_else(|e| panic!("{e}"));
        let mut in_bounds = |alg: &Nsga2| {
            for ind in &alg.population {
                for (v, (lo, hi)) in ind.x.iter().zip(problem.bounds()) {
                    assert!(v >= lo && v <= hi);
                }
            }
            Ok(Control::Continue)
        };
        a.run(&problem, false, &mut [&mut in_bounds]).unwrap();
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

    /// A problem whose evaluation is its first variable plus a fresh draw of noise per call, that
    /// records every batch it is asked for.
    struct Noisy {
        bounds: Vec<(f64, f64)>,
        calls: std::sync::Mutex<Vec<Vec<Vec<f64>>>>,
    }

    impl Problem for Noisy {
        fn name(&self) -> &str {
            "noisy"
        }
        fn bounds(&self) -> &[(f64, f64)] {
            &self.bounds
        }
        fn objectives(&self) -> usize {
            2
        }
        fn evaluate(&self, designs: &[Vec<f64>]) -> Result<Vec<Evaluation>, Error> {
            let mut calls = self
                .calls
                .lock()
                .map_err(|_| Error::Settings("poisoned".into()))?;
            let call = calls.len() as f64;
            calls.push(designs.to_vec());
            Ok(designs
                .iter()
                .enumerate()
                .map(|(i, x)| {
                    let noise = 0.1 * ((call * 7.3 + i as f64 * 1.7).sin());
                    Evaluation::feasible(vec![x[0] + noise, 1.0 - x[0] + x[1]])
                })
                .collect())
        }
    }

    #[test]
    fn re_estimation_evaluates_the_parents_again_with_the_offspring() {
        let settings = Settings {
            population: 8,
            generations: 4,
            reestimate_parents: true,
            ..Settings::default()
        };
        let problem = Noisy {
            bounds: vec![(0.0, 1.0); 2],
            calls: std::sync::Mutex::new(Vec::new()),
        };
        let mut a = Nsga2::new(&problem, settings, 5).unwrap_or_else(|e| panic!("{e}"));
        let mut parents = Vec::new();
        let mut record = |alg: &Nsga2| {
            parents.push(
                alg.population
                    .iter()
                    .map(|i| i.x.clone())
                    .collect::<Vec<_>>(),
            );
            Ok(Control::Continue)
        };
        a.run(&problem, false, &mut [&mut record])
            .unwrap_or_else(|e| panic!("{e}"));
        let calls = problem.calls.lock().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(calls.len(), 4, "one batch a generation");
        assert_eq!(calls[0].len(), 8);
        for g in 1..4 {
            // Each later batch: the surviving parents first, then their 8 offspring.
            assert_eq!(calls[g].len(), 16, "generation {g}");
            assert_eq!(
                calls[g][..8],
                parents[g - 1][..],
                "generation {g}'s parents"
            );
        }
        // Every survivor's estimate is from the latest batch: none is stale.
        let last = &calls[3];
        for ind in &a.population {
            let fresh = last.iter().enumerate().any(|(i, x)| {
                let noise = 0.1 * ((3.0f64 * 7.3 + i as f64 * 1.7).sin());
                *x == ind.x && (ind.eval.objectives[0] - (x[0] + noise)).abs() < 1e-15
            });
            assert!(fresh, "{:?} keeps an estimate from an earlier batch", ind.x);
        }
    }
}
