use super::*;

#[test]
fn exp_matches_std() {
    let mut worst = 0f32;
    for i in 0..20_000 {
        let x = -(i as f32) * 0.004;
        let rel = (exp_neg(x) - x.exp()).abs() / x.exp();
        worst = worst.max(rel);
    }
    assert!(worst < 3e-7, "{worst}");
    assert!(exp_neg(-1000.0) < 1e-37);
}

/// A row's dot product in the order of the AVX2 code: eight lanes of fused
/// multiply-adds over whole chunks, their sum `((v0+v4)+(v2+v6)) + ((v1+v5)+(v3+v7))`,
/// then the remaining features one by one.
fn dot_in_lane_order(q: &[f32], r: &[f32]) -> f32 {
    let chunks = q.len() / 8;
    let mut v = [0f32; 8];
    for c in 0..chunks {
        for l in 0..8 {
            v[l] = q[c * 8 + l].mul_add(r[c * 8 + l], v[l]);
        }
    }
    let mut s = ((v[0] + v[4]) + (v[2] + v[6])) + ((v[1] + v[5]) + (v[3] + v[7]));
    for t in chunks * 8..q.len() {
        s += q[t] * r[t];
    }
    s
}

#[test]
fn wide_columns_sum_in_the_lane_order() {
    // Every block size of the AVX2 code (8, 4 and 1 rows) against the order it promises,
    // bit for bit: what makes a fit reproducible from one version to the next.
    #[cfg(target_arch = "x86_64")]
    if !(std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")) {
        return;
    }
    for d in [8, 13, 32, 37] {
        let n = 29;
        let x: Vec<f32> = (0..n * d)
            .map(|i| ((i * 7919 % 1013) as f32 - 506.0) / 97.0)
            .collect();
        let rows = Rows::new(x, d);
        let mut out = vec![0f32; n];
        rows.column(KernelFn::Linear, 3, 0, &mut out);
        for t in 0..n {
            let want = dot_in_lane_order(rows.row(3), rows.row(t));
            assert_eq!(out[t].to_bits(), want.to_bits(), "d {d}, row {t}");
        }
    }
}

/// Column `i` of `rows` from `start`, as [`Rows::column`] gives it (through whichever copy
/// the rows keep), against [`kernel_row`] on the row-major rows: bit for bit, and not all 0.
fn assert_column_is_row_major(rows: &Rows, k: KernelFn, i: usize, start: usize) {
    let (n, d) = (rows.len(), rows.d);
    let mut column = vec![0f32; n - start];
    rows.column(k, i, start, &mut column);
    let mut row_major = vec![0f32; n - start];
    kernel_row(
        k,
        rows.row(i),
        rows.norms[i],
        &rows.x[start * d..],
        &rows.norms[start..],
        d,
        &mut row_major,
    );
    let same = column
        .iter()
        .zip(&row_major)
        .all(|(a, b)| a.to_bits() == b.to_bits());
    assert!(same, "d {d}, row {i}, start {start}");
    assert!(column.iter().any(|&v| v != 0.0));
}

#[test]
fn tails_read_feature_major_have_the_bits_of_row_major_ones() {
    // Widths that leave 1 to 7 features past the last group of eight: columns through
    // the feature-major tail copy against kernel_row on the row-major rows, bit for
    // bit, from any start, after swaps, on more rows than one block of eight.
    for d in [9, 12, 15, 20, 23, 31] {
        let n = 203;
        let x: Vec<f32> = (0..n * d)
            .map(|i| ((i * 7919 % 1013) as f32 - 506.0) / 97.0)
            .collect();
        let mut rows = Rows::new(x, d);
        assert_eq!(
            rows.tail_by_feature.as_ref().map(Vec::len),
            Some(n * (d % 8))
        );
        rows.swap(3, 190);
        rows.swap(100, 5);
        for k in [KernelFn::Rbf { gamma: 0.05 }, KernelFn::Linear] {
            for (i, start) in [(0, 0), (190, 3), (5, 117), (7, 200)] {
                assert_column_is_row_major(&rows, k, i, start);
            }
        }
    }
    assert!(Rows::new(vec![0.0; 32], 16).tail_by_feature.is_none());
    assert!(Rows::new(vec![0.0; 28], 7).tail_by_feature.is_none());
}

#[test]
fn narrow_columns_have_the_bits_of_row_major_ones() {
    // Feature-major columns of rows narrower than 8 against kernel_row on the row-major
    // copy: bit for bit, from any start, over more than one tile, after swaps.
    for d in 1..NARROW {
        let n = 1300;
        let x: Vec<f32> = (0..n * d)
            .map(|i| ((i * 7919 % 1013) as f32 - 506.0) / 97.0)
            .collect();
        let mut rows = Rows::new(x, d);
        assert!(rows.by_feature.is_some());
        rows.swap(3, 1200);
        rows.swap(700, 5);
        for k in [KernelFn::Rbf { gamma: 0.7 }, KernelFn::Linear] {
            for (i, start) in [(0, 0), (1200, 3), (5, 517)] {
                assert_column_is_row_major(&rows, k, i, start);
            }
        }
    }
    assert!(Rows::new(vec![0.0; 16], NARROW).by_feature.is_none());
}

#[test]
fn rbf_and_linear_columns() {
    let d = 11;
    let x: Vec<f32> = (0..7 * d)
        .map(|i| ((i * 37 % 19) as f32 - 9.0) / 7.0)
        .collect();
    let rows = Rows::new(x.clone(), d);
    let g = 0.3f32;
    let mut out = vec![0f32; 6];
    rows.column(KernelFn::Rbf { gamma: g }, 2, 1, &mut out);
    for t in 0..6 {
        let (a, b) = (&x[2 * d..3 * d], &x[(t + 1) * d..(t + 2) * d]);
        let d2: f32 = a.iter().zip(b).map(|(u, v)| (u - v).powi(2)).sum();
        assert!((out[t] - (-g * d2).exp()).abs() < 1e-5, "{t}");
    }
    let mut lin = vec![0f32; 7];
    rows.column(KernelFn::Linear, 0, 0, &mut lin);
    let dot: f32 = x[..d]
        .iter()
        .zip(&x[3 * d..4 * d])
        .map(|(u, v)| u * v)
        .sum();
    assert!((lin[3] - dot).abs() < 1e-5);
    let mut s = rows.clone();
    s.swap(1, 5);
    assert_eq!(s.row(1), rows.row(5));
    assert_eq!(s.norms[5], rows.norms[1]);
}
