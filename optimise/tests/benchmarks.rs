//! NSGA-II through the library API against the benchmarks' known fronts.

use optimise::benchmarks::{Benchmark, solve};
use optimise::nsga2::Settings;

/// Median hypervolume over 11 seeds, N = 100, 250 generations, at least the levels a correct
/// implementation reaches (pymoo 0.6.2 measured the same levels; see docs/optimiser.md).
#[test]
fn benchmark_hypervolumes_reach_the_reference_levels() {
    let levels = [
        (Benchmark::Zdt1, 0.8690),
        (Benchmark::Zdt2, 0.5355),
        (Benchmark::Zdt3, 1.3270),
        (Benchmark::Zdt4, 0.860),
        (Benchmark::Zdt6, 0.493),
        (Benchmark::Dtlz2, 0.69),
    ];
    let settings = Settings::default();
    let results: Vec<(Benchmark, f64, f64)> = std::thread::scope(|s| {
        let handles: Vec<_> = levels
            .iter()
            .map(|&(b, level)| {
                s.spawn(move || {
                    let mut hv: Vec<f64> = (1..=11)
                        .map(|seed| {
                            solve(&b.problem(), settings, seed)
                                .map(|o| o.hypervolume.last().copied().unwrap_or(0.0))
                                .unwrap_or(0.0)
                        })
                        .collect();
                    hv.sort_by(f64::total_cmp);
                    (b, hv[5], level)
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or((Benchmark::Zdt1, 0.0, 1.0)))
            .collect()
    });
    for (b, median, level) in results {
        assert!(
            median >= level,
            "{}: median hypervolume {median:.4} below {level}",
            b.name()
        );
        assert!(
            median <= b.true_hypervolume() + 1e-9,
            "{}: above the true front",
            b.name()
        );
    }
}
