//! k-means as scikit-learn's `KMeans(n_init=1)` defines it, computed faster:
//!
//! * seeding: greedy k-means++ (2 + ⌊ln k⌋ candidates per step, the one that lowers the
//!   potential most is kept), seeded; see [`super::kmeans_seed`];
//! * iterations: Lloyd's, with Hamerly's bounds (one upper bound to the own centre, one
//!   lower bound to every other) so that most points skip the distance scan; the labels are
//!   the nearest centre exactly as in a plain Lloyd step;
//! * stopping: labels unchanged from the previous iteration ("strict convergence"), or the
//!   squared centre shift summed over centres at most `tol` × the mean per-feature variance
//!   of the data, or `max_iter` iterations; when not strictly converged the labels are
//!   recomputed against the final centres before the inertia is taken, as scikit-learn does;
//! * empty clusters: as scikit-learn, each empty cluster gets the point farthest from its
//!   own centre (farthest first), taken out of that point's cluster sums.
//!
//! Work is split across threads with rayon; partial sums are reduced in a fixed order, so
//! the result depends only on the data, `k` and the seed.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::kmeans_seed::kmeans_plus_plus;
use super::SelectError;

/// Points to cluster, row-major, each row padded with zeros to a multiple of 4 values.
#[derive(Debug, Clone)]
pub struct Points {
    pub n: usize,
    pub d: usize,
    pub(crate) stride: usize,
    pub(crate) data: Vec<f64>,
    distinct: std::sync::OnceLock<usize>,
}

impl Points {
    /// Builds points from feature columns (all of equal length). NaN is an error naming
    /// the column (`names`) and row.
    pub fn from_columns<N: AsRef<str>>(
        columns: &[&[f64]],
        names: &[N],
    ) -> Result<Self, SelectError> {
        let names: Vec<String> = names.iter().map(|n| n.as_ref().to_string()).collect();
        let n = columns.first().map_or(0, |c| c.len());
        super::check_columns(columns, &names, n)?;
        let d = columns.len();
        let stride = d.div_ceil(4) * 4;
        let mut data = vec![0.0; n * stride];
        for (j, c) in columns.iter().enumerate() {
            for (i, &v) in c.iter().enumerate() {
                data[i * stride + j] = v + 0.0; // folds −0 into +0
            }
        }
        Ok(Self {
            n,
            d,
            stride,
            data,
            distinct: Default::default(),
        })
    }

    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.stride..i * self.stride + self.d]
    }

    pub(crate) fn padded(&self, i: usize) -> &[f64] {
        &self.data[i * self.stride..(i + 1) * self.stride]
    }

    /// Number of distinct rows (computed once).
    pub fn distinct(&self) -> usize {
        *self.distinct.get_or_init(|| {
            let mut idx: Vec<usize> = (0..self.n).collect();
            let cmp = |a: &usize, b: &usize| {
                for (x, y) in self.padded(*a).iter().zip(self.padded(*b)) {
                    match x.total_cmp(y) {
                        std::cmp::Ordering::Equal => continue,
                        o => return o,
                    }
                }
                std::cmp::Ordering::Equal
            };
            idx.par_sort_unstable_by(cmp);
            1 + idx
                .windows(2)
                .filter(|w| cmp(&w[0], &w[1]) != std::cmp::Ordering::Equal)
                .count()
        })
    }

    /// Mean over features of the (population) variance: the scale of scikit-learn's `tol`.
    pub fn mean_variance(&self) -> f64 {
        let n = self.n as f64;
        (0..self.d)
            .map(|j| {
                let m = (0..self.n)
                    .map(|i| self.data[i * self.stride + j])
                    .sum::<f64>()
                    / n;
                (0..self.n)
                    .map(|i| (self.data[i * self.stride + j] - m).powi(2))
                    .sum::<f64>()
                    / n
            })
            .sum::<f64>()
            / self.d as f64
    }
}

/// Tunables of [`kmeans`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KMeansParams {
    /// Seed of the k-means++ sampling. Default 0.
    pub seed: u64,
    /// Maximum number of Lloyd iterations. Default 300 (scikit-learn).
    pub max_iter: usize,
    /// Relative tolerance on the squared centre shift, scaled by the mean feature variance.
    /// Default 1e-4 (scikit-learn).
    pub tol: f64,
    /// Candidates per k-means++ step; `None`: 2 + ⌊ln k⌋ (scikit-learn). Default `None`.
    pub local_trials: Option<usize>,
}

