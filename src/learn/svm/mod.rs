//! C-support vector classification: parameters, one-vs-one training over class pairs in
//! parallel, and libsvm's decision rule (each pair votes, the most votes wins, ties go to
//! the lower class index).

pub mod cache;
pub mod kernel;
mod merge;
mod select;
pub mod smo;

use std::collections::BTreeMap;

use rayon::prelude::*;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::{bad, scale::ScaleKind, LearnError};
use kernel::{KernelFn, Rows};

/// Kernel of the SVM.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Kernel {
    Rbf,
    Linear,
}

/// RBF width: scikit-learn's `scale` (1 / (n_features * var(X))), `auto` (1 / n_features,
/// scikit-learn's default when the paper was written) or a value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gamma {
    Scale,
    Auto,
    Value(f64),
}

impl std::str::FromStr for Gamma {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "scale" => Ok(Gamma::Scale),
            "auto" => Ok(Gamma::Auto),
            v => v
                .parse::<f64>()
                .map(Gamma::Value)
                .map_err(|_| format!("gamma {v:?}: expected scale, auto or a number")),
        }
    }
}

impl Serialize for Gamma {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Gamma::Scale => s.serialize_str("scale"),
            Gamma::Auto => s.serialize_str("auto"),
            Gamma::Value(v) => s.serialize_f64(*v),
        }
    }
}

impl<'de> Deserialize<'de> for Gamma {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Num(f64),
            Str(String),
        }
        match Raw::deserialize(d)? {
            Raw::Num(v) => Ok(Gamma::Value(v)),
            Raw::Str(s) => s.parse().map_err(serde::de::Error::custom),
        }
    }
}

/// Every tunable of the SVM.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SvmParams {
    /// Penalty C; default 1.
    pub c: f64,
    /// Default `rbf`.
    pub kernel: Kernel,
    /// Default `auto` (1 / n_features).
    pub gamma: Gamma,
    /// Stopping tolerance on the maximal violating pair; default 1e-3.
    pub tol: f64,
    /// Shrinking heuristic; default true.
    pub shrinking: bool,
    /// Kernel cache per binary problem, MB; default 200 (scikit-learn's `cache_size`).
    pub cache_mb: f64,
    /// `uniform` (default) or `balanced` (n / (n_classes * n_c), as scikit-learn).
    pub class_weight: String,
    /// Per-class multipliers of C by class name, applied after `class_weight`; default none.
    pub class_weights: BTreeMap<String, f64>,
    /// Feature scaling fitted on the training rows; default `standard`.
    pub scale: ScaleKind,
    /// Iteration cap per binary problem; default none (libsvm's max(10^7, 100 l)).
    pub max_iter: Option<u64>,
    /// Each pair's identical rows (the same features and label) solved as one point whose
    /// C is their sum: the same optimum and decision function, far fewer SMO steps where
    /// features repeat (a curve point on one or two features); default true.
    pub merge_identical: bool,
}

impl Default for SvmParams {
    fn default() -> Self {
        Self {
            c: 1.0,
            kernel: Kernel::Rbf,
            gamma: Gamma::Auto,
            tol: 1e-3,
            shrinking: true,
            cache_mb: 200.0,
            class_weight: "uniform".into(),
            class_weights: BTreeMap::new(),
            scale: ScaleKind::Standard,
            max_iter: None,
            merge_identical: true,
        }
    }
}

impl SvmParams {
    // Negated comparisons so that NaN fails too.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn check(&self) -> Result<(), LearnError> {
        if !(self.c > 0.0 && self.c.is_finite()) {
            return Err(bad("svm.c", self.c, "must be a positive number"));
        }
        if let Gamma::Value(g) = self.gamma {
            if !(g > 0.0 && g.is_finite()) {
                return Err(bad("svm.gamma", g, "must be positive"));
            }
        }
        if !(self.tol > 0.0) {
            return Err(bad("svm.tol", self.tol, "must be positive"));
        }
        if !(self.cache_mb > 0.0) {
            return Err(bad("svm.cache_mb", self.cache_mb, "must be positive"));
        }
        if self.class_weight != "uniform" && self.class_weight != "balanced" {
            return Err(bad(
                "svm.class_weight",
                &self.class_weight,
                "expected uniform or balanced",
            ));
        }
        if let Some((k, v)) = self.class_weights.iter().find(|(_, v)| !(**v > 0.0)) {
            return Err(bad(
                "svm.class_weights",
                format!("{k} = {v}"),
                "weights must be positive",
            ));
        }
        Ok(())
    }

    /// The kernel with gamma resolved against the (scaled) training matrix.
    pub fn kernel_fn(&self, x: &[f64], d: usize) -> KernelFn {
        match self.kernel {
            Kernel::Linear => KernelFn::Linear,
            Kernel::Rbf => {
                let gamma = match self.gamma {
                    Gamma::Value(g) => g,
                    Gamma::Auto => 1.0 / d as f64,
                    Gamma::Scale => {
                        let n = x.len() as f64;
                        let mean = x.iter().sum::<f64>() / n;
                        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
                        if var > 0.0 {
                            1.0 / (d as f64 * var)
                        } else {
                            1.0
                        }
                    }
                };
                KernelFn::Rbf {
                    gamma: gamma as f32,
                }
            }
        }
    }
}

