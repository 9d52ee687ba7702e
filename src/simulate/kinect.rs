//! The Kinect v1 skeleton tracker at the robot's head: 57 x 43 degree view, 0.8-4 m depth,
//! at most two tracked skeletons, per-joint tracking state (inferred when out of the view,
//! occluded or hidden by the table), joint noise growing with depth, noisy feet near the
//! robot, tracking that takes a moment to acquire and is lost when too close, out of view or
//! occluded. Joints are reported in the Kinect SDK frame.
//!
//! In the `realistic` profile the tracker is harder to please, as the paper describes its
//! Kinect ("more than 70 % of the frames have no information about a skeleton"): it takes
//! longer to acquire, drops anyone closer than its 0.8 m near limit at once, and does not
//! acquire or keep people who are side-on to it or seated (see [`REALISTIC`]).

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::config::{Profile, SensorParams};
use super::motion::{joints, BodyState, TORSO};
use super::plan::SEC;
use crate::recording::msgs::{
    body_state, joint, joint_state, ros_to_kinect_sdk, Body, Joint, KINECT_JOINTS,
};

pub const HFOV_DEG: f64 = 57.0;
pub const VFOV_DEG: f64 = 43.0;
pub const NEAR_M: f64 = 0.8;
pub const FAR_M: f64 = 4.0;

/// What the tracker tolerates, per profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackerRules {
    /// Time a person must stay trackable before a skeleton appears, nanoseconds.
    pub acquire_nanos: i64,
    /// A track is dropped at once below this depth, metres.
    pub drop_depth_m: f64,
    /// Largest angle between the torso's facing and the line to the Kinect (or its
    /// opposite) at which a person is trackable, radians; beyond it they are side-on.
    pub max_side_rad: f64,
    /// Whether seated people are trackable.
    pub seated: bool,
}

/// The `clean` tracker: acquired after 0.5 s in view, dropped under 0.7 m, any facing,
/// seated people tracked.
pub const CLEAN: TrackerRules = TrackerRules {
    acquire_nanos: SEC / 2,
    drop_depth_m: NEAR_M - 0.1,
    max_side_rad: std::f64::consts::FRAC_PI_2,
    seated: true,
};

/// The `realistic` tracker. Its numbers are guesses stated in `corpus-schema/simulation.md`:
/// the SDK's default (standing) mode needs a whole, upright, roughly frontal body; its
/// depth range starts at 0.8 m (Kinect for Windows SDK 1.x documentation, default range
/// 0.8–4 m); acquisition takes about a second of the body in a trackable pose.
pub const REALISTIC: TrackerRules = TrackerRules {
    acquire_nanos: SEC,
    drop_depth_m: NEAR_M,
    max_side_rad: 1.05, // 60 degrees
    seated: false,
};

impl TrackerRules {
    pub fn of(profile: Profile) -> Self {
        match profile {
            Profile::Clean => CLEAN,
            Profile::Realistic => REALISTIC,
        }
    }
}

/// A robot-frame point in the Kinect SDK frame (Kinect at `origin`, looking along +x).
pub fn to_sdk(origin: [f64; 3], p: [f64; 3]) -> [f64; 3] {
    ros_to_kinect_sdk([p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]])
}

/// What the tracker can see of one person at one time.
#[derive(Debug, Clone)]
pub struct View {
    /// Joints in the SDK frame, noise-free.
    pub sdk: [[f64; 3]; KINECT_JOINTS],
    /// Spine within the horizontal view and the depth range.
    pub in_view: bool,
    pub occluded: bool,
    pub depth: f64,
    /// Angle between the torso's facing and the line to the Kinect, folded to 0..90
    /// degrees (0: facing it or turned away, 90: side-on), radians.
    pub side_rad: f64,
}

