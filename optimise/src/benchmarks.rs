//! Benchmark problems with known Pareto fronts (docs/optimiser.md): ZDT1–4, ZDT6 (Zitzler, Deb &
//! Thiele 2000) and DTLZ2 with three objectives (Deb et al. 2002), with the true hypervolume at the
//! reference point 1.1 per objective.

use crate::Error;
use crate::nsga2::{Nsga2, Settings};
use crate::observe::HypervolumeHistory;
use crate::problem::{Evaluation, Problem};

/// Which benchmark.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Benchmark {
    /// ZDT1, 30 variables, convex front.
    Zdt1,
    /// ZDT2, 30 variables, concave front.
    Zdt2,
    /// ZDT3, 30 variables, disconnected front.
    Zdt3,
    /// ZDT4, 10 variables, multimodal.
    Zdt4,
    /// ZDT6, 10 variables, non-uniform.
    Zdt6,
    /// DTLZ2, 12 variables, 3 objectives.
    Dtlz2,
}

/// A benchmark instance.
pub struct BenchmarkProblem {
    /// Which one.
    pub kind: Benchmark,
    bounds: Vec<(f64, f64)>,
}

impl Benchmark {
    /// All of them, for sweeps.
    pub const ALL: [Benchmark; 6] = [
        Benchmark::Zdt1,
        Benchmark::Zdt2,
        Benchmark::Zdt3,
        Benchmark::Zdt4,
        Benchmark::Zdt6,
        Benchmark::Dtlz2,
    ];

    /// Parse a `--problem` name.
    pub fn parse(name: &str) -> Option<Benchmark> {
        Benchmark::ALL
            .into_iter()
            .find(|b| b.name() == name.to_ascii_lowercase())
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Benchmark::Zdt1 => "zdt1",
            Benchmark::Zdt2 => "zdt2",
            Benchmark::Zdt3 => "zdt3",
            Benchmark::Zdt4 => "zdt4",
            Benchmark::Zdt6 => "zdt6",
            Benchmark::Dtlz2 => "dtlz2",
        }
    }

    /// Hypervolume of the true front at the reference point 1.1 per objective (closed forms in docs/optimiser.md).
    pub fn true_hypervolume(self) -> f64 {
        match self {
            Benchmark::Zdt1 | Benchmark::Zdt4 => 1.21 - 1.0 / 3.0,
            Benchmark::Zdt2 => 1.21 - 2.0 / 3.0,
            Benchmark::Zdt3 => 1.331762,
            Benchmark::Zdt6 => {
                let a: f64 = 0.280_775_319_1;
                0.1 * (1.0 - a) + (1.0 - a.powi(3)) / 3.0 + 1.1 * 0.1
            }
            Benchmark::Dtlz2 => 1.331 - std::f64::consts::PI / 6.0,
        }
    }

    /// The problem.
    pub fn problem(self) -> BenchmarkProblem {
        let n = match self {
            Benchmark::Zdt1 | Benchmark::Zdt2 | Benchmark::Zdt3 => 30,
            Benchmark::Zdt4 | Benchmark::Zdt6 => 10,
            Benchmark::Dtlz2 => 12,
        };
        let bounds = (0..n)
            .map(|i| {
                if self == Benchmark::Zdt4 && i > 0 {
                    (-5.0, 5.0)
                } else {
                    (0.0, 1.0)
                }
            })
            .collect();
        BenchmarkProblem { kind: self, bounds }
    }
}

