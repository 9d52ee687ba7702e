//! Several cross-validations as one batch of fits: every (configuration, fold) pair goes
//! into one queue, longest expected fit first (longest-processing-time scheduling), and
//! each worker thread takes the next fit as it finishes the last, so all cores stay busy
//! until the last fit. Every fit is deterministic by itself, so the reports are the same
//! as those of one cross-validation at a time.
//!
//! An SVM job may start each fold from another job's solution on the same fold
//! ([`CvJob::warm_from`], the MRMR curve's nested feature sets): the two fits then run one
//! after the other in one worker, as one entry of the queue.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use super::crossval::{
    finish, prepare, run_fold_from, CvReport, FoldResult, ModelSpec, OofPredictions,
};
use super::dataset::Dataset;
use super::folds::FoldSpec;
use super::svm::WarmStart;
use super::LearnError;

/// One cross-validation of a batch.
#[derive(Debug, Clone)]
pub struct CvJob<'a> {
    pub data: &'a Dataset,
    pub model: ModelSpec,
    pub folds: FoldSpec,
    pub seed: u64,
    /// An earlier job of the batch whose solution on each fold starts this job's fit of
    /// that fold: both SVMs on the same rows, labels, folds and seed (other features).
    /// At most one job starts from any job.
    pub warm_from: Option<usize>,
}

/// A finished fit, as reported to the progress callback.
#[derive(Debug, Clone, Copy)]
pub struct FitDone {
    /// Index of the job in the batch.
    pub job: usize,
    pub fold: usize,
    /// The fit's expected cost ([`fit_cost`]), for a progress bar weighted by work.
    pub cost: f64,
    pub seconds: f64,
}

/// Expected cost of one fit in arbitrary units comparable across models (about
/// nanoseconds on one core): the MLP's multiply-adds over its epochs; for the SVM, kernel
/// evaluations of the order of n^1.6 per class pair (measured growth of SMO on these
/// corpora), times the row width.
pub fn fit_cost(model: &ModelSpec, n_train: usize, d: usize, n_classes: usize) -> f64 {
    let n = n_train as f64;
    match model {
        ModelSpec::Mlp(p) => {
            let mut sizes = vec![d];
            if p.hidden.is_empty() {
                sizes.push(((d + n_classes) / 2).max(1));
            } else {
                sizes.extend(&p.hidden);
            }
            sizes.push(n_classes);
            let weights: usize = sizes.windows(2).map(|w| (w[0] + 1) * w[1]).sum();
            n * p.epochs as f64 * weights as f64 * 1.5
        }
        ModelSpec::Svm(_) => {
            let pairs = (n_classes * n_classes.saturating_sub(1) / 2).max(1) as f64;
            let per_pair = 2.0 * n / n_classes.max(1) as f64;
            pairs * per_pair.powf(1.6) * (d as f64 + 8.0) * 0.6
        }
    }
}

