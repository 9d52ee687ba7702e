//! Experiment configs (`experiments/<exp>.toml`): a raw TOML struct (unknown keys are
//! errors) checked into an [`ExperimentPlan`] (corpus path, class column, label map,
//! resolved feature names, model, folds, seed, output path) that builds its dataset.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::crossval::ModelSpec;
use super::dataset::Dataset;
use super::folds::FoldSpec;
use super::LearnError;
use crate::catalogue::{catalogue, Label};

/// A feature set by name (`telemeter`, `multimodal`, `full`) or as a list of columns.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum FeatureSel {
    Named(String),
    List(Vec<String>),
}

/// The TOML as written.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawExperiment {
    /// Name of the results file; default the config's file stem.
    pub name: Option<String>,
    /// Corpus table (Parquet or CSV), relative to the working directory.
    pub input: PathBuf,
    /// Class column; default `label`.
    pub class: Option<String>,
    /// `five` (default) or `three` (drops `interact`, `leave_interact` becomes `someone_around`).
    pub labels: Option<String>,
    /// Default `multimodal`.
    pub features: Option<FeatureSel>,
    /// Group column for grouped folds (`session`, `participant`).
    pub group: Option<String>,
    /// Default 0.
    pub seed: Option<u64>,
    pub model: ModelSpec,
    #[serde(default)]
    pub folds: FoldSpec,
    /// Results JSON; default `results/<name>.json`.
    pub output: Option<PathBuf>,
}

/// The paper's two label sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LabelMap {
    Five,
    Three,
}

/// A checked experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentPlan {
    pub name: String,
    pub input: PathBuf,
    pub class: String,
    pub labels: LabelMap,
    pub feature_set: String,
    pub features: Vec<String>,
    pub group: Option<String>,
    pub seed: u64,
    pub model: ModelSpec,
    pub folds: FoldSpec,
    pub output: PathBuf,
}

/// Reads and checks an experiment config; `input` and `output` are taken as written
/// (relative to the working directory).
pub fn load_experiment(path: &Path) -> Result<ExperimentPlan, LearnError> {
    let raw: RawExperiment = crate::config::parse(path, &crate::config::read(path)?)?;
    plan(raw, path)
}

/// Reads and checks an experiment config with its `input` and `output` taken relative to
/// the config's directory (the default output, `results/<name>.json`, stays relative to
/// the working directory).
pub fn load_experiment_beside(path: &Path) -> Result<ExperimentPlan, LearnError> {
    let mut raw: RawExperiment = crate::config::parse(path, &crate::config::read(path)?)?;
    let dir = path.parent().unwrap_or(Path::new(""));
    raw.input = dir.join(&raw.input);
    raw.output = raw.output.map(|o| dir.join(o));
    plan(raw, path)
}

/// Checks a raw config; `path` names it in errors and gives the default name.
pub fn plan(raw: RawExperiment, path: &Path) -> Result<ExperimentPlan, LearnError> {
    let cfg = |detail: String| LearnError::Config {
        path: path.to_path_buf(),
        detail,
    };
    let labels = match raw.labels.as_deref().unwrap_or("five") {
        "five" => LabelMap::Five,
        "three" => LabelMap::Three,
        other => {
            return Err(cfg(format!(
                "labels = {other:?}: expected \"five\" or \"three\""
            )))
        }
    };
    let (feature_set, features) = match raw
        .features
        .unwrap_or(FeatureSel::Named("multimodal".into()))
    {
        FeatureSel::Named(n) => {
            let set = catalogue().set(&n).ok_or_else(|| {
                cfg(format!(
                    "features = {n:?}: expected telemeter, multimodal, full or a list of columns"
                ))
            })?;
            (n, set.iter().map(|f| f.name.clone()).collect())
        }
        FeatureSel::List(l) if l.is_empty() => {
            return Err(cfg("features = []: the feature set is empty".into()))
        }
        FeatureSel::List(l) => ("list".to_string(), l),
    };
    raw.model.check().map_err(|e| cfg(e.to_string()))?;
    raw.folds.check().map_err(|e| cfg(e.to_string()))?;
    let name = raw.name.unwrap_or_else(|| {
        path.file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("experiment")
            .to_string()
    });
    let output = raw
        .output
        .unwrap_or_else(|| PathBuf::from("results").join(format!("{name}.json")));
    Ok(ExperimentPlan {
        name,
        input: raw.input,
        class: raw.class.unwrap_or_else(|| "label".into()),
        labels,
        feature_set,
        features,
        group: raw.group,
        seed: raw.seed.unwrap_or(0),
        model: raw.model,
        folds: raw.folds,
        output,
    })
}

