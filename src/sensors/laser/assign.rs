//! Optimal assignment (Hungarian algorithm, Kuhn–Munkres with potentials, O(n²m)) with a
//! gate: pairs whose cost exceeds the gate are never matched. Used for scan-to-scan foot
//! association and by the tracking evaluation.

/// Cost given to pairs outside the gate; large enough that the solver first maximises the
/// number of gated pairs, then minimises their total cost.
const OUTSIDE: f64 = 1e9;

/// For a `rows × cols` cost matrix (row-major), the column matched to each row, or `None`.
/// Pairs with a cost above `gate` (or not finite) are not matched.
pub fn assign(cost: &[f64], rows: usize, cols: usize, gate: f64) -> Vec<Option<usize>> {
    assert_eq!(cost.len(), rows * cols, "cost matrix is rows x cols");
    if rows == 0 || cols == 0 {
        return vec![None; rows];
    }
    let clip = |c: f64| {
        if c.is_finite() && c <= gate {
            c
        } else {
            OUTSIDE
        }
    };
    let transposed = rows > cols;
    let (n, m) = if transposed {
        (cols, rows)
    } else {
        (rows, cols)
    };
    let at = |i: usize, j: usize| {
        if transposed {
            clip(cost[j * cols + i])
        } else {
            clip(cost[i * cols + j])
        }
    };
    let by_row = hungarian(n, m, at);
    let mut out = vec![None; rows];
    for (i, j) in by_row.into_iter().enumerate() {
        if let Some(j) = j {
            let (r, c) = if transposed { (j, i) } else { (i, j) };
            if clip(cost[r * cols + c]) < OUTSIDE {
                out[r] = Some(c);
            }
        }
    }
    out
}

/// Minimum-cost matching of every row (n ≤ m) to a distinct column.
fn hungarian(n: usize, m: usize, a: impl Fn(usize, usize) -> f64) -> Vec<Option<usize>> {
    let inf = f64::INFINITY;
    let mut u = vec![0.0; n + 1];
    let mut v = vec![0.0; m + 1];
    let mut p = vec![0usize; m + 1];
    let mut way = vec![0usize; m + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![inf; m + 1];
        let mut used = vec![false; m + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = inf;
            let mut j1 = 0;
            for j in 1..=m {
                if !used[j] {
                    let cur = a(i0 - 1, j - 1) - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=m {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut out = vec![None; n];
    for j in 1..=m {
        if p[j] != 0 {
            out[p[j] - 1] = Some(j - 1);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_optimum_that_greedy_misses() {
        // Greedy takes (0,0)=1 then (1,1)=10: total 11; optimum (0,1)+(1,0) = 2+3 = 5.
        let c = [1.0, 2.0, 3.0, 10.0];
        assert_eq!(assign(&c, 2, 2, 100.0), vec![Some(1), Some(0)]);
    }

    #[test]
    fn respects_the_gate_and_rectangular_shapes() {
        let c = [1.0, 50.0, 50.0, 50.0, 2.0, 50.0];
        assert_eq!(assign(&c, 2, 3, 10.0), vec![Some(0), Some(1)]);
        // 3 rows, 2 columns (transposed internally).
        let c = [5.0, 1.0, 1.0, 5.0, 0.5, 0.5];
        let a = assign(&c, 3, 2, 10.0);
        assert_eq!(a.iter().flatten().count(), 2);
        let total: f64 = a
            .iter()
            .enumerate()
            .filter_map(|(r, c2)| c2.map(|c2| c[r * 2 + c2]))
            .sum();
        assert!((total - 1.5).abs() < 1e-12, "{a:?}");
        assert_eq!(assign(&[f64::NAN, 20.0], 1, 2, 10.0), vec![None]);
        assert!(assign(&[], 0, 4, 1.0).is_empty());
    }
}
