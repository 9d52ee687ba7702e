//! `engage kmeans --input TABLE --class COLUMN --k 2..1500`: k-means over a range of k and
//! the separation of two classes over the clusters (dominated share, NMI, Cramér's V), as
//! a table, JSON, a CSV/Parquet file of the rows and an SVG figure against k.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context as _};
use clap::Args;
use engage::select::{
    k_values, separation_sweep, FeatureMatrix, KMeansParams, SeparationParams, SeparationRow,
};
use engage::table::{Column, Table};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct KmeansArgs {
    /// Table to cluster (CSV, TSV or Parquet).
    #[arg(long)]
    pub input: PathBuf,
    /// Column holding the class of each row.
    #[arg(long)]
    pub class: String,
    /// Values of k: LO..HI (inclusive), N, or a list N,M,...
    #[arg(long, default_value = "2..1500")]
    pub k: String,
    /// Use N log-spaced values of the --k range instead of every k.
    #[arg(long)]
    pub grid: Option<usize>,
    /// The two classes whose separation is measured.
    #[arg(long, default_value = "leave_interact,someone_around")]
    pub classes: String,
    /// Feature columns (comma list or @set[:N], as for `engage mrmr`). Default: the
    /// catalogue's features the table has, else every numeric column but the class.
    #[arg(long)]
    pub features: Option<String>,
    /// Seed of the k-means++ seeding.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Cluster every row of the table, not only the rows of the two classes.
    #[arg(long)]
    pub all_frames: bool,
    /// Share one class must hold for a cluster to count as dominated.
    #[arg(long, default_value_t = 0.9)]
    pub dominance: f64,
    /// Maximum Lloyd iterations per k.
    #[arg(long, default_value_t = 300)]
    pub max_iter: usize,
    /// Relative tolerance (scaled by the mean feature variance), as scikit-learn's `tol`.
    #[arg(long, default_value_t = 1e-4)]
    pub tol: f64,
    /// Also write the rows to this CSV or Parquet file.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also draw the measures against k into this SVG file.
    #[arg(long)]
    pub figure: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(ctx: &Context, args: KmeansArgs) -> anyhow::Result<Outcome> {
    let classes: Vec<String> = args
        .classes
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let [a, b] = <[String; 2]>::try_from(classes)
        .map_err(|c| anyhow::anyhow!("--classes needs exactly two classes, got {}", c.len()))?;
    let params = SeparationParams {
        classes: [a, b],
        dominance: args.dominance,
        all_frames: args.all_frames,
        kmeans: KMeansParams {
            seed: args.seed,
            max_iter: args.max_iter,
            tol: args.tol,
            local_trials: None,
        },
    };
    let ks = k_values(&args.k, args.grid)?;
    for out in args.out.iter().chain(&args.figure) {
        engage::fsio::check_not_input(out, &[args.input.as_path()])?;
    }
    let table = Table::read(&args.input)?;
    let features = match args.features.as_deref() {
        Some(spec) => Some(super::mrmr::feature_list(spec)?),
        None => super::mrmr::catalogue_columns(&table, &args.class),
    };
    let m = FeatureMatrix::from_table(&table, &args.class, features.as_deref())?;
    eprintln!(
        "features: {} columns: {}",
        m.names.len(),
        m.names.join(", ")
    );
    let pb = ctx.progress(ks.len() as u64, "kmeans");
    let rows = separation_sweep(&m, &ks, &params, &|r: &SeparationRow| {
        pb.set_message(format!("k={} inertia {:.4e}", r.k, r.inertia));
        pb.inc(1);
    })?;
    pb.finish_and_clear();
    if let Some(out) = &args.out {
        write_rows(&rows, out)?;
    }
    if let Some(fig) = &args.figure {
        draw(&rows, &params, fig).with_context(|| format!("drawing {}", fig.display()))?;
    }
    if args.json {
        let v = serde_json::json!({
            "input": args.input,
            "class": args.class,
            "features": m.names,
            "params": params,
            "rows": rows,
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(Outcome::Ok);
    }
    println!(
        "{} features: {}; classes {} vs {}",
        args.input.display(),
        m.names.join(", "),
        params.classes[0],
        params.classes[1]
    );
    println!(
        "{:>6} {:>14} {:>5} {:>8} {:>6} {:>9} {:>9} {:>9} {:>7} {:>9}",
        "k",
        "inertia",
        "iter",
        "seconds",
        "used",
        "dominated",
        "dom_a",
        "dom_b",
        "nmi",
        "cramers_v"
    );
    for r in &rows {
        let s = &r.measures;
        println!(
            "{:>6} {:>14.6e} {:>5} {:>8.3} {:>6} {:>9.4} {:>9.4} {:>9.4} {:>7.4} {:>9.4}",
            r.k,
            r.inertia,
            r.iterations,
            r.seconds,
            s.clusters_used,
            s.dominated_share,
            s.dominated_share_a,
            s.dominated_share_b,
            s.nmi,
            s.cramers_v
        );
    }
    Ok(Outcome::Ok)
}

fn write_rows(rows: &[SeparationRow], out: &Path) -> anyhow::Result<()> {
    let mut t = Table::new();
    let int = |f: &dyn Fn(&SeparationRow) -> usize| {
        Column::Int(rows.iter().map(|r| f(r) as i64).collect())
    };
    let num = |f: &dyn Fn(&SeparationRow) -> f64| Column::Num(rows.iter().map(f).collect());
    t.push("k", int(&|r| r.k));
    t.push("inertia", num(&|r| r.inertia));
    t.push("iterations", int(&|r| r.iterations));
    t.push("seconds", num(&|r| r.seconds));
    t.push("clusters_used", int(&|r| r.measures.clusters_used));
    t.push("dominated_share", num(&|r| r.measures.dominated_share));
    t.push("dominated_share_a", num(&|r| r.measures.dominated_share_a));
    t.push("dominated_share_b", num(&|r| r.measures.dominated_share_b));
    t.push("nmi", num(&|r| r.measures.nmi));
    t.push("cramers_v", num(&|r| r.measures.cramers_v));
    match out.extension().and_then(|e| e.to_str()) {
        Some("parquet") => t.write_parquet(out)?,
        Some("csv") => t.write_csv(out)?,
        _ => bail!("--out {}: expected a .csv or .parquet file", out.display()),
    }
    Ok(())
}

/// Writes the separation figure (SVG, drawn by `report` with its embedded font).
fn draw(rows: &[SeparationRow], params: &SeparationParams, path: &Path) -> anyhow::Result<()> {
    let svg = engage::report::kmeans::separation_chart(rows, &params.classes).to_svg()?;
    engage::fsio::write_bytes_atomic(path, svg.as_bytes())?;
    Ok(())
}
