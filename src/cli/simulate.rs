//! `engage simulate --config FILE --out DIR`: writes a synthetic corpus (recordings, notes,
//! ground truth, corpus.json) from a simulation config.

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;
use engage::simulate::{self, Overrides, Profile, SimConfig};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct SimulateArgs {
    /// Simulation config (TOML), e.g. experiments/sim/paper.toml.
    #[arg(long)]
    pub config: PathBuf,
    /// Output directory (recordings/, notes/, truth/, corpus.json).
    #[arg(long)]
    pub out: PathBuf,
    /// Simulate only the first N sessions of the plan.
    #[arg(long)]
    pub sessions: Option<usize>,
    /// Total simulated minutes, replacing the config's plan.total_frames.
    #[arg(long)]
    pub minutes: Option<f64>,
    /// Seed, replacing the config's.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Write RGB frames (overrides the config).
    #[arg(long, conflicts_with = "no_rgb")]
    pub rgb: bool,
    /// Do not write RGB frames (overrides the config).
    #[arg(long)]
    pub no_rgb: bool,
    /// World profile, replacing the config's: `realistic` or `clean`.
    #[arg(long, value_parser = parse_profile)]
    pub profile: Option<Profile>,
}

fn parse_profile(s: &str) -> Result<Profile, String> {
    match s {
        "clean" => Ok(Profile::Clean),
        "realistic" => Ok(Profile::Realistic),
        _ => Err(format!("{s:?} is not `clean` or `realistic`")),
    }
}

pub fn run(ctx: &Context, args: SimulateArgs) -> anyhow::Result<Outcome> {
    let cfg = SimConfig::load(&args.config)?;
    let rgb = if args.rgb {
        Some(true)
    } else if args.no_rgb {
        Some(false)
    } else {
        None
    };
    let cfg = Overrides {
        sessions: args.sessions,
        minutes: args.minutes,
        seed: args.seed,
        rgb,
        profile: args.profile,
    }
    .apply(&cfg)?;
    let pb = ctx.progress(0, "simulate");
    let progress = |done: usize, total: usize| {
        pb.set_length(total as u64);
        pb.set_position(done as u64);
    };
    let summary = simulate::run(&cfg, args.sessions, &args.out, &progress).with_context(|| {
        format!(
            "simulating {} into {}",
            args.config.display(),
            args.out.display()
        )
    })?;
    pb.finish_and_clear();
    println!(
        "{} world: {} sessions, {} participants, {} interactions, {} frames ({:.0} s), {:.1} % with a skeleton, recordings {:.1} MB -> {}",
        summary.profile,
        summary.sessions.len(),
        summary.participants,
        summary.interactions,
        summary.frames,
        summary.duration_s,
        100.0 * summary.frames_with_skeleton as f64 / summary.frames.max(1) as f64,
        summary.recording_bytes as f64 / 1e6,
        args.out.display()
    );
    Ok(Outcome::Ok)
}
