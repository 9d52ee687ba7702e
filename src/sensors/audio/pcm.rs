//! PCM blocks of the audio channel: the format from `AudioInfo` and the decoding of
//! interleaved signed 16-bit little-endian samples.

use crate::recording::msgs::AudioInfo;

use super::AudioError;

/// What the samples of the audio channel are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PcmFormat {
    pub channels: usize,
    pub sample_rate: u32,
}

impl PcmFormat {
    /// The Kinect v1 array's format: 4 channels at 16 kHz.
    pub const KINECT: PcmFormat = PcmFormat {
        channels: 4,
        sample_rate: 16_000,
    };

    /// Checks an `AudioInfo`: interleaved S16LE raw PCM (`coding_format` `wave` or empty),
    /// at least one channel, a positive rate.
    pub fn from_info(info: &AudioInfo) -> Result<Self, AudioError> {
        let fmt = info.sample_format.to_ascii_uppercase();
        if fmt != "S16LE" {
            return Err(AudioError::Format(format!(
                "sample format {:?} is not supported (engage reads S16LE)",
                info.sample_format
            )));
        }
        let coding = info.coding_format.to_ascii_lowercase();
        if !(coding.is_empty() || coding == "wave" || coding == "pcm" || coding == "raw") {
            return Err(AudioError::Format(format!(
                "coding format {:?} is not raw PCM (engage reads wave)",
                info.coding_format
            )));
        }
        if info.channels == 0 || info.sample_rate == 0 {
            return Err(AudioError::Format(format!(
                "{} channel(s) at {} Hz is not a usable format",
                info.channels, info.sample_rate
            )));
        }
        Ok(Self {
            channels: info.channels as usize,
            sample_rate: info.sample_rate,
        })
    }

    /// Duration of `frames` sample frames, nanoseconds.
    pub fn nanos(&self, frames: u64) -> i64 {
        (frames as i128 * 1_000_000_000 / self.sample_rate as i128) as i64
    }
}

/// Decodes interleaved S16LE bytes into samples; the length must be a whole number of
/// sample frames (2 bytes × channels).
pub fn decode_s16le(bytes: &[u8], channels: usize) -> Result<Vec<i16>, AudioError> {
    let frame = 2 * channels.max(1);
    if bytes.len() % frame != 0 {
        return Err(AudioError::PcmLength {
            bytes: bytes.len(),
            channels,
        });
    }
    Ok(bytes
        .chunks_exact(2)
        .map(|b| i16::from_le_bytes([b[0], b[1]]))
        .collect())
}

/// Encodes samples as S16LE bytes (the inverse of [`decode_s16le`]).
pub fn encode_s16le(samples: &[i16]) -> Vec<u8> {
    samples.iter().flat_map(|s| s.to_le_bytes()).collect()
}
