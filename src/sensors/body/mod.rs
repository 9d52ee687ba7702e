//! The body extractor: Kinect v1 skeletons (`engage_msgs/Skeletons`, 30 Hz) to the
//! skeleton features (number of skeletons, tracking id, the 60 joint coordinates) and the
//! Schegloff body-pose metrics of [`pose`], one sample per depth frame, each person placed
//! in the robot frame through the Kinect's pose in `/tf_static`.
//!
//! Definitions and the tracking-state policy: `corpus-schema/body.md`.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use crate::frames::{Person, Sample, SensorStream, Skip};
use crate::recording::msgs::{
    body_state, kinect_sdk_to_ros, Skeletons, Transform, TransformStamped, KINECT_JOINT_NAMES,
};
use crate::recording::topics::frame;
use crate::recording::{Recording, Topics};

use super::{Extractor, SensorError, StreamingExtractor};

pub mod csv;
pub mod pose;
pub mod streaming;

pub use csv::{parse_skeleton_csv, read_skeleton_csv, SkeletonCsvError};
pub use pose::{
    body_features, body_features_with, segment_rot, smooth_stances, wrap_angle, BodyFeatures,
    Segment, SegmentPose, SkeletonSkip, StanceEvidence, StanceParams,
};

/// Names of the 20 body-pose features in catalogue order.
pub const POSE_COLUMNS: [&str; 20] = [
    "stancePose_x",
    "stancePose_y",
    "stancePose_z",
    "stancePose_rot",
    "hipPose_x",
    "hipPose_y",
    "hipPose_z",
    "hipPose_rot",
    "torsoPose_x",
    "torsoPose_y",
    "torsoPose_z",
    "torsoPose_rot",
    "shoulderPose_x",
    "shoulderPose_y",
    "shoulderPose_z",
    "shoulderPose_rot",
    "hipTorque",
    "torsoTorque",
    "shoulderTorque",
    "skl_dist",
];

/// Extra per-person columns of the native stream (not catalogue features).
pub const EXTRA_COLUMNS: [&str; 2] = ["joints_inferred", "segments_inferred"];

/// Person columns of the body stream: `skl_id`, the 60 joint coordinates
/// (`<Joint>_x/_y/_z` in SDK joint order), the 20 body-pose features, then [`EXTRA_COLUMNS`].
pub fn person_columns() -> Vec<String> {
    let mut c = vec!["skl_id".to_string()];
    for n in KINECT_JOINT_NAMES {
        for a in ["x", "y", "z"] {
            c.push(format!("{n}_{a}"));
        }
    }
    c.extend(POSE_COLUMNS.iter().map(|s| s.to_string()));
    c.extend(EXTRA_COLUMNS.iter().map(|s| s.to_string()));
    c
}

/// Tunables of the body extractor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct BodyParams {
    /// Also report bodies in the SDK's position-only state (only their centre is known;
    /// joints and pose take neutral values). Default `false`: only fully tracked skeletons.
    pub include_position_only: bool,
    /// The stance when the ankles are not both tracked ([`StanceParams`]).
    pub stance: StanceParams,
}

impl BodyParams {
    pub fn check(&self) -> Result<(), SensorError> {
        Ok(self.stance.check()?)
    }
}

/// Pose of `child` in the robot frame (`base_link`), composing the static transforms up to
/// it; identity when `child` is absent or its chain does not reach `base_link`.
pub fn pose_in_robot(transforms: &[TransformStamped], child: &str) -> Transform {
    find_pose_in_robot(transforms, child).unwrap_or_default()
}

/// Pose of `child` in the robot frame (`base_link`), composing the static transforms up to
/// it; `None` when `child` is absent or its chain does not reach `base_link`.
pub fn find_pose_in_robot(transforms: &[TransformStamped], child: &str) -> Option<Transform> {
    let norm = |s: &str| s.trim_start_matches('/').to_string();
    let mut chain = Vec::new();
    let mut cur = norm(child);
    for _ in 0..16 {
        if cur == frame::ROBOT {
            return Some(compose_chain(&chain));
        }
        let t = transforms.iter().find(|t| norm(&t.child_frame_id) == cur)?;
        chain.push(t.transform);
        cur = norm(&t.header.frame_id);
    }
    None
}

/// Composes child-to-parent transforms listed from the innermost outward.
pub fn compose_chain(chain: &[Transform]) -> Transform {
    let mut acc = Transform::default();
    for t in chain {
        // acc maps child -> this transform's child frame; prepend t (outer).
        let translation = t.apply(acc.translation);
        let [ax, ay, az, aw] = t.rotation;
        let [bx, by, bz, bw] = acc.rotation;
        let rotation = [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ];
        acc = Transform {
            translation,
            rotation,
        };
    }
    acc
}

/// The body extractor (name `body`).
#[derive(Debug, Clone, Default)]
pub struct BodyExtractor {
    pub params: BodyParams,
}

impl BodyExtractor {
    pub fn new(params: BodyParams) -> Result<Self, SensorError> {
        params.check()?;
        Ok(Self { params })
    }

    /// Whether a body in `state` becomes a person.
    pub(crate) fn reported(&self, state: u8) -> bool {
        state == body_state::TRACKED
            || (state == body_state::POSITION_ONLY && self.params.include_position_only)
    }

