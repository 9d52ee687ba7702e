//! Do two classes separate in feature space? For each k, cluster the frames with
//! [`kmeans`] and measure how the frames of the two classes (default `leave_interact` and
//! `someone_around`) spread over the clusters:
//!
//! * `dominated_share`: the share of the two classes' frames that lie in clusters where one
//!   of the two holds at least `dominance` (default 90%) of those frames; with
//!   `dominated_share_a` / `_b` the share of each class's frames in clusters it dominates;
//! * `nmi`: normalised mutual information between cluster and class, I / ((H(class) +
//!   H(cluster)) / 2) (scikit-learn's default arithmetic normalisation), 1 when both have
//!   a single value;
//! * `cramers_v`: Cramér's V of the class × cluster table, √(χ² / (N (min(2, m) − 1))) over
//!   the m clusters that hold frames of the two classes (0 when m = 1).
//!
//! Classes that do not separate leave the dominated shares near what chance gives and NMI
//! and V near 0 for every k.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::kmeans::{kmeans, KMeansParams, Points};
use super::{FeatureMatrix, SelectError};

/// Tunables of the separation check.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SeparationParams {
    /// The two classes compared. Default `["leave_interact", "someone_around"]`.
    pub classes: [String; 2],
    /// Share of a cluster's frames (of the two classes) one class must hold for the cluster
    /// to count as dominated. Default 0.9.
    pub dominance: f64,
    /// Cluster every frame of the table (`true`) or only the frames of the two classes
    /// (`false`). Only the two classes' frames are measured either way. Default `false`.
    pub all_frames: bool,
    pub kmeans: KMeansParams,
}

impl Default for SeparationParams {
    fn default() -> Self {
        Self {
            classes: ["leave_interact".into(), "someone_around".into()],
            dominance: 0.9,
            all_frames: false,
            kmeans: KMeansParams::default(),
        }
    }
}

impl SeparationParams {
    pub fn check(&self) -> Result<(), SelectError> {
        if !(self.dominance > 0.5 && self.dominance <= 1.0) {
            return Err(SelectError::Param {
                name: "dominance",
                value: self.dominance.to_string(),
                why: "must be in (0.5, 1]",
            });
        }
        if self.classes[0] == self.classes[1] {
            return Err(SelectError::Param {
                name: "classes",
                value: self.classes[0].clone(),
                why: "the two classes must differ",
            });
        }
        self.kmeans.check()
    }
}

/// The measures for one clustering.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Measures {
    /// Clusters that hold at least one frame of the two classes.
    pub clusters_used: usize,
    pub dominated_share: f64,
    pub dominated_share_a: f64,
    pub dominated_share_b: f64,
    pub nmi: f64,
    pub cramers_v: f64,
}

/// One row of the sweep: the clustering and its measures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeparationRow {
    pub k: usize,
    pub inertia: f64,
    pub iterations: usize,
    pub seconds: f64,
    #[serde(flatten)]
    pub measures: Measures,
}

/// Measures for cluster `labels` (`0..k`) and per-frame `class` (0 = first class, 1 =
/// second, anything else ignored).
pub fn separation(labels: &[u32], k: usize, class: &[u8], dominance: f64) -> Measures {
    let mut t = vec![[0u64; 2]; k];
    for (&l, &c) in labels.iter().zip(class) {
        if c < 2 {
            t[l as usize][c as usize] += 1;
        }
    }
    let used: Vec<[u64; 2]> = t.into_iter().filter(|r| r[0] + r[1] > 0).collect();
    let na: u64 = used.iter().map(|r| r[0]).sum();
    let nb: u64 = used.iter().map(|r| r[1]).sum();
    let n = (na + nb) as f64;
    let (mut dom, mut dom_a, mut dom_b) = (0u64, 0u64, 0u64);
    for r in &used {
        let tot = (r[0] + r[1]) as f64;
        if r[0] as f64 >= dominance * tot {
            dom += r[0] + r[1];
            dom_a += r[0];
        } else if r[1] as f64 >= dominance * tot {
            dom += r[0] + r[1];
            dom_b += r[1];
        }
    }
    let share = |x: u64, of: u64| if of == 0 { 0.0 } else { x as f64 / of as f64 };
    // Entropies and mutual information in nats (the ratio does not depend on the base).
    let h = |p: f64| if p > 0.0 { -p * p.ln() } else { 0.0 };
    let h_class = h(na as f64 / n) + h(nb as f64 / n);
    let h_cluster: f64 = used.iter().map(|r| h((r[0] + r[1]) as f64 / n)).sum();
    let (pa, pb) = (na as f64 / n, nb as f64 / n);
    let mut mi = 0.0;
    let mut chi2 = 0.0;
    for r in &used {
        let pk = (r[0] + r[1]) as f64 / n;
        for (c, pc) in [(0, pa), (1, pb)] {
            let p = r[c] as f64 / n;
            if p > 0.0 {
                mi += p * (p / (pk * pc)).ln();
            }
            let e = pk * pc * n;
            if e > 0.0 {
                chi2 += (r[c] as f64 - e).powi(2) / e;
            }
        }
    }
    let nmi = if h_class == 0.0 && h_cluster == 0.0 {
        1.0
    } else if h_class == 0.0 || h_cluster == 0.0 {
        0.0
    } else {
        (mi / ((h_class + h_cluster) / 2.0)).clamp(0.0, 1.0)
    };
    let m = used.len();
    let cramers_v = if m < 2 || na == 0 || nb == 0 {
        0.0
    } else {
        (chi2 / n).sqrt().min(1.0)
    };
    Measures {
        clusters_used: m,
        dominated_share: share(dom, na + nb),
        dominated_share_a: share(dom_a, na),
        dominated_share_b: share(dom_b, nb),
        nmi,
        cramers_v,
    }
}

