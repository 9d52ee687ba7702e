//! A small random forest (Breiman 2001) for the leg detector: CART trees grown on Gini
//! impurity from class-balanced bootstrap samples, a random subset of the features tried at
//! each split, the probability of "leg" the mean of the leaves' positive fractions. Trained
//! by `engage train-legs`; the shipped model is `leg_forest.json` beside this file.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// One tree as parallel arrays; node 0 is the root, a leaf has `feature == u16::MAX`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tree {
    pub feature: Vec<u16>,
    pub threshold: Vec<f32>,
    pub left: Vec<u32>,
    pub right: Vec<u32>,
    /// Positive fraction of a leaf's training samples (0 for inner nodes).
    pub value: Vec<f32>,
}

const LEAF: u16 = u16::MAX;

impl Tree {
    fn predict(&self, x: &[f64]) -> f64 {
        let mut k = 0usize;
        loop {
            let f = self.feature[k];
            if f == LEAF {
                return self.value[k] as f64;
            }
            k = if x[f as usize] <= self.threshold[k] as f64 {
                self.left[k] as usize
            } else {
                self.right[k] as usize
            };
        }
    }
}

/// The forest and what it was trained on.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Forest {
    /// Feature names, in order (checked against the detector's).
    pub features: Vec<String>,
    /// Angular resolution of the training scans (rad): the point count feature is scaled to it.
    pub reference_increment_rad: f64,
    /// How the model was made (data, hold-out, scores), for the record.
    pub provenance: String,
    /// Range of the farthest leg it was trained on (m): a cluster farther away is scored as
    /// if it lay there ([`crate::sensors::laser::legs::leg_score`]). Trees know nothing of
    /// ranges beyond their data, and a split between the farthest leg and the non-legs
    /// behind it would call nothing farther a leg. Absent: no bound (files written before
    /// the field existed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub labelled_range_m: Option<f64>,
    pub trees: Vec<Tree>,
}

/// Growth settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForestParams {
    pub trees: usize,
    pub max_depth: usize,
    pub min_leaf: usize,
    /// Features tried per split.
    pub mtry: usize,
    /// Negatives drawn per positive in each tree's bootstrap (0: as many as there are
    /// negatives, the classes' natural proportion).
    pub neg_per_pos: usize,
    pub seed: u64,
}

impl Default for ForestParams {
    fn default() -> Self {
        Self {
            trees: 30,
            max_depth: 10,
            min_leaf: 3,
            mtry: 4,
            neg_per_pos: 0,
            seed: 7,
        }
    }
}

impl Forest {
    /// Probability that feature vector `x` is a leg.
    pub fn predict(&self, x: &[f64]) -> f64 {
        if self.trees.is_empty() {
            return 0.0;
        }
        self.trees.iter().map(|t| t.predict(x)).sum::<f64>() / self.trees.len() as f64
    }

    /// Grows a forest on rows `x` with labels `y`; each tree sees a bootstrap of all the
    /// positives and `neg_per_pos` negatives per positive (all of them with 0).
    pub fn train(x: &[Vec<f64>], y: &[bool], fp: &ForestParams) -> Self {
        let pos: Vec<usize> = (0..y.len()).filter(|&i| y[i]).collect();
        let neg: Vec<usize> = (0..y.len()).filter(|&i| !y[i]).collect();
        let m = pos.len();
        let mn = match fp.neg_per_pos {
            0 => neg.len(),
            k => (k * m).min(neg.len()),
        };
        let mut rng = ChaCha8Rng::seed_from_u64(fp.seed);
        let trees = (0..fp.trees)
            .map(|_| {
                let mut idx: Vec<usize> = Vec::with_capacity(m + mn);
                for _ in 0..m {
                    idx.push(pos[rng.gen_range(0..pos.len())]);
                }
                for _ in 0..mn {
                    idx.push(neg[rng.gen_range(0..neg.len())]);
                }
                let mut t = Tree {
                    feature: Vec::new(),
                    threshold: Vec::new(),
                    left: Vec::new(),
                    right: Vec::new(),
                    value: Vec::new(),
                };
                grow(&mut t, x, y, &mut idx, 0, fp, &mut rng);
                t
            })
            .collect();
        Self {
            features: Vec::new(),
            reference_increment_rad: 0.0,
            provenance: String::new(),
            labelled_range_m: None,
            trees,
        }
    }
}

fn leaf(t: &mut Tree, value: f64) -> u32 {
    t.feature.push(LEAF);
    t.threshold.push(0.0);
    t.left.push(0);
    t.right.push(0);
    t.value.push(value as f32);
    (t.feature.len() - 1) as u32
}

