//! Exact hypervolume of a set of points (minimisation) against a reference point: a sort-and-sweep in
//! 2-D, slicing along the last objective down to the 2-D sweep in 3-D and beyond (the HSO recursion:
//! exact, O(n^(d−1) log n), fine for NSGA-II fronts of a few hundred points in 3-D). Points that do not
//! strictly dominate the reference point contribute nothing; dominated and duplicate points are
//! harmless (docs/optimiser.md).

/// Hypervolume dominated by `points` and bounded by `reference`.
pub fn hypervolume(points: &[Vec<f64>], reference: &[f64]) -> f64 {
    let inside: Vec<Vec<f64>> = points
        .iter()
        .filter(|p| p.len() == reference.len() && p.iter().zip(reference).all(|(a, r)| a < r))
        .cloned()
        .collect();
    slice(inside, reference)
}

fn slice(mut points: Vec<Vec<f64>>, reference: &[f64]) -> f64 {
    let d = reference.len();
    if points.is_empty() {
        return 0.0;
    }
    match d {
        1 => reference[0] - points.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min),
        2 => sweep_2d(&mut points, reference),
        _ => {
            // Slabs between consecutive values of the last objective: each slab's cross-section is
            // the (d−1)-volume of the points at or below it.
            points.sort_by(|a, b| a[d - 1].total_cmp(&b[d - 1]));
            let mut volume = 0.0;
            for i in 0..points.len() {
                let top = if i + 1 < points.len() {
                    points[i + 1][d - 1]
                } else {
                    reference[d - 1]
                };
                let depth = top - points[i][d - 1];
                if depth > 0.0 {
                    let below: Vec<Vec<f64>> =
                        points[..=i].iter().map(|p| p[..d - 1].to_vec()).collect();
                    volume += depth * slice(below, &reference[..d - 1]);
                }
            }
            volume
        }
    }
}

fn sweep_2d(points: &mut [Vec<f64>], reference: &[f64]) -> f64 {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut area = 0.0;
    let mut lowest = reference[1];
    for (i, p) in points.iter().enumerate() {
        if p[1] < lowest {
            lowest = p[1];
        }
        let next = points.get(i + 1).map_or(reference[0], |q| q[0]);
        area += (next - p[0]) * (reference[1] - lowest);
    }
    area
}

#[cfg(test)]
mod tests {
    use super::hypervolume;
    use rand::{RngExt, SeedableRng};

    /// Inclusion–exclusion over every subset: exact and independent of the slicing (tiny sets only).
    fn brute_force(points: &[Vec<f64>], reference: &[f64]) -> f64 {
        let inside: Vec<&Vec<f64>> = points
            .iter()
            .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
            .collect();
        let n = inside.len();
        let mut total = 0.0;
        for mask in 1u32..(1 << n) {
            let chosen: Vec<&Vec<f64>> = (0..n)
                .filter(|i| mask & (1 << i) != 0)
                .map(|i| inside[i])
                .collect();
            let corner: Vec<f64> = (0..reference.len())
                .map(|j| {
                    chosen
                        .iter()
                        .map(|p| p[j])
                        .fold(f64::NEG_INFINITY, f64::max)
                })
                .collect();
            let volume: f64 = corner.iter().zip(reference).map(|(c, r)| r - c).product();
            total += if chosen.len() % 2 == 1 {
                volume
            } else {
                -volume
            };
        }
        total
    }

    #[test]
    fn golden_cases() {
        // moocore's example (maximisation, reference 0) mirrored to minimisation: 39 and 37.
        let pts = |v: &[[f64; 2]]| v.iter().map(|p| vec![-p[0], -p[1]]).collect::<Vec<_>>();
        assert_eq!(
            hypervolume(
                &pts(&[[5.0, 5.0], [4.0, 6.0], [2.0, 7.0], [7.0, 4.0]]),
                &[0.0, 0.0]
            ),
            39.0
        );
        assert_eq!(
            hypervolume(&pts(&[[5.0, 5.0], [4.0, 6.0], [7.0, 4.0]]), &[0.0, 0.0]),
            37.0
        );
        // A point outside the reference box contributes nothing (moocore: 0.36).
        assert!((hypervolume(&[vec![0.5, 0.5], vec![2.0, 0.1]], &[1.1, 1.1]) - 0.36).abs() < 1e-12);
        // The unit cube corner.
        assert_eq!(hypervolume(&[vec![0.0, 0.0, 0.0]], &[1.0, 2.0, 3.0]), 6.0);
    }

    #[test]
    fn random_sets_match_inclusion_exclusion() {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(5);
        for d in 2..=5 {
            for _ in 0..40 {
                let n = rng.random_range(1..=9);
                let pts: Vec<Vec<f64>> = (0..n)
                    .map(|_| (0..d).map(|_| rng.random::<f64>() * 1.2).collect())
                    .collect();
                let r = vec![1.1; d];
                let (a, b) = (hypervolume(&pts, &r), brute_force(&pts, &r));
                assert!((a - b).abs() < 1e-12, "d = {d}: {a} vs {b}");
            }
        }
    }
}
