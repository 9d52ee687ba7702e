//! Cross-validation: trains a model on each fold's training rows (scaling fitted there),
//! predicts its test rows, and gathers a serialisable report with every number (fold sizes,
//! rows let aside, per-fold and pooled confusion matrices and metrics, mean +- sd across
//! folds, timings, the configuration). Folds run in parallel; single folds run alone and
//! their partial reports merge into the same report as a full run.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::dataset::Dataset;
use super::folds::{make_folds, Fold, FoldSize, FoldSpec, Folds};
use super::metrics::{confusion, MeanSd, Metrics};
use super::mlp::{self, MlpParams};
use super::scale::{ScaleKind, Scaler};
use super::svm::{self, SvmParams};
use super::LearnError;

/// The classifier and its parameters (`kind = "svm"` or `"mlp"` in TOML).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ModelSpec {
    Svm(SvmParams),
    Mlp(MlpParams),
}

impl ModelSpec {
    pub fn check(&self) -> Result<(), LearnError> {
        match self {
            ModelSpec::Svm(p) => p.check(),
            ModelSpec::Mlp(p) => p.check(),
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            ModelSpec::Svm(_) => "svm",
            ModelSpec::Mlp(_) => "mlp",
        }
    }

    fn scale(&self) -> ScaleKind {
        match self {
            ModelSpec::Svm(p) => p.scale,
            ModelSpec::Mlp(p) => p.scale,
        }
    }
}

/// What was run, kept in the report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CvConfig {
    pub model: ModelSpec,
    pub folds: FoldSpec,
    pub seed: u64,
    pub n_rows: usize,
    pub features: Vec<String>,
    pub classes: Vec<String>,
    pub class_counts: Vec<usize>,
    /// Free-form provenance (input path, label map, feature set) set by the caller.
    pub source: std::collections::BTreeMap<String, String>,
}

/// One fold's outcome.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FoldResult {
    pub fold: usize,
    pub train_size: usize,
    pub test_size: usize,
    /// Groups tested by this fold (grouped folds only).
    pub test_groups: Vec<String>,
    pub train_seconds: f64,
    pub predict_seconds: f64,
    /// SVM: distinct support vectors.
    pub n_support: Option<usize>,
    /// SVM with the RBF kernel: the gamma value that ran (`auto` and `scale` resolved on
    /// this fold's scaled training rows).
    #[serde(default)]
    pub gamma: Option<f64>,
    /// SVM: SMO iterations summed over the one-vs-one problems.
    #[serde(default)]
    pub smo_iterations: Option<u64>,
    /// SVM: started from the previous curve point's solution on the same fold.
    #[serde(default)]
    pub warm_start: bool,
    /// MLP: epochs run.
    pub epochs_run: Option<usize>,
    pub metrics: Metrics,
}

/// A class's scores as mean +- sd over folds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClassAcross {
    pub class: String,
    pub precision: MeanSd,
    pub recall: MeanSd,
    pub f1: MeanSd,
}

/// Scores as mean +- sample sd over the folds run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Across {
    pub accuracy: MeanSd,
    pub kappa: MeanSd,
    pub macro_f1: MeanSd,
    pub per_class: Vec<ClassAcross>,
}

/// Everything a cross-validation run measured.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CvReport {
    pub engage_version: String,
    pub config: CvConfig,
    pub n_folds: usize,
    /// True when every fold is in `folds` (false for a `--fold i` part).
    pub complete: bool,
    /// Rows in no fold (the paper rule's remainders).
    pub let_aside: usize,
    /// Sizes of every fold of the split, run or not.
    pub fold_sizes: Vec<FoldSize>,
    /// Pooled accuracy (same as `pooled.accuracy`).
    pub accuracy: f64,
    /// Metrics of the summed confusion matrix over the folds run.
    pub pooled: Metrics,
    pub across_folds: Across,
    pub folds: Vec<FoldResult>,
    /// Wall time of the run (summed over parts when merged).
    pub wall_seconds: f64,
}

