//! `engage extract`: runs every extractor whose channel a recording has over one pass of the
//! recording ([`pipeline`]), synchronises their streams onto the 80 ms frame clock and writes
//! `frames/<session>.parquet` as the frames are made (and, on request, the native-rate
//! streams). [`replay`] hands the same frames to a caller one by one. A corpus directory is
//! processed in parallel within a memory budget and resumably: a session whose outputs
//! carry the same input and config hash is skipped.

mod config;
mod hash;
pub mod pipeline;
mod warnings;
mod writer;

pub use warnings::Warning;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use rayon::prelude::*;

pub use crate::frames::{Frame, Person};
pub use config::ExtractConfig;
pub use pipeline::Pacing;

use crate::frames::{Sample, SensorStream};
use crate::recording::Recording;
use crate::sensors::{Extractor, SensorError};
use crate::table::{Column, Table, TableError};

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
    #[error(transparent)]
    Param(#[from] crate::config::ParamError),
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
    /// The skips and late samples by stream and kind, with the first of each.
    pub warnings: Vec<Warning>,
    /// True when an up-to-date output was found and kept.
    pub resumed: bool,
    pub seconds: f64,
}

/// The extractors engage runs, in order; each is enabled when its first topic is present.
pub fn extractors(cfg: &ExtractConfig) -> Result<Vec<Box<dyn Extractor>>, ExtractError> {
    config::build_extractors(cfg).map_err(ExtractError::Config)
}

/// The extractors of `all` whose sensor channels `rec` has; an error when it has no laser.
fn enabled<'a>(
    rec: &Recording,
    all: &'a [Box<dyn Extractor>],
) -> Result<Vec<&'a dyn Extractor>, ExtractError> {
    // An extractor runs when one of its sensor channels is present; poses, odometry and
    // the audio format only accompany them.
    let t = rec.topics();
    let auxiliary = [&t.tf_static, &t.tf, &t.odom, &t.audio_info];
    let on: Vec<&dyn Extractor> = all
        .iter()
        .filter(|e| {
            e.topics(t)
                .iter()
                .filter(|x| !auxiliary.contains(x))
                .any(|x| rec.has_topic(x))
        })
        .map(|e| e.as_ref())
        .collect();
    if !on.iter().any(|e| e.name() == "laser") {
        return Err(rec
            .missing(&t.laser, <crate::recording::msgs::LaserScan as crate::recording::msgs::RosMessage>::SCHEMA_NAME)
            .into());
    }
    Ok(on)
}

/// The session start on the robot clock, when the recording's metadata gives it.
fn session_start(rec: &Recording) -> Option<i64> {
    (rec.session.end_nanos > rec.session.start_nanos).then_some(rec.session.start_nanos)
}

/// Names of [`Frame::values`] (the 99 catalogue features, the frames table's columns after
/// `session` and `time_nanos`).
pub fn frame_columns() -> Vec<String> {
    crate::frames::feature_columns()
}

/// What a replay or an extraction of one recording read and made.
#[derive(Debug, Clone)]
pub struct RunReport {
    pub session: String,
    pub frames: usize,
    /// Seconds covered by the frames (frames × period).
    pub duration_s: f64,
    pub extractors: Vec<String>,
    /// Counted skips per stream (messages an extractor could not use, samples too late).
    pub skipped: Vec<(String, usize)>,
    /// The same by stream and kind, with the first of each.
    pub warnings: Vec<Warning>,
}

/// Replays a recording frame by frame: every frame of the clock goes to `on_frame` as soon
/// as it is final, that is once the recording has been read `sync.settle_s` past its time
/// (its values use only messages logged up to then). The frames are those `engage extract`
/// writes. An error from `on_frame` stops the replay and is returned.
pub fn replay(
    path: &Path,
    cfg: &ExtractConfig,
    on_frame: &mut dyn FnMut(&Frame) -> Result<(), ExtractError>,
) -> Result<RunReport, ExtractError> {
    run_recording(path, cfg, &mut |f, _| on_frame(f), None, None)
}

