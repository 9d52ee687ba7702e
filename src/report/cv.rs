//! Tables of cross-validation reports (`engage cv table`): one summary row per report
//! (model, features, labels, folds, accuracy, kappa, macro F1, each pooled over the folds and
//! as mean ± sd across them) and the pooled per-class precision, recall and F1 of each.

use crate::learn::CvReport;

use super::ReportTable;

fn f3(x: f64) -> String {
    format!("{x:.3}")
}

/// `reports` are (name, report) pairs, in the order the tables list them.
pub fn cv_tables(reports: &[(String, CvReport)]) -> Vec<ReportTable> {
    let mut summary = ReportTable::new(
        "cv_summary",
        "Cross-validations: pooled over the folds, and mean ± sd across folds",
        &[
            "Run", "Model", "Features", "Labels", "Folds", "Accuracy", "Kappa", "Macro F1",
        ],
    );
    let mut classes = ReportTable::new(
        "cv_classes",
        "Per-class precision, recall and F1 pooled over the folds",
        &["Class", "Precision", "Recall", "F1", "Support"],
    );
    for (name, r) in reports {
        let src = |k: &str| r.config.source.get(k).cloned().unwrap_or_default();
        let a = &r.across_folds;
        summary.push_row(vec![
            name.clone(),
            r.config.model.name().to_string(),
            src("feature_set"),
            src("labels"),
            format!("{} ({})", r.n_folds, r.config.folds.kind.as_str()),
            format!(
                "{} ({} ± {})",
                f3(r.accuracy),
                f3(a.accuracy.mean),
                f3(a.accuracy.sd)
            ),
            format!(
                "{} ({} ± {})",
                f3(r.pooled.kappa),
                f3(a.kappa.mean),
                f3(a.kappa.sd)
            ),
            format!(
                "{} ({} ± {})",
                f3(r.pooled.macro_avg.f1),
                f3(a.macro_f1.mean),
                f3(a.macro_f1.sd)
            ),
        ]);
        classes.groups.push((classes.rows.len(), name.clone()));
        for c in &r.pooled.per_class {
            if c.class == "will_interact" {
                classes.highlight.push(classes.rows.len());
            }
            classes.push_row(vec![
                c.class.clone(),
                f3(c.precision),
                f3(c.recall),
                f3(c.f1),
                c.support.to_string(),
            ]);
        }
    }
    vec![summary, classes]
}
