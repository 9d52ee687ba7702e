//! `engage mrmr --input TABLE --class COLUMN`: minimum-redundancy maximum-relevance
//! ranking of a table's numeric columns (MID, MIQ, FCD, FCQ), printed as a table or JSON.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{bail, Context as _};
use clap::Args;
use engage::select::{rank, FeatureMatrix, Method, MrmrParams};
use engage::table::Table;

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct MrmrArgs {
    /// Table to rank (CSV, TSV or Parquet).
    #[arg(long)]
    pub input: PathBuf,
    /// Column holding the class of each row (text or integer labels).
    #[arg(long)]
    pub class: String,
    /// Criterion: mid, miq (mutual information, Peng's program), fcd, fcq (F-test and
    /// correlation, as mrmr_selection).
    #[arg(long, default_value = "mid", value_parser = parse_method)]
    pub method: Method,
    /// Number of features to rank (default: all).
    #[arg(long)]
    pub k: Option<usize>,
    /// Feature columns: a comma list, or a catalogue set @full, @multimodal, @telemeter,
    /// optionally cut to its first N (@multimodal:7). Default: the catalogue's features the
    /// table has (an engage corpus: no time or session columns), else every numeric column
    /// but the class.
    #[arg(long)]
    pub features: Option<String>,
    /// MID/MIQ: cut every column at ±T standard deviations (Peng's -t). Default: columns
    /// that are already discrete (integers, at most 256 values) are used as they are, as
    /// pymrmr does, and the others are cut at ±1 sd.
    #[arg(long, conflicts_with = "discrete")]
    pub threshold: Option<f64>,
    /// MID/MIQ: every column is already discrete; values are cut to integers, no threshold.
    #[arg(long)]
    pub discrete: bool,
    /// MID/MIQ candidate pool: the N most relevant features (Peng's program: 500), or "all"
    /// (default, as pymrmr on tables up to 5,000 features).
    #[arg(long, default_value = "all")]
    pub pool: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Leave out (with a warning) a column of numbers holding some text, instead of
    /// refusing the table.
    #[arg(long)]
    pub skip_text_columns: bool,
}

fn parse_method(s: &str) -> Result<Method, String> {
    s.parse()
}

/// Expands a `--features` value into column names.
pub(super) fn feature_list(spec: &str) -> anyhow::Result<Vec<String>> {
    if let Some(set) = spec.strip_prefix('@') {
        let (name, n) = match set.split_once(':') {
            Some((s, n)) => (
                s,
                Some(
                    n.parse::<usize>()
                        .with_context(|| format!("--features {spec}: {n:?} is not a count"))?,
                ),
            ),
            None => (set, None),
        };
        let Some(fs) = engage::catalogue::catalogue().set(name) else {
            bail!("--features {spec}: unknown set {name:?} (sets: full, multimodal, telemeter)");
        };
        let mut names: Vec<String> = fs.into_iter().map(|f| f.name.clone()).collect();
        if let Some(n) = n {
            names.truncate(n);
        }
        return Ok(names);
    }
    let names: Vec<String> = spec
        .split(',')
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect();
    if names.is_empty() {
        bail!("--features is empty");
    }
    Ok(names)
}

pub fn run(_ctx: &Context, args: MrmrArgs) -> anyhow::Result<Outcome> {
    let pool = match args.pool.as_str() {
        "all" => None,
        p => Some(
            p.parse::<usize>()
                .with_context(|| format!("--pool {p:?}: expected a count or \"all\""))?,
        ),
    };
    let params = MrmrParams {
        threshold: if args.discrete {
            None
        } else {
            Some(args.threshold.unwrap_or(1.0))
        },
        pool,
        detect_discrete: !args.discrete && args.threshold.is_none(),
    };
    let table = Table::read(&args.input)?;
    let (table, left_out) = table
        .numbers_only(&[args.class.as_str()], args.skip_text_columns)
        .map_err(anyhow::Error::msg)?;
    for w in &left_out {
        eprintln!("warning: {w}");
    }
    let (features, which) = match args.features.as_deref() {
        Some(spec) => (Some(feature_list(spec)?), format!("--features {spec}")),
        None => match catalogue_columns(&table, &args.class) {
            Some(c) => (Some(c), "the catalogue's features in the table".to_string()),
            None => (None, "every numeric column but the class".to_string()),
        },
    };
    let m = FeatureMatrix::from_table(&table, &args.class, features.as_deref())?;
    eprintln!(
        "features: {which} ({} columns: {})",
        m.names.len(),
        m.names.join(", ")
    );
    let k = args.k.unwrap_or(m.names.len());
    let t = Instant::now();
    let ranked = rank(
        &m.column_refs(),
        &m.names,
        &m.classes,
        args.method,
        k,
        &params,
    )?;
    let seconds = t.elapsed().as_secs_f64();
    tracing::info!(
        "ranked {} of {} features over {} rows in {seconds:.3} s",
        ranked.len(),
        m.names.len(),
        m.classes.len()
    );
    if args.json {
        let v = serde_json::json!({
            "input": args.input,
            "class": args.class,
            "classes": m.labels,
            "method": args.method,
            "params": params,
            "rows": m.classes.len(),
            "features_considered": m.names.len(),
            "features": m.names,
            "seconds": seconds,
            "ranking": ranked,
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(Outcome::from_warnings(left_out.len()));
    }
    println!(
        "{} ({} rows, {} features, classes {}), method {}",
        args.input.display(),
        m.classes.len(),
        m.names.len(),
        m.labels.join("/"),
        args.method
    );
    println!(
        "{:>5}  {:<32} {:>12} {:>12} {:>12}",
        "order", "feature", "score", "relevance", "redundancy"
    );
    for (i, r) in ranked.iter().enumerate() {
        println!(
            "{:>5}  {:<32} {:>12.6} {:>12.6} {:>12.6}",
            i + 1,
            r.name,
            r.score,
            r.relevance,
            r.redundancy
        );
    }
    if ranked.len() < k {
        println!(
            "({} of {k} requested: {})",
            ranked.len(),
            shortfall(args.method)
        );
    }
    Ok(Outcome::from_warnings(left_out.len()))
}

/// The catalogue's feature columns present in `table` (in catalogue order), when any are.
pub(super) fn catalogue_columns(table: &Table, class: &str) -> Option<Vec<String>> {
    let full = engage::catalogue::catalogue().set("full")?;
    let names: Vec<String> = full
        .iter()
        .map(|f| f.name.clone())
        .filter(|n| n != class && table.names.iter().any(|t| t == n))
        .collect();
    (!names.is_empty()).then_some(names)
}

fn shortfall(method: Method) -> &'static str {
    if method.is_mutual_info() {
        "the table or the candidate pool has fewer features"
    } else {
        "features with F = 0 (constant, or equal class means) are not ranked"
    }
}