/// [`replay`], handing each frame over with the instant it became final (when the last
/// extractor it waited for had done with the input that completed it): what an online
/// decision's latency is measured from. `pace`: feed the recording at that many times its
/// own speed (1: as the robot received it) rather than as fast as it can be read.
pub fn replay_timed(
    path: &Path,
    cfg: &ExtractConfig,
    pace: Option<Pacing>,
    on_frame: &mut dyn FnMut(&Frame, Instant) -> Result<(), ExtractError>,
) -> Result<RunReport, ExtractError> {
    run_recording(path, cfg, on_frame, None, pace)
}

fn run_recording(
    path: &Path,
    cfg: &ExtractConfig,
    on_frame: &mut dyn FnMut(&Frame, Instant) -> Result<(), ExtractError>,
    on_sample: Option<&mut dyn FnMut(usize, &Sample) -> Result<(), ExtractError>>,
    pace: Option<Pacing>,
) -> Result<RunReport, ExtractError> {
    cfg.check()?;
    let rec = Recording::open(path, &cfg.topics)?;
    let all = extractors(cfg)?;
    let on = enabled(&rec, &all)?;
    let summary = pipeline::run(
        &rec,
        &on,
        &cfg.sync,
        session_start(&rec),
        pace,
        on_frame,
        on_sample,
    )?;
    Ok(RunReport {
        session: session_id(&rec, path),
        frames: summary.frames,
        duration_s: summary.duration_s,
        extractors: on.iter().map(|e| e.name().to_string()).collect(),
        skipped: summary
            .streams
            .iter()
            .zip(&summary.late)
            .map(|(s, late)| (s.name.clone(), s.skipped.len() + late))
            .collect(),
        warnings: warnings::warnings(&summary.streams, &summary.late),
    })
}

/// Extracts one recording into frames (and whole streams) in memory, without writing
/// anything: for tools and tests on short recordings (`engage extract` streams to disk).
pub fn extract_recording(
    path: &Path,
    cfg: &ExtractConfig,
) -> Result<(Table, Vec<SensorStream>, Vec<String>), ExtractError> {
    let rec = Recording::open(path, &cfg.topics)?;
    let all = extractors(cfg)?;
    let on = enabled(&rec, &all)?;
    let mut times = Vec::new();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut samples: Vec<(usize, Sample)> = Vec::new();
    let summary = pipeline::run(
        &rec,
        &on,
        &cfg.sync,
        session_start(&rec),
        None,
        &mut |f, _| {
            times.push(f.time_nanos);
            rows.push(f.values.clone());
            Ok(())
        },
        Some(&mut |i, s| {
            samples.push((i, s.clone()));
            Ok(())
        }),
    )?;
    let mut streams = summary.streams;
    for (i, s) in samples {
        streams[i].samples.push(s);
    }
    let session = session_id(&rec, path);
    let mut frames = frame_table(&session, times, &rows);
    frames.metadata = frame_metadata(&rec, &session, &streams, &summary.late);
    Ok((
        frames,
        streams,
        on.iter().map(|e| e.name().to_string()).collect(),
    ))
}

fn frame_table(session: &str, times: Vec<i64>, rows: &[Vec<f64>]) -> Table {
    let n = times.len();
    let mut t = Table::new();
    t.push("session", Column::Str(vec![session.to_string(); n]));
    t.push("time_nanos", Column::Int(times));
    for (k, name) in frame_columns().iter().enumerate() {
        t.push(name, Column::Num(rows.iter().map(|r| r[k]).collect()));
    }
    t
}

