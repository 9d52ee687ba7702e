//! `engage simulate`: a synthetic corpus in exactly the recording format, with ground truth
//! kept apart. The simulator is a world model of its own (an L-shaped home-like room,
//! participants who walk, sit, turn, speak and play the tablet game, and the robot's laser,
//! Kinect skeletons, RGB camera, microphone array and tablet); it shares no code with the
//! extractors. Layout and truth contract: `corpus-schema/simulation.md`, `corpus-schema/truth.md`.

pub mod audio;
pub mod behaviour;
pub mod bystanders;
pub mod carried;
pub mod config;
pub mod drive;
pub mod face_sprites;
pub mod gaze;
pub mod jpeg;
pub mod kinect;
pub mod laser;
pub mod motion;
pub mod plan;
pub mod rgb;
pub mod room;
pub mod session;
pub mod timeline;
pub mod truth;
pub mod world;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_carried;
#[cfg(test)]
mod tests_drive;
#[cfg(test)]
mod tests_faces;
#[cfg(test)]
mod tests_world;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

pub use config::{PlanParams, Profile, SensorParams, SimConfig, FRAME_NANOS};
pub use plan::{CorpusPlan, SessionPlan};
pub use session::SessionSummary;
pub use world::World;

/// Why a simulation could not be done.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The file could not be read, is not TOML, or has an unknown key (the message names
    /// the file, and the parser's names the line and key).
    #[error("bad simulation config: {0}")]
    Config(#[from] crate::config::ConfigError),
    #[error("{path}: bad simulation config: {source}")]
    Param {
        path: PathBuf,
        source: crate::config::ParamError,
    },
    #[error("cannot plan the corpus: {detail}")]
    Plan { detail: String },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Recording(#[from] crate::recording::RecordingError),
    #[error(transparent)]
    Table(#[from] crate::table::TableError),
    #[error("session {session}: cannot encode an RGB frame: {source}")]
    Encode {
        session: String,
        source: jpeg::JpegError,
    },
}

/// What a whole simulation produced (also written as `corpus.json`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SimSummary {
    pub seed: u64,
    /// The world profile simulated (`clean` or `realistic`).
    pub profile: String,
    pub sessions: Vec<SessionSummary>,
    pub participants: usize,
    pub interactions: usize,
    pub frames: u64,
    pub duration_s: f64,
    pub recording_bytes: u64,
    /// Frames with at least one tracked skeleton (the paper: fewer than 30 %).
    pub frames_with_skeleton: u64,
}

/// Options that narrow a config from the command line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// Simulate only the first N sessions of the plan.
    pub sessions: Option<usize>,
    /// Total simulated minutes (replaces `plan.total_frames`).
    pub minutes: Option<f64>,
    pub seed: Option<u64>,
    pub rgb: Option<bool>,
    /// World profile (replaces `profile`).
    pub profile: Option<Profile>,
}

impl Overrides {
    /// The config with these overrides applied and checked.
    pub fn apply(&self, cfg: &SimConfig) -> Result<SimConfig, SimError> {
        let mut c = cfg.clone();
        if let Some(m) = self.minutes {
            c.plan.total_frames = (m * 60.0 * 1e9 / FRAME_NANOS as f64).round().max(0.0) as u64;
        }
        if let Some(s) = self.seed {
            c.seed = s;
        }
        if let Some(r) = self.rgb {
            c.sensors.rgb = r;
        }
        if let Some(p) = self.profile {
            c.profile = p;
        }
        c.check().map_err(|source| SimError::Param {
            path: PathBuf::from("<command line>"),
            source,
        })?;
        Ok(c)
    }
}

/// Plans the corpus of `cfg` (no sensor data).
pub fn plan_corpus(cfg: &SimConfig) -> Result<CorpusPlan, SimError> {
    plan::plan(cfg, &World::home())
}

/// Simulates the corpus of `cfg` into `out` (recordings/, notes/, truth/, corpus.json),
/// sessions in parallel; `progress(done, total)` is called as sessions finish.
/// `sessions` limits the run to the first N sessions of the plan.
pub fn run(
    cfg: &SimConfig,
    sessions: Option<usize>,
    out: &Path,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<SimSummary, SimError> {
    let world = World::home();
    let plan = plan::plan(cfg, &world)?;
    let n = sessions
        .unwrap_or(plan.sessions.len())
        .min(plan.sessions.len());
    let todo = &plan.sessions[..n];
    std::fs::create_dir_all(out).map_err(|e| SimError::Io {
        path: out.to_path_buf(),
        source: e,
    })?;
    let done = AtomicUsize::new(0);
    progress(0, n);
    // Longest sessions first, each worker taking the next when it is free (a long session
    // started last would leave the other cores idle); a session's output depends on its
    // plan alone, and the summaries keep plan order.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(todo[i].n_frames));
    let next = AtomicUsize::new(0);
    let results = Mutex::new(Vec::with_capacity(n));
    rayon::scope(|sc| {
        for _ in 0..rayon::current_num_threads().min(n) {
            sc.spawn(|_| {
                while let Some(&i) = order.get(next.fetch_add(1, Ordering::SeqCst)) {
                    let r = session::simulate(cfg, &world, &todo[i], out);
                    progress(done.fetch_add(1, Ordering::SeqCst) + 1, n);
                    results.lock().expect("no worker panicked").push((i, r));
                }
            });
        }
    });
    let mut results = results.into_inner().expect("no worker panicked");
    results.sort_by_key(|r| r.0);
    let sessions: Vec<SessionSummary> =
        results.into_iter().map(|r| r.1).collect::<Result<_, _>>()?;
    let mut people: Vec<&String> = sessions
        .iter()
        .flat_map(|s| s.participants.iter())
        .collect();
    people.sort();
    people.dedup();
    let summary = SimSummary {
        seed: cfg.seed,
        profile: cfg.profile.as_str().to_string(),
        participants: people.len(),
        interactions: sessions.iter().map(|s| s.interactions).sum(),
        frames: sessions.iter().map(|s| s.frames).sum(),
        duration_s: sessions.iter().map(|s| s.duration_s).sum(),
        recording_bytes: sessions.iter().map(|s| s.recording_bytes).sum(),
        frames_with_skeleton: sessions.iter().map(|s| s.frames_with_skeleton).sum(),
        sessions,
    };
    let json = serde_json::to_string_pretty(&summary).expect("summary serialises");
    let path = out.join("corpus.json");
    crate::fsio::write_bytes_atomic(&path, json.as_bytes())
        .map_err(|e| SimError::Io { path, source: e })?;
    Ok(summary)
}
