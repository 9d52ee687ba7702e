//! Sensor extractors: each reads its channels from a recording and produces a native-rate
//! [`SensorStream`](crate::frames::SensorStream). Extractors never read simulation truth.

use std::collections::HashMap;
use std::path::PathBuf;

use crate::frames::SensorStream;
use crate::recording::{RawMessage, Recording, RecordingError, Topics};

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
}

/// One small trait shared by the extractors: which channels they read and what they make.
pub trait Extractor: Sync {
    /// Short name (`laser`, `body`, `face`, `audio`).
    fn name(&self) -> &'static str;
    /// Topics this extractor reads. It runs when any of them other than `/tf_static`,
    /// `/odom` and the audio format channel is present.
    fn topics(&self, topics: &Topics) -> Vec<String>;
    /// Other sensors' topics it also reads, which do not by themselves make it run.
    fn context_topics(&self, _topics: &Topics) -> Vec<String> {
        Vec::new()
    }
    /// Runs on the raw messages of its topics (read in one pass by the caller).
    fn extract(
        &self,
        recording: &Recording,
        raw: &HashMap<String, Vec<RawMessage>>,
    ) -> Result<Vec<SensorStream>, SensorError>;
}