/// Sees each person (None when outside the world).
pub fn views(origin: [f64; 3], people: &[Option<(BodyState, f64)>]) -> Vec<Option<View>> {
    let mut out: Vec<Option<View>> = people
        .iter()
        .map(|p| {
            let (b, stature) = p.as_ref()?;
            let j = joints(b, *stature);
            let sdk = j.map(|q| to_sdk(origin, q));
            let s = sdk[joint::SPINE];
            let depth = s[2];
            let in_h = depth > 0.0 && s[0].atan2(depth).abs() < (HFOV_DEG / 2.0).to_radians();
            let to_kinect = (origin[1] - b.pos[1]).atan2(origin[0] - b.pos[0]);
            let off = super::world::wrap(b.yaw[TORSO] - to_kinect).abs();
            Some(View {
                sdk,
                in_view: in_h && (NEAR_M..=FAR_M).contains(&depth),
                occluded: false,
                depth,
                side_rad: off.min(std::f64::consts::PI - off),
            })
        })
        .collect();
    let snapshot: Vec<Option<(f64, f64)>> = out
        .iter()
        .map(|v| {
            v.as_ref()
                .map(|v| (v.sdk[joint::SPINE][0].atan2(v.depth), v.depth))
        })
        .collect();
    for (i, v) in out.iter_mut().enumerate() {
        let Some(v) = v else { continue };
        let (ai, di) = (v.sdk[joint::SPINE][0].atan2(v.depth), v.depth);
        v.occluded = snapshot.iter().enumerate().any(|(j, o)| {
            let Some((aj, dj)) = *o else { return false };
            j != i && dj > 0.3 && dj < di - 0.3 && (ai - aj).abs() < 0.22 / dj + 0.12 / di
        });
    }
    out
}

#[derive(Debug, Clone)]
struct Track {
    person: usize,
    id: u32,
    bad_since: Option<i64>,
}

/// The tracker's memory between frames.
#[derive(Debug, Clone)]
pub struct Tracker {
    slots: Vec<Track>,
    good_since: Vec<Option<i64>>,
    next_id: u32,
    joint_noise: f64,
    inferred_noise: f64,
    rules: TrackerRules,
}

impl Tracker {
    pub fn new(
        n_people: usize,
        p: &SensorParams,
        rules: TrackerRules,
        rng: &mut ChaCha8Rng,
    ) -> Self {
        Self {
            slots: Vec::new(),
            good_since: vec![None; n_people],
            next_id: rng.gen_range(1..1000),
            joint_noise: p.joint_noise_m,
            inferred_noise: p.inferred_noise_m,
            rules,
        }
    }

    /// Whether the tracker could follow this person now (view, range, pose), occlusion
    /// aside.
    fn pose_ok(&self, v: &View, sitting: bool) -> bool {
        v.in_view && v.side_rad <= self.rules.max_side_rad && (self.rules.seated || !sitting)
    }