/// One pair's decision function over the model's support vectors.
#[derive(Debug, Clone, PartialEq)]
pub struct PairModel {
    pub first: usize,
    pub second: usize,
    /// (support-vector index into the model, alpha_i * y_i), +1 meaning `first`.
    pub coef: Vec<(usize, f32)>,
    pub rho: f64,
    pub iterations: u64,
}

/// A trained one-vs-one C-SVC.
#[derive(Debug, Clone)]
pub struct SvmModel {
    pub n_classes: usize,
    pub kernel: KernelFn,
    pub sv: Rows,
    pub pairs: Vec<PairModel>,
}

/// Each pair's alphas over its rows, from a fit: the starting point of a fit on the same rows
/// and classes with other features (the MRMR curve's nested feature sets).
#[derive(Debug, Clone, PartialEq)]
pub struct WarmStart {
    pairs: Vec<Vec<f64>>,
}

/// Trains on row-major `x` (already scaled) with class indices `y` in `0..n_classes`.
pub fn train(
    x: &[f64],
    d: usize,
    y: &[usize],
    n_classes: usize,
    classes: &[String],
    p: &SvmParams,
) -> Result<SvmModel, LearnError> {
    Ok(train_from(x, d, y, n_classes, classes, p, None)?.0)
}

/// [`train`] from another fit's solution on the same rows, labels and parameters (any
/// features): the optimum is the same as from zero, to the solver's tolerance. Returns the
/// model and its own solution, to start the next fit from.
pub fn train_from(
    x: &[f64],
    d: usize,
    y: &[usize],
    n_classes: usize,
    classes: &[String],
    p: &SvmParams,
    start: Option<&WarmStart>,
) -> Result<(SvmModel, WarmStart), LearnError> {
    p.check()?;
    let k = p.kernel_fn(x, d);
    let n = y.len();
    let mut by_class = vec![Vec::new(); n_classes];
    for (i, &c) in y.iter().enumerate() {
        by_class[c].push(i);
    }
    let mut weight = vec![1.0; n_classes];
    if p.class_weight == "balanced" {
        for c in 0..n_classes {
            if !by_class[c].is_empty() {
                weight[c] = n as f64 / (n_classes as f64 * by_class[c].len() as f64);
            }
        }
    }
    for (name, w) in &p.class_weights {
        let c = classes.iter().position(|c| c == name).ok_or_else(|| {
            bad(
                "svm.class_weights",
                name,
                format!("no such class (classes: {})", classes.join(", ")),
            )
        })?;
        weight[c] *= w;
    }
    let present: Vec<usize> = (0..n_classes)
        .filter(|&c| !by_class[c].is_empty())
        .collect();
    let pairs: Vec<(usize, usize)> = present
        .iter()
        .enumerate()
        .flat_map(|(a, &i)| present[a + 1..].iter().map(move |&j| (i, j)))
        .collect();
    if let Some(w) = start {
        let fits = w.pairs.len() == pairs.len()
            && pairs
                .iter()
                .zip(&w.pairs)
                .all(|(&(a, b), al)| al.len() == by_class[a].len() + by_class[b].len());
        if !fits {
            return Err(bad(
                "svm warm start",
                "another problem",
                "a warm start needs the same rows and classes",
            ));
        }
    }
    let cache_bytes = (p.cache_mb * 1024.0 * 1024.0) as usize;
    type Solved = (usize, usize, Vec<usize>, smo::BinarySolution, Vec<i8>);
    let solved: Vec<Solved> = pairs
        .par_iter()
        .enumerate()
        .map(|(t, &(a, b))| {
            let idx: Vec<usize> = by_class[a].iter().chain(&by_class[b]).copied().collect();
            let mut rows = Vec::with_capacity(idx.len() * d);
            for &i in &idx {
                rows.extend(x[i * d..(i + 1) * d].iter().map(|&v| v as f32));
            }
            let yy: Vec<i8> = idx
                .iter()
                .map(|&i| if y[i] == a { 1 } else { -1 })
                .collect();
            let cc: Vec<f64> = yy
                .iter()
                .map(|&s| p.c * if s == 1 { weight[a] } else { weight[b] })
                .collect();
            let start = start.map(|w| w.pairs[t].as_slice());
            let solve = |rows: Vec<f32>, yy: &[i8], cc: &[f64], start: Option<&[f64]>| {
                smo::solve(
                    Rows::new(rows, d),
                    yy,
                    cc,
                    k,
                    p.tol,
                    p.shrinking,
                    cache_bytes,
                    p.max_iter,
                    start,
                )
            };
            let merged = p
                .merge_identical
                .then(|| merge::Merged::of(&rows, d, &yy, &cc));
            let sol = match merged.flatten() {
                None => solve(rows, &yy, &cc, start),
                Some(mut m) => {
                    let start = start.map(|a| m.gather(a, &cc));
                    let rows = std::mem::take(&mut m.rows);
                    let mut sol = solve(rows, &m.y, &m.c, start.as_deref());
                    sol.alpha = m.scatter(&sol.alpha, &cc);
                    sol
                }
            };
            (a, b, idx, sol, yy)
        })
        .collect();
    // Union of support vectors, in row order.
    let mut sv_of_row: BTreeMap<usize, usize> = BTreeMap::new();
    for (_, _, idx, sol, _) in &solved {
        for (t, &i) in idx.iter().enumerate() {
            if sol.alpha[t] > 0.0 {
                sv_of_row.insert(i, 0);
            }
        }
    }
    let mut svx = Vec::with_capacity(sv_of_row.len() * d);
    for (s, (row, slot)) in sv_of_row.iter_mut().enumerate() {
        *slot = s;
        svx.extend(x[*row * d..(*row + 1) * d].iter().map(|&v| v as f32));
    }
    let warm = WarmStart {
        pairs: solved.iter().map(|s| s.3.alpha.clone()).collect(),
    };
    let pairs = solved
        .into_iter()
        .map(|(a, b, idx, sol, yy)| PairModel {
            first: a,
            second: b,
            coef: idx
                .iter()
                .enumerate()
                .filter(|(t, _)| sol.alpha[*t] > 0.0)
                .map(|(t, i)| (sv_of_row[i], (sol.alpha[t] * yy[t] as f64) as f32))
                .collect(),
            rho: sol.rho,
            iterations: sol.iterations,
        })
        .collect();
    Ok((
        SvmModel {
            n_classes,
            kernel: k,
            sv: Rows::new(svx, d),
            pairs,
        },
        warm,
    ))
}

