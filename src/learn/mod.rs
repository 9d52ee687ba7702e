//! Learning: datasets from tables, folds (the paper's stratified k-fold with frames let
//! aside, standard stratified, grouped), scaling fitted on training rows only, a C-SVC
//! (SMO with second-order working-set selection, shrinking, a bounded kernel cache,
//! one-vs-one voting as libsvm), a Weka-compatible multilayer perceptron, metrics
//! (per-class precision/recall/F1, confusion matrices, Cohen's kappa), the anticipation
//! figure for `will_interact`, cross-validation reports, and experiment configs.

pub mod anticipation;
pub mod crossval;
pub mod dataset;
pub mod experiment;
pub mod folds;
pub mod metrics;
pub mod mlp;
mod mlp_sgd;
pub mod model;
pub mod scale;
pub mod schedule;
pub mod svm;

pub use anticipation::{anticipation, AnticipationParams, AnticipationReport};
pub use crossval::{
    cross_validate, cross_validate_fold, cross_validate_with_predictions, merge_reports, CvReport,
    ModelSpec, OofPredictions,
};
pub use dataset::Dataset;
pub use experiment::{load_experiment, ExperimentPlan, LabelMap};
pub use folds::{make_folds, FoldKind, FoldSpec, Folds};
pub use metrics::{cohen_kappa, Metrics};
pub use mlp::MlpParams;
pub use schedule::{cross_validate_many, fit_cost, CvJob, FitDone};

pub use scale::{ScaleKind, Scaler};
pub use svm::{Gamma, Kernel, SvmParams};

use std::path::PathBuf;

/// Everything that can go wrong while learning, naming the column, row, class or value.
#[derive(Debug, thiserror::Error)]
pub enum LearnError {
    #[error(transparent)]
    Table(#[from] crate::table::TableError),
    #[error("{source_path}: feature column {column:?} is text, not numbers")]
    TextFeature {
        source_path: PathBuf,
        column: String,
    },
    #[error("{source_path}: feature {column:?} has a non-finite value {value} at row {row} (rows counted from 0)")]
    NonFinite {
        source_path: PathBuf,
        column: String,
        row: usize,
        value: f64,
    },
    #[error("class {class:?} has {count} frames, fewer than the {folds} folds")]
    TooFewFrames {
        class: String,
        count: usize,
        folds: usize,
    },
    #[error("only one class ({class:?}) in the data: classification needs at least two")]
    SingleClass { class: String },
    #[error("the feature set is empty")]
    EmptyFeatures,
    #[error("no rows to learn from")]
    NoRows,
    #[error("{name} = {value}: {why}")]
    Param {
        name: &'static str,
        value: String,
        why: String,
    },
    #[error("folds: {0}")]
    Fold(String),
    #[error("merging partial reports: {0}")]
    Merge(String),
    #[error("{path}: {detail}")]
    Config { path: PathBuf, detail: String },
    /// The file could not be read or is not an experiment config (an unknown key included).
    #[error(transparent)]
    File(#[from] crate::config::ConfigError),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// A classifier trained on one fold: predicts class indices of the dataset it came from.
pub trait Classifier: Send + Sync {
    fn predict(&self, x: &[f64], n_rows: usize) -> Vec<usize>;
}

/// Shorthand for parameter errors.
pub(crate) fn bad(name: &'static str, value: impl ToString, why: impl ToString) -> LearnError {
    LearnError::Param {
        name,
        value: value.to_string(),
        why: why.to_string(),
    }
}