    /// One depth frame at session time `t`: the tracked bodies (SDK frame, noisy) with the
    /// person index each belongs to.
    pub fn frame(
        &mut self,
        t: i64,
        views: &[Option<View>],
        sitting: &[bool],
        rng: &mut ChaCha8Rng,
    ) -> Vec<(usize, Body)> {
        let acquire = self.rules.acquire_nanos;
        let grace = SEC * 3 / 10;
        for i in 0..views.len() {
            let trackable = views[i]
                .as_ref()
                .is_some_and(|v| self.pose_ok(v, sitting[i]) && !v.occluded);
            if trackable {
                self.good_since[i].get_or_insert(t);
            } else {
                self.good_since[i] = None;
            }
        }
        // Drop tracks that stayed bad too long (occlusion is tolerated for 1 s).
        let (rules, me) = (self.rules, &*self);
        let ok_now: Vec<bool> = (0..views.len())
            .map(|i| views[i].as_ref().is_some_and(|v| me.pose_ok(v, sitting[i])))
            .collect();
        self.slots.retain_mut(|tr| {
            let v = views[tr.person].as_ref();
            let too_close = v.is_none_or(|v| v.depth < rules.drop_depth_m);
            let ok = ok_now[tr.person];
            let occluded = v.is_some_and(|v| v.occluded);
            if ok && !occluded {
                tr.bad_since = None;
                return true;
            }
            let since = *tr.bad_since.get_or_insert(t);
            let limit = if occluded && ok { SEC } else { grace };
            !(too_close || t - since > limit)
        });
        for i in 0..views.len() {
            if self.slots.len() >= 2 {
                break;
            }
            if self.slots.iter().any(|s| s.person == i) {
                continue;
            }
            if self.good_since[i].is_some_and(|s| t - s >= acquire) {
                self.slots.push(Track {
                    person: i,
                    id: self.next_id,
                    bad_since: None,
                });
                self.next_id += 1;
            }
        }
        let mut out = Vec::new();
        for tr in &self.slots {
            let Some(v) = views[tr.person].as_ref() else {
                continue;
            };
            let mut body = Body {
                tracking_id: tr.id,
                tracking_state: body_state::TRACKED,
                ..Default::default()
            };
            let half_v = (VFOV_DEG / 2.0).to_radians();
            let half_h = (HFOV_DEG / 2.0).to_radians();
            for (k, q) in v.sdk.iter().enumerate() {
                let leg = matches!(
                    k,
                    joint::KNEE_LEFT
                        | joint::KNEE_RIGHT
                        | joint::ANKLE_LEFT
                        | joint::ANKLE_RIGHT
                        | joint::FOOT_LEFT
                        | joint::FOOT_RIGHT
                );
                let foot = matches!(
                    k,
                    joint::ANKLE_LEFT | joint::ANKLE_RIGHT | joint::FOOT_LEFT | joint::FOOT_RIGHT
                );
                let out_of_view = q[2] <= 0.1
                    || q[1].atan2(q[2]).abs() > half_v
                    || q[0].atan2(q[2]).abs() > half_h;
                let hidden = v.occluded || (sitting[tr.person] && leg);
                let near_feet = foot && v.depth < 2.0;
                let inferred = out_of_view || hidden || near_feet;
                let base = self.joint_noise * (q[2] / 2.0).powi(2).max(0.25);
                let mut sd = if inferred {
                    base + self.inferred_noise
                } else {
                    base
                };
                let mut bias = [0.0; 3];
                if near_feet {
                    // Near the robot the feet leave the view: the SDK guesses them, badly.
                    sd += 0.08 * (2.0 - v.depth);
                    bias = [0.0, 0.06 * (2.0 - v.depth), -0.05];
                }
                let n = Normal::new(0.0, sd.max(1e-6)).expect("valid normal");
                body.joints[k] = Joint {
                    x: (q[0] + bias[0] + n.sample(rng)) as f32,
                    y: (q[1] + bias[1] + n.sample(rng)) as f32,
                    z: (q[2] + bias[2] + n.sample(rng)) as f32,
                    state: if inferred {
                        joint_state::INFERRED
                    } else {
                        joint_state::TRACKED
                    },
                };
            }
            out.push((tr.person, body));
        }
        out
    }
}

/// Noise-free segment centres (stance, hip, torso, shoulder) and their rotations about the
/// vertical, as `corpus-schema/truth.md` defines them, from SDK-frame joints.
pub fn segments(sdk: &[[f64; 3]; KINECT_JOINTS]) -> ([[f64; 3]; 4], [f64; 4]) {
    let mid = |a: [f64; 3], b: [f64; 3]| {
        [
            (a[0] + b[0]) / 2.0,
            (a[1] + b[1]) / 2.0,
            (a[2] + b[2]) / 2.0,
        ]
    };
    let pairs = [
        (sdk[joint::ANKLE_LEFT], sdk[joint::ANKLE_RIGHT]),
        (sdk[joint::HIP_LEFT], sdk[joint::HIP_RIGHT]),
        (
            mid(sdk[joint::SHOULDER_LEFT], sdk[joint::HIP_LEFT]),
            mid(sdk[joint::SHOULDER_RIGHT], sdk[joint::HIP_RIGHT]),
        ),
        (sdk[joint::SHOULDER_LEFT], sdk[joint::SHOULDER_RIGHT]),
    ];
    let mut c = [[0.0; 3]; 4];
    let mut r = [0.0; 4];
    for (i, (l, rr)) in pairs.iter().enumerate() {
        c[i] = mid(*l, *rr);
        r[i] = super::world::wrap((rr[2] - l[2]).atan2(rr[0] - l[0]));
    }
    (c, r)
}
