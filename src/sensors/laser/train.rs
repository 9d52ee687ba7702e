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
//!
//! Every cluster is also seen [`FARTHER_COPIES`] times farther away (between its own range
//! and [`FARTHEST_M`], [`super::farther`]): the labelled legs all lie within 5 m
//! ([`FAR_FROM_M`]), the people a tracker follows do not. The copies of held-out clusters
//! beyond 5 m are scored apart, so `train-legs` reports what the detector does at 5–8 m;
//! training on the copies too is an option (`--train-on-copies`), not the shipped detector's
//! (on the real benchmark it costs more false tracks than it finds people, see
//! `corpus-schema/laser.md`).
//!
//! A detector for a coarser scanner is trained on the same scans with every n-th beam
//! ([`coarser`], `--every-nth-beam`): the labels stay those of the full scans.

use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::context::N_CONTEXT;
use super::farther::seen_at;
use super::forest::{Forest, ForestParams};
use super::legs::{
    centroid, cluster_features, join, leg_score, shape_features, Clusterer, FEATURE_NAMES,
    N_FEATURES, N_SHAPE, RANGE_FEATURE,
};
use super::params::LaserParams;
use crate::recording::msgs::LaserScan;
use crate::recording::{Recording, RecordingError, Topics};

/// A cluster centroid this close to a labelled leg position is that leg.
pub const LABEL_MATCH_M: f64 = 0.05;
/// Share of each negative topic's scans (the last ones) held out.
pub const HOLDOUT_FRACTION: f64 = 0.3;
/// Fewest returns of a training cluster.
pub const MIN_POINTS: usize = 3;
/// Copies of every cluster seen from farther away, by default.
pub const FARTHER_COPIES: usize = 2;
/// The farthest a copy is moved to: the tracker's default `max_range_m`.
pub const FARTHEST_M: f64 = 8.0;
/// Seed of the copies' ranges, beam phases and noise.
pub const FARTHER_SEED: u64 = 11;
/// The labelling box of the positive bags ends at 5 m: no labelled leg lies beyond, and the
/// held-out clusters' copies beyond it are scored apart.
pub const FAR_FROM_M: f64 = 5.0;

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
    /// A copy of a real cluster moved farther away (`None`: the real cluster), at this range.
    pub moved_to_m: Option<f64>,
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
    /// Share of the held-out non-legs called legs at 0.5.
    pub false_positive_rate: f64,
    /// The precision a held-out set with as many legs as non-legs would give:
    /// recall / (recall + false positive rate). `precision` depends on the held-out set's
    /// class ratio (about 40 non-legs per leg here); this does not.
    pub precision_at_equal_prevalence: f64,
    /// Precision and recall on the held-out clusters' farther copies beyond 5 m (the range
    /// of no labelled leg).
    pub far_precision: f64,
    pub far_recall: f64,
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

/// One cluster of a scan (≥ [`MIN_POINTS`] returns): centroid, returns and features.
pub struct ScanCluster {
    pub centroid: [f64; 2],
    pub pts: Vec<[f64; 2]>,
    pub x: [f64; N_FEATURES],
}

/// The clusters (≥ [`MIN_POINTS`] returns) of a scan, featured for a detector trained at
/// `ref_inc`.
pub fn scan_clusters(
    c: &mut Clusterer,
    scan: &LaserScan,
    p: &LaserParams,
    ref_inc: f64,
) -> Vec<ScanCluster> {
    c.cluster(scan, None, p);
    c.compute_centroids();
    (0..c.spans.len())
        .filter(|&k| c.spans[k].end - c.spans[k].start >= MIN_POINTS)
        .map(|k| {
            let pts = c.points(&c.spans[k]);
            ScanCluster {
                centroid: centroid(pts),
                pts: pts.to_vec(),
                x: cluster_features(c, scan, k, ref_inc, true),
            }
        })
        .collect()
}

