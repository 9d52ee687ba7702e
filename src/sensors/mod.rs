//! Sensor extractors: each reads its channels from a recording and produces a native-rate
//! [`SensorStream`](crate::frames::SensorStream). Extractors never read simulation truth.

use std::path::PathBuf;

use crate::frames::{Sample, SensorStream, Skip};
use crate::recording::{Recording, RecordingError, Topics};

pub mod audio;
pub mod body;
pub mod face;
pub mod laser;

/// Why an extractor could not run.
#[derive(Debug, thiserror::Error)]
pub enum SensorError {
    #[error(transparent)]
    Recording(#[from] RecordingError),
    /// Input that no documented skip covers: names the file, the channel and the time.
    #[error("{path}: channel {topic} at {:.3} s: {detail}", *time_nanos as f64 / 1e9)]
    BadInput {
        path: PathBuf,
        topic: String,
        time_nanos: i64,
        detail: String,
    },
    #[error("{0}")]
    Config(String),
    #[error(transparent)]
    Param(#[from] crate::config::ParamError),
}

/// What an incremental extractor hands on after a message: samples and skips, each with
/// the index of its stream (in the order of [`StreamingExtractor::streams`]).
#[derive(Debug, Default)]
pub struct Emitted {
    pub samples: Vec<(usize, Sample)>,
    pub skips: Vec<(usize, Skip)>,
}

impl Emitted {
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty() && self.skips.is_empty()
    }
}

/// A running extractor of one recording: it sees the messages of its channels one at a time
/// in log-time order and keeps only what it needs to go on (tracker state, noise floor, a
/// short window of recent messages), never the session's messages.
pub trait StreamingExtractor: Send {
    /// The streams it makes: names and columns (no samples).
    fn streams(&self) -> Vec<SensorStream>;
    /// Takes one message of one of its channels; completed samples go to `out`.
    fn push(
        &mut self,
        topic: &str,
        log_time_nanos: i64,
        payload: &[u8],
        out: &mut Emitted,
    ) -> Result<(), SensorError>;
    /// The recording has ended: the samples still held go to `out`.
    fn finish(&mut self, out: &mut Emitted) -> Result<(), SensorError>;
    /// The time (robot clock) of the oldest input it holds back that may still give a
    /// sample, e.g. camera frames waiting for a search window; `None` when it holds none.
    /// Frames at or after it wait for that sample.
    fn held_since(&self) -> Option<i64> {
        None
    }
}

/// One small trait shared by the extractors: which channels they read and what they make.
pub trait Extractor: Sync {
    /// Short name (`laser`, `body`, `face`, `audio`).
    fn name(&self) -> &'static str;
    /// Topics this extractor reads. It runs when any of them other than `/tf_static`, `/tf`,
    /// `/odom` and the audio format channel is present.
    fn topics(&self, topics: &Topics) -> Vec<String>;
    /// Other sensors' topics it also reads, which do not by themselves make it run.
    fn context_topics(&self, _topics: &Topics) -> Vec<String> {
        Vec::new()
    }
    /// Starts an incremental run on `recording` (message schemas, clocks and topic names
    /// come from it; the messages are pushed by the caller, see [`StreamingExtractor`]).
    fn start(&self, recording: &Recording) -> Result<Box<dyn StreamingExtractor>, SensorError>;

    /// Runs on a whole recording in one pass and returns the complete streams (for tools
    /// and tests; `engage extract` streams instead).
    fn extract(&self, recording: &Recording) -> Result<Vec<SensorStream>, SensorError> {
        let mut run = self.start(recording)?;
        let mut streams = run.streams();
        let t = recording.topics();
        let mut topics = self.topics(t);
        topics.extend(self.context_topics(t));
        let mut out = Emitted::default();
        let mut err = None;
        recording.each_message(&mut |topic, time, data| {
            if err.is_none() && topics.iter().any(|x| x == topic) {
                if let Err(e) = run.push(topic, time, data, &mut out) {
                    err = Some(e);
                }
                collect(&mut streams, &mut out);
            }
        })?;
        if let Some(e) = err {
            return Err(e);
        }
        run.finish(&mut out)?;
        collect(&mut streams, &mut out);
        Ok(streams)
    }
}

fn collect(streams: &mut [SensorStream], out: &mut Emitted) {
    for (i, s) in out.samples.drain(..) {
        streams[i].samples.push(s);
    }
    for (i, s) in out.skips.drain(..) {
        streams[i].skipped.push(s);
    }
}
