//! Cross-validation folds: the paper's stratified k-fold (each class split into k equal
//! parts, the remainder let aside), standard stratified k-fold (every row used, as
//! scikit-learn's `StratifiedKFold`), group k-fold and leave-one-group-out. All seeded.

use std::collections::BTreeMap;

use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::LearnError;

/// How rows are dealt into folds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum FoldKind {
    /// Each class shuffled and cut into k parts of `floor(n_c / k)` rows; the `n_c mod k`
    /// rows left over are let aside (in no fold). Fold j tests part j of every class.
    #[default]
    Paper,
    /// Every row used; per fold, each class gets `n_c / k` or one more (scikit-learn's
    /// `StratifiedKFold(shuffle=True)` allocation).
    Stratified,
    /// Whole groups per fold, largest groups first into the lightest fold (scikit-learn's
    /// `GroupKFold`); needs a group column.
    GroupKfold,
    /// One fold per group (k is the number of groups); groups ordered numerically when all
    /// are integers, else by name. With a column of fold numbers this replays given folds.
    LeaveOneGroupOut,
}

impl FoldKind {
    pub fn as_str(self) -> &'static str {
        match self {
            FoldKind::Paper => "paper",
            FoldKind::Stratified => "stratified",
            FoldKind::GroupKfold => "group_kfold",
            FoldKind::LeaveOneGroupOut => "leave_one_group_out",
        }
    }
}

/// Which folds to make.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FoldSpec {
    /// Default `paper`.
    pub kind: FoldKind,
    /// Number of folds; default 10 (ignored by `leave_one_group_out`).
    pub k: usize,
    /// Cap on training rows per fold, 0 for none (default): a seeded subsample keeping
    /// each class's share (at least one row of each class present).
    pub max_train: usize,
}

impl Default for FoldSpec {
    fn default() -> Self {
        Self {
            kind: FoldKind::Paper,
            k: 10,
            max_train: 0,
        }
    }
}

impl FoldSpec {
    pub fn check(&self) -> Result<(), LearnError> {
        if self.kind != FoldKind::LeaveOneGroupOut && self.k < 2 {
            return Err(super::bad("folds.k", self.k, "need at least 2 folds"));
        }
        Ok(())
    }
}

/// One train/test split, row indices ascending.
#[derive(Debug, Clone, PartialEq)]
pub struct Fold {
    pub train: Vec<usize>,
    pub test: Vec<usize>,
}

/// All folds plus the rows in no fold.
#[derive(Debug, Clone, PartialEq)]
pub struct Folds {
    pub folds: Vec<Fold>,
    pub let_aside: Vec<usize>,
    /// For grouped folds, the group(s) tested by each fold.
    pub test_groups: Vec<Vec<String>>,
}

