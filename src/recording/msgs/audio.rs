//! Audio messages of `audio_common_msgs`: PCM blocks and the format of the channel.

use super::{with_deps, Header, RosMessage, HEADER_DEF, TIME_DEF};
use crate::recording::cdr::{CdrError, CdrReader, CdrWriter};

/// `audio_common_msgs/msg/AudioDataStamped`: a block of interleaved PCM as described by the
/// channel's [`AudioInfo`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AudioDataStamped {
    pub header: Header,
    pub data: Vec<u8>,
}

impl RosMessage for AudioDataStamped {
    const SCHEMA_NAME: &'static str = "audio_common_msgs/msg/AudioDataStamped";
    fn definition() -> String {
        with_deps(
            "std_msgs/Header header\naudio_common_msgs/AudioData audio\n",
            &[
                ("audio_common_msgs/AudioData", "uint8[] data\n"),
                HEADER_DEF,
                TIME_DEF,
            ],
        )
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.header.write(&mut w);
        w.bytes(&self.data);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            header: Header::read(&mut r)?,
            data: r.bytes()?,
        })
    }
    fn decode_ros1(payload: &[u8]) -> Option<Result<Self, CdrError>> {
        Some(crate::recording::ros1::decode_audio_data_stamped(payload))
    }
}

/// `audio_common_msgs/msg/AudioInfo`: format of the PCM on the audio channel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AudioInfo {
    pub channels: u8,
    pub sample_rate: u32,
    /// `S16LE` for the Kinect's array.
    pub sample_format: String,
    pub bitrate: u32,
    /// `wave` for raw PCM.
    pub coding_format: String,
}

impl RosMessage for AudioInfo {
    const SCHEMA_NAME: &'static str = "audio_common_msgs/msg/AudioInfo";
    fn definition() -> String {
        "uint8 channels\nuint32 sample_rate\nstring sample_format\nuint32 bitrate\nstring coding_format\n"
            .to_string()
    }
    fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        w.u8(self.channels);
        w.u32(self.sample_rate);
        w.string(&self.sample_format);
        w.u32(self.bitrate);
        w.string(&self.coding_format);
        w.finish()
    }
    fn decode(payload: &[u8]) -> Result<Self, CdrError> {
        let mut r = CdrReader::new(payload)?;
        Ok(Self {
            channels: r.u8()?,
            sample_rate: r.u32()?,
            sample_format: r.string()?,
            bitrate: r.u32()?,
            coding_format: r.string()?,
        })
    }
    fn decode_ros1(payload: &[u8]) -> Option<Result<Self, CdrError>> {
        Some(crate::recording::ros1::decode_audio_info(payload))
    }
}
