//! Schegloff body-pose metrics of one Kinect v1 skeleton: the stance, hip, torso and
//! shoulder segments (centre and rotation about the vertical axis), the torques between
//! them and the skeleton distance. Definitions, signs and units: `corpus-schema/body.md`.

use crate::config::ParamError;
use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::recording::msgs::{joint, joint_state, Body, KINECT_JOINTS};

/// How the stance is estimated when the Kinect does not track both ankles (the feet leave
/// the view below the sensor when a person comes closer than about 2.8 m to a Kinect at
/// head height, and are hidden under a table): see `corpus-schema/body.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StanceParams {
    /// Combine every estimate of the stance line (ankles, feet, ankles extrapolated along
    /// the thighs, the hips as a prior) weighted by their nominal errors. `false`: the
    /// ankles as reported, else the feet. Default `true`.
    pub combine: bool,
    /// Nominal error of a TRACKED joint, metres. Default 0.02.
    pub tracked_sd_m: f64,
    /// Nominal error of an INFERRED joint, metres. Default 0.10 (the SDK's guess of a joint
    /// it cannot see; a foot's guess is off by about its length).
    pub inferred_sd_m: f64,
    /// How far the feet typically turn from the hips, radians: the spread of the hips'
    /// rotation as a prior for the stance's. Default 0.35 (20°).
    pub hip_twist_sd_rad: f64,
    /// Shank over thigh length, to extrapolate an ankle from its hip and knee:
    /// `ankle = knee + ratio · (knee − hip)`. Default 1.0 (knee at mid-leg).
    pub shank_thigh_ratio: f64,
    /// A combined stance also pools the evidence of the same skeleton's frames within
    /// ± this many milliseconds (0: each frame alone). Default 100 (±3 frames at 30 Hz),
    /// well under the half second of a step, so a walking person's stance is followed.
    pub smoothing_ms: f64,
}

impl Default for StanceParams {
    fn default() -> Self {
        Self {
            combine: true,
            tracked_sd_m: 0.02,
            inferred_sd_m: 0.10,
            hip_twist_sd_rad: 0.35,
            shank_thigh_ratio: 1.0,
            smoothing_ms: 100.0,
        }
    }
}

impl StanceParams {
    pub fn check(&self) -> Result<(), ParamError> {
        let pos = |v: f64| v.is_finite() && v > 0.0;
        if !(pos(self.tracked_sd_m) && pos(self.inferred_sd_m)) {
            return Err(ParamError::new(
                "body.stance.tracked_sd_m/inferred_sd_m",
                format!("{}/{}", self.tracked_sd_m, self.inferred_sd_m),
                "must both be > 0",
            ));
        }
        if !(pos(self.hip_twist_sd_rad) && self.hip_twist_sd_rad <= PI) {
            return Err(ParamError::new(
                "body.stance.hip_twist_sd_rad",
                self.hip_twist_sd_rad,
                "is not in (0, π]",
            ));
        }
        if !(self.smoothing_ms.is_finite() && (0.0..=2000.0).contains(&self.smoothing_ms)) {
            return Err(ParamError::new(
                "body.stance.smoothing_ms",
                self.smoothing_ms,
                "is not in 0..=2000",
            ));
        }
        if !(self.shank_thigh_ratio.is_finite() && (0.3..=3.0).contains(&self.shank_thigh_ratio)) {
            return Err(ParamError::new(
                "body.stance.shank_thigh_ratio",
                self.shank_thigh_ratio,
                "is not in 0.3..=3",
            ));
        }
        Ok(())
    }
}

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
    /// This frame's evidence of a combined stance (ankles not both tracked), for pooling
    /// over frames with [`smooth_stances`].
    pub stance_evidence: Option<StanceEvidence>,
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

/// The stance when an ankle is not tracked: the inverse-variance weighted mean of the
/// available estimates of the left-to-right stance vector and of its centre (the ankles,
/// the feet for the vector only, the ankles extrapolated from hip and knee), then the
/// hips' rotation as a prior on the rotation. `None` when no leg joint is usable.
fn stance_evidence(
    body: &Body,
    joints: &[[f64; 3]; KINECT_JOINTS],
    p: &StanceParams,
) -> Option<StanceEvidence> {
    use joint::*;
    let var = |j: usize| match body.joints[j].state {
        joint_state::TRACKED => Some(p.tracked_sd_m.powi(2)),
        joint_state::INFERRED => Some(p.inferred_sd_m.powi(2)),
        _ => None,
    };
    // (left point, right point, variance of one point, usable for the centre)
    let mut est: Vec<([f64; 3], [f64; 3], f64, bool)> = Vec::new();
    if let (Some(a), Some(b)) = (var(ANKLE_LEFT), var(ANKLE_RIGHT)) {
        est.push((joints[ANKLE_LEFT], joints[ANKLE_RIGHT], (a + b) / 2.0, true));
    }
    // the feet are the ankles shifted forward by the same amount: same line, not centre
    if let (Some(a), Some(b)) = (var(FOOT_LEFT), var(FOOT_RIGHT)) {
        est.push((joints[FOOT_LEFT], joints[FOOT_RIGHT], (a + b) / 2.0, false));
    }
    let r = p.shank_thigh_ratio;
    let thigh = |h: usize, k: usize| -> Option<([f64; 3], f64)> {
        let (vh, vk) = (var(h)?, var(k)?);
        let d = [0, 1, 2].map(|i| joints[k][i] - joints[h][i]);
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        if len < 1e-3 {
            return None;
        }
        if -d[1] / len > std::f64::consts::FRAC_1_SQRT_2 {
            // a straight leg (thigh within 45° of vertical): on past the knee
            let a = [0, 1, 2].map(|i| joints[k][i] + r * d[i]);
            Some((a, (1.0 + r).powi(2) * vk + r * r * vh))
        } else {
            // a bent leg (sitting): the shank hangs below the knee
            let k3 = joints[k];
            Some(([k3[0], k3[1] - r * len, k3[2]], vk + r * r * (vk + vh)))
        }
    };
    if let (Some((l, vl)), Some((rr, vr))) =
        (thigh(HIP_LEFT, KNEE_LEFT), thigh(HIP_RIGHT, KNEE_RIGHT))
    {
        est.push((l, rr, (vl + vr) / 2.0, true));
    }
    if est.is_empty() {
        return None;
    }
    let (mut vx, mut vz, mut wv) = (0.0, 0.0, 0.0);
    let (mut c, mut wc) = ([0.0; 3], 0.0);
    for (l, rr, v, centre) in &est {
        let w = 1.0 / v;
        vx += w * (rr[0] - l[0]);
        vz += w * (rr[2] - l[2]);
        wv += w;
        if *centre {
            for i in 0..3 {
                c[i] += w * (l[i] + rr[i]) / 2.0;
            }
            wc += w;
        }
    }
    let fallback = {
        let (l, rr, _, _) = est[0];
        [0, 1, 2].map(|i| (l[i] + rr[i]) / 2.0)
    };
    Some(StanceEvidence {
        v: [vx, vz],
        wv,
        c,
        wc,
        fallback,
    })
}

