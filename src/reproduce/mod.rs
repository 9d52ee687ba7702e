//! `engage reproduce`: the paper end to end — simulate (or take a given corpus), extract,
//! label, then every experiment of the config — and its tables, figures and REPORT.md,
//! each next to the paper's own numbers.

mod classify;
pub mod config;
mod data;
mod features;
mod output;
pub mod paper;
mod sections;

use std::path::{Path, PathBuf};
use std::time::Instant;

pub use config::{Experiment, ReproduceConfig};

use crate::extract::{self, CorpusJob};
use crate::table::Table;
use output::Output;

/// Why a reproduction stopped.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{0}")]
    Config(String),
    #[error(transparent)]
    Param(#[from] crate::config::ParamError),
    #[error("{0} has no recordings and the config names no simulation to make them")]
    NoCorpus(PathBuf),
    #[error(transparent)]
    Simulate(#[from] crate::simulate::SimError),
    #[error(transparent)]
    Extract(#[from] crate::extract::ExtractError),
    #[error(transparent)]
    Label(#[from] crate::labels::LabelError),
    #[error(transparent)]
    Table(#[from] crate::table::TableError),
    #[error(transparent)]
    Learn(#[from] crate::learn::LearnError),
    #[error(transparent)]
    Select(#[from] crate::select::SelectError),
    #[error(transparent)]
    Report(#[from] crate::report::ReportError),
}

/// Progress of a run, for the CLI's bars.
pub enum Event {
    /// A stage starts with `total` steps.
    Stage { name: &'static str, total: usize },
    /// One step of the current stage is done.
    Tick(String),
    /// The classifier fits of the whole run are about to start; `total` is their expected
    /// cost in the units of [`crate::learn::fit_cost`].
    Fits { total: f64 },
    /// One classifier fit (a fold) is done.
    Fit { cost: f64, msg: String },
}

/// What the command line may change in a config.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    pub corpus: Option<PathBuf>,
    pub out: Option<PathBuf>,
}

/// What a run did.
#[derive(Debug, Clone)]
pub struct RunSummary {
    pub report: PathBuf,
    /// Seconds per stage, in order.
    pub timings: Vec<(String, f64)>,
    /// Warnings worth exit code 3 (label contradictions left).
    pub warnings: usize,
}

/// Shared by the experiment stages.
pub(crate) struct Run<'a> {
    pub cfg: &'a ReproduceConfig,
    pub corpus: Table,
    pub out: Output,
    pub on_event: &'a (dyn Fn(Event) + Sync),
    pub timings: Vec<(String, f64)>,
    /// Top-7 MRMR features found by the MRMR stage (used by k-means), when it ran.
    pub top7: Option<Vec<String>>,
    /// Every model fit of the run, for the cost estimate with other tools.
    pub fits: Vec<FitRecord>,
    /// Out-of-fold SVM predictions of the first experiment, per feature set, reused by the
    /// anticipation figures: (set, classes, truth, predictions).
    pub svm_oof: Vec<OofSet>,
    /// The first experiment's five-class SVM cross-validations, which the MRMR curve takes
    /// for its points with the same features and folds instead of fitting them again.
    pub svm_cvs: Vec<DoneSvmCv>,
}

/// A five-class SVM cross-validation already run: its results name, features (in the
/// dataset's column order), folds and report.
pub(crate) struct DoneSvmCv {
    pub name: String,
    pub features: Vec<String>,
    pub spec: crate::learn::FoldSpec,
    pub report: crate::learn::CvReport,
}

/// Out-of-fold predictions of one cross-validation.
pub(crate) struct OofSet {
    pub set: String,
    pub classes: Vec<String>,
    pub truth: Vec<usize>,
    pub pred: Vec<Option<usize>>,
}

/// One classifier fit and its prediction, as timed.
#[derive(Debug, Clone, serde::Serialize)]
pub struct FitRecord {
    pub model: String,
    pub n_train: usize,
    pub n_test: usize,
    pub n_features: usize,
    pub seconds: f64,
}

impl Run<'_> {
    pub fn stage(&self, name: &'static str, total: usize) {
        (self.on_event)(Event::Stage { name, total });
    }
    pub fn tick(&self, msg: impl Into<String>) {
        (self.on_event)(Event::Tick(msg.into()));
    }
}

/// The names of a catalogue feature set (`telemeter`, `multimodal`, `full`), in catalogue order.
fn set_names(set: &str) -> Vec<String> {
    crate::catalogue::catalogue()
        .set(set)
        .expect("known set")
        .iter()
        .map(|f| f.name.clone())
        .collect()
}

fn has_recordings(dir: &Path) -> bool {
    extract::corpus_recordings(dir).is_ok()
}

/// Runs the configured experiments and writes the report; returns where it is.
pub fn run(
    cfg: &ReproduceConfig,
    opts: &RunOptions,
    on_event: &(dyn Fn(Event) + Sync),
) -> Result<RunSummary, ReproduceError> {
    cfg.check()?;
    let start = Instant::now();
    let out_dir = opts.out.clone().unwrap_or_else(|| cfg.out.clone());
    let corpus_dir = opts
        .corpus
        .clone()
        .unwrap_or_else(|| cfg.corpus.dir.clone());
    let mut timings = Vec::new();
    let mut simulated = None;

    if !has_recordings(&corpus_dir) {
        let Some(sim_path) = cfg
            .corpus
            .simulate
            .as_ref()
            .filter(|_| opts.corpus.is_none())
        else {
            return Err(ReproduceError::NoCorpus(corpus_dir));
        };
        let t = Instant::now();
        let sim = crate::simulate::SimConfig::load(sim_path)?;
        let plan = crate::simulate::plan_corpus(&sim)?;
        on_event(Event::Stage {
            name: "simulate",
            total: plan.sessions.len(),
        });
        let summary = crate::simulate::run(&sim, None, &corpus_dir, &|done, _| {
            if done > 0 {
                on_event(Event::Tick(format!("{done} sessions")));
            }
        })?;
        simulated = Some((sim_path.clone(), summary));
        timings.push(("simulate".to_string(), t.elapsed().as_secs_f64()));
    }

    let t = Instant::now();
    let n = extract::corpus_recordings(&corpus_dir)?.len();
    on_event(Event::Stage {
        name: "extract",
        total: n,
    });
    let job = CorpusJob {
        corpus: corpus_dir.clone(),
        ..Default::default()
    };
    let extracted = extract::extract_corpus(&job, &cfg.extract, &|s| {
        on_event(Event::Tick(s.to_string()))
    })?;
    timings.push(("extract".to_string(), t.elapsed().as_secs_f64()));

    let t = Instant::now();
    let params: crate::labels::LabelParams = match &cfg.label {
        None => Default::default(),
        Some(v) => v
            .clone()
            .try_into()
            .map_err(|e| ReproduceError::Config(format!("[label]: {e}")))?,
    };
    on_event(Event::Stage {
        name: "label",
        total: n,
    });
    let tick = |s: &str| on_event(Event::Tick(s.to_string()));
    let opts_l = crate::labels::LabelOptions {
        params,
        progress: Some(&tick),
        ..Default::default()
    };
    let labeled = crate::labels::label_corpus_with(&corpus_dir, &opts_l)?;
    let warnings = labeled.unresolved();
    timings.push(("label".to_string(), t.elapsed().as_secs_f64()));

    let corpus = Table::read(&labeled.out)?;
    let mut run = Run {
        cfg,
        corpus,
        out: Output::default(),
        on_event,
        timings,
        top7: None,
        fits: Vec::new(),
        svm_oof: Vec::new(),
        svm_cvs: Vec::new(),
    };
    let mut order = cfg.run.clone();
    order.sort();
    order.dedup();
    on_event(Event::Fits {
        total: classify::planned_cost(&run)?,
    });
    for exp in order {
        let t = Instant::now();
        match exp {
            Experiment::Dataset => sections::dataset(&mut run)?,
            Experiment::First => classify::first(&mut run)?,
            Experiment::Mrmr => features::mrmr32(&mut run)?,
            Experiment::Kmeans => features::kmeans(&mut run)?,
            Experiment::Second => {
                classify::second(&mut run)?;
                features::mrmr99(&mut run)?;
            }
            Experiment::Grouped => classify::grouped(&mut run)?,
            Experiment::Anticipation => classify::anticipation(&mut run)?,
        }
        run.timings
            .push((format!("{exp:?}").to_lowercase(), t.elapsed().as_secs_f64()));
    }
    let total = start.elapsed().as_secs_f64();
    run.timings.push(("total".to_string(), total));
    let preamble = sections::preamble(cfg, &corpus_dir, simulated.as_ref(), &extracted, &labeled);
    let appendix = sections::appendix(cfg, &run.timings, &run.fits);
    let report = run.out.write(&out_dir, &preamble, &appendix)?;
    Ok(RunSummary {
        report,
        timings: run.timings,
        warnings,
    })
}
