//! How well the laser tracker follows people annotated by hand in a real recording
//! (`engage evaluate laser --recording REC --truth CSV`).
//!
//! The truth is a CSV file with a header row and at least the columns
//! - `scan_stamp_s`: header stamp of the scan the position belongs to (seconds, the
//!   recording's clock; the scan whose stamp is nearest, within half a scan period, takes it),
//! - `person_id`: the annotated person (any integer, stable over the recording),
//! - `x`, `y`: the person's centre in metres, in the laser frame (x forward, y left) by default,
//!   in the robot frame (`base_link`) with `--truth-frame robot`, or in the odometry frame
//!   with `--truth-frame odom` (annotations made in the world; the tracks are moved there by
//!   the robot's odometry pose at each scan).
//!
//! Other columns (`scan_idx`, `bag_time_ns`, ...) are ignored; this is the layout of the
//! `leg_tracker` benchmark's ground truth. Every scan the tracker reports is one CLEAR-MOT
//! frame (Bernardin and Stiefelhagen 2008, as the benchmark's own script counts it): a
//! correspondence of the previous frame is kept while within the gate, the others are made by
//! the Hungarian algorithm on distance; every track not matched is a false positive (the
//! annotation covers everyone the benchmark counts); an identity switch is a person matched
//! to another track than before, or a track matched to another person than before. Recall
//! within `recall_m` is the share of truth rows that a one-to-one nearest assignment puts
//! within `recall_m` of a track; the median error is over those pairs.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::laser::{match_rest, LaserEvalError};
use super::laser_breakdown::{
    recall_by_motion, recall_by_range, truth_speeds, MotionPart, RangeBand,
};
use crate::recording::msgs::Odometry;
use crate::recording::{Recording, Topics};
use crate::sensors::laser::pose::{odometry_from_tf, Affine2, OdomTrack};
use crate::sensors::laser::{laser_mount, track_scans, LaserParams};

/// The frame of the truth's positions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TruthFrame {
    /// The laser's own frame (the scans' frame id).
    Laser,
    /// The robot frame the tracker reports in (`base_link`).
    Robot,
    /// The odometry frame (`odom`): the robot frame moved by the odometry pose of each scan.
    Odom,
}

/// One annotated position.
#[derive(Debug, Clone, PartialEq)]
pub struct TruthPoint {
    pub time_nanos: i64,
    pub person: i64,
    pub pos: [f64; 2],
}

/// CLEAR-MOT and recall of one recording.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct RealScores {
    /// Scans the tracker reported (CLEAR-MOT frames).
    pub scans: u64,
    /// Truth rows.
    pub objects: u64,
    pub matched: u64,
    pub misses: u64,
    pub false_positives: u64,
    pub id_switches: u64,
    pub mota: f64,
    /// Mean distance of the CLEAR-MOT matches (m).
    pub motp_m: f64,
    /// Share of truth rows with a track within the recall distance.
    pub recall: f64,
    /// Median distance of those (m).
    pub median_error_m: f64,
    /// Mean number of tracks per scan.
    pub tracks_per_scan: f64,
    /// Reported scans with no truth row: every track there is a false positive. A truth
    /// file that annotates only some people, or leaves stretches unannotated, puts the
    /// tracks of real people there.
    pub unannotated_scans: u64,
    /// The false positives of those scans (part of `false_positives`).
    pub unannotated_false_positives: u64,
    /// MOTA with the false positives of the unannotated scans left out: a second reading
    /// for a partial annotation, not the benchmark's figure (`mota`).
    pub mota_annotated_scans: f64,
    /// Truth rows whose scan the tracker skipped or that fall between scans (counted as misses).
    pub truth_without_scan: u64,
    pub skipped_scans: u64,
    /// Recall within the recall distance by the truth's distance from the laser (from the
    /// robot with `--truth-frame robot` or `odom`), over the truth rows placed on a scan:
    /// where the tracker loses people.
    pub recall_by_range: Vec<RangeBand>,
    /// Recall of the annotated people standing (slower than
    /// [`super::laser_breakdown::STANDING_MAX_MPS`]) and of those walking, their speed taken
    /// from their annotations 0.5 s before and after, in the odometry frame when the
    /// recording has odometry (else relative to the robot). Rows without annotations on both
    /// sides are in neither.
    pub recall_standing: MotionPart,
    pub recall_walking: MotionPart,
}