/// Out-of-fold predictions: `pred[i]` for row i, `None` for rows let aside.
#[derive(Debug, Clone, PartialEq)]
pub struct OofPredictions {
    pub pred: Vec<Option<usize>>,
    pub fold: Vec<Option<usize>>,
}

/// Runs every fold. `on_fold(i)` is called as fold i finishes (from worker threads).
pub fn cross_validate(
    data: &Dataset,
    model: &ModelSpec,
    folds: &FoldSpec,
    seed: u64,
    on_fold: &(dyn Fn(usize) + Sync),
) -> Result<CvReport, LearnError> {
    Ok(run(data, model, folds, seed, None, on_fold)?.0)
}

/// Runs only fold `fold` (0-based) and returns a partial report for [`merge_reports`].
pub fn cross_validate_fold(
    data: &Dataset,
    model: &ModelSpec,
    folds: &FoldSpec,
    seed: u64,
    fold: usize,
) -> Result<CvReport, LearnError> {
    Ok(run(data, model, folds, seed, Some(fold), &|_| {})?.0)
}

/// Runs every fold and also returns each row's out-of-fold prediction.
pub fn cross_validate_with_predictions(
    data: &Dataset,
    model: &ModelSpec,
    folds: &FoldSpec,
    seed: u64,
    on_fold: &(dyn Fn(usize) + Sync),
) -> Result<(CvReport, OofPredictions), LearnError> {
    run(data, model, folds, seed, None, on_fold)
}

/// The folds a run would use, for callers that want the split itself.
pub fn split(data: &Dataset, folds: &FoldSpec, seed: u64) -> Result<Folds, LearnError> {
    folds.check()?;
    if matches!(
        folds.kind,
        super::FoldKind::Paper | super::FoldKind::Stratified
    ) {
        data.check_folds(folds.k)?;
    }
    make_folds(
        &data.y,
        data.n_classes(),
        data.groups.as_deref(),
        folds,
        seed,
    )
}

fn run(
    data: &Dataset,
    model: &ModelSpec,
    spec: &FoldSpec,
    seed: u64,
    only: Option<usize>,
    on_fold: &(dyn Fn(usize) + Sync),
) -> Result<(CvReport, OofPredictions), LearnError> {
    let Some(f) = only else {
        let job = super::schedule::CvJob {
            data,
            model: model.clone(),
            folds: spec.clone(),
            seed,
            warm_from: None,
        };
        let mut out = super::schedule::cross_validate_many(&[job], &|done| on_fold(done.fold))?;
        return Ok(out.remove(0));
    };
    let start = Instant::now();
    let folds = prepare(data, model, spec, seed)?;
    let k = folds.folds.len();
    if f >= k {
        return Err(super::bad(
            "fold",
            f,
            format!("the split has folds 0..{}", k - 1),
        ));
    }
    let r = run_fold(data, model, &folds, f)?;
    on_fold(f);
    Ok(finish(
        data,
        model,
        spec,
        seed,
        &folds,
        vec![r],
        start.elapsed().as_secs_f64(),
    ))
}

/// Checks the model and splits the rows.
pub(super) fn prepare(
    data: &Dataset,
    model: &ModelSpec,
    spec: &FoldSpec,
    seed: u64,
) -> Result<Folds, LearnError> {
    model.check()?;
    split(data, spec, seed)
}

