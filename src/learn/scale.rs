//! Feature scaling fitted on training rows only and applied to any rows: standard
//! (zero mean, unit variance, population variance as scikit-learn's `StandardScaler`) or
//! min-max to [-1, 1] (as Weka's MultilayerPerceptron normalises attributes).

use serde::{Deserialize, Serialize};

/// Which scaling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ScaleKind {
    None,
    Standard,
    MinMax,
}

/// Per-column `(x - offset) / scale`.
#[derive(Debug, Clone, PartialEq)]
pub struct Scaler {
    pub offset: Vec<f64>,
    pub scale: Vec<f64>,
}

impl Scaler {
    #[allow(clippy::needless_range_loop)]
    /// Fits on row-major `x` (`n_cols` wide). Constant columns get scale 1 (only centred).
    pub fn fit(kind: ScaleKind, x: &[f64], n_cols: usize) -> Self {
        let n = x.len() / n_cols.max(1);
        let mut offset = vec![0.0; n_cols];
        let mut scale = vec![1.0; n_cols];
        match kind {
            ScaleKind::None => {}
            ScaleKind::Standard => {
                let mut sum = vec![0.0; n_cols];
                for r in x.chunks_exact(n_cols) {
                    for (s, v) in sum.iter_mut().zip(r) {
                        *s += v;
                    }
                }
                for j in 0..n_cols {
                    offset[j] = sum[j] / n as f64;
                }
                let mut ss = vec![0.0; n_cols];
                for r in x.chunks_exact(n_cols) {
                    for j in 0..n_cols {
                        ss[j] += (r[j] - offset[j]).powi(2);
                    }
                }
                for j in 0..n_cols {
                    let sd = (ss[j] / n as f64).sqrt();
                    scale[j] = if sd > 0.0 { sd } else { 1.0 };
                }
            }
            ScaleKind::MinMax => {
                let mut lo = vec![f64::INFINITY; n_cols];
                let mut hi = vec![f64::NEG_INFINITY; n_cols];
                for r in x.chunks_exact(n_cols) {
                    for j in 0..n_cols {
                        lo[j] = lo[j].min(r[j]);
                        hi[j] = hi[j].max(r[j]);
                    }
                }
                for j in 0..n_cols {
                    offset[j] = (hi[j] + lo[j]) / 2.0;
                    let half = (hi[j] - lo[j]) / 2.0;
                    scale[j] = if half > 0.0 { half } else { 1.0 };
                }
            }
        }
        Self { offset, scale }
    }

    /// Scales row-major `x` in place.
    pub fn apply(&self, x: &mut [f64]) {
        let d = self.offset.len();
        for r in x.chunks_exact_mut(d) {
            for ((v, o), s) in r.iter_mut().zip(&self.offset).zip(&self.scale) {
                *v = (*v - o) / s;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_and_minmax() {
        let x = [1.0, 5.0, 3.0, 5.0, 5.0, 5.0];
        let s = Scaler::fit(ScaleKind::Standard, &x, 2);
        assert_eq!(s.offset, [3.0, 5.0]);
        assert!((s.scale[0] - (8.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert_eq!(s.scale[1], 1.0);
        let m = Scaler::fit(ScaleKind::MinMax, &x, 2);
        let mut y = x;
        m.apply(&mut y);
        assert_eq!(y, [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
        // Fitted on training rows only: a test row outside the range goes past 1.
        let mut t = [9.0, 5.0];
        m.apply(&mut t);
        assert_eq!(t, [3.0, 0.0]);
    }
}
