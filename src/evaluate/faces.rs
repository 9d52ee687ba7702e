//! How well the face detector finds the simulator's faces (`DIR/truth/<session>_faces.parquet`:
//! `time_nanos`, `person`, `cx_px`, `cy_px` from the image centre, `size_px`, `frontal`).
//!
//! A detection matches a true face when its centre is within half the true side of the true
//! centre and its side is within a factor 2 of the true side (one detection per face, nearest
//! first). Recall counts the faces the detector is meant to find: frontal, at least the
//! minimum size, and wholly inside the frame. A false positive is a detection that matches no
//! true face at all (a detection of a turned or cut face is neither a hit nor a false alarm).
//! Detections are the extractor's, on the images it searches (the newest at each 80 ms frame
//! tick): OpenCV's boxes less those the range check drops (set `range_check = false` in the
//! parameters to score the bare cascade). With `search = "guided"` the same images are also
//! searched whole, and [`Agreement`] says how much of the full-frame result the guided search
//! finds.

use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::recording::msgs::{CompressedImage, Image};
use crate::recording::{Recording, RecordingError, Topics};
use crate::sensors::face::extractor::range_evidence;
use crate::sensors::face::guided::{search_images, FrameFaces, SearchMode};
use crate::sensors::face::range::RangeIndex;
use crate::sensors::face::{
    decode_compressed, decode_image, Detection, FaceError, FaceExtractor, FaceParams,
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
    /// For the guided search: what it finds of what the full-frame search finds on the
    /// same images.
    pub against_full: Option<Agreement>,
}

/// The guided search against the full-frame search on the same images (after the range
/// check, when on).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Agreement {
    pub frames: u64,
    /// Frames the guided search scanned whole.
    pub full_scans: u64,
    /// Boxes of the full-frame search, and those the guided search found with the same
    /// coordinates.
    pub full_boxes: u64,
    pub same_boxes: u64,
    pub box_share: f64,
    /// Boxes of the guided search that the full-frame search did not return.
    pub other_boxes: u64,
    /// Eligible true faces the full-frame search found, and those of them the guided
    /// search found too.
    pub full_faces: u64,
    pub faces_found_by_both: u64,
    pub face_share: f64,
}

impl Agreement {
    fn add(&mut self, guided: &[FrameFaces], full: &[FrameFaces], truth: &[(i64, TrueFace)], min_size: f64) {
        for (gf, ff) in guided.iter().zip(full) {
            let (Ok(g), Ok(f)) = (&gf.result, &ff.result) else {
                continue;
            };
            self.frames += 1;
            self.full_scans += u64::from(g.full);
            let gr: Vec<_> = g.faces.iter().map(|d| d.rect).collect();
            let fr: Vec<_> = f.faces.iter().map(|d| d.rect).collect();
            self.full_boxes += fr.len() as u64;
            self.same_boxes += fr.iter().filter(|r| gr.contains(r)).count() as u64;
            self.other_boxes += gr.iter().filter(|r| !fr.contains(r)).count() as u64;
            let t = gf.time_nanos;
            let faces: Vec<TrueFace> = truth
                .iter()
                .filter(|(tt, _)| (tt - t).abs() <= 5_000_000)
                .map(|(_, x)| *x)
                .collect();
            let (w, h) = (f.width as f64, f.height as f64);
            let hits_full = hits(&faces, &f.faces, w, h, min_size);
            let hits_guided = hits(&faces, &g.faces, w, h, min_size);
            self.full_faces += hits_full.len() as u64;
            self.faces_found_by_both +=
                hits_full.iter().filter(|i| hits_guided.contains(i)).count() as u64;
        }
    }

    fn finish(mut self) -> Self {
        let share = |a: u64, b: u64| if b > 0 { a as f64 / b as f64 } else { f64::NAN };
        self.box_share = share(self.same_boxes, self.full_boxes);
        self.face_share = share(self.faces_found_by_both, self.full_faces);
        self
    }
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
        let matched = matches(truth, found, w, h);
        for &(dist, ti, di) in &matched {
            let t = truth[ti];
            if eligible(&t, w, h, min_size) {
                self.s.found += 1;
                self.centre.push(dist);
                self.size
                    .push((found[di].rect.width as f64 - t.size_px).abs() / t.size_px);
            }
        }
        self.s.eligible_faces +=
            truth.iter().filter(|t| eligible(t, w, h, min_size)).count() as u64;
        self.s.false_positives += (found.len() - matched.len()) as u64;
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

/// Detections matched to true faces, one to one, nearest centres first: (centre distance,
/// true face index, detection index) for a centre within half the true side and a side
/// within a factor 2.
fn matches(truth: &[TrueFace], found: &[Detection], w: f64, h: f64) -> Vec<(f64, usize, usize)> {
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
    pairs
        .into_iter()
        .filter(|&(_, ti, di)| {
            let free = !t_used[ti] && !d_used[di];
            if free {
                t_used[ti] = true;
                d_used[di] = true;
            }
            free
        })
        .collect()
}

/// Indices of the eligible true faces that `found` hits.
fn hits(truth: &[TrueFace], found: &[Detection], w: f64, h: f64, min_size: f64) -> Vec<usize> {
    matches(truth, found, w, h)
        .into_iter()
        .map(|(_, ti, _)| ti)
        .filter(|&ti| eligible(&truth[ti], w, h, min_size))
        .collect()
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
    // guided search is also compared with the full-frame search on the same images
    let full_ex = (params.search == SearchMode::Guided)
        .then(|| {
            FaceExtractor::new(FaceParams {
                search: SearchMode::Full,
                ..params.clone()
            })
        })
        .transpose()?;
    let mut agreement = Agreement::default();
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
        let (camera, ranges) = if params.range_check || params.search == SearchMode::Guided {
            range_evidence(&rec, None, &params.camera_frame)?
        } else {
            (Default::default(), RangeIndex::default())
        };
        let origin = rec.session.start_nanos;
        let period = crate::frames::DEFAULT_FRAME_PERIOD_NANOS;
        let search = |ex: &FaceExtractor| -> Result<Vec<FrameFaces>, FaceEvalError> {
            Ok(
                if let Some(f) = rec.read::<Image>(&topics.rgb, |m| m.header.stamp_nanos)? {
                    search_images(ex, &f, decode_image, camera, &ranges, origin, period)
                } else if let Some(f) = rec
                    .read::<CompressedImage>(&topics.rgb_compressed, |m| m.header.stamp_nanos)?
                {
                    search_images(ex, &f, decode_compressed, camera, &ranges, origin, period)
                } else {
                    Vec::new()
                },
            )
        };
        let searched = search(&ex)?;
        if let Some(full_ex) = &full_ex {
            let full = search(full_ex)?;
            agreement.add(&searched, &full, &truth, params.min_size_px as f64);
        }
        let skipped = searched.iter().filter(|f| f.result.is_err()).count() as u64;
        let checked: Vec<((i64, usize, usize, Vec<Detection>), usize)> = searched
            .into_iter()
            .filter_map(|f| {
                f.result
                    .ok()
                    .map(|r| ((f.time_nanos, r.width, r.height, r.faces), r.dropped))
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
        against_full: full_ex.map(|_| agreement.finish()),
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
