//! `engage reproduce`: the whole chain and the paper's tables and figures, from one config.

use std::path::PathBuf;
use std::sync::Mutex;

use anyhow::Context as _;
use clap::Args;
use engage::reproduce::{self, Event, ReproduceConfig, RunOptions};
use indicatif::ProgressBar;

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct ReproduceArgs {
    /// Experiment config. Default experiments/paper.toml.
    #[arg(long, default_value = "experiments/paper.toml")]
    pub config: PathBuf,
    /// Use this corpus directory (recordings/, notes/) instead of the config's.
    #[arg(long)]
    pub corpus: Option<PathBuf>,
    /// Output directory. Default: the config's `out` (out/paper).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(ctx: &Context, args: ReproduceArgs) -> anyhow::Result<Outcome> {
    let cfg = ReproduceConfig::load(&args.config).map_err(anyhow::Error::msg)?;
    // One bar per stage until the classifier fits start; from then on one bar over every
    // fit of the run, weighted by each fit's expected cost, with the time left.
    let bar: Mutex<(Option<ProgressBar>, bool)> = Mutex::new((None, false));
    let on_event = |e: Event| {
        let mut guard = bar.lock().expect("progress lock");
        let (b, over_fits) = &mut *guard;
        match e {
            Event::Stage { name, total } => {
                if *over_fits {
                    if let Some(pb) = b.as_ref() {
                        pb.set_message(name);
                        if !ctx.quiet {
                            pb.println(format!("== {name}"));
                        }
                    }
                    return;
                }
                if let Some(old) = b.take() {
                    old.finish_and_clear();
                }
                if !ctx.quiet {
                    eprintln!("== {name}");
                }
                *b = Some(ctx.progress(total as u64, name));
            }
            Event::Tick(msg) => {
                if let Some(pb) = b.as_ref() {
                    pb.set_message(msg);
                    if !*over_fits {
                        pb.inc(1);
                    }
                }
            }
            Event::Fits { total } => {
                if let Some(old) = b.take() {
                    old.finish_and_clear();
                }
                *b = Some(ctx.progress_weighted(units(total), "all fits"));
                *over_fits = true;
            }
            Event::Fit { cost, msg } => {
                if let Some(pb) = b.as_ref() {
                    pb.set_message(msg);
                    pb.inc(units(cost));
                }
            }
        }
    };
    let opts = RunOptions {
        corpus: args.corpus,
        out: args.out,
    };
    let summary = reproduce::run(&cfg, &opts, &on_event)
        .with_context(|| format!("reproducing {}", args.config.display()))?;
    if let Some(pb) = bar.lock().expect("progress lock").0.take() {
        pb.finish_and_clear();
    }
    for (stage, secs) in &summary.timings {
        eprintln!("{stage:<28} {secs:>9.1} s");
    }
    println!("report: {}", summary.report.display());
    Ok(Outcome::from_warnings(summary.warnings))
}

/// Expected fit cost (about nanoseconds of one core) in the bar's units, milliseconds.
fn units(cost: f64) -> u64 {
    (cost / 1e6).round().max(1.0) as u64
}
