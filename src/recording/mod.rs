//! Recordings: one MCAP file per session (profile `ros2`, CDR messages, `ros2msg` schemas),
//! as written down in `corpus-schema/recording.md`. Reading (also ROS 1 bags and ROS 1
//! MCAPs), writing, message types, clocks and the experimenter notes that ride along.

pub mod bag;
pub mod bag_write;
pub mod carmen;
pub mod cdr;
pub mod decoder;
mod mcap_data;
pub mod mcap_read;
pub mod msgs;
pub mod notes;
pub mod reader;
pub mod ros1;
pub mod session;
pub mod stream;
pub mod topics;
pub mod writer;

use std::path::{Path, PathBuf};

pub use decoder::TopicDecoder;
pub use msgs::RosMessage;
pub use reader::{ChannelInfo, RawMessage, Recording, Stamped};
pub use session::SessionInfo;
pub use stream::{losses_seen, Loss, ReadOptions};
pub use topics::Topics;
pub use writer::{RecordingWriter, WriterOptions};

/// Why a recording could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum RecordingError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: MCAP error: {source}")]
    Mcap {
        path: PathBuf,
        source: mcap::McapError,
    },
    #[error("{path}: {detail}")]
    Corrupt { path: PathBuf, detail: String },
    #[error(
        "{path}: byte {offset}{time}: {what} of {len} bytes is over the limit of {limit} bytes"
    )]
    TooLarge {
        path: PathBuf,
        offset: u64,
        what: String,
        len: u64,
        limit: u64,
        /// ` (after 12.345 s)`: the last message read before it, when there is one.
        time: String,
    },
    #[error("{path}: nothing could be read: {detail}")]
    Unreadable { path: PathBuf, detail: String },
    #[error("{path}: required channel {topic} is missing{}", others_of_type(.others))]
    MissingChannel {
        path: PathBuf,
        topic: String,
        /// The recording's channels of the type the missing one would carry.
        others: Vec<String>,
    },
    #[error("{path}: channel {topic} carries {found}, expected {expected}")]
    UnknownSchema {
        path: PathBuf,
        topic: String,
        found: String,
        expected: String,
    },
    #[error("{path}: channel {topic}, message {index} (log time {:.3} s): {source}", *log_time_nanos as f64 / 1e9)]
    Decode {
        path: PathBuf,
        topic: String,
        index: usize,
        log_time_nanos: i64,
        source: cdr::CdrError,
    },
    #[error("{path}: channel {topic}, message {index}: stamp {:.3} s is before the previous one ({:.3} s)", *time_nanos as f64 / 1e9, *previous_nanos as f64 / 1e9)]
    Unsorted {
        path: PathBuf,
        topic: String,
        index: usize,
        time_nanos: i64,
        previous_nanos: i64,
    },
}

impl RecordingError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_path_buf(),
            source,
        }
    }
    pub(crate) fn mcap(path: &Path, source: mcap::McapError) -> Self {
        Self::Mcap {
            path: path.to_path_buf(),
            source,
        }
    }
}

#[cfg(test)]
mod damage_tests;
#[cfg(test)]
mod tests;

/// The tail of a missing-channel message: where that type is in the recording instead.
fn others_of_type(others: &[String]) -> String {
    match others {
        [] => String::new(),
        [one] => format!(" (the recording has that type on {one}: name it as the topic)"),
        many => format!(
            " (the recording has that type on {}: name one as the topic)",
            many.join(", ")
        ),
    }
}