    /// The features of every reported body, `[frame][body]` as in `frames` (`None` for a
    /// body that is not reported), combined stances pooled over each tracking id's frames.
    pub fn frame_features(
        &self,
        frames: &[crate::recording::Stamped<Skeletons>],
    ) -> Vec<Vec<Option<Result<BodyFeatures, SkeletonSkip>>>> {
        let mut out: Vec<Vec<Option<Result<BodyFeatures, SkeletonSkip>>>> = frames
            .iter()
            .map(|f| {
                f.msg
                    .bodies
                    .iter()
                    .map(|b| {
                        self.reported(b.tracking_state)
                            .then(|| body_features_with(b, &self.params.stance))
                    })
                    .collect()
            })
            .collect();
        // tracking id -> (frame, body) in time order
        let mut tracks: HashMap<u32, Vec<(usize, usize)>> = HashMap::new();
        for (fi, f) in frames.iter().enumerate() {
            for (bi, b) in f.msg.bodies.iter().enumerate() {
                if matches!(out[fi][bi], Some(Ok(_))) {
                    tracks.entry(b.tracking_id).or_default().push((fi, bi));
                }
            }
        }
        let mut ids: Vec<u32> = tracks.keys().copied().collect();
        ids.sort_unstable();
        for id in ids {
            let mut members = tracks.remove(&id).unwrap_or_default();
            members.sort_by_key(|&(fi, _)| frames[fi].time_nanos);
            let times: Vec<i64> = members
                .iter()
                .map(|&(fi, _)| frames[fi].time_nanos)
                .collect();
            // disjoint mutable borrows of the members' features
            let mut refs: Vec<(usize, &mut BodyFeatures)> = Vec::with_capacity(members.len());
            let order: HashMap<(usize, usize), usize> =
                members.iter().enumerate().map(|(k, &m)| (m, k)).collect();
            for (fi, row) in out.iter_mut().enumerate() {
                for (bi, slot) in row.iter_mut().enumerate() {
                    if let (Some(&k), Some(Ok(f))) = (order.get(&(fi, bi)), slot.as_mut()) {
                        refs.push((k, f));
                    }
                }
            }
            refs.sort_by_key(|r| r.0);
            let mut feats: Vec<&mut BodyFeatures> = refs.into_iter().map(|r| r.1).collect();
            smooth_stances(&mut feats, &times, &self.params.stance);
        }
        out
    }

    /// Turns decoded skeleton frames into the body stream; `kinect` is the Kinect's pose
    /// in the robot frame.
    pub fn stream(
        &self,
        frames: &[crate::recording::Stamped<Skeletons>],
        kinect: &Transform,
    ) -> SensorStream {
        let mut out = empty_stream();
        let all = self.frame_features(frames);
        for (f, feats_row) in frames.iter().zip(all) {
            let sample = self.sample(f, feats_row, kinect, &mut out.skipped);
            out.samples.push(sample);
        }
        out
    }

    /// The sample of one skeleton frame from its bodies' features; bodies that could not be
    /// used are skips.
    pub fn sample(
        &self,
        f: &crate::recording::Stamped<Skeletons>,
        feats_row: Vec<Option<Result<BodyFeatures, SkeletonSkip>>>,
        kinect: &Transform,
        skipped: &mut Vec<Skip>,
    ) -> Sample {
        let n_cols = 1 + 60 + POSE_COLUMNS.len() + EXTRA_COLUMNS.len();
        let mut people = Vec::new();
        for (b, feats) in f.msg.bodies.iter().zip(feats_row) {
            let position_only = b.tracking_state == body_state::POSITION_ONLY;
            let feats = match feats {
                None => continue,
                Some(Ok(x)) => x,
                Some(Err(e)) => {
                    skipped.push(Skip {
                        time_nanos: f.time_nanos,
                        reason: format!("skeleton {}: {e}", b.tracking_id),
                    });
                    continue;
                }
            };
            let (bearing_rad, distance_m) = match feats.centre(b) {
                Some(c) => {
                    let p = kinect.apply(kinect_sdk_to_ros(c));
                    (Some(p[1].atan2(p[0])), Some(p[0].hypot(p[1])))
                }
                None => (None, None),
            };
            let mut values = Vec::with_capacity(n_cols);
            values.push(b.tracking_id as f64);
            if position_only {
                values.extend(std::iter::repeat_n(0.0, 80));
            } else {
                values.extend(feats.joints.iter().flatten());
                values.extend(feats.pose_values());
            }
            values.push(feats.joints_inferred as f64);
            values.push(feats.segments_inferred() as f64);
            people.push(Person {
                id: b.tracking_id as i64,
                bearing_rad,
                distance_m,
                values,
            });
        }
        Sample {
            time_nanos: f.time_nanos,
            scene: vec![people.len() as f64],
            people,
        }
    }
}

/// The body stream with its columns and no samples.
pub fn empty_stream() -> SensorStream {
    let cols = person_columns();
    let cols: Vec<&str> = cols.iter().map(|s| s.as_str()).collect();
    SensorStream::new("body", &["nb_skeletons"], &cols)
}

impl Extractor for BodyExtractor {
    fn name(&self) -> &'static str {
        "body"
    }

    fn topics(&self, topics: &Topics) -> Vec<String> {
        vec![topics.skeletons.clone(), topics.tf_static.clone()]
    }

    fn start(&self, recording: &Recording) -> Result<Box<dyn StreamingExtractor>, SensorError> {
        Ok(Box::new(streaming::BodyStream::new(
            self.clone(),
            recording,
        )?))
    }
}

#[cfg(test)]
mod tests;