impl Default for KMeansParams {
    fn default() -> Self {
        Self {
            seed: 0,
            max_iter: 300,
            tol: 1e-4,
            local_trials: None,
        }
    }
}

impl KMeansParams {
    pub fn check(&self) -> Result<(), SelectError> {
        if self.max_iter == 0 {
            return Err(SelectError::Param {
                name: "max_iter",
                value: "0".into(),
                why: "must be at least 1",
            });
        }
        if !(self.tol >= 0.0 && self.tol.is_finite()) {
            return Err(SelectError::Param {
                name: "tol",
                value: self.tol.to_string(),
                why: "must be a finite number >= 0",
            });
        }
        if self.local_trials == Some(0) {
            return Err(SelectError::Param {
                name: "local_trials",
                value: "0".into(),
                why: "must be at least 1",
            });
        }
        Ok(())
    }
}

/// A clustering.
#[derive(Debug, Clone, PartialEq)]
pub struct KMeansResult {
    pub k: usize,
    pub d: usize,
    /// Row-major `k × d` centres.
    pub centers: Vec<f64>,
    /// Cluster of each point.
    pub labels: Vec<u32>,
    /// Sum of squared distances of the points to their centres.
    pub inertia: f64,
    /// Lloyd iterations run (as scikit-learn's `n_iter_`).
    pub iterations: usize,
    /// Whether the labels stopped changing (rather than the tolerance or `max_iter` ending it).
    pub strict_convergence: bool,
}

/// Clusters `points` into `k` clusters. Errors when `k` is 0 or exceeds the number of
/// distinct points.
pub fn kmeans(
    points: &Points,
    k: usize,
    params: &KMeansParams,
) -> Result<KMeansResult, SelectError> {
    params.check()?;
    if points.n == 0 {
        return Err(SelectError::NoRows);
    }
    if k == 0 {
        return Err(SelectError::Param {
            name: "k",
            value: "0".into(),
            why: "must be at least 1",
        });
    }
    if k > points.n || k > points.distinct() {
        return Err(SelectError::TooFewPoints {
            k,
            distinct: points.distinct(),
        });
    }
    let trials = params.local_trials.unwrap_or(2 + (k as f64).ln() as usize);
    let seeds = kmeans_plus_plus(points, k, trials, params.seed);
    let mut centers = Centers::new(k, points.stride);
    for (c, &p) in seeds.iter().enumerate() {
        centers.set(c, points.padded(p));
    }
    Ok(lloyd_hamerly(
        points,
        centers,
        params.max_iter,
        params.tol * points.mean_variance(),
    ))
}

/// Centres, row-major and padded, plus a lane-blocked copy (4 centres per block, one
/// dimension after the other) for scanning many centres at once.
#[derive(Clone)]
pub(crate) struct Centers {
    pub k: usize,
    pub stride: usize,
    pub rows: Vec<f64>,
    blocks: Vec<f64>,
}

impl Centers {
    pub fn new(k: usize, stride: usize) -> Self {
        let nb = k.div_ceil(4);
        Self {
            k,
            stride,
            rows: vec![0.0; k * stride],
            blocks: vec![f64::INFINITY; nb * stride * 4],
        }
    }
    pub fn row(&self, c: usize) -> &[f64] {
        &self.rows[c * self.stride..(c + 1) * self.stride]
    }
    pub fn set(&mut self, c: usize, v: &[f64]) {
        self.rows[c * self.stride..(c + 1) * self.stride].copy_from_slice(v);
        let (b, l) = (c / 4, c % 4);
        for (p, &x) in v.iter().enumerate() {
            self.blocks[(b * self.stride + p) * 4 + l] = x;
        }
    }
}

