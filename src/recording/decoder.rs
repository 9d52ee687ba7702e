//! Decoding one message at a time, for extractors that consume a recording as a stream:
//! the channel's schema is checked once, every message is put on the robot clock, and a
//! message whose stamp goes back in time is handed back as a skip rather than failing the run.

use std::marker::PhantomData;
use std::path::PathBuf;

use super::msgs::RosMessage;
use super::reader::{Recording, Stamped};
use super::RecordingError;
use crate::frames::Skip;

/// Decodes the messages of one topic, in order, onto the robot clock.
pub struct TopicDecoder<T> {
    path: PathBuf,
    topic: String,
    ros1: bool,
    offset: i64,
    stamp_of: fn(&T) -> i64,
    index: usize,
    prev: i64,
    _msg: PhantomData<fn() -> T>,
}

impl<T: RosMessage> TopicDecoder<T> {
    /// A decoder for `topic` of `recording`, which must carry `T`; `None` when the recording
    /// has no such channel. `stamp_of` gives a message's own time (its header stamp).
    pub fn new(
        recording: &Recording,
        topic: &str,
        stamp_of: fn(&T) -> i64,
    ) -> Result<Option<Self>, RecordingError> {
        if !recording.has_topic(topic) {
            return Ok(None);
        }
        let ros1 = recording.expect_schema::<T>(topic)?;
        let offset = if recording.topics().on_kinect_clock(topic) {
            recording.session.kinect_clock_offset_nanos
        } else {
            0
        };
        Ok(Some(Self {
            path: recording.path().to_path_buf(),
            topic: topic.to_string(),
            ros1,
            offset,
            stamp_of,
            index: 0,
            prev: i64::MIN,
            _msg: PhantomData,
        }))
    }

    pub fn topic(&self) -> &str {
        &self.topic
    }

    /// The next message: decoded and on the robot clock, or a skip when its stamp is before
    /// the previous message's. A payload that does not decode is an error naming the file,
    /// the channel, the message's index and its log time.
    pub fn decode(
        &mut self,
        log_time_nanos: i64,
        data: &[u8],
    ) -> Result<Result<Stamped<T>, Skip>, RecordingError> {
        let index = self.index;
        self.index += 1;
        let decoded = if self.ros1 {
            T::decode_ros1(data).expect("checked by expect_schema")
        } else {
            T::decode(data)
        };
        let msg = decoded.map_err(|source| RecordingError::Decode {
            path: self.path.clone(),
            topic: self.topic.clone(),
            index,
            log_time_nanos,
            source,
        })?;
        let time_nanos = (self.stamp_of)(&msg) + self.offset;
        if time_nanos < self.prev {
            return Ok(Err(Skip {
                time_nanos,
                reason: format!(
                    "{} message {index}: stamp {:.3} s is before the previous one ({:.3} s)",
                    self.topic,
                    time_nanos as f64 / 1e9,
                    self.prev as f64 / 1e9
                ),
            }));
        }
        self.prev = time_nanos;
        Ok(Ok(Stamped { time_nanos, msg }))
    }
}
