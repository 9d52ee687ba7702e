//! Minimum-redundancy maximum-relevance ranking (Peng, Long & Ding 2005).
//!
//! * `Mid` / `Miq`: relevance I(feature; class) and redundancy the mean I(feature; s) over
//!   the features s already selected, in bits on discretised values; MID scores
//!   relevance − redundancy, MIQ relevance / (redundancy + 0.0001). This is Peng's `mrmr`
//!   program step for step: discretisation ([`super::discretize`]), the relevance order of
//!   his quicksort (so ties fall as his program breaks them), the first feature the most
//!   relevant, the later ones searched only among the `pool` most relevant features (his
//!   program: 500; pymrmr: 5000), a strictly greater score needed to displace the earlier
//!   candidate in that order.
//! * `Fcd` / `Fcq`: relevance the one-way ANOVA F statistic, redundancy the mean absolute
//!   Pearson correlation with the selected features (see [`super::ftest`]).

use std::fmt;
use std::str::FromStr;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::bitcount::BitVar;
use super::discretize::{dense_codes, discretize, is_discrete};
use super::mutual_info::mi_bits;
use super::peng_sort::peng_order;
use super::{check_columns, ftest, SelectError};

/// The selection criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Mutual information difference: relevance − mean redundancy.
    Mid,
    /// Mutual information quotient: relevance / (mean redundancy + 0.0001).
    Miq,
    /// F-test correlation difference: F − mean |r|.
    Fcd,
    /// F-test correlation quotient: F / mean |r| (floored), as `mrmr_selection` computes it.
    Fcq,
}

impl Method {
    pub fn is_mutual_info(self) -> bool {
        matches!(self, Method::Mid | Method::Miq)
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Method::Mid => "mid",
            Method::Miq => "miq",
            Method::Fcd => "fcd",
            Method::Fcq => "fcq",
        })
    }
}

impl FromStr for Method {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.to_ascii_lowercase().as_str() {
            "mid" => Ok(Method::Mid),
            "miq" => Ok(Method::Miq),
            "fcd" => Ok(Method::Fcd),
            "fcq" => Ok(Method::Fcq),
            _ => Err(format!(
                "unknown MRMR method {s:?}: expected mid, miq, fcd or fcq"
            )),
        }
    }
}

/// Tunables of the ranking.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MrmrParams {
    /// MID/MIQ discretisation threshold t, in standard deviations: a z-score above t is +1,
    /// below −t is −1, else 0 (Peng's `-t`). `None`: the data is already discrete (values
    /// are cut to integers). Default `Some(1.0)`, the value of Peng's examples.
    pub threshold: Option<f64>,
    /// MID/MIQ candidate pool: features after the first are chosen among the `pool` most
    /// relevant (Peng's program: 500, pymrmr: 5000); `None` considers every feature.
    /// Default `Some(500)`. The number of features returned is at most the pool size.
    pub pool: Option<usize>,
    /// MID/MIQ: a column whose values are all integers, with at most 256 distinct values
    /// (already discrete data, such as Peng's −2/0/2 samples), is used as it is, as pymrmr
    /// does; only the other columns are cut at ±`threshold` sd. Default false (every column
    /// follows `threshold`); `engage mrmr` turns it on unless a threshold is given.
    pub detect_discrete: bool,
}

impl Default for MrmrParams {
    fn default() -> Self {
        Self {
            threshold: Some(1.0),
            pool: Some(500),
            detect_discrete: false,
        }
    }
}

impl MrmrParams {
    /// Parameters for already-discrete data (no threshold), pool as default.
    pub fn discrete() -> Self {
        Self {
            threshold: None,
            ..Self::default()
        }
    }

    pub fn check(&self) -> Result<(), SelectError> {
        if let Some(t) = self.threshold {
            if !t.is_finite() || t < 0.0 {
                return Err(SelectError::Param {
                    name: "threshold",
                    value: t.to_string(),
                    why: "must be a finite number >= 0",
                });
            }
        }
        if self.pool == Some(0) {
            return Err(SelectError::Param {
                name: "pool",
                value: "0".into(),
                why: "must be at least 1 (or none for all features)",
            });
        }
        Ok(())
    }
}

/// One selected feature, in selection order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Ranked {
    pub name: String,
    /// Index of the feature in the input columns.
    pub index: usize,
    /// The criterion's score when the feature was selected (the first: its relevance).
    pub score: f64,
    /// Bits of mutual information with the class (MID/MIQ) or the F statistic (FCD/FCQ).
    pub relevance: f64,
    /// Mean redundancy with the features selected before it (0 for the first).
    pub redundancy: f64,
}

