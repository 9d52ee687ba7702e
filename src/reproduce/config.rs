//! The reproduce configuration (`experiments/*.toml`): raw TOML with unknown keys rejected,
//! checked into a [`Plan`] that the stages run. Every default is documented on its field.

use crate::config::ParamError;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::extract::ExtractConfig;

/// An experiment of the paper (plus the two that go beyond it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize, PartialOrd, Ord)]
#[serde(rename_all = "snake_case")]
pub enum Experiment {
    /// "The dataset in numbers": frames, duration, participants, interactions, class shares, fold sizes.
    Dataset,
    /// First experiment: MLP and SVM, 5 classes, telemeter and multimodal sets.
    First,
    /// MRMR on the 32 features: ranking and the precision/recall curves against k.
    Mrmr,
    /// k-means check of leave_interact vs someone_around.
    Kmeans,
    /// Second experiment: 3-class SVM; MRMR over all 99 features.
    Second,
    /// Beyond the paper: the first experiment's tables under folds grouped by session.
    Grouped,
    /// Beyond the paper: how early will_interact is detected, false alarms per hour.
    Anticipation,
}

impl Experiment {
    pub const ALL: [Experiment; 7] = [
        Experiment::Dataset,
        Experiment::First,
        Experiment::Mrmr,
        Experiment::Kmeans,
        Experiment::Second,
        Experiment::Grouped,
        Experiment::Anticipation,
    ];
}

/// Where the corpus comes from.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct CorpusSection {
    /// Corpus directory (recordings/, notes/). Relative paths are relative to the current
    /// directory. Default `corpus/paper`.
    #[serde(default = "default_corpus_dir")]
    pub dir: PathBuf,
    /// Simulation config used when `dir` holds no recordings yet. Default none: a real corpus.
    #[serde(default)]
    pub simulate: Option<PathBuf>,
}

fn default_corpus_dir() -> PathBuf {
    PathBuf::from("corpus/paper")
}

impl Default for CorpusSection {
    fn default() -> Self {
        Self {
            dir: default_corpus_dir(),
            simulate: None,
        }
    }
}

/// Cross-validation settings shared by every classification of the run.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct CvSection {
    /// Number of folds. Default 10, as the paper.
    pub folds: usize,
    /// `paper` (stratified, remainders let aside), `stratified`, or `group`. Default `paper`.
    pub fold_kind: String,
    /// Training frames per fold kept for the SVM (stratified subsample), 0 = all. Default 0.
    pub svm_max_train: usize,
    /// Training frames per fold kept for the MLP, 0 = all. Default 0.
    pub mlp_max_train: usize,
    /// SVM C. Default 1.0 (scikit-learn's default).
    pub svm_c: f64,
    /// SVM gamma: `auto` (1/n_features, scikit-learn's default in the paper's era), `scale`, or a number. Default `auto`.
    pub svm_gamma: String,
    /// MLP epochs. Default 500 (Weka's default).
    pub mlp_epochs: usize,
    /// Consecutive will_interact frames that make a detection (anticipation). Default 5 (0.4 s).
    pub detect_frames: usize,
    /// SVM kernel cache per binary problem in MB; 0 = sized to the machine (an eighth of the
    /// available memory shared by the worker threads, between 200 and 512 MB). Default 0.
    /// The cache changes the time of a fit, never its result.
    pub svm_cache_mb: f64,
}

impl Default for CvSection {
    fn default() -> Self {
        Self {
            folds: 10,
            fold_kind: "paper".into(),
            svm_max_train: 0,
            mlp_max_train: 0,
            svm_c: 1.0,
            svm_gamma: "auto".into(),
            mlp_epochs: 500,
            detect_frames: 5,
            svm_cache_mb: 0.0,
        }
    }
}

/// MRMR settings.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct MrmrSection {
    /// `miq`, `mid`, `fcq` or `fcd`. Default `miq`.
    pub method: String,
    /// Discretisation threshold in standard deviations (Peng's program: 1.0). Default 1.0.
    pub threshold: f64,
    /// Largest k of the curve (the 32 features). Default 32.
    pub curve_max_k: usize,
    /// Folds of each curve point. Default 10.
    pub curve_folds: usize,
    /// Training frames per fold for each curve point, 0 = all. Default 0.
    pub curve_max_train: usize,
    /// Start each curve point's fit of a fold from the previous point's solution on that
    /// fold (k - 1 features): the same optimum to the solver's tolerance, in fewer steps.
    /// `false` fits every point from zero. Default true.
    pub curve_warm_start: bool,
    /// With `curve_warm_start`, the smallest k whose fits start from the point before;
    /// smaller points fit from zero. Over the first features one more feature changes the
    /// kernel (gamma is 1/k) and the solution so much that the previous solution is a worse
    /// start than zero. The results do not depend on it (the same optimum to the solver's
    /// tolerance either way). Measured on the simulated paper-scale corpus (folds 0 and 5,
    /// 142,353 training frames): k = 2 and 3 took 38 and 24-27 s from zero against 52-58
    /// and 37-40 s warm, k = 4 and 5 13 s and 8-10 s warm against 23-28 s from zero.
    /// Default 4.
    pub curve_warm_min_k: usize,
    /// Features shown of the 99-feature ranking. Default 20.
    pub top_full: usize,
}