/// Parses a k specification: `"2..1500"` (inclusive), `"7"`, or a list `"2,5,10"`; with
/// `grid = Some(n)` a range becomes n log-spaced values (rounded, duplicates dropped).
pub fn k_values(spec: &str, grid: Option<usize>) -> Result<Vec<usize>, SelectError> {
    let bad = |why: &'static str| SelectError::Param {
        name: "k",
        value: spec.to_string(),
        why,
    };
    let num = |s: &str| {
        s.trim()
            .parse::<usize>()
            .map_err(|_| bad("expected N, LO..HI or a list N,M,..."))
    };
    let mut ks: Vec<usize> = if let Some((lo, hi)) = spec.split_once("..") {
        let (lo, hi) = (num(lo)?, num(hi.trim_start_matches('='))?);
        if lo == 0 || hi < lo {
            return Err(bad("range must be LO..HI with 1 <= LO <= HI"));
        }
        match grid {
            Some(0) => return Err(bad("--grid must be at least 1")),
            Some(1) => vec![lo],
            Some(g) => (0..g)
                .map(|i| {
                    ((lo as f64).ln()
                        + (i as f64 / (g - 1) as f64) * ((hi as f64).ln() - (lo as f64).ln()))
                    .exp()
                    .round() as usize
                })
                .collect(),
            None => (lo..=hi).collect(),
        }
    } else {
        spec.split(',').map(num).collect::<Result<_, _>>()?
    };
    if ks.contains(&0) {
        return Err(bad("k must be at least 1"));
    }
    ks.sort_unstable();
    ks.dedup();
    Ok(ks)
}

