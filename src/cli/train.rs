//! `engage train`: fits an SVM or MLP on a whole table (or the sessions named) and writes a
//! model file (`corpus-schema/model.md`), optionally with cross-validated metrics.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;
use engage::learn::experiment::{apply_labels, LabelMap};
use engage::learn::model::{self, TrainingInfo};
use engage::learn::{self, Dataset, FoldKind, FoldSpec};
use engage::table::Table;

use super::cv::{model_spec, resolve_features, FoldKindArg, LabelsArg, ModelArg, ModelArgs};
use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct TrainArgs {
    /// Experiment config (TOML): its corpus, classes, features and model.
    #[arg(long, conflicts_with_all = ["input", "model"])]
    pub config: Option<PathBuf>,
    /// Table to learn from (.csv, .tsv or .parquet).
    #[arg(long, required_unless_present = "config")]
    pub input: Option<PathBuf>,
    /// Class column.
    #[arg(long = "class", default_value = "label")]
    pub class: String,
    #[arg(long, value_enum, required_unless_present = "config")]
    pub model: Option<ModelArg>,
    /// Feature columns (comma-separated) or one of telemeter, multimodal (multimodal32),
    /// full, all (every floating-point column but the class); default all.
    #[arg(long, value_delimiter = ',')]
    pub features: Vec<String>,
    /// Label map: five, or three (drops interact, leave_interact -> someone_around).
    #[arg(long, value_enum, default_value = "five")]
    pub labels: LabelsArg,
    /// Train only on these sessions (comma-separated values of the `session` column).
    #[arg(long, value_delimiter = ',')]
    pub sessions: Vec<String>,
    #[command(flatten)]
    pub params: ModelArgs,
    /// Seed (MLP weights and shuffling, cross-validation folds).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Also cross-validate the same configuration with this many folds and keep the metrics
    /// in the model file.
    #[arg(long)]
    pub cv: Option<usize>,
    /// Folds of --cv.
    #[arg(long, value_enum, default_value = "paper")]
    pub fold_kind: FoldKindArg,
    /// Where to write the model.
    #[arg(long)]
    pub out: PathBuf,
}

/// What to train, from a config or from the arguments.
struct Plan {
    input: PathBuf,
    class: String,
    labels: LabelMap,
    feature_set: String,
    features: Option<Vec<String>>,
    spec: learn::ModelSpec,
    seed: u64,
    folds: FoldSpec,
}

fn plan(args: &TrainArgs) -> anyhow::Result<Plan> {
    if let Some(cfg) = &args.config {
        let p = learn::load_experiment(cfg)?;
        let folds = FoldSpec {
            k: args.cv.unwrap_or(p.folds.k),
            ..p.folds.clone()
        };
        return Ok(Plan {
            input: p.input,
            class: p.class,
            labels: p.labels,
            feature_set: p.feature_set,
            features: Some(p.features),
            spec: p.model,
            seed: p.seed,
            folds,
        });
    }
    let named = match args.features.as_slice() {
        [one] if one == "multimodal32" => vec!["multimodal".to_string()],
        [one] if one == "all" => Vec::new(),
        other => other.to_vec(),
    };
    let feature_set = match named.as_slice() {
        [] => "all".to_string(),
        [one] if engage::catalogue::catalogue().set(one).is_some() => one.clone(),
        _ => "list".to_string(),
    };
    let kind = match args.fold_kind {
        FoldKindArg::Paper => FoldKind::Paper,
        FoldKindArg::Stratified => FoldKind::Stratified,
        FoldKindArg::Group => FoldKind::GroupKfold,
        FoldKindArg::Logo => FoldKind::LeaveOneGroupOut,
    };
    Ok(Plan {
        input: args.input.clone().expect("clap requires --input"),
        class: args.class.clone(),
        labels: if args.labels == LabelsArg::Three {
            LabelMap::Three
        } else {
            LabelMap::Five
        },
        feature_set,
        features: resolve_features(&named),
        spec: model_spec(
            args.model.expect("clap requires --model"),
            &args.params,
            args.seed,
        ),
        seed: args.seed,
        folds: FoldSpec {
            kind,
            k: args.cv.unwrap_or(10),
            max_train: 0,
        },
    })
}

pub fn run(ctx: &Context, args: TrainArgs) -> anyhow::Result<Outcome> {
    let p = plan(&args)?;
    let table = Table::read(&p.input)?;
    let table = model::session_rows(&table, &args.sessions)?;
    let grouped = matches!(
        p.folds.kind,
        FoldKind::GroupKfold | FoldKind::LeaveOneGroupOut
    );
    let data = Dataset::from_table(
        &table,
        &p.class,
        p.features.as_deref(),
        grouped.then_some("session"),
    )?;
    let data = apply_labels(&data, p.labels)?;
    let info = TrainingInfo {
        input: p.input.display().to_string(),
        input_hash: model::file_sha256(&p.input)
            .with_context(|| format!("reading {}", p.input.display()))?,
        sessions: args.sessions.clone(),
        class_column: p.class.clone(),
        labels: if p.labels == LabelMap::Three {
            "three"
        } else {
            "five"
        }
        .into(),
        feature_set: p.feature_set.clone(),
        table_catalogue_hash: table.metadata.get("catalogue_hash").cloned(),
        ..Default::default()
    };
    let pb = ctx.progress(1, "train");
    let mut m = model::fit(&data, &p.spec, info)?;
    pb.finish_and_clear();
    if args.cv.is_some() {
        let n = learn::crossval::split(&data, &p.folds, p.seed)?.folds.len();
        let pb = ctx.progress(n as u64, "folds");
        let r = learn::cross_validate(&data, &p.spec, &p.folds, p.seed, &|_| pb.inc(1))?;
        pb.finish_and_clear();
        m.header.cv = Some(r);
    }
    m.write(&args.out)?;
    let h = &m.header;
    println!(
        "{} on {} rows x {} features ({}), classes: {}",
        p.spec.name(),
        h.training.rows,
        h.features.len(),
        h.training.feature_set,
        h.classes.join(", ")
    );
    if let Some(r) = &h.cv {
        println!(
            "{} folds ({}): accuracy {:.4}  kappa {:.4}  macro F1 {:.4}",
            r.n_folds,
            r.config.folds.kind.as_str(),
            r.accuracy,
            r.pooled.kappa,
            r.pooled.macro_avg.f1
        );
    }
    println!("model written to {}", args.out.display());
    Ok(Outcome::Ok)
}