/// Ranks up to `k` features of `columns` (one slice per feature, all as long as `classes`)
/// by `method`. Returns them in selection order. Fewer than `k` come back when there are
/// fewer features, when the MID/MIQ pool is smaller, or for FCD/FCQ when fewer features
/// have a positive F statistic (they are left out, as `mrmr_selection` does).
pub fn rank<N: AsRef<str>>(
    columns: &[&[f64]],
    names: &[N],
    classes: &[usize],
    method: Method,
    k: usize,
    params: &MrmrParams,
) -> Result<Vec<Ranked>, SelectError> {
    params.check()?;
    let names: Vec<String> = names.iter().map(|n| n.as_ref().to_string()).collect();
    check_columns(columns, &names, classes.len())?;
    let mut distinct: Vec<usize> = classes.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    if distinct.len() < 2 {
        return Err(SelectError::Class {
            column: "class".into(),
            detail: format!(
                "{} distinct class(es); ranking needs at least 2",
                distinct.len()
            ),
        });
    }
    let picks = match method {
        Method::Mid | Method::Miq => rank_mutual_info(columns, &names, classes, method, k, params)?,
        Method::Fcd | Method::Fcq => ftest::rank_f(columns, classes, method == Method::Fcq, k),
    };
    Ok(picks
        .into_iter()
        .map(|p| Ranked {
            name: names[p.index].clone(),
            index: p.index,
            score: p.score,
            relevance: p.relevance,
            redundancy: p.redundancy,
        })
        .collect())
}

/// A selection before names are attached.
pub(crate) struct Pick {
    pub index: usize,
    pub score: f64,
    pub relevance: f64,
    pub redundancy: f64,
}

fn rank_mutual_info(
    columns: &[&[f64]],
    names: &[String],
    classes: &[usize],
    method: Method,
    k: usize,
    params: &MrmrParams,
) -> Result<Vec<Pick>, SelectError> {
    let vars: Vec<BitVar> = columns
        .par_iter()
        .zip(names.par_iter())
        .map(|(c, n)| {
            let t = if params.detect_discrete && is_discrete(c) {
                None
            } else {
                params.threshold
            };
            discretize(c, t, n).map(|d| BitVar::new(d.codes, d.states))
        })
        .collect::<Result<_, _>>()?;
    let class_levels: Vec<i64> = classes.iter().map(|&c| c as i64).collect();
    let (class_codes, class_states) = dense_codes(&class_levels, "class")?;
    let class = BitVar::new(class_codes, class_states);
    Ok(select_mutual_info(&class, &vars, method, k, params.pool))
}

/// The selection loop of Peng's program on discretised variables.
pub(crate) fn select_mutual_info(
    class: &BitVar,
    vars: &[BitVar],
    method: Method,
    k: usize,
    pool: Option<usize>,
) -> Vec<Pick> {
    let nf = vars.len();
    // calMutualInfo(data, 0, i): the class is the first variable.
    let relevance: Vec<f64> = vars.par_iter().map(|v| mi_bits(class, v)).collect();
    let keys: Vec<f32> = relevance.iter().map(|&r| (-r) as f32).collect();
    let order = peng_order(&keys);
    let pool_len = pool.unwrap_or(nf).min(nf);
    let k = k.min(pool_len);
    if k == 0 {
        return Vec::new();
    }
    let pool = &order[..pool_len];
    let first = pool[0];
    let mut picks = vec![Pick {
        index: first,
        score: relevance[first],
        relevance: relevance[first],
        redundancy: 0.0,
    }];
    let mut selected = vec![false; nf];
    selected[first] = true;
    // Running sums of I(selected_j; candidate) in selection order, as the program adds them.
    let mut red_sum = vec![0.0f64; pool_len];
    for step in 1..k {
        let last = picks[step - 1].index;
        red_sum
            .par_iter_mut()
            .zip(pool.par_iter())
            .for_each(|(s, &c)| {
                if !selected[c] {
                    *s += mi_bits(&vars[last], &vars[c]);
                }
            });
        let mut best: Option<(f64, usize, f64)> = None;
        for (p, &c) in pool.iter().enumerate() {
            if selected[c] {
                continue;
            }
            let red = red_sum[p] / step as f64;
            let score = match method {
                Method::Miq => relevance[c] / (red + 0.0001),
                _ => relevance[c] - red,
            };
            if best.is_none_or(|(b, _, _)| score > b) {
                best = Some((score, c, red));
            }
        }
        let (score, c, red) = best.expect("pool larger than k");
        selected[c] = true;
        picks.push(Pick {
            index: c,
            score,
            relevance: relevance[c],
            redundancy: red,
        });
    }
    picks
}

#[cfg(test)]
#[path = "mrmr_tests.rs"]
mod tests;
