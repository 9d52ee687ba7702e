//! The classification experiments: the first experiment (MLP and SVM, 5 classes, telemeter
//! and multimodal sets), the second (3-class SVM), the same under folds grouped by session,
//! and the anticipation figures, each table next to the paper's numbers.

use serde::Serialize;

use super::output::f2;
use super::{paper, set_names, DoneSvmCv, FitRecord, OofSet, ReproduceError, Run};
use crate::catalogue::Label;
use crate::learn::anticipation::Roles;
use crate::learn::{
    self, AnticipationParams, CvReport, Dataset, FoldKind, FoldSpec, MlpParams, ModelSpec,
    SvmParams,
};
use crate::report::ReportTable;

/// One cross-validated classification as written to `results/<name>.json`.
#[derive(Debug, Serialize)]
pub struct CvResult {
    pub name: String,
    pub feature_set: String,
    pub label_map: String,
    /// The confusion matrix of each fold (rows truth, columns prediction), summing to the
    /// fold's test size.
    pub fold_confusions: Vec<Vec<Vec<u64>>>,
    pub fold_test_sizes: Vec<usize>,
    pub report: CvReport,
}

#[derive(Clone, Copy, PartialEq)]
enum Map {
    Five,
    Three,
}

fn dataset(run: &Run, feats: &[String], map: Map) -> Result<Dataset, ReproduceError> {
    let d = Dataset::from_table(&run.corpus, "label", Some(feats), Some("session"))?;
    Ok(match map {
        Map::Five => d,
        Map::Three => d.relabel(|l| {
            Label::parse(l)
                .and_then(Label::three_class)
                .map(|x| x.as_str().to_string())
        })?,
    })
}

/// The classifier of the config: `svm` or `mlp`.
pub(super) fn model(run: &Run, name: &str) -> Result<ModelSpec, ReproduceError> {
    let cv = &run.cfg.cv;
    Ok(match name {
        "svm" => ModelSpec::Svm(SvmParams {
            c: cv.svm_c,
            gamma: cv.svm_gamma.parse().map_err(ReproduceError::Config)?,
            cache_mb: if cv.svm_cache_mb > 0.0 {
                cv.svm_cache_mb
            } else {
                learn::svm::cache::machine_cache_mb(rayon::current_num_threads())
            },
            ..SvmParams::default()
        }),
        _ => ModelSpec::Mlp(MlpParams {
            epochs: cv.mlp_epochs,
            seed: run.cfg.seed,
            ..MlpParams::default()
        }),
    })
}

fn fold_spec(run: &Run, name: &str, kind: FoldKind, k: usize) -> FoldSpec {
    let cv = &run.cfg.cv;
    let max_train = if name == "svm" {
        cv.svm_max_train
    } else {
        cv.mlp_max_train
    };
    FoldSpec { kind, k, max_train }
}

fn paper_kind(run: &Run) -> FoldKind {
    match run.cfg.cv.fold_kind.as_str() {
        "stratified" => FoldKind::Stratified,
        "group" => FoldKind::GroupKfold,
        _ => FoldKind::Paper,
    }
}

/// One cross-validation of a batch: its results name, data, model, feature set, label map
/// and folds.
pub(super) struct Cv<'d> {
    pub name: String,
    pub data: &'d Dataset,
    pub model: &'static str,
    pub set: String,
    pub map_three: bool,
    pub spec: FoldSpec,
    /// An earlier cross-validation of the batch whose SVM solutions start this one's.
    pub warm_from: Option<usize>,
}

