//! Writes an engage recording: MCAP, profile `ros2`, CDR messages, `ros2msg` schemas, zstd
//! chunks with a full summary and indexes. The file appears only when [`RecordingWriter::finish`]
//! succeeds (written under a temporary name, then renamed).

use std::collections::{BTreeMap, HashMap};
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use mcap::records::{MessageHeader, Metadata};
use mcap::{Compression, WriteOptions};
use tempfile::NamedTempFile;

use super::msgs::RosMessage;
use super::notes::{self, Note};
use super::session::{SessionInfo, NOTES_METADATA, SESSION_METADATA};
use super::RecordingError;

/// Options of [`RecordingWriter`]; every default is what `ros2 bag record` would choose.
#[derive(Debug, Clone)]
pub struct WriterOptions {
    /// Target uncompressed chunk size in bytes. Default 4 MiB.
    pub chunk_size: u64,
    /// zstd level. Default 3.
    pub zstd_level: u32,
}

impl Default for WriterOptions {
    fn default() -> Self {
        Self {
            chunk_size: 4 << 20,
            zstd_level: 3,
        }
    }
}

/// An MCAP recording being written.
pub struct RecordingWriter {
    inner: mcap::Writer<BufWriter<NamedTempFile>>,
    path: PathBuf,
    channels: HashMap<String, u16>,
    sequences: HashMap<u16, u32>,
}

impl RecordingWriter {
    /// Starts a recording that will be at `path` once finished.
    pub fn create(path: &Path, options: &WriterOptions) -> Result<Self, RecordingError> {
        let dir = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let tmp =
            crate::fsio::temp_in(dir, ".mcap.part").map_err(|e| RecordingError::io(dir, e))?;
        let inner = WriteOptions::new()
            .profile("ros2")
            .library(concat!("engage ", env!("CARGO_PKG_VERSION")))
            .compression(Some(Compression::Zstd))
            .compression_level(options.zstd_level)
            .chunk_size(Some(options.chunk_size))
            .create(BufWriter::new(tmp))
            .map_err(|e| RecordingError::mcap(path, e))?;
        Ok(Self {
            inner,
            path: path.to_path_buf(),
            channels: HashMap::new(),
            sequences: HashMap::new(),
        })
    }

    fn channel<T: RosMessage>(&mut self, topic: &str) -> Result<u16, RecordingError> {
        if let Some(&id) = self.channels.get(topic) {
            return Ok(id);
        }
        let schema = self
            .inner
            .add_schema(T::SCHEMA_NAME, "ros2msg", T::definition().as_bytes())
            .map_err(|e| RecordingError::mcap(&self.path, e))?;
        let id = self
            .inner
            .add_channel(schema, topic, "cdr", &BTreeMap::new())
            .map_err(|e| RecordingError::mcap(&self.path, e))?;
        self.channels.insert(topic.to_string(), id);
        Ok(id)
    }

    /// Writes one message; `log_time_nanos` is the robot-clock time it was received.
    pub fn write<T: RosMessage>(
        &mut self,
        topic: &str,
        log_time_nanos: i64,
        msg: &T,
    ) -> Result<(), RecordingError> {
        let channel_id = self.channel::<T>(topic)?;
        let seq = self.sequences.entry(channel_id).or_insert(0);
        *seq += 1;
        let header = MessageHeader {
            channel_id,
            sequence: *seq,
            log_time: log_time_nanos.max(0) as u64,
            publish_time: log_time_nanos.max(0) as u64,
        };
        self.inner
            .write_to_known_channel(&header, &msg.encode())
            .map_err(|e| RecordingError::mcap(&self.path, e))
    }

    /// Writes the session metadata record.
    pub fn write_session(&mut self, info: &SessionInfo) -> Result<(), RecordingError> {
        self.inner
            .write_metadata(&Metadata {
                name: SESSION_METADATA.into(),
                metadata: info.to_metadata(),
            })
            .map_err(|e| RecordingError::mcap(&self.path, e))
    }

    /// Writes the experimenter notes as a metadata record (key `csv`).
    pub fn write_notes(&mut self, notes: &[Note]) -> Result<(), RecordingError> {
        let mut m = BTreeMap::new();
        m.insert("csv".to_string(), notes::to_csv(notes));
        self.inner
            .write_metadata(&Metadata {
                name: NOTES_METADATA.into(),
                metadata: m,
            })
            .map_err(|e| RecordingError::mcap(&self.path, e))
    }

    /// Writes the summary and indexes and moves the file into place.
    pub fn finish(mut self) -> Result<PathBuf, RecordingError> {
        self.inner
            .finish()
            .map_err(|e| RecordingError::mcap(&self.path, e))?;
        let buf = self.inner.into_inner();
        let tmp = buf
            .into_inner()
            .map_err(|e| RecordingError::io(&self.path, e.into_error()))?;
        tmp.as_file()
            .sync_all()
            .map_err(|e| RecordingError::io(&self.path, e))?;
        tmp.persist(&self.path)
            .map_err(|e| RecordingError::io(&self.path, e.error))?;
        Ok(self.path)
    }
}