/// The report and the out-of-fold predictions of the folds run.
pub(super) fn finish(
    data: &Dataset,
    model: &ModelSpec,
    spec: &FoldSpec,
    seed: u64,
    folds: &Folds,
    results: Vec<(FoldResult, Vec<usize>)>,
    wall_seconds: f64,
) -> (CvReport, OofPredictions) {
    let mut oof = OofPredictions {
        pred: vec![None; data.n_rows],
        fold: vec![None; data.n_rows],
    };
    for (r, pred) in &results {
        for (&i, &p) in folds.folds[r.fold].test.iter().zip(pred) {
            oof.pred[i] = Some(p);
            oof.fold[i] = Some(r.fold);
        }
    }
    let config = CvConfig {
        model: model.clone(),
        folds: spec.clone(),
        seed,
        n_rows: data.n_rows,
        features: data.features.clone(),
        classes: data.classes.clone(),
        class_counts: data.class_counts(),
        source: Default::default(),
    };
    let sizes = folds
        .folds
        .iter()
        .map(|f| FoldSize {
            train: f.train.len(),
            test: f.test.len(),
            let_aside: folds.let_aside.len(),
        })
        .collect();
    let report = assemble(
        config,
        folds.folds.len(),
        folds.let_aside.len(),
        sizes,
        results.into_iter().map(|r| r.0).collect(),
        wall_seconds,
    );
    (report, oof)
}

/// Trains and tests fold `f` of `folds`.
pub(super) fn run_fold(
    data: &Dataset,
    model: &ModelSpec,
    folds: &Folds,
    f: usize,
) -> Result<(FoldResult, Vec<usize>), LearnError> {
    run_fold_from(data, model, folds, f, None).map(|(r, pred, _)| (r, pred))
}

/// [`run_fold`], an SVM starting from `start` (another fit's solution on this fold's rows);
/// also returns the SVM's solution, to start the next fit from.
pub(super) fn run_fold_from(
    data: &Dataset,
    model: &ModelSpec,
    folds: &Folds,
    f: usize,
    start: Option<&svm::WarmStart>,
) -> Result<(FoldResult, Vec<usize>, Option<svm::WarmStart>), LearnError> {
    let fold: &Fold = &folds.folds[f];
    let test_groups = folds.test_groups.get(f).cloned().unwrap_or_default();
    let d = data.n_cols;
    let mut xtr = data.take_x(&fold.train);
    let ytr = data.take_y(&fold.train);
    let mut xte = data.take_x(&fold.test);
    let yte = data.take_y(&fold.test);
    let scaler = Scaler::fit(model.scale(), &xtr, d);
    scaler.apply(&mut xtr);
    scaler.apply(&mut xte);
    let t0 = Instant::now();
    let mut gamma = None;
    let mut smo_iterations = None;
    let mut solution = None;
    let (pred, n_support, epochs_run, t1) = match model {
        ModelSpec::Svm(p) => {
            let (m, w) = svm::train_from(&xtr, d, &ytr, data.n_classes(), &data.classes, p, start)?;
            let t1 = Instant::now();
            if let svm::kernel::KernelFn::Rbf { gamma: g } = m.kernel {
                gamma = Some(f64::from(g));
            }
            smo_iterations = Some(m.pairs.iter().map(|q| q.iterations).sum());
            solution = Some(w);
            (m.predict(&xte, yte.len()), Some(m.n_support()), None, t1)
        }
        ModelSpec::Mlp(p) => {
            let m = mlp::train(&xtr, d, &ytr, data.n_classes(), p)?;
            let t1 = Instant::now();
            (m.predict(&xte, yte.len()), None, Some(m.epochs_run), t1)
        }
    };
    let metrics = Metrics::from_confusion(&confusion(&yte, &pred, data.n_classes()), &data.classes);
    let r = FoldResult {
        fold: f,
        train_size: fold.train.len(),
        test_size: fold.test.len(),
        test_groups,
        train_seconds: (t1 - t0).as_secs_f64(),
        predict_seconds: t1.elapsed().as_secs_f64(),
        n_support,
        gamma,
        smo_iterations,
        warm_start: start.is_some(),
        epochs_run,
        metrics,
    };
    Ok((r, pred, solution))
}

