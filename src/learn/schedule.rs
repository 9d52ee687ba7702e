//! Several cross-validations as one batch of fits: every (configuration, fold) pair goes
//! into one queue, longest expected fit first (longest-processing-time scheduling), and
//! each worker thread takes the next fit as it finishes the last, so all cores stay busy
//! until the last fit. Every fit is deterministic by itself, so the reports are the same
//! as those of one cross-validation at a time.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use super::crossval::{finish, prepare, run_fold, CvReport, FoldResult, ModelSpec, OofPredictions};
use super::dataset::Dataset;
use super::folds::FoldSpec;
use super::LearnError;

/// One cross-validation of a batch.
#[derive(Debug, Clone)]
pub struct CvJob<'a> {
    pub data: &'a Dataset,
    pub model: ModelSpec,
    pub folds: FoldSpec,
    pub seed: u64,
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
    let mut queue: Vec<(usize, usize, f64)> = Vec::new();
    for (j, (job, split)) in jobs.iter().zip(&splits).enumerate() {
        for (f, fold) in split.folds.iter().enumerate() {
            let cost = fit_cost(
                &job.model,
                fold.train.len(),
                job.data.n_cols,
                job.data.n_classes(),
            );
            queue.push((j, f, cost));
        }
    }
    // Longest first; ties in job and fold order so the schedule is reproducible.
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
                let Some(&(j, f, cost)) = queue.get(t) else {
                    break;
                };
                let t0 = Instant::now();
                let r = run_fold(jobs[j].data, &jobs[j].model, &splits[j], f);
                let failed = r.is_err();
                results.lock().expect("results lock")[j][f] = Some(r);
                if failed {
                    // Stop handing out fits; the error is returned below.
                    next.store(queue.len(), Ordering::Relaxed);
                    break;
                }
                on_fit(FitDone {
                    job: j,
                    fold: f,
                    cost,
                    seconds: t0.elapsed().as_secs_f64(),
                });
            });
        }
    });
    let wall = start.elapsed().as_secs_f64();
    let results = results.into_inner().expect("results lock");
    jobs.iter()
        .zip(&splits)
        .zip(results)
        .map(|((job, split), slots)| {
            let folds = slots
                .into_iter()
                .map(|s| s.unwrap_or(Err(LearnError::Merge("a fit did not run".into()))))
                .collect::<Result<Vec<_>, _>>()?;
            Ok(finish(
                job.data, &job.model, &job.folds, job.seed, split, folds, wall,
            ))
        })
        .collect()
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
            },
            CvJob {
                data: &d1,
                model: mlp.clone(),
                folds: spec.clone(),
                seed: 2,
            },
            CvJob {
                data: &d1,
                model: svm.clone(),
                folds: spec.clone(),
                seed: 3,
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
}
