//! How well the body extractor recovers the simulator's noise-free segment poses
//! (`DIR/truth/<session>_skeletons.parquet`): per segment, the error of `rot` (degrees)
//! and of the segment centre (metres), for every tracked skeleton and for the segments
//! built from tracked joints only, plus the torques.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use serde::Serialize;

use crate::recording::msgs::{Skeletons, Transform};
use crate::recording::{Recording, RecordingError, Topics};
use crate::sensors::body::{wrap_angle, BodyExtractor, BodyParams};
use crate::sensors::SensorError;
use crate::table::{Table, TableError};

/// Why a body evaluation could not run.
#[derive(Debug, thiserror::Error)]
pub enum BodyEvalError {
    #[error(transparent)]
    Table(#[from] TableError),
    #[error(transparent)]
    Recording(#[from] RecordingError),
    #[error(transparent)]
    Sensor(#[from] SensorError),
    #[error("{dir}: no recordings (expected DIR/recordings/<session>.mcap)")]
    NoSessions { dir: PathBuf },
    #[error("{path}: missing truth file")]
    MissingTruth { path: PathBuf },
}

/// Errors of one quantity: count, median, 90th percentile.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct ErrorStats {
    pub n: u64,
    pub median: f64,
    pub p90: f64,
}

impl ErrorStats {
    pub fn of(mut v: Vec<f64>) -> Self {
        if v.is_empty() {
            return Self::default();
        }
        v.sort_by(f64::total_cmp);
        let q = |p: f64| v[((v.len() - 1) as f64 * p).round() as usize];
        Self {
            n: v.len() as u64,
            median: q(0.5),
            p90: q(0.9),
        }
    }
}

/// One segment's errors.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SegmentEval {
    pub segment: String,
    /// `rot` error, degrees, every matched skeleton where the segment was computed.
    pub rot_deg: ErrorStats,
    /// Centre error (3-D distance), metres.
    pub position_m: ErrorStats,
    /// The same, only where the segment's joints were all tracked (none inferred).
    pub rot_deg_tracked_joints: ErrorStats,
    pub position_m_tracked_joints: ErrorStats,
}

/// The evaluation over a simulated corpus.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BodyEvaluation {
    pub dir: PathBuf,
    pub sessions: Vec<String>,
    /// Truth rows matched to an extracted skeleton (same time and tracking id).
    pub matched: u64,
    pub unmatched_truth: u64,
    /// Skeletons the extractor skipped (NaN joints).
    pub skipped: u64,
    pub segments: Vec<SegmentEval>,
    /// hipTorque, torsoTorque, shoulderTorque errors against the truth's torques, degrees.
    pub torques_deg: Vec<ErrorStats>,
}

const SEGMENTS: [&str; 4] = ["stance", "hip", "torso", "shoulder"];

