//! `engage predict`: applies a model file to a frames or corpus table and writes each
//! frame's predicted class and per-class scores (Parquet or CSV by the output's extension).

use std::path::PathBuf;

use clap::Args;
use engage::learn::model::TrainedModel;
use engage::table::Table;

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct PredictArgs {
    /// Model file written by `engage train`.
    #[arg(long)]
    pub model: PathBuf,
    /// Frames or corpus table (.parquet, .csv or .tsv) with the model's feature columns.
    #[arg(long)]
    pub input: PathBuf,
    /// Output table: .parquet, or .csv.
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run(_ctx: &Context, args: PredictArgs) -> anyhow::Result<Outcome> {
    let model = TrainedModel::read(&args.model)?;
    let table = Table::read(&args.input)?;
    let out = model.predict_table(&table)?;
    let is_csv = args
        .out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if is_csv {
        out.write_csv(&args.out)?;
    } else {
        out.write_parquet(&args.out)?;
    }
    let predicted = out.texts("predicted")?;
    let mut counts = std::collections::BTreeMap::new();
    for p in &predicted {
        *counts.entry(p.as_str()).or_insert(0usize) += 1;
    }
    let summary: Vec<String> = counts.iter().map(|(c, n)| format!("{c} {n}")).collect();
    println!(
        "{} frames predicted ({}), written to {}",
        predicted.len(),
        summary.join(", "),
        args.out.display()
    );
    Ok(Outcome::Ok)
}
