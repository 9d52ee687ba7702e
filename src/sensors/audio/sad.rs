//! Speech activity detection every 10 ms with WebRTC's voice activity detector
//! (`webrtc-vad`, libfvad), on one channel or the mean of all channels, with an optional
//! hangover that holds a speech decision for a few frames after the detector drops it.
//! Audio at a rate the detector does not take is converted to 16 kHz first ([`Resampler`]).

use crate::config::ParamError;
use serde::{Deserialize, Serialize};
use webrtc_vad::{SampleRate, Vad, VadMode};

use super::resample::Resampler;
use super::AudioError;

/// Length of one decision, milliseconds.
pub const SAD_FRAME_MS: u32 = 10;

/// Tunables of the speech detector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SadParams {
    /// WebRTC VAD aggressiveness, 0 (quality) to 3 (very aggressive). Default 2: chosen on
    /// synthesised speech in room noise (see `corpus-schema/audio.md`).
    pub mode: u8,
    /// Frames (10 ms each) a speech decision is held after the detector drops it.
    /// Default 5 (50 ms).
    pub hangover_frames: usize,
    /// Channel fed to the detector; `None` (default) = the mean of all channels.
    pub channel: Option<usize>,
}

impl Default for SadParams {
    fn default() -> Self {
        Self {
            mode: 2,
            hangover_frames: 5,
            channel: None,
        }
    }
}

impl SadParams {
    pub fn check(&self) -> Result<(), ParamError> {
        if self.mode > 3 {
            return Err(ParamError::new(
                "sad.mode",
                self.mode,
                "is out of range 0..=3",
            ));
        }
        if self.hangover_frames > 1000 {
            return Err(ParamError::new(
                "sad.hangover_frames",
                self.hangover_frames,
                "is more than 10 s",
            ));
        }
        Ok(())
    }
}

/// Sample rates WebRTC's detector accepts.
pub const SAD_RATES: [u32; 4] = [8_000, 16_000, 32_000, 48_000];

/// Lowest input rate: below 8 kHz the telephone speech band is not there to detect.
pub const MIN_SAD_RATE: u32 = 8_000;

/// A running detector: mono samples in, one decision per 10 ms out.
pub struct SpeechDetector {
    vad: Vad,
    frame_len: usize,
    hangover: usize,
    held: usize,
    /// Conversion to 16 kHz when the input rate is not one the detector takes.
    resampler: Option<Resampler>,
    /// Samples at the detector's rate not yet making a whole frame.
    pending: Vec<i16>,
    converted: Vec<i16>,
}

impl SpeechDetector {
    /// A detector for mono audio at `sample_rate` Hz: one of [`SAD_RATES`] directly, any
    /// other rate from [`MIN_SAD_RATE`] up through conversion to 16 kHz.
    pub fn new(params: &SadParams, sample_rate: u32) -> Result<Self, AudioError> {
        params.check()?;
        if sample_rate < MIN_SAD_RATE {
            return Err(AudioError::SadRate(sample_rate));
        }
        let (rate, vad_rate, resampler) = match sample_rate {
            8_000 => (SampleRate::Rate8kHz, 8_000, None),
            16_000 => (SampleRate::Rate16kHz, 16_000, None),
            32_000 => (SampleRate::Rate32kHz, 32_000, None),
            48_000 => (SampleRate::Rate48kHz, 48_000, None),
            r => (
                SampleRate::Rate16kHz,
                16_000,
                Some(Resampler::new(r, 16_000)),
            ),
        };
        let mode = match params.mode {
            0 => VadMode::Quality,
            1 => VadMode::LowBitrate,
            2 => VadMode::Aggressive,
            _ => VadMode::VeryAggressive,
        };
        Ok(Self {
            vad: Vad::new_with_rate_and_mode(rate, mode),
            frame_len: (vad_rate / 1000 * SAD_FRAME_MS) as usize,
            hangover: params.hangover_frames,
            held: 0,
            resampler,
            pending: Vec::new(),
            converted: Vec::new(),
        })
    }

    /// Samples per decision at the detector's own rate (16 kHz after a conversion).
    pub fn frame_len(&self) -> usize {
        self.frame_len
    }

    /// Feeds mono samples at the input rate; appends the decision of every 10 ms frame
    /// completed. Frame `i` since the last [`Self::reset`] covers `[10 i, 10 (i + 1))` ms.
    pub fn push(&mut self, mono: &[i16], decisions: &mut Vec<bool>) {
        match self.resampler.as_mut() {
            Some(r) => {
                self.converted.clear();
                r.push(mono, &mut self.converted);
                self.pending.extend_from_slice(&self.converted);
            }
            None => self.pending.extend_from_slice(mono),
        }
        let n = self.frame_len;
        let whole = self.pending.len() / n * n;
        let pending = std::mem::take(&mut self.pending);
        for frame in pending[..whole].chunks_exact(n) {
            decisions.push(self.decide(frame));
        }
        self.pending = pending;
        self.pending.drain(..whole);
    }

    /// Forgets buffered audio and the hangover (after a gap in the audio).
    pub fn reset(&mut self) {
        self.pending.clear();
        if let Some(r) = self.resampler.as_mut() {
            r.reset();
        }
        self.held = 0;
    }

    /// Decision for one frame of [`Self::frame_len`] mono samples.
    pub fn decide(&mut self, frame: &[i16]) -> bool {
        debug_assert_eq!(frame.len(), self.frame_len);
        // the length is always one of the detector's frame sizes, so it cannot refuse it
        let raw = self.vad.is_voice_segment(frame).unwrap_or(false);
        if raw {
            self.held = self.hangover;
            true
        } else if self.held > 0 {
            self.held -= 1;
            true
        } else {
            false
        }
    }
}

/// The detector's input from one interleaved frame: one channel, or the mean of all.
pub fn mono_frame(
    interleaved: &[i16],
    channels: usize,
    channel: Option<usize>,
    out: &mut Vec<i16>,
) {
    out.clear();
    match channel {
        Some(c) => out.extend(interleaved.chunks_exact(channels).map(|f| f[c])),
        None => out.extend(
            interleaved
                .chunks_exact(channels)
                .map(|f| (f.iter().map(|&s| s as i32).sum::<i32>() / channels as i32) as i16),
        ),
    }
}
