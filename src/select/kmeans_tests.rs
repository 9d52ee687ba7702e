//! k-means against analytic answers and against a plain Lloyd loop on the same seeds.

use super::*;
use rand::{Rng, SeedableRng};

fn blobs() -> (Vec<f64>, Vec<f64>) {
    // Four blobs at (±10, ±10), each the centre's four neighbours at distance 1 plus the
    // same pattern at distance 2: mean exactly at the corner, inertia 4·(4·1 + 4·4) = 80.
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for &(cx, cy) in &[(10.0, 10.0), (-10.0, 10.0), (10.0, -10.0), (-10.0, -10.0)] {
        for r in [1.0, 2.0] {
            for &(dx, dy) in &[(r, 0.0), (-r, 0.0), (0.0, r), (0.0, -r)] {
                xs.push(cx + dx);
                ys.push(cy + dy);
            }
        }
    }
    (xs, ys)
}

#[test]
fn well_separated_blobs_give_the_analytic_inertia() {
    let (x, y) = blobs();
    let p = Points::from_columns(&[&x[..], &y[..]], &["x", "y"]).unwrap();
    for seed in 0..5 {
        let r = kmeans(
            &p,
            4,
            &KMeansParams {
                seed,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(
            (r.inertia - 80.0).abs() < 1e-9,
            "seed {seed}: {}",
            r.inertia
        );
        let mut c: Vec<(i64, i64)> = r
            .centers
            .chunks(2)
            .map(|c| (c[0].round() as i64, c[1].round() as i64))
            .collect();
        c.sort();
        assert_eq!(c, vec![(-10, -10), (-10, 10), (10, -10), (10, 10)]);
        assert!(r.strict_convergence);
    }
    // One cluster: the grand mean (0, 0); inertia = Σ‖x‖².
    let r = kmeans(&p, 1, &KMeansParams::default()).unwrap();
    let want: f64 = x.iter().zip(&y).map(|(a, b)| a * a + b * b).sum();
    assert!((r.inertia - want).abs() < 1e-9 * want);
}

/// Plain Lloyd from the same seeds, with scikit-learn's stopping rule.
fn plain_lloyd(p: &Points, k: usize, params: &KMeansParams) -> (Vec<u32>, f64, usize) {
    let trials = 2 + (k as f64).ln() as usize;
    let seeds = super::super::kmeans_seed::kmeans_plus_plus(p, k, trials, params.seed);
    let d = p.d;
    let mut c: Vec<Vec<f64>> = seeds.iter().map(|&s| p.row(s).to_vec()).collect();
    let tol = params.tol * p.mean_variance();
    let near = |c: &Vec<Vec<f64>>, i: usize| -> u32 {
        let x = p.row(i);
        let mut best = (f64::INFINITY, 0u32);
        for (j, cj) in c.iter().enumerate() {
            let dd: f64 = x.iter().zip(cj).map(|(a, b)| (a - b) * (a - b)).sum();
            if dd < best.0 {
                best = (dd, j as u32);
            }
        }
        best.1
    };
    let mut labels_old = vec![u32::MAX; p.n];
    let mut labels = vec![0u32; p.n];
    let mut iters = 0;
    let mut strict = false;
    for it in 0..params.max_iter {
        iters = it + 1;
        for (i, l) in labels.iter_mut().enumerate() {
            *l = near(&c, i);
        }
        let mut sums = vec![vec![0.0; d]; k];
        let mut counts = vec![0usize; k];
        for (i, &l) in labels.iter().enumerate() {
            counts[l as usize] += 1;
            for (s, &v) in sums[l as usize].iter_mut().zip(p.row(i)) {
                *s += v;
            }
        }
        assert!(
            counts.iter().all(|&n| n > 0),
            "test data must not empty a cluster"
        );
        let mut shift = 0.0;
        for j in 0..k {
            for q in 0..d {
                let v = sums[j][q] / counts[j] as f64;
                shift += (v - c[j][q]).powi(2);
                c[j][q] = v;
            }
        }
        if labels == labels_old {
            strict = true;
            break;
        }
        if shift <= tol {
            break;
        }
        labels_old.clone_from(&labels);
    }
    if !strict {
        for (i, l) in labels.iter_mut().enumerate() {
            *l = near(&c, i);
        }
    }
    let inertia = (0..p.n)
        .map(|i| {
            p.row(i)
                .iter()
                .zip(&c[labels[i] as usize])
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
        })
        .sum();
    (labels, inertia, iters)
}

#[test]
fn bounded_iterations_match_plain_lloyd() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let n = 3000;
    let cols: Vec<Vec<f64>> = (0..3)
        .map(|_| {
            (0..n)
                .map(|i| ((i % 7) as f64) * 3.0 + rng.gen_range(-2.0..2.0))
                .collect()
        })
        .collect();
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    let p = Points::from_columns(&refs, &["a", "b", "c"]).unwrap();
    for &k in &[3usize, 17, 60] {
        let params = KMeansParams {
            seed: k as u64,
            ..Default::default()
        };
        let r = kmeans(&p, k, &params).unwrap();
        let (labels, inertia, iters) = plain_lloyd(&p, k, &params);
        assert_eq!(r.iterations, iters, "k={k}");
        assert_eq!(r.labels, labels, "k={k}");
        assert!(
            (r.inertia - inertia).abs() <= 1e-9 * inertia,
            "k={k}: {} vs {inertia}",
            r.inertia
        );
    }
}

#[test]
fn empty_cluster_takes_the_farthest_point() {
    // Points 0, 1, 2, 10 all labelled 0 around a centre at 1; centre 1 (at 100) is empty.
    // Distances to the own centre: 1, 0, 1, 81 → point 10 becomes centre 1 and leaves
    // cluster 0, whose mean is then (0 + 1 + 2) / 3 = 1.
    let x = [0.0, 1.0, 2.0, 10.0];
    let p = Points::from_columns(&[&x[..]], &["x"]).unwrap();
    let mut old = Centers::new(2, p.stride);
    old.set(0, &[1.0, 0.0, 0.0, 0.0]);
    old.set(1, &[100.0, 0.0, 0.0, 0.0]);
    let (new, shift) = update_centers(&p, &old, &[0, 0, 0, 0]);
    assert_eq!(new.row(0)[0], 1.0);
    assert_eq!(new.row(1)[0], 10.0);
    assert_eq!(shift, vec![0.0, 90.0]);
    // End to end, a clustering where k equals the number of distinct points has inertia 0.
    let y = [0.0, 0.0, 0.0, 5.0, 9.0];
    let q = Points::from_columns(&[&y[..]], &["y"]).unwrap();
    let r = kmeans(&q, 3, &KMeansParams::default()).unwrap();
    assert_eq!(r.inertia, 0.0);
}

#[test]
fn bad_input_is_an_error() {
    let x = [1.0, 1.0, 2.0, 2.0];
    let p = Points::from_columns(&[&x[..]], &["x"]).unwrap();
    assert_eq!(p.distinct(), 2);
    let e = kmeans(&p, 3, &KMeansParams::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("k = 3") && e.contains("distinct points (2)"),
        "{e}"
    );
    assert!(kmeans(&p, 0, &KMeansParams::default()).is_err());
    let nan = [1.0, f64::NAN];
    let e = Points::from_columns(&[&nan[..]], &["face_x"])
        .unwrap_err()
        .to_string();
    assert!(e.contains("face_x") && e.contains("row 1"), "{e}");
    let bad = KMeansParams {
        tol: -1.0,
        ..Default::default()
    };
    assert!(kmeans(&p, 1, &bad).unwrap_err().to_string().contains("tol"));
}
