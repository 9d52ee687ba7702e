//! How well the audio extractor recovers the simulator's utterances
//! (`DIR/truth/<session>_speech.parquet`) and talkers' directions
//! (`<session>_people.parquet`): speech-activity frame accuracy, and the localisation error
//! for windows with a single talker within ±50° of the Kinect's axis, for engage's SRP-PHAT
//! and, as a reference, for the SDK report the recording carries.

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::recording::msgs::{AudioDataStamped, AudioInfo, SoundSource};
use crate::recording::topics::frame;
use crate::recording::{Recording, RecordingError, Topics};
use crate::sensors::audio::{AudioError, AudioExtractor, AudioParams, PcmFormat, SourceChoice};
use crate::sensors::body::{pose_in_robot, wrap_angle};
use crate::sensors::SensorError;
use crate::table::{Table, TableError};

use super::body::ErrorStats;
use super::sessions;

/// Why an audio evaluation could not run.
#[derive(Debug, thiserror::Error)]
pub enum AudioEvalError {
    #[error(transparent)]
    Table(#[from] TableError),
    #[error(transparent)]
    Recording(#[from] RecordingError),
    #[error(transparent)]
    Sensor(#[from] SensorError),
    #[error("{path}: {source}")]
    Audio { path: PathBuf, source: AudioError },
    #[error("{dir}: no recordings (expected DIR/recordings/<session>.mcap)")]
    NoSessions { dir: PathBuf },
}

/// Speech-activity agreement over 10 ms frames.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct SadEval {
    pub frames: u64,
    /// Fraction of frames where the decision equals the truth.
    pub accuracy: f64,
    /// Of the frames decided speech, the fraction that are (and of the speech frames, the
    /// fraction decided speech).
    pub precision: f64,
    pub recall: f64,
    /// Fraction of frames that are speech in the truth.
    pub speech_fraction: f64,
}

/// Localisation errors over single-talker windows.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct SslEval {
    /// Absolute azimuth error, degrees.
    pub error_deg: ErrorStats,
    /// Median signed error (estimate − truth), degrees: a systematic bias.
    pub bias_deg: f64,
    /// Fraction of windows within 5° and 10°.
    pub within_5deg: f64,
    pub within_10deg: f64,
    /// Mean confidence over those windows, and over windows where nobody speaks.
    pub confidence_single: f64,
    pub confidence_silence: f64,
}

/// The evaluation over a simulated corpus.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AudioEvaluation {
    pub dir: PathBuf,
    pub sessions: Vec<String>,
    pub sad: SadEval,
    /// engage's SRP-PHAT on the PCM.
    pub ssl: SslEval,
    /// The SDK report carried by the recording (`/kinect/sound_source`), when present.
    pub sdk_report: Option<SslEval>,
    /// Blocks skipped by the extractor.
    pub skipped: u64,
}

#[derive(Default)]
struct Acc {
    errors: Vec<f64>,
    signed: Vec<f64>,
    conf_single: Vec<f64>,
    conf_silence: Vec<f64>,
}

impl Acc {
    fn finish(self) -> SslEval {
        let n = self.errors.len().max(1) as f64;
        let mean = |v: &[f64]| {
            if v.is_empty() {
                0.0
            } else {
                v.iter().sum::<f64>() / v.len() as f64
            }
        };
        let mut signed = self.signed;
        signed.sort_by(f64::total_cmp);
        SslEval {
            bias_deg: signed.get(signed.len() / 2).copied().unwrap_or(0.0),
            within_5deg: self.errors.iter().filter(|&&e| e <= 5.0).count() as f64 / n,
            within_10deg: self.errors.iter().filter(|&&e| e <= 10.0).count() as f64 / n,
            confidence_single: mean(&self.conf_single),
            confidence_silence: mean(&self.conf_silence),
            error_deg: ErrorStats::of(self.errors),
        }
    }
}

/// Utterances of one session: (person, start, end), robot clock.
fn utterances(t: &Table) -> Result<Vec<(String, i64, i64)>, TableError> {
    let p = t.texts("person")?;
    let s = t.ints("start_nanos")?;
    let e = t.ints("end_nanos")?;
    Ok((0..t.n_rows())
        .map(|i| (p[i].clone(), s[i], e[i]))
        .collect())
}

/// A person's (x, y) robot-frame track: (time, x, y) sorted by time.
fn track(people: &Table, person: &str) -> Result<Vec<(i64, f64, f64)>, TableError> {
    let p = people.texts("person")?;
    let t = people.ints("time_nanos")?;
    let x = people.numbers("x_m")?;
    let y = people.numbers("y_m")?;
    let mut v: Vec<(i64, f64, f64)> = (0..people.n_rows())
        .filter(|&i| p[i] == person)
        .map(|i| (t[i], x[i], y[i]))
        .collect();
    v.sort_by_key(|r| r.0);
    Ok(v)
}

fn position_at(track: &[(i64, f64, f64)], t: i64) -> Option<(f64, f64)> {
    let i = track.partition_point(|r| r.0 < t);
    let near = [i.checked_sub(1), (i < track.len()).then_some(i)];
    near.iter()
        .flatten()
        .map(|&k| track[k])
        .filter(|r| (r.0 - t).abs() <= 100_000_000)
        .min_by_key(|r| (r.0 - t).abs())
        .map(|r| (r.1, r.2))
}