impl ExperimentPlan {
    /// Reads the corpus and builds the dataset with the label map applied.
    pub fn dataset(&self) -> Result<Dataset, LearnError> {
        let table = crate::table::Table::read(&self.input)?;
        let d = Dataset::from_table(
            &table,
            &self.class,
            Some(&self.features),
            self.group.as_deref(),
        )?;
        apply_labels(&d, self.labels)
    }

    /// Provenance for the report.
    pub fn source(&self) -> BTreeMap<String, String> {
        BTreeMap::from([
            ("experiment".to_string(), self.name.clone()),
            ("input".to_string(), self.input.display().to_string()),
            (
                "labels".to_string(),
                if self.labels == LabelMap::Five {
                    "five"
                } else {
                    "three"
                }
                .to_string(),
            ),
            ("feature_set".to_string(), self.feature_set.clone()),
        ])
    }
}

/// The three-class map of the paper's second experiment; class names must be engage labels.
pub fn apply_labels(d: &Dataset, map: LabelMap) -> Result<Dataset, LearnError> {
    if map == LabelMap::Five {
        return Ok(d.clone());
    }
    if let Some(bad) = d.classes.iter().find(|c| Label::parse(c).is_none()) {
        return Err(super::bad(
            "labels",
            "three",
            format!("class {bad:?} is not one of engage's five labels"),
        ));
    }
    d.relabel(|c| {
        Label::parse(c)
            .and_then(Label::three_class)
            .map(|l| l.as_str().to_string())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_checks_and_maps_labels() {
        let p = Path::new("experiments/svm_multimodal.toml");
        let raw: RawExperiment = toml::from_str(
            "input = \"corpus.parquet\"\nlabels = \"three\"\nfeatures = \"telemeter\"\nseed = 4\n[model]\nkind = \"svm\"\nc = 2\n[folds]\nkind = \"stratified\"\nk = 5\n",
        )
        .unwrap();
        let plan = plan(raw, p).unwrap();
        assert_eq!(plan.name, "svm_multimodal");
        assert_eq!(plan.output, PathBuf::from("results/svm_multimodal.json"));
        assert_eq!(
            plan.features,
            ["cible_x", "cible_y", "cible_dx", "cible_dy", "cible_dist"]
        );
        assert_eq!(
            (plan.class.as_str(), plan.seed, plan.folds.k),
            ("label", 4, 5)
        );
        let bad = |t: &str| plan_str(t).unwrap_err().to_string();
        assert!(bad("input = \"x\"\nmodle = 1\n[model]\nkind = \"svm\"").contains("modle"));
        assert!(bad("input = \"x\"\nlabels = \"four\"\n[model]\nkind = \"svm\"").contains("four"));
        assert!(
            bad("input = \"x\"\nfeatures = \"most\"\n[model]\nkind = \"svm\"").contains("most")
        );
        assert!(bad("input = \"x\"\nfeatures = []\n[model]\nkind = \"svm\"").contains("empty"));
        assert!(bad("input = \"x\"\n[model]\nkind = \"svm\"\nc = 0").contains("svm.c"));
        let labels: Vec<String> = [
            "interact",
            "leave_interact",
            "no_one",
            "will_interact",
            "someone_around",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let d = Dataset::new(
            vec![0.0, 1.0, 2.0, 3.0, 4.0],
            1,
            &labels,
            vec!["f".into()],
            None,
        )
        .unwrap();
        let t = apply_labels(&d, LabelMap::Three).unwrap();
        assert_eq!(t.classes, ["no_one", "someone_around", "will_interact"]);
        assert_eq!(t.n_rows, 4);
        assert_eq!(t.x, [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(t.y, [1, 0, 2, 1]);
        let odd = Dataset::new(
            vec![0.0, 1.0],
            1,
            &["x".into(), "y".into()],
            vec!["f".into()],
            None,
        )
        .unwrap();
        assert!(apply_labels(&odd, LabelMap::Three)
            .unwrap_err()
            .to_string()
            .contains("\"x\""));
    }

    fn plan_str(t: &str) -> Result<ExperimentPlan, LearnError> {
        let p = Path::new("e.toml");
        let raw: RawExperiment = toml::from_str(t).map_err(|e| LearnError::Config {
            path: p.into(),
            detail: e.to_string(),
        })?;
        plan(raw, p)
    }
}