fn frame_metadata(
    rec: &Recording,
    session: &str,
    streams: &[SensorStream],
    late: &[usize],
) -> BTreeMap<String, String> {
    let mut m = BTreeMap::new();
    m.insert("engage_version".into(), env!("CARGO_PKG_VERSION").into());
    m.insert("catalogue_hash".into(), crate::catalogue::catalogue_hash());
    m.insert("session".into(), session.to_string());
    m.insert("scenario".into(), rec.session.scenario.to_string());
    m.insert("participants".into(), rec.session.participants.join(","));
    for (s, l) in streams.iter().zip(late) {
        m.insert(
            format!("skipped.{}", s.name),
            (s.skipped.len() + l).to_string(),
        );
    }
    m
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
/// Frames and stream rows are written as they are made; every file appears under its name
/// only when complete.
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
    let stream_dir = streams_dir.map(|d| d.join(&stem));
    if !force {
        if let Some(old) = up_to_date(&out, stream_dir.as_deref(), &config_hash, &input_hash) {
            let period = cfg.sync.frame_period_nanos() as f64 / 1e9;
            return Ok(SessionReport {
                session: old.metadata.get("session").cloned().unwrap_or(stem),
                recording: path.to_path_buf(),
                frames_path: out,
                frames: old.n_rows(),
                duration_s: old.n_rows() as f64 * period,
                extractors: Vec::new(),
                skipped: Vec::new(),
                warnings: Vec::new(),
                resumed: true,
                seconds: start.elapsed().as_secs_f64(),
            });
        }
    }
    let hashes = [("config_hash", &config_hash), ("input_hash", &input_hash)];
    let r = writer::write_session(path, cfg, &out, stream_dir.as_deref(), &hashes)?;
    Ok(SessionReport {
        session: r.session,
        recording: path.to_path_buf(),
        frames_path: out,
        frames: r.frames,
        duration_s: r.duration_s,
        extractors: r.extractors,
        skipped: r.skipped,
        warnings: r.warnings,
        resumed: false,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The frames table at `out` when it (and every stream file in `streams`, when asked) was
/// made from the same input with the same config.
fn up_to_date(
    out: &Path,
    streams: Option<&Path>,
    config_hash: &str,
    input_hash: &str,
) -> Option<Table> {
    let same = |t: &Table| {
        t.metadata.get("config_hash").map(String::as_str) == Some(config_hash)
            && t.metadata.get("input_hash").map(String::as_str) == Some(input_hash)
    };
    let old = Table::read(out).ok().filter(same)?;
    if let Some(dir) = streams {
        let files: Vec<PathBuf> = std::fs::read_dir(dir)
            .ok()?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "parquet"))
            .collect();
        let fresh = |p: &PathBuf| {
            crate::table::read_metadata(p).ok().is_some_and(|m| {
                m.get("config_hash").map(String::as_str) == Some(config_hash)
                    && m.get("input_hash").map(String::as_str) == Some(input_hash)
            })
        };
        let expected: usize = old
            .metadata
            .keys()
            .filter(|k| k.starts_with("skipped."))
            .count();
        if files.len() != expected || !files.iter().all(fresh) {
            return None;
        }
    }
    Some(old)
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
    /// Memory the extraction may use, bytes (default [`DEFAULT_MEMORY_LIMIT`]): sessions run
    /// in parallel only as far as [`SESSION_MEMORY`] each fits in it.
    pub memory_limit: Option<u64>,
}

/// Default memory budget of a corpus extraction: 2 GiB.
pub const DEFAULT_MEMORY_LIMIT: u64 = 2 << 30;

/// What one session's extraction holds at most, bytes: its queues (32 messages for each
/// extractor, a 0.5 s reordering window, 1 s of latched-channel search), a batch of camera
/// frames in flight and the Parquet pages of its outputs. Raw 640×480 RGB at 30 Hz sets it.
pub const SESSION_MEMORY: u64 = 512 << 20;

/// How many sessions run at once within `limit` bytes on this machine.
pub fn parallel_sessions(limit: u64) -> usize {
    let by_memory = (limit / SESSION_MEMORY).max(1) as usize;
    by_memory.min(rayon::current_num_threads().max(1))
}

/// Extracts a corpus directory in parallel within the memory budget; `tick` is called
/// after each session.
pub fn extract_corpus(
    job: &CorpusJob,
    cfg: &ExtractConfig,
    tick: &(dyn Fn(&str) + Sync),
) -> Result<Vec<SessionReport>, ExtractError> {
    cfg.check()?;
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
    let n = parallel_sessions(job.memory_limit.unwrap_or(DEFAULT_MEMORY_LIMIT));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .map_err(|e| ExtractError::Config(format!("thread pool: {e}")))?;
    let mut reports: Vec<SessionReport> = pool.install(|| {
        recs.par_iter()
            .map(|p| {
                let r = extract_to(p, &out, streams.as_deref(), cfg, job.force);
                done.fetch_add(1, Ordering::Relaxed);
                tick(&p.file_stem().unwrap_or_default().to_string_lossy());
                r
            })
            .collect::<Result<Vec<_>, _>>()
    })?;
    reports.sort_by(|a, b| a.session.cmp(&b.session));
    Ok(reports)
}

#[cfg(test)]
mod tests;