/// Runs cross-validations as one batch (every fold of every one in one queue, longest
/// first), records the fits, writes each JSON unless `json` is false; returns each report
/// and its out-of-fold predictions.
pub(super) fn cross_validate_batch(
    run: &mut Run,
    cvs: &[Cv<'_>],
    json: bool,
) -> Result<Vec<(CvReport, Vec<Option<usize>>)>, ReproduceError> {
    let jobs = cvs
        .iter()
        .map(|c| {
            Ok(learn::CvJob {
                data: c.data,
                model: model(run, c.model)?,
                folds: c.spec.clone(),
                seed: run.cfg.seed,
                warm_from: c.warm_from,
            })
        })
        .collect::<Result<Vec<_>, ReproduceError>>()?;
    let on_event = run.on_event;
    let tick = |f: learn::FitDone| {
        on_event(super::Event::Fit {
            cost: f.cost,
            msg: format!("{} fold {}", cvs[f.job].name, f.fold),
        })
    };
    let done = learn::cross_validate_many(&jobs, &tick)?;
    let mut out = Vec::new();
    for (c, (report, oof)) in cvs.iter().zip(done) {
        for f in &report.folds {
            run.fits.push(FitRecord {
                model: c.model.into(),
                n_train: f.train_size,
                n_test: f.test_size,
                n_features: c.data.n_cols,
                seconds: f.train_seconds + f.predict_seconds,
            });
        }
        if json {
            let result = CvResult {
                name: c.name.clone(),
                feature_set: c.set.clone(),
                label_map: if c.map_three { "three" } else { "five" }.into(),
                fold_confusions: report
                    .folds
                    .iter()
                    .map(|f| f.metrics.confusion.clone())
                    .collect(),
                fold_test_sizes: report.folds.iter().map(|f| f.test_size).collect(),
                report,
            };
            run.out.result(&c.name, &result);
            out.push((result.report, oof.pred));
        } else {
            out.push((report, oof.pred));
        }
    }
    Ok(out)
}

/// Runs one cross-validation, records its fits and its JSON, returns the report and the
/// out-of-fold predictions.
fn cross_validate(
    run: &mut Run,
    name: &str,
    data: &Dataset,
    model_name: &'static str,
    set: &str,
    map: Map,
    spec: FoldSpec,
) -> Result<(CvReport, Vec<Option<usize>>), ReproduceError> {
    let cv = Cv {
        name: name.into(),
        data,
        model: model_name,
        set: set.into(),
        map_three: map == Map::Three,
        spec,
        warm_from: None,
    };
    Ok(cross_validate_batch(run, &[cv], true)?.remove(0))
}

/// Precision and recall of `class` pooled over folds (NaN when the class is absent).
fn pr(report: &CvReport, class: &str) -> (f64, f64) {
    report
        .pooled
        .per_class
        .iter()
        .find(|c| c.class == class)
        .map_or((f64::NAN, f64::NAN), |c| (c.precision, c.recall))
}

/// The paper's layout: one group of rows per condition, class | precision | recall, with
/// the paper's values beside, the `will_interact` row highlighted.
fn pr_table(
    name: &str,
    caption: &str,
    order: &[&str],
    conditions: &[(&str, &CvReport, paper::PrRows)],
) -> ReportTable {
    let mut t = ReportTable::new(
        name,
        caption,
        &[
            "Class",
            "Precision",
            "Recall",
            "Paper precision",
            "Paper recall",
        ],
    );
    for (cond, report, reference) in conditions {
        t.groups.push((t.rows.len(), cond.to_string()));
        for class in order {
            let (p, r) = pr(report, class);
            let (pp, pr_) = reference
                .iter()
                .find(|(c, _, _)| c == class)
                .map_or(("–".to_string(), "–".to_string()), |(_, a, b)| {
                    (f2(*a), f2(*b))
                });
            if *class == "will_interact" {
                t.highlight.push(t.rows.len());
            }
            t.push_row(vec![class.to_string(), f2(p), f2(r), pp, pr_]);
        }
    }
    t
}

fn summary_line(report: &CvReport) -> String {
    let sizes = report.fold_sizes.first().map_or(String::new(), |s| {
        format!("{} train / {} test frames per fold", s.train, s.test)
    });
    format!(
        "accuracy {:.3}, Cohen's kappa {:.3} (mean over folds {:.3} ± {:.3}); {sizes}, {} frames let aside",
        report.accuracy, report.pooled.kappa, report.across_folds.accuracy.mean, report.across_folds.accuracy.sd, report.let_aside
    )
}

/// The first experiment's four cross-validations (MLP and SVM on the telemeter and the
/// multimodal set) as one batch; results named `<model>_5class_<set><suffix>`, returned in
/// the order mlp telemeter, mlp multimodal, svm telemeter, svm multimodal.
fn four_cvs(
    run: &mut Run,
    d_tel: &Dataset,
    d_mm: &Dataset,
    kind: FoldKind,
    k: usize,
    suffix: &str,
) -> Result<Vec<(CvReport, Vec<Option<usize>>)>, ReproduceError> {
    let mut cvs = Vec::new();
    for model_name in ["mlp", "svm"] {
        for (set, d) in [("telemeter", d_tel), ("multimodal", d_mm)] {
            cvs.push(Cv {
                name: format!("{model_name}_5class_{set}{suffix}"),
                data: d,
                model: model_name,
                set: set.into(),
                map_three: false,
                spec: fold_spec(run, model_name, kind, k),
                warm_from: None,
            });
        }
    }
    cross_validate_batch(run, &cvs, true)
}

pub fn first(run: &mut Run) -> Result<(), ReproduceError> {
    let k = run.cfg.cv.folds;
    run.stage("first experiment", 4 * k);
    let kind = paper_kind(run);
    let tel = set_names("telemeter");
    let mm = set_names("multimodal");
    let d_tel = dataset(run, &tel, Map::Five)?;
    let d_mm = dataset(run, &mm, Map::Five)?;
    let mut body = String::from("Five classes; stratified 10-fold cross-validation; precision and recall pooled over the folds (per-fold means ± sd are in the JSON). Telemeter condition: cible_x, cible_y, cible_dx, cible_dy, cible_dist. Multimodal condition: the 32 features of the paper's appendix.\n\n");
    let mut done = four_cvs(run, &d_tel, &d_mm, kind, k, "")?.into_iter();
    for (model_name, title, ref_tel, ref_mm) in [
        (
            "mlp",
            "Neural network (engage's Weka-compatible MLP)",
            paper::MLP_TELEMETER,
            paper::MLP_MULTIMODAL,
        ),
        (
            "svm",
            "Multi-class SVM (engage's libsvm-rule C-SVC)",
            paper::SVM_TELEMETER,
            paper::SVM_MULTIMODAL,
        ),
    ] {
        let (r_tel, p_tel) = done.next().expect("four results");
        let (r_mm, p_mm) = done.next().expect("four results");
        if model_name == "svm" {
            for (set, feats, r) in [("telemeter", &tel, &r_tel), ("multimodal", &mm, &r_mm)] {
                run.svm_cvs.push(DoneSvmCv {
                    name: format!("svm_5class_{set}"),
                    features: feats.clone(),
                    spec: fold_spec(run, "svm", kind, k),
                    report: r.clone(),
                });
            }
            for (set, d, pred) in [("telemeter", &d_tel, p_tel), ("multimodal", &d_mm, p_mm)] {
                run.svm_oof.push(OofSet {
                    set: set.into(),
                    classes: d.classes.clone(),
                    truth: d.y.clone(),
                    pred,
                });
            }
        }
        let t = pr_table(
            &format!("{model_name}_5class"),
            &format!("{title}, 5 classes: telemeter condition, then multimodal condition"),
            &paper::CLASS_ORDER_5,
            &[
                ("Telemeters condition", &r_tel, ref_tel),
                ("Multimodal condition", &r_mm, ref_mm),
            ],
        );
        body.push_str(&format!("### {title}\n\n"));
        body.push_str(&run.out.table(t));
        let (wp_t, wr_t) = pr(&r_tel, "will_interact");
        let (wp_m, wr_m) = pr(&r_mm, "will_interact");
        body.push_str(&format!(
            "\nTelemeter: {}.  \nMultimodal: {}.  \nwill_interact: precision {} → {}, recall {} → {} from telemeter to multimodal (paper: {} → {}, {} → {}).\n\n",
            summary_line(&r_tel), summary_line(&r_mm), f2(wp_t), f2(wp_m), f2(wr_t), f2(wr_m),
            f2(ref_tel[1].1), f2(ref_mm[1].1), f2(ref_tel[1].2), f2(ref_mm[1].2)
        ));
    }
    body.push_str("The paper's hypothesis is that the multimodal features detect will_interact better than the telemeter's position and speed, mainly in recall. Whether this run agrees is read off the two will_interact lines above; frame-level folds share neighbouring frames between training and test, which the grouped-folds section measures.\n");
    run.out
        .section("First experiment: 5 classes, telemeter vs multimodal", body);
    Ok(())
}

pub fn second(run: &mut Run) -> Result<(), ReproduceError> {
    let k = run.cfg.cv.folds;
    run.stage("second experiment", k);
    let mm = set_names("multimodal");
    let d = dataset(run, &mm, Map::Three)?;
    let spec = fold_spec(run, "svm", paper_kind(run), k);
    let (r, _) = cross_validate(
        run,
        "svm_3class_multimodal",
        &d,
        "svm",
        "multimodal",
        Map::Three,
        spec,
    )?;
    let t = pr_table(
        "svm_3class",
        "Multimodal SVM with the 3 classes (interact removed, leave_interact as someone_around)",
        &paper::CLASS_ORDER_3,
        &[("Multimodal condition", &r, paper::SVM_THREE_CLASS)],
    );
    let mut body = run.out.table(t);
    body.push_str(&format!("\n{}.\n", summary_line(&r)));
    run.out.section("Second experiment: 3 classes", body);
    Ok(())
}

pub fn grouped(run: &mut Run) -> Result<(), ReproduceError> {
    let sessions = {
        let mut s = run.corpus.texts("session")?;
        s.sort();
        s.dedup();
        s.len()
    };
    let k = run.cfg.cv.folds.min(sessions);
    if k < 2 {
        run.out.section(
            "Grouped folds (beyond the paper)",
            format!("Only {sessions} session(s): grouped folds need at least two.\n"),
        );
        return Ok(());
    }
    run.stage("grouped folds", 4 * k);
    let mut body = format!(
        "The paper's folds are drawn frame by frame, so a test frame's neighbours, 80 ms away, are in the training set. Here the same classifications use {k} folds grouped by session (group k-fold): no session is in both the training and the test part. The difference between these tables and the first experiment's is the part of the frame-level scores that comes from neighbouring frames.\n\n"
    );
    let tel = set_names("telemeter");
    let mm = set_names("multimodal");
    let d_tel = dataset(run, &tel, Map::Five)?;
    let d_mm = dataset(run, &mm, Map::Five)?;
    let mut done = four_cvs(run, &d_tel, &d_mm, FoldKind::GroupKfold, k, "_grouped")?.into_iter();
    for (model_name, title, ref_tel, ref_mm) in [
        (
            "mlp",
            "Neural network",
            paper::MLP_TELEMETER,
            paper::MLP_MULTIMODAL,
        ),
        ("svm", "SVM", paper::SVM_TELEMETER, paper::SVM_MULTIMODAL),
    ] {
        let (r_tel, _) = done.next().expect("four results");
        let (r_mm, _) = done.next().expect("four results");
        let t = pr_table(
            &format!("{model_name}_5class_grouped"),
            &format!("{title}, 5 classes, folds grouped by session (paper values are for its frame-level folds)"),
            &paper::CLASS_ORDER_5,
            &[("Telemeters condition", &r_tel, ref_tel), ("Multimodal condition", &r_mm, ref_mm)],
        );
        body.push_str(&format!("### {title}\n\n"));
        body.push_str(&run.out.table(t));
        body.push_str(&format!(
            "\nTelemeter: {}.  \nMultimodal: {}.\n\n",
            summary_line(&r_tel),
            summary_line(&r_mm)
        ));
    }
    run.out.section("Grouped folds (beyond the paper)", body);
    Ok(())
}

pub fn anticipation(run: &mut Run) -> Result<(), ReproduceError> {
    let k = run.cfg.cv.folds;
    run.stage(
        "anticipation",
        if run.svm_oof.len() == 2 { 0 } else { 2 * k },
    );
    let times: Vec<i64> = run
        .corpus
        .numbers("time_nanos")?
        .iter()
        .map(|&t| t as i64)
        .collect();
    let sessions = run.corpus.texts("session")?;
    let params = AnticipationParams {
        k: run.cfg.cv.detect_frames,
    };
    let mut t = ReportTable::new(
        "anticipation",
        &format!("How early will_interact is detected ({} consecutive frames) before the first touch, and false alarms per hour of someone_around (SVM, out-of-fold predictions)", params.k),
        &["Condition", "Interactions", "Detected", "Median lead (s)", "Mean lead (s)", "False alarms / h"],
    );
    let mut reports = Vec::new();
    for set in ["telemeter", "multimodal"] {
        // the first experiment's predictions when it ran, else a cross-validation of its own
        let oof = match run.svm_oof.iter().position(|o| o.set == set) {
            Some(i) => run.svm_oof.swap_remove(i),
            None => {
                let d = dataset(run, &set_names(set), Map::Five)?;
                let spec = fold_spec(run, "svm", paper_kind(run), k);
                let (_, pred) = cross_validate(
                    run,
                    &format!("svm_5class_{set}"),
                    &d,
                    "svm",
                    set,
                    Map::Five,
                    spec,
                )?;
                OofSet {
                    set: set.into(),
                    classes: d.classes,
                    truth: d.y,
                    pred,
                }
            }
        };
        let idx = |c: &str| oof.classes.iter().position(|x| x == c);
        let (Some(w), Some(i), Some(s)) =
            (idx("will_interact"), idx("interact"), idx("someone_around"))
        else {
            continue;
        };
        let a = learn::anticipation(
            &times,
            &sessions,
            &oof.truth,
            &oof.pred,
            Roles {
                will_interact: w,
                interact: i,
                someone_around: s,
            },
            &params,
        );
        let opt = |v: Option<f64>| v.map_or("–".to_string(), |x| format!("{x:.1}"));
        t.push_row(vec![
            set.to_string(),
            a.interactions.len().to_string(),
            a.detected.to_string(),
            opt(a.median_lead_s),
            opt(a.mean_lead_s),
            opt(a.false_alarms_per_hour),
        ]);
        reports.push((set, a));
    }
    run.out.result("anticipation", &reports);
    let mut body = String::from("The paper reports precision and recall per frame; a robot needs to know how early an approach is recognised and how often it is wrongly announced. For each interaction, the lead is the time from the first detection of will_interact (k consecutive predicted frames inside the true approach) to the first touch; a false alarm is k consecutive will_interact predictions inside someone_around time. The paper gives no such numbers.\n\n");
    body.push_str(&run.out.table(t));
    run.out.section("Anticipation (beyond the paper)", body);
    Ok(())
}

/// Expected cost ([`learn::fit_cost`]) of every classifier fit the config's experiments
/// will make, for one progress bar over the run: training sizes from the corpus's frame
/// counts and the fold settings.
pub(super) fn planned_cost(run: &Run) -> Result<f64, ReproduceError> {
    use super::config::Experiment as E;
    let labels = run.corpus.texts("label")?;
    let mut classes: Vec<&str> = labels.iter().map(String::as_str).collect();
    classes.sort_unstable();
    classes.dedup();
    let n5 = labels.len();
    let n3 = labels.iter().filter(|l| l.as_str() != "interact").count();
    let c5 = classes.len();
    let c3 = classes.iter().filter(|c| **c != "interact").count();
    let sessions = {
        let mut s = run.corpus.texts("session")?;
        s.sort();
        s.dedup();
        s.len()
    };
    let cv = &run.cfg.cv;
    let fits = |name: &str,
                n: usize,
                k: usize,
                d: usize,
                c: usize,
                max: usize|
     -> Result<f64, ReproduceError> {
        let mut train = n * k.saturating_sub(1) / k.max(1);
        if max > 0 {
            train = train.min(max);
        }
        Ok(k as f64 * learn::fit_cost(&model(run, name)?, train, d, c))
    };
    let (tel, mm) = (set_names("telemeter").len(), set_names("multimodal").len());
    let four = |k: usize| -> Result<f64, ReproduceError> {
        let mut sum = 0.0;
        for d in [tel, mm] {
            sum += fits("mlp", n5, k, d, c5, cv.mlp_max_train)?;
            sum += fits("svm", n5, k, d, c5, cv.svm_max_train)?;
        }
        Ok(sum)
    };
    let mut total = 0.0;
    for e in &run.cfg.run {
        total += match e {
            E::First => four(cv.folds)?,
            E::Grouped if sessions >= 2 => four(cv.folds.min(sessions))?,
            E::Second => fits("svm", n3, cv.folds, mm, c3, cv.svm_max_train)?,
            E::Mrmr => {
                let m = &run.cfg.mrmr;
                // The points the first experiment's SVM cross-validations give (same folds):
                // the telemeter one, and the last when it has all the multimodal features.
                let from_first = run.cfg.run.contains(&E::First)
                    && super::features::curve_spec(run)
                        == fold_spec(run, "svm", paper_kind(run), cv.folds);
                let mut sum = 0.0;
                if !from_first {
                    sum += fits("svm", n5, m.curve_folds, tel, c5, m.curve_max_train)?;
                }
                for k in 1..=m.curve_max_k {
                    if !(from_first && k == mm) {
                        sum += fits("svm", n5, m.curve_folds, k, c5, m.curve_max_train)?;
                    }
                }
                sum
            }
            E::Anticipation if !run.cfg.run.contains(&E::First) => {
                fits("svm", n5, cv.folds, tel, c5, cv.svm_max_train)?
                    + fits("svm", n5, cv.folds, mm, c5, cv.svm_max_train)?
            }
            _ => 0.0,
        };
    }
    Ok(total)
}