fn objectives(kind: Benchmark, x: &[f64]) -> Vec<f64> {
    let n = x.len() as f64;
    let tail = &x[1..];
    match kind {
        Benchmark::Zdt1 | Benchmark::Zdt2 | Benchmark::Zdt3 => {
            let g = 1.0 + 9.0 * tail.iter().sum::<f64>() / (n - 1.0);
            let r = x[0] / g;
            let h = match kind {
                Benchmark::Zdt1 => 1.0 - r.sqrt(),
                Benchmark::Zdt2 => 1.0 - r * r,
                _ => 1.0 - r.sqrt() - r * (10.0 * std::f64::consts::PI * x[0]).sin(),
            };
            vec![x[0], g * h]
        }
        Benchmark::Zdt4 => {
            let g = 1.0
                + 10.0 * (n - 1.0)
                + tail
                    .iter()
                    .map(|v| v * v - 10.0 * (4.0 * std::f64::consts::PI * v).cos())
                    .sum::<f64>();
            vec![x[0], g * (1.0 - (x[0] / g).sqrt())]
        }
        Benchmark::Zdt6 => {
            let f1 = 1.0 - (-4.0 * x[0]).exp() * (6.0 * std::f64::consts::PI * x[0]).sin().powi(6);
            let g = 1.0 + 9.0 * (tail.iter().sum::<f64>() / (n - 1.0)).powf(0.25);
            vec![f1, g * (1.0 - (f1 / g).powi(2))]
        }
        Benchmark::Dtlz2 => {
            let half = std::f64::consts::FRAC_PI_2;
            let g: f64 = x[2..].iter().map(|v| (v - 0.5).powi(2)).sum();
            let (a, b) = (x[0] * half, x[1] * half);
            vec![
                (1.0 + g) * a.cos() * b.cos(),
                (1.0 + g) * a.cos() * b.sin(),
                (1.0 + g) * a.sin(),
            ]
        }
    }
}

impl Problem for BenchmarkProblem {
    fn name(&self) -> &str {
        self.kind.name()
    }

    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    fn objectives(&self) -> usize {
        if self.kind == Benchmark::Dtlz2 { 3 } else { 2 }
    }

    fn evaluate(&self, designs: &[Vec<f64>]) -> Result<Vec<Evaluation>, crate::Error> {
        Ok(designs
            .iter()
            .map(|x| Evaluation::feasible(objectives(self.kind, x)))
            .collect())
    }
}

/// The final front and the hypervolume per generation of one benchmark run.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Objective vectors of the final feasible first front.
    pub front: Vec<Vec<f64>>,
    /// Its designs.
    pub designs: Vec<Vec<f64>>,
    /// Hypervolume at the reference point 1.1 per objective after each generation.
    pub hypervolume: Vec<f64>,
}

/// Run NSGA-II on a benchmark `problem` (evaluated here, or on MPI ranks) and record the
/// hypervolume at the reference point 1.1 per objective after every generation.
pub fn solve(problem: &dyn Problem, settings: Settings, seed: u64) -> Result<Outcome, Error> {
    let mut history = HypervolumeHistory::new(Some(vec![1.1; problem.objectives()]));
    let mut algorithm = Nsga2::new(problem, settings, seed)?;
    algorithm.run(problem, false, &mut [&mut history])?;
    let front = algorithm.front();
    Ok(Outcome {
        front: front.iter().map(|i| i.eval.objectives.clone()).collect(),
        designs: front.iter().map(|i| i.x.clone()).collect(),
        hypervolume: history.history,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_on_the_true_fronts() {
        // ZDT1 with the tail at 0: g = 1, f2 = 1 − √f1.
        let mut x = vec![0.0; 30];
        x[0] = 0.25;
        assert_eq!(objectives(Benchmark::Zdt1, &x), vec![0.25, 0.5]);
        assert_eq!(objectives(Benchmark::Zdt2, &x), vec![0.25, 1.0 - 0.0625]);
        // DTLZ2 with the tail at 0.5 lies on the unit sphere.
        let mut y = vec![0.5; 12];
        y[0] = 0.3;
        y[1] = 0.8;
        let f = objectives(Benchmark::Dtlz2, &y);
        assert!((f.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12);
        assert!((Benchmark::Zdt6.true_hypervolume() - 0.507878).abs() < 1e-6);
        assert!((Benchmark::Dtlz2.true_hypervolume() - 0.807401).abs() < 1e-6);
    }
}