/// Makes folds for class indices `y` (and groups for the grouped kinds).
pub fn make_folds(
    y: &[usize],
    n_classes: usize,
    groups: Option<&[String]>,
    spec: &FoldSpec,
    seed: u64,
) -> Result<Folds, LearnError> {
    spec.check()?;
    let n = y.len();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut fold_of: Vec<Option<usize>> = vec![None; n];
    let mut test_groups = Vec::new();
    let k = match spec.kind {
        FoldKind::Paper | FoldKind::Stratified => {
            let per_class = class_indices(y, n_classes);
            for (c, idx) in per_class.iter().enumerate() {
                if idx.len() < spec.k {
                    return Err(LearnError::Fold(format!(
                        "class {c} has {} rows, fewer than {} folds",
                        idx.len(),
                        spec.k
                    )));
                }
            }
            let alloc = match spec.kind {
                FoldKind::Paper => per_class
                    .iter()
                    .map(|idx| vec![idx.len() / spec.k; spec.k])
                    .collect::<Vec<_>>(),
                _ => stratified_allocation(
                    &per_class.iter().map(Vec::len).collect::<Vec<_>>(),
                    spec.k,
                ),
            };
            for (idx, counts) in per_class.iter().zip(&alloc) {
                let mut idx = idx.clone();
                idx.shuffle(&mut rng);
                let mut at = 0;
                for (f, &m) in counts.iter().enumerate() {
                    for &i in &idx[at..at + m] {
                        fold_of[i] = Some(f);
                    }
                    at += m;
                }
            }
            spec.k
        }
        FoldKind::GroupKfold | FoldKind::LeaveOneGroupOut => {
            let groups = groups.ok_or_else(|| {
                LearnError::Fold(format!("{} folds need a group column", spec.kind.as_str()))
            })?;
            let mut members: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
            for (i, g) in groups.iter().enumerate() {
                members.entry(g.as_str()).or_default().push(i);
            }
            let mut names: Vec<&str> = members.keys().copied().collect();
            if spec.kind == FoldKind::LeaveOneGroupOut {
                if names.iter().all(|s| s.parse::<i64>().is_ok()) {
                    names.sort_by_key(|s| s.parse::<i64>().unwrap());
                }
                if names.len() < 2 {
                    return Err(LearnError::Fold(format!(
                        "leave-one-group-out needs at least 2 groups, found {}",
                        names.len()
                    )));
                }
                for (f, g) in names.iter().enumerate() {
                    for &i in &members[g] {
                        fold_of[i] = Some(f);
                    }
                    test_groups.push(vec![g.to_string()]);
                }
                names.len()
            } else {
                if names.len() < spec.k {
                    return Err(LearnError::Fold(format!(
                        "{} groups, fewer than {} folds",
                        names.len(),
                        spec.k
                    )));
                }
                names.sort_by(|a, b| members[b].len().cmp(&members[a].len()).then(a.cmp(b)));
                let mut load = vec![0usize; spec.k];
                test_groups = vec![Vec::new(); spec.k];
                for g in names {
                    let f = (0..spec.k).min_by_key(|&f| (load[f], f)).unwrap();
                    load[f] += members[g].len();
                    test_groups[f].push(g.to_string());
                    for &i in &members[g] {
                        fold_of[i] = Some(f);
                    }
                }
                for t in &mut test_groups {
                    t.sort();
                }
                spec.k
            }
        }
    };
    let mut folds = vec![
        Fold {
            train: Vec::new(),
            test: Vec::new()
        };
        k
    ];
    let mut let_aside = Vec::new();
    for (i, f) in fold_of.iter().enumerate() {
        match f {
            None => let_aside.push(i),
            Some(f) => {
                for (g, fold) in folds.iter_mut().enumerate() {
                    if g == *f {
                        fold.test.push(i);
                    } else {
                        fold.train.push(i);
                    }
                }
            }
        }
    }
    if spec.max_train > 0 {
        for fold in &mut folds {
            cap_train(&mut fold.train, y, n_classes, spec.max_train, &mut rng);
        }
    }
    Ok(Folds {
        folds,
        let_aside,
        test_groups,
    })
}

/// Keeps at most `max` of `train`, each class in proportion (at least one row per class).
fn cap_train(
    train: &mut Vec<usize>,
    y: &[usize],
    n_classes: usize,
    max: usize,
    rng: &mut ChaCha8Rng,
) {
    let n = train.len();
    if n <= max {
        return;
    }
    let mut per = class_indices(&train.iter().map(|&i| y[i]).collect::<Vec<_>>(), n_classes);
    let mut keep = Vec::with_capacity(max);
    for idx in &mut per {
        if idx.is_empty() {
            continue;
        }
        idx.shuffle(rng);
        let m = ((idx.len() * max) / n).max(1);
        keep.extend(idx[..m].iter().map(|&t| train[t]));
    }
    keep.sort_unstable();
    *train = keep;
}

fn class_indices(y: &[usize], n_classes: usize) -> Vec<Vec<usize>> {
    let mut v = vec![Vec::new(); n_classes];
    for (i, &c) in y.iter().enumerate() {
        v[c].push(i);
    }
    v
}

/// Rows of each class per fold for the standard stratified split: the labels sorted by
/// class and dealt round-robin into the k folds (so fold sizes differ by at most one).
/// Returns `alloc[class][fold]`.
pub fn stratified_allocation(class_counts: &[usize], k: usize) -> Vec<Vec<usize>> {
    let mut alloc = vec![vec![0; k]; class_counts.len()];
    let mut pos = 0usize;
    for (c, &n) in class_counts.iter().enumerate() {
        for m in 0..n {
            alloc[c][(pos + m) % k] += 1;
        }
        pos += n;
    }
    alloc
}

