//! `engage cv`: cross-validate an SVM or MLP on any CSV/Parquet table or from an experiment
//! config; `--fold i` runs one fold (a partial report), `engage cv merge` joins parts.
//! Paths in a config resolve against the config's directory, so a config runs the same from
//! any working directory (a cluster job's is rarely the submitter's).

use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::{Args, Subcommand, ValueEnum};
use engage::catalogue::catalogue;
use engage::learn::experiment::{apply_labels, LabelMap};
use engage::learn::{
    self, CvReport, Dataset, FoldKind, FoldSpec, Gamma, Kernel, Metrics, MlpParams, ModelSpec,
    SvmParams,
};
use engage::table::Table;

use super::{Context, Outcome};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    Svm,
    Mlp,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FoldKindArg {
    /// Each class cut into k equal parts, remainders let aside (the paper).
    Paper,
    /// Every row used (scikit-learn's StratifiedKFold).
    Stratified,
    /// Whole groups per fold (GroupKFold); needs --group.
    Group,
    /// One fold per group; needs --group (a column of fold numbers replays given folds).
    Logo,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LabelsArg {
    Five,
    Three,
}

#[derive(Debug, Subcommand, PartialEq)]
pub enum CvCommand {
    /// Join partial reports (from --fold i runs) into one report.
    Merge {
        /// Partial report JSON files.
        #[arg(required = true)]
        parts: Vec<PathBuf>,
        /// Where to write the merged report.
        #[arg(long)]
        out: PathBuf,
    },
    /// Write the tables of reports (summary and per-class, Markdown, LaTeX and CSV) to a
    /// directory: cv_summary.{md,tex,csv}, cv_classes.{md,tex,csv}.
    Table {
        /// Report JSON files (each named by its file stem in the tables).
        #[arg(required = true)]
        reports: Vec<PathBuf>,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(Debug, Args, PartialEq)]
#[command(args_conflicts_with_subcommands = true)]
pub struct CvArgs {
    #[command(subcommand)]
    pub command: Option<CvCommand>,
    /// Experiment config (TOML); writes results/<name>.json unless --out is given.
    #[arg(long, conflicts_with_all = ["model"])]
    pub config: Option<PathBuf>,
    /// Table to learn from (.csv, .tsv or .parquet); with --config, replaces the config's input.
    #[arg(long, required_unless_present_any = ["config"])]
    pub input: Option<PathBuf>,
    /// Class column.
    #[arg(long = "class", default_value = "label")]
    pub class: String,
    #[arg(long, value_enum, required_unless_present_any = ["config"])]
    pub model: Option<ModelArg>,
    /// Feature columns (comma-separated) or one of telemeter, multimodal, full; default the
    /// catalogue's features the table has, else every floating-point column but the class
    /// and group (the report's config.features lists them).
    #[arg(long, value_delimiter = ',')]
    pub features: Vec<String>,
    /// Label map: five, or three (drops interact, leave_interact -> someone_around).
    #[arg(long, value_enum, default_value = "five")]
    pub labels: LabelsArg,
    #[arg(long, default_value_t = 10)]
    pub folds: usize,
    #[arg(long, value_enum, default_value = "paper")]
    pub fold_kind: FoldKindArg,
    /// Group column (session, participant) for grouped folds.
    #[arg(long)]
    pub group: Option<String>,
    #[command(flatten)]
    pub params: ModelArgs,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Run only fold i (0-based) and write a partial report.
    #[arg(long)]
    pub fold: Option<usize>,
    /// Print the number of folds the run has (the array size of a cluster job) and exit.
    #[arg(long)]
    pub count_folds: bool,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Leave out (with a warning) a column of numbers holding some text, instead of
    /// refusing the table.
    #[arg(long)]
    pub skip_text_columns: bool,
    /// Write the report JSON here.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum KernelArg {
    Rbf,
    Linear,
}

/// The classifier's parameters on the command line (`engage cv` and `engage train`).
#[derive(Debug, Args, PartialEq, Clone, Default)]
pub struct ModelArgs {
    /// SVM penalty C (default 1).
    #[arg(long)]
    pub c: Option<f64>,
    /// SVM RBF gamma, scikit-learn's names and meanings: auto (1 / n_features, the default,
    /// scikit-learn's default before 0.22), scale (1 / (n_features * var(X)) over the scaled
    /// training rows, scikit-learn's default since 0.22), or a positive number. The rule is
    /// in the JSON's config and the value each fold ran with in its `gamma`.
    #[arg(long)]
    pub gamma: Option<Gamma>,
    #[arg(long, value_enum)]
    pub kernel: Option<KernelArg>,
    /// SVM kernel cache per binary problem, MB (default 200).
    #[arg(long)]
    pub cache_mb: Option<f64>,
    /// MLP hidden layer sizes, comma-separated (default (features + classes) / 2).
    #[arg(long, value_delimiter = ',')]
    pub hidden: Vec<usize>,
    /// MLP epochs (default 500).
    #[arg(long)]
    pub epochs: Option<usize>,
}

pub fn run(ctx: &Context, args: CvArgs) -> anyhow::Result<Outcome> {
    match &args.command {
        Some(CvCommand::Merge { parts, out }) => return merge(parts, out),
        Some(CvCommand::Table { reports, out }) => return tables(reports, out),
        None => {}
    }
    if let Some(out) = &args.out {
        let inputs: Vec<&Path> = args
            .config
            .iter()
            .chain(&args.input)
            .map(|p| p.as_path())
            .collect();
        engage::fsio::check_not_input(out, &inputs)?;
    }
    let mut left_out = 0;
    let (data, model, spec, seed, source, default_out) = if let Some(cfg) = &args.config {
        let mut plan = load_config(cfg)?;
        if let Some(input) = &args.input {
            plan.input = input.clone();
        }
        if args.count_folds && plan.folds.kind != FoldKind::LeaveOneGroupOut {
            // Known from the config alone: a chained job counts before the corpus exists.
            println!("{}", plan.folds.k);
            return Ok(Outcome::Ok);
        }
        let data = plan.dataset()?;
        (
            data,
            plan.model.clone(),
            plan.folds.clone(),
            plan.seed,
            plan.source(),
            Some(plan.output.clone()),
        )
    } else {
        let input = args.input.as_ref().expect("clap requires --input");
        let table = Table::read(input)?;
        let mut except = vec![args.class.as_str()];
        except.extend(args.group.as_deref());
        let (table, left) = table
            .numbers_only(&except, args.skip_text_columns)
            .map_err(anyhow::Error::msg)?;
        for w in &left {
            eprintln!("warning: {w}");
        }
        left_out = left.len();
        let features = resolve_features(&args.features)
            .or_else(|| super::mrmr::catalogue_columns(&table, &args.class));
        let data = Dataset::from_table(
            &table,
            &args.class,
            features.as_deref(),
            args.group.as_deref(),
        )?;
        let data = apply_labels(
            &data,
            if args.labels == LabelsArg::Three {
                LabelMap::Three
            } else {
                LabelMap::Five
            },
        )?;
        let model = model_from_args(&args);
        let kind = match args.fold_kind {
            FoldKindArg::Paper => FoldKind::Paper,
            FoldKindArg::Stratified => FoldKind::Stratified,
            FoldKindArg::Group => FoldKind::GroupKfold,
            FoldKindArg::Logo => FoldKind::LeaveOneGroupOut,
        };
        let source = [("input".to_string(), input.display().to_string())].into();
        (
            data,
            model,
            FoldSpec {
                kind,
                k: args.folds,
                max_train: 0,
            },
            args.seed,
            source,
            None,
        )
    };
    if args.count_folds {
        println!(
            "{}",
            learn::crossval::split(&data, &spec, seed)?.folds.len()
        );
        return Ok(Outcome::Ok);
    }
    let mut report = match args.fold {
        Some(f) => learn::crossval::cross_validate_fold(&data, &model, &spec, seed, f)?,
        None => {
            let n = learn::crossval::split(&data, &spec, seed)?.folds.len();
            let pb = ctx.progress(n as u64, "folds");
            let r = learn::cross_validate(&data, &model, &spec, seed, &|_| pb.inc(1))?;
            pb.finish_and_clear();
            r
        }
    };
    report.config.source = source;
    if let Some(out) = args.out.as_ref().or(default_out.as_ref()) {
        write_json(out, &report)?;
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print_summary(&report);
    }
    Ok(Outcome::from_warnings(left_out))
}

/// Reads an experiment config with its `input` and `output` taken relative to the config's
/// directory (the default output, `results/<name>.json`, stays relative to the working
/// directory).
fn load_config(path: &Path) -> anyhow::Result<learn::ExperimentPlan> {
    learn::experiment::load_experiment_beside(path).map_err(|e| match e {
        learn::LearnError::File(engage::config::ConfigError::Parse { .. }) => anyhow::anyhow!(
            "{e}\n(a reproduce config such as experiments/paper.toml is run by `engage reproduce`; \
             `engage cv --config` takes the cv configs of experiments/cv/)"
        ),
        e => e.into(),
    })
}

fn read_report(p: &Path) -> anyhow::Result<CvReport> {
    let text = std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
    serde_json::from_str(&text).with_context(|| format!("{}: not a cv report", p.display()))
}

fn tables(reports: &[PathBuf], out: &Path) -> anyhow::Result<Outcome> {
    let named = reports
        .iter()
        .map(|p| {
            let name = p
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            Ok((name, read_report(p)?))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    for t in engage::report::cv::cv_tables(&named) {
        for (ext, text) in [
            ("md", t.to_markdown()),
            ("tex", t.to_latex()),
            ("csv", t.to_csv()),
        ] {
            let path = out.join(format!("{}.{ext}", t.name));
            engage::fsio::write_bytes_atomic(&path, text.as_bytes())
                .with_context(|| format!("writing {}", path.display()))?;
            println!("{}", path.display());
        }
    }
    Ok(Outcome::Ok)
}

/// Joins partial reports; per-fold metrics are recomputed from each fold's confusion matrix,
/// so the merged report has the same numbers, to the bit, as one run of every fold. A set
/// missing folds is written but is a warning (exit code 3).
fn merge(parts: &[PathBuf], out: &Path) -> anyhow::Result<Outcome> {
    let reports = parts
        .iter()
        .map(|p| -> anyhow::Result<CvReport> {
            let mut r = read_report(p)?;
            for f in &mut r.folds {
                f.metrics = Metrics::from_confusion(&f.metrics.confusion, &r.config.classes);
            }
            Ok(r)
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let inputs: Vec<&Path> = parts.iter().map(|p| p.as_path()).collect();
    engage::fsio::check_not_input(out, &inputs)?;
    let merged = learn::merge_reports(reports)?;
    write_json(out, &merged)?;
    print_summary(&merged);
    let missing: Vec<String> = (0..merged.n_folds)
        .filter(|i| !merged.folds.iter().any(|f| f.fold == *i))
        .map(|i| i.to_string())
        .collect();
    if !missing.is_empty() {
        eprintln!(
            "warning: {} of {} folds missing (folds {}): {} is incomplete; rerun those folds with --fold and merge again",
            missing.len(),
            merged.n_folds,
            missing.join(","),
            out.display()
        );
    }
    Ok(Outcome::from_warnings(missing.len()))
}

pub(super) fn resolve_features(f: &[String]) -> Option<Vec<String>> {
    match f {
        [] => None,
        [one] => Some(
            catalogue()
                .set(one)
                .map(|s| s.iter().map(|x| x.name.clone()).collect())
                .unwrap_or_else(|| vec![one.clone()]),
        ),
        many => Some(many.to_vec()),
    }
}

fn model_from_args(a: &CvArgs) -> ModelSpec {
    model_spec(a.model.expect("clap requires --model"), &a.params, a.seed)
}

/// The model spec of `--model` and its parameters (defaults for those not given).
pub(super) fn model_spec(model: ModelArg, a: &ModelArgs, seed: u64) -> ModelSpec {
    match model {
        ModelArg::Svm => {
            let d = SvmParams::default();
            ModelSpec::Svm(SvmParams {
                c: a.c.unwrap_or(d.c),
                gamma: a.gamma.unwrap_or(d.gamma),
                kernel: match a.kernel {
                    Some(KernelArg::Linear) => Kernel::Linear,
                    _ => Kernel::Rbf,
                },
                cache_mb: a.cache_mb.unwrap_or(d.cache_mb),
                ..d
            })
        }
        ModelArg::Mlp => {
            let d = MlpParams::default();
            ModelSpec::Mlp(MlpParams {
                hidden: a.hidden.clone(),
                epochs: a.epochs.unwrap_or(d.epochs),
                seed,
                ..d
            })
        }
    }
}

fn write_json(path: &Path, report: &CvReport) -> anyhow::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let bytes = serde_json::to_vec_pretty(report)?;
    engage::fsio::write_bytes_atomic(path, &bytes)
        .with_context(|| format!("writing {}", path.display()))
}

fn print_summary(r: &CvReport) {
    let done = r
        .folds
        .iter()
        .map(|f| f.fold.to_string())
        .collect::<Vec<_>>()
        .join(",");
    println!(
        "{} on {} rows x {} features, {} folds ({}), folds run: {}, let aside: {}",
        r.config.model.name(),
        r.config.n_rows,
        r.config.features.len(),
        r.n_folds,
        r.config.folds.kind.as_str(),
        done,
        r.let_aside
    );
    println!(
        "accuracy {:.4}  kappa {:.4}  (across folds {:.4} +- {:.4})",
        r.accuracy, r.pooled.kappa, r.across_folds.accuracy.mean, r.across_folds.accuracy.sd
    );
    println!(
        "{:<18} {:>9} {:>9} {:>9} {:>9}",
        "class", "precision", "recall", "f1", "support"
    );
    for c in &r.pooled.per_class {
        println!(
            "{:<18} {:>9.3} {:>9.3} {:>9.3} {:>9}",
            c.class, c.precision, c.recall, c.f1, c.support
        );
    }
    let a = &r.pooled.macro_avg;
    println!(
        "{:<18} {:>9.3} {:>9.3} {:>9.3}",
        "macro avg", a.precision, a.recall, a.f1
    );
    let w = &r.pooled.weighted_avg;
    println!(
        "{:<18} {:>9.3} {:>9.3} {:>9.3}",
        "weighted avg", w.precision, w.recall, w.f1
    );
    println!("wall {:.2} s", r.wall_seconds);
}

#[cfg(test)]
mod tests {
    use super::super::{Cli, Command};
    use super::*;
    use clap::Parser;

    #[test]
    fn parses_table_and_merge_forms() {
        let cli = Cli::try_parse_from([
            "engage",
            "cv",
            "--input",
            "t.csv",
            "--class",
            "y",
            "--model",
            "svm",
            "--features",
            "a,b",
            "--gamma",
            "scale",
            "--fold",
            "3",
            "--json",
        ])
        .unwrap();
        let Command::Cv(a) = cli.command else {
            panic!("not cv")
        };
        assert_eq!(a.input, Some(PathBuf::from("t.csv")));
        assert_eq!(a.features, ["a", "b"]);
        assert_eq!(
            (a.params.gamma, a.fold, a.folds, a.json),
            (Some(Gamma::Scale), Some(3), 10, true)
        );
        let cli = Cli::try_parse_from([
            "engage", "cv", "merge", "p0.json", "p1.json", "--out", "m.json",
        ])
        .unwrap();
        let Command::Cv(a) = cli.command else {
            panic!("not cv")
        };
        assert_eq!(
            a.command,
            Some(CvCommand::Merge {
                parts: vec!["p0.json".into(), "p1.json".into()],
                out: "m.json".into()
            })
        );
        assert!(
            Cli::try_parse_from(["engage", "cv", "--input", "t.csv"]).is_err(),
            "--model is required"
        );
        assert!(Cli::try_parse_from(["engage", "cv", "--config", "e.toml"]).is_ok());
        assert_eq!(resolve_features(&["telemeter".into()]).unwrap().len(), 5);
    }
}
