//! The frame source of `engage detect`: the streaming replay of `engage extract`
//! ([`crate::extract::replay_timed`]). Each frame is handed over as soon as it is final,
//! with the instant it became so, while the reader and the extractors go on with the rest
//! of the recording; its values depend only on messages up to its time plus the settling
//! delay (the extractors and the synchroniser are causal), which is what a robot running
//! online would see. Memory holds the pipeline's queues, not the recording's frames.

use std::path::Path;
use std::time::{Duration, Instant};

use crate::extract::{ExtractConfig, ExtractError, Pacing};

pub use crate::extract::Frame;

use super::DetectError;

/// What a replay went through.
#[derive(Debug, Clone)]
pub struct Replayed {
    pub session: String,
    pub frames: usize,
    /// Extractors that ran.
    pub extractors: Vec<String>,
    /// Counted skips per stream.
    pub skipped: Vec<(String, usize)>,
    /// Wall seconds of the replay.
    pub seconds: f64,
    /// Of which spent in `on_frame` (the decisions and what the caller does with them).
    pub on_frame_seconds: f64,
}

/// Replays `path` frame by frame through `on_frame` (the frame and the instant it became
/// final), in time order; at `pace` times the recording's speed when given (1: as a robot
/// receives it), else as fast as it can be read. An error from `on_frame` stops the replay and is returned.
pub fn replay(
    path: &Path,
    cfg: &ExtractConfig,
    pace: Option<Pacing>,
    on_frame: &mut dyn FnMut(&Frame, Instant) -> Result<(), DetectError>,
) -> Result<Replayed, DetectError> {
    let t0 = Instant::now();
    let mut inside = Duration::ZERO;
    let mut failed: Option<DetectError> = None;
    let run = crate::extract::replay_timed(path, cfg, pace, &mut |f, ready| {
        let t = Instant::now();
        let r = on_frame(f, ready);
        inside += t.elapsed();
        r.map_err(|e| {
            failed = Some(e);
            // only stops the replay; the caller's error is returned below
            ExtractError::Config("stopped by the caller".into())
        })
    });
    if let Some(e) = failed {
        return Err(e);
    }
    let run = run?;
    Ok(Replayed {
        session: run.session,
        frames: run.frames,
        extractors: run.extractors,
        skipped: run.skipped,
        seconds: t0.elapsed().as_secs_f64(),
        on_frame_seconds: inside.as_secs_f64(),
    })
}