/// Weighted sums of stance estimates (one frame's, or pooled over frames).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StanceEvidence {
    /// Σ w (R − L), x and z.
    pub v: [f64; 2],
    /// Σ w over the direction estimates, 1/m².
    pub wv: f64,
    /// Σ w (L + R) / 2 over the centre estimates.
    pub c: [f64; 3],
    pub wc: f64,
    /// The centre when no estimate gives one (feet only: their midpoint).
    pub fallback: [f64; 3],
}

impl StanceEvidence {
    fn add(&mut self, o: &StanceEvidence) {
        self.v[0] += o.v[0];
        self.v[1] += o.v[1];
        self.wv += o.wv;
        for i in 0..3 {
            self.c[i] += o.c[i];
        }
        self.wc += o.wc;
    }

    /// The stance segment from this evidence and the hips' rotation as the prior.
    pub fn pose(&self, hip: &SegmentPose, p: &StanceParams) -> SegmentPose {
        let (vx, vz) = (self.v[0] / self.wv, self.v[1] / self.wv);
        let centre = if self.wc > 0.0 {
            self.c.map(|x| x / self.wc)
        } else {
            self.fallback
        };
        // angular variance of the measured line: the variance of the difference of two
        // points (2 / Σw) over the squared length of the line
        let len2 = (vx * vx + vz * vz).max(1e-6);
        let var_meas = 2.0 / self.wv / len2;
        let mut rot = vz.atan2(vx);
        if hip.valid {
            let var_prior = p.hip_twist_sd_rad.powi(2);
            let (wm, wp) = (1.0 / var_meas, 1.0 / var_prior);
            let (s, co) = (
                wm * rot.sin() + wp * hip.rot.sin(),
                wm * rot.cos() + wp * hip.rot.cos(),
            );
            rot = s.atan2(co);
        }
        SegmentPose {
            centre,
            rot: wrap_angle(rot),
            valid: true,
            inferred: true,
        }
    }
}

/// Pools the stance evidence of one skeleton's frames (`times` in nanoseconds, sorted,
/// one per entry of `feats`) within ± `StanceParams::smoothing_ms` and recomputes each
/// combined stance and its `hipTorque`. Frames with both ankles tracked are left alone.
pub fn smooth_stances(feats: &mut [&mut BodyFeatures], times: &[i64], p: &StanceParams) {
    let half = (p.smoothing_ms * 1e6) as i64;
    if half == 0 || feats.len() < 2 {
        return;
    }
    let ev: Vec<Option<StanceEvidence>> = feats.iter().map(|f| f.stance_evidence).collect();
    let mut lo = 0;
    for i in 0..feats.len() {
        let Some(mut sum) = ev[i] else { continue };
        while times[i] - times[lo] > half {
            lo += 1;
        }
        for j in lo..feats.len() {
            if times[j] - times[i] > half {
                break;
            }
            if j != i {
                if let Some(e) = &ev[j] {
                    sum.add(e);
                }
            }
        }
        let f = &mut *feats[i];
        f.segments[0] = sum.pose(&f.segments[1], p);
        f.torques[0] = if f.segments[1].valid {
            wrap_angle(f.segments[1].rot - f.segments[0].rot)
        } else {
            0.0
        };
    }
}

/// Computes the features of one body with the default [`StanceParams`].
pub fn body_features(body: &Body) -> Result<BodyFeatures, SkeletonSkip> {
    body_features_with(body, &StanceParams::default())
}

/// Computes the features of one body. Not-tracked joints are unusable; inferred joints
/// are used and flag their segment; a non-finite coordinate anywhere skips the body. The
/// stance follows `stance` when an ankle is not tracked.
pub fn body_features_with(
    body: &Body,
    stance: &StanceParams,
) -> Result<BodyFeatures, SkeletonSkip> {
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
    let ankles_tracked = [joint::ANKLE_LEFT, joint::ANKLE_RIGHT]
        .iter()
        .all(|&j| body.joints[j].state == joint_state::TRACKED);
    let stance_evidence = if stance.combine && !ankles_tracked {
        stance_evidence(body, &joints, stance)
    } else {
        None
    };
    if let Some(e) = &stance_evidence {
        segments[0] = e.pose(&segments[1], stance);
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
        stance_evidence,
    })
}