/// Clusters the frames of `m` for each k in `ks` and measures the separation of the two
/// classes. `on_k` is called after each k (for progress). Fails before clustering if a
/// class is missing or the largest k exceeds the number of distinct points.
pub fn separation_sweep(
    m: &FeatureMatrix,
    ks: &[usize],
    params: &SeparationParams,
    on_k: &dyn Fn(&SeparationRow),
) -> Result<Vec<SeparationRow>, SelectError> {
    params.check()?;
    let code_of = |name: &str| {
        m.labels
            .iter()
            .position(|l| l == name)
            .ok_or_else(|| SelectError::Class {
                column: name.to_string(),
                detail: format!("no class {name:?} (classes: {})", m.labels.join(", ")),
            })
    };
    let (a, b) = (code_of(&params.classes[0])?, code_of(&params.classes[1])?);
    let rows: Vec<usize> = (0..m.classes.len())
        .filter(|&r| params.all_frames || m.classes[r] == a || m.classes[r] == b)
        .collect();
    let class: Vec<u8> = rows
        .iter()
        .map(|&r| {
            if m.classes[r] == a {
                0
            } else if m.classes[r] == b {
                1
            } else {
                2
            }
        })
        .collect();
    let cols: Vec<Vec<f64>> = m
        .columns
        .iter()
        .map(|c| rows.iter().map(|&r| c[r]).collect())
        .collect();
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    let points = Points::from_columns(&refs, &m.names)?;
    if let Some(&kmax) = ks.iter().max() {
        if kmax > points.distinct() {
            return Err(SelectError::TooFewPoints {
                k: kmax,
                distinct: points.distinct(),
            });
        }
    }
    let mut out = Vec::with_capacity(ks.len());
    for &k in ks {
        let t = Instant::now();
        let r = kmeans(&points, k, &params.kmeans)?;
        let row = SeparationRow {
            k,
            inertia: r.inertia,
            iterations: r.iterations,
            seconds: t.elapsed().as_secs_f64(),
            measures: separation(&r.labels, k, &class, params.dominance),
        };
        on_k(&row);
        out.push(row);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measures_by_hand() {
        // Two clusters; cluster 0: 9 a + 1 b (90% a: dominated), cluster 1: 5 a + 5 b.
        let mut labels = vec![0u32; 10];
        labels.extend(vec![1u32; 10]);
        let mut class = vec![0u8; 9];
        class.push(1);
        class.extend([0, 0, 0, 0, 0, 1, 1, 1, 1, 1]);
        let m = separation(&labels, 2, &class, 0.9);
        assert_eq!(m.clusters_used, 2);
        assert!((m.dominated_share - 0.5).abs() < 1e-15); // 10 of 20 frames
        assert!((m.dominated_share_a - 9.0 / 14.0).abs() < 1e-15);
        assert_eq!(m.dominated_share_b, 0.0);
        // Table [[9,1],[5,5]], N=20; expected counts: class a 14/20, b 6/20 per cluster of 10:
        // E = [[7,3],[7,3]]; χ² = 4/7 + 4/3 + 4/7 + 4/3 = 3.8095; V = √(χ²/20) = 0.43644.
        let chi2 = 2.0 * (4.0 / 7.0 + 4.0 / 3.0);
        assert!((m.cramers_v - (chi2 / 20.0f64).sqrt()).abs() < 1e-12);
        assert!((m.cramers_v - 0.436_435_780_471_984_9).abs() < 1e-12);
        // NMI: H(class) = H(0.7, 0.3), H(cluster) = ln 2,
        // I = Σ p ln(p / (pk pc)) over cells (0.45, 0.05, 0.25, 0.25).
        let h = |p: f64| -p * p.ln();
        let hc = h(0.7) + h(0.3);
        let hk = 2f64.ln();
        let i = 0.45 * (0.45f64 / (0.5 * 0.7)).ln()
            + 0.05 * (0.05f64 / (0.5 * 0.3)).ln()
            + 0.25 * (0.25f64 / (0.5 * 0.7)).ln()
            + 0.25 * (0.25f64 / (0.5 * 0.3)).ln();
        assert!((m.nmi - i / ((hc + hk) / 2.0)).abs() < 1e-12);
        // Perfect separation: NMI 1, V 1, everything dominated.
        let p = separation(&[0, 0, 1, 1], 2, &[0, 0, 1, 1], 0.9);
        assert!(
            (p.nmi - 1.0).abs() < 1e-12
                && (p.cramers_v - 1.0).abs() < 1e-12
                && p.dominated_share == 1.0
        );
        // Frames of other classes (code 2) are ignored.
        assert_eq!(separation(&[0, 0, 1, 1, 1], 2, &[0, 0, 1, 1, 2], 0.9), p);
    }

    #[test]
    fn k_specifications() {
        assert_eq!(k_values("2..5", None).unwrap(), vec![2, 3, 4, 5]);
        assert_eq!(k_values("7", None).unwrap(), vec![7]);
        assert_eq!(k_values("10,2,5,5", None).unwrap(), vec![2, 5, 10]);
        assert_eq!(k_values("2..1500", Some(3)).unwrap(), vec![2, 55, 1500]);
        assert_eq!(
            k_values("1..1000", Some(4)).unwrap(),
            vec![1, 10, 100, 1000]
        );
        assert!(k_values("5..2", None).is_err());
        assert!(k_values("a..b", None)
            .unwrap_err()
            .to_string()
            .contains("a..b"));
    }

    #[test]
    fn sweep_on_mixed_classes() {
        // Class a at x = 0 and 10, class b at x = 5: with k = 3 every cluster is pure.
        let x: Vec<f64> = (0..30)
            .map(|i| [0.0, 10.0, 5.0][i % 3] + (i / 3) as f64 * 0.01)
            .collect();
        let classes: Vec<usize> = (0..30).map(|i| if i % 3 == 2 { 1 } else { 0 }).collect();
        let m = FeatureMatrix {
            names: vec!["x".into()],
            columns: vec![x],
            classes,
            labels: vec!["a".into(), "b".into()],
        };
        let params = SeparationParams {
            classes: ["a".into(), "b".into()],
            ..Default::default()
        };
        let rows = separation_sweep(&m, &[1, 3], &params, &|_| {}).unwrap();
        assert_eq!(rows[0].measures.nmi, 0.0);
        assert_eq!(rows[1].measures.dominated_share, 1.0);
        assert!((rows[1].measures.cramers_v - 1.0).abs() < 1e-12);
        let e = separation_sweep(&m, &[31], &params, &|_| {})
            .unwrap_err()
            .to_string();
        assert!(e.contains("31"), "{e}");
        let missing = SeparationParams::default();
        let e = separation_sweep(&m, &[2], &missing, &|_| {})
            .unwrap_err()
            .to_string();
        assert!(e.contains("leave_interact"), "{e}");
    }
}