/// Pushes the sample of cluster `cl` and its `copies` farther copies. A copy is the
/// cluster's returns seen from farther away with the cluster's own context (what stood
/// around it is not moved along).
fn push_with_copies(
    out: &mut Vec<Sample>,
    cl: &ScanCluster,
    (inc, ref_inc): (f64, f64),
    (leg, held_out): (bool, bool),
    copies: usize,
    rng: &mut ChaCha8Rng,
) {
    out.push(Sample {
        x: cl.x.to_vec(),
        leg,
        held_out,
        moved_to_m: None,
    });
    let r = cl.centroid[0].hypot(cl.centroid[1]);
    if r >= FARTHEST_M {
        return;
    }
    let context: [f64; N_CONTEXT] = cl.x[N_SHAPE..].try_into().expect("sizes");
    for _ in 0..copies {
        let to = rng.gen_range(r..FARTHEST_M);
        let far = seen_at(&cl.pts, to, inc, rng);
        if far.len() >= MIN_POINTS {
            out.push(Sample {
                x: join(shape_features(&far, inc, ref_inc), context).to_vec(),
                leg,
                held_out,
                moved_to_m: Some(to),
            });
        }
    }
}

/// The scan a scanner `every` times coarser would have made: every `every`-th beam, from
/// beam `phase % every` (varied from scan to scan, so that every beam is used).
pub fn coarser(scan: &LaserScan, every: usize, phase: usize) -> LaserScan {
    let every = every.max(1);
    let first = phase % every;
    let pick = |v: &[f32]| v.iter().skip(first).step_by(every).copied().collect();
    let mut out = scan.clone();
    out.ranges = pick(&scan.ranges);
    if !scan.intensities.is_empty() {
        out.intensities = pick(&scan.intensities);
    }
    out.angle_min = scan.angle_min + first as f32 * scan.angle_increment;
    out.angle_increment = scan.angle_increment * every as f32;
    out.angle_max = out.angle_min + out.angle_increment * out.ranges.len().saturating_sub(1) as f32;
    out.time_increment = scan.time_increment * every as f32;
    out
}

/// Reads the labelled clusters of a training directory; `ref_inc` is the resolution of the
/// positive scans (the reference of the point count feature). Also returns the held-out bag
/// and how many labelled positions a cluster matched, of how many.
pub fn read_samples(dir: &Path) -> Result<(Vec<Sample>, f64, String), TrainError> {
    read_samples_counted(dir, FARTHER_COPIES, 1).map(|(s, r, h, _)| (s, r, h))
}

/// [`read_samples`] with `copies` farther copies of each cluster, and the labelled positions
/// matched by a cluster and their number. With `every` above 1 every scan is first made
/// [`coarser`]: the samples of a scanner `every` times coarser than the training scans.
pub fn read_samples_counted(
    dir: &Path,
    copies: usize,
    every: usize,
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
    let mut rng = ChaCha8Rng::seed_from_u64(FARTHER_SEED);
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
        let ss: Vec<LaserScan> = if every > 1 {
            ss.iter()
                .enumerate()
                .map(|(k, s)| coarser(s, every, k))
                .collect()
        } else {
            ss
        };
        let inc = *ref_inc.get_or_insert(ss[0].angle_increment.abs() as f64);
        for (scan, legs) in ss.iter().zip(&labels) {
            let cl = scan_clusters(&mut c, scan, &p, inc);
            labelled.1 += legs.len();
            labelled.0 += legs
                .iter()
                .filter(|l| {
                    cl.iter().any(|k| {
                        let cen = k.centroid;
                        ((l[0] - cen[0]).powi(2) + (l[1] - cen[1]).powi(2)).sqrt() < LABEL_MATCH_M
                    })
                })
                .count();
            for k in &cl {
                let cen = k.centroid;
                let near = legs.iter().any(|l| {
                    ((l[0] - cen[0]).powi(2) + (l[1] - cen[1]).powi(2)).sqrt() < LABEL_MATCH_M
                });
                if near {
                    let scan_inc = scan.angle_increment.abs() as f64;
                    let label = (true, **name == held);
                    push_with_copies(&mut out, k, (scan_inc, inc), label, copies, &mut rng);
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
                let coarse;
                let scan = if every > 1 {
                    coarse = coarser(scan, every, k);
                    &coarse
                } else {
                    scan
                };
                let inc = scan.angle_increment.abs() as f64;
                for cl in scan_clusters(&mut c, scan, &p, ref_inc) {
                    let label = (false, k >= cut);
                    push_with_copies(&mut out, &cl, (inc, ref_inc), label, copies, &mut rng);
                }
            }
        }
    }
    Ok((out, ref_inc, held, labelled))
}

