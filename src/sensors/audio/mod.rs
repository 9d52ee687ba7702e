//! The audio extractor: the Kinect's 4-channel PCM (`/kinect/audio`, format from
//! `/kinect/audio/info`) to the speech activity decision every 10 ms (`sad_event`, stream
//! `sad`) and the sound-source direction every 125 ms (`beam`, `angle`,
//! `source_confidence`, stream `sound_source`); when the recording has no usable
//! multi-channel PCM, the direction comes from the SDK's own report (`/kinect/sound_source`).
//!
//! [`sad`] wraps WebRTC's detector, [`ssl`] is SRP-PHAT over a configurable
//! [`geometry`], [`analyser`] puts both on the blocks' timeline, [`synth`] makes array
//! signals of a known direction for tests and benchmarks. Definitions: `corpus-schema/audio.md`.

use crate::config::ParamError;
use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::frames::{Sample, SensorStream, Skip};
use crate::recording::msgs::{AudioDataStamped, SoundSource};
use crate::recording::{Recording, Topics};

use super::{Extractor, SensorError, StreamingExtractor};

pub mod analyser;
pub mod geometry;
pub mod pcm;
pub mod resample;
pub mod sad;
pub mod ssl;
pub mod streaming;
pub mod synth;

pub use analyser::{Analysis, AudioAnalyser};
pub use geometry::{ArrayGeometry, Coverage, Mic};
pub use pcm::{decode_s16le, PcmFormat};
pub use sad::{SadParams, SpeechDetector};
pub use ssl::{nearest_beam, Direction, Localizer, SslParams};

/// Why audio could not be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AudioError {
    #[error("PCM block of {bytes} bytes is not a whole number of {channels}-channel S16LE sample frames ({} bytes each)", 2 * channels)]
    PcmLength { bytes: usize, channels: usize },
    #[error("audio format: {0}")]
    Format(String),
    #[error("sample rate {0} Hz is too low for speech detection (at least 8000 Hz)")]
    SadRate(u32),
    #[error("microphone geometry: {0}")]
    Geometry(String),
    #[error("audio parameters: {0}")]
    Params(String),
    #[error("audio parameters: {0}")]
    Param(#[from] crate::config::ParamError),
}

/// Wraps an angle to (−π, π].
pub(crate) fn wrap(a: f64) -> f64 {
    let r = a.rem_euclid(2.0 * PI);
    if r > PI {
        r - 2.0 * PI
    } else {
        r
    }
}

/// Where the `sound_source` stream comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum SourceChoice {
    /// SRP-PHAT on the PCM when it has one channel per microphone, else the SDK report.
    #[default]
    Auto,
    /// SRP-PHAT on the PCM only.
    Pcm,
    /// The SDK report (`/kinect/sound_source`) only.
    SdkReport,
}

/// Tunables of the audio extractor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AudioParams {
    pub sad: SadParams,
    pub ssl: SslParams,
    /// Localisation window and period, milliseconds. Default 125 (8 Hz, as the Kinect SDK).
    pub window_ms: f64,
    /// How far a block's stamp may stray from the sample-count timeline before a new run
    /// starts, milliseconds. Default 20.
    pub max_jitter_ms: f64,
    /// The microphone array. Default: the Kinect v1 ([`ArrayGeometry::kinect_v1`]).
    pub geometry: ArrayGeometry,
    /// Where directions come from. Default `auto`.
    pub source: SourceChoice,
}

impl Default for AudioParams {
    fn default() -> Self {
        Self {
            sad: SadParams::default(),
            ssl: SslParams::default(),
            window_ms: 125.0,
            max_jitter_ms: 20.0,
            geometry: ArrayGeometry::kinect_v1(),
            source: SourceChoice::Auto,
        }
    }
}

