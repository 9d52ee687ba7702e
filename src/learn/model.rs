//! Trained models that outlive a run: [`fit`] trains an SVM or MLP on a whole dataset
//! (scaling fitted there, exactly as one cross-validation fold trains), and a
//! [`TrainedModel`] predicts classes and per-class scores and is saved to, and read from,
//! the self-describing model file of `corpus-schema/model.md`: a magic, a format version,
//! a JSON header (feature names in order, classes, parameters, catalogue, training corpus
//! and config hashes, engage version, optional cross-validated metrics) and the fitted
//! numbers as little-endian arrays, so that a model read back predicts bit for bit what
//! the one in memory did.

use std::io::Read;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::crossval::{CvReport, ModelSpec};
use super::dataset::Dataset;
use super::mlp::{self, MlpModel};
use super::scale::{ScaleKind, Scaler};
use super::svm::kernel::{KernelFn, Rows};
use super::svm::{self, PairModel, SvmModel};
use super::LearnError;

/// First bytes of every model file.
pub const MAGIC: &[u8; 8] = b"ENGMODEL";
/// The format version this engage writes and the newest it reads.
pub const FORMAT_VERSION: u32 = 1;

/// Why a model could not be written, read or applied.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error(transparent)]
    Learn(#[from] LearnError),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not an engage model file ({detail})")]
    Format { path: PathBuf, detail: String },
    #[error("{path}: model format version {found} is newer than the {supported} this engage {engage} reads; use a newer engage")]
    NewerFormat {
        path: PathBuf,
        found: u32,
        supported: u32,
        engage: &'static str,
    },
    #[error("{path}: the model needs feature column {column:?}, which the table does not have (the model's features: {features})")]
    MissingFeature {
        path: PathBuf,
        column: String,
        features: String,
    },
    #[error("{path}: feature catalogue {found} differs from the model's {expected}: its features may mean something else (re-extract the frames, or retrain)")]
    Catalogue {
        path: PathBuf,
        found: String,
        expected: String,
    },
    #[error("{path}: feature {column:?} has a non-finite value {value} at row {row} (rows counted from 0)")]
    NonFinite {
        path: PathBuf,
        column: String,
        row: usize,
        value: f64,
    },
}

/// Where the training rows came from (for the header).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TrainingInfo {
    /// The table trained on, as given.
    pub input: String,
    /// SHA-256 of the table file's bytes.
    pub input_hash: String,
    /// Sessions trained on; empty when every row was used.
    pub sessions: Vec<String>,
    pub class_column: String,
    /// `five` or `three`.
    pub labels: String,
    /// Feature set name (`telemeter`, `multimodal`, `full`, `list`, `all`).
    pub feature_set: String,
    pub rows: usize,
    /// Rows per class, in class order.
    pub class_counts: Vec<usize>,
    /// Catalogue hash the table carried (`catalogue_hash` metadata), when it did.
    pub table_catalogue_hash: Option<String>,
}

/// One binary array of the file's payload.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ArrayEntry {
    pub name: String,
    /// `f64`, `f32` or `u32`, little-endian.
    pub dtype: String,
    pub len: usize,
}

/// Shapes of the fitted model (the numbers are in the payload).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Shape {
    Svm {
        /// `rbf` or `linear`.
        kernel: String,
        n_support: usize,
        /// (first class, second class, support vectors used) of each one-vs-one pair.
        pairs: Vec<(usize, usize, usize)>,
    },
    Mlp {
        /// (inputs, outputs) of each layer.
        layers: Vec<(usize, usize)>,
        epochs_run: usize,
    },
}

/// The JSON header of a model file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelHeader {
    pub format: String,
    pub format_version: u32,
    pub engage_version: String,
    /// Feature names in the order the model reads them.
    pub features: Vec<String>,
    /// Class names in score order.
    pub classes: Vec<String>,
    pub spec: ModelSpec,
    pub scale: ScaleKind,
    /// SHA-256 of the feature catalogue the model was trained with.
    pub catalogue_hash: String,
    /// SHA-256 of the training configuration (spec, features, classes, sessions, labels).
    pub config_hash: String,
    pub training: TrainingInfo,
    pub shape: Shape,
    /// Cross-validated metrics of the same configuration (`engage train --cv K`).
    pub cv: Option<CvReport>,
    /// The payload's arrays, in file order.
    pub arrays: Vec<ArrayEntry>,
}

/// A fitted classifier.
#[derive(Debug, Clone)]
pub enum Fitted {
    Svm(SvmModel),
    Mlp(MlpModel),
}

/// A model ready to predict: header, scaler and classifier.
#[derive(Debug, Clone)]
pub struct TrainedModel {
    pub header: ModelHeader,
    pub scaler: Scaler,
    pub fitted: Fitted,
}

fn scale_of(spec: &ModelSpec) -> ScaleKind {
    match spec {
        ModelSpec::Svm(p) => p.scale,
        ModelSpec::Mlp(p) => p.scale,
    }
}

