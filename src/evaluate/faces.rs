//! How well the face detector finds the simulator's faces (`DIR/truth/<session>_faces.parquet`:
//! `time_nanos`, `person`, `cx_px`, `cy_px` from the image centre, `size_px`, `frontal`).
//!
//! A detection matches a true face when its centre is within half the true side of the true
//! centre and its side is within a factor 2 of the true side (one detection per face, nearest
//! first). Recall counts the faces the detector is meant to find: frontal, at least the
//! minimum size, and wholly inside the frame. A false positive is a detection that matches no
//! true face at all (a detection of a turned or cut face is neither a hit nor a false alarm).
//! Detections are the extractor's: OpenCV's boxes less those the range check drops (set
//! `range_check = false` in the parameters to score the bare cascade).

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use serde::Serialize;

use crate::recording::msgs::{CompressedImage, Image};
use crate::recording::{Recording, RecordingError, Topics};
use crate::sensors::face::extractor::range_evidence;
use crate::sensors::face::range::RangeIndex;
use crate::sensors::face::{
    decode_compressed, decode_image, Detection, FaceError, FaceExtractor, FaceParams, GrayImage,
};
use crate::table::{Table, TableError};

/// Why a face evaluation could not run.
#[derive(Debug, thiserror::Error)]
pub enum FaceEvalError {
    #[error(transparent)]
    Table(#[from] TableError),
    #[error(transparent)]
    Recording(#[from] RecordingError),
    #[error(transparent)]
    Face(#[from] FaceError),
    #[error("{dir}: no recordings (expected DIR/recordings/<session>.mcap)")]
    NoSessions { dir: PathBuf },
    #[error("{path}: missing truth file (was the corpus simulated with RGB on?)")]
    MissingTruth { path: PathBuf },
}

/// Counts and rates over a set of frames.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct FaceScores {
    pub frames: u64,
    /// Frontal, large enough, wholly in the frame.
    pub eligible_faces: u64,
    pub found: u64,
    pub recall: f64,
    pub detections: u64,
    pub false_positives: u64,
    pub false_positives_per_100_frames: f64,
    /// Median distance of matched centres (px) and median |side - true side| / true side.
    pub median_centre_error_px: f64,
    pub median_size_error: f64,
    /// Frames that could not be decoded (counted skips).
    pub skipped_frames: u64,
    /// Boxes the range check dropped (not among `detections`).
    pub range_dropped: u64,
}

/// The evaluation of a corpus: overall and per session.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FaceEvaluation {
    pub dir: PathBuf,
    pub params: FaceParams,
    pub overall: FaceScores,
    pub sessions: Vec<(String, FaceScores)>,
}

/// A true face of one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrueFace {
    pub cx_px: f64,
    pub cy_px: f64,
    pub size_px: f64,
    pub frontal: bool,
}

#[derive(Default)]
struct Tally {
    s: FaceScores,
    centre: Vec<f64>,
    size: Vec<f64>,
}

impl Tally {
    /// Scores one frame of `w` x `h` pixels.
    fn frame(&mut self, truth: &[TrueFace], found: &[Detection], w: f64, h: f64, min_size: f64) {
        self.s.frames += 1;
        self.s.detections += found.len() as u64;
        let det: Vec<(f64, f64, f64)> = found
            .iter()
            .map(|d| {
                let r = d.rect;
                (
                    r.x as f64 + r.width as f64 / 2.0 - w / 2.0,
                    h / 2.0 - (r.y as f64 + r.height as f64 / 2.0),
                    r.width as f64,
                )
            })
            .collect();
        // Candidate pairs by centre distance, matched greedily nearest first.
        let mut pairs = Vec::new();
        for (ti, t) in truth.iter().enumerate() {
            for (di, d) in det.iter().enumerate() {
                let dist = (d.0 - t.cx_px).hypot(d.1 - t.cy_px);
                let ratio = d.2 / t.size_px;
                if dist <= t.size_px / 2.0 && (0.5..=2.0).contains(&ratio) {
                    pairs.push((dist, ti, di));
                }
            }
        }
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        let (mut t_used, mut d_used) = (vec![false; truth.len()], vec![false; det.len()]);
        for (dist, ti, di) in pairs {
            if t_used[ti] || d_used[di] {
                continue;
            }
            t_used[ti] = true;
            d_used[di] = true;
            let t = truth[ti];
            if eligible(&t, w, h, min_size) {
                self.s.found += 1;
                self.centre.push(dist);
                self.size.push((det[di].2 - t.size_px).abs() / t.size_px);
            }
        }
        self.s.eligible_faces +=
            truth.iter().filter(|t| eligible(t, w, h, min_size)).count() as u64;
        self.s.false_positives += d_used.iter().filter(|u| !**u).count() as u64;
    }