impl AudioParams {
    pub fn check(&self) -> Result<(), ParamError> {
        self.sad.check()?;
        self.ssl.check()?;
        self.geometry.check()?;
        if !(self.window_ms >= 10.0 && self.window_ms <= 10_000.0) {
            return Err(ParamError::new(
                "window_ms",
                self.window_ms,
                "is not in 10..=10000",
            ));
        }
        if !(self.max_jitter_ms >= 0.0 && self.max_jitter_ms <= 1000.0) {
            return Err(ParamError::new(
                "max_jitter_ms",
                self.max_jitter_ms,
                "is not in 0..=1000",
            ));
        }
        Ok(())
    }
}

/// The audio extractor (name `audio`): streams `sad` and `sound_source`.
#[derive(Debug, Clone, Default)]
pub struct AudioExtractor {
    pub params: AudioParams,
}

impl AudioExtractor {
    pub fn new(params: AudioParams) -> Result<Self, SensorError> {
        params.check()?;
        Ok(Self { params })
    }

    /// Both streams from decoded messages: PCM blocks (robot clock), the channel's format
    /// (the Kinect's 4 × 16 kHz when `None`), and the SDK's reports.
    pub fn streams(
        &self,
        blocks: &[crate::recording::Stamped<AudioDataStamped>],
        format: Option<PcmFormat>,
        reports: &[crate::recording::Stamped<SoundSource>],
    ) -> Result<(SensorStream, SensorStream), AudioError> {
        let mut sad = SensorStream::new("sad", &["sad_event"], &[]);
        let mut src =
            SensorStream::new("sound_source", &["beam", "angle", "source_confidence"], &[]);
        let mut localised = false;
        let mut why_not = None;
        if !blocks.is_empty() {
            let format = format.unwrap_or(PcmFormat::KINECT);
            let geometry =
                (self.params.source != SourceChoice::SdkReport).then_some(&self.params.geometry);
            let mut a = AudioAnalyser::new(format, geometry, &self.params)?;
            for b in blocks {
                match decode_s16le(&b.msg.data, format.channels) {
                    Ok(s) => a.push(b.time_nanos, &s),
                    Err(e) => {
                        for s in [&mut sad, &mut src] {
                            s.skipped.push(Skip {
                                time_nanos: b.time_nanos,
                                reason: e.to_string(),
                            });
                        }
                    }
                }
            }
            why_not = a.localization_disabled().map(String::from);
            localised = why_not.is_none();
            let out = a.finish();
            sad.samples = out
                .sad
                .iter()
                .map(|&(t, s)| scene(t, vec![s as u8 as f64]))
                .collect();
            if localised {
                src.samples = out
                    .directions
                    .iter()
                    .map(|&(t, d)| scene(t, vec![d.beam_rad, d.angle_rad, d.confidence]))
                    .collect();
            }
        }
        if !localised && self.params.source != SourceChoice::Pcm && !reports.is_empty() {
            src.samples = reports
                .iter()
                .map(|r| {
                    let m = &r.msg;
                    scene(
                        r.time_nanos,
                        vec![
                            m.beam_angle as f64,
                            wrap(m.source_angle as f64),
                            (m.confidence as f64).clamp(0.0, 1.0),
                        ],
                    )
                })
                .collect();
        } else if !localised {
            if let (Some(why), Some(b)) = (why_not, blocks.first()) {
                src.skipped.push(Skip {
                    time_nanos: b.time_nanos,
                    reason: format!("no localisation: {why}"),
                });
            }
        }
        Ok((sad, src))
    }
}

fn scene(time_nanos: i64, values: Vec<f64>) -> Sample {
    Sample {
        time_nanos,
        scene: values,
        people: Vec::new(),
    }
}

impl Extractor for AudioExtractor {
    fn name(&self) -> &'static str {
        "audio"
    }

    fn topics(&self, topics: &Topics) -> Vec<String> {
        vec![
            topics.audio.clone(),
            topics.audio_info.clone(),
            topics.sound_source.clone(),
        ]
    }

    fn start(&self, recording: &Recording) -> Result<Box<dyn StreamingExtractor>, SensorError> {
        Ok(Box::new(streaming::AudioStream::new(
            self.clone(),
            recording,
        )?))
    }
}

#[cfg(test)]
mod tests;
