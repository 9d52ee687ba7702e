//! The classification experiments: the first experiment (MLP and SVM, 5 classes, telemeter
//! and multimodal sets), the second (3-class SVM), the same under folds grouped by session,
//! and the anticipation figures, each table next to the paper's numbers.

use serde::Serialize;

use super::output::f2;
use super::{paper, FitRecord, OofSet, ReproduceError, Run};
use crate::catalogue::{catalogue, Label};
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

fn features(set: &str) -> Vec<String> {
    catalogue()
        .set(set)
        .expect("known set")
        .iter()
        .map(|f| f.name.clone())
        .collect()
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

fn model(run: &Run, name: &str) -> Result<ModelSpec, ReproduceError> {
    let cv = &run.cfg.cv;
    Ok(match name {
        "svm" => ModelSpec::Svm(SvmParams {
            c: cv.svm_c,
            gamma: cv.svm_gamma.parse().map_err(ReproduceError::Config)?,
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

/// Runs one cross-validation, records its fits and its JSON, returns the report and the
/// out-of-fold predictions.
fn cross_validate(
    run: &mut Run,
    name: &str,
    data: &Dataset,
    model_name: &str,
    set: &str,
    map: Map,
    spec: FoldSpec,
) -> Result<(CvReport, Vec<Option<usize>>), ReproduceError> {
    let m = model(run, model_name)?;
    let on_event = run.on_event;
    let tick = move |f: usize| on_event(super::Event::Tick(format!("{name} fold {f}")));
    let (report, oof) =
        learn::cross_validate_with_predictions(data, &m, &spec, run.cfg.seed, &tick)?;
    for f in &report.folds {
        run.fits.push(FitRecord {
            model: model_name.into(),
            n_train: f.train_size,
            n_test: f.test_size,
            n_features: data.n_cols,
            seconds: f.train_seconds + f.predict_seconds,
        });
    }
    let result = CvResult {
        name: name.into(),
        feature_set: set.into(),
        label_map: if map == Map::Five { "five" } else { "three" }.into(),
        fold_confusions: report
            .folds
            .iter()
            .map(|f| f.metrics.confusion.clone())
            .collect(),
        fold_test_sizes: report.folds.iter().map(|f| f.test_size).collect(),
        report,
    };
    run.out.result(name, &result);
    Ok((result.report, oof.pred))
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

pub fn first(run: &mut Run) -> Result<(), ReproduceError> {
    let k = run.cfg.cv.folds;
    run.stage("first experiment", 4 * k);
    let kind = paper_kind(run);
    let tel = features("telemeter");
    let mm = features("multimodal");
    let d_tel = dataset(run, &tel, Map::Five)?;
    let d_mm = dataset(run, &mm, Map::Five)?;
    let mut body = String::from("Five classes; stratified 10-fold cross-validation; precision and recall pooled over the folds (per-fold means ± sd are in the JSON). Telemeter condition: cible_x, cible_y, cible_dx, cible_dy, cible_dist. Multimodal condition: the 32 features of the paper's appendix.\n\n");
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
        let spec = fold_spec(run, model_name, kind, k);
        let (r_tel, p_tel) = cross_validate(
            run,
            &format!("{model_name}_5class_telemeter"),
            &d_tel,
            model_name,
            "telemeter",
            Map::Five,
            spec.clone(),
        )?;
        let (r_mm, p_mm) = cross_validate(
            run,
            &format!("{model_name}_5class_multimodal"),
            &d_mm,
            model_name,
            "multimodal",
            Map::Five,
            spec,
        )?;
        if model_name == "svm" {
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
    let mm = features("multimodal");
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
    let tel = features("telemeter");
    let mm = features("multimodal");
    let d_tel = dataset(run, &tel, Map::Five)?;
    let d_mm = dataset(run, &mm, Map::Five)?;
    for (model_name, title, ref_tel, ref_mm) in [
        (
            "mlp",
            "Neural network",
            paper::MLP_TELEMETER,
            paper::MLP_MULTIMODAL,
        ),
        ("svm", "SVM", paper::SVM_TELEMETER, paper::SVM_MULTIMODAL),
    ] {
        let spec = fold_spec(run, model_name, FoldKind::GroupKfold, k);
        let (r_tel, _) = cross_validate(
            run,
            &format!("{model_name}_5class_telemeter_grouped"),
            &d_tel,
            model_name,
            "telemeter",
            Map::Five,
            spec.clone(),
        )?;
        let (r_mm, _) = cross_validate(
            run,
            &format!("{model_name}_5class_multimodal_grouped"),
            &d_mm,
            model_name,
            "multimodal",
            Map::Five,
            spec,
        )?;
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
                let d = dataset(run, &features(set), Map::Five)?;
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