    fn finish(mut self) -> FaceScores {
        let s = &mut self.s;
        s.recall = if s.eligible_faces > 0 {
            s.found as f64 / s.eligible_faces as f64
        } else {
            f64::NAN
        };
        s.false_positives_per_100_frames = if s.frames > 0 {
            100.0 * s.false_positives as f64 / s.frames as f64
        } else {
            f64::NAN
        };
        s.median_centre_error_px = median(&mut self.centre);
        s.median_size_error = median(&mut self.size);
        self.s
    }
}

fn eligible(t: &TrueFace, w: f64, h: f64, min_size: f64) -> bool {
    t.frontal
        && t.size_px >= min_size
        && t.cx_px.abs() + t.size_px / 2.0 <= w / 2.0
        && t.cy_px.abs() + t.size_px / 2.0 <= h / 2.0
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// Scores detections against truth, frame by frame: `frames` holds each frame's time, image
/// size and detections; truth faces are attached to the frame within 5 ms of their time.
pub fn score(
    frames: &[(i64, usize, usize, Vec<Detection>)],
    truth: &[(i64, TrueFace)],
    min_size: f64,
) -> FaceScores {
    let mut tally = Tally::default();
    for (t, w, h, found) in frames {
        let faces: Vec<TrueFace> = truth
            .iter()
            .filter(|(tt, _)| (tt - t).abs() <= 5_000_000)
            .map(|(_, f)| *f)
            .collect();
        tally.frame(&faces, found, *w as f64, *h as f64, min_size);
    }
    tally.finish()
}

/// Evaluates the detector on every session of a simulated corpus `dir`.
pub fn evaluate_faces(dir: &Path, params: &FaceParams) -> Result<FaceEvaluation, FaceEvalError> {
    let ids = super::sessions(dir).map_err(|_| FaceEvalError::NoSessions {
        dir: dir.to_path_buf(),
    })?;
    if ids.is_empty() {
        return Err(FaceEvalError::NoSessions {
            dir: dir.to_path_buf(),
        });
    }
    let ex = FaceExtractor::new(params.clone())?;
    let (mut all_frames, mut all_truth) = (Vec::new(), Vec::new());
    let mut sessions = Vec::new();
    let (mut skipped_all, mut dropped_all) = (0, 0);
    // Sessions are offset in time so that their frames never mix in the overall score.
    let mut offset = 0i64;
    for id in &ids {
        let tpath = dir.join("truth").join(format!("{id}_faces.parquet"));
        if !tpath.exists() {
            return Err(FaceEvalError::MissingTruth { path: tpath });
        }
        let t = Table::read(&tpath)?;
        let (tt, cx, cy, sz, fr) = (
            t.numbers("time_nanos")?,
            t.numbers("cx_px")?,
            t.numbers("cy_px")?,
            t.numbers("size_px")?,
            t.numbers("frontal")?,
        );
        let truth: Vec<(i64, TrueFace)> = (0..t.n_rows())
            .map(|i| {
                (
                    tt[i] as i64,
                    TrueFace {
                        cx_px: cx[i],
                        cy_px: cy[i],
                        size_px: sz[i],
                        frontal: fr[i] != 0.0,
                    },
                )
            })
            .collect();
        let rec = Recording::open(
            &dir.join("recordings").join(format!("{id}.mcap")),
            &Topics::default(),
        )?;
        let topics = rec.topics().clone();
        let (camera, ranges) = if params.range_check {
            range_evidence(&rec, None, &params.camera_frame)?
        } else {
            (Default::default(), RangeIndex::default())
        };
        let decoded: Vec<(i64, Result<GrayImage, FaceError>)> =
            if let Some(f) = rec.read::<Image>(&topics.rgb, |m| m.header.stamp_nanos)? {
                f.par_iter()
                    .step_by(params.frame_stride as usize)
                    .map(|s| (s.time_nanos, decode_image(&s.msg)))
                    .collect()
            } else if let Some(f) =
                rec.read::<CompressedImage>(&topics.rgb_compressed, |m| m.header.stamp_nanos)?
            {
                f.par_iter()
                    .step_by(params.frame_stride as usize)
                    .map(|s| (s.time_nanos, decode_compressed(&s.msg)))
                    .collect()
            } else {
                Vec::new()
            };
        let skipped = decoded.iter().filter(|(_, r)| r.is_err()).count() as u64;
        let checked: Vec<((i64, usize, usize, Vec<Detection>), usize)> = decoded
            .into_par_iter()
            .filter_map(|(t, r)| {
                r.ok().map(|img| {
                    let (found, dropped) = ex.faces(&img, camera, ranges.at(t));
                    ((t, img.width, img.height, found), dropped)
                })
            })
            .collect();
        let dropped = checked.iter().map(|c| c.1 as u64).sum::<u64>();
        let frames: Vec<_> = checked.into_iter().map(|c| c.0).collect();
        let mut s = score(&frames, &truth, params.min_size_px as f64);
        s.skipped_frames = skipped;
        s.range_dropped = dropped;
        skipped_all += skipped;
        dropped_all += dropped;
        sessions.push((id.clone(), s));
        let span = frames
            .iter()
            .map(|f| f.0)
            .chain(truth.iter().map(|t| t.0))
            .max()
            .unwrap_or(0)
            + 1_000_000_000;
        all_frames.extend(frames.into_iter().map(|(t, w, h, d)| (t + offset, w, h, d)));
        all_truth.extend(truth.into_iter().map(|(t, f)| (t + offset, f)));
        offset += span.max(0);
    }
    let mut overall = score(&all_frames, &all_truth, params.min_size_px as f64);
    overall.skipped_frames = skipped_all;
    overall.range_dropped = dropped_all;
    Ok(FaceEvaluation {
        dir: dir.to_path_buf(),
        params: params.clone(),
        overall,
        sessions,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::face::Rect;

    fn det(x: i32, y: i32, s: i32) -> Detection {
        Detection {
            rect: Rect {
                x,
                y,
                width: s,
                height: s,
            },
            neighbors: 5,
        }
    }

    #[test]
    fn hits_misses_and_false_alarms_by_hand() {
        // 640x480 frame. Truth: a frontal 60 px face centred at image (200, 100) -> from the
        // centre (-120, 140); a turned face; a frontal face too small (20 px).
        let truth = vec![
            (
                0,
                TrueFace {
                    cx_px: -120.0,
                    cy_px: 140.0,
                    size_px: 60.0,
                    frontal: true,
                },
            ),
            (
                0,
                TrueFace {
                    cx_px: 200.0,
                    cy_px: 0.0,
                    size_px: 80.0,
                    frontal: false,
                },
            ),
            (
                0,
                TrueFace {
                    cx_px: 0.0,
                    cy_px: -100.0,
                    size_px: 20.0,
                    frontal: true,
                },
            ),
            (
                40_000_000,
                TrueFace {
                    cx_px: -120.0,
                    cy_px: 140.0,
                    size_px: 60.0,
                    frontal: true,
                },
            ),
        ];
        // Frame 0: a hit 5 px right of the face (box 172..232 -> centre 202), a detection of
        // the turned face (no credit, no blame), one false alarm. Frame 1: a miss.
        let frames = vec![
            (
                0,
                640,
                480,
                vec![det(175, 70, 60), det(480, 200, 80), det(10, 400, 40)],
            ),
            (40_000_000, 640, 480, vec![]),
        ];
        let s = score(&frames, &truth, 30.0);
        assert_eq!(
            (
                s.frames,
                s.eligible_faces,
                s.found,
                s.detections,
                s.false_positives
            ),
            (2, 2, 1, 3, 1)
        );
        assert_eq!(s.recall, 0.5);
        assert_eq!(s.false_positives_per_100_frames, 50.0);
        assert_eq!(s.median_centre_error_px, 5.0);
        assert_eq!(s.median_size_error, 0.0);
        // A centre 40 px off (more than half the 60 px side) is no hit.
        let s = score(&[(0, 640, 480, vec![det(130, 70, 60)])], &truth[..1], 30.0);
        assert_eq!((s.found, s.false_positives), (0, 1));
    }
}
