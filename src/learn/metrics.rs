//! Classification metrics: confusion matrices (rows true class, columns predicted), per-class
//! precision, recall, F1 and support, macro and support-weighted averages, accuracy and
//! Cohen's kappa. A class never predicted has precision 0 (scikit-learn's `zero_division=0`).

use serde::{Deserialize, Serialize};

/// `m[true][pred]` counts.
pub fn confusion(truth: &[usize], pred: &[usize], n_classes: usize) -> Vec<Vec<u64>> {
    let mut m = vec![vec![0u64; n_classes]; n_classes];
    for (&t, &p) in truth.iter().zip(pred) {
        m[t][p] += 1;
    }
    m
}

/// Cohen's kappa between two labelings of the same items: (p_o - p_e) / (1 - p_e);
/// 1 when both agree fully and p_e = 1, 0 for empty input.
pub fn cohen_kappa(a: &[usize], b: &[usize], n_classes: usize) -> f64 {
    kappa_of(&confusion(a, b, n_classes))
}

/// Cohen's kappa of a confusion matrix.
pub fn kappa_of(m: &[Vec<u64>]) -> f64 {
    let n: u64 = m.iter().flatten().sum();
    if n == 0 {
        return 0.0;
    }
    let n = n as f64;
    let po = (0..m.len()).map(|i| m[i][i]).sum::<u64>() as f64 / n;
    let pe = (0..m.len())
        .map(|i| {
            let row: u64 = m[i].iter().sum();
            let col: u64 = m.iter().map(|r| r[i]).sum();
            row as f64 * col as f64
        })
        .sum::<f64>()
        / (n * n);
    if pe >= 1.0 {
        1.0
    } else {
        (po - pe) / (1.0 - pe)
    }
}

/// Scores of one class.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClassMetrics {
    pub class: String,
    pub precision: f64,
    pub recall: f64,
    pub f1: f64,
    pub support: u64,
}

/// Averages over classes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Average {
    pub precision: f64,
    pub recall: f64,
    pub f1: f64,
}

/// Every metric of one confusion matrix.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    pub accuracy: f64,
    pub kappa: f64,
    pub per_class: Vec<ClassMetrics>,
    pub macro_avg: Average,
    pub weighted_avg: Average,
    pub confusion: Vec<Vec<u64>>,
}

impl Metrics {
    pub fn from_confusion(m: &[Vec<u64>], classes: &[String]) -> Self {
        let n: u64 = m.iter().flatten().sum();
        let k = m.len();
        let per_class: Vec<ClassMetrics> = (0..k)
            .map(|c| {
                let tp = m[c][c] as f64;
                let support: u64 = m[c].iter().sum();
                let predicted: u64 = m.iter().map(|r| r[c]).sum();
                let precision = if predicted > 0 {
                    tp / predicted as f64
                } else {
                    0.0
                };
                let recall = if support > 0 {
                    tp / support as f64
                } else {
                    0.0
                };
                let f1 = if precision + recall > 0.0 {
                    2.0 * precision * recall / (precision + recall)
                } else {
                    0.0
                };
                ClassMetrics {
                    class: classes[c].clone(),
                    precision,
                    recall,
                    f1,
                    support,
                }
            })
            .collect();
        let avg = |w: &dyn Fn(&ClassMetrics) -> f64| {
            let tw: f64 = per_class.iter().map(w).sum();
            let f = |g: &dyn Fn(&ClassMetrics) -> f64| {
                if tw > 0.0 {
                    per_class.iter().map(|c| w(c) * g(c)).sum::<f64>() / tw
                } else {
                    0.0
                }
            };
            Average {
                precision: f(&|c| c.precision),
                recall: f(&|c| c.recall),
                f1: f(&|c| c.f1),
            }
        };
        let macro_avg = avg(&|_| 1.0);
        let weighted_avg = avg(&|c| c.support as f64);
        let correct: u64 = (0..k).map(|i| m[i][i]).sum();
        Metrics {
            accuracy: if n > 0 {
                correct as f64 / n as f64
            } else {
                0.0
            },
            kappa: kappa_of(m),
            per_class,
            macro_avg,
            weighted_avg,
            confusion: m.to_vec(),
        }
    }
}

/// Mean and sample standard deviation (n - 1; 0 for one value).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MeanSd {
    pub mean: f64,
    pub sd: f64,
}

impl MeanSd {
    pub fn of(v: &[f64]) -> Self {
        let n = v.len() as f64;
        if v.is_empty() {
            return Self { mean: 0.0, sd: 0.0 };
        }
        let mean = v.iter().sum::<f64>() / n;
        let sd = if v.len() > 1 {
            (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        } else {
            0.0
        };
        Self { mean, sd }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_computed_three_classes() {
        // truth: 0 0 0 1 1 2 ; pred: 0 0 1 1 2 2
        let t = [0, 0, 0, 1, 1, 2];
        let p = [0, 0, 1, 1, 2, 2];
        let m = confusion(&t, &p, 3);
        assert_eq!(m, vec![vec![2, 1, 0], vec![0, 1, 1], vec![0, 0, 1]]);
        let names: Vec<String> = ["a", "b", "c"].iter().map(|s| s.to_string()).collect();
        let r = Metrics::from_confusion(&m, &names);
        assert!((r.accuracy - 4.0 / 6.0).abs() < 1e-12);
        let pc = &r.per_class;
        assert_eq!((pc[0].precision, pc[0].recall), (1.0, 2.0 / 3.0));
        assert_eq!((pc[1].precision, pc[1].recall), (0.5, 0.5));
        assert_eq!((pc[2].precision, pc[2].recall), (0.5, 1.0));
        assert!((pc[0].f1 - 0.8).abs() < 1e-12);
        assert!((pc[2].f1 - 2.0 / 3.0).abs() < 1e-12);
        assert_eq!(pc[0].support, 3);
        assert!((r.macro_avg.recall - (2.0 / 3.0 + 0.5 + 1.0) / 3.0).abs() < 1e-12);
        assert!((r.weighted_avg.precision - (3.0 * 1.0 + 2.0 * 0.5 + 0.5) / 6.0).abs() < 1e-12);
        // kappa: p_o = 4/6; p_e = (3*2 + 2*2 + 1*2)/36 = 12/36; (4/6 - 1/3)/(2/3) = 0.5.
        assert!((r.kappa - 0.5).abs() < 1e-12);
        assert!((cohen_kappa(&t, &p, 3) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn kappa_edge_cases() {
        assert_eq!(cohen_kappa(&[0, 1, 0, 1], &[0, 1, 0, 1], 2), 1.0);
        // Systematic disagreement: p_o = 0, p_e = 0.5 -> -1.
        assert_eq!(cohen_kappa(&[0, 1, 0, 1], &[1, 0, 1, 0], 2), -1.0);
        assert_eq!(cohen_kappa(&[], &[], 2), 0.0);
        // Never predicted class: precision 0, not NaN.
        let r = Metrics::from_confusion(&confusion(&[0, 1], &[0, 0], 2), &["a".into(), "b".into()]);
        assert_eq!(r.per_class[1].precision, 0.0);
        assert_eq!(r.per_class[1].f1, 0.0);
        let s = MeanSd::of(&[1.0, 2.0, 3.0]);
        assert_eq!((s.mean, s.sd), (2.0, 1.0));
    }
}
