//! The F-test/correlation criteria of Ding & Peng (2005) for continuous features, in the
//! form `mrmr_selection` (`mrmr_classif`, its defaults `relevance="f"`, `redundancy="c"`,
//! `denominator="mean"`) computes them:
//!
//! * relevance: the one-way ANOVA F statistic of the feature across the classes (as
//!   scikit-learn's `f_classif`); an undefined F (a constant feature: 0/0) counts as 0;
//! * features whose F is not positive are left out entirely;
//! * redundancy: |Pearson r| with each selected feature (a constant feature's r, undefined,
//!   counts as 0); for FCQ each |r| is floored at 0.001 and the score is
//!   F / mean(floored |r|), a mean of exactly 1 (perfectly correlated with every selected
//!   feature) making the score 0; for FCD the score is F − mean |r| without a floor;
//! * the first feature is the one with the largest F; ties go to the earliest column.
//!
//! |r| within 1e−12 of 1 is taken as exactly 1, so a duplicated column is recognised as
//! perfectly correlated whatever the rounding of the sums.

use rayon::prelude::*;

use super::mrmr::Pick;

/// The floor `mrmr_selection` puts under each |r| (its `FLOOR`).
pub const CORRELATION_FLOOR: f64 = 0.001;

fn is_constant(x: &[f64]) -> bool {
    x.iter().all(|&v| v == x[0])
}

/// One-way ANOVA F statistic of `x` across the classes present in `classes`
/// (mean square between / mean square within). 0 for a constant feature or when the
/// degrees of freedom leave it undefined; +∞ when the classes differ but every class is
/// constant.
pub fn f_statistic(x: &[f64], classes: &[usize]) -> f64 {
    let n = x.len();
    if n == 0 || is_constant(x) {
        return 0.0;
    }
    let nc = classes.iter().copied().max().map_or(0, |m| m + 1);
    let mut count = vec![0usize; nc];
    let mut sum = vec![0.0f64; nc];
    for (&v, &c) in x.iter().zip(classes) {
        count[c] += 1;
        sum[c] += v;
    }
    let present = count.iter().filter(|&&c| c > 0).count();
    let mean_all = sum.iter().sum::<f64>() / n as f64;
    let mean: Vec<f64> = sum
        .iter()
        .zip(&count)
        .map(|(&s, &c)| if c > 0 { s / c as f64 } else { 0.0 })
        .collect();
    let ssb: f64 = mean
        .iter()
        .zip(&count)
        .map(|(&m, &c)| c as f64 * (m - mean_all) * (m - mean_all))
        .sum();
    let ssw: f64 = x
        .iter()
        .zip(classes)
        .map(|(&v, &c)| (v - mean[c]) * (v - mean[c]))
        .sum();
    if present < 2 || n <= present {
        return 0.0;
    }
    let f = (ssb / (present - 1) as f64) / (ssw / (n - present) as f64);
    if f.is_nan() {
        0.0
    } else {
        f
    }
}