/// The whole evaluation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RealEvaluation {
    pub recording: PathBuf,
    pub truth: PathBuf,
    pub truth_frame: TruthFrame,
    pub gate_m: f64,
    pub recall_m: f64,
    /// The recording has odometry (an odometry topic, or `odom → base_link` on `/tf`).
    pub has_odometry: bool,
    pub params: LaserParams,
    pub scores: RealScores,
}

fn bad(path: &Path, line: usize, detail: impl Into<String>) -> LaserEvalError {
    LaserEvalError::Truth {
        path: path.to_path_buf(),
        line,
        detail: detail.into(),
    }
}

/// Reads a truth CSV (see the module doc), sorted by time.
pub fn read_truth_csv(path: &Path) -> Result<Vec<TruthPoint>, LaserEvalError> {
    let mut r = csv::Reader::from_path(path).map_err(|e| bad(path, 1, e.to_string()))?;
    let headers = r
        .headers()
        .map_err(|e| bad(path, 1, e.to_string()))?
        .clone();
    let col = |name: &str| {
        headers
            .iter()
            .position(|h| h.trim() == name)
            .ok_or_else(|| bad(path, 1, format!("no column {name}")))
    };
    let (it, ip, ix, iy) = (
        col("scan_stamp_s")?,
        col("person_id")?,
        col("x")?,
        col("y")?,
    );
    let mut out = Vec::new();
    for (k, rec) in r.records().enumerate() {
        let line = k + 2;
        let rec = rec.map_err(|e| bad(path, line, e.to_string()))?;
        let num = |i: usize| -> Result<f64, LaserEvalError> {
            let s = rec.get(i).unwrap_or("").trim();
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    bad(
                        path,
                        line,
                        format!("`{s}` in column {} is not a number", &headers[i]),
                    )
                })
        };
        let t = num(it)?;
        out.push(TruthPoint {
            time_nanos: (t * 1e9).round() as i64,
            person: num(ip)? as i64,
            pos: [num(ix)?, num(iy)?],
        });
    }
    out.sort_by_key(|p| (p.time_nanos, p.person));
    Ok(out)
}

/// One frame: tracks (id, position) and truth (person, position).
pub type Frame = (Vec<(i64, [f64; 2])>, Vec<(i64, [f64; 2])>);