#[inline(always)]
pub(crate) fn sqdist(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0f64; 4];
    for (x, y) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        for l in 0..4 {
            let t = x[l] - y[l];
            acc[l] += t * t;
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// The nearest and second-nearest centre of `x` (squared distances), by a full scan.
fn nearest_two(x: &[f64], c: &Centers) -> (u32, f64, f64) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU was just checked to support AVX2.
            return unsafe { nearest_two_avx2(x, c) };
        }
    }
    nearest_two_plain(x, c)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn nearest_two_avx2(x: &[f64], c: &Centers) -> (u32, f64, f64) {
    nearest_two_plain(x, c)
}

#[inline(always)]
fn nearest_two_plain(x: &[f64], c: &Centers) -> (u32, f64, f64) {
    let (mut b1, mut b2, mut i1) = (f64::INFINITY, f64::INFINITY, 0u32);
    let s = c.stride;
    for (b, block) in c.blocks.chunks_exact(s * 4).enumerate() {
        let mut acc = [0.0f64; 4];
        for (p, lanes) in block.chunks_exact(4).enumerate() {
            let xp = x[p];
            for l in 0..4 {
                let t = xp - lanes[l];
                acc[l] += t * t;
            }
        }
        for (l, &dd) in acc.iter().enumerate() {
            if dd < b2 {
                if dd < b1 {
                    b2 = b1;
                    b1 = dd;
                    i1 = (b * 4 + l) as u32;
                } else {
                    b2 = dd;
                }
            }
        }
    }
    (i1, b1, b2)
}

const CHUNK: usize = 2048;

fn lloyd_hamerly(points: &Points, mut centers: Centers, max_iter: usize, tol: f64) -> KMeansResult {
    let (n, k, s) = (points.n, centers.k, points.stride);
    let mut labels = vec![0u32; n];
    let mut upper = vec![0.0f64; n];
    let mut lower = vec![0.0f64; n];
    // First assignment: a full scan of every point.
    labels
        .par_chunks_mut(CHUNK)
        .zip(upper.par_chunks_mut(CHUNK))
        .zip(lower.par_chunks_mut(CHUNK))
        .enumerate()
        .for_each(|(ci, ((lab, up), lo))| {
            for j in 0..lab.len() {
                let (a, d1, d2) = nearest_two(points.padded(ci * CHUNK + j), &centers);
                lab[j] = a;
                up[j] = d1.sqrt();
                lo[j] = d2.sqrt();
            }
        });
    let mut strict = false;
    let mut iterations = 0;
    let mut first = true;
    for it in 0..max_iter {
        iterations = it + 1;
        let changed = if first {
            first = false;
            usize::MAX
        } else {
            assign(points, &centers, &mut labels, &mut upper, &mut lower)
        };
        let (new_centers, shift) = update_centers(points, &centers, &labels);
        let shift_tot: f64 = shift.iter().map(|x| x * x).sum();
        // Hamerly's bound update: own centre's move widens the upper bound, the largest
        // move of any other centre narrows the lower one.
        let (mut m1, mut m2, mut mi) = (0.0f64, 0.0f64, usize::MAX);
        for (c, &d) in shift.iter().enumerate() {
            if d > m1 {
                m2 = m1;
                m1 = d;
                mi = c;
            } else if d > m2 {
                m2 = d;
            }
        }
        upper
            .par_iter_mut()
            .zip(lower.par_iter_mut())
            .zip(labels.par_iter())
            .for_each(|((u, l), &a)| {
                *u += shift[a as usize];
                *l -= if a as usize == mi { m2 } else { m1 };
            });
        centers = new_centers;
        if changed == 0 {
            strict = true;
            break;
        }
        if shift_tot <= tol {
            break;
        }
    }
    if !strict {
        assign(points, &centers, &mut labels, &mut upper, &mut lower);
    }
    let inertia: f64 = labels
        .par_chunks(CHUNK)
        .enumerate()
        .map(|(ci, lab)| {
            lab.iter()
                .enumerate()
                .map(|(j, &a)| sqdist(points.padded(ci * CHUNK + j), centers.row(a as usize)))
                .sum::<f64>()
        })
        .collect::<Vec<f64>>()
        .iter()
        .sum();
    let mut out = Vec::with_capacity(k * points.d);
    for c in 0..k {
        out.extend_from_slice(&centers.row(c)[..points.d]);
    }
    debug_assert_eq!(s, centers.stride);
    KMeansResult {
        k,
        d: points.d,
        centers: out,
        labels,
        inertia,
        iterations,
        strict_convergence: strict,
    }
}

