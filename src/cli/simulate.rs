//! `engage simulate --config FILE --out DIR`: writes a synthetic corpus (recordings, notes,
//! ground truth, corpus.json) from a simulation config.

use std::path::{Path, PathBuf};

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
    /// Replace the simulated corpus already in --out (all of it, with what was derived from
    /// it); without this a non-empty --out is refused.
    #[arg(long)]
    pub force: bool,
}

fn parse_profile(s: &str) -> Result<Profile, String> {
    match s {
        "clean" => Ok(Profile::Clean),
        "realistic" => Ok(Profile::Realistic),
        _ => Err(format!("{s:?} is not `clean` or `realistic`")),
    }
}

/// Whether `dir` holds a corpus `engage simulate` wrote (its `corpus.json` and `truth/`).
fn is_simulated_corpus(dir: &Path) -> bool {
    dir.join("corpus.json").is_file() && dir.join("truth").is_dir()
}

/// Where the new corpus is written: `out` itself when it is empty or absent, else (with
/// `--force`, over a simulated corpus) a new directory beside it that replaces it at the
/// end, so that old and new sessions are never mixed.
fn staging_dir(args: &SimulateArgs) -> anyhow::Result<Option<tempfile::TempDir>> {
    let out = &args.out;
    let empty = match std::fs::read_dir(out) {
        Ok(mut rd) => rd.next().is_none(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => true,
        Err(e) => return Err(e).with_context(|| format!("reading {}", out.display())),
    };
    if empty {
        return Ok(None);
    }
    if !args.force {
        anyhow::bail!(
            "{} is not empty; give another --out, or --force to replace the simulated corpus there",
            out.display()
        );
    }
    if !is_simulated_corpus(out) {
        anyhow::bail!(
            "{} is not a corpus engage simulate wrote (no corpus.json and truth/); not replacing it",
            out.display()
        );
    }
    let parent = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let tmp = tempfile::Builder::new()
        .prefix(".engage-simulate-")
        .tempdir_in(parent)
        .with_context(|| format!("creating a directory in {}", parent.display()))?;
    Ok(Some(tmp))
}

/// Puts the finished corpus in `staged` in the place of the old one at `out`.
fn replace_corpus(staged: tempfile::TempDir, out: &Path) -> anyhow::Result<()> {
    let staged = staged.keep();
    let old = staged.with_extension("old");
    std::fs::rename(out, &old).with_context(|| format!("moving {} aside", out.display()))?;
    std::fs::rename(&staged, out)
        .with_context(|| format!("moving the new corpus to {}", out.display()))?;
    std::fs::remove_dir_all(&old)
        .with_context(|| format!("removing the old corpus {}", old.display()))?;
    Ok(())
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
    let staged = staging_dir(&args)?;
    let target = staged
        .as_ref()
        .map_or(args.out.clone(), |t| t.path().to_path_buf());
    let pb = ctx.progress(0, "simulate");
    let progress = |done: usize, total: usize| {
        pb.set_length(total as u64);
        pb.set_position(done as u64);
    };
    let summary = simulate::run(&cfg, args.sessions, &target, &progress).with_context(|| {
        format!(
            "simulating {} into {}",
            args.config.display(),
            args.out.display()
        )
    })?;
    pb.finish_and_clear();
    if let Some(staged) = staged {
        replace_corpus(staged, &args.out)?;
    }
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
