//! SVM tests on problems whose solutions are known by hand or were recorded from
//! scikit-learn 1.9.1 (`SVC`, libsvm inside) on the same data.

use super::*;

fn names(k: usize) -> Vec<String> {
    (0..k).map(|c| format!("c{c}")).collect()
}

#[test]
fn linear_hard_margin_by_hand() {
    // Class 0: (2,0), (3,1); class 1: (0,0), (-1,1). The widest margin is the line x = 1:
    // w = (1, 0), support vectors (2,0) and (0,0) with alpha = 1/2 (w = 0.5 (2,0) - 0.5 (0,0)),
    // rho = 1, so f(x) = x_0 - 1.
    let x = [2.0, 0.0, 3.0, 1.0, 0.0, 0.0, -1.0, 1.0];
    let y = [0, 0, 1, 1];
    let p = SvmParams {
        c: 10.0,
        kernel: Kernel::Linear,
        ..Default::default()
    };
    let m = train(&x, 2, &y, 2, &names(2), &p).unwrap();
    assert_eq!(m.n_support(), 2);
    let pm = &m.pairs[0];
    assert!((pm.rho - 1.0).abs() < 1e-5, "{}", pm.rho);
    let mut coef = pm.coef.clone();
    coef.sort_by_key(|c| c.0);
    // Support vectors in row order: (2,0) then (0,0).
    assert!(
        (coef[0].1 - 0.5).abs() < 1e-5 && (coef[1].1 + 0.5).abs() < 1e-5,
        "{coef:?}"
    );
    assert!((m.decision_values(&[1.0, 5.0])[0]).abs() < 1e-5);
    assert!((m.decision_values(&[2.5, -3.0])[0] - 1.5).abs() < 1e-5);
    assert_eq!(m.predict(&[4.0, 0.0, -2.0, 0.0], 2), vec![0, 1]);
}

#[test]
fn rbf_xor_by_symmetry() {
    // XOR on (+-1, +-1): all four points are support vectors with one alpha and rho = 0;
    // f(x1) = alpha (1 + e^{-8g} - 2 e^{-4g}). Hard margin (C = 10): f = 1, alpha = 1.337533
    // for g = 0.5; with C = 1 alpha sits at the bound and f(x1) = 0.747645.
    let x = [1.0, 1.0, -1.0, -1.0, 1.0, -1.0, -1.0, 1.0];
    let y = [0, 0, 1, 1];
    for (c, alpha, f) in [(10.0, 1.337_533, 1.0), (1.0, 1.0, 0.747_645)] {
        let p = SvmParams {
            c,
            gamma: Gamma::Value(0.5),
            ..Default::default()
        };
        let m = train(&x, 2, &y, 2, &names(2), &p).unwrap();
        assert_eq!(m.n_support(), 4);
        for &(_, a) in &m.pairs[0].coef {
            assert!((a.abs() as f64 - alpha).abs() < 2e-3, "C={c}: {a}");
        }
        assert!(m.pairs[0].rho.abs() < 1e-4);
        assert!((m.decision_values(&[1.0, 1.0])[0] - f).abs() < 2e-3);
    }
}

#[test]
fn matches_recorded_scikit_learn() {
    // X_i = (2 sin 1.3i, 2 cos 0.7i), y = [x0 x1 > 0], i = 0..40; SVC(C=1, gamma=0.5):
    // n_support_ = [8, 10], intercept_ = 0.02674096 (= rho), sum |dual_coef_| = 13.7426017,
    // decision_function at (0.5,0.5), (-1,0.3), (1.5,-1.5) = 1.04314564, -0.05183005,
    // -1.37318789 (scikit-learn's sign: positive is class 1, ours is class 0).
    let mut x = Vec::new();
    let mut y = Vec::new();
    for i in 0..40 {
        let (a, b) = ((i as f64 * 1.3).sin() * 2.0, (i as f64 * 0.7).cos() * 2.0);
        x.extend([a, b]);
        y.push(usize::from(a * b > 0.0));
    }
    let p = SvmParams {
        c: 1.0,
        gamma: Gamma::Value(0.5),
        ..Default::default()
    };
    let m = train(&x, 2, &y, 2, &names(2), &p).unwrap();
    let pm = &m.pairs[0];
    let n0 = pm.coef.iter().filter(|c| c.1 > 0.0).count();
    assert_eq!((n0, pm.coef.len() - n0), (8, 10));
    assert!((pm.rho - 0.026_740_96).abs() < 2e-3, "{}", pm.rho);
    let s: f64 = pm.coef.iter().map(|c| c.1.abs() as f64).sum();
    assert!((s - 13.742_601_7).abs() < 2e-2, "{s}");
    for (q, sk) in [
        ([0.5, 0.5], 1.043_145_64),
        ([-1.0, 0.3], -0.051_830_05),
        ([1.5, -1.5], -1.373_187_89),
    ] {
        let ours = m.decision_values(&q)[0];
        assert!((ours + sk).abs() < 5e-3, "{q:?}: {ours} vs {sk}");
    }
    assert_eq!(m.predict(&x, 40), y);
}

