//! `engage merge`: joins Parquet or CSV tables with the same columns (per-session frames,
//! per-job outputs of a cluster run) into one, in the order given.

use std::path::PathBuf;

use anyhow::bail;
use clap::Args;
use engage::table::{Column, Table};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct MergeArgs {
    /// Tables to join (all with the same column names and types).
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// Output table (.parquet or .csv).
    #[arg(long)]
    pub out: PathBuf,
}

pub fn run(_ctx: &Context, args: MergeArgs) -> anyhow::Result<Outcome> {
    let inputs: Vec<&std::path::Path> = args.inputs.iter().map(|p| p.as_path()).collect();
    engage::fsio::check_not_input(&args.out, &inputs)?;
    let mut merged: Option<Table> = None;
    for p in &args.inputs {
        let t = Table::read(p)?;
        match merged.as_mut() {
            None => merged = Some(t),
            Some(m) => {
                if m.names != t.names {
                    bail!(
                        "{}: columns differ from {}",
                        p.display(),
                        args.inputs[0].display()
                    );
                }
                for (a, b) in m.columns.iter_mut().zip(t.columns) {
                    match (a, b) {
                        (Column::Num(a), Column::Num(b)) => a.extend(b),
                        (Column::Int(a), Column::Int(b)) => a.extend(b),
                        (Column::Str(a), Column::Str(b)) => a.extend(b),
                        _ => bail!(
                            "{}: a column's type differs from {}",
                            p.display(),
                            args.inputs[0].display()
                        ),
                    }
                }
            }
        }
    }
    let t = merged.expect("at least one input");
    let ext = args.out.extension().and_then(|e| e.to_str()).unwrap_or("");
    if ext == "csv" {
        t.write_csv(&args.out)?;
    } else {
        t.write_parquet(&args.out)?;
    }
    println!("{} rows -> {}", t.n_rows(), args.out.display());
    Ok(Outcome::Ok)
}