impl SvmModel {
    pub fn n_support(&self) -> usize {
        self.sv.len()
    }

    /// Decision values of each pair for one (scaled) row, in pair order.
    pub fn decision_values(&self, row: &[f64]) -> Vec<f64> {
        let q: Vec<f32> = row.iter().map(|&v| v as f32).collect();
        let mut kv = vec![0f32; self.sv.len()];
        self.kvalues(&q, &mut kv);
        self.pairs
            .iter()
            .map(|p| {
                p.coef
                    .iter()
                    .map(|&(s, a)| a as f64 * kv[s] as f64)
                    .sum::<f64>()
                    - p.rho
            })
            .collect()
    }

    fn kvalues(&self, q: &[f32], kv: &mut [f32]) {
        let qn = q.iter().map(|v| v * v).sum();
        self.sv.against(self.kernel, q, qn, 0, kv);
    }

    /// libsvm's vote: a positive decision value votes for the pair's first class.
    pub fn predict(&self, x: &[f64], n_rows: usize) -> Vec<usize> {
        let d = self.sv.d;
        let _ = n_rows;
        x.par_chunks(d)
            .map_init(
                || {
                    (
                        vec![0f32; self.sv.len()],
                        vec![0f32; d],
                        vec![0u32; self.n_classes],
                    )
                },
                |(kv, q, votes), row| {
                    for (a, &b) in q.iter_mut().zip(row) {
                        *a = b as f32;
                    }
                    self.kvalues(q, kv);
                    votes.iter_mut().for_each(|v| *v = 0);
                    for p in &self.pairs {
                        let s: f64 = p
                            .coef
                            .iter()
                            .map(|&(s, a)| a as f64 * kv[s] as f64)
                            .sum::<f64>()
                            - p.rho;
                        votes[if s > 0.0 { p.first } else { p.second }] += 1;
                    }
                    let mut best = 0;
                    for c in 1..self.n_classes {
                        if votes[c] > votes[best] {
                            best = c;
                        }
                    }
                    best
                },
            )
            .collect()
    }
}

#[cfg(test)]
mod tests;