#[test]
fn shrinking_and_small_cache_give_the_same_solution() {
    // Overlapping 3-class blobs; shrinking on/off and a tiny cache must agree.
    let mut x = Vec::new();
    let mut y = Vec::new();
    for i in 0..300 {
        let c = i % 3;
        let t = i as f64 * 0.618;
        x.extend([
            c as f64 + (t * 7.1).sin(),
            (t * 3.3).cos() + 0.5 * c as f64,
            (t * 1.7).sin(),
        ]);
        y.push(c);
    }
    let base = SvmParams {
        c: 2.0,
        gamma: Gamma::Scale,
        ..Default::default()
    };
    let a = train(&x, 3, &y, 3, &names(3), &base).unwrap();
    let b = train(
        &x,
        3,
        &y,
        3,
        &names(3),
        &SvmParams {
            shrinking: false,
            cache_mb: 0.000_1,
            ..base.clone()
        },
    )
    .unwrap();
    for (pa, pb) in a.pairs.iter().zip(&b.pairs) {
        assert!((pa.rho - pb.rho).abs() < 1e-2, "{} {}", pa.rho, pb.rho);
    }
    let (pa, pb) = (a.predict(&x, 300), b.predict(&x, 300));
    let agree = pa.iter().zip(&pb).filter(|(u, v)| u == v).count();
    assert!(agree >= 297, "{agree}");
    let acc = pa.iter().zip(&y).filter(|(u, v)| u == v).count() as f64 / 300.0;
    assert!(acc > 0.6, "{acc}");
}

#[test]
fn votes_tie_to_the_lower_class() {
    // Three pairs each voting for a different class: 0 wins the tie.
    let pair = |first, second, rho| PairModel {
        first,
        second,
        coef: vec![],
        rho,
        iterations: 0,
    };
    let m = SvmModel {
        n_classes: 3,
        kernel: KernelFn::Linear,
        sv: Rows::new(vec![], 1),
        pairs: vec![pair(0, 1, 1.0), pair(0, 2, 1.0), pair(1, 2, -1.0)],
    };
    // s = -rho: (0,1) votes 1, (0,2) votes 2, (1,2) votes 1 -> class 1.
    assert_eq!(m.predict(&[0.0], 1), vec![1]);
    let m = SvmModel {
        pairs: vec![pair(0, 1, -1.0), pair(0, 2, 1.0), pair(1, 2, -1.0)],
        ..m
    };
    // (0,1) votes 0, (0,2) votes 2, (1,2) votes 1: a three-way tie -> class 0.
    assert_eq!(m.predict(&[0.0], 1), vec![0]);
}

#[test]
fn class_weights_and_bad_params() {
    let x = [0.0, 0.1, 0.2, 1.0, 1.1];
    let y = [0, 0, 0, 1, 1];
    let p = SvmParams {
        c: -1.0,
        ..Default::default()
    };
    let e = train(&x, 1, &y, 2, &names(2), &p).unwrap_err().to_string();
    assert!(e.contains("svm.c") && e.contains("-1"), "{e}");
    let mut p = SvmParams::default();
    p.class_weights.insert("nope".into(), 2.0);
    let e = train(&x, 1, &y, 2, &names(2), &p).unwrap_err().to_string();
    assert!(e.contains("nope"), "{e}");
    let p = SvmParams {
        class_weight: "balanced".into(),
        ..Default::default()
    };
    assert!(train(&x, 1, &y, 2, &names(2), &p).is_ok());
    assert!("0.25".parse::<Gamma>().unwrap() == Gamma::Value(0.25));
    assert!("wide".parse::<Gamma>().is_err());
}