/// Train/test/let-aside sizes of one fold, from class counts alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct FoldSize {
    pub train: usize,
    pub test: usize,
    pub let_aside: usize,
}

/// Fold sizes the paper rule gives: every fold tests `sum floor(n_c/k)` rows, trains on
/// `(k-1)` times that, and `sum (n_c mod k)` rows are let aside.
pub fn paper_fold_sizes(class_counts: &[usize], k: usize) -> FoldSize {
    let test: usize = class_counts.iter().map(|&n| n / k).sum();
    let let_aside = class_counts.iter().map(|&n| n % k).sum();
    FoldSize {
        train: (k - 1) * test,
        test,
        let_aside,
    }
}

/// Fold sizes of the standard stratified split, fold by fold.
pub fn stratified_fold_sizes(class_counts: &[usize], k: usize) -> Vec<FoldSize> {
    let alloc = stratified_allocation(class_counts, k);
    let total: usize = class_counts.iter().sum();
    (0..k)
        .map(|f| {
            let test = alloc.iter().map(|a| a[f]).sum::<usize>();
            FoldSize {
                train: total - test,
                test,
                let_aside: 0,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(counts: &[usize]) -> Vec<usize> {
        counts
            .iter()
            .enumerate()
            .flat_map(|(c, &n)| std::iter::repeat_n(c, n))
            .collect()
    }

    #[test]
    fn paper_rule_arithmetic() {
        // 23, 17, 40 rows, k = 10: parts of 2, 1, 4 rows; 3 + 7 + 0 let aside.
        let counts = [23, 17, 40];
        assert_eq!(
            paper_fold_sizes(&counts, 10),
            FoldSize {
                train: 63,
                test: 7,
                let_aside: 10
            }
        );
        let f = make_folds(&labels(&counts), 3, None, &FoldSpec::default(), 7).unwrap();
        assert_eq!(f.let_aside.len(), 10);
        for fold in &f.folds {
            assert_eq!((fold.train.len(), fold.test.len()), (63, 7));
            let y = labels(&counts);
            let per: Vec<usize> = (0..3)
                .map(|c| fold.test.iter().filter(|&&i| y[i] == c).count())
                .collect();
            assert_eq!(per, [2, 1, 4]);
        }
        // The tests partition the used rows.
        let mut all: Vec<usize> = f
            .folds
            .iter()
            .flat_map(|x| x.test.clone())
            .chain(f.let_aside.clone())
            .collect();
        all.sort();
        assert_eq!(all, (0..80).collect::<Vec<_>>());
        // The per-class remainder is at most k - 1 rows per class: with the paper's five
        // classes and k = 10 at most 45 rows, so it cannot be the paper's 2,321.
        assert!(paper_fold_sizes(&[9, 19, 29, 39, 49], 10).let_aside == 45);
    }

    #[test]
    fn paper_numbers_follow_near_equal_folds_of_the_rows_kept() {
        // 158,200 frames, 2,321 let aside: the 155,879 kept cut into 10 near-equal folds are
        // 9 folds of 15,588 and one of 15,587; that last one leaves 140,292 for training,
        // the paper's pair. The class counts here are illustrative (only totals matter).
        let kept = [27_401, 40_118, 3_977, 30_112, 54_271];
        assert_eq!(kept.iter().sum::<usize>(), 158_200 - 2_321);
        let sizes = stratified_fold_sizes(&kept, 10);
        assert_eq!(sizes.iter().filter(|s| s.test == 15_588).count(), 9);
        let last = sizes.iter().find(|s| s.test == 15_587).unwrap();
        assert_eq!(last.train, 140_292);
        // Second experiment: 124,282 frames, nothing let aside; 2 folds of 12,429, 8 of 12,428.
        let three = [27_401, 8_000, 88_881];
        assert_eq!(three.iter().sum::<usize>(), 124_282);
        let sizes = stratified_fold_sizes(&three, 10);
        assert_eq!(sizes.iter().filter(|s| s.test == 12_429).count(), 2);
        assert!(sizes
            .iter()
            .filter(|s| s.test == 12_428)
            .all(|s| s.train == 111_854));
        // Equal parts would make train exactly 9 x test; the paper's 140,292 is 9 x 15,588,
        // not 9 x 15,587, which is why its pair comes from unequal folds.
        assert_eq!(140_292 % 9, 0);
        assert_ne!(140_292 / 9, 15_587);
    }

    #[test]
    fn stratified_uses_every_row_and_balances_classes() {
        let counts = [23, 17, 40];
        let y = labels(&counts);
        let spec = FoldSpec {
            kind: FoldKind::Stratified,
            k: 10,
            max_train: 0,
        };
        let f = make_folds(&y, 3, None, &spec, 1).unwrap();
        assert!(f.let_aside.is_empty());
        let mut seen = vec![0; 80];
        for fold in &f.folds {
            assert!(fold.test.len() == 8);
            assert_eq!(fold.train.len() + fold.test.len(), 80);
            for &i in &fold.test {
                seen[i] += 1;
            }
            let c0 = fold.test.iter().filter(|&&i| y[i] == 0).count();
            assert!(c0 == 2 || c0 == 3);
        }
        assert!(seen.iter().all(|&s| s == 1));
        // A training cap keeps class shares: 72 rows -> 20 of them, 23:17:40 scaled down.
        let capped = make_folds(
            &y,
            3,
            None,
            &FoldSpec {
                max_train: 20,
                ..spec.clone()
            },
            1,
        )
        .unwrap();
        for (a, b) in capped.folds.iter().zip(&f.folds) {
            assert!(
                a.train.len() <= 20 && a.train.len() >= 17,
                "{}",
                a.train.len()
            );
            assert!(a.train.iter().all(|i| b.train.contains(i)));
            assert_eq!(a.test, b.test);
        }
        // Seeded: same seed same folds, another seed other folds.
        assert_eq!(make_folds(&y, 3, None, &spec, 1).unwrap(), f);
        assert_ne!(make_folds(&y, 3, None, &spec, 2).unwrap(), f);
        let e = make_folds(&labels(&[5, 30]), 2, None, &spec, 0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("5 rows") && e.contains("10 folds"), "{e}");
    }

    #[test]
    fn grouped_folds_keep_groups_whole() {
        let g: Vec<String> = ["a", "a", "a", "b", "b", "c", "d", "d", "d", "d"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let y = vec![0, 1, 0, 1, 0, 1, 0, 1, 0, 1];
        let spec = FoldSpec {
            kind: FoldKind::GroupKfold,
            k: 2,
            max_train: 0,
        };
        let f = make_folds(&y, 2, Some(&g), &spec, 0).unwrap();
        // d (4) -> fold 0, a (3) -> fold 1, b (2) -> fold 1 (3 < 4)? no: loads 4,3 -> b to 1 -> 4,5; c -> 0.
        assert_eq!(
            f.test_groups,
            vec![
                vec!["c".to_string(), "d".into()],
                vec!["a".into(), "b".into()]
            ]
        );
        assert_eq!(f.folds[0].test, vec![5, 6, 7, 8, 9]);
        let spec = FoldSpec {
            kind: FoldKind::LeaveOneGroupOut,
            k: 0,
            max_train: 0,
        };
        let f = make_folds(&y, 2, Some(&g), &spec, 0).unwrap();
        assert_eq!(f.folds.len(), 4);
        assert_eq!(f.folds[1].test, vec![3, 4]);
        assert_eq!(f.folds[1].train.len(), 8);
        let nums: Vec<String> = ["10", "2", "2", "10"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let f = make_folds(&[0, 1, 0, 1], 2, Some(&nums), &spec, 0).unwrap();
        assert_eq!(
            f.test_groups,
            vec![vec!["2".to_string()], vec!["10".to_string()]]
        );
        assert!(make_folds(&y, 2, None, &spec, 0).is_err());
    }
}
