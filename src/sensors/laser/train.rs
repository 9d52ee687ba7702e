//! Training the leg detector on the labelled scans of the `leg_tracker` project
//! (`DIR/positive_*_extracted.bag`: `/training_scan` with `/leg_cluster_positions`, one
//! PoseArray of leg cluster centroids per scan; `DIR/negative_*.bag`: scans with no person in
//! view, every cluster a non-leg). Scans are cut into clusters exactly as the tracker does
//! ([`Clusterer`] with the default parameters), clusters of fewer than 3 points are left out
//! (the labels were made on clusters of at least 3); a cluster of a positive bag is a leg when
//! its centroid is within [`LABEL_MATCH_M`] of a labelled position, and is left out when it is
//! not (it may be a leg outside the labelling box).
//!
//! Hold-out: one positive bag (the last by name) and the last [`HOLDOUT_FRACTION`] of every
//! negative topic's scans are never trained on; precision and recall at probability 0.5 are
//! measured on them.

use std::path::{Path, PathBuf};

use super::forest::{Forest, ForestParams};
use super::legs::{centroid, features, Clusterer, FEATURE_NAMES};
use super::params::LaserParams;
use crate::recording::msgs::LaserScan;
use crate::recording::{Recording, RecordingError, Topics};

/// A cluster centroid this close to a labelled leg position is that leg.
pub const LABEL_MATCH_M: f64 = 0.05;
/// Share of each negative topic's scans (the last ones) held out.
pub const HOLDOUT_FRACTION: f64 = 0.3;
/// Fewest returns of a training cluster.
pub const MIN_POINTS: usize = 3;

/// Why training could not run.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    #[error(transparent)]
    Recording(#[from] RecordingError),
    #[error("{path}: {detail}")]
    Data { path: PathBuf, detail: String },
}

/// One labelled cluster.
#[derive(Debug, Clone)]
pub struct Sample {
    pub x: Vec<f64>,
    pub leg: bool,
    pub held_out: bool,
}

/// Held-out and training scores of a trained detector.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct TrainReport {
    pub train_positives: usize,
    pub train_negatives: usize,
    pub heldout_positives: usize,
    pub heldout_negatives: usize,
    pub heldout_bag: String,
    pub precision: f64,
    pub recall: f64,
}

/// Decodes a ROS 1 `geometry_msgs/PoseArray`: the (x, y) of its poses.
pub fn decode_pose_array(b: &[u8]) -> Option<Vec<[f64; 2]>> {
    let u32_at =
        |o: usize| -> Option<u32> { Some(u32::from_le_bytes(b.get(o..o + 4)?.try_into().ok()?)) };
    let f64_at =
        |o: usize| -> Option<f64> { Some(f64::from_le_bytes(b.get(o..o + 8)?.try_into().ok()?)) };
    // header: seq, stamp (2 × u32), frame_id (u32 length + bytes)
    let mut o = 12;
    o += 4 + u32_at(o)? as usize;
    let n = u32_at(o)? as usize;
    o += 4;
    (0..n)
        .map(|k| {
            let p = o + k * 56;
            Some([f64_at(p)?, f64_at(p + 8)?])
        })
        .collect()
}

fn scans(rec: &Recording, topic: &str) -> Result<Vec<LaserScan>, TrainError> {
    let mut raw = rec.read_raw(&[topic])?;
    let raw = raw.remove(topic).unwrap_or_default();
    Ok(rec
        .decode::<LaserScan>(topic, &raw, |_| 0)?
        .into_iter()
        .map(|s| s.msg)
        .collect())
}

/// The clusters (≥ [`MIN_POINTS`] returns) of a scan: centroid and features.
pub fn scan_clusters(
    c: &mut Clusterer,
    scan: &LaserScan,
    p: &LaserParams,
    ref_inc: f64,
) -> Vec<([f64; 2], Vec<f64>)> {
    c.cluster(scan, None, p);
    c.spans
        .iter()
        .filter(|s| s.end - s.start >= MIN_POINTS)
        .map(|s| {
            let pts = c.points(s);
            (
                centroid(pts),
                features(pts, scan.angle_increment as f64, ref_inc).to_vec(),
            )
        })
        .collect()
}

/// Reads the labelled clusters of a training directory; `ref_inc` is the resolution of the
/// positive scans (the reference of the point count feature). Also returns the held-out bag
/// and how many labelled positions a cluster matched, of how many.
pub fn read_samples(dir: &Path) -> Result<(Vec<Sample>, f64, String), TrainError> {
    read_samples_counted(dir).map(|(s, r, h, _)| (s, r, h))
}

