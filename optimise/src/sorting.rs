//! Ranking a population (Deb et al. 2002 §III): constrained domination (§VI), the non-dominated sort
//! into fronts, and the crowding distance within a front (both ends infinite, each gap normalised by
//! the front's range, summed and divided by the number of objectives).

use crate::problem::Evaluation;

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
pub(crate) fn fast_non_dominated_sort(evals: &[&Evaluation]) -> Vec<Vec<usize>> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_xoshiro::Xoshiro256PlusPlus;

    fn e(o: &[f64], v: f64) -> Evaluation {
        Evaluation {
            objectives: o.to_vec(),
            violation: v,
            constraints: Vec::new(),
            failure: None,
            moments: Vec::new(),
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
}