impl Default for MrmrSection {
    fn default() -> Self {
        Self {
            method: "miq".into(),
            threshold: 1.0,
            curve_max_k: 32,
            curve_folds: 10,
            curve_max_train: 0,
            curve_warm_start: true,
            curve_warm_min_k: 4,
            top_full: 20,
        }
    }
}

/// k-means check settings.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct KmeansSection {
    /// Smallest and largest k. Default 2 and 1500, as the paper.
    pub k_min: usize,
    pub k_max: usize,
    /// Number of log-spaced k values between them. Default 12.
    pub grid: usize,
    /// Features: `top7` (the MRMR top 7, as the paper), `multimodal` (the 32). Default `top7`.
    pub features: String,
    /// The two classes compared. Default leave_interact and someone_around.
    pub classes: Vec<String>,
    /// Frames kept (stratified subsample) for clustering, 0 = all. Default 0.
    pub max_frames: usize,
}

impl Default for KmeansSection {
    fn default() -> Self {
        Self {
            k_min: 2,
            k_max: 1500,
            grid: 12,
            features: "top7".into(),
            classes: vec!["leave_interact".into(), "someone_around".into()],
            max_frames: 0,
        }
    }
}

/// The whole file.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct ReproduceConfig {
    /// Seed of every random choice of the run. Default 0.
    #[serde(default)]
    pub seed: u64,
    /// Output directory. Default `out/paper`.
    #[serde(default = "default_out")]
    pub out: PathBuf,
    /// Experiments to run. Default all.
    #[serde(default = "all_experiments")]
    pub run: Vec<Experiment>,
    #[serde(default)]
    pub corpus: CorpusSection,
    #[serde(default)]
    pub extract: ExtractConfig,
    /// Labeling parameters (`corpus-schema/labels.md`); default the documented ones.
    #[serde(default)]
    pub label: Option<toml::Value>,
    #[serde(default)]
    pub cv: CvSection,
    #[serde(default)]
    pub mrmr: MrmrSection,
    #[serde(default)]
    pub kmeans: KmeansSection,
    /// A note printed in the report about what this config subsamples or shortens.
    #[serde(default)]
    pub note: String,
}

fn load_value(path: &Path, depth: usize) -> Result<toml::Value, String> {
    if depth > 8 {
        return Err(format!("{}: `base` chain too deep", path.display()));
    }
    let text = crate::config::read(path).map_err(|e| e.to_string())?;
    let mut value: toml::Value = crate::config::parse(path, &text).map_err(|e| e.to_string())?;
    let base = value.as_table_mut().and_then(|t| t.remove("base"));
    match base {
        None => Ok(value),
        Some(toml::Value::String(b)) => {
            let bp = path.parent().unwrap_or(Path::new(".")).join(b);
            let mut merged = load_value(&bp, depth + 1)?;
            merge(&mut merged, value);
            Ok(merged)
        }
        Some(other) => Err(format!(
            "{}: base = {other} must be a file name",
            path.display()
        )),
    }
}

fn merge(into: &mut toml::Value, over: toml::Value) {
    match (into, over) {
        (toml::Value::Table(a), toml::Value::Table(b)) => {
            for (k, v) in b {
                match a.get_mut(&k) {
                    Some(existing) if existing.is_table() && v.is_table() => merge(existing, v),
                    _ => {
                        a.insert(k, v);
                    }
                }
            }
        }
        (slot, v) => *slot = v,
    }
}

fn default_out() -> PathBuf {
    PathBuf::from("out/paper")
}

fn all_experiments() -> Vec<Experiment> {
    Experiment::ALL.to_vec()
}

impl ReproduceConfig {
    /// Reads and checks a config file; errors name the file and the bad value. A file may
    /// start from another with `base = "other.toml"` (relative to itself): its tables are
    /// merged key by key over the base's.
    pub fn load(path: &Path) -> Result<Self, String> {
        let value = load_value(path, 0)?;
        let cfg: Self = value
            .try_into()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        cfg.check()
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(cfg)
    }