pub(super) fn d(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Hungarian matching of `truth` to `tracks` within `gate`, given pairs already made.
fn match_frame(
    tracks: &[(i64, [f64; 2])],
    truth: &[(i64, [f64; 2])],
    gate: f64,
    m: &mut [Option<usize>],
    taken: &mut [bool],
) {
    let dist = |g: usize, k: usize| d(truth[g].1, tracks[k].1);
    match_rest(truth.len(), tracks.len(), dist, gate, m, taken);
}

/// Scores frames in time order; `unplaced` truth rows had no frame (misses).
/// The recall by range is over the truth's distance from the origin of its frame.
pub fn score_frames(frames: &[Frame], unplaced: u64, gate: f64, recall_m: f64) -> RealScores {
    let (mut s, found) = score_frames_found(frames, unplaced, gate, recall_m);
    let ranges: Vec<Vec<f64>> = frames
        .iter()
        .map(|(_, truth)| truth.iter().map(|t| t.1[0].hypot(t.1[1])).collect())
        .collect();
    s.recall_by_range = recall_by_range(&ranges, &found);
    s
}

/// [`score_frames`], and for each truth row of each frame whether a track was within
/// `recall_m` of it.
fn score_frames_found(
    frames: &[Frame],
    unplaced: u64,
    gate: f64,
    recall_m: f64,
) -> (RealScores, Vec<Vec<bool>>) {
    let mut found_rows = Vec::with_capacity(frames.len());
    let mut s = RealScores {
        scans: frames.len() as u64,
        objects: unplaced,
        misses: unplaced,
        truth_without_scan: unplaced,
        ..Default::default()
    };
    // person → track and track → person of the last match of each.
    let mut by_person: HashMap<i64, i64> = HashMap::new();
    let mut by_track: HashMap<i64, i64> = HashMap::new();
    let (mut motp, mut near, mut errors) = (0.0, 0u64, Vec::new());
    let mut n_tracks = 0u64;
    for (tracks, truth) in frames {
        n_tracks += tracks.len() as u64;
        s.objects += truth.len() as u64;
        let mut m = vec![None; truth.len()];
        let mut taken = vec![false; tracks.len()];
        for (g, (person, pos)) in truth.iter().enumerate() {
            if let Some(&id) = by_person.get(person) {
                if let Some(k) = tracks.iter().position(|t| t.0 == id) {
                    if !taken[k] && by_track.get(&id) == Some(person) && d(*pos, tracks[k].1) < gate
                    {
                        m[g] = Some(k);
                        taken[k] = true;
                    }
                }
            }
        }
        match_frame(tracks, truth, gate, &mut m, &mut taken);
        for (g, (person, pos)) in truth.iter().enumerate() {
            let Some(k) = m[g] else {
                s.misses += 1;
                continue;
            };
            let id = tracks[k].0;
            s.matched += 1;
            motp += d(*pos, tracks[k].1);
            let switched = by_track.get(&id).is_some_and(|p| p != person)
                || by_person.get(person).is_some_and(|&t| t != id);
            if switched {
                s.id_switches += 1;
            }
            if let Some(old) = by_person.insert(*person, id) {
                by_track.remove(&old);
            }
            if let Some(old) = by_track.insert(id, *person) {
                if old != *person {
                    by_person.remove(&old);
                }
            }
        }
        let fp = taken.iter().filter(|t| !**t).count() as u64;
        s.false_positives += fp;
        if truth.is_empty() {
            s.unannotated_scans += 1;
            s.unannotated_false_positives += fp;
        }
        let mut m2 = vec![None; truth.len()];
        let mut taken2 = vec![false; tracks.len()];
        match_frame(tracks, truth, recall_m, &mut m2, &mut taken2);
        found_rows.push(m2.iter().map(Option::is_some).collect());
        for (g, k) in m2.iter().enumerate() {
            if let Some(k) = k {
                near += 1;
                errors.push(d(truth[g].1, tracks[*k].1));
            }
        }
    }
    let div = |a: f64, b: u64| if b > 0 { a / b as f64 } else { f64::NAN };
    s.mota = 1.0
        - div(
            (s.misses + s.false_positives + s.id_switches) as f64,
            s.objects,
        );
    s.mota_annotated_scans = 1.0
        - div(
            (s.misses + s.false_positives - s.unannotated_false_positives + s.id_switches) as f64,
            s.objects,
        );
    s.motp_m = div(motp, s.matched);
    s.recall = div(near as f64, s.objects);
    errors.sort_by(f64::total_cmp);
    s.median_error_m = if errors.is_empty() {
        f64::NAN
    } else {
        errors[errors.len() / 2]
    };
    s.tracks_per_scan = div(n_tracks as f64, s.scans);
    (s, found_rows)
}

/// Tracks the laser of `rec_path` and scores it against `truth`.
pub fn evaluate_recording(
    rec_path: &Path,
    topics: &Topics,
    truth_path: &Path,
    frame: TruthFrame,
    params: &LaserParams,
    gate_m: f64,
    recall_m: f64,
) -> Result<RealEvaluation, LaserEvalError> {
    let truth = read_truth_csv(truth_path)?;
    let rec = Recording::open(rec_path, topics)?;
    let topics = rec.topics().clone();
    let scans = rec.laser_scans()?;
    let transforms = rec.transforms()?;
    let odom = match rec.read::<Odometry>(&topics.odom, |m| m.header.stamp_nanos)? {
        Some(odom) => odom,
        None => odometry_from_tf(&transforms),
    };
    let frame_id = scans.first().map_or("", |s| s.msg.header.frame_id.as_str());
    let mount = laser_mount(&transforms, frame_id);
    if frame == TruthFrame::Odom && odom.is_empty() {
        return Err(LaserEvalError::NoOdometry {
            path: rec_path.to_path_buf(),
        });
    }
    let stream = track_scans(&scans, mount.as_ref(), &odom, params)?;
    // Robot frame → truth frame, at a scan time.
    let odom_track = OdomTrack::new(&odom);
    let to_truth = |time_nanos: i64| match (frame, &mount) {
        (TruthFrame::Laser, Some(m)) => Affine2::from_transform(m)
            .inverse()
            .unwrap_or(Affine2::IDENTITY),
        (TruthFrame::Odom, _) => odom_track.at(time_nanos),
        _ => Affine2::IDENTITY,
    };
    let cols = &stream.person_columns;
    let ix = cols
        .iter()
        .position(|c| c == "cible_x")
        .expect("laser column");
    let iy = cols
        .iter()
        .position(|c| c == "cible_y")
        .expect("laser column");
    let times: Vec<i64> = stream.samples.iter().map(|s| s.time_nanos).collect();
    let mut periods: Vec<i64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    periods.sort_unstable();
    let half = periods
        .get(periods.len() / 2)
        .copied()
        .unwrap_or(100_000_000)
        / 2;
    let mut frames: Vec<Frame> = stream
        .samples
        .iter()
        .map(|s| {
            let to_truth = to_truth(s.time_nanos);
            let tracks = s
                .people
                .iter()
                .map(|p| (p.id, to_truth.apply([p.values[ix], p.values[iy]])))
                .collect();
            (tracks, Vec::new())
        })
        .collect();
    // Each truth row in the odometry frame, for its speed.
    let truth_to_odom = |tp: &TruthPoint| match (frame, &mount) {
        (TruthFrame::Odom, _) => tp.pos,
        (TruthFrame::Laser, Some(m)) => odom_track
            .at(tp.time_nanos)
            .compose(&Affine2::from_transform(m))
            .apply(tp.pos),
        _ => odom_track.at(tp.time_nanos).apply(tp.pos),
    };
    let in_odom: Vec<(i64, i64, [f64; 2])> = truth
        .iter()
        .map(|tp| (tp.time_nanos, tp.person, truth_to_odom(tp)))
        .collect();
    let speeds = truth_speeds(&in_odom, 500_000_000);
    let mut unplaced = 0;
    let mut speed_rows: Vec<Vec<Option<f64>>> = vec![Vec::new(); frames.len()];
    let mut range_rows: Vec<Vec<f64>> = vec![Vec::new(); frames.len()];
    for (tp, speed) in truth.iter().zip(&speeds) {
        let k = times.partition_point(|&t| t < tp.time_nanos);
        let best = [k.checked_sub(1), (k < times.len()).then_some(k)]
            .into_iter()
            .flatten()
            .min_by_key(|&j| (times[j] - tp.time_nanos).abs());
        match best.filter(|&j| (times[j] - tp.time_nanos).abs() <= half) {
            Some(j) => {
                frames[j].1.push((tp.person, tp.pos));
                speed_rows[j].push(*speed);
                let near = match frame {
                    TruthFrame::Odom => odom_track
                        .at(tp.time_nanos)
                        .inverse()
                        .unwrap_or(Affine2::IDENTITY)
                        .apply(tp.pos),
                    _ => tp.pos,
                };
                range_rows[j].push(near[0].hypot(near[1]));
            }
            None => unplaced += 1,
        }
    }
    let (mut scores, found) = score_frames_found(&frames, unplaced, gate_m, recall_m);
    scores.recall_by_range = recall_by_range(&range_rows, &found);
    (scores.recall_standing, scores.recall_walking) = recall_by_motion(&speed_rows, &found);
    scores.skipped_scans = stream.skipped.len() as u64;
    Ok(RealEvaluation {
        recording: rec_path.to_path_buf(),
        truth: truth_path.to_path_buf(),
        truth_frame: frame,
        gate_m,
        recall_m,
        has_odometry: !odom.is_empty(),
        params: params.clone(),
        scores,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn false_positives_of_scans_with_nobody_annotated_are_counted_apart() {
        // Frame 1 has no truth row: both its tracks are false positives, counted in the
        // benchmark's MOTA and apart. Frame 2 has one false positive beside its match.
        let frames: Vec<Frame> = vec![
            (vec![(1, [1.0, 0.1])], vec![(2, [1.0, 0.0])]),
            (vec![(1, [1.0, 0.1]), (3, [3.0, 1.0])], vec![]),
            (
                vec![(1, [1.1, 0.0]), (3, [3.0, 1.2])],
                vec![(2, [1.0, 0.0])],
            ),
        ];
        let s = score_frames(&frames, 0, 0.75, 0.5);
        assert_eq!((s.objects, s.matched, s.false_positives), (2, 2, 3));
        assert_eq!((s.unannotated_scans, s.unannotated_false_positives), (1, 2));
        assert!((s.mota - (1.0 - 3.0 / 2.0)).abs() < 1e-12);
        assert!((s.mota_annotated_scans - (1.0 - 1.0 / 2.0)).abs() < 1e-12);
    }

    #[test]
    fn clear_mot_and_recall_by_hand() {
        // Frame 0: person 2 matched by track 1 at 0.1 m. Frame 1: track 1 at 0.6 m (kept, not
        // within 0.5 m for recall), track 5 a false positive. Frame 2: track 7 takes over (a
        // switch). Frame 3: nobody tracked (a miss). One row had no scan (a miss).
        let frames: Vec<Frame> = vec![
            (vec![(1, [1.1, 0.0])], vec![(2, [1.0, 0.0])]),
            (
                vec![(1, [1.6, 0.0]), (5, [4.0, 0.0])],
                vec![(2, [1.0, 0.0])],
            ),
            (vec![(7, [1.0, 0.2])], vec![(2, [1.0, 0.0])]),
            (vec![], vec![(2, [1.0, 0.0])]),
        ];
        let s = score_frames(&frames, 1, 0.75, 0.5);
        assert_eq!(
            (
                s.objects,
                s.matched,
                s.misses,
                s.false_positives,
                s.id_switches
            ),
            (5, 3, 2, 1, 1)
        );
        assert!((s.mota - (1.0 - 4.0 / 5.0)).abs() < 1e-12);
        assert!((s.motp_m - (0.1 + 0.6 + 0.2) / 3.0).abs() < 1e-9);
        assert!((s.recall - 2.0 / 5.0).abs() < 1e-12);
        assert!((s.median_error_m - 0.2).abs() < 1e-9);
        assert!((s.tracks_per_scan - 1.0).abs() < 1e-12);
        // all four placed rows lie 1 m away, two of them found within 0.5 m
        let near = &s.recall_by_range[0];
        assert_eq!(
            (near.from_m, near.to_m, near.objects, near.found),
            (0.0, 2.0, 4, 2)
        );
        assert!((near.recall - 0.5).abs() < 1e-12);
        assert!(s.recall_by_range[1..].iter().all(|b| b.objects == 0));
    }

    #[test]
    fn recall_is_broken_down_by_range() {
        // Rows at 1.5, 3, 5, 7 and 9 m: found at 3 and 9 m only.
        let frames: Vec<Frame> = vec![(
            vec![(1, [3.1, 0.0]), (2, [0.0, 9.2])],
            vec![
                (1, [1.5, 0.0]),
                (2, [3.0, 0.0]),
                (3, [0.0, -5.0]),
                (4, [-7.0, 0.0]),
                (5, [0.0, 9.0]),
            ],
        )];
        let s = score_frames(&frames, 0, 0.75, 0.5);
        let got: Vec<(u64, u64)> = s
            .recall_by_range
            .iter()
            .map(|b| (b.objects, b.found))
            .collect();
        assert_eq!(got, [(1, 0), (1, 1), (1, 0), (1, 0), (1, 1)]);
        assert!(s.recall_by_range[4].to_m.is_infinite());
    }

    #[test]
    fn truth_csv_errors_name_the_line() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("gt.csv");
        std::fs::write(
            &p,
            "scan_idx,scan_stamp_s,person_id,x,y\n0,10.5,2,1.0,0.5\n1,10.6,2,x,0.5\n",
        )
        .unwrap();
        let e = read_truth_csv(&p).unwrap_err().to_string();
        assert!(e.contains("line 3") && e.contains("`x`"), "{e}");
        std::fs::write(&p, "scan_stamp_s,person_id,x,y\n10.5,2,1.0,0.5\n").unwrap();
        let t = read_truth_csv(&p).unwrap();
        assert_eq!(
            t,
            vec![TruthPoint {
                time_nanos: 10_500_000_000,
                person: 2,
                pos: [1.0, 0.5]
            }]
        );
    }
}