fn hex(d: &[u8]) -> String {
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of the training configuration as canonical JSON.
pub fn config_hash(
    spec: &ModelSpec,
    features: &[String],
    classes: &[String],
    t: &TrainingInfo,
) -> String {
    use sha2::{Digest, Sha256};
    let v = serde_json::json!({
        "spec": spec,
        "features": features,
        "classes": classes,
        "sessions": t.sessions,
        "labels": t.labels,
        "class_column": t.class_column,
    });
    hex(&Sha256::digest(v.to_string().as_bytes()))
}

/// SHA-256 (hex) of a file's bytes, read in blocks.
pub fn file_sha256(path: &Path) -> std::io::Result<String> {
    use sha2::{Digest, Sha256};
    let mut f = std::fs::File::open(path)?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = f.read(&mut buf)?;
        if n == 0 {
            return Ok(hex(&h.finalize()));
        }
        h.update(&buf[..n]);
    }
}

/// The rows of `table` whose `session` is one of `sessions` (every row when empty), in
/// table order; errors naming a session the table does not have.
pub fn session_rows(
    table: &crate::table::Table,
    sessions: &[String],
) -> Result<crate::table::Table, LearnError> {
    use crate::table::Column;
    if sessions.is_empty() {
        return Ok(table.clone());
    }
    let have = table.texts("session")?;
    for s in sessions {
        if !have.contains(s) {
            let mut known: Vec<&String> = have.iter().collect();
            known.sort();
            known.dedup();
            return Err(super::bad(
                "sessions",
                s,
                format!(
                    "{} has no such session (sessions: {})",
                    table.source.display(),
                    known
                        .iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
    }
    let keep: Vec<usize> = (0..have.len())
        .filter(|&i| sessions.contains(&have[i]))
        .collect();
    let mut out = crate::table::Table {
        metadata: table.metadata.clone(),
        source: table.source.clone(),
        ..Default::default()
    };
    for (name, col) in table.names.iter().zip(&table.columns) {
        let c = match col {
            Column::Num(v) => Column::Num(keep.iter().map(|&i| v[i]).collect()),
            Column::Int(v) => Column::Int(keep.iter().map(|&i| v[i]).collect()),
            Column::Str(v) => Column::Str(keep.iter().map(|&i| v[i].clone()).collect()),
        };
        out.push(name, c);
    }
    Ok(out)
}

/// Trains `spec` on every row of `data`, as a cross-validation fold trains on its training
/// rows: the scaler fitted on those rows, then the classifier on the scaled rows.
pub fn fit(
    data: &Dataset,
    spec: &ModelSpec,
    training: TrainingInfo,
) -> Result<TrainedModel, LearnError> {
    spec.check()?;
    let d = data.n_cols;
    let mut x = data.x.clone();
    let scale = scale_of(spec);
    let scaler = Scaler::fit(scale, &x, d);
    scaler.apply(&mut x);
    let fitted = match spec {
        ModelSpec::Svm(p) => Fitted::Svm(svm::train(
            &x,
            d,
            &data.y,
            data.n_classes(),
            &data.classes,
            p,
        )?),
        ModelSpec::Mlp(p) => Fitted::Mlp(mlp::train(&x, d, &data.y, data.n_classes(), p)?),
    };
    let training = TrainingInfo {
        rows: data.n_rows,
        class_counts: data.class_counts(),
        ..training
    };
    let header = ModelHeader {
        format: "engage-model".into(),
        format_version: FORMAT_VERSION,
        engage_version: env!("CARGO_PKG_VERSION").into(),
        features: data.features.clone(),
        classes: data.classes.clone(),
        spec: spec.clone(),
        scale,
        catalogue_hash: crate::catalogue::catalogue_hash(),
        config_hash: config_hash(spec, &data.features, &data.classes, &training),
        training,
        shape: shape_of(&fitted),
        cv: None,
        arrays: Vec::new(),
    };
    Ok(TrainedModel {
        header,
        scaler,
        fitted,
    })
}

fn shape_of(f: &Fitted) -> Shape {
    match f {
        Fitted::Svm(m) => Shape::Svm {
            kernel: match m.kernel {
                KernelFn::Rbf { .. } => "rbf".into(),
                KernelFn::Linear => "linear".into(),
            },
            n_support: m.sv.len(),
            pairs: m
                .pairs
                .iter()
                .map(|p| (p.first, p.second, p.coef.len()))
                .collect(),
        },
        Fitted::Mlp(m) => Shape::Mlp {
            layers: m.layers().iter().map(|l| (l.0, l.1)).collect(),
            epochs_run: m.epochs_run,
        },
    }
}

/// Per-class scores of an SVM from its one-vs-one decision values: votes plus the summed
/// confidences squashed into (-1/3, 1/3), as scikit-learn's `decision_function_shape="ovr"`.
fn svm_scores(m: &SvmModel, dec: &[f64], out: &mut [f64]) {
    let n = out.len();
    let mut conf = vec![0.0; n];
    out.iter_mut().for_each(|v| *v = 0.0);
    for (p, &d) in m.pairs.iter().zip(dec) {
        out[if d > 0.0 { p.first } else { p.second }] += 1.0;
        conf[p.first] += d;
        conf[p.second] -= d;
    }
    for (o, c) in out.iter_mut().zip(&conf) {
        *o += c / (3.0 * (c.abs() + 1.0));
    }
}

impl TrainedModel {
    pub fn n_classes(&self) -> usize {
        self.header.classes.len()
    }

    /// Classes and row-major per-class scores (`n_rows x n_classes`) of raw (unscaled)
    /// rows in the model's feature order. SVM scores are one-vs-rest decision values
    /// (class = libsvm's vote); MLP scores are the output units (class = largest).
    pub fn predict(&self, x_raw: &[f64], n_rows: usize) -> (Vec<usize>, Vec<f64>) {
        let mut x = x_raw.to_vec();
        self.scaler.apply(&mut x);
        let d = self.header.features.len();
        let nc = self.n_classes();
        let mut scores = vec![0.0; n_rows * nc];
        let classes = match &self.fitted {
            Fitted::Svm(m) => {
                for (row, out) in x.chunks_exact(d).zip(scores.chunks_exact_mut(nc)) {
                    svm_scores(m, &m.decision_values(row), out);
                }
                m.predict(&x, n_rows)
            }
            Fitted::Mlp(m) => {
                for (row, out) in x.chunks_exact(d).zip(scores.chunks_exact_mut(nc)) {
                    out.copy_from_slice(&m.outputs(row));
                }
                m.predict(&x, n_rows)
            }
        };
        (classes, scores)
    }

    /// Column indices of the model's features in `names`; errors naming the first missing one.
    pub fn feature_indices(&self, names: &[String], path: &Path) -> Result<Vec<usize>, ModelError> {
        self.header
            .features
            .iter()
            .map(|f| {
                names
                    .iter()
                    .position(|n| n == f)
                    .ok_or_else(|| ModelError::MissingFeature {
                        path: path.to_path_buf(),
                        column: f.clone(),
                        features: self.header.features.join(", "),
                    })
            })
            .collect()
    }

    /// The model's features of every row of `table` (row-major, model order). Errors: a
    /// table stamped with another catalogue, a missing or text column, a non-finite value.
    pub fn table_matrix(&self, table: &crate::table::Table) -> Result<Vec<f64>, ModelError> {
        let path = &table.source;
        if let Some(h) = table.metadata.get("catalogue_hash") {
            self.check_catalogue(h, path)?;
        }
        self.feature_indices(&table.names, path)?;
        let d = self.header.features.len();
        let n = table.n_rows();
        let mut x = vec![0.0; n * d];
        for (j, name) in self.header.features.iter().enumerate() {
            let col = table.numbers(name).map_err(LearnError::from)?;
            for (i, v) in col.into_iter().enumerate() {
                if !v.is_finite() {
                    return Err(ModelError::NonFinite {
                        path: path.clone(),
                        column: name.clone(),
                        row: i,
                        value: v,
                    });
                }
                x[i * d + j] = v;
            }
        }
        Ok(x)
    }

    /// Predictions for every row of `table`: its `session`, `time_nanos` and class columns
    /// when present, then `predicted` and one `score_<class>` column per class.
    pub fn predict_table(
        &self,
        table: &crate::table::Table,
    ) -> Result<crate::table::Table, ModelError> {
        use crate::table::{Column, Table};
        let x = self.table_matrix(table)?;
        let n = table.n_rows();
        let (classes, scores) = self.predict(&x, n);
        let mut out = Table::new();
        let keep = [
            "session",
            "time_nanos",
            self.header.training.class_column.as_str(),
        ];
        for (name, col) in table.names.iter().zip(&table.columns) {
            if keep.contains(&name.as_str()) {
                out.push(name, col.clone());
            }
        }
        out.push(
            "predicted",
            Column::Str(
                classes
                    .iter()
                    .map(|&c| self.header.classes[c].clone())
                    .collect(),
            ),
        );
        let nc = self.n_classes();
        for (c, name) in self.header.classes.iter().enumerate() {
            out.push(
                &format!("score_{name}"),
                Column::Num((0..n).map(|i| scores[i * nc + c]).collect()),
            );
        }
        out.metadata
            .insert("engage_version".into(), env!("CARGO_PKG_VERSION").into());
        out.metadata
            .insert("model_config_hash".into(), self.header.config_hash.clone());
        out.metadata
            .insert("catalogue_hash".into(), self.header.catalogue_hash.clone());
        Ok(out)
    }

    /// Errors when `found` (a table's or frames' catalogue hash) is not the model's.
    pub fn check_catalogue(&self, found: &str, path: &Path) -> Result<(), ModelError> {
        if found != self.header.catalogue_hash {
            return Err(ModelError::Catalogue {
                path: path.to_path_buf(),
                found: found.to_string(),
                expected: self.header.catalogue_hash.clone(),
            });
        }
        Ok(())
    }
}

mod file;

#[cfg(test)]
#[path = "model_tests.rs"]
mod tests;