    pub fn check(&self) -> Result<(), ParamError> {
        self.extract.check()?;
        if self.cv.folds < 2 {
            return Err(ParamError::new(
                "cv.folds",
                self.cv.folds,
                "must be at least 2",
            ));
        }
        if !["paper", "stratified", "group"].contains(&self.cv.fold_kind.as_str()) {
            return Err(ParamError::new(
                "cv.fold_kind",
                format!("{:?}", self.cv.fold_kind),
                "must be paper, stratified or group",
            ));
        }
        if !(self.cv.svm_c > 0.0) {
            return Err(ParamError::new(
                "cv.svm_c",
                self.cv.svm_c,
                "must be positive",
            ));
        }
        if !["miq", "mid", "fcq", "fcd"].contains(&self.mrmr.method.as_str()) {
            return Err(ParamError::new(
                "mrmr.method",
                format!("{:?}", self.mrmr.method),
                "must be miq, mid, fcq or fcd",
            ));
        }
        if self.mrmr.curve_max_k == 0 || self.mrmr.curve_max_k > 32 {
            return Err(ParamError::new(
                "mrmr.curve_max_k",
                self.mrmr.curve_max_k,
                "must be in 1..=32",
            ));
        }
        if self.kmeans.k_min < 2 || self.kmeans.k_max < self.kmeans.k_min || self.kmeans.grid == 0 {
            return Err(ParamError::new(
                "kmeans.k_min/k_max/grid",
                format!(
                    "{}/{}/{}",
                    self.kmeans.k_min, self.kmeans.k_max, self.kmeans.grid
                ),
                "must satisfy 2 <= k_min <= k_max, grid >= 1",
            ));
        }
        if self.kmeans.classes.len() != 2 {
            return Err(ParamError::new(
                "kmeans.classes",
                format!("{:?}", self.kmeans.classes),
                "must name two classes",
            ));
        }
        if !["top7", "multimodal"].contains(&self.kmeans.features.as_str()) {
            return Err(ParamError::new(
                "kmeans.features",
                format!("{:?}", self.kmeans.features),
                "must be top7 or multimodal",
            ));
        }
        Ok(())
    }

    /// The k values of the k-means grid: log-spaced, distinct, sorted.
    pub fn kmeans_grid(&self) -> Vec<usize> {
        let (a, b, n) = (
            self.kmeans.k_min as f64,
            self.kmeans.k_max as f64,
            self.kmeans.grid,
        );
        let mut v: Vec<usize> = if n == 1 {
            vec![self.kmeans.k_max]
        } else {
            (0..n)
                .map(|i| (a * (b / a).powf(i as f64 / (n - 1) as f64)).round() as usize)
                .collect()
        };
        v.sort_unstable();
        v.dedup();
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_configs_parse_and_check() {
        for f in [
            "paper.toml",
            "quick.toml",
            "ci.toml",
            "dataset.toml",
            "first.toml",
            "mrmr.toml",
            "kmeans.toml",
            "second.toml",
            "beyond.toml",
        ] {
            let p = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("experiments")
                .join(f);
            ReproduceConfig::load(&p).unwrap();
        }
        // The default config is the paper at full size: nothing subsampled, no note saying so.
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("experiments/paper.toml");
        let c = ReproduceConfig::load(&p).unwrap();
        assert_eq!(
            (
                c.cv.svm_max_train,
                c.cv.mlp_max_train,
                c.mrmr.curve_max_train
            ),
            (0, 0, 0)
        );
        assert_eq!(
            (c.cv.folds, c.mrmr.curve_folds, c.kmeans.max_frames),
            (10, 10, 0)
        );
        assert!(c.note.is_empty());
    }

    #[test]
    fn unknown_keys_and_bad_values_are_named() {
        let e = toml::from_str::<ReproduceConfig>("sed = 1")
            .unwrap_err()
            .to_string();
        assert!(e.contains("sed"), "{e}");
        let mut c: ReproduceConfig = toml::from_str("").unwrap();
        c.cv.folds = 1;
        let e = c.check().unwrap_err();
        assert_eq!((e.name.as_str(), e.value.as_str()), ("cv.folds", "1"));
        assert!(
            e.to_string().contains("cv.folds = 1 must be at least 2"),
            "{e}"
        );
        let c: ReproduceConfig =
            toml::from_str("[kmeans]\nk_min = 2\nk_max = 1500\ngrid = 5").unwrap();
        assert_eq!(c.kmeans_grid(), vec![2, 10, 55, 287, 1500]);
    }
}