/// Overlapping 3-class blobs in `d` of four columns (the first `d`), as the curve's nested
/// feature sets.
fn nested_blobs(n: usize, d: usize) -> (Vec<f64>, Vec<usize>) {
    let mut x = Vec::new();
    let mut y = Vec::new();
    for i in 0..n {
        let c = i % 3;
        let t = i as f64 * 0.618;
        let row = [
            c as f64 + 1.3 * (t * 7.1).sin(),
            (t * 3.3).cos() + 0.6 * c as f64,
            (t * 1.7).sin() - 0.3 * c as f64,
            (t * 5.9).cos(),
        ];
        x.extend(&row[..d]);
        y.push(c);
    }
    (x, y)
}

#[test]
fn warm_start_from_fewer_features_reaches_the_same_solution() {
    let p = SvmParams {
        c: 2.0,
        ..Default::default()
    };
    let n = 600;
    let (x2, y) = nested_blobs(n, 2);
    let (x3, _) = nested_blobs(n, 3);
    let (_, w2) = train_from(&x2, 2, &y, 3, &names(3), &p, None).unwrap();
    let cold = train(&x3, 3, &y, 3, &names(3), &p).unwrap();
    let (warm, w3) = train_from(&x3, 3, &y, 3, &names(3), &p, Some(&w2)).unwrap();
    let iters = |m: &SvmModel| m.pairs.iter().map(|q| q.iterations).sum::<u64>();
    assert!(
        iters(&warm) < iters(&cold),
        "{} {}",
        iters(&warm),
        iters(&cold)
    );
    // The same optimum to the solver's tolerance: decision values within 0.01 over a grid,
    // the same support vectors but a handful, the same classes but a handful.
    let mut grid = Vec::new();
    for a in -10..=10 {
        for b in -10..=10 {
            grid.extend([a as f64 * 0.3, b as f64 * 0.3, (a - b) as f64 * 0.1]);
        }
    }
    for row in grid.chunks(3) {
        for (u, v) in cold
            .decision_values(row)
            .iter()
            .zip(warm.decision_values(row))
        {
            assert!((u - v).abs() < 1e-2, "{row:?}: {u} {v}");
        }
    }
    assert!(cold.n_support().abs_diff(warm.n_support()) <= 3);
    let (pc, pw) = (cold.predict(&grid, 441), warm.predict(&grid, 441));
    assert!(pc.iter().zip(&pw).filter(|(a, b)| a != b).count() <= 2);
    // From its own optimum the solver has next to nothing left to do.
    let (again, _) = train_from(&x3, 3, &y, 3, &names(3), &p, Some(&w3)).unwrap();
    assert!(
        iters(&again) * 20 < iters(&cold),
        "{} {}",
        iters(&again),
        iters(&cold)
    );
    assert_eq!(again.predict(&grid, 441), pw);
    // Another problem's solution is refused.
    let (x_small, y_small) = nested_blobs(300, 2);
    let e = train_from(&x_small, 2, &y_small, 3, &names(3), &p, Some(&w2)).unwrap_err();
    assert!(e.to_string().contains("same rows"), "{e}");
}

#[test]
fn identical_rows_merged_or_not_give_one_decision_function() {
    // Three classes on a 5 x 4 grid of values, each cell repeated 10 to 40 times with
    // mixed labels: every pair has many identical rows, some with both labels.
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for cell in 0..20usize {
        let (a, b) = ((cell % 5) as f64 - 2.0, (cell / 5) as f64 - 1.5);
        for r in 0..10 + (cell * 7) % 31 {
            x.extend([a, b]);
            y.push(match (cell + r % 3 + r % 5 / 4) % 5 {
                0 | 1 => 0,
                2 | 3 => 1,
                _ => 2,
            });
        }
    }
    let fit = |merge_identical: bool| {
        let p = SvmParams {
            tol: 1e-6,
            merge_identical,
            ..Default::default()
        };
        train(&x, 2, &y, 3, &names(3), &p).unwrap()
    };
    let (rows, merged) = (fit(false), fit(true));
    let grid: Vec<[f64; 2]> = (0..81)
        .map(|i| [(i % 9) as f64 * 0.6 - 2.4, (i / 9) as f64 * 0.5 - 2.0])
        .collect();
    for q in &grid {
        let (a, b) = (rows.decision_values(q), merged.decision_values(q));
        for (u, v) in a.iter().zip(&b) {
            assert!((u - v).abs() < 1e-3, "at {q:?}: {a:?} against {b:?}");
        }
    }
    // at most one support vector per group away from a bound, as SMO on the rows leaves them
    assert!(merged.n_support() <= rows.n_support() + 20);
}