fn assemble(
    config: CvConfig,
    n_folds: usize,
    let_aside: usize,
    fold_sizes: Vec<FoldSize>,
    mut folds: Vec<FoldResult>,
    wall_seconds: f64,
) -> CvReport {
    folds.sort_by_key(|f| f.fold);
    let nc = config.classes.len();
    let mut sum = vec![vec![0u64; nc]; nc];
    for f in &folds {
        for (r, fr) in sum.iter_mut().zip(&f.metrics.confusion) {
            for (a, b) in r.iter_mut().zip(fr) {
                *a += b;
            }
        }
    }
    let pooled = Metrics::from_confusion(&sum, &config.classes);
    let of = |g: &dyn Fn(&Metrics) -> f64| {
        MeanSd::of(&folds.iter().map(|f| g(&f.metrics)).collect::<Vec<_>>())
    };
    let across = Across {
        accuracy: of(&|m| m.accuracy),
        kappa: of(&|m| m.kappa),
        macro_f1: of(&|m| m.macro_avg.f1),
        per_class: (0..nc)
            .map(|c| ClassAcross {
                class: config.classes[c].clone(),
                precision: of(&|m| m.per_class[c].precision),
                recall: of(&|m| m.per_class[c].recall),
                f1: of(&|m| m.per_class[c].f1),
            })
            .collect(),
    };
    CvReport {
        engage_version: env!("CARGO_PKG_VERSION").to_string(),
        complete: folds.len() == n_folds,
        config,
        n_folds,
        let_aside,
        fold_sizes,
        accuracy: pooled.accuracy,
        pooled,
        across_folds: across,
        folds,
        wall_seconds,
    }
}

