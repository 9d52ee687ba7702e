//! The audio extractor as a stream: PCM blocks go through one [`AudioAnalyser`] as they
//! arrive and its decisions and directions are handed on at once; the SDK's sound-source
//! reports are handed on when the PCM gives no directions. The format comes from the
//! format channel, received before the first block (else the Kinect's 4 × 16 kHz).

use super::{decode_s16le, wrap, AudioAnalyser, AudioExtractor, PcmFormat, SourceChoice};
use crate::frames::{Sample, SensorStream, Skip};
use crate::recording::msgs::{AudioDataStamped, AudioInfo, SoundSource};
use crate::recording::{Recording, TopicDecoder};
use crate::sensors::{Emitted, SensorError, StreamingExtractor};

const SAD: usize = 0;
const SOURCE: usize = 1;

/// The running audio extractor of one recording.
pub struct AudioStream {
    ex: AudioExtractor,
    path: std::path::PathBuf,
    has_pcm: bool,
    blocks: Option<TopicDecoder<AudioDataStamped>>,
    info: Option<TopicDecoder<AudioInfo>>,
    reports: Option<TopicDecoder<SoundSource>>,
    format: Option<PcmFormat>,
    analyser: Option<AudioAnalyser>,
    first_block: Option<i64>,
    reports_seen: bool,
}

// SAFETY: the only member that is not `Send` is the WebRTC detector inside the analyser, a
// plain C state (libfvad) that this value owns alone and that keeps no thread-local or global
// state; it is used by one thread at a time, whichever thread owns the value.
unsafe impl Send for AudioStream {}

fn scene(time_nanos: i64, values: Vec<f64>) -> Sample {
    Sample {
        time_nanos,
        scene: values,
        people: Vec::new(),
    }
}

impl AudioStream {
    pub fn new(ex: AudioExtractor, recording: &Recording) -> Result<Self, SensorError> {
        let t = recording.topics();
        Ok(Self {
            path: recording.path().to_path_buf(),
            has_pcm: recording.has_topic(&t.audio),
            blocks: TopicDecoder::new(recording, &t.audio, |m: &AudioDataStamped| {
                m.header.stamp_nanos
            })?,
            info: TopicDecoder::new(recording, &t.audio_info, |_: &AudioInfo| 0)?,
            reports: TopicDecoder::new(recording, &t.sound_source, |m: &SoundSource| {
                m.header.stamp_nanos
            })?,
            ex,
            format: None,
            analyser: None,
            first_block: None,
            reports_seen: false,
        })
    }

    fn bad(&self, topic: &str, time_nanos: i64, detail: String) -> SensorError {
        SensorError::BadInput {
            path: self.path.clone(),
            topic: topic.to_string(),
            time_nanos,
            detail,
        }
    }

    fn analyser(
        &mut self,
        topic: &str,
        time_nanos: i64,
    ) -> Result<&mut AudioAnalyser, SensorError> {
        if self.analyser.is_none() {
            let format = self.format.unwrap_or(PcmFormat::KINECT);
            let p = &self.ex.params;
            let geometry = (p.source != SourceChoice::SdkReport).then_some(&p.geometry);
            let a = AudioAnalyser::new(format, geometry, p)
                .map_err(|e| self.bad(topic, time_nanos, e.to_string()))?;
            self.analyser = Some(a);
        }
        Ok(self.analyser.as_mut().expect("set above"))
    }

    fn localised(&self) -> bool {
        self.analyser
            .as_ref()
            .is_some_and(|a| a.localization_disabled().is_none())
    }

    fn hand_on(&mut self, out: &mut Emitted) {
        let localised = self.localised();
        if let Some(a) = self.analyser.as_mut() {
            let (sad, dirs) = a.take();
            for (t, s) in sad {
                out.samples.push((SAD, scene(t, vec![s as u8 as f64])));
            }
            if localised {
                for (t, d) in dirs {
                    out.samples.push((
                        SOURCE,
                        scene(t, vec![d.beam_rad, d.angle_rad, d.confidence]),
                    ));
                }
            }
        }
    }
}

impl StreamingExtractor for AudioStream {
    fn streams(&self) -> Vec<SensorStream> {
        vec![
            SensorStream::new("sad", &["sad_event"], &[]),
            SensorStream::new("sound_source", &["beam", "angle", "source_confidence"], &[]),
        ]
    }

    fn push(
        &mut self,
        topic: &str,
        log_time_nanos: i64,
        payload: &[u8],
        out: &mut Emitted,
    ) -> Result<(), SensorError> {
        if self.blocks.as_ref().is_some_and(|d| d.topic() == topic) {
            let d = self.blocks.as_mut().expect("checked");
            let b = match d.decode(log_time_nanos, payload)? {
                Ok(b) => b,
                Err(skip) => {
                    out.skips.push((SAD, skip.clone()));
                    out.skips.push((SOURCE, skip));
                    return Ok(());
                }
            };
            self.first_block.get_or_insert(b.time_nanos);
            let channels = self.format.unwrap_or(PcmFormat::KINECT).channels;
            let a = self.analyser(topic, b.time_nanos)?;
            match decode_s16le(&b.msg.data, channels) {
                Ok(s) => a.push(b.time_nanos, &s),
                Err(e) => {
                    for s in [SAD, SOURCE] {
                        out.skips.push((
                            s,
                            Skip {
                                time_nanos: b.time_nanos,
                                reason: e.to_string(),
                            },
                        ));
                    }
                }
            }
            self.hand_on(out);
        } else if self.info.as_ref().is_some_and(|d| d.topic() == topic) {
            let d = self.info.as_mut().expect("checked");
            if let Ok(m) = d.decode(log_time_nanos, payload)? {
                if self.format.is_none() {
                    let f = PcmFormat::from_info(&m.msg)
                        .map_err(|e| self.bad(topic, 0, e.to_string()))?;
                    self.format = Some(f);
                }
            }
        } else if self.reports.as_ref().is_some_and(|d| d.topic() == topic) {
            let d = self.reports.as_mut().expect("checked");
            let r = match d.decode(log_time_nanos, payload)? {
                Ok(r) => r,
                Err(skip) => {
                    out.skips.push((SOURCE, skip));
                    return Ok(());
                }
            };
            if self.has_pcm && self.analyser.is_none() {
                self.analyser(topic, r.time_nanos)?;
            }
            self.reports_seen = true;
            if !self.localised() && self.ex.params.source != SourceChoice::Pcm {
                let m = &r.msg;
                out.samples.push((
                    SOURCE,
                    scene(
                        r.time_nanos,
                        vec![
                            m.beam_angle as f64,
                            wrap(m.source_angle as f64),
                            (m.confidence as f64).clamp(0.0, 1.0),
                        ],
                    ),
                ));
            }
        }
        Ok(())
    }

    fn finish(&mut self, out: &mut Emitted) -> Result<(), SensorError> {
        self.hand_on(out);
        let reported = self.reports_seen && self.ex.params.source != SourceChoice::Pcm;
        if let (Some(a), Some(t)) = (self.analyser.as_ref(), self.first_block) {
            if let Some(why) = a.localization_disabled().filter(|_| !reported) {
                out.skips.push((
                    SOURCE,
                    Skip {
                        time_nanos: t,
                        reason: format!("no localisation: {why}"),
                    },
                ));
            }
        }
        Ok(())
    }
}