/// Centred, unit-length copy of a column (`None` for a constant column).
fn unit(x: &[f64]) -> Option<Vec<f64>> {
    if is_constant(x) {
        return None;
    }
    let m = x.iter().sum::<f64>() / x.len() as f64;
    let d: Vec<f64> = x.iter().map(|&v| v - m).collect();
    let norm = dot(&d, &d).sqrt();
    if norm == 0.0 || !norm.is_finite() {
        return None;
    }
    Some(d.into_iter().map(|v| v / norm).collect())
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ac
        .remainder()
        .iter()
        .zip(bc.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ac.zip(bc) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Pearson correlation of two columns (0 when either is constant).
pub fn pearson(a: &[f64], b: &[f64]) -> f64 {
    match (unit(a), unit(b)) {
        (Some(x), Some(y)) => {
            let r = dot(&x, &y);
            abs_r(r).copysign(r)
        }
        _ => 0.0,
    }
}

fn abs_r(r: f64) -> f64 {
    let a = r.abs().min(1.0);
    if a > 1.0 - 1e-12 {
        1.0
    } else {
        a
    }
}

/// FCD (`quotient == false`) or FCQ selection of up to `k` features.
pub(crate) fn rank_f(columns: &[&[f64]], classes: &[usize], quotient: bool, k: usize) -> Vec<Pick> {
    let relevance: Vec<f64> = columns
        .par_iter()
        .map(|c| f_statistic(c, classes))
        .collect();
    let candidates: Vec<usize> = (0..columns.len()).filter(|&i| relevance[i] > 0.0).collect();
    let k = k.min(candidates.len());
    if k == 0 {
        return Vec::new();
    }
    let units: Vec<Option<Vec<f64>>> = candidates.par_iter().map(|&i| unit(columns[i])).collect();
    let mut selected = vec![false; candidates.len()];
    let mut red_sum = vec![0.0f64; candidates.len()];
    let mut picks: Vec<Pick> = Vec::with_capacity(k);
    let mut last_pos = usize::MAX;
    for step in 0..k {
        if step > 0 {
            let last = &units[last_pos];
            red_sum.par_iter_mut().enumerate().for_each(|(p, s)| {
                if !selected[p] {
                    let r = match (last, &units[p]) {
                        (Some(a), Some(b)) => abs_r(dot(a, b)),
                        _ => 0.0,
                    };
                    *s += if quotient {
                        r.max(CORRELATION_FLOOR)
                    } else {
                        r
                    };
                }
            });
        }
        let mut best: Option<(f64, usize, f64)> = None;
        for p in 0..candidates.len() {
            if selected[p] {
                continue;
            }
            let rel = relevance[candidates[p]];
            let (score, red) = if step == 0 {
                (rel, 0.0)
            } else {
                let red = red_sum[p] / step as f64;
                if quotient {
                    (if red == 1.0 { 0.0 } else { rel / red }, red)
                } else {
                    (rel - red, red)
                }
            };
            let score = if score.is_nan() {
                f64::NEG_INFINITY
            } else {
                score
            };
            if best.is_none_or(|(b, _, _)| score > b) {
                best = Some((score, p, red));
            }
        }
        let (score, p, red) = best.expect("k <= candidates");
        selected[p] = true;
        last_pos = p;
        picks.push(Pick {
            index: candidates[p],
            score,
            relevance: relevance[candidates[p]],
            redundancy: red,
        });
    }
    picks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn f_statistic_by_hand() {
        // classes 0: (1, 2, 3), 1: (4, 5, 6); means 2 and 5, grand mean 3.5.
        // SSB = 3·1.5² + 3·1.5² = 13.5 (df 1); SSW = 2 + 2 = 4 (df 4) → F = 13.5 / 1 = 13.5.
        let x = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let c = [0, 0, 0, 1, 1, 1];
        assert!((f_statistic(&x, &c) - 13.5).abs() < 1e-12);
        // Constant feature: no division by zero, F = 0.
        assert_eq!(f_statistic(&[2.5; 6], &c), 0.0);
        // Classes differ, no spread within: infinite F.
        assert_eq!(
            f_statistic(&[1.0, 1.0, 1.0, 2.0, 2.0, 2.0], &c),
            f64::INFINITY
        );
    }

    #[test]
    fn pearson_by_hand() {
        assert!((pearson(&[1.0, 2.0, 3.0], &[2.0, 4.0, 6.0]) - 1.0).abs() < 1e-15);
        assert!((pearson(&[1.0, 2.0, 3.0], &[3.0, 2.0, 1.0]) + 1.0).abs() < 1e-15);
        // x = (1,2,3,4), y = (1,3,2,4): r = 0.8
        assert!((pearson(&[1.0, 2.0, 3.0, 4.0], &[1.0, 3.0, 2.0, 4.0]) - 0.8).abs() < 1e-12);
        assert_eq!(pearson(&[1.0, 2.0, 3.0], &[7.0; 3]), 0.0);
    }

    #[test]
    fn fcq_ranking_by_hand() {
        // a: F = 13.5 (see above). b = a with noise: correlated with a. d: weaker, uncorrelated.
        let c = [0, 0, 0, 1, 1, 1];
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let b = [1.0, 3.0, 2.0, 4.0, 6.0, 5.0];
        let d = [0.0, 1.0, 0.0, 1.0, 0.0, 2.0];
        let cols: [&[f64]; 4] = [&a, &b, &d, &[3.0; 6]];
        let picks = rank_f(&cols, &c, true, 4);
        // constant column left out
        assert_eq!(picks.len(), 3);
        assert_eq!(picks[0].index, 0);
        let fb = f_statistic(&b, &c);
        let fd = f_statistic(&d, &c);
        let rab = pearson(&a, &b).abs();
        let rad = pearson(&a, &d).abs().max(CORRELATION_FLOOR);
        let (sb, sd) = (fb / rab, fd / rad);
        let second = if sb > sd { 1 } else { 2 };
        assert_eq!(picks[1].index, second);
        assert!((picks[1].score - sb.max(sd)).abs() < 1e-12);
    }
}
