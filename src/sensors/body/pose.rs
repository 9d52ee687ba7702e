//! Schegloff body-pose metrics of one Kinect v1 skeleton: the stance, hip, torso and
//! shoulder segments (centre and rotation about the vertical axis), the torques between
//! them and the skeleton distance. Definitions, signs and units: `corpus-schema/body.md`.

use std::f64::consts::PI;

use crate::recording::msgs::{joint, joint_state, Body, KINECT_JOINTS};

/// Wraps an angle to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let r = a.rem_euclid(2.0 * PI);
    if r > PI {
        r - 2.0 * PI
    } else {
        r
    }
}

/// A segment's rotation about the vertical axis, relative to the sensor, from its left
/// point `l` and right point `r` (Kinect SDK frame): `atan2(r.z − l.z, r.x − l.x)`, 0 when
/// the person squarely faces the sensor, positive when the right side turns away.
pub fn segment_rot(l: [f64; 3], r: [f64; 3]) -> f64 {
    wrap_angle((r[2] - l[2]).atan2(r[0] - l[0]))
}

/// The four body segments, in catalogue order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Segment {
    Stance,
    Hip,
    Torso,
    Shoulder,
}

impl Segment {
    pub const ALL: [Segment; 4] = [
        Segment::Stance,
        Segment::Hip,
        Segment::Torso,
        Segment::Shoulder,
    ];

    /// Catalogue prefix (`stancePose`, `hipPose`, `torsoPose`, `shoulderPose`).
    pub fn prefix(self) -> &'static str {
        match self {
            Segment::Stance => "stancePose",
            Segment::Hip => "hipPose",
            Segment::Torso => "torsoPose",
            Segment::Shoulder => "shoulderPose",
        }
    }

    /// Joint sets whose mean gives the segment's left and right points, tried in order
    /// (the stance falls back from the ankles to the feet).
    fn candidates(self) -> &'static [(&'static [usize], &'static [usize])] {
        use joint::*;
        match self {
            Segment::Stance => &[
                (&[ANKLE_LEFT], &[ANKLE_RIGHT]),
                (&[FOOT_LEFT], &[FOOT_RIGHT]),
            ],
            Segment::Hip => &[(&[HIP_LEFT], &[HIP_RIGHT])],
            Segment::Torso => &[(&[SHOULDER_LEFT, HIP_LEFT], &[SHOULDER_RIGHT, HIP_RIGHT])],
            Segment::Shoulder => &[(&[SHOULDER_LEFT], &[SHOULDER_RIGHT])],
        }
    }
}

/// Joints whose mean depth is `skl_dist` (the trunk and head).
pub const DISTANCE_JOINTS: [usize; 4] = [
    joint::HIP_CENTER,
    joint::SPINE,
    joint::SHOULDER_CENTER,
    joint::HEAD,
];

/// One segment's pose.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SegmentPose {
    /// Centre (Kinect SDK frame, metres): midpoint of the left and right points.
    pub centre: [f64; 3],
    /// Rotation about the vertical axis, radians, (−π, π].
    pub rot: f64,
    /// Whether the segment could be computed at all (else every value is neutral 0).
    pub valid: bool,
    /// Whether an inferred joint (or the stance's foot fallback) went into it.
    pub inferred: bool,
}

/// Everything the body extractor reports for one skeleton.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyFeatures {
    /// The 20 joints (Kinect SDK frame, metres); a not-tracked joint is the neutral (0, 0, 0).
    pub joints: [[f64; 3]; KINECT_JOINTS],
    /// Stance, hip, torso, shoulder.
    pub segments: [SegmentPose; 4],
    /// hipTorque, torsoTorque, shoulderTorque, radians, (−π, π].
    pub torques: [f64; 3],
    /// Mean z of the tracked [`DISTANCE_JOINTS`], metres.
    pub skl_dist: f64,
    /// Number of joints reported as inferred.
    pub joints_inferred: usize,
    /// Number of joints reported as not tracked.
    pub joints_not_tracked: usize,
}

impl BodyFeatures {
    /// Bit mask of the segments holding an inferred joint: stance 1, hip 2, torso 4, shoulder 8.
    pub fn segments_inferred(&self) -> u32 {
        self.segments
            .iter()
            .enumerate()
            .filter(|(_, s)| s.inferred)
            .map(|(i, _)| 1u32 << i)
            .sum()
    }