/// The labelled clusters as CSV, for scoring other classifiers on the same split: a header,
/// then one row per sample: `leg` (1 or 0), `held_out` (1 or 0), `moved_to_m` (the range of a
/// farther copy, empty for a real cluster), the [`FEATURE_NAMES`], and `engage_prob`,
/// `forest`'s score of the cluster.
pub fn features_csv(samples: &[Sample], forest: &Forest) -> String {
    let n = forest.features.len();
    let mut out = format!(
        "leg,held_out,moved_to_m,{},engage_prob\n",
        forest.features.join(",")
    );
    for s in samples {
        let moved = s.moved_to_m.map(|m| format!("{m:.4}")).unwrap_or_default();
        let x: Vec<String> = s.x[..n].iter().map(|v| format!("{v}")).collect();
        out += &format!(
            "{},{},{moved},{},{}\n",
            u8::from(s.leg),
            u8::from(s.held_out),
            x.join(","),
            leg_score(forest, &s.x)
        );
    }
    out
}

/// Precision, recall and false positive rate at probability 0.5 of `forest` on `samples`.
fn score(forest: &Forest, samples: &[&Sample]) -> (f64, f64, f64) {
    let (mut tp, mut fpos, mut fneg, mut tneg) = (0usize, 0usize, 0usize, 0usize);
    for s in samples {
        match (leg_score(forest, &s.x) >= 0.5, s.leg) {
            (true, true) => tp += 1,
            (true, false) => fpos += 1,
            (false, true) => fneg += 1,
            (false, false) => tneg += 1,
        }
    }
    (
        tp as f64 / (tp + fpos).max(1) as f64,
        tp as f64 / (tp + fneg).max(1) as f64,
        fpos as f64 / (fpos + tneg).max(1) as f64,
    )
}

/// recall / (recall + false positive rate): precision on as many legs as non-legs.
fn equal_prevalence_precision(recall: f64, fpr: f64) -> f64 {
    if recall + fpr > 0.0 {
        recall / (recall + fpr)
    } else {
        0.0
    }
}

