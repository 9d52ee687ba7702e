//! Corpus labeling (the paper's "Corpus labeling" section): from the experimenter's notes,
//! the tablet touches and the extracted laser target track — never from any ground truth —
//! each 80 ms frame gets one of the five classes. `interact` runs from the first to the last
//! touch of a touch episode, `will_interact` is the direct approach before it,
//! `leave_interact` the direct path away after it, `no_one` is while nobody is in the room,
//! `someone_around` the rest. Every threshold is a [`LabelParams`] field; the rules are
//! written down in `corpus-schema/labels.md`.
//!
//! [`label_session`] is the pure per-session function; [`label_corpus`] reads a corpus
//! directory (`frames/`, `recordings/`, `notes/`), writes `corpus.parquet` (or the 3-class
//! `corpus3.parquet`) and a review sheet per session (`review/<session>.svg` and `.png`),
//! after applying an expert's overrides file.

pub mod approach;
pub mod contradictions;
pub mod corpus;
pub mod episodes;
pub mod occupancy;
pub mod overrides;
pub mod params;
pub mod review;
pub mod rules;
pub mod track;

use std::path::PathBuf;

pub use contradictions::{Contradiction, ContradictionKind};
pub use corpus::{label_corpus, label_corpus_with, LabelOptions, LabelSummary, SessionSummary};
pub use episodes::{touch_episodes, TouchEpisode};
pub use overrides::{apply_overrides, parse_overrides, read_overrides, Override};
pub use params::LabelParams;
pub use rules::{label_session, EpisodeLabels, SessionLabels};

/// Why labeling could not run, naming the file, session or line.
#[derive(Debug, thiserror::Error)]
pub enum LabelError {
    #[error("label parameters: {0}")]
    Params(String),
    #[error(transparent)]
    Table(#[from] crate::table::TableError),
    #[error(transparent)]
    Recording(#[from] crate::recording::RecordingError),
    #[error(transparent)]
    Notes(#[from] crate::recording::notes::NotesError),
    #[error("session {session}: frames: {detail}")]
    Frames { session: String, detail: String },
    #[error("{path}:{line}: {detail}")]
    Overrides {
        path: PathBuf,
        line: usize,
        detail: String,
    },
    #[error("session {session}: {detail}")]
    MissingInput { session: String, detail: String },
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: review sheet: {detail}")]
    Review { path: PathBuf, detail: String },
    #[error("{dir}: no frames/*.parquet to label (run `engage extract` first)")]
    NoSessions { dir: PathBuf },
}

#[cfg(test)]
mod tests;