/// [`read_samples`], with the labelled positions matched by a cluster and their number.
pub fn read_samples_counted(
    dir: &Path,
) -> Result<(Vec<Sample>, f64, String, (usize, usize)), TrainError> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map_err(|e| TrainError::Data {
            path: dir.into(),
            detail: e.to_string(),
        })?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".bag"))
        .collect();
    names.sort();
    let positives: Vec<&String> = names.iter().filter(|n| n.starts_with("positive")).collect();
    let negatives: Vec<&String> = names.iter().filter(|n| n.starts_with("negative")).collect();
    let (Some(held), false) = (positives.last(), negatives.is_empty()) else {
        return Err(TrainError::Data {
            path: dir.into(),
            detail: "expected positive_*.bag and negative_*.bag files".into(),
        });
    };
    let held = held.to_string();
    let p = LaserParams::default();
    let mut c = Clusterer::default();
    let mut out = Vec::new();
    let mut ref_inc = None;
    let mut labelled = (0usize, 0usize);
    for name in &positives {
        let path = dir.join(name);
        let topics = Topics {
            laser: "/training_scan".into(),
            ..Topics::default()
        };
        let rec = Recording::open(&path, &topics)?;
        let ss = scans(&rec, "/training_scan")?;
        let mut raw = rec.read_raw(&["/leg_cluster_positions"])?;
        let labels: Vec<Vec<[f64; 2]>> = raw
            .remove("/leg_cluster_positions")
            .unwrap_or_default()
            .iter()
            .enumerate()
            .map(|(k, m)| {
                decode_pose_array(&m.data).ok_or_else(|| TrainError::Data {
                    path: path.clone(),
                    detail: format!("/leg_cluster_positions message {k}: not a PoseArray"),
                })
            })
            .collect::<Result<_, _>>()?;
        if labels.len() != ss.len() || ss.is_empty() {
            return Err(TrainError::Data {
                path,
                detail: format!(
                    "{} scans but {} label messages (expected one per scan)",
                    ss.len(),
                    labels.len()
                ),
            });
        }
        let inc = *ref_inc.get_or_insert(ss[0].angle_increment.abs() as f64);
        for (scan, legs) in ss.iter().zip(&labels) {
            let cl = scan_clusters(&mut c, scan, &p, inc);
            labelled.1 += legs.len();
            labelled.0 += legs
                .iter()
                .filter(|l| {
                    cl.iter().any(|(cen, _)| {
                        ((l[0] - cen[0]).powi(2) + (l[1] - cen[1]).powi(2)).sqrt() < LABEL_MATCH_M
                    })
                })
                .count();
            for (cen, x) in cl {
                let near = legs.iter().any(|l| {
                    ((l[0] - cen[0]).powi(2) + (l[1] - cen[1]).powi(2)).sqrt() < LABEL_MATCH_M
                });
                if near {
                    out.push(Sample {
                        x,
                        leg: true,
                        held_out: **name == held,
                    });
                }
            }
        }
    }
    let ref_inc = ref_inc.expect("a positive bag was read");
    for name in &negatives {
        let path = dir.join(name);
        let rec = Recording::open(&path, &Topics::default())?;
        let mut topics: Vec<String> = rec
            .channels()?
            .into_iter()
            .filter(|ch| ch.schema_name.ends_with("LaserScan"))
            .map(|ch| ch.topic)
            .collect();
        topics.sort();
        for topic in topics {
            let ss = scans(&rec, &topic)?;
            let cut = ((1.0 - HOLDOUT_FRACTION) * ss.len() as f64).round() as usize;
            for (k, scan) in ss.iter().enumerate() {
                for (_, x) in scan_clusters(&mut c, scan, &p, ref_inc) {
                    out.push(Sample {
                        x,
                        leg: false,
                        held_out: k >= cut,
                    });
                }
            }
        }
    }
    Ok((out, ref_inc, held, labelled))
}

/// Trains on the training part of `samples` and scores the held-out part.
pub fn train(
    samples: &[Sample],
    ref_inc: f64,
    held_bag: &str,
    fp: &ForestParams,
) -> (Forest, TrainReport) {
    let (train, test): (Vec<&Sample>, Vec<&Sample>) = samples.iter().partition(|s| !s.held_out);
    let x: Vec<Vec<f64>> = train.iter().map(|s| s.x.clone()).collect();
    let y: Vec<bool> = train.iter().map(|s| s.leg).collect();
    let mut forest = Forest::train(&x, &y, fp);
    forest.features = FEATURE_NAMES.iter().map(|s| s.to_string()).collect();
    forest.reference_increment_rad = ref_inc;
    let (mut tp, mut fpos, mut fneg) = (0usize, 0usize, 0usize);
    for s in &test {
        match (forest.predict(&s.x) >= 0.5, s.leg) {
            (true, true) => tp += 1,
            (true, false) => fpos += 1,
            (false, true) => fneg += 1,
            _ => {}
        }
    }
    let count = |v: &[&Sample], leg: bool| v.iter().filter(|s| s.leg == leg).count();
    let report = TrainReport {
        train_positives: count(&train, true),
        train_negatives: count(&train, false),
        heldout_positives: count(&test, true),
        heldout_negatives: count(&test, false),
        heldout_bag: held_bag.to_string(),
        precision: tp as f64 / (tp + fpos).max(1) as f64,
        recall: tp as f64 / (tp + fneg).max(1) as f64,
    };
    forest.provenance = format!(
        "engage train-legs: {} trees, depth {}, min leaf {}, {} features per split, {} negatives per positive (0: all), seed {}; \
         trained on {} leg and {} non-leg clusters; held out {} and the last {:.0} % of each \
         negative scan topic ({} legs, {} non-legs): precision {:.4}, recall {:.4} at 0.5",
        fp.trees,
        fp.max_depth,
        fp.min_leaf,
        fp.mtry,
        fp.neg_per_pos,
        fp.seed,
        report.train_positives,
        report.train_negatives,
        held_bag,
        HOLDOUT_FRACTION * 100.0,
        report.heldout_positives,
        report.heldout_negatives,
        report.precision,
        report.recall
    );
    (forest, report)
}