/// Trains on the training part of `samples` (the real clusters, and their farther copies
/// when `with_copies`) and scores the held-out real clusters, and apart the held-out
/// clusters and copies beyond [`FAR_FROM_M`]. The forest reads the shape features, and
/// the context features too when `context`.
pub fn train(
    samples: &[Sample],
    ref_inc: f64,
    held_bag: &str,
    fp: &ForestParams,
    (with_copies, context): (bool, bool),
) -> (Forest, TrainReport) {
    let n = if context { N_FEATURES } else { N_SHAPE };
    let far_of = |s: &&Sample| s.x[RANGE_FEATURE] > FAR_FROM_M;
    let (train, test): (Vec<&Sample>, Vec<&Sample>) = samples
        .iter()
        .filter(|s| with_copies || s.held_out || s.moved_to_m.is_none())
        .partition(|s| !s.held_out);
    let x: Vec<Vec<f64>> = train.iter().map(|s| s.x[..n].to_vec()).collect();
    let y: Vec<bool> = train.iter().map(|s| s.leg).collect();
    let mut forest = Forest::train(&x, &y, fp);
    forest.features = FEATURE_NAMES[..n].iter().map(|s| s.to_string()).collect();
    forest.reference_increment_rad = ref_inc;
    forest.labelled_range_m = train
        .iter()
        .filter(|s| s.leg)
        .map(|s| s.x[RANGE_FEATURE])
        .max_by(f64::total_cmp);
    let real: Vec<&Sample> = test
        .iter()
        .copied()
        .filter(|s| s.moved_to_m.is_none())
        .collect();
    let far: Vec<&Sample> = test.iter().copied().filter(far_of).collect();
    let (precision, recall, false_positive_rate) = score(&forest, &real);
    let (far_precision, far_recall, _) = score(&forest, &far);
    let count = |v: &[&Sample], leg: bool| v.iter().filter(|s| s.leg == leg).count();
    let report = TrainReport {
        train_positives: count(&train, true),
        train_negatives: count(&train, false),
        heldout_positives: count(&real, true),
        heldout_negatives: count(&real, false),
        heldout_bag: held_bag.to_string(),
        precision,
        recall,
        false_positive_rate,
        precision_at_equal_prevalence: equal_prevalence_precision(recall, false_positive_rate),
        far_precision,
        far_recall,
    };
    let copies = train.iter().filter(|s| s.moved_to_m.is_some()).count();
    forest.provenance = format!(
        "engage train-legs: {} features, {} trees, depth {}, min leaf {}, {} features per split, {} negatives per positive (0: all), seed {}; \
         trained on {} leg and {} non-leg clusters ({} of them copies seen farther away); held out {} and the last {:.0} % of each \
         negative scan topic ({} legs, {} non-legs): precision {:.4}, recall {:.4} at 0.5; \
         held-out clusters and copies beyond {FAR_FROM_M} m ({} legs, {} non-legs): precision {:.4}, recall {:.4}",
        if context { "shape and context" } else { "shape" },
        fp.trees,
        fp.max_depth,
        fp.min_leaf,
        fp.mtry,
        fp.neg_per_pos,
        fp.seed,
        report.train_positives,
        report.train_negatives,
        copies,
        held_bag,
        HOLDOUT_FRACTION * 100.0,
        report.heldout_positives,
        report.heldout_negatives,
        report.precision,
        report.recall,
        count(&far, true),
        count(&far, false),
        report.far_precision,
        report.far_recall
    );
    (forest, report)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::laser::forest::Tree;

    #[test]
    fn a_coarser_scan_keeps_every_nth_beam_where_it_points() {
        let mut scan =
            crate::sensors::laser::legs::test_scan(-1.0, 0.01, (0..10).map(|i| i as f32).collect());
        scan.intensities = (0..10).map(|i| 100.0 + i as f32).collect();
        let c = coarser(&scan, 3, 4); // phase 4 → from beam 1
        assert_eq!(c.ranges, vec![1.0, 4.0, 7.0]);
        assert_eq!(c.intensities, vec![101.0, 104.0, 107.0]);
        assert!((c.angle_increment - 0.03).abs() < 1e-7);
        for (j, &r) in c.ranges.iter().enumerate() {
            // the beam reads what the full scan's beam at the same bearing read
            assert!((c.beam_angle(j) - scan.beam_angle(r as usize)).abs() < 1e-6);
        }
        assert!((c.angle_max - (-0.99 + 0.06)).abs() < 1e-6);
        assert_eq!(coarser(&scan, 1, 5).ranges, scan.ranges);
    }

    #[test]
    fn scores_count_by_hand() {
        // One stump: a cluster is a leg when its first feature is at most 1.
        let forest = Forest {
            features: vec!["a".into()],
            reference_increment_rad: 0.01,
            provenance: String::new(),
            labelled_range_m: None,
            trees: vec![Tree {
                feature: vec![0, u16::MAX, u16::MAX],
                threshold: vec![1.0, 0.0, 0.0],
                left: vec![1, 0, 0],
                right: vec![2, 0, 0],
                value: vec![0.0, 1.0, 0.0],
            }],
        };
        let s = |x: f64, leg: bool| Sample {
            x: vec![x],
            leg,
            held_out: true,
            moved_to_m: None,
        };
        // 3 legs (2 found), 8 non-legs (2 called legs)
        let v = [
            s(0.0, true),
            s(0.5, true),
            s(2.0, true),
            s(0.9, false),
            s(1.0, false),
            s(3.0, false),
            s(3.0, false),
            s(4.0, false),
            s(5.0, false),
            s(6.0, false),
            s(7.0, false),
        ];
        let refs: Vec<&Sample> = v.iter().collect();
        let (p, r, fpr) = score(&forest, &refs);
        assert_eq!((p, r, fpr), (0.5, 2.0 / 3.0, 0.25));
        // (2/3) / (2/3 + 1/4) = 8/11
        assert!((equal_prevalence_precision(r, fpr) - 8.0 / 11.0).abs() < 1e-12);
        assert_eq!(equal_prevalence_precision(0.0, 0.0), 0.0);
    }
}