/// Evaluates the body extractor on every session of a simulated corpus `dir`.
pub fn evaluate_body(dir: &Path, params: &BodyParams) -> Result<BodyEvaluation, BodyEvalError> {
    let ids = super::sessions(dir).map_err(|_| BodyEvalError::NoSessions {
        dir: dir.to_path_buf(),
    })?;
    if ids.is_empty() {
        return Err(BodyEvalError::NoSessions {
            dir: dir.to_path_buf(),
        });
    }
    let ex = BodyExtractor::new(params.clone())?;
    let mut rot: Vec<Vec<f64>> = vec![Vec::new(); 4];
    let mut pos: Vec<Vec<f64>> = vec![Vec::new(); 4];
    let mut rot_t: Vec<Vec<f64>> = vec![Vec::new(); 4];
    let mut pos_t: Vec<Vec<f64>> = vec![Vec::new(); 4];
    let mut torque: Vec<Vec<f64>> = vec![Vec::new(); 3];
    let (mut matched, mut unmatched, mut skipped) = (0u64, 0u64, 0u64);
    for id in &ids {
        let rec = Recording::open(
            &dir.join("recordings").join(format!("{id}.mcap")),
            &Topics::default(),
        )?;
        let topic = rec.topics().skeletons.clone();
        let frames = rec
            .read::<Skeletons>(&topic, |m| m.header.stamp_nanos)?
            .unwrap_or_default();
        let stream = ex.stream(&frames, &Transform::default());
        let all = ex.frame_features(&frames);
        skipped += stream.skipped.len() as u64;
        // tracking id -> (time, frame index, body index), sorted by time
        let mut by_id: HashMap<i64, Vec<(i64, usize, usize)>> = HashMap::new();
        for (fi, f) in frames.iter().enumerate() {
            for (bi, b) in f.msg.bodies.iter().enumerate() {
                by_id
                    .entry(b.tracking_id as i64)
                    .or_default()
                    .push((f.time_nanos, fi, bi));
            }
        }
        // the nearest frame of that id within 1 ms (truth times may have been through f64)
        let find = |t: i64, id: i64| -> Option<(usize, usize)> {
            let v = by_id.get(&id)?;
            let i = v.partition_point(|r| r.0 < t);
            [i.checked_sub(1), Some(i)]
                .into_iter()
                .flatten()
                .filter_map(|k| v.get(k))
                .filter(|r| (r.0 - t).abs() <= 1_000_000)
                .min_by_key(|r| (r.0 - t).abs())
                .map(|r| (r.1, r.2))
        };
        let tpath = dir.join("truth").join(format!("{id}_skeletons.parquet"));
        if !tpath.exists() {
            return Err(BodyEvalError::MissingTruth { path: tpath });
        }
        let t = Table::read(&tpath)?;
        let time = t.ints("time_nanos")?;
        let tid = t.ints("tracking_id")?;
        let cols = |suffix: &str| -> Result<Vec<Vec<f64>>, TableError> {
            SEGMENTS
                .iter()
                .map(|s| t.numbers(&format!("{s}_{suffix}")))
                .collect()
        };
        let (tx, ty, tz, trot) = (cols("x")?, cols("y")?, cols("z")?, cols("rot_rad")?);
        for r in 0..t.n_rows() {
            let Some((fi, bi)) = find(time[r], tid[r]) else {
                unmatched += 1;
                continue;
            };
            let Some(Ok(f)) = &all[fi][bi] else {
                continue;
            };
            matched += 1;
            for s in 0..4 {
                let seg = &f.segments[s];
                if !seg.valid {
                    continue;
                }
                let e_rot = wrap_angle(seg.rot - trot[s][r]).abs().to_degrees();
                let c = seg.centre;
                let e_pos = ((c[0] - tx[s][r]).powi(2)
                    + (c[1] - ty[s][r]).powi(2)
                    + (c[2] - tz[s][r]).powi(2))
                .sqrt();
                rot[s].push(e_rot);
                pos[s].push(e_pos);
                if !seg.inferred {
                    rot_t[s].push(e_rot);
                    pos_t[s].push(e_pos);
                }
            }
            for k in 0..3 {
                if f.segments[k].valid && f.segments[k + 1].valid {
                    let truth = wrap_angle(trot[k + 1][r] - trot[k][r]);
                    torque[k].push(wrap_angle(f.torques[k] - truth).abs().to_degrees());
                }
            }
        }
    }
    let segments = (0..4)
        .map(|s| SegmentEval {
            segment: SEGMENTS[s].to_string(),
            rot_deg: ErrorStats::of(std::mem::take(&mut rot[s])),
            position_m: ErrorStats::of(std::mem::take(&mut pos[s])),
            rot_deg_tracked_joints: ErrorStats::of(std::mem::take(&mut rot_t[s])),
            position_m_tracked_joints: ErrorStats::of(std::mem::take(&mut pos_t[s])),
        })
        .collect();
    Ok(BodyEvaluation {
        dir: dir.to_path_buf(),
        sessions: ids,
        matched,
        unmatched_truth: unmatched,
        skipped,
        segments,
        torques_deg: torque.into_iter().map(ErrorStats::of).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recording::msgs::{
        body_state, joint, joint_state, Body, Header, Joint, KINECT_JOINTS,
    };
    use crate::recording::{RecordingWriter, WriterOptions};
    use crate::table::Column;

    /// A skeleton facing the sensor squarely at depth 2 m: every segment's rot is 0.
    fn square_body(id: u32) -> Body {
        let mut j = [Joint {
            x: 0.0,
            y: 0.0,
            z: 2.0,
            state: joint_state::TRACKED,
        }; KINECT_JOINTS];
        for (l, r, y) in [
            (joint::ANKLE_LEFT, joint::ANKLE_RIGHT, -0.9),
            (joint::HIP_LEFT, joint::HIP_RIGHT, 0.0),
            (joint::SHOULDER_LEFT, joint::SHOULDER_RIGHT, 0.4),
        ] {
            j[l] = Joint {
                x: -0.15,
                y,
                z: 2.0,
                state: joint_state::TRACKED,
            };
            j[r] = Joint {
                x: 0.15,
                y,
                z: 2.0,
                state: joint_state::TRACKED,
            };
        }
        Body {
            tracking_id: id,
            tracking_state: body_state::TRACKED,
            joints: j,
        }
    }

    #[test]
    fn errors_against_hand_made_truth() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("recordings")).unwrap();
        std::fs::create_dir_all(dir.path().join("truth")).unwrap();
        let mut w = RecordingWriter::create(
            &dir.path().join("recordings/S01.mcap"),
            &WriterOptions::default(),
        )
        .unwrap();
        for k in 0..3i64 {
            let m = Skeletons {
                header: Header::new(k * 33_000_000, "kinect"),
                bodies: vec![square_body(4)],
            };
            w.write("/kinect/skeletons", k * 33_000_000, &m).unwrap();
        }
        w.finish().unwrap();
        // truth: rot 0 for frames 0 and 1, hips at 10° in frame 2; one extra unmatched row
        let mut t = Table::new();
        t.push(
            "time_nanos",
            Column::Int(vec![0, 33_000_000, 66_000_000, 99_000_000]),
        );
        t.push("person", Column::Str(vec!["P01".into(); 4]));
        t.push("tracking_id", Column::Int(vec![4; 4]));
        for (s, y) in SEGMENTS.iter().zip([-0.9, 0.0, 0.2, 0.4]) {
            t.push(&format!("{s}_x"), Column::Num(vec![0.0; 4]));
            t.push(&format!("{s}_y"), Column::Num(vec![y; 4]));
            t.push(&format!("{s}_z"), Column::Num(vec![2.0, 2.0, 2.03, 2.0]));
        }
        for s in SEGMENTS {
            let v = if s == "hip" {
                vec![0.0, 0.0, 10f64.to_radians(), 0.0]
            } else {
                vec![0.0; 4]
            };
            t.push(&format!("{s}_rot_rad"), Column::Num(v));
        }
        t.write_parquet(&dir.path().join("truth/S01_skeletons.parquet"))
            .unwrap();
        let e = evaluate_body(dir.path(), &BodyParams::default()).unwrap();
        assert_eq!((e.matched, e.unmatched_truth, e.skipped), (3, 1, 0));
        let hip = &e.segments[1];
        assert_eq!(hip.rot_deg.n, 3);
        assert!(
            hip.rot_deg.median.abs() < 1e-4 && (hip.rot_deg.p90 - 10.0).abs() < 1e-4,
            "{hip:?}"
        );
        assert!((hip.position_m.p90 - 0.03).abs() < 1e-6 && hip.position_m.median.abs() < 1e-6);
        // hipTorque truth in frame 2 is 10°, the extracted one 0°; torsoTorque truth −10°
        assert!(
            (e.torques_deg[0].p90 - 10.0).abs() < 1e-4
                && (e.torques_deg[1].p90 - 10.0).abs() < 1e-4
        );
        assert!(e.segments[0].rot_deg.p90 < 1e-4);
    }
}