/// Runs every fold of every job, longest fits first over the rayon pool; returns each
/// job's report and out-of-fold predictions, in job order.
pub fn cross_validate_many(
    jobs: &[CvJob<'_>],
    on_fit: &(dyn Fn(FitDone) + Sync),
) -> Result<Vec<(CvReport, OofPredictions)>, LearnError> {
    let start = Instant::now();
    let splits = jobs
        .iter()
        .map(|j| prepare(j.data, &j.model, &j.folds, j.seed))
        .collect::<Result<Vec<_>, _>>()?;
    let chains = chains(jobs)?;
    let cost = |j: usize, f: usize| {
        fit_cost(
            &jobs[j].model,
            splits[j].folds[f].train.len(),
            jobs[j].data.n_cols,
            jobs[j].data.n_classes(),
        )
    };
    // One entry per fold of each chain: (chain, fold, summed cost).
    let mut queue: Vec<(usize, usize, f64)> = Vec::new();
    for (c, chain) in chains.iter().enumerate() {
        for f in 0..splits[chain[0]].folds.len() {
            queue.push((c, f, chain.iter().map(|&j| cost(j, f)).sum()));
        }
    }
    // Longest first; ties in chain and fold order so the schedule is reproducible.
    queue.sort_by(|a, b| b.2.total_cmp(&a.2).then((a.0, a.1).cmp(&(b.0, b.1))));
    type Slot = Option<Result<(FoldResult, Vec<usize>), LearnError>>;
    let results: Mutex<Vec<Vec<Slot>>> = Mutex::new(
        splits
            .iter()
            .map(|s| (0..s.folds.len()).map(|_| None).collect())
            .collect(),
    );
    let next = AtomicUsize::new(0);
    let workers = rayon::current_num_threads().min(queue.len()).max(1);
    rayon::scope(|s| {
        for _ in 0..workers {
            s.spawn(|_| loop {
                let t = next.fetch_add(1, Ordering::Relaxed);
                let Some(&(c, f, _)) = queue.get(t) else {
                    break;
                };
                let mut start: Option<WarmStart> = None;
                for &j in &chains[c] {
                    let t0 = Instant::now();
                    let r =
                        run_fold_from(jobs[j].data, &jobs[j].model, &splits[j], f, start.as_ref());
                    let r = r.map(|(r, pred, w)| {
                        start = w;
                        (r, pred)
                    });
                    let failed = r.is_err();
                    results.lock().expect("results lock")[j][f] = Some(r);
                    if failed {
                        // Stop handing out fits; the error is returned below.
                        next.store(queue.len(), Ordering::Relaxed);
                        return;
                    }
                    on_fit(FitDone {
                        job: j,
                        fold: f,
                        cost: cost(j, f),
                        seconds: t0.elapsed().as_secs_f64(),
                    });
                }
            });
        }
    });
    let wall = start.elapsed().as_secs_f64();
    super::svm::cache::release_spare();
    let results = results.into_inner().expect("results lock");
    jobs.iter()
        .zip(&splits)
        .zip(results)
        .map(|((job, split), slots)| {
            let folds = slots
                .into_iter()
                .map(|s| s.unwrap_or_else(|| Err(LearnError::Merge("a fit did not run".into()))))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(finish(
                job.data, &job.model, &job.folds, job.seed, split, folds, wall,
            ))
        })
        .collect()
}

/// The batch's jobs as chains of warm starts, each job in exactly one chain, chains in the
/// order of their first job. Errors: a `warm_from` that is not an earlier SVM job on the
/// same labels, folds and seed, or a job two others start from.
fn chains(jobs: &[CvJob<'_>]) -> Result<Vec<Vec<usize>>, LearnError> {
    let mut next: Vec<Option<usize>> = vec![None; jobs.len()];
    for (j, job) in jobs.iter().enumerate() {
        let Some(p) = job.warm_from else { continue };
        let from = jobs.get(p).filter(|_| p < j);
        let same = from.is_some_and(|q| {
            matches!((&q.model, &job.model), (ModelSpec::Svm(a), ModelSpec::Svm(b)) if a == b)
                && q.data.y == job.data.y
                && q.data.classes == job.data.classes
                && q.folds == job.folds
                && q.seed == job.seed
                && q.data.groups == job.data.groups
        });
        if !same || next[p].is_some() {
            return Err(super::bad(
                "warm_from",
                p,
                format!("job {j} can start only from one earlier SVM job on the same rows, labels, folds and seed, that no other job starts from"),
            ));
        }
        next[p] = Some(j);
    }
    Ok((0..jobs.len())
        .filter(|&j| jobs[j].warm_from.is_none())
        .map(|head| {
            let mut chain = vec![head];
            while let Some(n) = next[*chain.last().expect("non-empty")] {
                chain.push(n);
            }
            chain
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::{FoldKind, MlpParams, SvmParams};

    fn data(n: usize, shift: f64) -> Dataset {
        let mut x = Vec::new();
        let mut labels = Vec::new();
        for i in 0..n {
            let c = i % 3;
            let t = i as f64 * 0.754_877;
            x.extend([
                c as f64 * shift + (t * 7.3).sin(),
                (t * 3.1).cos() + c as f64,
            ]);
            labels.push(["a", "b", "c"][c].to_string());
        }
        Dataset::new(x, 2, &labels, vec!["u".into(), "v".into()], None).unwrap()
    }

    #[test]
    fn batch_equals_one_at_a_time_and_runs_longest_first() {
        let (d1, d2) = (data(240, 1.5), data(150, 0.8));
        let spec = FoldSpec {
            kind: FoldKind::Stratified,
            k: 4,
            max_train: 0,
        };
        let mlp = ModelSpec::Mlp(MlpParams {
            epochs: 30,
            ..Default::default()
        });
        let svm = ModelSpec::Svm(SvmParams::default());
        let jobs = vec![
            CvJob {
                data: &d2,
                model: svm.clone(),
                folds: spec.clone(),
                seed: 1,
                warm_from: None,
            },
            CvJob {
                data: &d1,
                model: mlp.clone(),
                folds: spec.clone(),
                seed: 2,
                warm_from: None,
            },
            CvJob {
                data: &d1,
                model: svm.clone(),
                folds: spec.clone(),
                seed: 3,
                warm_from: None,
            },
        ];
        let order = Mutex::new(Vec::new());
        let batch = cross_validate_many(&jobs, &|f| order.lock().unwrap().push(f)).unwrap();
        let order = order.into_inner().unwrap();
        assert_eq!(order.len(), 12);
        // The MLP folds are the costliest and start first; with two workers at most one
        // cheaper fit can finish before the last of them starts.
        let first_mlp: Vec<usize> = order
            .iter()
            .take(4)
            .filter(|f| f.job == 1)
            .map(|f| f.fold)
            .collect();
        assert!(first_mlp.len() >= 3, "{order:?}");
        for (job, (rep, oof)) in jobs.iter().zip(&batch) {
            let (alone, oof_alone) = crate::learn::cross_validate_with_predictions(
                job.data,
                &job.model,
                &job.folds,
                job.seed,
                &|_| {},
            )
            .unwrap();
            assert_eq!(rep.pooled, alone.pooled);
            assert_eq!(rep.folds.len(), 4);
            assert_eq!(oof.pred, oof_alone.pred);
            assert!(rep.accuracy > 0.5, "{}", rep.accuracy);
        }
        assert!(fit_cost(&mlp, 1000, 32, 5) > fit_cost(&mlp, 1000, 5, 5));
        assert!(fit_cost(&svm, 2000, 32, 5) > 2.0 * fit_cost(&svm, 1000, 32, 5));
    }

    #[test]
    fn warm_chains_run_in_order_and_agree_with_cold_fits() {
        // The first column alone, then both: nested feature sets on the same rows.
        let both = data(300, 1.2);
        let first = Dataset::new(
            both.x.iter().step_by(2).copied().collect(),
            1,
            &both
                .y
                .iter()
                .map(|&c| both.classes[c].clone())
                .collect::<Vec<_>>(),
            vec!["u".into()],
            None,
        )
        .unwrap();
        let spec = FoldSpec {
            kind: FoldKind::Stratified,
            k: 3,
            max_train: 0,
        };
        let svm = ModelSpec::Svm(SvmParams::default());
        let job = |data, warm_from| CvJob {
            data,
            model: svm.clone(),
            folds: spec.clone(),
            seed: 4,
            warm_from,
        };
        let order = Mutex::new(Vec::new());
        let warm = cross_validate_many(&[job(&first, None), job(&both, Some(0))], &|f| {
            order.lock().unwrap().push((f.job, f.fold))
        })
        .unwrap();
        let cold = cross_validate_many(&[job(&first, None), job(&both, None)], &|_| {}).unwrap();
        // Each fold of the second job runs after the first job's fit of that fold.
        let order = order.into_inner().unwrap();
        for f in 0..3 {
            let at = |j| order.iter().position(|&o| o == (j, f)).unwrap();
            assert!(at(0) < at(1), "{order:?}");
        }
        assert!(warm[0].0.folds.iter().all(|f| !f.warm_start));
        assert!(warm[1].0.folds.iter().all(|f| f.warm_start));
        assert_eq!(warm[0].1.pred, cold[0].1.pred);
        let differ = warm[1]
            .1
            .pred
            .iter()
            .zip(&cold[1].1.pred)
            .filter(|(a, b)| a != b)
            .count();
        assert!(differ <= 3, "{differ} of 300");
        let iters = |r: &CvReport| {
            r.folds
                .iter()
                .map(|f| f.smo_iterations.unwrap())
                .sum::<u64>()
        };
        assert!(iters(&warm[1].0) < iters(&cold[1].0));
        // A chain must start from an earlier SVM job on the same labels and folds.
        let mlp = CvJob {
            model: ModelSpec::Mlp(MlpParams::default()),
            ..job(&first, None)
        };
        for jobs in [
            vec![mlp.clone(), job(&both, Some(0))],
            vec![job(&both, Some(1)), job(&first, None)],
            vec![job(&first, None), job(&both, Some(0)), job(&both, Some(0))],
            vec![job(&first, None), job(&data(240, 1.2), Some(0))],
        ] {
            let e = cross_validate_many(&jobs, &|_| {}).unwrap_err().to_string();
            assert!(e.contains("warm_from"), "{e}");
        }
    }
}
