//! The streaming analysis shared by the extractor and `engage audio`: timed blocks of
//! interleaved PCM in, 10 ms speech decisions and 125 ms (8 Hz) directions out, on one
//! timeline that follows the blocks' stamps.
//!
//! Within a run of contiguous blocks, sample `k` is at `run_start + k / rate`. A block whose
//! stamp is more than `max_jitter_ms` away from where the run expects it starts a new run
//! (partial frames of the old run are dropped, the hangover is reset); outputs that would
//! go back in time after such a jump are not emitted.

use super::geometry::ArrayGeometry;
use super::pcm::PcmFormat;
use super::sad::{mono_frame, SpeechDetector, SAD_FRAME_MS};
use super::ssl::{Direction, Localizer};
use super::{AudioError, AudioParams};

/// What an analysis produced, in time order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Analysis {
    /// (start of the 10 ms frame, speech) — robot-clock or file-relative nanoseconds.
    pub sad: Vec<(i64, bool)>,
    /// (start of the 125 ms window, direction).
    pub directions: Vec<(i64, Direction)>,
    /// Number of runs of contiguous audio.
    pub runs: usize,
    /// Outputs not emitted because a later block's stamp went back in time.
    pub dropped_outputs: usize,
}

/// A running analysis of one audio channel.
pub struct AudioAnalyser {
    format: PcmFormat,
    sad: SpeechDetector,
    sad_channel: Option<usize>,
    ssl: Option<Localizer>,
    ssl_disabled: Option<String>,
    window_frames: usize,
    max_jitter_nanos: i64,
    run_start: Option<i64>,
    run_frames: u64,
    sad_decisions: Vec<bool>,
    sad_done: u64,
    ssl_buf: Vec<i16>,
    ssl_done: u64,
    mono: Vec<i16>,
    out: Analysis,
    last_sad: Option<i64>,
    last_direction: Option<i64>,
}

impl AudioAnalyser {
    /// `geometry`: the array for localisation; `None`, or a channel count different from
    /// its microphone count, gives speech decisions only ([`Self::localization_disabled`]
    /// says why).
    pub fn new(
        format: PcmFormat,
        geometry: Option<&ArrayGeometry>,
        params: &AudioParams,
    ) -> Result<Self, AudioError> {
        params.check()?;
        if format.channels == 0 {
            return Err(AudioError::Format("0 channels".into()));
        }
        if let Some(c) = params.sad.channel {
            if c >= format.channels {
                return Err(AudioError::Params(format!(
                    "sad.channel = {c} but the audio has {} channel(s)",
                    format.channels
                )));
            }
        }
        let sad = SpeechDetector::new(&params.sad, format.sample_rate)?;
        let (ssl, ssl_disabled) = match geometry {
            None => (None, Some("no microphone geometry given".to_string())),
            Some(g) if g.mics.len() != format.channels => (
                None,
                Some(format!(
                    "the audio has {} channel(s) but the array {:?} has {} microphones; localisation needs one channel per microphone",
                    format.channels,
                    g.name,
                    g.mics.len()
                )),
            ),
            Some(g) => (Some(Localizer::new(g, &params.ssl, format.sample_rate)?), None),
        };
        let window_frames =
            ((params.window_ms * format.sample_rate as f64 / 1000.0).round() as usize).max(1);
        Ok(Self {
            format,
            sad,
            sad_channel: params.sad.channel,
            ssl,
            ssl_disabled,
            window_frames,
            max_jitter_nanos: (params.max_jitter_ms * 1e6) as i64,
            run_start: None,
            run_frames: 0,
            sad_decisions: Vec::new(),
            sad_done: 0,
            ssl_buf: Vec::new(),
            ssl_done: 0,
            mono: Vec::new(),
            out: Analysis::default(),
            last_sad: None,
            last_direction: None,
        })
    }

    /// Why there are no directions, when there are none.
    pub fn localization_disabled(&self) -> Option<&str> {
        self.ssl_disabled.as_deref()
    }

    /// Feeds one block of interleaved samples whose first sample is at `start_nanos`.
    pub fn push(&mut self, start_nanos: i64, samples: &[i16]) {
        let c = self.format.channels;
        debug_assert_eq!(samples.len() % c, 0);
        let expected = self
            .run_start
            .map(|s| s + self.format.nanos(self.run_frames));
        if expected.is_none_or(|e| (start_nanos - e).abs() > self.max_jitter_nanos) {
            self.run_start = Some(start_nanos);
            self.run_frames = 0;
            self.ssl_buf.clear();
            self.sad_done = 0;
            self.ssl_done = 0;
            self.sad.reset();
            self.out.runs += 1;
        }
        let run_start = self.run_start.unwrap_or(start_nanos);
        self.run_frames += (samples.len() / c) as u64;

        mono_frame(samples, c, self.sad_channel, &mut self.mono);
        self.sad_decisions.clear();
        self.sad.push(&self.mono, &mut self.sad_decisions);
        for &speech in &self.sad_decisions {
            let t = run_start + self.sad_done as i64 * SAD_FRAME_MS as i64 * 1_000_000;
            if self.last_sad.is_some_and(|last| t <= last) {
                self.out.dropped_outputs += 1;
            } else {
                self.out.sad.push((t, speech));
                self.last_sad = Some(t);
            }
            self.sad_done += 1;
        }

        if let Some(ssl) = self.ssl.as_mut() {
            self.ssl_buf.extend_from_slice(samples);
            let n = self.window_frames * c;
            let mut used = 0;
            while used + n <= self.ssl_buf.len() {
                let d = ssl.locate(&self.ssl_buf[used..used + n]);
                let t = run_start + self.format.nanos(self.ssl_done * self.window_frames as u64);
                if self.last_direction.is_some_and(|last| t <= last) {
                    self.out.dropped_outputs += 1;
                } else {
                    self.out.directions.push((t, d));
                    self.last_direction = Some(t);
                }
                self.ssl_done += 1;
                used += n;
            }
            self.ssl_buf.drain(..used);
        }
    }

    /// The decisions and directions produced since the last call (for a streaming caller).
    pub fn take(&mut self) -> (Vec<(i64, bool)>, Vec<(i64, Direction)>) {
        (
            std::mem::take(&mut self.out.sad),
            std::mem::take(&mut self.out.directions),
        )
    }

    /// Everything produced so far (a trailing partial frame or window is dropped).
    pub fn finish(self) -> Analysis {
        self.out
    }
}