/// Joins partial reports of the same configuration into one report (the same numbers a
/// full run gives, wall time summed). Errors on different configurations or repeated folds.
pub fn merge_reports(parts: Vec<CvReport>) -> Result<CvReport, LearnError> {
    let first = parts
        .first()
        .ok_or_else(|| LearnError::Merge("no parts given".into()))?;
    let (config, n_folds, let_aside, sizes) = (
        first.config.clone(),
        first.n_folds,
        first.let_aside,
        first.fold_sizes.clone(),
    );
    let mut folds: Vec<FoldResult> = Vec::new();
    let mut wall = 0.0;
    for (i, p) in parts.into_iter().enumerate() {
        if p.config != config || p.n_folds != n_folds {
            return Err(LearnError::Merge(format!(
                "part {} was run with another configuration",
                i + 1
            )));
        }
        wall += p.wall_seconds;
        for f in p.folds {
            if folds.iter().any(|g| g.fold == f.fold) {
                return Err(LearnError::Merge(format!("fold {} appears twice", f.fold)));
            }
            folds.push(f);
        }
    }
    Ok(assemble(config, n_folds, let_aside, sizes, folds, wall))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn blobs(n: usize) -> Dataset {
        let mut x = Vec::new();
        let mut labels = Vec::new();
        for i in 0..n {
            let c = i % 3;
            let t = i as f64 * 0.618_034;
            x.extend([
                c as f64 * 2.0 + (t * 9.1).sin(),
                (t * 4.7).cos() - c as f64,
                10.0 * (t * 2.3).sin(),
            ]);
            labels.push(["a", "b", "c"][c].to_string());
        }
        Dataset::new(
            x,
            3,
            &labels,
            vec!["f0".into(), "f1".into(), "f2".into()],
            None,
        )
        .unwrap()
    }

    #[test]
    fn full_run_equals_merged_single_folds() {
        let data = blobs(303);
        let model = ModelSpec::Svm(SvmParams::default());
        let spec = FoldSpec {
            kind: super::super::FoldKind::Paper,
            k: 5,
            max_train: 0,
        };
        let counter = std::sync::atomic::AtomicUsize::new(0);
        let full = cross_validate(&data, &model, &spec, 3, &|_| {
            counter.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        })
        .unwrap();
        assert_eq!(counter.into_inner(), 5);
        assert!(full.complete);
        // 101 rows per class, k = 5: parts of 20, 1 row per class let aside.
        assert_eq!(full.let_aside, 3);
        assert!(full
            .fold_sizes
            .iter()
            .all(|s| s.test == 60 && s.train == 240));
        assert!(full.accuracy > 0.85, "{}", full.accuracy);
        let n: u64 = full.pooled.confusion.iter().flatten().sum();
        assert_eq!(n, 300);
        let parts: Vec<CvReport> = (0..5)
            .rev()
            .map(|f| cross_validate_fold(&data, &model, &spec, 3, f).unwrap())
            .collect();
        assert!(!parts[0].complete);
        let merged = merge_reports(parts.clone()).unwrap();
        assert_eq!(merged.pooled, full.pooled);
        assert_eq!(merged.across_folds, full.across_folds);
        assert!(merged.complete);
        // Round trip through JSON.
        let back: CvReport =
            serde_json::from_str(&serde_json::to_string(&merged).unwrap()).unwrap();
        assert_eq!(back.pooled.confusion, merged.pooled.confusion);
        assert!((back.accuracy - merged.accuracy).abs() < 1e-15);
        // Merging parts read back from JSON recomputes every metric from the integer counts.
        let reread = merge_reports(
            parts
                .iter()
                .map(|p| serde_json::from_str(&serde_json::to_string(p).unwrap()).unwrap())
                .collect(),
        )
        .unwrap();
        assert_eq!(reread.pooled, full.pooled);
        let e = merge_reports(vec![parts[0].clone(), parts[0].clone()])
            .unwrap_err()
            .to_string();
        assert!(e.contains("twice"), "{e}");
        let other = cross_validate_fold(&data, &model, &spec, 4, 0).unwrap();
        assert!(merge_reports(vec![parts[1].clone(), other]).is_err());
    }

    #[test]
    fn predictions_and_mlp_and_errors() {
        let data = blobs(120);
        let model = ModelSpec::Mlp(MlpParams {
            epochs: 200,
            ..Default::default()
        });
        let spec = FoldSpec {
            kind: super::super::FoldKind::Stratified,
            k: 4,
            max_train: 0,
        };
        let (rep, oof) = cross_validate_with_predictions(&data, &model, &spec, 0, &|_| {}).unwrap();
        assert_eq!(rep.let_aside, 0);
        assert!(oof.pred.iter().all(Option::is_some));
        let acc = oof
            .pred
            .iter()
            .zip(&data.y)
            .filter(|(p, y)| p.unwrap() == **y)
            .count() as f64
            / 120.0;
        assert!((acc - rep.accuracy).abs() < 1e-12);
        assert!(rep.accuracy > 0.8, "{}", rep.accuracy);
        let spec = FoldSpec {
            kind: super::super::FoldKind::Paper,
            k: 50,
            max_train: 0,
        };
        let e = cross_validate(&data, &model, &spec, 0, &|_| {})
            .unwrap_err()
            .to_string();
        assert!(e.contains("40 frames") && e.contains("50 folds"), "{e}");
        let e = cross_validate_fold(&data, &model, &FoldSpec::default(), 0, 10)
            .unwrap_err()
            .to_string();
        assert!(e.contains("fold = 10"), "{e}");
    }

    #[test]
    fn model_spec_from_toml() {
        let m: ModelSpec = toml::from_str("kind = \"svm\"\nc = 10\ngamma = \"scale\"").unwrap();
        assert_eq!(
            m,
            ModelSpec::Svm(SvmParams {
                c: 10.0,
                gamma: super::super::Gamma::Scale,
                ..Default::default()
            })
        );
        let m: ModelSpec = toml::from_str("kind = \"mlp\"\nhidden = [10, 5]").unwrap();
        assert!(matches!(m, ModelSpec::Mlp(ref p) if p.hidden == [10, 5]));
        assert!(toml::from_str::<ModelSpec>("kind = \"svm\"\ncc = 1").is_err());
    }
}