/// Best Gini split of `idx` on feature `f`: (weighted impurity, threshold).
fn best_split(
    x: &[Vec<f64>],
    y: &[bool],
    idx: &mut [usize],
    f: usize,
    min_leaf: usize,
) -> Option<(f64, f32)> {
    idx.sort_by(|&a, &b| x[a][f].total_cmp(&x[b][f]));
    let n = idx.len();
    let total_pos = idx.iter().filter(|&&i| y[i]).count() as f64;
    let mut left_pos = 0.0;
    let mut best: Option<(f64, f32)> = None;
    for k in 0..n - 1 {
        if y[idx[k]] {
            left_pos += 1.0;
        }
        let (a, b) = (x[idx[k]][f], x[idx[k + 1]][f]);
        if k + 1 < min_leaf || n - k - 1 < min_leaf || a == b {
            continue;
        }
        let th = (0.5 * (a + b)) as f32;
        // The threshold as stored (f32) must still separate the two values.
        if !((a <= th as f64) && (b > th as f64)) {
            continue;
        }
        let nl = (k + 1) as f64;
        let nr = (n - k - 1) as f64;
        let pl = left_pos / nl;
        let pr = (total_pos - left_pos) / nr;
        let g = nl * 2.0 * pl * (1.0 - pl) + nr * 2.0 * pr * (1.0 - pr);
        if best.is_none_or(|(bg, _)| g < bg) {
            best = Some((g, th));
        }
    }
    best
}

fn grow(
    t: &mut Tree,
    x: &[Vec<f64>],
    y: &[bool],
    idx: &mut [usize],
    depth: usize,
    fp: &ForestParams,
    rng: &mut ChaCha8Rng,
) -> u32 {
    let n = idx.len();
    let npos = idx.iter().filter(|&&i| y[i]).count();
    let frac = npos as f64 / n as f64;
    if depth >= fp.max_depth || n < 2 * fp.min_leaf || npos == 0 || npos == n {
        return leaf(t, frac);
    }
    let parent = n as f64 * 2.0 * frac * (1.0 - frac);
    let nf = x[idx[0]].len();
    let mut feats: Vec<usize> = (0..nf).collect();
    feats.shuffle(rng);
    let mut best: Option<(f64, usize, f32)> = None;
    for &f in feats.iter().take(fp.mtry.max(1)) {
        if let Some((g, th)) = best_split(x, y, idx, f, fp.min_leaf) {
            if best.is_none_or(|(bg, _, _)| g < bg) {
                best = Some((g, f, th));
            }
        }
    }
    let Some((g, f, th)) = best.filter(|b| b.0 < parent - 1e-9) else {
        return leaf(t, frac);
    };
    let node = leaf(t, 0.0);
    t.feature[node as usize] = f as u16;
    t.threshold[node as usize] = th;
    let _ = g;
    let mid = partition(idx, |i| x[i][f] <= th as f64);
    let (l, r) = idx.split_at_mut(mid);
    let li = grow(t, x, y, l, depth + 1, fp, rng);
    let ri = grow(t, x, y, r, depth + 1, fp, rng);
    t.left[node as usize] = li;
    t.right[node as usize] = ri;
    node
}

/// Moves the items satisfying `pred` to the front; returns their count.
fn partition(v: &mut [usize], pred: impl Fn(usize) -> bool) -> usize {
    let mut k = 0;
    for j in 0..v.len() {
        if pred(v[j]) {
            v.swap(k, j);
            k += 1;
        }
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn learns_an_axis_aligned_rule_and_round_trips_as_json() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let x: Vec<Vec<f64>> = (0..600)
            .map(|_| vec![rng.gen_range(0.0..1.0), rng.gen_range(0.0..1.0)])
            .collect();
        // Positives: a rare corner (x0 > 0.8 and x1 < 0.5).
        let y: Vec<bool> = x.iter().map(|r| r[0] > 0.8 && r[1] < 0.5).collect();
        let f = Forest::train(
            &x,
            &y,
            &ForestParams {
                mtry: 2,
                ..Default::default()
            },
        );
        let acc = x
            .iter()
            .zip(&y)
            .filter(|(r, &l)| (f.predict(r) > 0.5) == l)
            .count() as f64
            / x.len() as f64;
        assert!(acc > 0.97, "{acc}");
        assert!(f.predict(&[0.95, 0.1]) > 0.9 && f.predict(&[0.2, 0.9]) < 0.1);
        let back: Forest = serde_json::from_str(&serde_json::to_string(&f).unwrap()).unwrap();
        assert_eq!(back, f);
    }
}