/// Evaluates the audio extractor on every session of a simulated corpus `dir`.
pub fn evaluate_audio(dir: &Path, params: &AudioParams) -> Result<AudioEvaluation, AudioEvalError> {
    let ids = sessions(dir).map_err(|_| AudioEvalError::NoSessions {
        dir: dir.to_path_buf(),
    })?;
    if ids.is_empty() {
        return Err(AudioEvalError::NoSessions {
            dir: dir.to_path_buf(),
        });
    }
    let mut p = params.clone();
    p.source = SourceChoice::Pcm;
    let ex = AudioExtractor::new(p)?;
    let (mut n, mut correct, mut tp, mut decided, mut speech) = (0u64, 0u64, 0u64, 0u64, 0u64);
    let mut ssl = Acc::default();
    let mut sdk = Acc::default();
    let mut has_sdk = false;
    let mut skipped = 0u64;
    for id in &ids {
        let path = dir.join("recordings").join(format!("{id}.mcap"));
        let rec = Recording::open(&path, &Topics::default())?;
        let t = rec.topics().clone();
        let blocks = rec
            .read::<AudioDataStamped>(&t.audio, |m| m.header.stamp_nanos)?
            .unwrap_or_default();
        let info = rec
            .read::<AudioInfo>(&t.audio_info, |_| 0)?
            .unwrap_or_default();
        let format = match info.first() {
            Some(i) => {
                Some(
                    PcmFormat::from_info(&i.msg).map_err(|source| AudioEvalError::Audio {
                        path: path.clone(),
                        source,
                    })?,
                )
            }
            None => None,
        };
        let reports = rec
            .read::<SoundSource>(&t.sound_source, |m| m.header.stamp_nanos)?
            .unwrap_or_default();
        let (sad, src) =
            ex.streams(&blocks, format, &[])
                .map_err(|source| AudioEvalError::Audio {
                    path: path.clone(),
                    source,
                })?;
        skipped += sad.skipped.len() as u64;
        let utt = utterances(&Table::read(
            &dir.join("truth").join(format!("{id}_speech.parquet")),
        )?)?;
        let speaking = |a: i64, b: i64| {
            utt.iter()
                .filter(|u| u.1 < b && u.2 > a)
                .collect::<Vec<_>>()
        };
        for s in &sad.samples {
            let mid = s.time_nanos + 5_000_000;
            let truth = utt.iter().any(|u| u.1 <= mid && mid < u.2);
            let d = s.scene[0] > 0.5;
            n += 1;
            correct += (d == truth) as u64;
            tp += (d && truth) as u64;
            decided += d as u64;
            speech += truth as u64;
        }
        // talkers' azimuths in the Kinect frame, from their floor positions
        let people = Table::read(&dir.join("truth").join(format!("{id}_people.parquet")))?;
        let kinect = pose_in_robot(&rec.static_transforms()?, frame::KINECT);
        let (kx, ky, kyaw) = (kinect.translation[0], kinect.translation[1], kinect.yaw());
        let mut tracks = std::collections::BTreeMap::new();
        let win = (params.window_ms * 1e6) as i64;
        let mut score = |acc: &mut Acc, t0: i64, angle: f64, conf: f64| -> Result<(), TableError> {
            let who = speaking(t0 - win / 2, t0 + win + win / 2);
            if who.is_empty() {
                acc.conf_silence.push(conf);
                return Ok(());
            }
            let full = who.len() == 1 && who[0].1 <= t0 && who[0].2 >= t0 + win;
            if !full {
                return Ok(());
            }
            let person = who[0].0.clone();
            if !tracks.contains_key(&person) {
                tracks.insert(person.clone(), track(&people, &person)?);
            }
            let Some((x, y)) = position_at(&tracks[&person], t0 + win / 2) else {
                return Ok(());
            };
            let mut az = wrap_angle((y - ky).atan2(x - kx) - kyaw);
            // a linear array reports the mirror image of a source behind it
            if az.abs() > std::f64::consts::FRAC_PI_2 {
                az = wrap_angle(std::f64::consts::PI - az);
            }
            if az.abs() > 50f64.to_radians() {
                return Ok(());
            }
            acc.errors.push(wrap_angle(angle - az).abs().to_degrees());
            acc.signed.push(wrap_angle(angle - az).to_degrees());
            acc.conf_single.push(conf);
            Ok(())
        };
        for s in &src.samples {
            score(&mut ssl, s.time_nanos, s.scene[1], s.scene[2])?;
        }
        if !reports.is_empty() {
            has_sdk = true;
            for r in &reports {
                score(
                    &mut sdk,
                    r.time_nanos,
                    r.msg.source_angle as f64,
                    r.msg.confidence as f64,
                )?;
            }
        }
    }
    let f = |a: u64, b: u64| if b == 0 { 0.0 } else { a as f64 / b as f64 };
    Ok(AudioEvaluation {
        dir: dir.to_path_buf(),
        sessions: ids,
        sad: SadEval {
            frames: n,
            accuracy: f(correct, n),
            precision: f(tp, decided),
            recall: f(tp, speech),
            speech_fraction: f(speech, n),
        },
        ssl: ssl.finish(),
        sdk_report: has_sdk.then(|| sdk.finish()),
        skipped,
    })
}
