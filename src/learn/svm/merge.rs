//! Identical rows of a binary problem solved as one point. Rows with the same features
//! (the same f32 bits) and the same label have the same kernel column, so the dual's
//! objective and its equality constraint see only the sum of their alphas, and that sum may
//! be anything in `[0, sum of their C]`. The problem over one point per group, its bound the
//! group's summed C, has the same optimum: the same decision function, the same rho. SMO
//! then moves a group of a thousand frames in one step instead of five hundred.
//!
//! Sensor features repeat exactly over long stretches (nobody in view, a flag, a count), so
//! a curve point on one or two features has far fewer distinct rows than frames.

use std::collections::HashMap;

/// One point per group of identical rows with the same label, in the order of each group's
/// first row.
pub struct Merged {
    /// Row-major features of the points.
    pub rows: Vec<f32>,
    pub y: Vec<i8>,
    /// Each point's bound: the sum of its rows' bounds.
    pub c: Vec<f64>,
    /// For each row of the problem, its point.
    point_of: Vec<u32>,
}

impl Merged {
    /// The merged problem of `rows` (row-major, `d` wide) with labels `y` and bounds `c`;
    /// `None` when no two rows are the same, so the problem is solved as it is.
    pub fn of(rows: &[f32], d: usize, y: &[i8], c: &[f64]) -> Option<Merged> {
        let n = y.len();
        let bits: Vec<u32> = rows.iter().map(|v| v.to_bits()).collect();
        let mut first: HashMap<(i8, &[u32]), u32> = HashMap::with_capacity(n);
        let mut point_of = Vec::with_capacity(n);
        let mut leaders = Vec::new();
        for (t, key) in bits.chunks_exact(d.max(1)).take(n).enumerate() {
            let next = leaders.len() as u32;
            let p = *first.entry((y[t], key)).or_insert(next);
            if p == next {
                leaders.push(t);
            }
            point_of.push(p);
        }
        if leaders.len() == n {
            return None;
        }
        let mut merged = Merged {
            rows: Vec::with_capacity(leaders.len() * d),
            y: leaders.iter().map(|&t| y[t]).collect(),
            c: vec![0.0; leaders.len()],
            point_of,
        };
        for &t in &leaders {
            merged.rows.extend_from_slice(&rows[t * d..(t + 1) * d]);
        }
        for (t, &p) in merged.point_of.iter().enumerate() {
            merged.c[p as usize] += c[t];
        }
        Some(merged)
    }

    /// A starting point of the rows (each within its bound) as one of the points: each
    /// point's alpha is the sum of its rows'.
    pub fn gather(&self, alpha: &[f64], c: &[f64]) -> Vec<f64> {
        let mut a = vec![0.0; self.y.len()];
        for (t, &p) in self.point_of.iter().enumerate() {
            a[p as usize] += alpha[t].clamp(0.0, c[t]);
        }
        a
    }

    /// The points' alphas handed back to their rows: each group's rows, in row order, take
    /// as much of the point's alpha as their bound allows, until none is left. Every row
    /// within its bound, every group's sum the point's: an optimum of the rows' problem,
    /// with as few support vectors as the group's sum allows (as SMO on the rows leaves
    /// them: most at a bound).
    pub fn scatter(&self, alpha: &[f64], c: &[f64]) -> Vec<f64> {
        let mut left = alpha.to_vec();
        self.point_of
            .iter()
            .enumerate()
            .map(|(t, &p)| {
                let rest = &mut left[p as usize];
                let a = rest.min(c[t]).max(0.0);
                *rest -= a;
                a
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::svm::kernel::{KernelFn, Rows};
    use crate::learn::svm::smo;

    #[test]
    fn groups_are_rows_and_labels_alike() {
        // rows 0, 2, 4 alike with the same label; row 3 alike but of the other label
        let rows = [1.0f32, 2.0, 0.5, 0.5, 1.0, 2.0, 1.0, 2.0, 1.0, 2.0];
        let y = [1i8, 1, 1, -1, 1];
        let c = [1.0, 1.0, 1.0, 2.0, 1.0];
        let m = Merged::of(&rows, 2, &y, &c).expect("duplicates");
        assert_eq!(m.rows, vec![1.0, 2.0, 0.5, 0.5, 1.0, 2.0]);
        assert_eq!(m.y, vec![1, 1, -1]);
        assert_eq!(m.c, vec![3.0, 1.0, 2.0]);
        assert_eq!(
            m.gather(&[0.5, 0.2, 1.0, 1.5, 0.7], &c),
            vec![2.2, 0.2, 1.5]
        );
        // 2.2 over rows 0, 2, 4 (bound 1 each): 1, 1, 0.2 in row order
        let back = m.scatter(&[2.2, 0.2, 1.5], &c);
        assert_eq!(back[1], 0.2);
        assert_eq!(back[3], 1.5);
        assert_eq!((back[0], back[2]), (1.0, 1.0));
        assert!((back[4] - 0.2).abs() < 1e-12);
        assert!(Merged::of(&rows[..4], 2, &y[..2], &c[..2]).is_none());
    }

    #[test]
    fn the_merged_problem_has_the_rows_optimum() {
        // one feature in 12 values, 600 rows, overlapping classes: every row has duplicates
        let n = 600;
        let x: Vec<f32> = (0..n).map(|i| ((i * 7) % 12) as f32 / 4.0 - 1.5).collect();
        let y: Vec<i8> = (0..n)
            .map(|i| {
                if (i * 7) % 12 < 5 || i % 7 == 0 {
                    1
                } else {
                    -1
                }
            })
            .collect();
        let c = vec![1.0; n];
        let k = KernelFn::Rbf { gamma: 1.0 };
        let solve = |x: &[f32], y: &[i8], c: &[f64]| {
            smo::solve(
                Rows::new(x.to_vec(), 1),
                y,
                c,
                k,
                1e-6,
                true,
                1 << 20,
                None,
                None,
            )
        };
        let whole = solve(&x, &y, &c);
        let m = Merged::of(&x, 1, &y, &c).expect("duplicates");
        // five values hold only +1, seven both labels
        assert_eq!(m.y.len(), 5 + 7 * 2);
        let part = solve(&m.rows, &m.y, &m.c);
        let alpha = m.scatter(&part.alpha, &c);
        assert!(alpha
            .iter()
            .zip(&c)
            .all(|(&a, &ci)| (0.0..=ci).contains(&a)));
        let dual = |a: &[f64]| -> f64 {
            let mut q = 0.0;
            for i in 0..n {
                for j in 0..n {
                    let kij = (-(x[i] - x[j]).powi(2)).exp() as f64;
                    q += a[i] * a[j] * (y[i] * y[j]) as f64 * kij;
                }
            }
            0.5 * q - a.iter().sum::<f64>()
        };
        let (o_whole, o_merged) = (dual(&whole.alpha), dual(&alpha));
        assert!(
            (o_whole - o_merged).abs() < 1e-4 * o_whole.abs(),
            "{o_whole} {o_merged}"
        );
        assert!((o_merged - part.objective).abs() < 1e-6 * o_whole.abs());
        assert!(
            (whole.rho - part.rho).abs() < 1e-3,
            "{} {}",
            whole.rho,
            part.rho
        );
        // the sum of alpha y is still zero
        let ya: f64 = alpha.iter().zip(&y).map(|(a, &s)| a * s as f64).sum();
        assert!(ya.abs() < 1e-9);
    }
}