/// One bounded assignment step; returns how many labels changed.
fn assign(
    points: &Points,
    centers: &Centers,
    labels: &mut [u32],
    upper: &mut [f64],
    lower: &mut [f64],
) -> usize {
    let k = centers.k;
    // Half the distance from each centre to its nearest other centre.
    let half: Vec<f64> = (0..k)
        .into_par_iter()
        .map(|c| 0.5 * nearest_two(centers.row(c), centers).2.sqrt())
        .collect();
    labels
        .par_chunks_mut(CHUNK)
        .zip(upper.par_chunks_mut(CHUNK))
        .zip(lower.par_chunks_mut(CHUNK))
        .enumerate()
        .map(|(ci, ((lab, up), lo))| {
            let mut changed = 0;
            for j in 0..lab.len() {
                let a = lab[j] as usize;
                let m = half[a].max(lo[j]);
                if up[j] <= m {
                    continue;
                }
                let x = points.padded(ci * CHUNK + j);
                up[j] = sqdist(x, centers.row(a)).sqrt();
                if up[j] <= m {
                    continue;
                }
                let (b, d1, d2) = nearest_two(x, centers);
                if b as usize != a {
                    changed += 1;
                    lab[j] = b;
                }
                up[j] = d1.sqrt();
                lo[j] = d2.sqrt();
            }
            changed
        })
        .sum()
}

/// New centres as cluster means (empty clusters relocated as scikit-learn does) and the
/// distance each centre moved.
fn update_centers(points: &Points, old: &Centers, labels: &[u32]) -> (Centers, Vec<f64>) {
    let (k, s) = (old.k, old.stride);
    let partials: Vec<(Vec<f64>, Vec<usize>)> = labels
        .par_chunks(CHUNK * 4)
        .enumerate()
        .map(|(ci, lab)| {
            let mut sums = vec![0.0f64; k * s];
            let mut counts = vec![0usize; k];
            for (j, &a) in lab.iter().enumerate() {
                let a = a as usize;
                counts[a] += 1;
                let x = points.padded(ci * CHUNK * 4 + j);
                for (t, &v) in sums[a * s..(a + 1) * s].iter_mut().zip(x) {
                    *t += v;
                }
            }
            (sums, counts)
        })
        .collect();
    let mut sums = vec![0.0f64; k * s];
    let mut counts = vec![0usize; k];
    for (ps, pc) in &partials {
        for (t, v) in sums.iter_mut().zip(ps) {
            *t += v;
        }
        for (t, v) in counts.iter_mut().zip(pc) {
            *t += v;
        }
    }
    let empty: Vec<usize> = (0..k).filter(|&c| counts[c] == 0).collect();
    if !empty.is_empty() {
        let dist: Vec<f64> = labels
            .par_iter()
            .enumerate()
            .map(|(i, &a)| sqdist(points.padded(i), old.row(a as usize)))
            .collect();
        let mut far: Vec<usize> = (0..points.n).collect();
        far.sort_by(|&a, &b| dist[b].total_cmp(&dist[a]).then(a.cmp(&b)));
        for (&c, &p) in empty.iter().zip(&far) {
            let from = labels[p] as usize;
            let x = points.padded(p);
            for q in 0..s {
                sums[from * s + q] -= x[q];
                sums[c * s + q] = x[q];
            }
            counts[from] -= 1;
            counts[c] = 1;
        }
    }
    let mut new = Centers::new(k, s);
    let mut shift = vec![0.0f64; k];
    let mut row = vec![0.0f64; s];
    for c in 0..k {
        if counts[c] == 0 {
            // A cluster emptied by the relocation itself keeps its centre.
            row.copy_from_slice(old.row(c));
        } else {
            let inv = counts[c] as f64;
            for q in 0..s {
                row[q] = sums[c * s + q] / inv;
            }
        }
        shift[c] = sqdist(&row, old.row(c)).sqrt();
        new.set(c, &row);
    }
    (new, shift)
}

#[cfg(test)]
#[path = "kmeans_tests.rs"]
mod tests;