    /// The 20 body-pose values in catalogue order (stancePose_x … shoulderTorque, skl_dist).
    pub fn pose_values(&self) -> [f64; 20] {
        let mut v = [0.0; 20];
        for (i, s) in self.segments.iter().enumerate() {
            v[i * 4..i * 4 + 3].copy_from_slice(&s.centre);
            v[i * 4 + 3] = s.rot;
        }
        v[16..19].copy_from_slice(&self.torques);
        v[19] = self.skl_dist;
        v
    }

    /// A point for the skeleton as a whole (Kinect SDK frame): the hip centre when usable,
    /// else the mean of the usable trunk and head joints, else the mean of any usable joint.
    pub fn centre(&self, body: &Body) -> Option<[f64; 3]> {
        let usable = |j: usize| body.joints[j].state != joint_state::NOT_TRACKED;
        if usable(joint::HIP_CENTER) {
            return Some(self.joints[joint::HIP_CENTER]);
        }
        let trunk: Vec<usize> = DISTANCE_JOINTS
            .iter()
            .copied()
            .filter(|&j| usable(j))
            .collect();
        let any: Vec<usize> = (0..KINECT_JOINTS).filter(|&j| usable(j)).collect();
        let set = if trunk.is_empty() { any } else { trunk };
        (!set.is_empty()).then(|| mean(&self.joints, &set))
    }
}

/// Why a skeleton was not used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SkeletonSkip {
    #[error("joint {name} has a non-finite coordinate ({x}, {y}, {z})")]
    NonFinite {
        name: &'static str,
        x: f32,
        y: f32,
        z: f32,
    },
}

fn mean(joints: &[[f64; 3]; KINECT_JOINTS], set: &[usize]) -> [f64; 3] {
    let mut m = [0.0; 3];
    for &j in set {
        for a in 0..3 {
            m[a] += joints[j][a];
        }
    }
    m.map(|v| v / set.len() as f64)
}

/// Computes the features of one body. Not-tracked joints are unusable; inferred joints
/// are used and flag their segment; a non-finite coordinate anywhere skips the body.
pub fn body_features(body: &Body) -> Result<BodyFeatures, SkeletonSkip> {
    use crate::recording::msgs::KINECT_JOINT_NAMES;
    let mut joints = [[0.0; 3]; KINECT_JOINTS];
    let mut joints_inferred = 0;
    let mut joints_not_tracked = 0;
    for (i, j) in body.joints.iter().enumerate() {
        if !(j.x.is_finite() && j.y.is_finite() && j.z.is_finite()) {
            return Err(SkeletonSkip::NonFinite {
                name: KINECT_JOINT_NAMES[i],
                x: j.x,
                y: j.y,
                z: j.z,
            });
        }
        match j.state {
            joint_state::NOT_TRACKED => joints_not_tracked += 1,
            s => {
                if s == joint_state::INFERRED {
                    joints_inferred += 1;
                }
                joints[i] = [j.x as f64, j.y as f64, j.z as f64];
            }
        }
    }
    let usable = |set: &[usize]| {
        set.iter()
            .all(|&j| body.joints[j].state != joint_state::NOT_TRACKED)
    };
    let any_inferred = |set: &[usize]| {
        set.iter()
            .any(|&j| body.joints[j].state == joint_state::INFERRED)
    };
    let mut segments = [SegmentPose::default(); 4];
    for (k, seg) in Segment::ALL.iter().enumerate() {
        for (n, (l, r)) in seg.candidates().iter().enumerate() {
            if usable(l) && usable(r) {
                let (pl, pr) = (mean(&joints, l), mean(&joints, r));
                segments[k] = SegmentPose {
                    centre: [0, 1, 2].map(|a| (pl[a] + pr[a]) / 2.0),
                    rot: segment_rot(pl, pr),
                    valid: true,
                    inferred: n > 0 || any_inferred(l) || any_inferred(r),
                };
                break;
            }
        }
    }
    let torque = |a: usize, b: usize| {
        if segments[a].valid && segments[b].valid {
            wrap_angle(segments[b].rot - segments[a].rot)
        } else {
            0.0
        }
    };
    let torques = [torque(0, 1), torque(1, 2), torque(2, 3)];
    let tracked: Vec<usize> = DISTANCE_JOINTS
        .iter()
        .copied()
        .filter(|&j| body.joints[j].state == joint_state::TRACKED)
        .collect();
    let skl_dist = if tracked.is_empty() {
        0.0
    } else {
        mean(&joints, &tracked)[2]
    };
    Ok(BodyFeatures {
        joints,
        segments,
        torques,
        skl_dist,
        joints_inferred,
        joints_not_tracked,
    })
}
