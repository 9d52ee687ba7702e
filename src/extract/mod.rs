//! `engage extract`: runs every extractor whose channel a recording has, synchronises their
//! streams onto the laser's 80 ms clock and writes `frames/<session>.parquet` (and, on
//! request, the native-rate streams). A corpus directory is processed in parallel and
//! resumably: a session whose output carries the same input and config hash is skipped.

mod config;
mod hash;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;

pub use config::ExtractConfig;

use crate::frames::{synchronise, SensorStream};
use crate::recording::Recording;
use crate::sensors::{Extractor, SensorError};
use crate::table::{Table, TableError};

/// Why extraction failed.
#[derive(Debug, thiserror::Error)]
pub enum ExtractError {
    #[error(transparent)]
    Sensor(#[from] SensorError),
    #[error(transparent)]
    Recording(#[from] crate::recording::RecordingError),
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Table(#[from] TableError),
    #[error("{path}: {source}")]
    Sync {
        path: PathBuf,
        source: crate::frames::sync::SyncError,
    },
    #[error("{0}")]
    Config(String),
    #[error("no recordings (*.mcap or ROS 1 *.bag) in {0}")]
    Empty(PathBuf),
    #[error("session {session:?} is not in {dir} (sessions: {available})")]
    UnknownSession {
        session: String,
        dir: PathBuf,
        available: String,
    },
}

/// What one session's extraction produced.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SessionReport {
    pub session: String,
    pub recording: PathBuf,
    pub frames_path: PathBuf,
    pub frames: usize,
    /// Simulated or recorded seconds covered by the frames.
    pub duration_s: f64,
    pub extractors: Vec<String>,
    /// Counted skips per stream (messages an extractor could not use).
    pub skipped: Vec<(String, usize)>,
    /// True when an up-to-date output was found and kept.
    pub resumed: bool,
    pub seconds: f64,
}

/// The extractors engage runs, in order; each is enabled when its first topic is present.
pub fn extractors(cfg: &ExtractConfig) -> Result<Vec<Box<dyn Extractor>>, ExtractError> {
    config::build_extractors(cfg).map_err(ExtractError::Config)
}

/// Extracts one recording into frames (and streams), without writing anything.
pub fn extract_recording(
    path: &Path,
    cfg: &ExtractConfig,
) -> Result<(Table, Vec<SensorStream>, Vec<String>), ExtractError> {
    let rec = Recording::open(path, &cfg.topics)?;
    let all = extractors(cfg)?;
    // An extractor runs when one of its sensor channels is present; poses, odometry and
    // the audio format only accompany them.
    // the topics asked for, with absent defaults found by their message type
    let t = &rec.topics().clone();
    let auxiliary = [&t.tf_static, &t.odom, &t.audio_info];
    let enabled: Vec<&Box<dyn Extractor>> = all
        .iter()
        .filter(|e| {
            e.topics(t)
                .iter()
                .filter(|x| !auxiliary.contains(x))
                .any(|x| rec.has_topic(x))
        })
        .collect();
    if !enabled.iter().any(|e| e.name() == "laser") {
        return Err(crate::recording::RecordingError::MissingChannel {
            path: path.to_path_buf(),
            topic: t.laser.clone(),
        }
        .into());
    }
    let mut topics: Vec<String> = enabled
        .iter()
        .flat_map(|e| {
            let mut v = e.topics(t);
            v.extend(e.context_topics(t));
            v
        })
        .filter(|t| rec.has_topic(t))
        .collect();
    topics.sort();
    topics.dedup();
    let refs: Vec<&str> = topics.iter().map(String::as_str).collect();
    let raw = rec.read_raw(&refs)?;
    let results: Vec<Result<Vec<SensorStream>, SensorError>> =
        enabled.par_iter().map(|e| e.extract(&rec, &raw)).collect();
    drop(raw);
    let mut streams = Vec::new();
    for r in results {
        streams.extend(r?);
    }
    let session = session_id(&rec, path);
    let mut frames =
        synchronise(&session, &streams, &cfg.sync).map_err(|source| ExtractError::Sync {
            path: path.to_path_buf(),
            source,
        })?;
    frames
        .metadata
        .insert("engage_version".into(), env!("CARGO_PKG_VERSION").into());
    frames
        .metadata
        .insert("catalogue_hash".into(), crate::catalogue::catalogue_hash());
    frames.metadata.insert("session".into(), session);
    frames
        .metadata
        .insert("scenario".into(), rec.session.scenario.to_string());
    frames
        .metadata
        .insert("participants".into(), rec.session.participants.join(","));
    for s in &streams {
        frames
            .metadata
            .insert(format!("skipped.{}", s.name), s.skipped.len().to_string());
    }
    Ok((
        frames,
        streams,
        enabled.iter().map(|e| e.name().to_string()).collect(),
    ))
}

fn session_id(rec: &Recording, path: &Path) -> String {
    if rec.session.session_id.is_empty() {
        path.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    } else {
        rec.session.session_id.clone()
    }
}

/// Extracts one recording and writes `out_dir/<session>.parquet` (and streams under
/// `streams_dir/<session>/` when given), skipping up-to-date outputs unless `force`.
pub fn extract_to(
    path: &Path,
    out_dir: &Path,
    streams_dir: Option<&Path>,
    cfg: &ExtractConfig,
    force: bool,
) -> Result<SessionReport, ExtractError> {
    let start = Instant::now();
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let out = out_dir.join(format!("{stem}.parquet"));
    let config_hash = hash::config_hash(cfg);
    let input_hash = hash::file_hash(path).map_err(|e| ExtractError::Io {
        path: path.to_path_buf(),
        source: e,
    })?;
    if !force && streams_dir.is_none() && out.exists() {
        if let Ok(old) = Table::read(&out) {
            if old.metadata.get("config_hash") == Some(&config_hash)
                && old.metadata.get("input_hash") == Some(&input_hash)
            {
                let times = old.numbers("time_nanos").unwrap_or_default();
                return Ok(SessionReport {
                    session: old.metadata.get("session").cloned().unwrap_or(stem),
                    recording: path.to_path_buf(),
                    frames_path: out,
                    frames: old.n_rows(),
                    duration_s: duration(&times),
                    extractors: Vec::new(),
                    skipped: Vec::new(),
                    resumed: true,
                    seconds: start.elapsed().as_secs_f64(),
                });
            }
        }
    }
    let (mut frames, streams, names) = extract_recording(path, cfg)?;
    frames.metadata.insert("config_hash".into(), config_hash);
    frames.metadata.insert("input_hash".into(), input_hash);
    if let Some(dir) = streams_dir {
        let d = dir.join(&stem);
        for s in &streams {
            s.to_table()
                .write_parquet(&d.join(format!("{}.parquet", s.name)))?;
        }
    }
    frames.write_parquet(&out)?;
    let times = frames.numbers("time_nanos")?;
    Ok(SessionReport {
        session: frames.metadata.get("session").cloned().unwrap_or(stem),
        recording: path.to_path_buf(),
        frames_path: out,
        frames: frames.n_rows(),
        duration_s: duration(&times),
        extractors: names,
        skipped: streams
            .iter()
            .map(|s| (s.name.clone(), s.skipped.len()))
            .collect(),
        resumed: false,
        seconds: start.elapsed().as_secs_f64(),
    })
}

fn duration(times: &[f64]) -> f64 {
    // frames are 80 ms long: n frames cover n * 80 ms
    if times.is_empty() {
        0.0
    } else {
        times.len() as f64 * 0.08
    }
}

/// The recordings of a corpus directory (`DIR/recordings/*.mcap`, or `DIR/*.mcap`), sorted.
pub fn corpus_recordings(dir: &Path) -> Result<Vec<PathBuf>, ExtractError> {
    let rec_dir = if dir.join("recordings").is_dir() {
        dir.join("recordings")
    } else {
        dir.to_path_buf()
    };
    let mut v: Vec<PathBuf> = std::fs::read_dir(&rec_dir)
        .map_err(|e| ExtractError::Io {
            path: rec_dir.clone(),
            source: e,
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "mcap" || e == "bag"))
        .collect();
    v.sort();
    if v.is_empty() {
        return Err(ExtractError::Empty(rec_dir));
    }
    Ok(v)
}

/// Options of a corpus extraction.
#[derive(Debug, Clone, Default)]
pub struct CorpusJob {
    pub corpus: PathBuf,
    /// Where frames go; default `corpus/frames`.
    pub out: Option<PathBuf>,
    /// Only these sessions (file stems or session ids).
    pub sessions: Vec<String>,
    pub streams: bool,
    pub force: bool,
}

/// Extracts a corpus directory in parallel; `tick` is called after each session.
pub fn extract_corpus(
    job: &CorpusJob,
    cfg: &ExtractConfig,
    tick: &(dyn Fn(&str) + Sync),
) -> Result<Vec<SessionReport>, ExtractError> {
    cfg.check().map_err(ExtractError::Config)?;
    let mut recs = corpus_recordings(&job.corpus)?;
    if !job.sessions.is_empty() {
        let stems: Vec<String> = recs
            .iter()
            .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
            .collect();
        for s in &job.sessions {
            if !stems.contains(s) {
                return Err(ExtractError::UnknownSession {
                    session: s.clone(),
                    dir: job.corpus.clone(),
                    available: stems.join(", "),
                });
            }
        }
        recs.retain(|p| {
            job.sessions
                .iter()
                .any(|s| p.file_stem().is_some_and(|f| f.to_string_lossy() == *s))
        });
    }
    let out = job.out.clone().unwrap_or_else(|| job.corpus.join("frames"));
    let streams = job.streams.then(|| job.corpus.join("streams"));
    let done = AtomicUsize::new(0);
    let mut reports: Vec<SessionReport> = recs
        .par_iter()
        .map(|p| {
            let r = extract_to(p, &out, streams.as_deref(), cfg, job.force);
            done.fetch_add(1, Ordering::Relaxed);
            tick(&p.file_stem().unwrap_or_default().to_string_lossy());
            r
        })
        .collect::<Result<_, _>>()?;
    reports.sort_by(|a, b| a.session.cmp(&b.session));
    Ok(reports)
}
