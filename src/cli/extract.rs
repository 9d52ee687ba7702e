//! `engage extract`: recordings to 80 ms frames (and native-rate streams).

use std::path::PathBuf;

use anyhow::{bail, Context as _};
use clap::Args;
use engage::extract::{self, CorpusJob, ExtractConfig};

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
pub struct ExtractArgs {
    /// A corpus directory (reads DIR/recordings/*.mcap, writes DIR/frames/).
    #[arg(long, conflicts_with = "recording")]
    pub corpus: Option<PathBuf>,
    /// One recording, with or without notes.
    #[arg(long)]
    pub recording: Option<PathBuf>,
    /// Where frames go (default DIR/frames for --corpus; required with --recording).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Only this session (file stem); repeat for several. For Slurm job arrays.
    #[arg(long = "session")]
    pub sessions: Vec<String>,
    /// Also write the native-rate streams (pedestrian tracks, skeletons, faces, audio).
    #[arg(long)]
    pub streams: bool,
    /// Recompute even when an up-to-date output exists.
    #[arg(long)]
    pub force: bool,
    /// TOML with the extraction settings (an experiment config's [extract] table or the bare fields).
    #[arg(long)]
    pub config: Option<PathBuf>,
}

pub fn load_config(path: Option<&PathBuf>) -> anyhow::Result<ExtractConfig> {
    let Some(p) = path else {
        return Ok(ExtractConfig::default());
    };
    let text = std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
    let value: toml::Value =
        toml::from_str(&text).with_context(|| format!("parsing {}", p.display()))?;
    let table = value.get("extract").cloned().unwrap_or(value);
    let cfg: ExtractConfig = table
        .try_into()
        .with_context(|| format!("{}: [extract]", p.display()))?;
    cfg.check()
        .map_err(anyhow::Error::msg)
        .with_context(|| p.display().to_string())?;
    Ok(cfg)
}

pub fn run(ctx: &Context, args: ExtractArgs) -> anyhow::Result<Outcome> {
    let cfg = load_config(args.config.as_ref())?;
    if let Some(rec) = &args.recording {
        let Some(out) = &args.out else {
            bail!("--recording needs --out DIR")
        };
        let streams = args.streams.then(|| out.join("streams"));
        let r = extract::extract_to(rec, out, streams.as_deref(), &cfg, true)?;
        println!(
            "{}: {} frames ({:.1} s) -> {}",
            r.session,
            r.frames,
            r.duration_s,
            r.frames_path.display()
        );
        if let Some(s) = streams {
            println!("streams in {}", s.display());
        }
        let skipped: usize = r.skipped.iter().map(|s| s.1).sum();
        return Ok(Outcome::from_warnings(skipped));
    }
    let Some(corpus) = args.corpus.clone() else {
        bail!("give --corpus DIR or --recording FILE.mcap")
    };
    let n = if args.sessions.is_empty() {
        extract::corpus_recordings(&corpus)?.len()
    } else {
        args.sessions.len()
    };
    let pb = ctx.progress(n as u64, "extract");
    let job = CorpusJob {
        corpus,
        out: args.out,
        sessions: args.sessions,
        streams: args.streams,
        force: args.force,
    };
    let reports = extract::extract_corpus(&job, &cfg, &|s| {
        pb.set_message(s.to_string());
        pb.inc(1)
    })?;
    pb.finish_and_clear();
    let mut skipped = 0;
    for r in &reports {
        let sk: usize = r.skipped.iter().map(|s| s.1).sum();
        skipped += sk;
        println!(
            "{:<16} {:>7} frames {:>8.1} s  {}{}",
            r.session,
            r.frames,
            r.duration_s,
            if r.resumed {
                "up to date".to_string()
            } else {
                format!("{:.1} s", r.seconds)
            },
            if sk > 0 {
                format!("  ({sk} messages skipped)")
            } else {
                String::new()
            }
        );
    }
    Ok(Outcome::from_warnings(skipped))
}
