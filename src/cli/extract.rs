//! `engage extract`: recordings to 80 ms frames (and native-rate streams).

use std::path::PathBuf;

use anyhow::Context as _;
use clap::Args;
use engage::extract::{self, CorpusJob, ExtractConfig, SessionReport};
use rayon::prelude::*;

use super::{Context, Outcome};

#[derive(Debug, Args, PartialEq)]
#[command(group(clap::ArgGroup::new("input").required(true).args(["corpus", "recording"])))]
pub struct ExtractArgs {
    /// A corpus directory (reads DIR/recordings/*.mcap, writes DIR/frames/).
    #[arg(long, conflicts_with = "recording")]
    pub corpus: Option<PathBuf>,
    /// One recording, with or without notes.
    #[arg(long, requires = "out")]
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
    /// Memory the extraction may use (e.g. 2G, 512M; default 2G): sessions run in parallel
    /// only as far as they fit in it.
    #[arg(long, value_parser = parse_size)]
    pub memory_limit: Option<u64>,
    /// TOML with the extraction settings (an experiment config's [extract] table or the bare fields).
    #[arg(long)]
    pub config: Option<PathBuf>,
}

/// A size in bytes: a number with an optional K, M, G or T suffix (powers of 1024).
pub fn parse_size(s: &str) -> Result<u64, String> {
    let t = s.trim();
    let (num, mult) = match t.char_indices().last() {
        Some((i, c)) if c.is_ascii_alphabetic() => {
            let m: u64 = match c.to_ascii_uppercase() {
                'K' => 1 << 10,
                'M' => 1 << 20,
                'G' => 1 << 30,
                'T' => 1 << 40,
                _ => return Err(format!("{s:?}: unknown size suffix {c:?} (K, M, G, T)")),
            };
            (&t[..i], m)
        }
        _ => (t, 1),
    };
    let x: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("{s:?} is not a size such as 2G or 512M"))?;
    if !(x.is_finite() && x > 0.0) {
        return Err(format!("{s:?}: the size must be positive"));
    }
    Ok((x * mult as f64) as u64)
}

/// The checked extraction settings of `--config` (its `[extract]` table or the bare
/// fields), or the defaults.
pub fn load_config(path: Option<&PathBuf>) -> anyhow::Result<ExtractConfig> {
    Ok(engage::config::load(path.map(PathBuf::as_path))?)
}

pub fn run(ctx: &Context, args: ExtractArgs) -> anyhow::Result<Outcome> {
    let cfg = load_config(args.config.as_ref())?;
    if let Some(rec) = &args.recording {
        let out = args
            .out
            .as_ref()
            .expect("clap requires --out with --recording");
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
        for w in &r.warnings {
            match &w.first {
                Some(first) => eprintln!(
                    "warning: {}: {}: {} skipped: {} (first {first})",
                    rec.display(),
                    w.stream,
                    w.count,
                    w.kind
                ),
                None => eprintln!(
                    "warning: {}: {}: {} samples arrived after a later one and were not used",
                    rec.display(),
                    w.stream,
                    w.count
                ),
            }
        }
        let skipped: usize = r.skipped.iter().map(|s| s.1).sum();
        return Ok(Outcome::from_warnings(skipped));
    }
    let corpus = args
        .corpus
        .clone()
        .expect("clap requires --corpus or --recording");
    // the sessions one by one, so that a damaged one is reported and the others done
    let mut sessions: Vec<String> = extract::corpus_recordings(&corpus)?
        .iter()
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    if !args.sessions.is_empty() {
        // unknown names are refused (with the list) before anything is done
        let job = CorpusJob {
            corpus: corpus.clone(),
            sessions: args.sessions.clone(),
            ..Default::default()
        };
        if args.sessions.iter().any(|s| !sessions.contains(s)) {
            // refused before any work, the error listing the sessions there are
            extract::extract_corpus(&job, &cfg, &|_| {})?;
        }
        sessions.retain(|s| args.sessions.contains(s));
    }
    let pb = ctx.progress(sessions.len() as u64, "extract");
    // sessions run in parallel only as far as they fit in the memory budget
    let limit = args.memory_limit.unwrap_or(extract::DEFAULT_MEMORY_LIMIT);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(extract::parallel_sessions(limit))
        .build()
        .context("thread pool")?;
    let results: Vec<(String, anyhow::Result<SessionReport>)> = pool.install(|| {
        sessions
            .par_iter()
            .map(|s| {
                let job = CorpusJob {
                    corpus: corpus.clone(),
                    out: args.out.clone(),
                    sessions: vec![s.clone()],
                    streams: args.streams,
                    force: args.force,
                    memory_limit: args.memory_limit,
                };
                let r = extract::extract_corpus(&job, &cfg, &|s| {
                    pb.set_message(s.to_string());
                    pb.inc(1)
                })
                .map_err(anyhow::Error::from)
                .and_then(|mut v| v.pop().context("no report"));
                (s.clone(), r)
            })
            .collect()
    });
    pb.finish_and_clear();
    let mut skipped = 0;
    let mut failed = Vec::new();
    for (session, r) in results {
        let r = match r {
            Ok(r) => r,
            Err(e) => {
                failed.push((session, e));
                continue;
            }
        };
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
    for (session, e) in &failed {
        eprintln!(
            "error: session {session} not extracted: {}",
            super::one_line(e)
        );
    }
    if !failed.is_empty() && failed.len() == sessions.len() {
        anyhow::bail!("no session could be extracted ({} failed)", failed.len());
    }
    if !failed.is_empty() {
        eprintln!(
            "{} of {} sessions not extracted: {}",
            failed.len(),
            sessions.len(),
            failed
                .iter()
                .map(|f| f.0.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(Outcome::from_warnings(skipped + failed.len()))
}
